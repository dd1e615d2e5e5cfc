//! The choices of `docs/arithmetic.md` that the thesis and Intel's user guide leave open,
//! each pinned by operand pairs whose expected results follow from IEEE 754 and the
//! choice. The same pairs are among the directed vectors that `examples/core_vectors.rs`
//! writes for the VHDL core models (`hdl/run_cores.sh`).

use normal_rtl::arith::{Arith, OpKind};

const NAN: u32 = 0x7FC0_0000;
const INF: u32 = 0x7F80_0000;
const NEG_INF: u32 = 0xFF80_0000;
const NEG_ZERO: u32 = 0x8000_0000;
const ONE: u32 = 0x3F80_0000;
const MIN_NORMAL: u32 = 0x0080_0000;

fn op(kind: OpKind, a: u32, b: u32) -> u32 {
    Arith::default().op(kind, a, b)
}

/// A result below 2^-126 is rounded as IEEE 754 rounds it, on the subnormal grid (last
/// place 2^-149), and flushed only if it is still subnormal after rounding. So every
/// exact value from 2^-126 - 2^-150 up rounds to the smallest normal and is kept; flushing
/// before rounding would give 0, and rounding to 24 bits with an unbounded exponent
/// first would keep the values below 2^-126 - 2^-151 tiny, and give 0 for them too.
#[test]
fn underflow_rounds_on_the_subnormal_grid_then_flushes() {
    // (1 - 2^-24) * 2^-126 = 2^-126 - 2^-150: halfway between 0x007FFFFF (odd) and
    // 0x00800000 (even).
    assert_eq!(op(OpKind::Mul, 0x3F7F_FFFF, MIN_NORMAL), MIN_NORMAL);
    assert_eq!(op(OpKind::Mul, 0xBF7F_FFFF, MIN_NORMAL), 0x8080_0000);
    // (2^-125 - 2^-149) / 2: the same tie from a quotient.
    assert_eq!(op(OpKind::Div, 0x00FF_FFFF, 0x4000_0000), MIN_NORMAL);
    // (1 - 3000 * 2^-24) * 2^-126 * (1 + 1500 * 2^-23) = 2^-126 * (1 - 4500000 * 2^-47):
    // below 2^-126 by less than 2^-150 (half the subnormal grid's last place) but more
    // than 2^-151 (half the last place of 24 bits in [2^-127, 2^-126)).
    assert_eq!(op(OpKind::Mul, 0x3F7F_F448, 0x0080_05DC), MIN_NORMAL);
    // (1 - 2^-23) * 2^-126 * (1 + 2^-23) = 2^-126 - 2^-172.
    assert_eq!(op(OpKind::Mul, 0x3F7F_FFFE, 0x0080_0001), MIN_NORMAL);
    // (1 - 2^-23) * 2^-126 = 2^-126 - 2^-149 = 0x007FFFFF exactly: subnormal, flushed.
    assert_eq!(op(OpKind::Mul, 0x3F7F_FFFE, MIN_NORMAL), 0);
    // (1 - 3 * 2^-24) * 2^-126: halfway between 0x007FFFFE (even) and 0x007FFFFF, so
    // 0x007FFFFE, flushed.
    assert_eq!(op(OpKind::Mul, 0x3F7F_FFFD, MIN_NORMAL), 0);
    // 2^-126 / (1 + 2^-23) = 2^-126 - 2^-149 + 2^-172 - ...: rounds to 0x007FFFFF, flushed.
    assert_eq!(op(OpKind::Div, MIN_NORMAL, 0x3F80_0001), 0);
}

/// A flushed result keeps the sign of the IEEE result it replaces, including a result
/// that IEEE rounding already took to a signed zero.
#[test]
fn flushed_zeros_keep_the_sign_of_the_ieee_result() {
    // -2^-126 * 0.5 = -2^-127.
    assert_eq!(op(OpKind::Mul, 0x8080_0000, 0x3F00_0000), NEG_ZERO);
    // 2^-126 - 2^-126 * (1 + 2^-23) = -2^-149, and its mirror image.
    assert_eq!(op(OpKind::Add, MIN_NORMAL, 0x8080_0001), NEG_ZERO);
    assert_eq!(op(OpKind::Sub, 0x8080_0001, 0x8080_0000), NEG_ZERO);
    assert_eq!(op(OpKind::Add, 0x8080_0000, 0x0080_0001), 0);
    // -2^-126 * 2^-126 = -2^-252 rounds to -0.
    assert_eq!(op(OpKind::Mul, 0x8080_0000, MIN_NORMAL), NEG_ZERO);
    // 2^-126 / -2: -2^-127.
    assert_eq!(op(OpKind::Div, MIN_NORMAL, 0xC000_0000), NEG_ZERO);
}

/// Zero sums follow IEEE 754 under round to nearest: x - x is +0, and -0 only comes from
/// two negative zeros; a subnormal operand counts as the zero of its sign.
#[test]
fn exact_zero_sums_follow_ieee() {
    assert_eq!(op(OpKind::Add, ONE, 0xBF80_0000), 0);
    assert_eq!(op(OpKind::Sub, 0xBF80_0000, 0xBF80_0000), 0);
    assert_eq!(op(OpKind::Add, NEG_ZERO, NEG_ZERO), NEG_ZERO);
    assert_eq!(op(OpKind::Sub, NEG_ZERO, 0), NEG_ZERO);
    assert_eq!(op(OpKind::Sub, 0, 0), 0);
    // -subnormal + +0 = (-0) + (+0) = +0; -subnormal + -0 = -0.
    assert_eq!(op(OpKind::Add, 0x8000_0001, 0), 0);
    assert_eq!(op(OpKind::Add, 0x807F_FFFF, NEG_ZERO), NEG_ZERO);
    // A negative subnormal minus a positive one: (-0) - (+0) = -0.
    assert_eq!(op(OpKind::Sub, 0x8000_0001, 0x0000_0001), NEG_ZERO);
}

/// A subnormal operand is a zero, also against an infinity: inf * subnormal is inf * 0,
/// a NaN (IEEE arithmetic on the unflushed operand would give an infinity).
#[test]
fn infinity_against_a_flushed_subnormal() {
    assert_eq!(op(OpKind::Mul, INF, 0x0000_0001), NAN);
    assert_eq!(op(OpKind::Mul, 0x8040_0000, NEG_INF), NAN);
    // inf / 0 is an infinity of the signs' product, 0 / inf a zero.
    assert_eq!(op(OpKind::Div, INF, 0x8000_0001), NEG_INF);
    assert_eq!(op(OpKind::Div, 0x8000_0001, INF), NEG_ZERO);
    // 0 / 0.
    assert_eq!(op(OpKind::Div, 0x0000_0001, 0x8000_0001), NAN);
    assert_eq!(op(OpKind::Add, NEG_INF, 0x007F_FFFF), NEG_INF);
}

/// sqrt(-0) is -0 (IEEE 754), so a negative subnormal gives -0 rather than a NaN.
#[test]
fn sqrt_of_minus_zero_and_negative_subnormals() {
    assert_eq!(op(OpKind::Sqrt, NEG_ZERO, 0), NEG_ZERO);
    assert_eq!(op(OpKind::Sqrt, 0x8000_0001, 0), NEG_ZERO);
    assert_eq!(op(OpKind::Sqrt, 0x0000_0001, 0), 0);
    assert_eq!(op(OpKind::Sqrt, 0x8080_0000, 0), NAN);
    assert_eq!(op(OpKind::Sqrt, NEG_INF, 0), NAN);
    assert_eq!(op(OpKind::Sqrt, INF, 0), INF);
}

/// Every NaN result, whatever the operands' payloads and signs, is 0x7FC00000.
#[test]
fn every_nan_result_is_one_pattern() {
    let nans = [
        0x7FC0_0000,
        0xFFC0_0001,
        0x7FFF_FFFF,
        0x7F80_0001,
        0xFFBF_FFFF,
    ];
    for n in nans {
        for k in [OpKind::Add, OpKind::Sub, OpKind::Mul, OpKind::Div] {
            assert_eq!(op(k, n, ONE), NAN, "{k:?} {n:#010x}");
            assert_eq!(op(k, ONE, n), NAN, "{k:?} {n:#010x}");
            assert_eq!(op(k, n, n), NAN, "{k:?} {n:#010x}");
        }
        assert_eq!(op(OpKind::Sqrt, n, 0), NAN, "{n:#010x}");
    }
    // Invalid operations.
    assert_eq!(op(OpKind::Add, INF, NEG_INF), NAN);
    assert_eq!(op(OpKind::Sub, NEG_INF, NEG_INF), NAN);
    assert_eq!(op(OpKind::Mul, NEG_ZERO, INF), NAN);
    assert_eq!(op(OpKind::Div, NEG_INF, INF), NAN);
    assert_eq!(op(OpKind::Div, 0, NEG_ZERO), NAN);
}

/// abs clears the sign bit and nothing else: a NaN keeps its payload, a signalling one
/// stays signalling; only a subnormal is changed, to +0.
#[test]
fn abs_keeps_nan_payloads() {
    assert_eq!(op(OpKind::Abs, 0xFF80_0001, 0), 0x7F80_0001);
    assert_eq!(op(OpKind::Abs, 0xFFFF_FFFF, 0), 0x7FFF_FFFF);
    assert_eq!(op(OpKind::Abs, 0x7FA0_0000, 0), 0x7FA0_0000);
    assert_eq!(op(OpKind::Abs, 0x807F_FFFF, 0), 0);
}

/// The comparators give the word 0 or 1 (the VHDL's one-bit q, zero-extended), and a
/// subnormal compares as the zero of its sign, equal to either zero.
#[test]
fn comparators_give_0_or_1() {
    assert_eq!(op(OpKind::Lt, ONE, 0x4000_0000), 1);
    assert_eq!(op(OpKind::Le, 0x4000_0000, ONE), 0);
    assert_eq!(op(OpKind::Lt, 0x8000_0001, 0x0000_0001), 0);
    assert_eq!(op(OpKind::Le, 0x0000_0001, 0x8000_0001), 1);
    assert_eq!(op(OpKind::Lt, 0x807F_FFFF, MIN_NORMAL), 1);
    assert_eq!(op(OpKind::Lt, 0x007F_FFFF, MIN_NORMAL), 1);
    assert_eq!(op(OpKind::Le, NEG_INF, INF), 1);
    assert_eq!(op(OpKind::Lt, INF, INF), 0);
}
