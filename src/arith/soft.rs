//! Berkeley SoftFloat 3 through `softfloat-wrapper` (x86 SSE specialisation: default NaN
//! `0xFFC00000`, a NaN result carries the first NaN operand's payload, tininess detected
//! after rounding).
//!
//! binary32 and binary16 use SoftFloat's own `f32_*` and `f16_*` routines. bfloat16 does
//! not use the wrapper's `BF16`: its arithmetic computes in binary32 and keeps the top 16
//! bits (it truncates instead of rounding), so bfloat16 is computed in binary64 and
//! rounded once by [`super::narrow::narrow`]; see [`via_f64`].

use super::{Flags, Format, OpKind, Rounding, narrow};
use softfloat_wrapper::{ExceptionFlags, F16, F32, F64, Float, RoundingMode};

fn mode(r: Rounding) -> RoundingMode {
    match r {
        Rounding::NearestEven => RoundingMode::TiesToEven,
        Rounding::NearestAway => RoundingMode::TiesToAway,
        Rounding::TowardZero => RoundingMode::TowardZero,
        Rounding::TowardPositive => RoundingMode::TowardPositive,
        Rounding::TowardNegative => RoundingMode::TowardNegative,
    }
}

/// Runs `f` with SoftFloat's (thread-local) exception flags cleared first, and returns
/// what it raised.
fn with_flags<R>(f: impl FnOnce() -> R) -> (R, Flags) {
    ExceptionFlags::default().set();
    let r = f();
    let mut fl = ExceptionFlags::default();
    fl.get();
    (
        r,
        Flags {
            invalid: fl.is_invalid(),
            // SoftFloat calls divide-by-zero "infinite": an exact infinity from finite
            // operands.
            div_by_zero: fl.is_infinite(),
            overflow: fl.is_overflow(),
            underflow: fl.is_underflow(),
            inexact: fl.is_inexact(),
        },
    )
}

/// A float result, or a comparison's truth value.
enum Out<T> {
    Float(T),
    Bool(bool),
}

fn apply<T: Float>(kind: OpKind, x: T, y: T, rnd: RoundingMode) -> Out<T> {
    Out::Float(match kind {
        OpKind::Add => x.add(y, rnd),
        OpKind::Sub => x.sub(y, rnd),
        OpKind::Mul => x.mul(y, rnd),
        OpKind::Div => x.div(y, rnd),
        OpKind::Sqrt => x.sqrt(rnd),
        OpKind::Abs => unreachable!("Abs is a sign-bit operation handled before the backend"),
        // Intel's comparator is a quiet compare: NaN operands give false, and only a
        // signalling NaN raises invalid.
        OpKind::Lt => return Out::Bool(x.lt_quiet(y)),
        OpKind::Le => return Out::Bool(x.le_quiet(y)),
    })
}

/// One operation under SoftFloat: the result bits (a comparison gives 1 or 0) and the
/// flags it raised. `Abs` is not an arithmetic operation and is handled by the caller.
pub fn op(format: Format, rounding: Rounding, kind: OpKind, a: u32, b: u32) -> (u32, Flags) {
    match format {
        Format::Binary32 | Format::Binary16 => {
            with_flags(|| op_quiet(format, rounding, kind, a, b))
        }
        Format::Bfloat16 => via_f64(format, rounding, kind, a, b),
    }
}

/// [`op`]'s result alone: binary32 and binary16 skip clearing and reading SoftFloat's
/// exception flags; bfloat16 needs its inexact flag as a sticky bit and goes through
/// [`op`].
pub fn op_quiet(format: Format, rounding: Rounding, kind: OpKind, a: u32, b: u32) -> u32 {
    let rnd = mode(rounding);
    let out = match format {
        Format::Binary32 => match apply(kind, F32::from_bits(a), F32::from_bits(b), rnd) {
            Out::Float(v) => Out::Float(v.to_bits()),
            Out::Bool(c) => Out::Bool(c),
        },
        Format::Binary16 => match apply(
            kind,
            F16::from_bits(a as u16),
            F16::from_bits(b as u16),
            rnd,
        ) {
            Out::Float(v) => Out::Float(u32::from(v.to_bits())),
            Out::Bool(c) => Out::Bool(c),
        },
        Format::Bfloat16 => return op(format, rounding, kind, a, b).0,
    };
    match out {
        Out::Float(v) => v,
        Out::Bool(c) => u32::from(c),
    }
}

/// A 16-bit format's operation through SoftFloat's binary64, rounded once.
///
/// The operands are exact in binary64. The binary64 operation rounds toward zero and its
/// inexact flag is kept as a sticky bit, so the pair (truncated value, sticky) says on
/// which side of every point of the narrower grid the exact result lies: the truncated
/// value holds all bits down to binary64's last place, and the sticky bit whether the
/// exact result has anything below it, with the same sign. That is enough to round to any
/// format with fewer than 52 fraction bits, under any of the five rounding directions
/// (the round-to-odd argument: 53 >= p + 2). Results of +, -, *, / and sqrt on bfloat16
/// or binary16 operands lie between 2^-300 and 2^300 or are exact (zeros, infinities,
/// NaNs), so the binary64 step itself never underflows or overflows, and it raises
/// invalid and divide-by-zero exactly when the narrow operation does. Overflow, underflow
/// and inexact come from the final rounding.
///
/// An exact zero sum has sign `-` under roundTowardNegative but `+` under roundTowardZero,
/// so under roundTowardNegative a zero sum or difference is recomputed in that mode
/// (exactly, since it is zero).
pub fn via_f64(format: Format, rounding: Rounding, kind: OpKind, a: u32, b: u32) -> (u32, Flags) {
    let x = F64::from_bits(narrow::widen(format, a));
    let y = F64::from_bits(narrow::widen(format, b));
    let rz = RoundingMode::TowardZero;
    let (out, wide) = with_flags(|| apply(kind, x, y, rz));
    let v = match out {
        Out::Bool(c) => return (u32::from(c), wide),
        Out::Float(v) => v,
    };
    let mut bits = v.to_bits();
    if bits << 1 == 0
        && rounding == Rounding::TowardNegative
        && matches!(kind, OpKind::Add | OpKind::Sub)
    {
        let rn = RoundingMode::TowardNegative;
        bits = match kind {
            OpKind::Add => x.add(y, rn),
            _ => x.sub(y, rn),
        }
        .to_bits();
    }
    let (r, fl) = narrow::narrow(format, bits, wide.inexact, rounding);
    (
        r,
        Flags {
            invalid: wide.invalid,
            div_by_zero: wide.div_by_zero,
            overflow: fl.overflow,
            underflow: fl.underflow,
            inexact: fl.inexact,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [Rounding; 5] = Rounding::ALL;

    use crate::generate::SplitMix64 as Rng;

    /// Binary64 values around every binade boundary, tie and subnormal edge of `f`.
    fn f64_near_grid(rng: &mut Rng, f: Format) -> u64 {
        let (eb, fb) = match f {
            Format::Binary32 => (8u32, 23u32),
            Format::Binary16 => (5, 10),
            Format::Bfloat16 => (8, 7),
        };
        let bias = (1i64 << (eb - 1)) - 1;
        let r = rng.next_u64();
        let sign = r & (1 << 63);
        // Exponents from below the subnormals to above the largest finite number.
        let lo = 1 - bias - i64::from(fb) - 3;
        let hi = bias + 2;
        let exp = lo + (r >> 8) as i64 % (hi - lo + 1);
        // Fraction: a target-precision pattern, then a tail that is a tie, just above or
        // below one, or random.
        let head = rng.next_u64() & ((1 << fb) - 1);
        let below = 52 - fb;
        let tail = match r & 7 {
            0 => 1 << (below - 1),
            1 => (1 << (below - 1)) + 1,
            2 => (1 << (below - 1)) - 1,
            3 => 0,
            4 => (1 << below) - 1,
            5 => 1,
            _ => rng.next_u64() & ((1 << below) - 1),
        };
        let frac = (head << below) | tail;
        match rng.next_u64() % 16 {
            0 => sign | (0x7FF << 52) | (rng.next_u64() & F64_FRAC_MASK),
            1 => sign | (rng.next_u64() & F64_FRAC_MASK),
            2 => {
                // An odd multiple of half the smallest subnormal: ties and near-ties of
                // the subnormal grid.
                let k = (rng.next_u64() & ((1 << (fb + 2)) - 1)) | 1;
                let v = k as f64 * 2f64.powi((1 - bias - i64::from(fb) - 1) as i32);
                sign | v.to_bits()
            }
            _ => sign | (((exp + 1023) as u64) << 52) | frac,
        }
    }
    const F64_FRAC_MASK: u64 = (1 << 52) - 1;

    fn softfloat_narrow(f: Format, x: u64, rnd: Rounding) -> (u32, Flags) {
        let v = F64::from_bits(x);
        match f {
            Format::Binary32 => with_flags(|| v.to_f32(mode(rnd)).to_bits()),
            Format::Binary16 => with_flags(|| u32::from(v.to_f16(mode(rnd)).to_bits())),
            Format::Bfloat16 => unreachable!("SoftFloat has no correct f64 -> bfloat16"),
        }
    }

    /// The narrowing against SoftFloat's f64_to_f32 and f64_to_f16: binary32 has
    /// bfloat16's exponent range, so both parameterisations used by bfloat16 and binary16
    /// are covered, flags included.
    #[test]
    fn narrow_matches_softfloat_conversions() {
        let mut rng = Rng(0x5EED_0001);
        for f in [Format::Binary32, Format::Binary16] {
            for _ in 0..200_000 {
                let x = f64_near_grid(&mut rng, f);
                for rnd in ALL {
                    let got = narrow::narrow(f, x, false, rnd);
                    let want = softfloat_narrow(f, x, rnd);
                    assert_eq!(got, want, "{f:?} {rnd:?} {x:#018x}");
                }
            }
        }
    }

    /// The binary64 route against SoftFloat's own binary16 operations, in every rounding
    /// direction, NaNs and flags included: the same route computes bfloat16.
    #[test]
    fn via_f64_matches_softfloat_binary16() {
        let mut rng = Rng(0x5EED_0002);
        let specials = [
            0x0000, 0x8000, 0x0001, 0x03FF, 0x0400, 0x7BFF, 0x7C00, 0xFC00, 0x7E00, 0x7C01, 0x3C00,
            0xBC00, 0x3BFF, 0x3C01,
        ];
        let pick = |rng: &mut Rng| -> u32 {
            let r = rng.next_u64();
            match r % 4 {
                0 => specials[(r >> 8) as usize % specials.len()] ^ ((r >> 40) as u32 & 0x8000),
                _ => (r >> 16) as u32 & 0xFFFF,
            }
        };
        // Abs is a sign-bit operation, done before any backend.
        for kind in OpKind::ALL.into_iter().filter(|&k| k != OpKind::Abs) {
            for _ in 0..60_000 {
                let a = pick(&mut rng);
                let mut b = pick(&mut rng);
                if rng.next_u64().is_multiple_of(4) {
                    // Close operands: cancellation and ties.
                    b = (a ^ (rng.next_u64() as u32 & 0x8000))
                        .wrapping_add(rng.next_u64() as u32 % 5)
                        & 0xFFFF;
                }
                for rnd in ALL {
                    let got = via_f64(Format::Binary16, rnd, kind, a, b);
                    let want = op(Format::Binary16, rnd, kind, a, b);
                    assert_eq!(got, want, "{kind:?} {rnd:?} {a:#06x} {b:#06x}");
                }
            }
        }
    }

    /// Only the sticky bit remembers an addend below binary64's last place.
    #[test]
    fn bfloat16_sticky_bit_decides_directed_roundings() {
        let one = 0x3F80;
        let tiny = 0x0D80; // 2^-100
        let run = |r, k| via_f64(Format::Bfloat16, r, k, one, tiny);
        assert_eq!(run(Rounding::TowardPositive, OpKind::Add).0, 0x3F81);
        assert_eq!(run(Rounding::TowardNegative, OpKind::Add).0, 0x3F80);
        assert_eq!(run(Rounding::TowardZero, OpKind::Sub).0, 0x3F7F);
        assert_eq!(run(Rounding::TowardPositive, OpKind::Sub).0, 0x3F80);
        let (r, fl) = run(Rounding::NearestEven, OpKind::Add);
        assert_eq!(r, 0x3F80);
        assert!(fl.inexact && !fl.underflow && !fl.overflow);
    }

    #[test]
    fn flags_are_cleared_between_operations() {
        let (_, fl) = op(Format::Binary32, Rounding::NearestEven, OpKind::Div, 0, 0);
        assert!(fl.invalid);
        let (r, fl) = op(
            Format::Binary32,
            Rounding::NearestEven,
            OpKind::Add,
            0x3F80_0000,
            0,
        );
        assert_eq!((r, fl), (0x3F80_0000, Flags::default()));
        let (r, fl) = op(
            Format::Binary32,
            Rounding::NearestEven,
            OpKind::Div,
            0x3F80_0000,
            0,
        );
        assert_eq!(r, 0x7F80_0000);
        assert_eq!(
            fl,
            Flags {
                div_by_zero: true,
                ..Flags::default()
            }
        );
        let (_, fl) = op(
            Format::Bfloat16,
            Rounding::NearestEven,
            OpKind::Div,
            0x3F80,
            0,
        );
        assert!(fl.div_by_zero && !fl.invalid && !fl.inexact);
    }
}
