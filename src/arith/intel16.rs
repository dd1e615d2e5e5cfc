//! binary16 and bfloat16 with Intel's conditioning in one inlined step, computed in `f32`.
//!
//! The same results as [`Arith::op`](super::Arith::op)'s general path (widen to `f64`,
//! compute, narrow), faster: the operands are flushed first, so they are zeros, normal
//! numbers, infinities or NaNs, which widen to `f32` by moving bits; the operation rounds
//! to `f32`; the result rounds to the 16-bit format by integer arithmetic. The double
//! rounding is innocuous for the reasons given at [`native::op`](super::native::op): `f32`
//! carries 24 >= 2p + 2 bits for p = 11 (binary16) and p = 8 (bfloat16); a result the
//! format would make subnormal is flushed to zero anyway, and the one boundary that
//! matters, whether a result rounds up to the smallest normal number, lies where `f32` is
//! still 22 or more bits precise. `tests` compares both paths on random and special
//! operands of every kind.

use super::{Format, OpKind};

/// The 16-bit formats on the native backend, round to nearest even, subnormals flushed
/// both ways, one NaN pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Narrow16Intel {
    bf16: bool,
    /// The format's NaN pattern every NaN result takes.
    nan: u32,
}

impl Narrow16Intel {
    /// `nan` is the format's own pattern.
    pub(crate) fn new(format: Format, nan: u32) -> Option<Self> {
        match format {
            Format::Binary32 => None,
            Format::Binary16 => Some(Self { bf16: false, nan }),
            Format::Bfloat16 => Some(Self { bf16: true, nan }),
        }
    }

    /// The format.
    #[inline(always)]
    pub(crate) fn format(self) -> Format {
        if self.bf16 {
            Format::Bfloat16
        } else {
            Format::Binary16
        }
    }

    /// The `f32` bits of a flushed operand (no subnormals).
    #[inline(always)]
    fn widen(self, x: u32) -> u32 {
        if self.bf16 {
            return x << 16;
        }
        let sign = (x & 0x8000) << 16;
        let e = x & 0x7C00;
        let frac = (x & 0x03FF) << 13;
        match e {
            0 => sign,
            0x7C00 => sign | 0x7F80_0000 | frac,
            // Rebias the exponent: 127 - 15 = 112.
            _ => sign | (((e >> 10) + 112) << 23) | frac,
        }
    }

    /// A flushed operand: a subnormal becomes a zero of its sign.
    #[inline(always)]
    fn flush(self, x: u32) -> u32 {
        let e = if self.bf16 { 0x7F80 } else { 0x7C00 };
        if x & e == 0 { x & 0x8000 } else { x }
    }

    /// `r` rounded to nearest even in the format, a subnormal result flushed, a NaN
    /// replaced by the pattern.
    #[inline(always)]
    fn narrow(self, r: f32) -> u32 {
        let b = r.to_bits();
        if r.is_nan() {
            return self.nan;
        }
        let sign = (b >> 16) & 0x8000;
        if self.bf16 {
            // Round the low 16 bits away, ties to even; a carry into the exponent is the
            // right result (up to infinity included).
            let t = (b & 0x7FFF_FFFF) + 0x7FFF + ((b >> 16) & 1);
            let h = t >> 16;
            return if h & 0x7F80 == 0 { sign } else { sign | h };
        }
        let a = b & 0x7FFF_FFFF;
        // 65520 = 65504 + half an ulp: a tie there goes to even, which is infinity.
        if a >= 0x477F_F000 {
            return sign | 0x7C00;
        }
        // Below 2^-14 - 2^-25 the result is subnormal (or zero) and is flushed.
        if a < 0x387F_E000 {
            return sign;
        }
        // From 2^-14 - 2^-25 (a tie, to the even 2^-14) up to 2^-14: the smallest normal.
        if a < 0x3880_0000 {
            return sign | 0x0400;
        }
        let t = a + 0x0FFF + ((a >> 13) & 1);
        sign | ((t >> 13) - (112 << 10))
    }

    /// One operation, as [`Arith::op`](super::Arith::op) computes it for this
    /// configuration.
    #[inline(always)]
    pub(crate) fn op(self, kind: OpKind, a: u32, b: u32) -> u32 {
        let (a, b) = (self.flush(a), self.flush(b));
        if matches!(kind, OpKind::Abs) {
            return a & 0x7FFF;
        }
        let r = super::native::op_f32(kind, self.widen(a), self.widen(b));
        // A comparison's 1 or 0 is the result as it is; anything else rounds to the format.
        if matches!(kind, OpKind::Lt | OpKind::Le) {
            r
        } else {
            self.narrow(f32::from_bits(r))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arith::{Arith, ArithConfig};

    fn general(format: Format) -> Arith {
        // The general path: a conditioning equal to Intel's but spelled out, which the
        // fast paths do not take (see `Arith::new`).
        let mut a = Arith::new(ArithConfig {
            format,
            ..ArithConfig::default()
        })
        .unwrap();
        a.intel16 = None;
        a
    }

    #[test]
    fn equals_the_general_path() {
        let mut rng = crate::generate::SplitMix64(0x1234_5678_9abc_def0);
        let mut next = move || rng.next_u64();
        for format in [Format::Binary16, Format::Bfloat16] {
            let slow = general(format);
            let fast = Arith::new(ArithConfig {
                format,
                ..ArithConfig::default()
            })
            .unwrap()
            .intel16
            .expect("the 16-bit Intel configuration has the fast path");
            let (exp, frac) = if format == Format::Binary16 {
                (0x7C00u32, 0x03FFu32)
            } else {
                (0x7F80, 0x007F)
            };
            // Zeros, the extremes of the normal range, infinities, NaNs, subnormals.
            let special = [
                0,
                0x8000,
                1,
                frac,
                frac + 1,
                exp - 1,
                exp,
                exp | 1,
                exp | (frac + 1) >> 1,
                0x8000 | exp,
                0x8000 | 1,
                0x3C00,
                0x3F80,
                0x0400,
                0x0401,
                0x0080,
                0x0081,
            ];
            for i in 0..4_000_000u64 {
                let r = next();
                let (min_normal, one) = if format == Format::Binary16 {
                    (0x0400u32, 0x3C00u32)
                } else {
                    (0x0080, 0x3F80)
                };
                let pick = |r: u64| -> u32 {
                    let sign = (r >> 40) as u32 & 0x8000;
                    let near = |c: u32| c - 2 * (frac + 1) + (r >> 20) as u32 % (4 * (frac + 1));
                    match r % 8 {
                        0 => special[(r >> 8) as usize % special.len()],
                        // Near the smallest normal number and near 1: their products,
                        // quotients and sums reach the rounding up to the smallest normal.
                        1 => sign | near(min_normal + 2 * (frac + 1)),
                        2 => sign | near(one),
                        _ => (r >> 16) as u32 & 0xFFFF,
                    }
                };
                let (a, b) = (pick(r), pick(r >> 24 | i << 40));
                for kind in OpKind::ALL {
                    assert_eq!(
                        fast.op(kind, a, b),
                        slow.op(kind, a, b),
                        "{format:?} {kind:?} {a:#06x} {b:#06x}"
                    );
                }
            }
        }
    }
}
