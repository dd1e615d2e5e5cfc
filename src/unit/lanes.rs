//! The untimed model of the thesis design, several neighbourhoods at a time.
//!
//! The lane kernels in `generated_lanes.rs` are emitted from the compiled untimed program
//! by `lanes_gen.rs`: the same operations on the same operands in the same order as the
//! state machine (and `generated.rs`, one neighbourhood at a time), on several lanes at
//! once (four through the setup, sixteen through the iteration), so that the compiler can
//! keep each IP core's work in vector registers. This file holds what every lane kernel
//! shares: the lane words and their operations, the records the setup leaves for the
//! iteration, and the driver that feeds lanes and reads the status out. It applies where
//! the emitter finds the program's shape and the arithmetic is binary32, native, Intel
//! conditioning; `tests/unit_lanes.rs` checks it against the state-by-state model bit for
//! bit and cycle for cycle.
//!
//! Data-dependent control becomes lane masks: a branch of the setup (the distance test,
//! too few points, the start vector's choice) runs both ways on every lane and selects;
//! the iteration runs every lane until it stops, then refills the lane with the next
//! neighbourhood, so lanes that need many iterations do not hold the others back.
//!
//! Conditioning. Every operand of every core is either a core's result or a constant or
//! ROM word, so flushing each result and each constant once (rather than both operands of
//! every operation) gives the same bits; a sum of two words that are zero or normal and not
//! negative, a square root and an absolute value need no flush. The NaN pattern is never
//! observed inside the unit: a core's result is a NaN whatever NaN came in, comparators
//! answer false for any NaN, and an absolute value only clears the sign. So the canonical
//! NaN is written into the normal's words alone, and the lanes may carry whatever NaN the
//! processor makes. The iteration runs without flushing at all wherever a guard proves
//! that nothing could have been flushed (see [`PLAIN_FLOOR`]).

use super::engine::Program;
use super::{Cycles, Output};
use crate::arith::Format;
use wide::bytemuck::{cast, cast_slice, cast_slice_mut};
use wide::{f32x4, u32x4};

/// Neighbourhoods in flight through the iteration.
pub(crate) const LANES: usize = 16;

/// Neighbourhoods set up at once: fewer than in the iteration, whose dependent chain of
/// square root and divisions needs more lanes to hide, while the setup's six running sums
/// and centroid fill the vector registers already at four.
pub(crate) const SETUP_LANES: usize = 4;

/// Most words a neighbourhood carries into the iteration.
pub(crate) const MAX_CARRIED: usize = 16;

/// The words a status is read from, in this order: K_CNT, N_CNT, the determinant
/// register, NX, NY, NZ and the stop decision the probe recorded.
pub(crate) const READOUT: usize = 7;

/// 2^-102: the guard of a plain iteration.
///
/// A step in plain IEEE arithmetic gives the cores' flushed bits whenever none of its
/// results is subnormal, since flushing then changes nothing (every operand is a flushed
/// word or a result). The emitted plain step checks that every product and quotient, and
/// every sum or difference of an operand not known to be a multiple of 2^-125, is zero or
/// at least 2^-102 in magnitude (or not a number at all); then no result is subnormal:
/// - every binary32 number of at least 2^-102 is a multiple of 2^-125, and a sum or
///   difference of two multiples of 2^-125 is zero or a multiple of 2^-125 that is exactly
///   representable or rounds to one (a multiple below 2^-101 has at most 24 significant
///   bits); so unchecked sums are zero or at least 2^-125, and not subnormal;
/// - a square root of a word that is not subnormal is zero, at least 2^-63 or a NaN, and
///   an absolute value keeps the magnitude.
///
/// Many products are checked together rather than each: a product `a * b` is zero or at
/// least |a| |b| rounded, so products whose first factors have a least magnitude `ka`
/// and whose others `kb` (the invariant ones counted through their least non-zero
/// magnitude, carried as a word of its own) are all zero or at least `ka * kb` rounded,
/// which the step checks once (`Gen::factor` in `lanes_gen.rs`).
///
/// A lane that fails the check sends the whole step to the flushing arithmetic, which
/// costs time, not exactness.
pub(crate) const PLAIN_FLOOR: f32 = f32::from_bits((127 - 102) << 23);

/// A parameter word of an emitted kernel, in every lane of a vector register: broadcast
/// once when the kernel is made, so that the emitted code loads it (often as an operand of
/// the instruction that reads it) instead of broadcasting it where it is read.
pub(crate) type Param = f32x4;

/// `w` as a [`Param`].
pub(crate) fn param(w: u32) -> Param {
    cast(u32x4::splat(w))
}

/// One binary32 word per lane, or one control word per lane, or a mask (all ones or all
/// zeros per lane): a bus the width of the lanes, `K` vector registers of four lanes each
/// (so that every lane operation is a vector instruction, however long the emitted code
/// is). The words' integer uses reinterpret the bits, which costs nothing there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct W<const K: usize>(pub(crate) [f32x4; K]);

impl<const K: usize> Default for W<K> {
    fn default() -> Self {
        Self::zero()
    }
}

/// The setup's lanes.
pub(crate) type Setup = W<{ SETUP_LANES / 4 }>;

/// The iteration's lanes.
pub(crate) type Iter = W<{ LANES / 4 }>;

#[inline(always)]
fn f(x: u32) -> f32 {
    f32::from_bits(x)
}

#[inline(always)]
fn u(x: f32x4) -> u32x4 {
    cast(x)
}

#[inline(always)]
fn fv(x: u32x4) -> f32x4 {
    cast(x)
}

impl<const K: usize> W<K> {
    #[inline(always)]
    pub(crate) fn zero() -> Self {
        W([f32x4::splat(0.0); K])
    }

    /// A parameter word in every lane.
    #[inline(always)]
    pub(crate) fn of(x: Param) -> Self {
        W([x; K])
    }

    #[inline(always)]
    pub(crate) fn splat(x: u32) -> Self {
        W([f32x4::splat(f(x)); K])
    }

    /// Lane `l`'s word.
    #[inline(always)]
    pub(crate) fn word(&self, l: usize) -> u32 {
        cast_slice::<f32x4, u32>(&self.0)[l]
    }

    /// Sets lane `l`'s word (one word written, not its register).
    #[inline(always)]
    pub(crate) fn set_word(&mut self, l: usize, w: u32) {
        cast_slice_mut::<f32x4, u32>(&mut self.0)[l] = w;
    }

    #[inline(always)]
    fn fmap(self, g: impl Fn(f32x4) -> f32x4) -> Self {
        W(self.0.map(g))
    }

    #[inline(always)]
    fn fzip(self, o: Self, g: impl Fn(f32x4, f32x4) -> f32x4) -> Self {
        W(std::array::from_fn(|c| g(self.0[c], o.0[c])))
    }

    #[inline(always)]
    fn umap(self, g: impl Fn(u32x4) -> u32x4) -> Self {
        W(self.0.map(|x| fv(g(u(x)))))
    }

    /// Lane by lane on the words (for the rare operations with no vector form).
    #[inline(always)]
    fn lanes(self, g: impl Fn(u32) -> u32) -> Self {
        self.umap(|x| u32x4::from(x.to_array().map(&g)))
    }

    /// IEEE sum, without the cores' flush.
    #[inline(always)]
    pub(crate) fn fadd(self, o: Self) -> Self {
        self.fzip(o, |a, b| a + b)
    }

    /// IEEE difference, without the cores' flush.
    #[inline(always)]
    pub(crate) fn fsub(self, o: Self) -> Self {
        self.fzip(o, |a, b| a - b)
    }

    /// IEEE product, without the cores' flush.
    #[inline(always)]
    pub(crate) fn fmul(self, o: Self) -> Self {
        self.fzip(o, |a, b| a * b)
    }

    /// IEEE quotient, without the cores' flush.
    #[inline(always)]
    pub(crate) fn fdiv(self, o: Self) -> Self {
        self.fzip(o, |a, b| a / b)
    }

    /// A binary32 subnormal becomes a zero of its sign (the Intel cores' flush). (Written
    /// as a magnitude compare, false for NaNs, and a mask: four vector operations.)
    #[inline(always)]
    pub(crate) fn fl(self) -> Self {
        let min = f32x4::splat(f32::MIN_POSITIVE);
        let magnitude = f32x4::splat(f(0x7FFF_FFFF));
        self.fmap(|x| x & !(x.abs().simd_lt(min) & magnitude))
    }

    /// ALT_FP_SQRT: the root of a word that is not subnormal is not subnormal.
    #[inline(always)]
    pub(crate) fn sqrt(self) -> Self {
        self.fmap(f32x4::sqrt)
    }

    /// ALT_FP_ABS: the sign bit cleared.
    #[inline(always)]
    pub(crate) fn abs(self) -> Self {
        self.fmap(f32x4::abs)
    }

    /// ALT_FP_COMPARE's `<`, as a mask.
    #[inline(always)]
    pub(crate) fn lt(self, o: Self) -> Self {
        self.fzip(o, |a, b| a.simd_lt(b))
    }

    /// ALT_FP_COMPARE's `<=`, as a mask.
    #[inline(always)]
    pub(crate) fn le(self, o: Self) -> Self {
        self.fzip(o, |a, b| a.simd_le(b))
    }

    /// A mask as the comparator's word: 1 or 0.
    #[inline(always)]
    pub(crate) fn bit(self) -> Self {
        self.umap(|x| x & u32x4::splat(1))
    }

    /// Bit 0 as a mask (what the emitter writes for a test of a register bit that no
    /// comparator of the lanes wrote; the thesis's programs have none).
    #[allow(dead_code)]
    #[inline(always)]
    pub(crate) fn odd(self) -> Self {
        let one = u32x4::splat(1);
        self.umap(|x| (x & one).simd_eq(one))
    }

    /// `== k` as a mask.
    #[inline(always)]
    pub(crate) fn eq_k(self, k: Param) -> Self {
        self.umap(|x| x.simd_eq(u(k)))
    }

    /// CMP_GT_6 as a mask.
    #[inline(always)]
    pub(crate) fn gt6(self) -> Self {
        self.lanes(|x| 0u32.wrapping_sub(u32::from(crate::blocks::CMP_GT_6::gt(x))))
    }

    #[inline(always)]
    pub(crate) fn and(self, o: Self) -> Self {
        self.fzip(o, |a, b| a & b)
    }

    #[inline(always)]
    pub(crate) fn or(self, o: Self) -> Self {
        self.fzip(o, |a, b| a | b)
    }

    /// `self & !o`.
    #[inline(always)]
    pub(crate) fn andnot(self, o: Self) -> Self {
        self.fzip(o, |a, b| a & !b)
    }

    /// `a` where `m` is set, `b` elsewhere.
    #[inline(always)]
    pub(crate) fn select(m: Self, a: Self, b: Self) -> Self {
        W(std::array::from_fn(|c| m.0[c].bitselect(a.0[c], b.0[c])))
    }

    /// A counter's register masked to its width.
    #[inline(always)]
    pub(crate) fn and_k(self, k: Param) -> Self {
        self.umap(|x| x & u(k))
    }

    /// A counter counting: [`CounterN::next`](crate::blocks::CounterN::next) in every lane
    /// (`lane_words_count_as_the_counter_does` checks it).
    #[inline(always)]
    pub(crate) fn inc(self, m: Param) -> Self {
        self.umap(|x| (x + u32x4::splat(1)) & u(m))
    }

    /// Cycles counting: `k` more.
    #[inline(always)]
    pub(crate) fn addk(self, k: Param) -> Self {
        self.umap(|x| x + u(k))
    }

    /// Cycles counting a wait state entered with counter `v`: up to the target, and the
    /// cycle that sees it (`t`: the target plus one).
    #[inline(always)]
    pub(crate) fn add_wait(self, t: Param, v: Self) -> Self {
        W(std::array::from_fn(|c| {
            fv(u(self.0[c]) + (u(t) - u(v.0[c])))
        }))
    }

    /// The guard's running least magnitude with `r`'s, where a zero passes: the magnitude
    /// one unit in the last place less, as bits, is a NaN for a zero, which the minimum
    /// passes over on x86 (elsewhere it may make the least a NaN, which sends the step to
    /// the flushing arithmetic: time, not exactness). Any other word counts one unit
    /// smaller than it is, which can only make the guard stricter.
    #[inline(always)]
    pub(crate) fn min_nonzero(self, r: Self) -> Self {
        let one = u32x4::splat(1);
        self.fzip(r, |g, x| fv(u(x.abs()) - one).fast_min(g))
    }

    /// The guard's running least magnitude with `r`'s. A NaN either leaves it as it was
    /// or makes it a NaN, depending on the processor; both are safe, since a NaN needs
    /// no check and a NaN least fails [`Self::floor_ok`].
    #[inline(always)]
    pub(crate) fn min_abs(self, r: Self) -> Self {
        self.fzip(r, |g, x| x.abs().fast_min(g))
    }

    /// The guard's running least magnitude with `r`'s, for a word known not to be
    /// negative (a square, a magnitude): the word itself. A NaN is passed over on x86, as
    /// in [`Self::min_abs`].
    #[inline(always)]
    pub(crate) fn min_nonneg(self, r: Self) -> Self {
        self.fzip(r, |g, x| x.fast_min(g))
    }

    /// The start of a running least magnitude: infinity.
    #[inline(always)]
    pub(crate) fn unbounded() -> Self {
        Self::splat(f32::INFINITY.to_bits())
    }

    /// The lanes whose running least magnitude reaches [`PLAIN_FLOOR`].
    #[inline(always)]
    pub(crate) fn floor_ok(self) -> Self {
        let floor = f32x4::splat(PLAIN_FLOOR);
        self.fmap(|g| g.simd_ge(floor))
    }

    fn all(self) -> bool {
        self.0.iter().all(|&m| u(m).simd_eq(u32x4::splat(0)).none())
    }

    fn none(self) -> bool {
        self.0.iter().all(|&m| u(m).simd_eq(u32x4::splat(0)).all())
    }
}

/// What the setup leaves for the four neighbourhoods of one chunk, a word per lane, so
/// that the setup stores whole vectors and the iteration reads the lane it needs.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Records {
    /// The lanes that reached DONE in the setup (too few points): no iteration.
    pub(crate) finished: Setup,
    /// The lanes with a ROM word that is a NaN or an infinity.
    pub(crate) bad: Setup,
    /// Cycles per phase so far (the emitter proves that they fit 32 bits).
    pub(crate) cycles: [Setup; 8],
    /// The words the iteration starts from.
    pub(crate) carried: [Setup; MAX_CARRIED],
    /// The status words as the setup left them.
    pub(crate) readout: [Setup; READOUT],
}

impl Default for Records {
    fn default() -> Self {
        let z = Setup::zero();
        Records {
            finished: z,
            bad: z,
            cycles: [z; 8],
            carried: [z; MAX_CARRIED],
            readout: [z; READOUT],
        }
    }
}

/// One iteration of every lane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Step<N, E> {
    /// The carried words a trip changes ([`Shape::CHANGED`]) for the next iteration; the
    /// others stay where they are, so that a step stores only what it changes.
    pub(crate) n: N,
    /// The lanes that stop.
    pub(crate) done: Iter,
    /// The lanes whose plain step is exact (all ones from a flushing step).
    pub(crate) ok: Iter,
    /// What the exit's operations read.
    pub(crate) e: E,
}

/// Lane words of a width one kernel chooses (arrays of [`Iter`]), so that the iteration
/// carries no more words than its kernel needs.
pub(crate) trait Words: Copy + Default + AsRef<[Iter]> + AsMut<[Iter]> {}

impl<T: Copy + Default + AsRef<[Iter]> + AsMut<[Iter]>> Words for T {}

/// One emitted lane kernel (see `lanes_gen.rs`).
pub(crate) trait Shape {
    /// The status words the iteration computes (the others are the setup's).
    const FROM_LOOP: [bool; READOUT];
    /// The words a trip carries.
    type S: Words;
    /// The carried words a trip changes, and which they are.
    type N: Words;
    const CHANGED: &'static [usize];
    /// The carried word that holds the least non-zero magnitude of the invariant carried
    /// words (the guard's bound of their products), and those words.
    #[cfg_attr(not(test), allow(dead_code))]
    const BOUND: Option<(usize, &'static [usize])>;
    /// The words the exit's operations read.
    type E: Words;
    /// Centroid, distance test, covariance, shift and inverse, on ROM words already
    /// flushed, ROMx then ROMy then ROMz.
    fn setup(p: &[Param], rom: &[Setup; 27], r: &mut Records);
    /// One iteration in plain IEEE arithmetic, with its guard.
    fn step_plain(p: &[Param], s: &Self::S) -> Step<Self::N, Self::E>;
    /// One iteration with the cores' flush.
    fn step_flush(p: &[Param], s: &Self::S) -> Step<Self::N, Self::E>;
    /// The exit's operations: the status words the iteration computes.
    fn finish(p: &[Param], e: &Self::E) -> [Iter; READOUT];
}

/// One step's words, whatever the kernel's widths.
#[cfg(test)]
pub(crate) struct StepWords {
    pub(crate) s: Vec<Iter>,
    pub(crate) done: Iter,
    pub(crate) ok: Iter,
    pub(crate) e: Vec<Iter>,
}

/// One step of `K` (flushing or plain) from the first carried words of `s`.
#[cfg(test)]
pub(crate) fn step_words<K: Shape>(flush: bool, p: &[Param], s: &[Iter]) -> StepWords {
    let mut st = K::S::default();
    let n = st.as_ref().len();
    st.as_mut().copy_from_slice(&s[..n]);
    // The bound word as the setup leaves it.
    if let Some((b, inv)) = K::BOUND {
        let w = st.as_ref();
        st.as_mut()[b] = inv
            .iter()
            .fold(Iter::unbounded(), |g, &j| g.min_nonzero(w[j]));
    }
    let r = if flush {
        K::step_flush(p, &st)
    } else {
        K::step_plain(p, &st)
    };
    commit::<K>(&mut st, &r.n);
    StepWords {
        s: st.as_ref().to_vec(),
        done: r.done,
        ok: r.ok,
        e: r.e.as_ref().to_vec(),
    }
}

/// What a lane kernel's `lift` computes from a program's lifted numbers: its parameter
/// words and its iteration's cycles (see [`LaneKernel`]).
pub(crate) struct Lifted {
    pub(crate) params: Vec<u32>,
    pub(crate) first: [u64; 8],
    pub(crate) trip: [u64; 8],
    pub(crate) exit: [u64; 8],
}

/// The lane kernel that runs `prog` exactly, chosen as the straight-line kernel is: by the
/// key of the program's structure, its parameters and cycles computed from the program's
/// lifted numbers by the kernel's own `lift`; `None` for another structure or another
/// arithmetic than binary32's native Intel-conditioned one. `nan` is the output
/// registers' NaN.
pub(crate) fn lane_kernel(prog: &Program, nan: u32) -> Option<LaneKernel> {
    prog.fast?;
    let key = prog.key?;
    let kernel = super::generated_lanes::SHAPES
        .iter()
        .position(|&s| s == key)?;
    let l = super::generated_lanes::lift(kernel, prog.lifted.as_deref()?)?;
    Some(LaneKernel {
        kernel,
        params: l.params.into_iter().map(param).collect(),
        first: l.first,
        trip: l.trip,
        exit: l.exit,
        nan,
    })
}

/// The lane words' method that performs a core of `kind` (before the cores' flush, see
/// [`W::fl`]): the one name the lane emitter writes for each kind.
#[cfg(any(test, feature = "regen"))]
pub(crate) fn method(kind: crate::arith::OpKind) -> &'static str {
    use crate::arith::OpKind;
    match kind {
        OpKind::Add => "fadd",
        OpKind::Sub => "fsub",
        OpKind::Mul => "fmul",
        OpKind::Div => "fdiv",
        OpKind::Sqrt => "sqrt",
        OpKind::Abs => "abs",
        OpKind::Lt => "lt",
        OpKind::Le => "le",
    }
}

/// A lane kernel with its configuration's words.
#[derive(Clone, Debug)]
pub(crate) struct LaneKernel {
    /// Which emitted kernel.
    pub(crate) kernel: usize,
    /// Its parameter words (`p[i]` in the emitted code).
    pub(crate) params: std::sync::Arc<[Param]>,
    /// Cycles per phase of the first iteration beyond what the setup counted.
    pub(crate) first: [u64; 8],
    /// Cycles per phase of every further iteration.
    pub(crate) trip: [u64; 8],
    /// Cycles per phase of the exit.
    pub(crate) exit: [u64; 8],
    /// Canonical NaN of the output registers.
    pub(crate) nan: u32,
}

impl LaneKernel {
    /// Runs every neighbourhood of `hoods`, writing `out[i]` for `hoods[i]`.
    pub(crate) fn run(&self, hoods: &[[[f32; 3]; 9]], out: &mut [Output], recs: &mut Vec<Records>) {
        assert_eq!(hoods.len(), out.len());
        super::generated_lanes::run(self, hoods, out, recs);
    }

    /// The output of a neighbourhood from its status words.
    fn output(&self, bad: bool, readout: [u32; READOUT], phases: [u64; 8]) -> Output {
        let nan = |b: u32| {
            if b & 0x7FFF_FFFF > 0x7F80_0000 {
                self.nan
            } else {
                b
            }
        };
        let normal_bits = [nan(readout[3]), nan(readout[4]), nan(readout[5])];
        let (status, k, iterations) = super::readout_status(
            Format::Binary32,
            bad,
            readout[0],
            readout[1],
            readout[2],
            normal_bits,
            readout[6] & 1 == 1,
        );
        Output {
            normal_bits,
            k,
            iterations,
            status,
            cycles: Cycles {
                total: phases.iter().sum(),
                phases,
            },
            format: Format::Binary32,
        }
    }
}

/// Runs `K` on every neighbourhood (the body of [`LaneKernel::run`] for one kernel).
pub(crate) fn drive<K: Shape>(
    lk: &LaneKernel,
    hoods: &[[[f32; 3]; 9]],
    out: &mut [Output],
    recs: &mut Vec<Records>,
) {
    let p = &lk.params[..];
    // The setup writes every record whole: the ones kept from the last call need no
    // clearing.
    recs.resize(hoods.len().div_ceil(SETUP_LANES), Records::default());
    for (chunk, r) in hoods.chunks(SETUP_LANES).zip(recs.iter_mut()) {
        let (rom, bad) = load(chunk);
        K::setup(p, &rom, r);
        r.bad = bad;
    }
    let lane = |i: usize| (&recs[i / SETUP_LANES], i % SETUP_LANES);
    for (i, o) in out.iter_mut().enumerate() {
        let (r, l) = lane(i);
        if r.finished.word(l) != 0 {
            *o = lk.output(
                r.bad.word(l) != 0,
                r.readout.map(|w| w.word(l)),
                r.cycles.map(|c| u64::from(c.word(l))),
            );
        }
    }
    let mut queue = (0..hoods.len()).filter(|&i| {
        let (r, l) = lane(i);
        r.finished.word(l) == 0
    });
    iterate::<K>(lk, recs, out, &mut queue);
}

/// ROMx, ROMy, ROMz of up to four neighbourhoods, flushed as every core flushes its
/// operands (a short chunk repeats its first neighbourhood in the idle lanes), and
/// the lanes with a ROM word that is a NaN or an infinity. Each lane's 27 words are read four at a
/// time and transposed in registers (word j of the neighbourhood is coordinate j % 3 of
/// point j / 3).
#[inline(always)]
fn load(chunk: &[[[f32; 3]; 9]]) -> ([Setup; 27], Setup) {
    const N: usize = SETUP_LANES;
    let words: [&[f32]; N] =
        std::array::from_fn(|l| chunk.get(l).unwrap_or(&chunk[0]).as_flattened());
    let mut rom = [Setup::zero(); 27];
    for q in 0..7 {
        let four = |w: &[f32]| {
            wide::f32x4::from(std::array::from_fn(|m| {
                w.get(4 * q + m).copied().unwrap_or(0.0)
            }))
        };
        let t = wide::f32x4::transpose(words.map(four));
        for (m, v) in t.into_iter().enumerate().take(27 - 4 * q) {
            let j = 4 * q + m;
            rom[9 * (j % 3) + j / 3] = W([v]);
        }
    }
    // Exponent all ones: what `non_finite` tests, on every lane at once.
    let inf = u32x4::splat(f32::INFINITY.to_bits());
    let bad = rom
        .iter()
        .fold(u32x4::splat(0), |b, w| b | (u(w.0[0]) & inf).simd_eq(inf));
    (rom.map(W::fl), W([fv(bad)]))
}

/// The iteration of every neighbourhood `queue` yields, sixteen at a time, each lane taking
/// the next one as its own stops.
#[inline(never)]
fn iterate<K: Shape>(
    lk: &LaneKernel,
    recs: &[Records],
    out: &mut [Output],
    queue: &mut impl Iterator<Item = usize>,
) {
    let p = &lk.params[..];
    let mut s = K::S::default();
    // Per lane: the neighbourhood (none when idle) and the step it started at; the steps
    // run so far; cycles per phase of a run of one trip beyond its setup.
    let mut who = [usize::MAX; LANES];
    let mut started = [0u64; LANES];
    let mut steps = 0u64;
    let once: [u64; 8] = std::array::from_fn(|q| lk.first[q] + lk.exit[q]);
    let mut live = Iter::zero();
    let mut load = |l: usize, s: &mut K::S, live: &mut Iter| {
        let Some(i) = queue.next() else {
            live.set_word(l, 0);
            return usize::MAX;
        };
        let (r, m) = (&recs[i / SETUP_LANES], i % SETUP_LANES);
        for (w, v) in s.as_mut().iter_mut().zip(&r.carried) {
            w.set_word(l, v.word(m));
        }
        live.set_word(l, !0);
        i
    };
    for (l, w) in who.iter_mut().enumerate() {
        *w = load(l, &mut s, &mut live);
    }
    while !live.none() {
        // Plain IEEE arithmetic first; where it may have met a subnormal, the cores'
        // flushing arithmetic instead (see `PLAIN_FLOOR`).
        let mut st = K::step_plain(p, &s);
        if !st.ok.or(Iter::splat(!0).andnot(live)).all() {
            st = step_flush::<K>(p, &s);
        }
        commit::<K>(&mut s, &st.n);
        steps += 1;
        let done = st.done.and(live);
        if done.none() {
            continue;
        }
        let fin = K::finish(p, &st.e);
        for l in 0..LANES {
            if done.word(l) == 0 {
                continue;
            }
            let i = who[l];
            let (r, m) = (&recs[i / SETUP_LANES], i % SETUP_LANES);
            let readout = std::array::from_fn(|j| {
                if K::FROM_LOOP[j] {
                    fin[j].word(l)
                } else {
                    r.readout[j].word(m)
                }
            });
            let n = steps - started[l] - 1;
            let phases =
                std::array::from_fn(|q| u64::from(r.cycles[q].word(m)) + once[q] + n * lk.trip[q]);
            out[i] = lk.output(r.bad.word(m) != 0, readout, phases);
            who[l] = load(l, &mut s, &mut live);
            started[l] = steps;
        }
    }
}

/// [`Shape::step_flush`] out of line, so that the plain arithmetic it rarely replaces
/// keeps its registers.
#[cold]
#[inline(never)]
fn step_flush<K: Shape>(p: &[Param], s: &K::S) -> Step<K::N, K::E> {
    K::step_flush(p, s)
}

/// The carried words after a step: `s` with the words the trip changed.
#[inline(always)]
fn commit<K: Shape>(s: &mut K::S, n: &K::N) {
    for (w, &j) in n.as_ref().iter().zip(K::CHANGED) {
        s.as_mut()[j] = *w;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::SplitMix64;
    use crate::unit::{Config, Hardware, StopRule};

    /// The lanes' counter increment is the counter's own, wrapping included.
    #[test]
    fn lane_words_count_as_the_counter_does() {
        let words = [0, 1, 6, 7, 8, 15, 254, 255, 0x7FFF_FFFF, u32::MAX];
        for mask in [0x7, 0xF, 0x1F, 0xFF, 0x7FFF_FFFF] {
            for w in words.chunks(4) {
                let mut l = W::<1>::zero();
                for (i, &x) in w.iter().enumerate() {
                    l.set_word(i, x);
                }
                let n = l.inc(param(mask));
                for (i, &x) in w.iter().enumerate() {
                    assert_eq!(n.word(i), crate::blocks::CounterN::next(x, mask));
                }
            }
        }
    }

    /// A flushed binary32 word of random sign and mantissa whose magnitude lies between
    /// 2^lo and 2^hi, or (one time in `zeros`) zero.
    fn word(rng: &mut SplitMix64, (lo, hi): (i32, i32), zeros: u64) -> u32 {
        let r = rng.next_u64();
        if r.is_multiple_of(zeros) {
            return 0;
        }
        let e = lo + ((r >> 8) % (hi - lo + 1) as u64) as i32;
        let m = 1.0 + (r >> 32) as f32 / 2f32.powi(32);
        let v = m * 2f32.powi(e.max(-126)) * 2f32.powi((e + 126).min(0));
        W::<1>([f32x4::splat(if r & 16 == 0 { v } else { -v })])
            .fl()
            .word(0)
    }

    /// Every lane whose plain iteration differs from the flushing one is one the guard
    /// rejects, and the guard accepts the lanes that stay clear of the subnormal range.
    /// The carried words span magnitudes from 2^-90 to 2^100, so that some iterations
    /// meet subnormals and some only come near them; now and then the words the bound word
    /// covers (`Shape::BOUND`) are near the subnormal range while the others are not.
    #[test]
    fn plain_iterations_the_guard_accepts_match_the_flushing_ones() {
        let (mut accepted, mut differing, mut rejected) = (0, 0, 0);
        for (si, stop_rule) in [StopRule::Relative, StopRule::Absolute]
            .into_iter()
            .enumerate()
        {
            let mut c = Config::default();
            c.params.stop_rule = stop_rule;
            let hw = Hardware::new(&c).unwrap();
            let lk = hw
                .untimed_model()
                .lanes
                .expect("the thesis's arithmetic has lanes");
            let (step, bound) = super::super::generated_lanes::steps(lk.kernel);
            let covered = bound.map_or(&[][..], |(_, inv)| inv);
            let mut rng = SplitMix64(31 + si as u64);
            for trial in 0..20_000 {
                // Narrow ranges now and then, so that whole lanes are either safe or not;
                // and words so lopsided that the unit vector has subnormal entries.
                let (lo, hi, zeros) = match trial % 6 {
                    0 => (-90, 40, 8),
                    1 => (-60, -20, 8),
                    2 => (-10, 10, 8),
                    3 => (-45, -35, 8),
                    4 => (-51, 100, 2),
                    _ => (-3, 3, 8),
                };
                let mut s = [Iter::zero(); MAX_CARRIED];
                for (j, w) in s.iter_mut().enumerate() {
                    let range = if trial % 6 == 5 && covered.contains(&j) {
                        (-126, -100)
                    } else {
                        (lo, hi)
                    };
                    for l in 0..LANES {
                        w.set_word(l, word(&mut rng, range, zeros));
                    }
                }
                let a = step(false, &lk.params, &s);
                let b = step(true, &lk.params, &s);
                for l in 0..LANES {
                    let bits = |st: &StepWords| {
                        (
                            st.s.iter().map(|w| w.word(l)).collect::<Vec<_>>(),
                            st.done.word(l),
                            st.e.iter().map(|w| w.word(l)).collect::<Vec<_>>(),
                        )
                    };
                    let same = bits(&a) == bits(&b);
                    if a.ok.word(l) != 0 {
                        accepted += 1;
                        assert!(same, "{stop_rule:?} trial {trial} lane {l}: {s:?}");
                    } else {
                        rejected += 1;
                        differing += usize::from(!same);
                    }
                }
            }
        }
        // The test reaches both sides of the guard, and plain arithmetic really differs
        // from the cores' on some of what it rejects.
        assert!(accepted > 50_000, "{accepted} accepted");
        assert!(rejected > 50_000, "{rejected} rejected");
        assert!(differing > 1_000, "{differing} of the rejected differ");
    }
}
