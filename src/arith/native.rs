//! Rust's own IEEE arithmetic (round to nearest even).

use super::{Format, OpKind, Rounding, narrow};

/// binary32 with the host's `f32`.
#[inline]
pub fn op_f32(kind: OpKind, a: u32, b: u32) -> u32 {
    let (x, y) = (f32::from_bits(a), f32::from_bits(b));
    match kind {
        OpKind::Add => (x + y).to_bits(),
        OpKind::Sub => (x - y).to_bits(),
        OpKind::Mul => (x * y).to_bits(),
        OpKind::Div => (x / y).to_bits(),
        OpKind::Sqrt => x.sqrt().to_bits(),
        OpKind::Abs => a & 0x7FFF_FFFF,
        OpKind::Lt => u32::from(x < y),
        OpKind::Le => u32::from(x <= y),
    }
}

/// Any format. binary16 and bfloat16 compute in `f64` (round to nearest even) and round
/// that once more to nearest even.
///
/// The two roundings give the correctly rounded result. Operands are exact in `f64`. For
/// +, -, *, / and sqrt of p-bit operands, an `f64` rounding (53 >= 2p + 2 bits) followed by
/// a p-bit rounding equals the direct p-bit rounding (Figueroa, "When is double rounding
/// innocuous?", 1995). The target's subnormal range, where the grid is fixed rather than
/// p bits wide, needs no more: products (at most 2p bits) are exact in `f64`; sums there
/// are exact in the target, since both operands are multiples of its smallest
/// subnormal; a square root of a format value is never subnormal; and a quotient a/b
/// that is not itself a midpoint differs from every midpoint by more than 2^-2p * |a/b|,
/// far more than the `f64` error of 2^-53 * |a/b|, so the first rounding cannot reach or
/// cross one. The second rounding is [`narrow::narrow`], not `half`'s `from_f64`, whose
/// result depends on the CPU (with F16C it rounds through `f32`) and whose software path
/// ignores fraction bits below the top 20.
pub fn op(format: Format, kind: OpKind, a: u32, b: u32) -> u32 {
    match format {
        Format::Binary32 => op_f32(kind, a, b),
        Format::Binary16 | Format::Bfloat16 => {
            let x = f64::from_bits(narrow::widen(format, a));
            let y = f64::from_bits(narrow::widen(format, b));
            let r = match kind {
                OpKind::Add => x + y,
                OpKind::Sub => x - y,
                OpKind::Mul => x * y,
                OpKind::Div => x / y,
                OpKind::Sqrt => x.sqrt(),
                OpKind::Abs => return a & 0x7FFF,
                OpKind::Lt => return u32::from(x < y),
                OpKind::Le => return u32::from(x <= y),
            };
            narrow::narrow(format, r.to_bits(), false, Rounding::NearestEven).0
        }
    }
}
