//! A lane kernel chosen, and its parameters rebuilt, from a program without emitting it.
//!
//! The lane emitter (`lanes_gen.rs`) decides a kernel's text from the program's structure
//! and from what it sees of the program's numbers: a counter's value at a test, whether a
//! constant is subnormal, whether two fixed words are equal. With each kernel it writes a
//! [`Recipe`]: the hash of the program's structure with its numbers left out, a tape of
//! [`Term`]s that computes every number the kernel reads (parameter words, cycles) from
//! the program's numbers, and every fact about them the emitter decided on. At run time
//! [`numbers`] walks the program once for its structure's hash and its numbers; a recipe
//! applies when the hash matches and every fact holds, for then the emitter would write
//! that kernel again, with the parameters the tape gives.

use std::collections::HashMap;
use std::hash::{Hash, Hasher};

use super::engine::{BlockExit, Op, Program, Slot};
use super::kernel_gen::{Fnv, lift_op, lift_test};
use super::lanes::{LaneKernel, READOUT};

/// One number of a recipe's tape, from the program's numbers or from earlier terms (by
/// their index on the tape). Words are 32 bits, cycles 64.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Term {
    /// The program's number `i`, in the order [`numbers`] reads them.
    Leaf(u32),
    /// A number the emitter fixes.
    Const(u64),
    /// `a & b` (words).
    And(u32, u32),
    /// A counter's increment (`CounterN::next`) of `a` under the mask `m`.
    Inc(u32, u32),
    /// CHANGE_K's binary32 word of the count `a`.
    // The thesis programs convert only lane counts, so no written recipe holds it.
    #[cfg_attr(not(any(test, feature = "regen")), allow(dead_code))]
    ChangeK(u32),
    /// `a + b` (cycles).
    Add(u32, u32),
    /// The cycles of a wait for target `t` from the counter word `v`: `(t - v) mod 2^32 + 1`.
    Wait(u32, u32),
    /// `(a + 1) mod 2^32`.
    Succ(u32),
    /// 1 if `a == b`, else 0.
    Eq(u32, u32),
    /// 1 if `a < b`, else 0.
    Lt(u32, u32),
    /// 1 if CMP_GT_6 holds for the word `a`, else 0.
    // As `ChangeK`: the thesis programs test only lane counts against six.
    #[cfg_attr(not(any(test, feature = "regen")), allow(dead_code))]
    Gt6(u32),
    /// 1 if the binary32 word `a` is not subnormal, else 0.
    Normal(u32),
    /// 1 if the binary32 word `a` is neither subnormal nor negative, else 0.
    NonNeg(u32),
}

#[cfg(any(test, feature = "regen"))]
impl Term {
    /// The same term reading `f(i)` for each earlier term `i` it reads.
    pub(crate) fn map(self, mut f: impl FnMut(u32) -> u32) -> Term {
        match self {
            t @ (Term::Leaf(_) | Term::Const(_)) => t,
            Term::ChangeK(a) => Term::ChangeK(f(a)),
            Term::Succ(a) => Term::Succ(f(a)),
            Term::Gt6(a) => Term::Gt6(f(a)),
            Term::Normal(a) => Term::Normal(f(a)),
            Term::NonNeg(a) => Term::NonNeg(f(a)),
            Term::And(a, b) => Term::And(f(a), f(b)),
            Term::Inc(a, b) => Term::Inc(f(a), f(b)),
            Term::Add(a, b) => Term::Add(f(a), f(b)),
            Term::Wait(a, b) => Term::Wait(f(a), f(b)),
            Term::Eq(a, b) => Term::Eq(f(a), f(b)),
            Term::Lt(a, b) => Term::Lt(f(a), f(b)),
        }
    }

    /// The earlier terms this one reads.
    pub(crate) fn operands(self) -> Vec<u32> {
        let mut v = Vec::new();
        self.map(|i| {
            v.push(i);
            i
        });
        v
    }
}

/// What the emitter's tests read of a binary32 word: (not subnormal, not negative either).
pub(crate) fn class(w: u32) -> (bool, bool) {
    let subnormal = w & 0x7F80_0000 == 0 && w & 0x007F_FFFF != 0;
    (!subnormal, !subnormal && w >> 31 == 0)
}

/// The value of term `t` with the tape's values so far and the program's numbers.
pub(crate) fn value(t: Term, vals: &[u64], leaves: &[u64]) -> u64 {
    let v = |i: u32| vals[i as usize];
    let w = |i: u32| vals[i as usize] as u32;
    match t {
        Term::Leaf(i) => leaves[i as usize],
        Term::Const(k) => k,
        Term::And(a, b) => u64::from(w(a) & w(b)),
        Term::Inc(a, m) => u64::from(crate::blocks::CounterN::next(w(a), w(m))),
        Term::ChangeK(a) => u64::from(crate::blocks::CHANGE_K::q(
            crate::arith::Format::Binary32,
            w(a),
        )),
        Term::Add(a, b) => v(a).wrapping_add(v(b)),
        Term::Wait(t, c) => u64::from(w(t).wrapping_sub(w(c))) + 1,
        Term::Succ(a) => u64::from(w(a).wrapping_add(1)),
        Term::Eq(a, b) => u64::from(v(a) == v(b)),
        Term::Lt(a, b) => u64::from(v(a) < v(b)),
        Term::Gt6(a) => u64::from(crate::blocks::CMP_GT_6::gt(w(a))),
        Term::Normal(a) => u64::from(class(w(a)).0),
        Term::NonNeg(a) => u64::from(class(w(a)).1),
    }
}

/// How one lane kernel is chosen and fed (written by `lanes_gen.rs`, see the module).
pub(crate) struct Recipe {
    /// The hash of the program's structure ([`numbers`]).
    pub(crate) shape: u64,
    /// Which emitted kernel.
    pub(crate) kernel: usize,
    pub(crate) tape: &'static [Term],
    /// Terms and the values the emitter saw them take.
    pub(crate) facts: &'static [(u32, u64)],
    /// The terms of the parameter words, in the kernel's order.
    pub(crate) params: &'static [u32],
    /// The terms of the iteration's cycles (see [`LaneKernel`]).
    pub(crate) first: [u32; 8],
    pub(crate) trip: [u32; 8],
    pub(crate) exit: [u32; 8],
}

impl Recipe {
    /// The kernel with the program's numbers `leaves`, when every fact holds.
    fn apply(&self, leaves: &[u64], nan: u32) -> Option<LaneKernel> {
        let mut vals = Vec::with_capacity(self.tape.len());
        for &t in self.tape {
            if matches!(t, Term::Leaf(i) if i as usize >= leaves.len()) {
                return None;
            }
            vals.push(value(t, &vals, leaves));
        }
        if self.facts.iter().any(|&(t, v)| vals[t as usize] != v) {
            return None;
        }
        let cycles = |ts: [u32; 8]| ts.map(|t| vals[t as usize]);
        Some(LaneKernel {
            kernel: self.kernel,
            params: self
                .params
                .iter()
                .map(|&t| super::lanes::param(vals[t as usize] as u32))
                .collect(),
            first: cycles(self.first),
            trip: cycles(self.trip),
            exit: cycles(self.exit),
            nan,
        })
    }
}

/// Where a number stands in a program, for the emitter: the address of the operation,
/// test, block or stored word that holds it, and which of its numbers it is.
pub(crate) type Places = HashMap<(usize, u8), u32>;

/// The field of a block's cycles of phase `p` in [`Places`].
pub(crate) const PHASE_FIELD: u8 = 16;

fn at<T>(x: &T) -> usize {
    std::ptr::from_ref(x) as usize
}

/// The hash of `prog`'s structure as the lane emitter reads it (with the slots `readout`
/// and `waits` it is given), and the program's numbers: stored words, counter masks, wait
/// targets and forced words, comparator constants, each block's cycles per phase.
/// `places`, when given, learns where each number stands.
pub(crate) fn numbers(
    prog: &Program,
    readout: [Slot; READOUT],
    waits: &[Slot],
    mut places: Option<&mut Places>,
) -> (u64, Vec<u64>) {
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    let mut leaves = Vec::new();
    (readout, waits, prog.fast.is_some()).hash(&mut h);
    walk(prog, &mut h, &mut leaves, &mut places);
    (h.finish(), leaves)
}

fn walk(prog: &Program, h: &mut Fnv, leaves: &mut Vec<u64>, places: &mut Option<&mut Places>) {
    let mut place = |x: usize, field: u8, n: usize| {
        if let Some(p) = places.as_deref_mut() {
            p.insert((x, field), n as u32);
        }
    };
    (&prog.state_block, &prog.layout).hash(h);
    for iw in prog.init_words() {
        iw.0.hash(h);
        place(at(iw), 0, leaves.len());
        leaves.push(u64::from(iw.1));
    }
    prog.blocks.len().hash(h);
    let mut words = Vec::new();
    for blk in &prog.blocks {
        let mut sums = [None::<u64>; 8];
        for o in &blk.ops {
            if let Op::Cycles(p, n) = *o {
                *sums[p as usize & 7].get_or_insert(0) += u64::from(n);
            }
        }
        for (p, s) in sums.iter().enumerate() {
            if let Some(s) = *s {
                p.hash(h);
                place(at(blk), PHASE_FIELD + p as u8, leaves.len());
                leaves.push(s);
            }
        }
        blk.split.hash(h);
        for o in &blk.ops {
            words.clear();
            // A cycles operation as a mark: where it stands decides the emitted split.
            lift_op(*o, &mut words).hash(h);
            for (j, &w) in words.iter().enumerate() {
                place(at(o), j as u8, leaves.len());
                leaves.push(u64::from(w));
            }
        }
        match &blk.exit {
            BlockExit::Cond(tests, d) => {
                (tests.len(), d).hash(h);
                for tn in tests {
                    words.clear();
                    (lift_test(tn.0, &mut words), tn.1).hash(h);
                    for &w in &words {
                        place(at(tn), 0, leaves.len());
                        leaves.push(u64::from(w));
                    }
                }
            }
            e => e.hash(h),
        }
    }
    prog.children.len().hash(h);
    for ch in &prog.children {
        walk(ch, h, leaves, places);
    }
}

/// The lane kernel that runs `prog` exactly, or `None` when no emitted kernel has its
/// structure and the facts its emitter decided on, or its arithmetic is another.
pub(crate) fn lane_kernel(
    prog: &Program,
    readout: [Slot; READOUT],
    waits: &[Slot],
    nan: u32,
) -> Option<LaneKernel> {
    prog.fast?;
    let (shape, leaves) = numbers(prog, readout, waits, None);
    super::generated_lanes::RECIPES
        .iter()
        .filter(|r| r.shape == shape)
        .find_map(|r| r.apply(&leaves, nan))
}
