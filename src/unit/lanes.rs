//! The untimed model of the thesis design, several neighbourhoods at a time.
//!
//! It runs the operations the controller sequences, on the same operands in the same
//! order as the state machine (and `generated.rs`, one neighbourhood at a time), on
//! several lanes at once (four through the setup phases, eight through the iteration), so
//! that the compiler can keep each IP core's work in vector registers. It applies where
//! the generated kernel does: binary32, native, Intel conditioning, one of the four
//! structures of the thesis design; `tests/unit_lanes.rs` checks it against the
//! state-by-state model bit for bit and cycle for cycle.
//!
//! Data-dependent control becomes lane masks: the distance test selects whether a point's
//! products enter the covariance sums, and the inverse power iteration runs every lane
//! until it stops, then refills the lane with the next neighbourhood, so lanes that need
//! many iterations do not hold the others back.
//!
//! Conditioning. Every operand of every core is either a core's result or a constant or
//! ROM word, so flushing each result and each constant once (rather than both operands of
//! every operation) gives the same bits. The NaN pattern is never observed inside the
//! unit: a core's result is a NaN whatever NaN came in, comparators answer false for any
//! NaN, and ABSTHETA only clears the sign. So the canonical NaN is written into NX, NY and
//! NZ alone, and the lanes may carry whatever NaN the processor makes. The iteration runs
//! without flushing at all wherever a guard proves that nothing could have been flushed
//! (see [`PLAIN_FLOOR`]).

use super::{Cycles, Output, PhaseCosts, SigmaMode, StopRule, decide_status};
use crate::arith::Format;
use crate::blocks::CMP_GT_6;

/// Neighbourhoods in flight.
pub(crate) const LANES: usize = 8;

/// Neighbourhoods set up at once: fewer than in the iteration, whose dependent chain of
/// square root and divisions needs more lanes to hide, while the setup's six running sums
/// and centroid fill the vector registers already at four.
const SETUP_LANES: usize = 4;

/// One binary32 word per lane: a bus the width of the lanes.
#[derive(Clone, Copy, Debug, PartialEq)]
struct V<const N: usize = LANES>([f32; N]);

/// A binary32 subnormal becomes a zero of its sign (the Intel cores' flush).
/// (Written as a magnitude compare, false for NaNs, and a mask: four vector operations.)
#[inline(always)]
fn flush(x: f32) -> f32 {
    let tiny: u32 = if x.abs() < f32::MIN_POSITIVE { !0 } else { 0 };
    f32::from_bits(x.to_bits() & !(tiny & 0x7FFF_FFFF))
}

impl<const N: usize> V<N> {
    #[inline(always)]
    fn splat(x: f32) -> Self {
        V([x; N])
    }

    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f32, f32) -> f32) -> Self {
        V(std::array::from_fn(|i| flush(f(self.0[i], o.0[i]))))
    }

    /// ALT_FP_ADD on two operands that are zero, normal and not negative (squares and
    /// their sums): the sum is zero or at least the larger operand, so never subnormal,
    /// and the flush has nothing to do.
    #[inline(always)]
    fn add_nonneg(self, o: Self) -> Self {
        V(std::array::from_fn(|i| self.0[i] + o.0[i]))
    }

    /// `f` lane by lane in plain IEEE arithmetic, without the cores' flush.
    #[inline(always)]
    fn plain(self, o: Self, f: impl Fn(f32, f32) -> f32) -> Self {
        V(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }

    /// The lesser of `least` and this word's magnitude, lane by lane (a NaN leaves
    /// `least` as it was).
    #[inline(always)]
    fn least(self, least: Self) -> Self {
        V(std::array::from_fn(|i| {
            let a = self.0[i].abs();
            if a < least.0[i] { a } else { least.0[i] }
        }))
    }

    /// The lesser of the two, lane by lane (a NaN in `self` gives `o`).
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        V(std::array::from_fn(|i| {
            if self.0[i] < o.0[i] {
                self.0[i]
            } else {
                o.0[i]
            }
        }))
    }

    /// ALT_FP_SQRT: the root of a normal number is normal, so nothing to flush.
    #[inline(always)]
    fn sqrt(self) -> Self {
        V(self.0.map(f32::sqrt))
    }

    /// ALT_FP_ABS: the sign bit cleared (a flushed operand stays flushed).
    #[inline(always)]
    fn abs(self) -> Self {
        V(self.0.map(f32::abs))
    }

    /// ALT_FP_COMPARE's `<`.
    #[inline(always)]
    fn lt(self, o: Self) -> [u32; N] {
        std::array::from_fn(|i| if self.0[i] < o.0[i] { !0 } else { 0 })
    }

    /// ALT_FP_COMPARE's `<=`.
    #[inline(always)]
    fn le(self, o: Self) -> [u32; N] {
        std::array::from_fn(|i| if self.0[i] <= o.0[i] { !0 } else { 0 })
    }

    /// A register that loads `new` where `m` is set and keeps its value elsewhere.
    #[inline(always)]
    fn select(m: [u32; N], new: Self, old: Self) -> Self {
        V(std::array::from_fn(|i| {
            f32::from_bits(new.0[i].to_bits() & m[i] | old.0[i].to_bits() & !m[i])
        }))
    }
}

/// One bit per lane, as all ones or all zeros (how vector compares answer).
type M = [u32; LANES];

/// 2^-102: every product an iteration forms at least this large (or zero, NaN or
/// infinite) keeps the iteration clear of subnormals.
///
/// An iteration in plain IEEE arithmetic gives the cores' flushed bits whenever none of
/// its results is subnormal, since flushing then changes nothing. Bounding the operands'
/// magnitudes from below bounds the rounded products (rounding is monotonic), so it is
/// enough that the least magnitudes of the estimate X, the unit vector U, Y, THETA, the
/// residual, the non-zero INV entries and CONSTANT_5 multiply, pair by pair as the
/// iteration multiplies them, to at least 2^-102, and that U is normal:
/// - every binary32 number of at least 2^-102 is a multiple of 2^-125, and a sum or
///   difference of two multiples of 2^-125 is zero or a multiple of 2^-125 that is exactly
///   representable or rounds to one (a multiple below 2^-101 has at most 24 significant
///   bits); so the sums Y, THETA and the residual are zero or at least 2^-125, and not
///   subnormal;
/// - the quotients U are checked themselves; squares' sums and square roots are never
///   flushed (see [`V::add_nonneg`], [`V::sqrt`]).
///
/// A zero among the checked words sends the iteration to the flushing arithmetic too,
/// which costs time, not exactness: the check is a running minimum of magnitudes.
const PLAIN_FLOOR: f32 = f32::from_bits((127 - 102) << 23);

/// 2^24: U is normal when U's least magnitude times this reaches [`PLAIN_FLOOR`].
const NORMAL_SCALE: f32 = 16_777_216.0;

/// The least non-zero magnitude among `words`, infinity when there is none (NaNs
/// ignored).
fn least_nonzero(words: impl IntoIterator<Item = f32>) -> f32 {
    words
        .into_iter()
        .map(f32::abs)
        .filter(|&a| a > 0.0)
        .fold(f32::INFINITY, f32::min)
}

/// What one iteration of every lane gives.
struct Step {
    /// Y = INV * U.
    y: [V; 3],
    /// THETA = U . Y.
    theta: V,
    /// The stop test's answer.
    stop: M,
    /// The least product [`PLAIN_FLOOR`] bounds.
    least: V,
}

impl<const N: usize> std::ops::Add for V<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.zip(o, |a, b| a + b)
    }
}

impl<const N: usize> std::ops::Sub for V<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.zip(o, |a, b| a - b)
    }
}

impl<const N: usize> std::ops::Mul for V<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.zip(o, |a, b| a * b)
    }
}

impl<const N: usize> std::ops::Div for V<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        self.zip(o, |a, b| a / b)
    }
}

/// The configuration words the kernel reads, flushed like every core operand.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LaneKernel {
    /// CONSTANT_1.
    inv9: f32,
    /// CONSTANT_2 (d_THR squared).
    dthr2: f32,
    /// CONSTANT_5.
    delta: f32,
    /// CONSTANT_6.
    sigma: f32,
    /// EV0.
    ev0: [f32; 3],
    /// The constant 2 of MULT7_1's second operand.
    two: f32,
    absolute: bool,
    trace: bool,
    /// The least magnitude of CONSTANT_5 as the stop test multiplies it (infinity when it
    /// does not, or when it is zero; see [`PLAIN_FLOOR`]).
    least_delta: f32,
    /// The N_CNT value at which the iteration stops regardless (N_MAX - 1).
    n_last: u32,
    /// Canonical NaN of the output registers.
    nan: u32,
    /// Cycles per phase of a run with k points inside and no iteration, by k.
    base: [[u64; 8]; 10],
    /// Cycles per phase of one iteration.
    iteration: [u64; 8],
}

/// What the setup phases leave for the iteration: the inverse of the shifted covariance
/// (DIV4_1..6: its six distinct entries) and the words the status is read from.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Prepared {
    inv: [f32; 6],
    det: u32,
    k: u32,
    /// A ROM word is a NaN or an infinity.
    bad: bool,
    /// The least non-zero magnitude of INV's entries (see [`PLAIN_FLOOR`]).
    least_inv: f32,
}

impl LaneKernel {
    /// The kernel for a configuration whose words are given in binary32 bits (INV9,
    /// DTHR2, DELTA, SIGMA, EV0_X, EV0_Y, EV0_Z, TWO, ZERO); `None` if the sums would not
    /// start from zero, which the kernel assumes.
    pub(crate) fn new(
        words: [u32; 9],
        stop_rule: StopRule,
        sigma_mode: SigmaMode,
        n_last: u32,
        nan: u32,
        costs: PhaseCosts,
    ) -> Option<Self> {
        if words[8] != 0 {
            return None;
        }
        let f = |b: u32| flush(f32::from_bits(b));
        Some(Self {
            inv9: f(words[0]),
            dthr2: f(words[1]),
            delta: f(words[2]),
            sigma: f(words[3]),
            ev0: [f(words[4]), f(words[5]), f(words[6])],
            two: f(words[7]),
            least_delta: match stop_rule {
                StopRule::Absolute => f32::INFINITY,
                StopRule::Relative => least_nonzero([f(words[2])]),
            },
            absolute: stop_rule == StopRule::Absolute,
            trace: sigma_mode == SigmaMode::Trace,
            n_last,
            nan,
            base: std::array::from_fn(|k| costs.phases(k as u32, 0)),
            iteration: std::array::from_fn(|q| costs.phases(9, 1)[q] - costs.phases(9, 0)[q]),
        })
    }

    /// Runs every neighbourhood of `hoods`, writing `out[i]` for `hoods[i]`.
    pub(crate) fn run(
        &self,
        hoods: &[[[f32; 3]; 9]],
        out: &mut [Output],
        prep: &mut Vec<Prepared>,
    ) {
        assert_eq!(hoods.len(), out.len());
        prep.clear();
        prep.resize(hoods.len(), Prepared::default());
        for (chunk, p) in hoods.chunks(SETUP_LANES).zip(prep.chunks_mut(SETUP_LANES)) {
            self.setup(chunk, p);
        }
        for (p, o) in prep.iter().zip(out.iter_mut()) {
            if !CMP_GT_6::gt(p.k) {
                // Z_OUT: the zero normal, no iteration.
                *o = self.output(p, 0, [0; 3], false);
            }
        }
        let mut queue = (0..hoods.len()).filter(|&i| CMP_GT_6::gt(prep[i].k));
        self.iterate(prep, out, &mut queue);
    }

    /// Centroid, distance test, covariance, shift and inverse of up to four
    /// neighbourhoods (a short chunk repeats its first neighbourhood in the idle lanes).
    fn setup(&self, chunk: &[[[f32; 3]; 9]], prep: &mut [Prepared]) {
        const N: usize = SETUP_LANES;
        // ROMx, ROMy, ROMz, flushed as every core flushes its operands. Each lane's 27
        // words are read four at a time and transposed in registers (word j of the
        // neighbourhood is coordinate j % 3 of point j / 3).
        let words: [&[f32]; N] =
            std::array::from_fn(|l| chunk.get(l).unwrap_or(&chunk[0]).as_flattened());
        let mut rom = [[V::<N>::splat(0.0); 9]; 3];
        for q in 0..7 {
            let four = |w: &[f32]| {
                wide::f32x4::new(std::array::from_fn(|m| {
                    w.get(4 * q + m).copied().unwrap_or(0.0)
                }))
            };
            let t = wide::f32x4::transpose(words.map(four));
            for (m, v) in t.into_iter().enumerate().take(27 - 4 * q) {
                let j = 4 * q + m;
                rom[j % 3][j / 3] = V(v.to_array());
            }
        }
        // A ROM word is a NaN or an infinity (the status test of the ROM words).
        let mut bad = [0u32; N];
        for w in rom.iter().flatten() {
            for (b, v) in bad.iter_mut().zip(w.0) {
                *b |= u32::from(super::non_finite(Format::Binary32, v.to_bits()));
            }
        }
        for w in rom.iter_mut().flatten() {
            *w = V(w.0.map(flush));
        }
        // 4.3.3.1: ADDx accumulates the nine words from ZERO, MULTx scales by CONSTANT_1.
        let zero = V::splat(0.0);
        let mut acc = [zero; 3];
        for i in 0..9 {
            for (sum, r) in acc.iter_mut().zip(&rom) {
                *sum = r[i] + *sum;
            }
        }
        let inv9 = V::splat(self.inv9);
        let c = [acc[0] * inv9, acc[1] * inv9, acc[2] * inv9];
        // 4.3.3.2 and 4.3.3.3: distances, and the sums of the points inside.
        let dthr2 = V::splat(self.dthr2);
        let mut s = [zero; 6];
        let mut k = [0u32; N];
        for (px, (py, pz)) in rom[0].iter().zip(rom[1].iter().zip(&rom[2])) {
            let d = [*px - c[0], *py - c[1], *pz - c[2]];
            let sq = [d[0] * d[0], d[1] * d[1], d[2] * d[2]];
            let dist2 = sq[0].add_nonneg(sq[1]).add_nonneg(sq[2]);
            let inside = dist2.lt(dthr2);
            let cross = [d[0] * d[1], d[0] * d[2], d[1] * d[2]];
            let terms = [sq[0], sq[1], sq[2], cross[0], cross[1], cross[2]];
            for (j, (sum, t)) in s.iter_mut().zip(terms).enumerate() {
                // The three diagonal sums add squares.
                let next = if j < 3 { sum.add_nonneg(t) } else { *sum + t };
                *sum = V::select(inside, next, *sum);
            }
            for l in 0..N {
                k[l] = k[l].wrapping_sub(inside[l]);
            }
        }
        // CHANGE_K: 7, 8 or 9 as binary32, anything else 0.
        let kf = V(k.map(|k| if (7..=9).contains(&k) { k as f32 } else { 0.0 }));
        let cov = [
            s[0] / kf,
            s[1] / kf,
            s[2] / kf,
            s[3] / kf,
            s[4] / kf,
            s[5] / kf,
        ];
        // 4.3.3.4: the shifted covariance matrix [[a d e] [d b f] [e f c]].
        let sigma = if self.trace {
            ((cov[0] + cov[1]) + cov[2]) * V::splat(self.sigma)
        } else {
            V::splat(self.sigma)
        };
        let (a, b, cc) = (cov[0] - sigma, cov[1] - sigma, cov[2] - sigma);
        let (d, e, f) = (cov[3], cov[4], cov[5]);
        // Appendix A: cofactors (MULT6_x, SUB3_x) and the determinant (MULT7_x, ADDER9_x,
        // ADDER10, SUB3_7).
        let bc = b * cc;
        let ff = f * f;
        let ac = a * cc;
        let ee = e * e;
        let ab = a * b;
        let dd = d * d;
        let ef = e * f;
        let dc = d * cc;
        let df = d * f;
        let eb = e * b;
        let ed = e * d;
        let af = a * f;
        let e2 = e * V::splat(self.two);
        let abc = ab * cc;
        let dfe2 = df * e2;
        let eeb = ee * b;
        let ffa = ff * a;
        let ddc = dd * cc;
        let det = (abc + dfe2) - ((eeb + ffa) + ddc);
        let inv = [
            (bc - ff) / det,
            (ac - ee) / det,
            (ab - dd) / det,
            (ef - dc) / det,
            (df - eb) / det,
            (ed - af) / det,
        ];
        for (l, p) in prep.iter_mut().enumerate() {
            *p = Prepared {
                inv: inv.map(|v| v.0[l]),
                det: det.0[l].to_bits(),
                k: k[l],
                bad: bad[l] != 0,
                least_inv: least_nonzero(inv.map(|v| v.0[l])),
            };
        }
    }

    /// The inverse power iteration (4.3.3.4, 4.3.3.5) of every neighbourhood `queue`
    /// yields, eight at a time, each lane taking the next one as its own stops.
    fn iterate(
        &self,
        prep: &[Prepared],
        out: &mut [Output],
        queue: &mut impl Iterator<Item = usize>,
    ) {
        // Per lane: the neighbourhood (none when idle), INV, the estimate, N_CNT.
        let mut who = [usize::MAX; LANES];
        let mut inv = [V::splat(0.0); 6];
        let mut x = [V::splat(0.0); 3];
        let mut n = [0u32; LANES];
        let mut load = |l: usize, inv: &mut [V; 6], x: &mut [V; 3], n: &mut [u32; LANES]| {
            let Some(i) = queue.next() else {
                return usize::MAX;
            };
            for (m, v) in inv.iter_mut().zip(prep[i].inv) {
                m.0[l] = v;
            }
            for (xa, v) in x.iter_mut().zip(self.ev0) {
                xa.0[l] = v;
            }
            n[l] = 0;
            i
        };
        // Per lane, what the guard needs of the neighbourhood `w` it holds: the least
        // product a plain iteration needs (none for an idle lane, whose words are
        // nobody's) and INV's least non-zero magnitude.
        let guard_of = |w: usize| match prep.get(w) {
            Some(p) => (PLAIN_FLOOR, p.least_inv),
            None => (f32::NEG_INFINITY, 0.0),
        };
        let mut floor: V = V::splat(0.0);
        let mut least_inv = V::splat(0.0);
        for (l, w) in who.iter_mut().enumerate() {
            *w = load(l, &mut inv, &mut x, &mut n);
            (floor.0[l], least_inv.0[l]) = guard_of(*w);
        }
        let n_last = [self.n_last; LANES];
        let mut busy = who.iter().filter(|&&w| w != usize::MAX).count();
        while busy > 0 {
            // Plain IEEE arithmetic first; where it may have met a subnormal, the cores'
            // flushing arithmetic instead (see `PLAIN_FLOOR`).
            let mut st = self.step::<false>(x, inv, least_inv);
            if !(0..LANES).all(|l| st.least.0[l] >= floor.0[l]) {
                st = self.step_flushing(x, inv);
            }
            let Step { y, theta, stop, .. } = st;
            let done: M = std::array::from_fn(|l| stop[l] | if n[l] == n_last[l] { !0 } else { 0 });
            // Lanes going on: the next estimate is Y, N_CNT counts.
            x = y;
            n = std::array::from_fn(|l| n[l].wrapping_add(1));
            if done.iter().all(|&d| d == 0) {
                continue;
            }
            for l in 0..LANES {
                let i = who[l];
                if done[l] == 0 || i == usize::MAX {
                    continue;
                }
                // O_DIV: N = Y / THETA.
                let t = theta.0[l];
                let nb = [y[0].0[l], y[1].0[l], y[2].0[l]].map(|c| {
                    let q = flush(c / t);
                    if q.is_nan() { self.nan } else { q.to_bits() }
                });
                out[i] = self.output(&prep[i], n[l], nb, stop[l] != 0);
                who[l] = load(l, &mut inv, &mut x, &mut n);
                if who[l] == usize::MAX {
                    busy -= 1;
                }
                (floor.0[l], least_inv.0[l]) = guard_of(who[l]);
            }
        }
    }

    /// One iteration of every lane (4.3.3.4, 4.3.3.5): with the cores' flush when `FLUSH`,
    /// in plain IEEE arithmetic otherwise (exact only as [`PLAIN_FLOOR`] says).
    #[inline(always)]
    fn step<const FLUSH: bool>(&self, x: [V; 3], inv: [V; 6], least_inv: V) -> Step {
        let add = |a: V, b: V| {
            if FLUSH {
                a + b
            } else {
                a.plain(b, |p, q| p + q)
            }
        };
        let sub = |a: V, b: V| {
            if FLUSH {
                a - b
            } else {
                a.plain(b, |p, q| p - q)
            }
        };
        let mul = |a: V, b: V| {
            if FLUSH {
                a * b
            } else {
                a.plain(b, |p, q| p * q)
            }
        };
        let div = |a: V, b: V| {
            if FLUSH {
                a / b
            } else {
                a.plain(b, |p, q| p / q)
            }
        };
        // NORM_COMPUTATION of the estimate, then DIVx: the unit vector.
        let sx = [mul(x[0], x[0]), mul(x[1], x[1]), mul(x[2], x[2])];
        let norm = sx[0].add_nonneg(sx[1]).add_nonneg(sx[2]).sqrt();
        let u = [div(x[0], norm), div(x[1], norm), div(x[2], norm)];
        // Y = INV * U.
        let y = [
            add(add(mul(inv[0], u[0]), mul(inv[3], u[1])), mul(inv[4], u[2])),
            add(add(mul(inv[3], u[0]), mul(inv[1], u[1])), mul(inv[5], u[2])),
            add(add(mul(inv[4], u[0]), mul(inv[5], u[1])), mul(inv[2], u[2])),
        ];
        // THETA = U . Y, and the residual VEC_CHECK = Y - THETA U.
        let theta = add(add(mul(y[0], u[0]), mul(y[1], u[1])), mul(y[2], u[2]));
        let r = [
            sub(y[0], mul(theta, u[0])),
            sub(y[1], mul(theta, u[1])),
            sub(y[2], mul(theta, u[2])),
        ];
        let sr = [mul(r[0], r[0]), mul(r[1], r[1]), mul(r[2], r[2])];
        let rnorm = sr[0].add_nonneg(sr[1]).add_nonneg(sr[2]).sqrt();
        let delta = V::splat(self.delta);
        let thr = if self.absolute {
            delta
        } else {
            mul(theta.abs(), delta)
        };
        let stop = rnorm.le(thr);
        let least = if FLUSH {
            V::splat(0.0)
        } else {
            // The least product of each pair of factors the iteration multiplies: the
            // squares as computed, U's factors through their least magnitude.
            let lt = theta.abs();
            let lu = u[0].least(u[1].least(u[2].abs()));
            let factor = y[0].least(y[1].least(y[2].least(lt.min(least_inv))));
            let p = |a: V, b: V| a.plain(b, |p, q| p * q);
            let products = [
                p(lu, factor.min(V::splat(NORMAL_SCALE))),
                p(lt, V::splat(self.least_delta)),
                sr[0].min(sr[1]).min(sr[2]),
            ];
            sx[0]
                .min(sx[1])
                .min(sx[2])
                .min(products[0])
                .min(products[1])
                .min(products[2])
        };
        Step {
            y,
            theta,
            stop,
            least,
        }
    }

    /// [`Self::step`] with the cores' flush: out of line, so that the plain arithmetic
    /// it rarely replaces keeps its registers.
    #[cold]
    #[inline(never)]
    fn step_flushing(&self, x: [V; 3], inv: [V; 6]) -> Step {
        self.step::<true>(x, inv, V::splat(0.0))
    }

    /// The output of one neighbourhood after `iterations` iterations (0: too few
    /// points), with its status read as the unit's registers give it.
    fn output(
        &self,
        p: &Prepared,
        iterations: u32,
        normal_bits: [u32; 3],
        converged: bool,
    ) -> Output {
        let status = decide_status(Format::Binary32, p.bad, p.k, p.det, normal_bits, converged);
        let base = &self.base[p.k.min(9) as usize];
        let phases: [u64; 8] =
            std::array::from_fn(|q| base[q] + iterations as u64 * self.iteration[q]);
        Output {
            normal_bits,
            k: p.k,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::SplitMix64;
    use crate::unit::{Config, Hardware};

    fn kernel(stop_rule: StopRule) -> LaneKernel {
        let mut c = Config::default();
        c.params.stop_rule = stop_rule;
        Hardware::new(&c).unwrap().untimed_model().lanes.unwrap()
    }

    /// A flushed binary32 word of random sign and mantissa whose magnitude lies between
    /// 2^lo and 2^hi, or (one time in `zeros`) zero.
    fn word(rng: &mut SplitMix64, (lo, hi): (i32, i32), zeros: u64) -> f32 {
        let r = rng.next_u64();
        if r.is_multiple_of(zeros) {
            return 0.0;
        }
        let e = lo + ((r >> 8) % (hi - lo + 1) as u64) as i32;
        let m = 1.0 + (r >> 32) as f32 / 2f32.powi(32);
        let v = m * 2f32.powi(e.max(-126)) * 2f32.powi((e + 126).min(0));
        flush(if r & 16 == 0 { v } else { -v })
    }

    /// Every lane whose plain iteration differs from the flushing one is one the guard
    /// rejects, and the guard accepts the lanes that stay clear of the subnormal range.
    /// The words span magnitudes from 2^-90 to 2^100, so that some iterations meet
    /// subnormals and some only come near them.
    #[test]
    fn plain_iterations_the_guard_accepts_match_the_flushing_ones() {
        let mut rng = SplitMix64(31);
        let (mut accepted, mut differing, mut rejected) = (0, 0, 0);
        for stop_rule in [StopRule::Relative, StopRule::Absolute] {
            let k = kernel(stop_rule);
            for trial in 0..20_000 {
                // Narrow ranges now and then, so that whole lanes are either safe or not;
                // and estimates so lopsided that the unit vector has subnormal entries.
                let (xs, invs, zeros) = match trial % 5 {
                    0 => ((-90, 40), (-90, 40), 8),
                    1 => ((-60, -20), (-60, -20), 8),
                    2 => ((-10, 10), (-10, 10), 8),
                    3 => ((-45, -35), (-45, -35), 8),
                    _ => ((-51, 100), (30, 100), 2),
                };
                let x = [(); 3].map(|_| V(std::array::from_fn(|_| word(&mut rng, xs, zeros))));
                let inv = [(); 6].map(|_| V(std::array::from_fn(|_| word(&mut rng, invs, zeros))));
                let least_inv = V(std::array::from_fn(|l| least_nonzero(inv.map(|v| v.0[l]))));
                let plain = k.step::<false>(x, inv, least_inv);
                let flushed = k.step::<true>(x, inv, least_inv);
                for l in 0..LANES {
                    let bits = |s: &Step| {
                        (
                            s.y.map(|v| v.0[l].to_bits()),
                            s.theta.0[l].to_bits(),
                            s.stop[l],
                        )
                    };
                    let same = bits(&plain) == bits(&flushed);
                    if plain.least.0[l] >= PLAIN_FLOOR {
                        accepted += 1;
                        assert!(
                            same,
                            "{stop_rule:?} trial {trial} lane {l}: x {x:?} inv {inv:?}"
                        );
                    } else {
                        rejected += 1;
                        differing += usize::from(!same);
                    }
                }
            }
        }
        // The test reaches both sides of the guard, and plain arithmetic really differs
        // from the cores' on some of what it rejects.
        assert!(accepted > 100_000, "{accepted} accepted");
        assert!(rejected > 50_000, "{rejected} rejected");
        assert!(differing > 1_000, "{differing} of the rejected differ");
    }

    /// The zero-tolerant least: zeros and NaNs are ignored, the least non-zero magnitude
    /// decides.
    #[test]
    fn least_nonzero_ignores_zeros_and_nans() {
        assert_eq!(least_nonzero([0.0, -3.0, f32::NAN, 2.0, -0.0]), 2.0);
        assert_eq!(least_nonzero([0.0, -0.0]), f32::INFINITY);
        assert_eq!(least_nonzero([f32::from_bits(1), 1.0]), f32::from_bits(1));
    }
}
