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

/// The thesis's latency of an operation kind.
pub fn thesis_latency(kind: OpKind) -> u32 {
    use default_latency::*;
    match kind {
        OpKind::Add => ADD,
        OpKind::Sub => SUB,
        OpKind::Mul => MUL,
        OpKind::Div => DIV,
        OpKind::Lt | OpKind::Le => CMP,
        OpKind::Sqrt => SQRT,
        OpKind::Abs => ABS,
    }
}

/// One pipelined floating-point IP core instance.
#[derive(Clone, Debug)]
pub struct IpCore {
    kind: OpKind,
    /// Ring of in-flight results; `ring[pos]` is the oldest, which is `q`.
    ring: Vec<u32>,
    pos: usize,
    /// The last operands computed, the arithmetic they were computed with, and their
    /// result: a core fed the same operands on consecutive enabled edges (every wait
    /// state) computes them once. The arithmetic is part of the key because it is an
    /// argument of every edge, and the same bits mean different numbers in other formats.
    memo: Option<(Arith, u32, u32, u32)>,
}

impl IpCore {
    /// A core of `kind` with `latency` >= 1 stages, just after areset.
    pub fn new(kind: OpKind, latency: u32) -> Self {
        assert!(latency >= 1, "an IP core needs at least one pipeline stage");
        Self {
            kind,
            ring: vec![0; latency as usize],
            pos: 0,
            memo: None,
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
        self.ring[self.pos]
    }
    /// Asynchronous reset: empties the pipeline immediately.
    pub fn areset(&mut self) {
        self.ring.fill(0);
        self.pos = 0;
    }
    /// Rising edge with `en` high and operands `a`, `b` (call nothing when `en` is low:
    /// the core holds).
    #[inline]
    pub fn clock_enabled(&mut self, arith: &Arith, a: u32, b: u32) {
        let r = match self.memo {
            Some((ref m, ma, mb, r)) if ma == a && mb == b && m == arith => r,
            _ => {
                let r = arith.op(self.kind, a, b);
                self.memo = Some((*arith, a, b, r));
                r
            }
        };
        self.ring[self.pos] = r;
        self.pos += 1;
        if self.pos == self.ring.len() {
            self.pos = 0;
        }
    }
    /// `n` rising edges with `en` high and the same operands `a`, `b` on each: exactly
    /// what `n` calls of [`IpCore::clock_enabled`] do (one result enters the pipeline
    /// `n` times), without the `n` calls.
    #[inline]
    pub fn clock_enabled_n(&mut self, arith: &Arith, a: u32, b: u32, n: u64) {
        if n == 0 {
            return;
        }
        self.clock_enabled(arith, a, b);
        let r = self.ring[(self.pos + self.ring.len() - 1) % self.ring.len()];
        let len = self.ring.len() as u64;
        let rest = n - 1;
        if rest >= len {
            self.ring.fill(r);
            self.pos = ((self.pos as u64 + rest) % len) as usize;
        } else {
            for _ in 0..rest {
                self.ring[self.pos] = r;
                self.pos += 1;
                if self.pos == self.ring.len() {
                    self.pos = 0;
                }
            }
        }
    }
    /// Rising edge with the enable as an input.
    #[inline]
    pub fn clock(&mut self, arith: &Arith, en: bool, a: u32, b: u32) {
        if en {
            self.clock_enabled(arith, a, b);
        }
    }
}
