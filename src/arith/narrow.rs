//! Exact widening of a format to binary64 and correctly rounded narrowing back.
//!
//! Neither direction goes through `half` or the host's F16C unit: `half`'s software
//! fallback for `f64 -> f16/bf16` looks at only the top 20 fraction bits, so a value a
//! hair above a tie can round the wrong way, and which path `half` takes depends on the
//! CPU it runs on. These routines are plain integer code and give the same bits
//! everywhere.

use super::{Flags, Format, Rounding};

/// Exponent and fraction widths of a format.
#[inline]
fn layout(f: Format) -> (u32, u32) {
    match f {
        Format::Binary32 => (8, 23),
        Format::Binary16 => (5, 10),
        Format::Bfloat16 => (8, 7),
    }
}

const F64_FRAC: u64 = (1 << 52) - 1;
const F64_QUIET: u64 = 1 << 51;

/// The binary64 bits of the same value as `bits` of format `f`. Exact for every finite
/// value; a NaN keeps its sign and payload (the payload lands in the top fraction bits, so
/// a signalling NaN stays signalling).
pub(super) fn widen(f: Format, bits: u32) -> u64 {
    let (eb, fb) = layout(f);
    let sign = u64::from((bits >> (eb + fb)) & 1) << 63;
    let e = (bits >> fb) & ((1 << eb) - 1);
    let frac = u64::from(bits & ((1 << fb) - 1));
    let bias = (1i64 << (eb - 1)) - 1;
    if e == (1 << eb) - 1 {
        return sign | (0x7FF << 52) | (frac << (52 - fb));
    }
    if e == 0 {
        if frac == 0 {
            return sign;
        }
        // A subnormal frac * 2^(1 - bias - fb) is a normal binary64: move the leading one
        // to the hidden-bit position.
        let top = 63 - i64::from(frac.leading_zeros());
        let exp = top + 1 - bias - i64::from(fb) + 1023;
        let man = (frac << (52 - top)) & F64_FRAC;
        return sign | ((exp as u64) << 52) | man;
    }
    let exp = i64::from(e) - bias + 1023;
    sign | ((exp as u64) << 52) | (frac << (52 - fb))
}

/// Rounds the integer `m`, shifted right by `shift >= 1` bits, with `sticky` standing for
/// nonzero bits below `m`'s last one. Returns the rounded integer and whether it is
/// inexact.
#[inline]
fn round_shifted(m: u64, shift: i32, sticky: bool, neg: bool, rnd: Rounding) -> (u64, bool) {
    debug_assert!(shift >= 1);
    let (t, round_bit, rest) = if shift > 60 {
        // m < 2^53: everything is below the round bit.
        (0, false, m != 0)
    } else {
        let t = m >> shift;
        let round_bit = (m >> (shift - 1)) & 1 != 0;
        let rest = m & ((1u64 << (shift - 1)) - 1) != 0;
        (t, round_bit, rest)
    };
    let rest = rest || sticky;
    let inexact = round_bit || rest;
    let up = match rnd {
        Rounding::NearestEven => round_bit && (rest || t & 1 == 1),
        Rounding::NearestAway => round_bit,
        Rounding::TowardZero => false,
        Rounding::TowardPositive => inexact && !neg,
        Rounding::TowardNegative => inexact && neg,
    };
    (t + u64::from(up), inexact)
}

/// Rounds the binary64 value `x` (plus, when `sticky`, a nonzero amount of the same sign
/// smaller than `x`'s last place) to format `f` under `rnd`.
///
/// With `sticky` set to "the binary64 operation was inexact" and `x` computed toward
/// zero, this rounds the exact result once: `x` holds every bit down to binary64's last
/// place, and `sticky` says whether anything lies below it, which is all the rounding
/// needs as long as the target has fewer than 52 fraction bits. Flags follow SoftFloat
/// (x86 SSE specialisation): underflow when the result is tiny after rounding and inexact,
/// overflow and inexact when the rounded value exceeds the largest finite number, invalid
/// when `x` is a signalling NaN. A NaN keeps its sign and top payload bits and is quieted.
pub(super) fn narrow(f: Format, x: u64, sticky: bool, rnd: Rounding) -> (u32, Flags) {
    let (eb, fb) = layout(f);
    let neg = x >> 63 != 0;
    let sign = u32::from(neg) << (eb + fb);
    let emask = ((1u32 << eb) - 1) << fb;
    let e64 = ((x >> 52) & 0x7FF) as i32;
    let f64frac = x & F64_FRAC;
    let mut fl = Flags::default();
    if e64 == 0x7FF {
        if f64frac == 0 {
            return (sign | emask, fl);
        }
        fl.invalid = f64frac & F64_QUIET == 0;
        let quiet = 1u32 << (fb - 1);
        let payload = (f64frac >> (52 - fb)) as u32;
        return (sign | emask | quiet | payload, fl);
    }
    // The value is m * 2^e with an integer m < 2^53.
    let (m, e) = if e64 == 0 {
        (f64frac, -1074)
    } else {
        (f64frac | (1 << 52), e64 - 1075)
    };
    let (fb_i, bias) = (fb as i32, (1i32 << (eb - 1)) - 1);
    let emin = 1 - bias;
    // Exponent of m's leading one (-1075 for m = 0: below every target's range).
    let lead = e + 63 - m.leading_zeros() as i32;
    // Exponent of the target's last place at this magnitude.
    let q = (lead - fb_i).max(emin - fb_i);
    let (t, inexact) = round_shifted(m, q - e, sticky, neg, rnd);
    // t carries the hidden bit for normal results, so adding it to the biased exponent
    // field of the lowest binade handles subnormals and the carry into the next binade.
    let enc = (((q - (emin - fb_i)) as u64) << fb) + t;
    fl.inexact = inexact;
    if enc >= u64::from(emask) {
        fl.overflow = true;
        fl.inexact = true;
        let max = emask - 1;
        let to_inf = match rnd {
            Rounding::NearestEven | Rounding::NearestAway => true,
            Rounding::TowardZero => false,
            Rounding::TowardPositive => !neg,
            Rounding::TowardNegative => neg,
        };
        return (sign | if to_inf { emask } else { max }, fl);
    }
    if inexact && lead < emin {
        // Tiny after rounding: rounding to full precision with an unbounded exponent
        // stays below 2^emin. Only the binade just below 2^emin can round up to it.
        let tiny = lead < emin - 1 || {
            let (tu, _) = round_shifted(m, lead - fb_i - e, sticky, neg, rnd);
            tu < 1 << (fb + 1)
        };
        fl.underflow = tiny;
    }
    (sign | enc as u32, fl)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [Rounding; 5] = Rounding::ALL;

    #[test]
    fn widen_is_exact_for_every_16_bit_value() {
        for bits in 0..=0xFFFFu32 {
            let w = f64::from_bits(widen(Format::Binary16, bits));
            let h = half::f16::from_bits(bits as u16);
            if h.is_nan() {
                assert!(w.is_nan());
            } else {
                assert_eq!(w, h.to_f64(), "binary16 {bits:#06x}");
            }
            let w = f64::from_bits(widen(Format::Bfloat16, bits));
            let b = f32::from_bits(bits << 16);
            if b.is_nan() {
                assert!(w.is_nan());
            } else {
                assert_eq!(w, f64::from(b), "bfloat16 {bits:#06x}");
            }
        }
    }

    #[test]
    fn narrow_of_widen_is_identity() {
        for f in [Format::Binary16, Format::Bfloat16] {
            for bits in 0..=0xFFFFu32 {
                for rnd in ALL {
                    let (r, fl) = narrow(f, widen(f, bits), false, rnd);
                    if super::super::is_nan(f, bits) {
                        // Quieted, payload kept.
                        let quiet = if f == Format::Binary16 { 0x200 } else { 0x40 };
                        assert_eq!(r, bits | quiet, "{f:?} {bits:#06x}");
                    } else {
                        assert_eq!(r, bits, "{f:?} {bits:#06x} {rnd:?}");
                        assert_eq!(fl, Flags::default());
                    }
                }
            }
        }
    }

    #[test]
    fn bfloat16_ties_below_bit_20_round_correctly() {
        // 1 + 2^-8 + 2^-40: just above the tie between 1 and 1 + 2^-7.
        let x = 1.0 + 2f64.powi(-8) + 2f64.powi(-40);
        let (r, _) = narrow(Format::Bfloat16, x.to_bits(), false, Rounding::NearestEven);
        assert_eq!(r, 0x3F81);
        // 2^-134 + 2^-180: just above half the smallest subnormal.
        let x = 2f64.powi(-134) + 2f64.powi(-180);
        let (r, fl) = narrow(Format::Bfloat16, x.to_bits(), false, Rounding::NearestEven);
        assert_eq!(r, 0x0001);
        assert!(fl.underflow && fl.inexact);
    }
}
