//! The native and SoftFloat backends against each other, bit for bit, on operands biased
//! the way Berkeley TestFloat and FloPoCo's test benches bias them; bfloat16 against an
//! independent binary32 round-to-odd oracle in every rounding direction; and directed
//! roundings on hand-computed cases.
//!
//! The binary32 pairs are [`normal_rtl::generate::operands`]'s, the generator a seeded
//! SplitMix64, so every run checks the same pairs; set `ARITH_SEED` to check others. Run
//! with `--nocapture` to see the counts.

use normal_rtl::arith::{
    Arith, ArithConfig, Backend, Conditioning, Flags, Format, OpKind, Rounding, from_f64, is_nan,
    sign_bit,
};
use normal_rtl::generate::SplitMix64;
use normal_rtl::generate::operands::{
    Mix, exact_sum, is_midpoint, is_near_midpoint, odd_with_bits, pair_with,
};
use softfloat_wrapper::{ExceptionFlags, F32, Float, RoundingMode};
use std::time::Instant;

/// binary32 pairs per operation and per conditioning.
const PAIRS_B32: usize = 1 << 21;
/// binary16 / bfloat16 pairs per operation and per conditioning.
const PAIRS_16: usize = 200_000;
/// bfloat16 pairs per operation and per rounding direction against the oracle.
const PAIRS_ORACLE: usize = 100_000;

// ---------------------------------------------------------------------------------------
// Random numbers.

/// The binary32 pairs' mix: [`Mix::DEFAULT`] with, of the hard pairs, more ties,
/// cancellations and edges (DEFAULT also aims at results around 2^-126, covered here by the
/// other pairs), and more uniform words and spread exponents, for overflows.
const MIX: Mix = {
    let mut m = Mix::DEFAULT;
    // More uniform words and spread exponents, for overflows.
    (m.uniform, m.normals, m.normals_spread) = (4, 0, 1);
    // None aimed at results around 2^-126 (the others reach them); more near ties of roots.
    (m.add[3], m.mul[2], m.div[3], m.sqrt[0]) = (0, 0, 0, 3);
    m
};

/// Stream `stream` of the seed `ARITH_SEED` names (a fixed one by default).
fn seeded(stream: u64) -> SplitMix64 {
    let seed = std::env::var("ARITH_SEED")
        .ok()
        .and_then(|s| s.parse::<u64>().ok())
        .unwrap_or(0x00C0_FFEE_2024);
    SplitMix64::with_stream(seed, stream)
}

// ---------------------------------------------------------------------------------------
// Coverage measures.

#[derive(Default)]
struct Coverage {
    ties: u64,
    near_ties: u64,
    subnormal_results: u64,
    overflows: u64,
    invalid: u64,
    nan_results: u64,
    /// Sums and differences of normal operands whose exponents differ by 0 or 1.
    exp_diff01: u64,
    /// Sums and differences losing at least 8 leading bits to cancellation.
    cancellations: u64,
}

impl Coverage {
    fn note32(&mut self, kind: OpKind, a: u32, b: u32, r: u32, fl: Flags) {
        let (x, y) = (f32::from_bits(a) as f64, f32::from_bits(b) as f64);
        match kind {
            OpKind::Add => self.ties += exact_sum(x, y).is_some_and(is_midpoint) as u64,
            OpKind::Sub => self.ties += exact_sum(x, -y).is_some_and(is_midpoint) as u64,
            OpKind::Mul => self.ties += is_midpoint(x * y) as u64,
            OpKind::Div => self.near_ties += is_near_midpoint(x / y) as u64,
            OpKind::Sqrt => self.near_ties += is_near_midpoint(x.sqrt()) as u64,
            _ => {}
        }
        if matches!(kind, OpKind::Add | OpKind::Sub) {
            let exp = |v: u32| (v >> 23) & 0xFF;
            let normal = |v: u32| (1..0xFF).contains(&exp(v));
            if normal(a) && normal(b) {
                self.exp_diff01 += (exp(a).abs_diff(exp(b)) <= 1) as u64;
                let finite_nonzero = r & 0x7FFF_FFFF != 0 && exp(r) != 0xFF;
                self.cancellations += (finite_nonzero && exp(r) + 8 <= exp(a).max(exp(b))) as u64;
            }
        }
        let is_cmp = matches!(kind, OpKind::Lt | OpKind::Le);
        if !is_cmp {
            self.subnormal_results += (r & 0x7F80_0000 == 0 && r & 0x7F_FFFF != 0) as u64;
            self.nan_results += is_nan(Format::Binary32, r) as u64;
        }
        self.overflows += fl.overflow as u64;
        self.invalid += fl.invalid as u64;
    }
}

// ---------------------------------------------------------------------------------------
// The cross-check.

fn arith(format: Format, backend: Backend, rounding: Rounding, c: Conditioning) -> Arith {
    Arith::new(ArithConfig {
        format,
        rounding,
        backend,
        conditioning: c,
    })
    .expect("valid configuration")
}

fn name(kind: OpKind) -> &'static str {
    match kind {
        OpKind::Add => "add",
        OpKind::Sub => "sub",
        OpKind::Mul => "mul",
        OpKind::Div => "div",
        OpKind::Sqrt => "sqrt",
        OpKind::Abs => "abs",
        OpKind::Lt => "lt",
        OpKind::Le => "le",
    }
}

#[derive(Default)]
struct Tally {
    pairs: u64,
    mismatches: u64,
    /// Both results NaN with different bits (IEEE conditioning only, where it is allowed).
    nan_payload_diffs: u64,
    examples: Vec<String>,
}

impl Tally {
    /// Compares the two backends' results. With `nans_agree` (IEEE conditioning) two NaNs
    /// agree whatever their bits: IEEE 754 does not fix a NaN result's payload or sign,
    /// and Rust does not guarantee which NaN `f32` arithmetic returns (LLVM may commute
    /// the operands of + and *, and the hardware picks a payload), so only "is a NaN" is
    /// meaningful. Intel conditioning replaces every NaN by one pattern, so there the bits
    /// must agree.
    fn compare(&mut self, f: Format, a: u32, b: u32, native: u32, soft: u32, nans_agree: bool) {
        self.pairs += 1;
        if native == soft {
            return;
        }
        if nans_agree && is_nan(f, native) && is_nan(f, soft) {
            self.nan_payload_diffs += 1;
            return;
        }
        self.mismatches += 1;
        if self.examples.len() < 8 {
            self.examples.push(format!(
                "a={a:#010x} b={b:#010x} native={native:#010x} softfloat={soft:#010x}"
            ));
        }
    }
}

fn check_binary32(kind: OpKind) {
    let start = Instant::now();
    let ne = Rounding::NearestEven;
    let f = Format::Binary32;
    let nat_ieee = arith(f, Backend::Native, ne, Conditioning::IEEE);
    let soft_ieee = arith(f, Backend::SoftFloat, ne, Conditioning::IEEE);
    let nat_intel = arith(f, Backend::Native, ne, Conditioning::INTEL);
    let soft_intel = arith(f, Backend::SoftFloat, ne, Conditioning::INTEL);
    let is_cmp = matches!(kind, OpKind::Lt | OpKind::Le);
    let mut rng = seeded(kind as u64 + 1);
    let (mut ieee, mut intel) = (Tally::default(), Tally::default());
    let mut cov = Coverage::default();
    for _ in 0..PAIRS_B32 {
        let (a, b) = pair_with(kind, &mut rng, &MIX);
        let n = nat_ieee.op(kind, a, b);
        let (s, fl) = soft_ieee.op_flags(kind, a, b);
        ieee.compare(f, a, b, n, s, !is_cmp);
        cov.note32(kind, a, b, s, fl);
        let n = nat_intel.op(kind, a, b);
        let s = soft_intel.op(kind, a, b);
        intel.compare(f, a, b, n, s, false);
    }
    let k = name(kind);
    println!(
        "binary32 {k}: {} pairs, {} mismatches (Conditioning::IEEE; {} NaN results, {} NaN \
         pairs with different bits, allowed)",
        ieee.pairs, ieee.mismatches, cov.nan_results, ieee.nan_payload_diffs
    );
    println!(
        "binary32 {k}: {} pairs, {} mismatches (Conditioning::INTEL)",
        intel.pairs, intel.mismatches
    );
    println!(
        "binary32 {k}: coverage: {} exact ties, {} near-ties (< 2^-13 ulp), {} subnormal \
         results, {} overflows, {} invalid; {:.2} s",
        cov.ties,
        cov.near_ties,
        cov.subnormal_results,
        cov.overflows,
        cov.invalid,
        start.elapsed().as_secs_f64()
    );
    if matches!(kind, OpKind::Add | OpKind::Sub) {
        println!(
            "binary32 {k}: coverage: {} exponent differences of 0 or 1, {} cancellations of 8+ \
             bits",
            cov.exp_diff01, cov.cancellations
        );
    }
    assert_eq!(
        ieee.mismatches, 0,
        "binary32 {k} IEEE: {:#?}",
        ieee.examples
    );
    assert_eq!(
        intel.mismatches, 0,
        "binary32 {k} INTEL: {:#?}",
        intel.examples
    );
    assert!(ieee.pairs >= 1_000_000 && intel.pairs >= 1_000_000);
    if matches!(kind, OpKind::Add | OpKind::Sub) {
        assert!(
            cov.exp_diff01 > 100_000 && cov.cancellations > 20_000,
            "{k} coverage"
        );
    }
    match kind {
        OpKind::Add | OpKind::Sub | OpKind::Mul => assert!(cov.ties > 50_000, "{k} ties"),
        OpKind::Div | OpKind::Sqrt => assert!(cov.near_ties > 50_000, "{k} near-ties"),
        _ => {}
    }
}

#[test]
fn binary32_add() {
    check_binary32(OpKind::Add);
}
#[test]
fn binary32_sub() {
    check_binary32(OpKind::Sub);
}
#[test]
fn binary32_mul() {
    check_binary32(OpKind::Mul);
}
#[test]
fn binary32_div() {
    check_binary32(OpKind::Div);
}
#[test]
fn binary32_sqrt() {
    check_binary32(OpKind::Sqrt);
}
#[test]
fn binary32_lt() {
    check_binary32(OpKind::Lt);
}
#[test]
fn binary32_le() {
    check_binary32(OpKind::Le);
}

// ---------------------------------------------------------------------------------------
// binary16 and bfloat16.

/// The operations the backends compute: all but Abs, which clears the sign bit before any
/// backend is asked.
fn kinds() -> impl Iterator<Item = OpKind> {
    OpKind::ALL.into_iter().filter(|&k| k != OpKind::Abs)
}

/// Exponent and fraction widths.
fn widths(f: Format) -> (u32, u32) {
    match f {
        Format::Binary16 => (5, 10),
        Format::Bfloat16 => (8, 7),
        Format::Binary32 => (8, 23),
    }
}

/// A 16-bit operand: random bits, a boundary value, or TestFloat-style classes.
fn operand16(f: Format, rng: &mut SplitMix64) -> u32 {
    let (eb, fb) = widths(f);
    let emax = (1 << eb) - 1;
    let fmask = (1u32 << fb) - 1;
    let sign = u32::from(rng.bit()) << 15;
    match rng.below(8) {
        0..=2 => rng.next_u32() & 0xFFFF,
        3 => {
            let one = (emax >> 1) << fb;
            let v = [
                0,
                1,
                2,
                fmask,
                1 << fb,
                (1 << fb) | 1,
                (emax - 1) << fb | fmask,
                emax << fb,
                emax << fb | 1 << (fb - 1),
                emax << fb | 1,
                emax << fb | fmask,
                one,
                one - 1,
                one + 1,
                one - (1 << fb),
            ];
            v[rng.below(v.len() as u32) as usize] | sign
        }
        _ => {
            let exp = match rng.below(6) {
                0 => 0,
                1 => emax,
                2 => 1 + rng.below(2),
                3 => emax - 1 - rng.below(2),
                _ => rng.below(emax + 1),
            };
            let frac = match rng.below(5) {
                0 => 0,
                1 => fmask,
                2 => 1 << rng.below(fb),
                _ => rng.next_u32() & fmask,
            };
            sign | exp << fb | frac
        }
    }
}

fn pair16(kind: OpKind, f: Format, rng: &mut SplitMix64) -> (u32, u32) {
    let (eb, fb) = widths(f);
    let emax = (1 << eb) - 1;
    let a = operand16(f, rng);
    let b = match rng.below(8) {
        0..=3 => operand16(f, rng),
        4 => {
            (a ^ (u32::from(rng.bit()) << 15))
                .wrapping_add(rng.below(5))
                .wrapping_sub(2)
                & 0xFFFF
        }
        5 => {
            // Exponent difference 0 or 1.
            let e = ((a >> fb) & emax).clamp(1, emax - 2) + rng.below(2);
            (rng.next_u32() & 0x8000) | e << fb | (rng.next_u32() & ((1 << fb) - 1))
        }
        _ => {
            // a + b a tie: b an odd multiple of half a's last place.
            let bias = (emax >> 1) as i32;
            let ea = ((a >> fb) & emax).clamp(2, emax - 1) as i32;
            let s = ea - bias - fb as i32;
            let k = 1 + rng.below(fb + 1);
            let bint = odd_with_bits(rng, k);
            let b = from_f64(f, bint as f64 * 2f64.powi(s - 1)) | (rng.next_u32() & 0x8000);
            let a = (a & !(emax << fb)) | (ea as u32) << fb;
            return if kind == OpKind::Sub {
                (a, b ^ 0x8000)
            } else {
                (a, b)
            };
        }
    };
    (a, b)
}

fn check_16(f: Format) {
    let start = Instant::now();
    let ne = Rounding::NearestEven;
    let fname = if f == Format::Binary16 {
        "binary16"
    } else {
        "bfloat16"
    };
    for (ki, kind) in kinds().enumerate() {
        let is_cmp = matches!(kind, OpKind::Lt | OpKind::Le);
        let mut rng = seeded(100 + ki as u64 + 10 * f as u64);
        for (cname, c) in [("IEEE", Conditioning::IEEE), ("INTEL", Conditioning::INTEL)] {
            let native = arith(f, Backend::Native, ne, c);
            let soft = arith(f, Backend::SoftFloat, ne, c);
            let mut t = Tally::default();
            let mut nans = 0u64;
            for _ in 0..PAIRS_16 {
                let (a, b) = pair16(kind, f, &mut rng);
                let (n, s) = (native.op(kind, a, b), soft.op(kind, a, b));
                nans += u64::from(!is_cmp && is_nan(f, s));
                t.compare(f, a, b, n, s, !is_cmp && c.nan_bits.is_none());
            }
            println!(
                "{fname} {}: {} pairs, {} mismatches (Conditioning::{cname}; {nans} NaN \
                 results, {} NaN pairs with different bits)",
                name(kind),
                t.pairs,
                t.mismatches,
                t.nan_payload_diffs
            );
            assert_eq!(
                t.mismatches, 0,
                "{fname} {kind:?} {cname}: {:#?}",
                t.examples
            );
        }
    }
    println!("{fname}: {:.2} s", start.elapsed().as_secs_f64());
}

#[test]
fn binary16_native_and_softfloat_agree() {
    check_16(Format::Binary16);
}

#[test]
fn bfloat16_native_and_softfloat_agree() {
    check_16(Format::Bfloat16);
}

// ---------------------------------------------------------------------------------------
// bfloat16 against an independent oracle.

/// bfloat16 through SoftFloat's binary32, independently of the crate's narrowing: the
/// binary32 operation rounds toward zero and ORs its inexact flag into the last bit
/// (round to odd; binary32 has 16 more bits than bfloat16, with the same exponent range
/// and a finer subnormal grid), and the bfloat16 rounding then works on the low 16 bits.
/// Returns the bits and the flags.
fn bf16_oracle(kind: OpKind, rnd: Rounding, a: u32, b: u32) -> (u32, Flags) {
    let x = F32::from_bits(a << 16);
    let y = F32::from_bits(b << 16);
    let rz = RoundingMode::TowardZero;
    ExceptionFlags::default().set();
    let r = match kind {
        OpKind::Add => x.add(y, rz),
        OpKind::Sub => x.sub(y, rz),
        OpKind::Mul => x.mul(y, rz),
        OpKind::Div => x.div(y, rz),
        OpKind::Sqrt => x.sqrt(rz),
        OpKind::Lt => F32::from_bits(u32::from(x.lt_quiet(y))),
        OpKind::Le => F32::from_bits(u32::from(x.le_quiet(y))),
        OpKind::Abs => unreachable!(),
    };
    let mut sf = ExceptionFlags::default();
    sf.get();
    let mut fl = Flags {
        invalid: sf.is_invalid(),
        div_by_zero: sf.is_infinite(),
        ..Flags::default()
    };
    if matches!(kind, OpKind::Lt | OpKind::Le) {
        return (r.to_bits(), fl);
    }
    let mut v = r.to_bits();
    if v << 1 == 0 && rnd == Rounding::TowardNegative && matches!(kind, OpKind::Add | OpKind::Sub) {
        // The sign of an exact zero sum depends on the rounding direction.
        let rn = RoundingMode::TowardNegative;
        v = if kind == OpKind::Add {
            x.add(y, rn)
        } else {
            x.sub(y, rn)
        }
        .to_bits();
    }
    let mag = v & 0x7FFF_FFFF;
    if mag > 0x7F80_0000 {
        return ((v >> 16) | 0x0040, fl);
    }
    if mag == 0x7F80_0000 {
        return (v >> 16, fl);
    }
    let sticky = sf.is_inexact();
    let v = v | u32::from(sticky);
    let (neg, mag) = (v >> 31 != 0, v & 0x7FFF_FFFF);
    let round = |mag: u32, shift: u32| -> u32 {
        let (hi, lo, half) = (mag >> shift, mag & ((1 << shift) - 1), 1 << (shift - 1));
        let up = match rnd {
            Rounding::NearestEven => lo > half || (lo == half && hi & 1 == 1),
            Rounding::NearestAway => lo >= half,
            Rounding::TowardZero => false,
            Rounding::TowardPositive => lo != 0 && !neg,
            Rounding::TowardNegative => lo != 0 && neg,
        };
        hi + u32::from(up)
    };
    let hi = round(mag, 16);
    fl.inexact = mag & 0xFFFF != 0;
    fl.overflow = sf.is_overflow() || hi == 0x7F80;
    // Tiny after rounding: below 2^-126, and rounding to 8 bits with an unbounded
    // exponent does not reach 2^-126 (possible only from the binade [2^-127, 2^-126),
    // where the 8-bit grid is 2^-134 = 2^15 binary32 subnormal units).
    let tiny = mag < 0x0080_0000 && (mag < 0x0040_0000 || round(mag, 15) << 15 < 0x0080_0000);
    fl.underflow = tiny && fl.inexact;
    (u32::from(neg) << 15 | hi, fl)
}

#[test]
fn bfloat16_softfloat_matches_binary32_round_to_odd_oracle() {
    let start = Instant::now();
    let mut total = 0u64;
    for (ki, kind) in kinds().enumerate() {
        for (mi, rnd) in Rounding::ALL.into_iter().enumerate() {
            let soft = arith(
                Format::Bfloat16,
                Backend::SoftFloat,
                rnd,
                Conditioning::IEEE,
            );
            let mut rng = seeded(1000 + 10 * ki as u64 + mi as u64);
            let mut bad = Vec::new();
            for _ in 0..PAIRS_ORACLE {
                let (a, b) = pair16(kind, Format::Bfloat16, &mut rng);
                let got = soft.op_flags(kind, a, b);
                let want = bf16_oracle(kind, rnd, a, b);
                if got != want && bad.len() < 8 {
                    bad.push(format!("a={a:#06x} b={b:#06x} got={got:x?} want={want:x?}"));
                }
                total += 1;
            }
            assert!(bad.is_empty(), "bfloat16 {kind:?} {rnd:?}: {bad:#?}");
        }
    }
    println!(
        "bfloat16 vs binary32 round-to-odd oracle: {total} pairs (7 ops x 5 roundings), 0 \
         mismatches in bits or flags; {:.2} s",
        start.elapsed().as_secs_f64()
    );
}

// ---------------------------------------------------------------------------------------
// Directed roundings on hand-computed cases.

/// One operation and its result under [NearestEven, NearestAway, TowardZero,
/// TowardPositive, TowardNegative].
struct Case {
    f: Format,
    kind: OpKind,
    a: u32,
    b: u32,
    want: [u32; 5],
    why: &'static str,
}

const fn case(f: Format, kind: OpKind, a: u32, b: u32, want: [u32; 5], why: &'static str) -> Case {
    Case {
        f,
        kind,
        a,
        b,
        want,
        why,
    }
}

const B32: Format = Format::Binary32;
const BF: Format = Format::Bfloat16;
const H: Format = Format::Binary16;

#[rustfmt::skip]
const CASES: &[Case] = &[
    // binary32. 2^-24 is half an ulp of 1, 2^-25 a quarter.
    case(B32, OpKind::Add, 0x3F80_0000, 0x3380_0000,
         [0x3F80_0000, 0x3F80_0001, 0x3F80_0000, 0x3F80_0001, 0x3F80_0000],
         "1 + 2^-24: a tie, even is 1"),
    case(B32, OpKind::Add, 0xBF80_0000, 0xB380_0000,
         [0xBF80_0000, 0xBF80_0001, 0xBF80_0000, 0xBF80_0000, 0xBF80_0001],
         "-(1 + 2^-24)"),
    case(B32, OpKind::Add, 0x3F80_0000, 0x3300_0000,
         [0x3F80_0000, 0x3F80_0000, 0x3F80_0000, 0x3F80_0001, 0x3F80_0000],
         "1 + 2^-25: below the tie"),
    case(B32, OpKind::Add, 0x3F80_0001, 0x3380_0000,
         [0x3F80_0002, 0x3F80_0002, 0x3F80_0001, 0x3F80_0002, 0x3F80_0001],
         "(1 + 2^-23) + 2^-24: a tie, even is 1 + 2^-22"),
    case(B32, OpKind::Add, 0x3F80_0000, 0x0D80_0000,
         [0x3F80_0000, 0x3F80_0000, 0x3F80_0000, 0x3F80_0001, 0x3F80_0000],
         "1 + 2^-100"),
    case(B32, OpKind::Sub, 0x3F80_0000, 0x0D80_0000,
         [0x3F80_0000, 0x3F80_0000, 0x3F7F_FFFF, 0x3F80_0000, 0x3F7F_FFFF],
         "1 - 2^-100"),
    case(B32, OpKind::Add, 0x7F7F_FFFF, 0x7F7F_FFFF,
         [0x7F80_0000, 0x7F80_0000, 0x7F7F_FFFF, 0x7F80_0000, 0x7F7F_FFFF],
         "max + max overflows"),
    case(B32, OpKind::Add, 0xFF7F_FFFF, 0xFF7F_FFFF,
         [0xFF80_0000, 0xFF80_0000, 0xFF7F_FFFF, 0xFF7F_FFFF, 0xFF80_0000],
         "-max - max overflows"),
    case(B32, OpKind::Sub, 0x3F80_0000, 0x3F80_0000,
         [0x0000_0000, 0x0000_0000, 0x0000_0000, 0x0000_0000, 0x8000_0000],
         "1 - 1 is -0 toward negative"),
    case(B32, OpKind::Add, 0x0000_0000, 0x8000_0000,
         [0x0000_0000, 0x0000_0000, 0x0000_0000, 0x0000_0000, 0x8000_0000],
         "+0 + -0"),
    case(B32, OpKind::Div, 0x3F80_0000, 0x4040_0000,
         [0x3EAA_AAAB, 0x3EAA_AAAB, 0x3EAA_AAAA, 0x3EAA_AAAB, 0x3EAA_AAAA],
         "1/3 = 2^-2 * 1.0101..., the remainder after 23 bits is 2/3 ulp"),
    case(B32, OpKind::Div, 0x3F80_0000, 0xC040_0000,
         [0xBEAA_AAAB, 0xBEAA_AAAB, 0xBEAA_AAAA, 0xBEAA_AAAA, 0xBEAA_AAAB],
         "1/-3"),
    case(B32, OpKind::Sqrt, 0x4000_0000, 0,
         [0x3FB5_04F3, 0x3FB5_04F3, 0x3FB5_04F3, 0x3FB5_04F4, 0x3FB5_04F3],
         "sqrt(2) = 1.41421356..., between 0x3FB504F3 = 1.41421354 and 0x3FB504F4"),
    case(B32, OpKind::Mul, 0x0000_0001, 0x3F00_0000,
         [0x0000_0000, 0x0000_0001, 0x0000_0000, 0x0000_0001, 0x0000_0000],
         "2^-149 * 0.5 = 2^-150: a tie between 0 and the smallest subnormal"),
    case(B32, OpKind::Mul, 0x8000_0001, 0x3F00_0000,
         [0x8000_0000, 0x8000_0001, 0x8000_0000, 0x8000_0000, 0x8000_0001],
         "-2^-150"),
    case(B32, OpKind::Mul, 0x3F7F_FFFF, 0x0080_0000,
         [0x0080_0000, 0x0080_0000, 0x007F_FFFF, 0x0080_0000, 0x007F_FFFF],
         "(1 - 2^-24) * 2^-126 = (2^23 - 1/2) * 2^-149: a tie, even is 2^-126"),
    // binary16. 2^-11 is half an ulp of 1.
    case(H, OpKind::Add, 0x3C00, 0x1000,
         [0x3C00, 0x3C01, 0x3C00, 0x3C01, 0x3C00],
         "binary16 1 + 2^-11"),
    case(H, OpKind::Add, 0x7BFF, 0x7BFF,
         [0x7C00, 0x7C00, 0x7BFF, 0x7C00, 0x7BFF],
         "binary16 max + max"),
    // bfloat16: 1 = 0x3F80 with an ulp of 2^-7; 2^-8 = 0x3B80, 2^-9 = 0x3B00,
    // 3 * 2^-9 = 0x3BC0.
    case(BF, OpKind::Add, 0x3F80, 0x3B80,
         [0x3F80, 0x3F81, 0x3F80, 0x3F81, 0x3F80],
         "bfloat16 1 + 2^-8: a tie, even is 1"),
    case(BF, OpKind::Add, 0xBF80, 0xBB80,
         [0xBF80, 0xBF81, 0xBF80, 0xBF80, 0xBF81],
         "bfloat16 -(1 + 2^-8)"),
    case(BF, OpKind::Add, 0x3F80, 0x3B00,
         [0x3F80, 0x3F80, 0x3F80, 0x3F81, 0x3F80],
         "bfloat16 1 + 2^-9: below the tie"),
    case(BF, OpKind::Add, 0x3F80, 0x3BC0,
         [0x3F81, 0x3F81, 0x3F80, 0x3F81, 0x3F80],
         "bfloat16 1 + 3 * 2^-9: above the tie"),
    case(BF, OpKind::Add, 0x3F81, 0x3B80,
         [0x3F82, 0x3F82, 0x3F81, 0x3F82, 0x3F81],
         "bfloat16 (1 + 2^-7) + 2^-8: a tie, even is 1 + 2^-6"),
    // 2^-100 = 0x0D80: far below binary64's last place of 1, so only the sticky bit of
    // the binary64 step remembers it.
    case(BF, OpKind::Add, 0x3F80, 0x0D80,
         [0x3F80, 0x3F80, 0x3F80, 0x3F81, 0x3F80],
         "bfloat16 1 + 2^-100"),
    case(BF, OpKind::Sub, 0x3F80, 0x0D80,
         [0x3F80, 0x3F80, 0x3F7F, 0x3F80, 0x3F7F],
         "bfloat16 1 - 2^-100: 0x3F7F = 1 - 2^-8 is the predecessor of 1"),
    case(BF, OpKind::Add, 0xBF80, 0x8D80,
         [0xBF80, 0xBF80, 0xBF80, 0xBF80, 0xBF81],
         "bfloat16 -1 - 2^-100"),
    case(BF, OpKind::Sub, 0x3F80, 0x3F80,
         [0x0000, 0x0000, 0x0000, 0x0000, 0x8000],
         "bfloat16 1 - 1"),
    case(BF, OpKind::Add, 0x0000, 0x8000,
         [0x0000, 0x0000, 0x0000, 0x0000, 0x8000],
         "bfloat16 +0 + -0"),
    case(BF, OpKind::Add, 0x8000, 0x8000,
         [0x8000, 0x8000, 0x8000, 0x8000, 0x8000],
         "bfloat16 -0 + -0"),
    // max = 0x7F7F = (2 - 2^-7) * 2^127, ulp 2^120; 2^118 = 0x7A80, 2^119 = 0x7B00.
    case(BF, OpKind::Add, 0x7F7F, 0x7F7F,
         [0x7F80, 0x7F80, 0x7F7F, 0x7F80, 0x7F7F],
         "bfloat16 max + max"),
    case(BF, OpKind::Add, 0xFF7F, 0xFF7F,
         [0xFF80, 0xFF80, 0xFF7F, 0xFF7F, 0xFF80],
         "bfloat16 -max - max"),
    case(BF, OpKind::Add, 0x7F7F, 0x7A80,
         [0x7F7F, 0x7F7F, 0x7F7F, 0x7F80, 0x7F7F],
         "bfloat16 max + 2^118: a quarter ulp"),
    case(BF, OpKind::Add, 0x7F7F, 0x7B00,
         [0x7F80, 0x7F80, 0x7F7F, 0x7F80, 0x7F7F],
         "bfloat16 max + 2^119: a tie between max (odd) and 2^128"),
    case(BF, OpKind::Div, 0x3F80, 0x4040,
         [0x3EAB, 0x3EAB, 0x3EAA, 0x3EAB, 0x3EAA],
         "bfloat16 1/3 = 2^-2 * 1.0101010|1010..."),
    case(BF, OpKind::Div, 0x3F80, 0xC040,
         [0xBEAB, 0xBEAB, 0xBEAA, 0xBEAA, 0xBEAB],
         "bfloat16 1/-3"),
    case(BF, OpKind::Sqrt, 0x4000, 0,
         [0x3FB5, 0x3FB5, 0x3FB5, 0x3FB6, 0x3FB5],
         "bfloat16 sqrt(2) = 1.0110101|0000010011..."),
    // The smallest subnormal is 0x0001 = 2^-133; 0.5 = 0x3F00.
    case(BF, OpKind::Mul, 0x0001, 0x3F00,
         [0x0000, 0x0001, 0x0000, 0x0001, 0x0000],
         "bfloat16 2^-133 * 0.5: a tie between 0 and 2^-133"),
    case(BF, OpKind::Mul, 0x8001, 0x3F00,
         [0x8000, 0x8001, 0x8000, 0x8000, 0x8001],
         "bfloat16 -2^-133 * 0.5"),
    case(BF, OpKind::Mul, 0x0003, 0x3F00,
         [0x0002, 0x0002, 0x0001, 0x0002, 0x0001],
         "bfloat16 3 * 2^-133 * 0.5: a tie between 1 and 2 subnormal units"),
    // 0x3F7F = 1 - 2^-8, 0x0080 = 2^-126: the product is 127.5 subnormal units.
    case(BF, OpKind::Mul, 0x3F7F, 0x0080,
         [0x0080, 0x0080, 0x007F, 0x0080, 0x007F],
         "bfloat16 (1 - 2^-8) * 2^-126: a tie, even is 2^-126"),
];

#[test]
fn directed_roundings_hand_computed() {
    for c in CASES {
        for (rnd, want) in Rounding::ALL.into_iter().zip(c.want) {
            let a = arith(c.f, Backend::SoftFloat, rnd, Conditioning::IEEE);
            let (got, fl) = a.op_flags(c.kind, c.a, c.b);
            assert_eq!(
                got, want,
                "{} under {rnd:?}: got {got:#x}, want {want:#x}",
                c.why
            );
            // The exact cases are the zero sums.
            let exact = matches!(c.kind, OpKind::Add | OpKind::Sub)
                && c.want.iter().all(|&w| w & !sign_bit(c.f) == 0);
            assert_eq!(fl.inexact, !exact, "{} under {rnd:?}: inexact", c.why);
        }
        // Under nearest even, the native backend gives the same.
        let n = arith(
            c.f,
            Backend::Native,
            Rounding::NearestEven,
            Conditioning::IEEE,
        );
        assert_eq!(n.op(c.kind, c.a, c.b), c.want[0], "{} (native)", c.why);
    }
    println!(
        "directed roundings: {} hand-computed cases x 5 roundings",
        CASES.len()
    );
}

#[test]
fn directed_rounding_flags_hand_computed() {
    let soft = |f, r| arith(f, Backend::SoftFloat, r, Conditioning::IEEE);
    let flags = |invalid, div_by_zero, overflow, underflow, inexact| Flags {
        invalid,
        div_by_zero,
        overflow,
        underflow,
        inexact,
    };
    for r in Rounding::ALL {
        // Overflow is overflow and inexact, whether the result is infinite or max.
        let (_, fl) = soft(BF, r).op_flags(OpKind::Add, 0x7F7F, 0x7F7F);
        assert_eq!(fl, flags(false, false, true, false, true), "{r:?}");
        let (_, fl) = soft(B32, r).op_flags(OpKind::Add, 0x7F7F_FFFF, 0x7F7F_FFFF);
        assert_eq!(fl, flags(false, false, true, false, true), "{r:?}");
        // Tiny and inexact: underflow, even when the result rounds to 2^-126 (tininess is
        // detected after rounding, and (1 - 2^-8) * 2^-126 is tiny at any precision).
        let (_, fl) = soft(BF, r).op_flags(OpKind::Mul, 0x3F7F, 0x0080);
        assert_eq!(fl, flags(false, false, false, true, true), "{r:?}");
        let (_, fl) = soft(BF, r).op_flags(OpKind::Mul, 0x0001, 0x3F00);
        assert_eq!(fl, flags(false, false, false, true, true), "{r:?}");
        // Exact subnormal results raise nothing.
        let (v, fl) = soft(BF, r).op_flags(OpKind::Mul, 0x0080, 0x3F00);
        assert_eq!((v, fl), (0x0040, Flags::default()), "{r:?}");
        // 1/0 and 0/0.
        let (v, fl) = soft(BF, r).op_flags(OpKind::Div, 0xBF80, 0x0000);
        assert_eq!(
            (v, fl),
            (0xFF80, flags(false, true, false, false, false)),
            "{r:?}"
        );
        let (v, fl) = soft(BF, r).op_flags(OpKind::Div, 0x0000, 0x0000);
        assert!(
            is_nan(BF, v) && fl == flags(true, false, false, false, false),
            "{r:?}"
        );
        let (v, fl) = soft(BF, r).op_flags(OpKind::Sqrt, 0xBF80, 0);
        assert!(
            is_nan(BF, v) && fl == flags(true, false, false, false, false),
            "{r:?}"
        );
        // A quiet compare raises invalid for a signalling NaN only.
        let (v, fl) = soft(BF, r).op_flags(OpKind::Lt, 0x7FC0, 0x3F80);
        assert_eq!((v, fl), (0, Flags::default()), "{r:?}");
        let (v, fl) = soft(BF, r).op_flags(OpKind::Le, 0x7F81, 0x3F80);
        assert_eq!(
            (v, fl),
            (0, flags(true, false, false, false, false)),
            "{r:?}"
        );
        // 1 + 2^-8 is inexact and nothing else.
        let (_, fl) = soft(BF, r).op_flags(OpKind::Add, 0x3F80, 0x3B80);
        assert_eq!(fl, flags(false, false, false, false, true), "{r:?}");
    }
}
