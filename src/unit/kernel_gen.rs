//! Straight-line Rust derived from a compiled untimed [`Program`].
//!
//! The interpreter of [`Program`] dispatches on every slot operation; for the native
//! Intel-conditioned arithmetics (binary32, binary16, bfloat16: the kernel is generic over
//! the [`Alu`](super::engine::Alu) that runs it) the same blocks are emitted as Rust (one
//! `match` arm per block, constant slot indices, the comparator exits as `if`s) into
//! `src/unit/generated.rs`, which the crate compiles. The emitted lines call the blocks'
//! own definitions (`Alu::op`, `CounterN::next`, `Rom9::read`, `CHANGE_K::q`, `CMP_EQ`,
//! `CMP_GT_6`), as the interpreter does. Only the structure is fixed there:
//! every number the configuration chooses (stored words, counter masks, wait targets, the
//! cycles a block costs per phase) is read from a parameter table extracted at run time
//! from the program being run, so any latencies and parameters whose compiled program has
//! the generated structure use it. A hash of the compiled program's structure ([`shape`],
//! written into each kernel as `SHAPE`) identifies it without emitting any code; a program
//! with another structure (or another arithmetic) keeps the interpreter. The structure
//! includes the compiler's annotation of every number ([`Num`]) and the values of the
//! numbers the design fixes, so that the same key also chooses the lane kernels
//! (`lanes_gen.rs`), whose text depends on those.
//!
//! Regenerate after changing the design tables or the compiler: `cargo xtask regen`.

#[cfg(any(test, feature = "regen"))]
use std::fmt::Write;
use std::hash::{Hash, Hasher};

use super::engine::{Block, BlockExit, Num, Op, Program, SlotTest, subnormal};
#[cfg(any(test, feature = "regen"))]
use super::engine::{SLOTS, Slot};

/// FNV-1a with every integer written little-endian and every length as a `u64`, so that
/// a shape's hash is the same on every platform.
pub(super) struct Fnv(pub(super) u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn write_u16(&mut self, i: u16) {
        self.write(&i.to_le_bytes());
    }
    fn write_u32(&mut self, i: u32) {
        self.write(&i.to_le_bytes());
    }
    fn write_u64(&mut self, i: u64) {
        self.write(&i.to_le_bytes());
    }
    fn write_usize(&mut self, i: usize) {
        self.write_u64(i as u64);
    }
    fn write_isize(&mut self, i: isize) {
        self.write(&(i as i64).to_le_bytes());
    }
}

/// A compiled program's kernel structure and the words its kernel reads.
pub(crate) struct Shape {
    /// The hash of everything the kernel's code depends on: entry tables, blocks, their
    /// operations' slots and kinds, their exits, and where each parameter is read.
    pub(crate) hash: u64,
    /// The parameter table (`p[i]` in the kernel), in the order the kernel reads it.
    pub(crate) params: Vec<u32>,
}

/// Each phase's cycles that block `blk` adds at compile-time-known cost.
fn phase_sums(blk: &Block) -> [Option<u64>; 8] {
    let mut sums = [None::<u64>; 8];
    for o in &blk.ops {
        if let Op::Cycles(ph, n) = *o {
            *sums[ph as usize & 7].get_or_insert(0) += u64::from(n);
        }
    }
    sums
}

/// A number moved to the parameters: what the hash keeps of it (its value when the design
/// fixes it, see [`Num`]).
fn lifted(v: u32, n: Num, params: &mut Vec<u32>) -> u32 {
    params.push(v);
    if n == Num::Design { v } else { 0 }
}

/// `t` with its parameter word moved to `params`.
pub(super) fn lift_test(t: SlotTest, params: &mut Vec<u32>) -> SlotTest {
    match t {
        SlotTest::Eq(s, k, n) => SlotTest::Eq(s, lifted(k, n, params), n),
        t => t,
    }
}

/// `o` with its parameter words moved to `params`; `None` for the cycles a block's
/// per-phase sums hold.
pub(super) fn lift_op(o: Op, params: &mut Vec<u32>) -> Option<Op> {
    Some(match o {
        Op::Set(d, k, n) => Op::Set(d, lifted(k, n, params), n),
        Op::Mask(d, m) => Op::Mask(d, lifted(m, Num::Design, params)),
        Op::Inc(d, m, n) => Op::Inc(d, lifted(m, n, params), n),
        Op::Wait(counter, target, forced, phase, state) => {
            let count = Num::Count(None);
            let (t, f) = (lifted(target, count, params), lifted(forced, count, params));
            Op::Wait(counter, t, f, phase, state)
        }
        Op::Cycles(..) => return None,
        Op::Probe(d, t) => Op::Probe(d, lift_test(t, params)),
        o => o,
    })
}

/// Where each lifted number stands in the program, for the lane emitter: the address of
/// the operation, test, block or stored word that holds it and which of its numbers it is
/// (a block's cycles of phase `p`: field [`PHASE_FIELD`] + `p`), and the index of the
/// number among the lifted ones.
pub(crate) type Places = std::collections::HashMap<(usize, u8), u32>;

/// The field of a block's cycles of phase `p` in [`Places`].
pub(crate) const PHASE_FIELD: u8 = 16;

/// The annotations of the numbers [`lift_op`] lifts from `o`, in its order.
fn op_nums(o: Op) -> Vec<Num> {
    match o {
        Op::Set(_, _, n) | Op::Inc(_, _, n) => vec![n],
        Op::Mask(..) => vec![Num::Design],
        Op::Wait(..) => vec![Num::Count(None); 2],
        Op::Probe(_, t) => test_nums(t),
        _ => vec![],
    }
}

/// The annotations of the numbers [`lift_test`] lifts from `t`.
fn test_nums(t: SlotTest) -> Vec<Num> {
    match t {
        SlotTest::Eq(_, _, n) => vec![n],
        _ => vec![],
    }
}

/// Where the walk records the places and annotations of the numbers it lifts, when asked
/// to.
struct Recorder<'a> {
    places: Option<(&'a mut Places, &'a mut Vec<Num>)>,
    /// The lifted numbers before the parameters (the stored words).
    base: usize,
}

impl Recorder<'_> {
    /// The numbers `from..` of the parameters stand in `x`, as its fields `field`, ...,
    /// annotated `nums`.
    #[inline(always)]
    fn at<T>(&mut self, x: &T, field: u8, from: usize, nums: impl FnOnce() -> Vec<Num>) {
        if let Some((p, n)) = self.places.as_mut() {
            let nums = nums();
            for j in 0..nums.len() {
                let place = (std::ptr::from_ref(x) as usize, field + j as u8);
                p.insert(place, (self.base + from + j) as u32);
            }
            n.extend(nums);
        }
    }

    /// `n` numbers from `from` on that the lane emitter does not read (configured counts).
    fn unplaced(&mut self, from: usize, n: usize) {
        if let Some((_, nums)) = self.places.as_mut() {
            debug_assert_eq!(self.base + from, nums.len());
            nums.extend(std::iter::repeat_n(Num::Count(None), n));
        }
    }
}

fn walk(
    prog: &Program,
    h: &mut Fnv,
    params: &mut Vec<u32>,
    top: bool,
    rec: &mut Recorder,
) -> Option<()> {
    for ch in &prog.children {
        walk(ch, h, params, false, rec)?;
    }
    prog.state_block.hash(h);
    prog.layout.hash(h);
    // The stored words' classes (the program's constants, of every machine).
    let format = prog.arith.config().format;
    for &(s, w) in prog.init_words() {
        (s, subnormal(format, w)).hash(h);
    }
    prog.blocks.len().hash(h);
    for (bi, blk) in prog.blocks.iter().enumerate() {
        // The periodic-tail skip the emitter writes at the top level's loop blocks.
        if let Some(l) = top.then(|| super::periodic::carried(prog, bi)).flatten() {
            (&l.carried, l.counter).hash(h);
            let at = params.len();
            params.extend([l.target, l.mask]);
            rec.unplaced(at, 2);
        }
        for (ph, s) in phase_sums(blk).iter().enumerate() {
            if let Some(s) = *s {
                ph.hash(h);
                let at = params.len();
                params.push(u32::try_from(s).ok()?);
                rec.at(blk, PHASE_FIELD + ph as u8, at, || vec![Num::Count(None)]);
            }
        }
        blk.split.hash(h);
        for o in &blk.ops[..blk.split] {
            let at = params.len();
            lift_op(*o, params).hash(h);
            rec.at(o, 0, at, || op_nums(*o));
        }
        match &blk.exit {
            BlockExit::Cond(tests, d) => {
                tests.len().hash(h);
                for tn in tests {
                    let at = params.len();
                    (lift_test(tn.0, params), tn.1).hash(h);
                    rec.at(tn, 0, at, || test_nums(tn.0));
                }
                d.hash(h);
            }
            e => e.hash(h),
        }
        for o in &blk.ops[blk.split..] {
            let at = params.len();
            lift_op(*o, params).hash(h);
            rec.at(o, 0, at, || op_nums(*o));
        }
    }
    Some(())
}

/// The kernel structure of `prog` and its parameters, read from the program without
/// emitting code; `None` when a per-block cycle sum does not fit a parameter word.
pub(crate) fn shape(prog: &Program) -> Option<Shape> {
    let mut rec = Recorder {
        places: None,
        base: 0,
    };
    shape_with(prog, &mut rec)
}

fn shape_with(prog: &Program, rec: &mut Recorder) -> Option<Shape> {
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    let mut params = Vec::new();
    walk(prog, &mut h, &mut params, true, rec)?;
    Some(Shape {
        hash: h.finish(),
        params,
    })
}

/// [`shape`], where each of the program's lifted numbers (`Program::lifted`) stands
/// (first its stored words, field 0 of each, then the parameters), and their annotations.
#[cfg(any(test, feature = "regen"))]
pub(crate) fn shape_and_places(prog: &Program) -> Option<(Shape, Places, Vec<Num>)> {
    let mut places = Places::new();
    let mut nums = Vec::new();
    for (i, iw) in prog.init_words().iter().enumerate() {
        places.insert((std::ptr::from_ref(iw) as usize, 0), i as u32);
        // The stored words are the constants (see `compile.rs`).
        nums.push(Num::Word {
            subnormal: subnormal(prog.arith.config().format, iw.1),
            of: Some(iw.0),
        });
    }
    let mut rec = Recorder {
        places: Some((&mut places, &mut nums)),
        base: prog.init_words().len(),
    };
    let sh = shape_with(prog, &mut rec)?;
    Some((sh, places, nums))
}

/// The emitted body of a kernel and the parameters it reads, in order.
#[cfg(any(test, feature = "regen"))]
pub(crate) struct Emitted {
    /// Rust source of the kernel's functions.
    pub(crate) body: String,
    /// The parameter table (`p[i]` in the body).
    pub(crate) params: Vec<u32>,
}

#[cfg(any(test, feature = "regen"))]
fn slot(s: Slot) -> usize {
    s as usize & (SLOTS - 1)
}

#[cfg(any(test, feature = "regen"))]
struct Emitter {
    out: String,
    params: Vec<u32>,
    /// A per-block cycle sum does not fit a parameter word.
    overflow: bool,
}

#[cfg(any(test, feature = "regen"))]
impl Emitter {
    fn param(&mut self, v: u32) -> String {
        self.params.push(v);
        format!("p[{}]", self.params.len() - 1)
    }

    fn test(&mut self, t: SlotTest) -> String {
        match t {
            SlotTest::Eq(s, k, _) => {
                let k = self.param(k);
                format!("CMP_EQ::eqs(v[{}], {k})", slot(s))
            }
            SlotTest::Gt6(s) => format!("CMP_GT_6::gt(v[{}])", slot(s)),
            SlotTest::Bit0(s) => format!("CMP_EQ::eqs(v[{}] & 1, 1)", slot(s)),
            SlotTest::Core(kind, a, b) => format!(
                "k.op(OpKind::{kind:?}, v[{}], v[{}]) & 1 == 1",
                slot(a),
                slot(b)
            ),
        }
    }

    fn op(&mut self, o: Op, name: &str) {
        let line = match o {
            Op::Arith(kind, d, a, b) => format!(
                "v[{}] = k.op(OpKind::{kind:?}, v[{}], v[{}]);",
                slot(d),
                slot(a),
                slot(b)
            ),
            Op::Copy(d, a) => format!("v[{}] = v[{}];", slot(d), slot(a)),
            Op::Set(d, k, _) => {
                let k = self.param(k);
                format!("v[{}] = {k};", slot(d))
            }
            Op::Mask(d, m) => {
                let m = self.param(m);
                format!("v[{}] &= {m};", slot(d))
            }
            Op::Inc(d, m, _) => {
                let m = self.param(m);
                let d = slot(d);
                format!("v[{d}] = CounterN::next(v[{d}], {m});")
            }
            Op::Rom(d, base, c) => format!(
                "v[{}] = Rom9::read(&v[{}..], v[{}]);",
                slot(d),
                slot(base),
                slot(c)
            ),
            Op::ChangeK(d, c) => {
                format!("v[{}] = CHANGE_K::q(k.format(), v[{}]);", slot(d), slot(c))
            }
            Op::Wait(counter, target, forced, phase, _) => {
                let t = self.param(target);
                let f = self.param(forced);
                let c = slot(counter);
                format!(
                    "c[{}] += u64::from({t}.wrapping_sub(v[{c}])) + 1; v[{c}] = {f};",
                    phase as usize & 7
                )
            }
            // Folded into the block's per-phase sums.
            Op::Cycles(..) => return,
            Op::RunChild(ch, phase) => {
                format!("c[{}] += {name}_{ch}(k, p, v) + 1;", phase as usize & 7)
            }
            Op::Probe(d, t) => {
                let t = self.test(t);
                format!("v[{}] = u32::from({t});", slot(d))
            }
        };
        let _ = writeln!(self.out, "                {line}");
    }

    /// One program as a function; a child's function starts where its state slot says
    /// and returns its total cycles.
    fn program(&mut self, prog: &Program, name: &str, child: bool) {
        for (i, ch) in prog.children.iter().enumerate() {
            self.program(ch, &format!("{name}_{i}"), true);
        }
        let entry: Vec<String> = prog.state_block.iter().map(|b| b.to_string()).collect();
        let _ = writeln!(
            self.out,
            "const {}_ENTRY: [u32; {}] = [{}];\n",
            name.to_uppercase(),
            entry.len(),
            entry.join(", ")
        );
        let loops = prog
            .blocks
            .iter()
            .any(|b| !matches!(b.exit, BlockExit::Done));
        let mut_b = if loops { "let mut b" } else { "let b" };
        if child {
            let _ = writeln!(
                self.out,
                "fn {name}<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {{\n    \
                 let mut cycles = [0u64; 8];\n    \
                 let c = &mut cycles;\n    \
                 {mut_b} = {}_ENTRY[v[{}] as usize];",
                name.to_uppercase(),
                slot(prog.layout.state)
            );
        } else {
            let _ = writeln!(
                self.out,
                "pub(super) fn {name}<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {{\n    \
                 {mut_b} = {}_ENTRY[0];",
                name.to_uppercase()
            );
        }
        let done = if child {
            "return cycles.iter().sum();"
        } else {
            "return;"
        };
        // The top level's self-looping blocks skip their periodic tails (`periodic.rs`).
        let mut skips = Vec::new();
        if !child {
            for bi in 0..prog.blocks.len() {
                if let Some(shape) = super::periodic::carried(prog, bi) {
                    let slots: Vec<String> = shape.carried.iter().map(|s| s.to_string()).collect();
                    let _ = writeln!(
                        self.out,
                        "    const R{bi}: [usize; {}] = [{}];\n    \
                         let mut r{bi} = Periodic::new();",
                        slots.len(),
                        slots.join(", ")
                    );
                    skips.push((bi, shape));
                }
            }
        }
        let _ = writeln!(self.out, "    loop {{\n        match b {{");
        for (bi, blk) in prog.blocks.iter().enumerate() {
            let _ = writeln!(self.out, "            {bi} => {{");
            if let Some((_, shape)) = skips.iter().find(|(b, _)| *b == bi) {
                let t = self.param(shape.target);
                let m = self.param(shape.mask);
                let _ = writeln!(
                    self.out,
                    "                r{bi}.visit(v, c, &R{bi}, {}, {t}, {m});",
                    shape.counter
                );
            }
            for (ph, s) in phase_sums(blk).iter().enumerate() {
                if let Some(s) = *s {
                    let w = u32::try_from(s).unwrap_or_else(|_| {
                        self.overflow = true;
                        0
                    });
                    let w = self.param(w);
                    let _ = writeln!(self.out, "                c[{ph}] += u64::from({w});");
                }
            }
            for &o in &blk.ops[..blk.split] {
                self.op(o, name);
            }
            let next = match &blk.exit {
                BlockExit::Goto(n) => format!("b = {n};"),
                BlockExit::Cond(tests, d) => {
                    let mut s = String::from("b = ");
                    for &(t, n) in tests {
                        let t = self.test(t);
                        let _ = write!(s, "if {t} {{ {n} }} else ");
                    }
                    let _ = write!(s, "{{ {d} }};");
                    s
                }
                BlockExit::Done => String::new(),
            };
            if !next.is_empty() {
                let _ = writeln!(self.out, "                {next}");
            }
            for &o in &blk.ops[blk.split..] {
                self.op(o, name);
            }
            if matches!(blk.exit, BlockExit::Done) {
                let _ = writeln!(self.out, "                {done}");
            }
            let _ = writeln!(self.out, "            }}");
        }
        let _ = writeln!(
            self.out,
            "            _ => unreachable!(\"no block {{b}}\"),\n        }}\n    }}\n}}\n"
        );
    }
}

/// The kernel of `prog`'s structure and its parameters.
#[cfg(any(test, feature = "regen"))]
pub(crate) fn emit(prog: &Program) -> Option<Emitted> {
    let mut e = Emitter {
        out: String::new(),
        params: Vec::new(),
        overflow: false,
    };
    e.program(prog, "m", false);
    let body = format!(
        "/// Parameter words the kernel reads.\npub(crate) const PARAMS: usize = {};\n\n{}",
        e.params.len(),
        e.out
    );
    (!e.overflow).then_some(Emitted {
        body,
        params: e.params,
    })
}

/// The whole text of `src/unit/generated.rs`: one kernel module per program of `progs`
/// (structures that the stop rule and the shift option select).
#[cfg(any(test, feature = "regen"))]
pub(crate) fn file_text(progs: &[&Program]) -> Option<String> {
    let mut mods = String::new();
    let mut shapes = Vec::new();
    let mut arms = String::new();
    for (i, prog) in progs.iter().enumerate() {
        let e = emit(prog)?;
        let sh = shape(prog)?;
        assert_eq!(
            e.params, sh.params,
            "the kernel reads its parameters in shape's order"
        );
        let h = sh.hash;
        shapes.push(format!("k{i}::SHAPE"));
        let _ = writeln!(
            arms,
            "        {i} => match p.try_into() {{\n            \
             Ok(p) => {{ k{i}::m(k, p, v, c); true }}\n            \
             Err(_) => false,\n        }},"
        );
        let body = e.body.replace('\n', "\n    ").replace("    \n", "\n");
        let _ = write!(
            mods,
            "/// Kernel {i}.\n\
             pub(crate) mod k{i} {{\n    \
             use super::*;\n\n    \
             /// The hash of this kernel's structure (see `kernel_gen::shape`).\n    \
             pub(crate) const SHAPE: u64 = {h:#018x};\n\n    \
             {}\n}}\n\n",
            body.trim_end()
        );
    }
    Some(format!(
        "//! The thesis design's untimed model as straight-line Rust, for the native\n\
         //! Intel-conditioned arithmetics (binary32, binary16, bfloat16; see `kernel_gen.rs`).\n\
         //!\n\
         //! Generated from the design tables: do not edit. Regenerate with `cargo xtask regen`.\n\
         #![cfg_attr(rustfmt, rustfmt::skip)]\n\
         #![allow(clippy::all)]\n\n\
         use crate::arith::OpKind;\n\
         use crate::blocks::{{CHANGE_K, CMP_EQ, CMP_GT_6, CounterN, Rom9}};\n\
         use super::engine::{{Alu, SLOTS}};\n\
         use super::periodic::Periodic;\n\n\
         /// The structure of each kernel.\n\
         pub(crate) const SHAPES: [u64; {n}] = [{shapes}];\n\n\
         /// Runs kernel `kernel` from S0 to DONE, adding its cycles per phase to `c`; false\n\
         /// (and nothing run) when `p` is not that kernel's parameter table.\n\
         #[inline(never)]\n\
         pub(crate) fn run<K: Alu>(kernel: usize, k: K, p: &[u32], v: &mut [u32; SLOTS], c: &mut [u64; 8]) -> bool {{\n    \
         match kernel {{\n{arms}        _ => false,\n    }}\n\
         }}\n\n{mods}",
        n = progs.len(),
        shapes = shapes.join(", "),
    ).trim_end().to_string() + "\n")
}

/// The whole text of `src/unit/generated.rs`: one kernel per structure of [`variants`].
#[cfg(any(test, feature = "regen"))]
pub(crate) fn generated_text() -> String {
    let hws: Vec<crate::unit::Hardware> = variants()
        .iter()
        .map(|c| crate::unit::Hardware::new(c).expect("the variants are valid"))
        .collect();
    let progs: Vec<&Program> = hws.iter().map(|h| &*h.prog).collect();
    file_text(&progs).expect("the thesis programs have kernels")
}

/// The generated kernel that runs `prog` exactly (`None` when `prog` has another
/// structure or another arithmetic), with `prog`'s shape (see [`shape`]).
pub(crate) fn kernel_of(prog: &Program, sh: &Shape) -> Option<usize> {
    if prog.fast.is_none() && prog.arith.intel16().is_none() {
        return None;
    }
    super::generated::SHAPES.iter().position(|&s| s == sh.hash)
}

/// The configurations whose structures have a generated kernel, kernel `i` for
/// `variants()[i]`: the thesis's configuration under each stop rule x shift option x start
/// vector (latencies and the other parameters select no other structure; the lanes rely
/// on the first four's order).
#[cfg(any(test, feature = "regen"))]
pub(crate) fn variants() -> Vec<crate::unit::Config> {
    use crate::unit::{Config, SigmaMode, StartVector, StopRule};
    let mut v = Vec::new();
    for start_vector in [StartVector::Fixed, StartVector::Data] {
        for (stop_rule, sigma_mode) in [
            (StopRule::Relative, SigmaMode::Fixed),
            (StopRule::Absolute, SigmaMode::Fixed),
            (StopRule::Relative, SigmaMode::Trace),
            (StopRule::Absolute, SigmaMode::Trace),
        ] {
            let mut c = Config::default();
            c.params.stop_rule = stop_rule;
            c.params.sigma_mode = sigma_mode;
            c.params.start_vector = start_vector;
            v.push(c);
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::variants;
    use super::*;
    use crate::arith::{ArithConfig, Backend, Format};
    use crate::generate::{Kind, SplitMix64, neighbourhood};
    use crate::unit::{Config, Hardware, Latencies, SigmaMode, StartVector, StopRule};

    /// Each structure selects its own kernel, by the key of the program alone (that the
    /// committed kernels are current is `regen::tests::every_generated_file_is_current`'s).
    #[test]
    fn each_variant_selects_its_own_kernel() {
        for (i, c) in variants().iter().enumerate() {
            let hw = Hardware::new(c).unwrap();
            let chosen = hw.prog.kernel.as_ref().map(|k| k.0);
            assert_eq!(chosen, Some(i), "variant {i} selects kernel {chosen:?}");
        }
    }

    /// Configurations of the binary32 native Intel arithmetic that differ in every
    /// runtime value the kernel reads from its parameters.
    fn intel_configs() -> Vec<Config> {
        let mut slow = Config {
            latencies: crate::generate::other_latencies(),
            ..Config::default()
        };
        slow.params.n_max = 3;
        slow.params.stop_rule = StopRule::Absolute;
        let mut trace = Config::default();
        trace.params.sigma_mode = SigmaMode::Trace;
        trace.params.d_thr = 0.05;
        trace.params.delta = 1e-3;
        trace.params.n_max = 256;
        let mut fast = Config {
            latencies: Latencies {
                add: 1,
                sub: 1,
                mul: 1,
                div: 1,
                cmp: 1,
                sqrt: 1,
                abs: 1,
                overrides: vec![],
            },
            ..Config::default()
        };
        fast.params.ev0 = [0.0, 1.0, 0.0];
        let mut data = trace.clone();
        data.params.start_vector = StartVector::Data;
        let mut data_fixed = fast.clone();
        data_fixed.params.start_vector = StartVector::Data;
        vec![Config::default(), slow, trace, fast, data, data_fixed]
    }

    /// Runs both on the same sequence of inputs, each keeping its state between runs as
    /// an `UntimedModel` does, and compares every slot and the cycles per phase.
    fn compare_on(prog: &Program, inputs: impl Iterator<Item = [[u32; 9]; 3]>) -> usize {
        let (mut g, mut i) = (prog.new_state(), prog.new_state());
        let mut n = 0;
        for roms in inputs {
            prog.set_roms(&mut g, &roms);
            prog.set_roms(&mut i, &roms);
            let (kernel, p) = prog.kernel.as_ref().expect("a generated kernel applies");
            let _ = (kernel, p);
            let mut cg = [0u64; 8];
            assert!(prog.run_kernel(g.words_mut(), &mut cg));
            let ci = prog.run_interpreted(&mut i);
            assert_eq!(cg, ci, "cycles per phase on {roms:08x?}");
            assert!(g.words() == i.words(), "slots differ on {roms:08x?}");
            n += 1;
        }
        n
    }

    /// The generated kernel and the interpreter agree bit for bit, cycle for cycle, on
    /// generated neighbourhoods and on arbitrary bit patterns (NaNs, infinities,
    /// subnormals), under latencies and parameters other than the thesis's.
    #[test]
    fn generated_kernel_equals_interpreter() {
        for (ci, cfg) in intel_configs().iter().enumerate() {
            let hw = Hardware::new(cfg).unwrap();
            assert!(
                hw.prog.uses_generated_kernel(),
                "config {ci} keeps the interpreter"
            );
            let count = if ci == 0 { 10_000 } else { 2_000 };
            let mut rng = SplitMix64(17 + ci as u64);
            let hoods: Vec<_> = (0..count)
                .map(|i| hw.rom_words(&neighbourhood(Kind::ALL[i % 4], &mut rng).points))
                .collect();
            assert_eq!(compare_on(&hw.prog, hoods.into_iter()), count);
            let mut rng = SplitMix64(99 + ci as u64);
            let special = [
                0u32,
                0x8000_0000,
                1,
                0x807F_FFFF,
                0x7F80_0000,
                0xFF80_0000,
                0x7FC0_0001,
            ];
            let bits: Vec<[[u32; 9]; 3]> = (0..2_000)
                .map(|_| {
                    [(); 3].map(|_| {
                        [(); 9].map(|_| {
                            let r = rng.next_u64();
                            match r % 4 {
                                0 => special[(r >> 8) as usize % special.len()],
                                // Small exponents reach subnormal sums and products.
                                1 => {
                                    ((r >> 32) as u32 & 0x807F_FFFF)
                                        | (0x0080_0000 * ((r >> 20) as u32 % 3))
                                }
                                _ => (r >> 32) as u32,
                            }
                        })
                    })
                })
                .collect();
            assert_eq!(compare_on(&hw.prog, bits.into_iter()), 2_000);
        }
    }

    /// Another arithmetic keeps the interpreter: SoftFloat, or a 16-bit format without
    /// Intel's flushing.
    #[test]
    fn other_arithmetic_keeps_the_interpreter() {
        let mut half = Config {
            arith: ArithConfig {
                format: Format::Binary16,
                ..ArithConfig::default()
            },
            ..Config::default()
        };
        half.arith.conditioning.flush_subnormal_outputs = false;
        let mut cfgs = vec![half];
        // SoftFloat exists only with the `softfloat` feature.
        if cfg!(feature = "softfloat") {
            let mut soft = Config::default();
            soft.arith.backend = Backend::SoftFloat;
            cfgs.push(soft);
        }
        for cfg in cfgs {
            let hw = Hardware::new(&cfg).unwrap();
            assert!(!hw.prog.uses_generated_kernel());
        }
    }

    /// The 16-bit formats with Intel's conditioning run the same generated kernels, and
    /// agree with the interpreter bit for bit and cycle for cycle, on relative ROM
    /// coordinates (where these formats give normals) and on arbitrary 16-bit words.
    #[test]
    fn generated_kernel_equals_interpreter_in_16_bit_formats() {
        use crate::unit::RomCoordinates;
        for (ci, format) in [Format::Binary16, Format::Bfloat16].into_iter().enumerate() {
            for sigma_mode in [SigmaMode::Fixed, SigmaMode::Trace] {
                let mut cfg = Config::default();
                cfg.arith.format = format;
                cfg.params.rom_coordinates = RomCoordinates::Relative;
                cfg.params.sigma_mode = sigma_mode;
                if sigma_mode == SigmaMode::Trace {
                    cfg.params.sigma = -0.017;
                }
                let hw = Hardware::new(&cfg).unwrap();
                assert!(
                    hw.prog.uses_generated_kernel(),
                    "{format:?} keeps the interpreter"
                );
                let mut rng = SplitMix64(5 + ci as u64);
                let hoods: Vec<_> = (0..2_000)
                    .map(|i| hw.rom_words(&neighbourhood(Kind::ALL[i % 4], &mut rng).points))
                    .collect();
                assert_eq!(compare_on(&hw.prog, hoods.into_iter()), 2_000);
                let bits: Vec<[[u32; 9]; 3]> = (0..1_000)
                    .map(|_| [(); 3].map(|_| [(); 9].map(|_| rng.next_u64() as u32 & 0xFFFF)))
                    .collect();
                assert_eq!(compare_on(&hw.prog, bits.into_iter()), 1_000);
            }
        }
    }
}
