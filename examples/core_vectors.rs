//! Writes the vectors with which `hdl/tb/tb_fp_cores.vhd` checks the behavioural models of
//! the Intel floating-point cores (`hdl/cores/`) against the crate's arithmetic.
//!
//! ```text
//! cargo run --release --example core_vectors -- DIR [COUNT]
//! ```
//!
//! For every operation of [`OpKind::ALL`] it writes two files into `DIR`:
//!
//! - `fp_<op>.txt`: `COUNT` lines (default 100,000) `a b expected` in hex, the expected
//!   word computed by [`Arith::op`] in the thesis's configuration ([`Arith::default`]:
//!   binary32, round to nearest even, Intel conditioning). A comparator's expected word
//!   is 0 or 1; `b` is 0 for the one-operand cores. The first lines are directed: every
//!   pair of a table of special values of both signs and the pairs that pin down the
//!   choices of `docs/arithmetic.md`; the rest are drawn edge-biased, the way Berkeley
//!   TestFloat and FloPoCo's test benches draw them (and as `tests/arith_crosscheck.rs`
//!   does): ties, cancellation, exponent differences 0 and 1, results around 2^-126 and
//!   the overflow threshold, subnormals, zeros, infinities and NaNs, plus uniform bits.
//! - `fp_<op>.cycles.txt`: `CYCLES` lines `rst en a b q`, one per clock cycle, for a core
//!   with the thesis's latency: `rst` 1 pulses `areset` before the cycle's rising edge, 2
//!   holds it across the edge, 0 leaves it low; `q` is [`IpCore::q`] after the edge.
//!
//! The generator is a seeded splitmix64, so the files are the same on every run. A
//! summary of what the drawn vectors cover is printed on standard error.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use normal_rtl::arith::{Arith, ArithConfig, Conditioning, OpKind};
use normal_rtl::ip::{IpCore, thesis_latency};

/// Operand pairs per operation unless the command line says otherwise.
const DEFAULT_COUNT: usize = 100_000;
/// Cycles of the cycle-level check per core.
const CYCLES: usize = 400;

const SIGN: u32 = 0x8000_0000;
const MIN_NORMAL: u32 = 0x0080_0000;

/// The entity (and file) name of a core.
fn entity(kind: OpKind) -> &'static str {
    match kind {
        OpKind::Add => "fp_add",
        OpKind::Sub => "fp_sub",
        OpKind::Mul => "fp_mul",
        OpKind::Div => "fp_div",
        OpKind::Sqrt => "fp_sqrt",
        OpKind::Abs => "fp_abs",
        OpKind::Lt => "fp_lt",
        OpKind::Le => "fp_le",
    }
}

fn unary(kind: OpKind) -> bool {
    matches!(kind, OpKind::Sqrt | OpKind::Abs)
}

// ---------------------------------------------------------------------------------------
// Random numbers.

/// splitmix64.
struct Rng(u64);

impl Rng {
    fn new(stream: u64) -> Self {
        Rng(0x00C0_FFEE_0013 ^ stream.wrapping_mul(0xA076_1D64_78BD_642F))
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn u32(&mut self) -> u32 {
        (self.next() >> 32) as u32
    }
    /// Uniform in `0..n`.
    fn below(&mut self, n: u32) -> u32 {
        (((self.next() >> 32) * u64::from(n)) >> 32) as u32
    }
    fn bit(&mut self) -> bool {
        self.next() >> 63 != 0
    }
    fn sign(&mut self) -> u32 {
        if self.bit() { SIGN } else { 0 }
    }
    /// An odd number of exactly `k >= 1` bits.
    fn odd_with_bits(&mut self, k: u32) -> u64 {
        if k == 1 {
            return 1;
        }
        (1 << (k - 1)) | (self.next() & ((1 << (k - 1)) - 1)) | 1
    }
}

// ---------------------------------------------------------------------------------------
// Operands.

/// Magnitudes that every pair of is tried, with both signs.
const SPECIALS: [u32; 26] = [
    0x0000_0000, // zero
    0x0000_0001, // smallest subnormal
    0x0000_0002,
    0x0040_0000,
    0x007F_FFFF, // largest subnormal
    0x0080_0000, // smallest normal
    0x0080_0001,
    0x00FF_FFFF,
    0x0100_0000,
    0x3380_0000, // 2^-24
    0x3F00_0000, // 0.5
    0x3F7F_FFFF, // 1 - 2^-24
    0x3F80_0000, // 1
    0x3F80_0001, // 1 + 2^-23
    0x3FFF_FFFF,
    0x4000_0000, // 2
    0x4B00_0000, // 2^23
    0x7F00_0000, // 2^127
    0x7F7F_FFFF, // largest normal
    0x7F80_0000, // infinity
    0x7FC0_0000, // quiet NaNs
    0x7FC0_0001,
    0x7FFF_FFFF,
    0x7F80_0001, // signalling NaNs
    0x7FA0_0000,
    0x7FBF_FFFF,
];

fn special(rng: &mut Rng) -> u32 {
    SPECIALS[rng.below(SPECIALS.len() as u32) as usize] | rng.sign()
}

/// TestFloat-style: exponent and significand drawn from boundary classes.
fn biased(rng: &mut Rng) -> u32 {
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
        5 => rng.u32() & ((1 << rng.below(24)) - 1),
        6 => 0x7F_FFFF & !(rng.u32() & ((1 << rng.below(24)) - 1)),
        _ => rng.u32() & 0x7F_FFFF,
    };
    rng.sign() | (exp << 23) | frac
}

/// A normal number with a random biased exponent in `lo..=hi`.
fn normal(rng: &mut Rng, lo: u32, hi: u32) -> u32 {
    let exp = lo + rng.below(hi - lo + 1);
    rng.sign() | (exp << 23) | (rng.u32() & 0x7F_FFFF)
}

/// `bits` moved by up to `k` units in the last place either way, within its sign.
fn nudge(rng: &mut Rng, bits: u32, k: u32) -> u32 {
    let mag = (bits & !SIGN) as i64 + i64::from(rng.below(2 * k + 1)) - i64::from(k);
    (bits & SIGN) | mag.clamp(1, 0x7F7F_FFFF) as u32
}

/// A value within a few units of 2^-126's last place of +-2^-126 (a binary64, exact).
fn near_min_normal(rng: &mut Rng) -> f64 {
    let k = f64::from(rng.below(17)) - 8.0;
    2f64.powi(-126) * (1.0 + k * 2f64.powi(-25))
}

/// `a + b` an exact tie: `b` is an odd multiple of half `a`'s last place.
fn add_tie(rng: &mut Rng) -> (u32, u32) {
    let ea = 2 + rng.below(253);
    let a = rng.sign() | (ea << 23) | (rng.u32() & 0x7F_FFFF);
    let k = 1 + rng.below(24);
    let v = rng.odd_with_bits(k) as f64 * 2f64.powi(ea as i32 - 151);
    (a, (v as f32).to_bits() | rng.sign())
}

/// `a + b` cancels: `b` is close to `-a`.
fn add_cancel(rng: &mut Rng) -> (u32, u32) {
    let a = normal(rng, 1, 254);
    let close = match rng.below(4) {
        0 => a.wrapping_add(rng.below(9)).wrapping_sub(4),
        1 => {
            let mask = (1u32 << (1 + rng.below(23))) - 1;
            (a & !mask) | (rng.u32() & mask)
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
fn exp_diff01(rng: &mut Rng) -> (u32, u32) {
    let ea = 2 + rng.below(252);
    let eb = ea + rng.below(3) - 1;
    let a = rng.sign() | (ea << 23) | (rng.u32() & 0x7F_FFFF);
    let b = rng.sign() | (eb << 23) | (rng.u32() & 0x7F_FFFF);
    (a, b)
}

/// Sums around 2^-126: tiny normals of either sign, so that the exact sum is a subnormal
/// (flushed), zero, or just above the smallest normal.
fn add_underflow(rng: &mut Rng) -> (u32, u32) {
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
fn result_exp(rng: &mut Rng) -> i32 {
    match rng.below(4) {
        0 => -26 + rng.below(30) as i32,
        1 => 250 + rng.below(8) as i32,
        _ => 1 + rng.below(254) as i32,
    }
}

/// `a * b` an exact tie: odd significands c and d with c * d of exactly 25 bits.
fn mul_tie(rng: &mut Rng) -> (u32, u32) {
    loop {
        let kc = 1 + rng.below(24);
        let kd = 25 - kc + rng.below(2);
        if !(1..=24).contains(&kd) {
            continue;
        }
        let c = rng.odd_with_bits(kc);
        let d = rng.odd_with_bits(kd);
        if 64 - (c * d).leading_zeros() != 25 {
            continue;
        }
        let sa = (c << (24 - kc)) as u32 & 0x7F_FFFF;
        let sb = (d << (24 - kd)) as u32 & 0x7F_FFFF;
        let ea = 1 + rng.below(254);
        let eb = partner_exp(ea, result_exp(rng), true);
        return (rng.sign() | (ea << 23) | sa, rng.sign() | (eb << 23) | sb);
    }
}

/// Products around the underflow and overflow thresholds.
fn mul_edge(rng: &mut Rng) -> (u32, u32) {
    let ea = 1 + rng.below(254);
    let eb = partner_exp(ea, result_exp(rng), true);
    (
        rng.sign() | (ea << 23) | (rng.u32() & 0x7F_FFFF),
        rng.sign() | (eb << 23) | (rng.u32() & 0x7F_FFFF),
    )
}

/// Products within a few ulps of 2^-126: some round up to it from below, some flush.
fn mul_underflow(rng: &mut Rng) -> (u32, u32) {
    // b = t / a is normal for a in [2^-126, 1].
    let a = normal(rng, 1, 127);
    let t = near_min_normal(rng);
    let b = (t / f64::from(f32::from_bits(a)).abs()) as f32;
    (a, nudge(rng, b.to_bits(), 2) | rng.sign())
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
fn div_near_tie(rng: &mut Rng) -> (u32, u32) {
    loop {
        let m = rng.odd_with_bits(25);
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
            rng.sign() | (ea << 23) | (asig as u32 & 0x7F_FFFF),
            rng.sign() | (eb << 23) | (bsig as u32 & 0x7F_FFFF),
        );
    }
}

/// Exact quotients: small integer multiples.
fn div_exact(rng: &mut Rng) -> (u32, u32) {
    let b = normal(rng, 60, 190) & !0xFF;
    let k = 1 + rng.below(255);
    ((f32::from_bits(b) * k as f32).to_bits(), b)
}

fn div_edge(rng: &mut Rng) -> (u32, u32) {
    let eb = 1 + rng.below(254);
    let ea = partner_exp(eb, result_exp(rng), false);
    (
        rng.sign() | (ea << 23) | (rng.u32() & 0x7F_FFFF),
        rng.sign() | (eb << 23) | (rng.u32() & 0x7F_FFFF),
    )
}

/// Quotients within a few ulps of 2^-126. The only quotient of two binary32 numbers
/// strictly between 2^-126 - 2^-149 and 2^-126 is the tie 2^-126 - 2^-150, from
/// (2^24 - 1) * 2^k over a power of two (a / b = 1 - d with 0 < d <= 2^-24 needs a
/// significand of 2 * mb - 1 over mb = 2^23), so that tie is drawn as such.
fn div_underflow(rng: &mut Rng) -> (u32, u32) {
    if rng.below(4) == 0 {
        let ea = 1 + rng.below(127);
        return (
            rng.sign() | (ea << 23) | 0x7F_FFFF,
            rng.sign() | ((ea + 127) << 23),
        );
    }
    // b = a / t is normal for a in [2^-126, 2).
    let a = normal(rng, 1, 127);
    let t = near_min_normal(rng);
    let b = (f64::from(f32::from_bits(a)).abs() / t) as f32;
    (a, nudge(rng, b.to_bits(), 2) | rng.sign())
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
fn sqrt_near_tie(rng: &mut Rng) -> u32 {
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
fn sqrt_square(rng: &mut Rng) -> u32 {
    let k = 1 + rng.below(4095);
    let scale = 2f32.powi(2 * (rng.below(100) as i32 - 50));
    (((k * k) as f32) * scale)
        .to_bits()
        .wrapping_add(rng.below(3))
        .wrapping_sub(1)
}

/// Comparison operands: equal, equal but for the sign, neighbours, exponents 0 or 1 apart,
/// subnormals against zeros.
fn cmp_pair(rng: &mut Rng) -> (u32, u32) {
    let a = match rng.below(3) {
        0 => biased(rng),
        1 => special(rng),
        _ => rng.u32(),
    };
    let b = match rng.below(6) {
        0 => a,
        1 => a ^ SIGN,
        2 => a.wrapping_add(rng.below(5)).wrapping_sub(2),
        3 => return exp_diff01(rng),
        4 => rng.sign() | (rng.u32() & 0x7F_FFFF) >> rng.below(24),
        _ => biased(rng),
    };
    (a, b)
}

/// One edge-biased operand pair for `kind`.
fn pair(kind: OpKind, rng: &mut Rng) -> (u32, u32) {
    let (a, b) = match rng.below(16) {
        0 | 1 => return (rng.u32(), rng.u32()),
        2..=4 => return (biased(rng), biased(rng)),
        5 => {
            if rng.bit() {
                return (special(rng), biased(rng));
            }
            return (biased(rng), special(rng));
        }
        6 => return (special(rng), special(rng)),
        7 => {
            let e = 1 + rng.below(254);
            return (normal(rng, e, e), normal(rng, 1, 254));
        }
        _ => match kind {
            OpKind::Add | OpKind::Sub => match rng.below(5) {
                0 | 1 => add_tie(rng),
                2 => add_cancel(rng),
                3 => exp_diff01(rng),
                _ => add_underflow(rng),
            },
            OpKind::Mul => match rng.below(4) {
                0 | 1 => mul_tie(rng),
                2 => mul_edge(rng),
                _ => mul_underflow(rng),
            },
            OpKind::Div => match rng.below(5) {
                0 | 1 => div_near_tie(rng),
                2 => div_exact(rng),
                3 => div_edge(rng),
                _ => div_underflow(rng),
            },
            OpKind::Sqrt => match rng.below(4) {
                0 | 1 => (sqrt_near_tie(rng), 0),
                2 => (sqrt_square(rng), 0),
                _ => (biased(rng), 0),
            },
            OpKind::Abs => (biased(rng), 0),
            OpKind::Lt | OpKind::Le => cmp_pair(rng),
        },
    };
    // The sum generators shape a + b; a - b needs b negated.
    if kind == OpKind::Sub {
        (a, b ^ SIGN)
    } else {
        (a, b)
    }
}

/// Pairs that pin down each choice of `docs/arithmetic.md` (also asserted, with their
/// expected results, by `tests/arith_choices.rs`).
fn choices(kind: OpKind) -> Vec<(u32, u32)> {
    let mut v = vec![
        // Zeros of both signs, each against each.
        (0x0000_0000, 0x0000_0000),
        (0x0000_0000, 0x8000_0000),
        (0x8000_0000, 0x0000_0000),
        (0x8000_0000, 0x8000_0000),
        // Subnormal operands read as zeros of their sign.
        (0x8000_0001, 0x0000_0000),
        (0x807F_FFFF, 0x8000_0000),
        (0x0000_0001, 0x0000_0002),
        (0x8000_0001, 0x0000_0001),
        (0x3F80_0000, 0x007F_FFFF),
        (0x007F_FFFF, 0x3F80_0000),
        // Infinity against a subnormal (a zero once flushed) and against zeros.
        (0x7F80_0000, 0x0000_0001),
        (0xFF80_0000, 0x8040_0000),
        (0x0000_0001, 0x7F80_0000),
        (0x7F80_0000, 0x8000_0000),
        (0x7F80_0000, 0xFF80_0000),
        (0x7F80_0000, 0x7F80_0000),
        // NaN operands of several payloads and both signs, and 1.
        (0x7FC0_0000, 0x3F80_0000),
        (0xFFC0_0001, 0x3F80_0000),
        (0x3F80_0000, 0x7F80_0001),
        (0xFF80_0001, 0xFFFF_FFFF),
        (0x7FBF_FFFF, 0x7F80_0000),
    ];
    v.extend(match kind {
        OpKind::Add | OpKind::Sub => {
            let s = if kind == OpKind::Sub { SIGN } else { 0 };
            vec![
                // Exact zero sums: +0, however the operands are signed.
                (0x3F80_0000, 0xBF80_0000 ^ s),
                (0xBF80_0000, 0x3F80_0000 ^ s),
                // Subnormal sums flush to a zero of the sum's sign.
                (0x0080_0001, 0x8080_0000 ^ s),
                (0x8080_0001, 0x0080_0000 ^ s),
                // Smallest normal sums are kept.
                (0x0100_0000, 0x8080_0000 ^ s),
                (0x0040_0000, 0x0080_0000 ^ s),
                // Overflow: a tie above the largest normal, and less than half an ulp.
                (0x7F7F_FFFF, 0x7300_0000 ^ s),
                (0x7F7F_FFFF, 0x72FF_FFFF ^ s),
                (0xFF7F_FFFF, 0xFF7F_FFFF ^ s),
            ]
        }
        OpKind::Mul => vec![
            // (1 - 2^-24) * 2^-126: the tie 2^-126 - 2^-150 rounds to the even 2^-126.
            (0x3F7F_FFFF, 0x0080_0000),
            (0xBF7F_FFFF, 0x0080_0000),
            // Just below 2^-126, by less than 2^-150 (so rounding to 2^-126) but more
            // than 2^-151; and by 2^-172.
            (0x3F7F_F448, 0x0080_05DC),
            (0x3F7F_FFFE, 0x0080_0001),
            // (1 - 2^-23) * 2^-126 = 2^-126 - 2^-149: a subnormal, flushed.
            (0x3F7F_FFFE, 0x0080_0000),
            (0x3F7F_FFFE, 0x8080_0000),
            // (1 - 3 * 2^-24) * 2^-126: a tie between subnormals, flushed.
            (0x3F7F_FFFD, 0x0080_0000),
            // 2^-126 * 0.5: a subnormal of either sign.
            (0x0080_0000, 0x3F00_0000),
            (0x8080_0000, 0x3F00_0000),
            // Overflow to infinity.
            (0x7F7F_FFFF, 0x4000_0000),
            (0xFF7F_FFFF, 0x3F80_0001),
            // Far below the smallest subnormal.
            (0x0080_0000, 0x0080_0000),
            (0x8080_0000, 0x0080_0000),
        ],
        OpKind::Div => vec![
            // (2^-125 - 2^-149) / 2 = 2^-126 - 2^-150: rounds to the even 2^-126.
            (0x00FF_FFFF, 0x4000_0000),
            (0x80FF_FFFF, 0x4000_0000),
            // 2^-126 / (1 + 2^-23): just below 2^-126 - 2^-149 + 2^-150, flushed.
            (0x0080_0000, 0x3F80_0001),
            (0x0080_0000, 0xBF80_0001),
            // 2^-126 / 2: a subnormal, flushed, of either sign.
            (0x0080_0000, 0x4000_0000),
            (0x0080_0000, 0xC000_0000),
            // Zero and subnormal divisors.
            (0x3F80_0000, 0x0000_0001),
            (0xBF80_0000, 0x0000_0000),
            (0x0000_0000, 0x0000_0000),
            (0x0000_0001, 0x8000_0001),
            // Overflow to infinity.
            (0x7F7F_FFFF, 0x3F00_0000),
            (0x7F00_0000, 0x0080_0000),
        ],
        OpKind::Sqrt => vec![
            (0x8000_0000, 0),
            (0x8000_0001, 0),
            (0x0000_0001, 0),
            (0xBF80_0000, 0),
            (0x8080_0000, 0),
            (0xFF80_0000, 0),
            (0x7F80_0000, 0),
            (0x4080_0000, 0),
            (0x0080_0000, 0),
            (0x7F7F_FFFF, 0),
        ],
        OpKind::Abs => vec![
            (0xFFC0_0001, 0),
            (0xFF80_0001, 0),
            (0xFFFF_FFFF, 0),
            (0x7FA0_0000, 0),
            (0x7F80_0001, 0),
            (0xFF80_0000, 0),
            (0x8000_0001, 0),
            (0x807F_FFFF, 0),
            (0x8080_0000, 0),
        ],
        OpKind::Lt | OpKind::Le => vec![
            (0x3F80_0000, 0x3F80_0000),
            (0x3F80_0000, 0x3F80_0001),
            (0x3F80_0001, 0x3F80_0000),
            (0xBF80_0000, 0x3F80_0000),
            (0x3F80_0000, 0xBF80_0000),
            (0x0080_0000, 0x007F_FFFF),
            (0x807F_FFFF, 0x0080_0000),
            (0xFF80_0000, 0x7F80_0000),
            (0x7F80_0000, 0x7F80_0000),
            (0x7FC0_0000, 0x7FC0_0000),
        ],
    });
    if unary(kind) {
        for p in &mut v {
            p.1 = 0;
        }
        v.sort_unstable();
        v.dedup();
    }
    v
}

/// The directed pairs: the choices, then every pair of special values.
fn directed(kind: OpKind) -> Vec<(u32, u32)> {
    let mut v = choices(kind);
    let signed: Vec<u32> = SPECIALS.iter().flat_map(|&m| [m, m | SIGN]).collect();
    if unary(kind) {
        v.extend(signed.iter().map(|&a| (a, 0)));
    } else {
        for &a in &signed {
            v.extend(signed.iter().map(|&b| (a, b)));
        }
    }
    v
}

// ---------------------------------------------------------------------------------------
// Coverage.

/// What the vectors of one operation exercise, counted from the IEEE result (no flushing)
/// and the Intel one.
#[derive(Default)]
struct Coverage {
    ties: u64,
    near_ties: u64,
    flushed: u64,
    up_to_min_normal: u64,
    overflows: u64,
    nans: u64,
    subnormal_operands: u64,
}

/// The exact sum of two binary32 values in binary64, when it is representable.
fn exact_sum(x: f64, y: f64) -> Option<f64> {
    let s = x + y;
    let bb = s - x;
    let err = (x - (s - bb)) + (y - bb);
    (err == 0.0 && s.is_finite()).then_some(s)
}

/// Whether the exact value `x` lies halfway between two neighbouring binary32 numbers
/// (subnormals included).
fn is_midpoint(x: f64) -> bool {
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
/// ulp of a binary32 midpoint (normal range only).
fn is_near_midpoint(x: f64) -> bool {
    if !x.is_finite() || x.abs() < 2f64.powi(-126) || x.abs() >= 2f64.powi(128) {
        return false;
    }
    let low = x.to_bits() & ((1 << 29) - 1);
    low.abs_diff(1 << 28) <= 1 << 16
}

impl Coverage {
    fn note(&mut self, kind: OpKind, ieee: &Arith, a: u32, b: u32, r: u32) {
        let sub = |v: u32| v & 0x7F80_0000 == 0 && v & 0x7F_FFFF != 0;
        self.subnormal_operands += u64::from(sub(a) || (!unary(kind) && sub(b)));
        if matches!(kind, OpKind::Abs | OpKind::Lt | OpKind::Le) {
            return;
        }
        // The IEEE operation on the flushed operands.
        let flush = |v: u32| if sub(v) { v & SIGN } else { v };
        let (fa, fb) = (flush(a), flush(b));
        let raw = ieee.op(kind, fa, fb);
        self.flushed += u64::from(sub(raw));
        self.nans += u64::from(r & 0x7FFF_FFFF > 0x7F80_0000);
        // Finite operands, an infinite result, and no division by zero.
        let finite = |v: u32| v & 0x7F80_0000 != 0x7F80_0000;
        let by_zero = kind == OpKind::Div && fb & !SIGN == 0;
        self.overflows +=
            u64::from(finite(fa) && finite(fb) && !by_zero && r & !SIGN == 0x7F80_0000);
        let (x, y) = (f64::from(f32::from_bits(fa)), f64::from(f32::from_bits(fb)));
        let exact = match kind {
            OpKind::Add => exact_sum(x, y),
            OpKind::Sub => exact_sum(x, -y),
            OpKind::Mul => Some(x * y),
            _ => None,
        };
        if let Some(e) = exact {
            self.ties += u64::from(is_midpoint(e));
            self.up_to_min_normal +=
                u64::from(r & !SIGN == MIN_NORMAL && e.abs() < 2f64.powi(-126));
        }
        match kind {
            OpKind::Div => self.near_ties += u64::from(is_near_midpoint(x / y)),
            OpKind::Sqrt => self.near_ties += u64::from(is_near_midpoint(x.sqrt())),
            _ => {}
        }
        if kind == OpKind::Div && r & !SIGN == MIN_NORMAL {
            // The binary64 quotient is within 2^-53 relative of the exact one, far less
            // than the distance from 2^-126 of any quotient that is not 2^-126 itself.
            self.up_to_min_normal += u64::from((x / y).abs() < 2f64.powi(-126));
        }
    }
}

// ---------------------------------------------------------------------------------------
// Output.

fn write_vectors(dir: &Path, kind: OpKind, count: usize, arith: &Arith) -> std::io::Result<()> {
    let ieee = Arith::new(ArithConfig {
        conditioning: Conditioning::IEEE,
        ..ArithConfig::default()
    })
    .expect("the IEEE conditioning is valid");
    let mut rng = Rng::new(kind as u64);
    let mut pairs = directed(kind);
    pairs.truncate(count);
    while pairs.len() < count {
        let (a, b) = pair(kind, &mut rng);
        pairs.push((a, if unary(kind) { 0 } else { b }));
    }
    let path = dir.join(format!("{}.txt", entity(kind)));
    let mut w = BufWriter::new(File::create(&path)?);
    let mut cov = Coverage::default();
    for &(a, b) in &pairs {
        let r = arith.op(kind, a, b);
        cov.note(kind, &ieee, a, b, r);
        writeln!(w, "{a:08x} {b:08x} {r:08x}")?;
    }
    w.flush()?;
    eprintln!(
        "core_vectors: {} {} pairs: {} ties, {} near ties, {} subnormal operands, \
         {} results flushed, {} rounded up to 2^-126, {} overflows, {} NaN results",
        entity(kind),
        pairs.len(),
        cov.ties,
        cov.near_ties,
        cov.subnormal_operands,
        cov.flushed,
        cov.up_to_min_normal,
        cov.overflows,
        cov.nans
    );
    Ok(())
}

/// A cycle sequence: the pipeline filled from reset with fewer than `latency` enabled
/// edges, then random enables and resets, with operands whose results differ.
fn write_cycles(dir: &Path, kind: OpKind, arith: &Arith) -> std::io::Result<()> {
    let latency = thesis_latency(kind);
    let mut core = IpCore::new(kind, latency);
    let mut rng = Rng::new(0x100 + kind as u64);
    let path = dir.join(format!("{}.cycles.txt", entity(kind)));
    let mut w = BufWriter::new(File::create(&path)?);
    for cycle in 0..CYCLES {
        let (rst, en) = match cycle {
            // Power-up reset, then a run of enabled edges longer than the latency.
            0 => (1, true),
            1..=20 => (0, true),
            // A reset while the pipeline is full, then edges with the enable off.
            21 => (1, true),
            22..=24 => (0, false),
            _ => {
                let rst = match rng.below(32) {
                    0 => 1,
                    1 => 2,
                    _ => 0,
                };
                (rst, rng.below(4) != 0)
            }
        };
        let (a, b) = match kind {
            OpKind::Lt | OpKind::Le => cmp_pair(&mut rng),
            _ => (normal(&mut rng, 100, 150), normal(&mut rng, 100, 150)),
        };
        let b = if unary(kind) { 0 } else { b };
        match rst {
            1 => {
                core.areset();
                core.clock(arith, en, a, b);
            }
            // areset high across the edge: the stages stay cleared whatever `en` is.
            2 => core.areset(),
            _ => core.clock(arith, en, a, b),
        }
        writeln!(w, "{rst} {} {a:08x} {b:08x} {:08x}", u8::from(en), core.q())?;
    }
    w.flush()
}

fn main() -> std::io::Result<()> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| {
        eprintln!("usage: core_vectors DIR [COUNT]");
        std::process::exit(2)
    }));
    let count = match args.next() {
        Some(s) => s.parse().unwrap_or_else(|_| {
            eprintln!("core_vectors: COUNT must be a number, not {s:?}");
            std::process::exit(2)
        }),
        None => DEFAULT_COUNT,
    };
    std::fs::create_dir_all(&dir)?;
    let arith = Arith::default();
    for kind in OpKind::ALL {
        write_vectors(&dir, kind, count, &arith)?;
        write_cycles(&dir, kind, &arith)?;
    }
    Ok(())
}
