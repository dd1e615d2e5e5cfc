//! Edge-biased binary32 operand pairs for testing floating-point arithmetic, drawn the way
//! Berkeley TestFloat and FloPoCo's test benches draw them: uniform words, exponents and
//! significands from boundary classes, special values, and for each operation the pairs
//! that reach its hard cases (exact ties, cancellation, exponents 0 or 1 apart, results
//! around 2^-126 and the overflow threshold, near-ties of quotients and square roots,
//! perfect squares, comparator neighbours).
//!
//! Everything is drawn from a [`SplitMix64`], so the same seed gives the same pairs on
//! every machine and run. `tests/arith_crosscheck.rs` checks the arithmetic backends on
//! these pairs; `examples/core_vectors.rs` writes them as the VHDL core models' vectors.
//!
//! ```
//! use normal_rtl::arith::OpKind;
//! use normal_rtl::generate::SplitMix64;
//! use normal_rtl::generate::operands::pair;
//!
//! let mut rng = SplitMix64::with_stream(1, OpKind::Div as u64);
//! let (a, b) = pair(OpKind::Div, &mut rng);
//! let mut again = SplitMix64::with_stream(1, OpKind::Div as u64);
//! assert_eq!(pair(OpKind::Div, &mut again), (a, b));
//! ```

use super::SplitMix64;
use crate::arith::OpKind;

const SIGN: u32 = 0x8000_0000;

/// A random sign bit, as a binary32 word.
fn sign(rng: &mut SplitMix64) -> u32 {
    if rng.bit() { SIGN } else { 0 }
}

/// An odd number of exactly `k` bits (`1 <= k <= 64`).
pub fn odd_with_bits(rng: &mut SplitMix64, k: u32) -> u64 {
    if k == 1 {
        return 1;
    }
    (1 << (k - 1)) | (rng.next_u64() & ((1 << (k - 1)) - 1)) | 1
}

/// Special magnitudes: zeros, subnormals, the smallest and largest normals, 1 and its
/// neighbours, infinities, quiet and signalling NaNs of several payloads. [`special`]
/// draws from them; a test can also try every pair of them, with both signs.
pub const SPECIALS: [u32; 34] = [
    0x0000_0000, // zero
    0x0000_0001, // smallest subnormal
    0x0000_0002,
    0x0000_0003,
    0x0040_0000,
    0x007F_FFFF, // largest subnormal
    0x0080_0000, // smallest normal
    0x0080_0001,
    0x00FF_FFFF,
    0x0100_0000,
    0x3380_0000, // 2^-24
    0x3400_0000, // 2^-23
    0x3F00_0000, // 0.5
    0x3F7F_FFFF, // 1 - 2^-24
    0x3F80_0000, // 1
    0x3F80_0001, // 1 + 2^-23
    0x3FFF_FFFF,
    0x4000_0000, // 2
    0x4040_0000, // 3
    0x4B00_0000, // 2^23
    0x4B80_0000, // 2^24
    0x5F80_0000, // 2^64
    0x2000_0000, // 2^-63
    0x7F00_0000, // 2^127
    0x7F7F_FFFE,
    0x7F7F_FFFF, // largest normal
    0x7F80_0000, // infinity
    0x7FC0_0000, // quiet NaNs
    0x7FC0_0001,
    0x7FFF_FFFF,
    0x7F80_0001, // signalling NaNs
    0x7FA0_0000,
    0x7FBF_FFFF,
    0x7F80_1234,
];

/// One of [`SPECIALS`] with a random sign.
pub fn special(rng: &mut SplitMix64) -> u32 {
    SPECIALS[rng.below(SPECIALS.len() as u32) as usize] | sign(rng)
}

/// TestFloat-style: exponent and significand drawn from boundary classes.
pub fn biased(rng: &mut SplitMix64) -> u32 {
    let exp = match rng.below(10) {
        0 => 0,
        1 => 0xFF,
        2 => 1 + rng.below(3),
        3 => 0xFE - rng.below(3),
        4 => 125 + rng.below(5),
        5 => 100 + rng.below(56),
        _ => rng.below(256),
    };
    let frac = match rng.below(9) {
        0 => 0,
        1 => 0x7F_FFFF,
        2 => 1 << rng.below(23),
        3 => 0x7F_FFFF ^ (1 << rng.below(23)),
        4 => {
            // A run of ones.
            let lo = rng.below(23);
            let hi = lo + rng.below(23 - lo) + 1;
            ((1u32 << hi) - 1) & !((1u32 << lo) - 1)
        }
        5 => rng.next_u32() & ((1 << rng.below(24)) - 1),
        6 => 0x7F_FFFF & !(rng.next_u32() & ((1 << rng.below(24)) - 1)),
        _ => rng.next_u32() & 0x7F_FFFF,
    };
    sign(rng) | (exp << 23) | frac
}

/// A normal number of random sign and significand with a random biased exponent in
/// `lo..=hi` (within `1..=254`).
pub fn normal(rng: &mut SplitMix64, lo: u32, hi: u32) -> u32 {
    let exp = lo + rng.below(hi - lo + 1);
    with_exp(rng, exp)
}

/// A number of random sign and significand with the biased exponent `exp`.
fn with_exp(rng: &mut SplitMix64, exp: u32) -> u32 {
    sign(rng) | (exp << 23) | (rng.next_u32() & 0x7F_FFFF)
}

/// `bits` moved by up to `k` units in the last place either way, within its sign.
fn nudge(rng: &mut SplitMix64, bits: u32, k: u32) -> u32 {
    let mag = (bits & !SIGN) as i64 + i64::from(rng.below(2 * k + 1)) - i64::from(k);
    (bits & SIGN) | mag.clamp(1, 0x7F7F_FFFF) as u32
}

/// A value within a few units of 2^-126's last place of +-2^-126 (a binary64, exact).
fn near_min_normal(rng: &mut SplitMix64) -> f64 {
    let k = f64::from(rng.below(17)) - 8.0;
    2f64.powi(-126) * (1.0 + k * 2f64.powi(-25))
}

/// `a + b` an exact tie: `b` is an odd multiple of half `a`'s last place.
fn add_tie(rng: &mut SplitMix64) -> (u32, u32) {
    let ea = 2 + rng.below(253);
    let a = with_exp(rng, ea);
    let k = 1 + rng.below(24);
    let v = odd_with_bits(rng, k) as f64 * 2f64.powi(ea as i32 - 151);
    (a, (v as f32).to_bits() | sign(rng))
}

/// `a + b` cancels: `b` is close to `-a`.
fn add_cancel(rng: &mut SplitMix64) -> (u32, u32) {
    let a = normal(rng, 1, 254);
    let close = match rng.below(4) {
        0 => a.wrapping_add(rng.below(9)).wrapping_sub(4),
        1 => {
            let mask = (1u32 << (1 + rng.below(23))) - 1;
            (a & !mask) | (rng.next_u32() & mask)
        }
        2 => {
            // Across a binade boundary: a power of two and its predecessors.
            let p = a & 0xFF80_0000;
            return (p, p.wrapping_sub(1 + rng.below(4)) ^ SIGN);
        }
        _ => a ^ 1,
    };
    (a, close ^ SIGN)
}

/// Exponents equal or one apart.
fn exp_diff01(rng: &mut SplitMix64) -> (u32, u32) {
    let ea = 2 + rng.below(252);
    let eb = ea + rng.below(3) - 1;
    (with_exp(rng, ea), with_exp(rng, eb))
}

/// Sums around 2^-126: tiny normals of either sign, so that the exact sum is a subnormal
/// (flushed), zero, or just above the smallest normal.
fn add_underflow(rng: &mut SplitMix64) -> (u32, u32) {
    let a = normal(rng, 1, 3);
    let b = match rng.below(3) {
        0 => nudge(rng, a, 64) ^ SIGN,
        1 => normal(rng, 1, 2),
        _ => {
            // a + b just above or below 2^-126.
            let t = near_min_normal(rng) * if a & SIGN != 0 { -1.0 } else { 1.0 };
            ((t - f64::from(f32::from_bits(a))) as f32).to_bits()
        }
    };
    (a, b)
}

/// A biased exponent for one factor of a product (or the divisor of a quotient) whose
/// biased exponent lands near `target`.
fn partner_exp(ea: u32, target: i32, plus: bool) -> u32 {
    let e = if plus {
        target - ea as i32 + 127
    } else {
        ea as i32 - target + 127
    };
    e.clamp(1, 254) as u32
}

/// A result exponent: normal, around underflow, or around overflow.
fn result_exp(rng: &mut SplitMix64) -> i32 {
    match rng.below(4) {
        0 => -26 + rng.below(30) as i32,
        1 => 250 + rng.below(8) as i32,
        _ => 1 + rng.below(254) as i32,
    }
}

/// `a * b` an exact tie: odd significands c and d with c * d of exactly 25 bits.
fn mul_tie(rng: &mut SplitMix64) -> (u32, u32) {
    loop {
        let kc = 1 + rng.below(24);
        let kd = 25 - kc + rng.below(2);
        if !(1..=24).contains(&kd) {
            continue;
        }
        let c = odd_with_bits(rng, kc);
        let d = odd_with_bits(rng, kd);
        if 64 - (c * d).leading_zeros() != 25 {
            continue;
        }
        let sa = (c << (24 - kc)) as u32 & 0x7F_FFFF;
        let sb = (d << (24 - kd)) as u32 & 0x7F_FFFF;
        let ea = 1 + rng.below(254);
        let eb = partner_exp(ea, result_exp(rng), true);
        return (sign(rng) | (ea << 23) | sa, sign(rng) | (eb << 23) | sb);
    }
}

/// Products around the underflow and overflow thresholds.
fn mul_edge(rng: &mut SplitMix64) -> (u32, u32) {
    let ea = 1 + rng.below(254);
    let eb = partner_exp(ea, result_exp(rng), true);
    (with_exp(rng, ea), with_exp(rng, eb))
}

/// Products within a few ulps of 2^-126: some round up to it from below, some flush.
fn mul_underflow(rng: &mut SplitMix64) -> (u32, u32) {
    // b = t / a is normal for a in [2^-126, 1].
    let a = normal(rng, 1, 127);
    let t = near_min_normal(rng);
    let b = (t / f64::from(f32::from_bits(a)).abs()) as f32;
    (a, nudge(rng, b.to_bits(), 2) | sign(rng))
}

/// The inverse of an odd `m` modulo 2^64.
fn inv_odd(m: u64) -> u64 {
    let mut x = m;
    for _ in 0..6 {
        x = x.wrapping_mul(2u64.wrapping_sub(m.wrapping_mul(x)));
    }
    x
}

/// `a / b` within a tiny fraction of an ulp of a midpoint: for a 25-bit odd M and a
/// small l, B = l * M^-1 mod 2^n and A = (M * B - l) / 2^n give A * 2^n / B = M - l / B.
fn div_near_tie(rng: &mut SplitMix64) -> (u32, u32) {
    loop {
        let m = odd_with_bits(rng, 25);
        let mut l = 1 + i64::from(rng.below(8));
        if rng.bit() {
            l = -l;
        }
        let n = 24 + rng.below(2);
        let bsig = (l as u64).wrapping_mul(inv_odd(m)) & ((1u64 << n) - 1);
        if !(1 << 23..1 << 24).contains(&bsig) {
            continue;
        }
        let asig = (((m * bsig) as i64 - l) >> n) as u64;
        if !(1 << 23..1 << 24).contains(&asig) {
            continue;
        }
        let eb = 1 + rng.below(254);
        let ea = partner_exp(eb, result_exp(rng), false);
        return (
            sign(rng) | (ea << 23) | (asig as u32 & 0x7F_FFFF),
            sign(rng) | (eb << 23) | (bsig as u32 & 0x7F_FFFF),
        );
    }
}

/// Exact quotients: small integer multiples.
fn div_exact(rng: &mut SplitMix64) -> (u32, u32) {
    let b = normal(rng, 60, 190) & !0xFF;
    let k = 1 + rng.below(255);
    ((f32::from_bits(b) * k as f32).to_bits(), b)
}

fn div_edge(rng: &mut SplitMix64) -> (u32, u32) {
    let eb = 1 + rng.below(254);
    let ea = partner_exp(eb, result_exp(rng), false);
    (with_exp(rng, ea), with_exp(rng, eb))
}

/// Quotients within a few ulps of 2^-126. The only quotient of two binary32 numbers
/// strictly between 2^-126 - 2^-149 and 2^-126 is the tie 2^-126 - 2^-150, from
/// (2^24 - 1) * 2^k over a power of two (a / b = 1 - d with 0 < d <= 2^-24 needs a
/// significand of 2 * mb - 1 over mb = 2^23), so that tie is drawn as such.
fn div_underflow(rng: &mut SplitMix64) -> (u32, u32) {
    if rng.below(4) == 0 {
        let ea = 1 + rng.below(127);
        return (
            sign(rng) | (ea << 23) | 0x7F_FFFF,
            sign(rng) | ((ea + 127) << 23),
        );
    }
    // b = a / t is normal for a in [2^-126, 2).
    let a = normal(rng, 1, 127);
    let t = near_min_normal(rng);
    let b = (f64::from(f32::from_bits(a)).abs() / t) as f32;
    (a, nudge(rng, b.to_bits(), 2) | sign(rng))
}

/// A square root of `l` (l = 1 mod 8) modulo 2^n, by Hensel lifting.
fn sqrt_mod_pow2(l: u64, n: u32) -> u64 {
    let mut x: u64 = 1;
    for k in 3..n {
        if x.wrapping_mul(x).wrapping_sub(l) & (1 << k) != 0 {
            x += 1 << (k - 1);
        }
    }
    x & ((1 << n) - 1)
}

/// `sqrt(a)` within a tiny fraction of an ulp of a midpoint: M^2 = l (mod 2^n) for a
/// 25-bit odd M and a small l = 1 (mod 8), and A = (M^2 - l) / 2^n.
fn sqrt_near_tie(rng: &mut SplitMix64) -> u32 {
    loop {
        let l: i64 = [1, 9, 17, 25, 33, -7, -15, -23, -31][rng.below(9) as usize];
        let n = 25 + rng.below(2);
        let mask = (1u64 << n) - 1;
        let x = sqrt_mod_pow2(l as u64, n);
        let m = match rng.below(4) {
            0 => x,
            1 => x.wrapping_neg() & mask,
            2 => (x + (1 << (n - 1))) & mask,
            _ => x.wrapping_neg().wrapping_add(1 << (n - 1)) & mask,
        };
        if !(1 << 24..1 << 25).contains(&m) {
            continue;
        }
        let asig = (((m * m) as i64 - l) >> n) as u64;
        if !(1 << 23..1 << 24).contains(&asig) {
            continue;
        }
        let exp = n as i32 + 2 * (rng.below(110) as i32 - 70) + 23 + 127;
        if !(1..=254).contains(&exp) {
            continue;
        }
        return ((exp as u32) << 23) | (asig as u32 & 0x7F_FFFF);
    }
}

/// Perfect squares and their neighbours.
fn sqrt_square(rng: &mut SplitMix64) -> u32 {
    let k = 1 + rng.below(4095);
    let scale = 2f32.powi(2 * (rng.below(100) as i32 - 50));
    (((k * k) as f32) * scale)
        .to_bits()
        .wrapping_add(rng.below(3))
        .wrapping_sub(1)
}

/// Comparison operands: equal, equal but for the sign, neighbours, exponents 0 or 1 apart,
/// subnormals against zeros.
pub fn cmp_pair(rng: &mut SplitMix64) -> (u32, u32) {
    let a = match rng.below(3) {
        0 => biased(rng),
        1 => special(rng),
        _ => rng.next_u32(),
    };
    let b = match rng.below(6) {
        0 => a,
        1 => a ^ SIGN,
        2 => a.wrapping_add(rng.below(5)).wrapping_sub(2),
        3 => return exp_diff01(rng),
        4 => sign(rng) | (rng.next_u32() & 0x7F_FFFF) >> rng.below(24),
        _ => biased(rng),
    };
    (a, b)
}

/// How often [`pair_with`] draws each class of pair: relative weights, each class drawn
/// with its weight over the sum of its group's weights. A class of weight 0 is never drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mix {
    /// Two uniform random words.
    pub uniform: u32,
    /// Two [`biased`] operands.
    pub biased: u32,
    /// A [`special`] and a [`biased`] operand, in either order.
    pub special_biased: u32,
    /// Two [`special`] operands.
    pub specials: u32,
    /// Two [`normal`] operands of random exponents: finite, non-zero, never subnormal.
    pub normals: u32,
    /// Two [`normal`] operands, the first's exponent within 40 of either end of the range
    /// half the time, so that products and quotients overflow and underflow more often.
    pub normals_spread: u32,
    /// A pair aimed at the hard cases of the operation, drawn by the weights below.
    pub hard: u32,
    /// Sums (and differences): exact ties, cancellation, exponents 0 or 1 apart, results
    /// around 2^-126.
    pub add: [u32; 4],
    /// Products: exact ties, results around the underflow and overflow thresholds, results
    /// within a few ulps of 2^-126.
    pub mul: [u32; 3],
    /// Quotients: near ties, exact quotients, results around the underflow and overflow
    /// thresholds, results within a few ulps of 2^-126.
    pub div: [u32; 4],
    /// Square roots: near ties, perfect squares and their neighbours, [`biased`] operands.
    pub sqrt: [u32; 3],
}

impl Mix {
    /// Half general pairs, half hard ones; the mix of the VHDL core vectors
    /// (`examples/core_vectors.rs`).
    pub const DEFAULT: Mix = Mix {
        uniform: 2,
        biased: 3,
        special_biased: 1,
        specials: 1,
        normals: 1,
        normals_spread: 0,
        hard: 8,
        add: [2, 1, 1, 1],
        mul: [2, 1, 1],
        div: [2, 1, 1, 1],
        sqrt: [2, 1, 1],
    };
}

impl Default for Mix {
    fn default() -> Self {
        Mix::DEFAULT
    }
}

/// An index into `weights`, each drawn with its weight over their sum (at least 1).
fn pick(rng: &mut SplitMix64, weights: &[u32]) -> usize {
    // One draw below the sum, so that weights summing to a power of two cost no bias.
    let mut r = rng.below(weights.iter().sum());
    for (i, &w) in weights.iter().enumerate() {
        if r < w {
            return i;
        }
        r -= w;
    }
    unreachable!("r is below the sum of the weights")
}

/// One edge-biased operand pair for `kind`, drawn by [`Mix::DEFAULT`]. For the one-operand
/// kinds (sqrt, abs) `b` is meaningless: zero or random bits.
pub fn pair(kind: OpKind, rng: &mut SplitMix64) -> (u32, u32) {
    pair_with(kind, rng, &Mix::DEFAULT)
}

/// One edge-biased operand pair for `kind`, drawn by `mix`.
pub fn pair_with(kind: OpKind, rng: &mut SplitMix64, mix: &Mix) -> (u32, u32) {
    let classes = [
        mix.uniform,
        mix.biased,
        mix.special_biased,
        mix.specials,
        mix.normals,
        mix.normals_spread,
        mix.hard,
    ];
    match pick(rng, &classes) {
        0 => (rng.next_u32(), rng.next_u32()),
        1 => (biased(rng), biased(rng)),
        2 => {
            if rng.bit() {
                (special(rng), biased(rng))
            } else {
                (biased(rng), special(rng))
            }
        }
        3 => (special(rng), special(rng)),
        4 => {
            let e = 1 + rng.below(254);
            (normal(rng, e, e), normal(rng, 1, 254))
        }
        5 => {
            let e = match rng.below(4) {
                0 => 1 + rng.below(40),
                1 => 214 + rng.below(41),
                _ => 1 + rng.below(254),
            };
            (normal(rng, e, e), normal(rng, 1, 254))
        }
        _ => hard_pair(kind, rng, mix),
    }
}

/// A pair aimed at the hard cases of `kind`, by `mix`'s weights for it; for comparisons
/// [`cmp_pair`]s, for abs [`biased`] operands.
fn hard_pair(kind: OpKind, rng: &mut SplitMix64, mix: &Mix) -> (u32, u32) {
    let (a, b) = match kind {
        OpKind::Add | OpKind::Sub => match pick(rng, &mix.add) {
            0 => add_tie(rng),
            1 => add_cancel(rng),
            2 => exp_diff01(rng),
            _ => add_underflow(rng),
        },
        OpKind::Mul => match pick(rng, &mix.mul) {
            0 => mul_tie(rng),
            1 => mul_edge(rng),
            _ => mul_underflow(rng),
        },
        OpKind::Div => match pick(rng, &mix.div) {
            0 => div_near_tie(rng),
            1 => div_exact(rng),
            2 => div_edge(rng),
            _ => div_underflow(rng),
        },
        OpKind::Sqrt => match pick(rng, &mix.sqrt) {
            0 => (sqrt_near_tie(rng), 0),
            1 => (sqrt_square(rng), 0),
            _ => (biased(rng), 0),
        },
        OpKind::Abs => (biased(rng), 0),
        OpKind::Lt | OpKind::Le => cmp_pair(rng),
    };
    // The sum generators shape a + b; a - b needs b negated.
    if kind == OpKind::Sub {
        (a, b ^ SIGN)
    } else {
        (a, b)
    }
}

// What a pair reaches: the measures by which a test counts its hard cases.

/// The exact sum of two binary32 values `x` and `y` (as binary64), when binary64 holds it:
/// `None` when the sum is inexact in binary64 or not finite.
pub fn exact_sum(x: f64, y: f64) -> Option<f64> {
    // Knuth's TwoSum: err is what rounding s lost.
    let s = x + y;
    let bb = s - x;
    let err = (x - (s - bb)) + (y - bb);
    (err == 0.0 && s.is_finite()).then_some(s)
}

/// Whether the exact value `x` lies halfway between two neighbouring binary32 numbers
/// (subnormals included): a tie for round to nearest.
pub fn is_midpoint(x: f64) -> bool {
    if x == 0.0 || !x.is_finite() || x.abs() >= 2f64.powi(128) {
        return false;
    }
    if x.abs() < 2f64.powi(-126) {
        let scaled = x.abs() * 2f64.powi(150);
        return scaled.fract() == 0.0 && scaled % 2.0 == 1.0;
    }
    let m = (x.to_bits() & ((1 << 52) - 1)) | (1 << 52);
    53 - m.trailing_zeros() == 25
}

/// Whether a binary64 approximation `x` of a quotient or root lies within 2^-13 of an
/// ulp of a binary32 midpoint (normal range only): a near tie, the hard case of an
/// operation whose results are never exact ties.
pub fn is_near_midpoint(x: f64) -> bool {
    if !x.is_finite() || x.abs() < 2f64.powi(-126) || x.abs() >= 2f64.powi(128) {
        return false;
    }
    let low = x.to_bits() & ((1 << 29) - 1);
    low.abs_diff(1 << 28) <= 1 << 16
}
