//! The Intel ALTERA_FP_FUNCTIONS IP cores of thesis 4.3.2, cycle by cycle.
//!
//! One mechanism serves every operator: a pipeline of `latency` stages that advances only
//! on enabled clock edges. Operands presented on `a` and `b` while `en` is high appear on `q`
//! exactly `latency` enabled edges later; with `en` low nothing moves and `q` holds (Intel's
//! user guide: with `en` deasserted no operation takes place and the outputs are unchanged);
//! `areset` (asynchronous, active high) empties the pipeline at once, so `q` reads 0. A new
//! operation may enter on every enabled edge.

use crate::arith::{Arith, OpKind};

/// The thesis's default latencies in clock cycles (4.3.2).
pub mod default_latency {
    /// Adder.
    pub const ADD: u32 = 7;
    /// Subtractor.
    pub const SUB: u32 = 10;
    /// Multiplier.
    pub const MUL: u32 = 9;
    /// Divider.
    pub const DIV: u32 = 16;
    /// Comparator.
    pub const CMP: u32 = 2;
    /// Square root.
    pub const SQRT: u32 = 9;
    /// Absolute value.
    pub const ABS: u32 = 1;
}

/// One operation kind per IP core type (Le is the comparator, like Lt), in the order of
/// [`core_type`] and of [`THESIS_LATENCIES`].
pub const CORE_KINDS: [OpKind; 7] = [
    OpKind::Add,
    OpKind::Sub,
    OpKind::Mul,
    OpKind::Div,
    OpKind::Lt,
    OpKind::Sqrt,
    OpKind::Abs,
];

/// The thesis's latency of each core type, indexed like [`CORE_KINDS`].
pub const THESIS_LATENCIES: [u32; 7] = {
    use default_latency::*;
    [ADD, SUB, MUL, DIV, CMP, SQRT, ABS]
};

/// The name of each core type as `--latency` takes it, indexed like [`CORE_KINDS`].
pub const LATENCY_NAMES: [&str; 7] = ["add", "sub", "mul", "div", "cmp", "sqrt", "abs"];

/// The `--latency` name of the core type that performs `kind` (`cmp` for Lt and Le).
pub fn latency_name(kind: OpKind) -> &'static str {
    LATENCY_NAMES[core_type(kind)]
}

/// The core type that performs `kind` (its index into [`CORE_KINDS`]): the one place
/// where Lt and Le share the comparator and its latency.
pub fn core_type(kind: OpKind) -> usize {
    match kind {
        OpKind::Add => 0,
        OpKind::Sub => 1,
        OpKind::Mul => 2,
        OpKind::Div => 3,
        OpKind::Lt | OpKind::Le => 4,
        OpKind::Sqrt => 5,
        OpKind::Abs => 6,
    }
}

/// How many operands a core of `kind` reads: one for the square root and the absolute
/// value (their `b` is not wired), two for the others.
pub fn operands(kind: OpKind) -> usize {
    match kind {
        OpKind::Sqrt | OpKind::Abs => 1,
        OpKind::Add | OpKind::Sub | OpKind::Mul | OpKind::Div | OpKind::Lt | OpKind::Le => 2,
    }
}

/// The index of `kind` into every per-kind array (latencies, operation counts, figures):
/// its place in [`OpKind::ALL`].
pub fn kind_index(kind: OpKind) -> usize {
    kind as usize
}

/// The thesis's latency of an operation kind.
pub fn thesis_latency(kind: OpKind) -> u32 {
    THESIS_LATENCIES[core_type(kind)]
}

/// One pipelined floating-point IP core instance.
#[derive(Clone)]
pub struct IpCore {
    kind: OpKind,
    /// Ring of in-flight results; `ring[pos]` is the oldest, which is `q` (unless
    /// `uniform` is set).
    ring: Vec<u32>,
    pos: usize,
    /// Set when every stage holds this word (after at least `latency` edges that all
    /// computed it); `ring` is then stale until the next single edge writes it back, so
    /// that a whole wait state costs no more than one edge.
    uniform: Option<u32>,
    /// While `uniform` is set, the edges since it was set (the oldest stage is then at
    /// `(pos + skew) % latency`), so that those edges need no division.
    skew: u64,
}

impl std::fmt::Debug for IpCore {
    /// The stages as the hardware holds them, however the ring is stored.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut c = self.clone();
        c.settle();
        f.debug_struct("IpCore")
            .field("kind", &c.kind)
            .field("ring", &c.ring)
            .field("pos", &c.pos)
            .finish()
    }
}

impl IpCore {
    /// A core of `kind` with `latency` >= 1 stages, just after areset.
    pub fn new(kind: OpKind, latency: u32) -> Self {
        assert!(latency >= 1, "an IP core needs at least one pipeline stage");
        Self {
            kind,
            ring: vec![0; latency as usize],
            pos: 0,
            uniform: None,
            skew: 0,
        }
    }
    /// The operation.
    pub fn kind(&self) -> OpKind {
        self.kind
    }
    /// The latency in enabled clock cycles.
    pub fn latency(&self) -> u32 {
        self.ring.len() as u32
    }
    /// The result port `q`.
    #[inline]
    pub fn q(&self) -> u32 {
        match self.uniform {
            Some(v) => v,
            None => self.ring[self.pos],
        }
    }
    /// Asynchronous reset: empties the pipeline immediately.
    pub fn areset(&mut self) {
        self.ring.fill(0);
        self.pos = 0;
        self.uniform = None;
        self.skew = 0;
    }
    /// Writes a uniform pipeline back into the ring.
    #[inline]
    fn settle(&mut self) {
        if let Some(v) = self.uniform.take() {
            self.ring.fill(v);
            self.pos = ((self.pos as u64 + self.skew) % self.ring.len() as u64) as usize;
            self.skew = 0;
        }
    }
    /// Rising edge with `en` high and operands `a`, `b` (call nothing when `en` is low:
    /// the core holds).
    #[inline]
    pub fn clock_enabled(&mut self, arith: &Arith, a: u32, b: u32) {
        self.push(arith.op(self.kind, a, b));
    }
    /// Rising edge with the enable as an input.
    #[inline]
    pub fn clock(&mut self, arith: &Arith, en: bool, a: u32, b: u32) {
        if en {
            self.clock_enabled(arith, a, b);
        }
    }
    /// An enabled edge whose result `r` (this core's operation on the edge's operands)
    /// the caller has computed: a simulator that knows the operands repeat computes them
    /// once. A fast path of the cycle model (docs/design.md, "Fast paths"): the core is
    /// then exactly as after [`IpCore::clock_enabled`] with those operands.
    #[inline]
    pub fn push(&mut self, r: u32) {
        if self.uniform.is_some() {
            self.settle();
        }
        self.ring[self.pos] = r;
        self.pos += 1;
        if self.pos == self.ring.len() {
            self.pos = 0;
        }
    }
    /// `n` enabled edges that all compute `r`: what `n` calls of [`IpCore::push`] do, in
    /// constant time once `n` reaches the latency (every stage then holds `r`).
    #[inline]
    pub fn push_n(&mut self, r: u32, n: u64) {
        if n >= self.ring.len() as u64 {
            // Every stage holds `r`; only where the ring starts still depends on `n`.
            self.uniform = Some(r);
            self.skew += n;
        } else {
            for _ in 0..n {
                self.push(r);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::SplitMix64;

    /// Runs of pushes, single pushes and resets leave the core exactly as pushing one
    /// result at a time into a plain ring does: the same `q` after every step and the
    /// same stages and position.
    #[test]
    fn runs_of_pushes_equal_single_pushes() {
        let mut rng = SplitMix64(3);
        for latency in 1..=17u32 {
            let mut core = IpCore::new(OpKind::Add, latency);
            let (mut ring, mut pos) = (vec![0u32; latency as usize], 0usize);
            for step in 0..400 {
                let r = rng.next_u64();
                let w = (r >> 32) as u32 % 4;
                match r % 8 {
                    0 => {
                        core.areset();
                        ring.fill(0);
                        pos = 0;
                    }
                    1..=3 => {
                        core.push(w);
                        ring[pos] = w;
                        pos = (pos + 1) % ring.len();
                    }
                    _ => {
                        let n = (r >> 8) % 40;
                        core.push_n(w, n);
                        for _ in 0..n {
                            ring[pos] = w;
                            pos = (pos + 1) % ring.len();
                        }
                    }
                }
                assert_eq!(core.q(), ring[pos], "latency {latency}, step {step}");
                let want = format!("IpCore {{ kind: Add, ring: {ring:?}, pos: {pos} }}");
                assert_eq!(format!("{core:?}"), want, "latency {latency}, step {step}");
            }
        }
    }
}
