//! The conditioning layer and the configuration checks, for every backend compiled in.

use super::*;

fn arith(format: Format, backend: Backend, conditioning: Conditioning) -> Arith {
    Arith::new(ArithConfig {
        format,
        rounding: Rounding::NearestEven,
        backend,
        conditioning,
    })
    .expect("nearest even is valid for every backend")
}

fn backends() -> Vec<Backend> {
    let mut v = vec![Backend::Native];
    if cfg!(feature = "softfloat") {
        v.push(Backend::SoftFloat);
    }
    v
}

const FORMATS: [Format; 3] = [Format::Binary32, Format::Binary16, Format::Bfloat16];

const ONE_B32: u32 = 0x3F80_0000;
const TWO_POW_100: u32 = 0x7180_0000; // biased exponent 227
const MIN_SUB: u32 = 0x0000_0001;
const MIN_NORMAL: u32 = 0x0080_0000;
const HALF: u32 = 0x3F00_0000;

/// One expected result: `kind` on `a` and `b` in a format under a conditioning.
type Case = (Format, Conditioning, OpKind, u32, u32, u32);

/// Checks every case on every backend.
fn check_cases(cases: &[Case]) {
    for be in backends() {
        for &(f, c, k, a, b, want) in cases {
            let got = arith(f, be, c).op(k, a, b);
            assert_eq!(got, want, "{be:?} {f:?} {c:?} {k:?}({a:#x}, {b:#x})");
        }
    }
}

const B32: Format = Format::Binary32;
const B16: Format = Format::Binary16;
const BF16: Format = Format::Bfloat16;
const INTEL: Conditioning = Conditioning::INTEL;
const IEEE: Conditioning = Conditioning::IEEE;

/// The Intel conditioning flushes subnormal operands and results to zero; IEEE keeps both.
#[test]
fn subnormal_inputs_and_outputs_are_flushed() {
    use OpKind::{Add, Div, Mul, Sub};
    check_cases(&[
        // Subnormal operands: 2^-149 * 2^100 = 2^-49, biased exponent 78.
        (B32, IEEE, Mul, MIN_SUB, TWO_POW_100, 0x2700_0000),
        (B32, INTEL, Mul, MIN_SUB, TWO_POW_100, 0),
        (B32, INTEL, Mul, 0x8000_0001, TWO_POW_100, 0x8000_0000),
        // A flushed operand is a zero: x + subnormal = x exactly, and 1 / subnormal = inf.
        (B32, INTEL, Add, ONE_B32, 0x007F_FFFF, ONE_B32),
        (B32, INTEL, Div, ONE_B32, MIN_SUB, 0x7F80_0000),
        (B32, IEEE, Div, ONE_B32, 0x0040_0000, 0x7F00_0000), // 2^127
        // bfloat16: 2^-133 * 2^100 = 2^-33, biased exponent 94 = 0x5E.
        (BF16, IEEE, Mul, 0x0001, 0x7180, 0x2F00),
        (BF16, INTEL, Mul, 0x0001, 0x7180, 0),
        // binary16: 2^-24 * 2^15 = 2^-9, biased exponent 6.
        (B16, IEEE, Mul, 0x0001, 0x7800, 0x1800),
        (B16, INTEL, Mul, 0x0001, 0x7800, 0),
        // Subnormal results: 2^-126 * 0.5 = 2^-127, a subnormal with the top fraction bit set.
        (B32, IEEE, Mul, MIN_NORMAL, HALF, 0x0040_0000),
        (B32, INTEL, Mul, MIN_NORMAL, HALF, 0),
        (B32, IEEE, Mul, 0x8080_0000, HALF, 0x8040_0000),
        (B32, INTEL, Mul, 0x8080_0000, HALF, 0x8000_0000),
        // Difference of the two smallest normals: 2^-149.
        (B32, IEEE, Sub, 0x0080_0001, MIN_NORMAL, MIN_SUB),
        (B32, INTEL, Sub, 0x0080_0001, MIN_NORMAL, 0),
        (BF16, IEEE, Mul, 0x0080, 0x3F00, 0x0040),
        (BF16, INTEL, Mul, 0x0080, 0x3F00, 0),
        (BF16, INTEL, Mul, 0x8080, 0x3F00, 0x8000),
        (B16, IEEE, Mul, 0x0400, 0x3800, 0x0200),
        (B16, INTEL, Mul, 0x0400, 0x3800, 0),
    ]);
}

#[test]
fn nan_results_are_canonical() {
    let nan_ops: [(OpKind, u32, u32); 5] = [
        (OpKind::Div, 0, 0),
        (OpKind::Sqrt, 0xBF80_0000, 0),
        (OpKind::Sub, 0x7F80_0000, 0x7F80_0000),
        (OpKind::Add, 0xFFC0_1234, ONE_B32),
        (OpKind::Mul, ONE_B32, 0x7F80_0005), // signalling
    ];
    for be in backends() {
        let intel = arith(Format::Binary32, be, Conditioning::INTEL);
        let ieee = arith(Format::Binary32, be, Conditioning::IEEE);
        let sqrt_core = arith(
            Format::Binary32,
            be,
            Conditioning {
                nan_bits: Some(0x7F80_0001),
                ..Conditioning::INTEL
            },
        );
        for (k, a, b) in nan_ops {
            assert!(is_nan(Format::Binary32, ieee.op(k, a, b)), "{be:?} {k:?}");
            assert_eq!(intel.op(k, a, b), 0x7FC0_0000, "{be:?} {k:?}");
            assert_eq!(sqrt_core.op(k, a, b), 0x7F80_0001, "{be:?} {k:?}");
        }
        // Non-NaN results are untouched by nan_bits.
        assert_eq!(sqrt_core.op(OpKind::Sqrt, 0x4080_0000, 0), 0x4000_0000);
        for (f, canon) in [(Format::Binary16, 0x7E00), (Format::Bfloat16, 0x7FC0)] {
            let intel = arith(f, be, Conditioning::INTEL);
            let minus_one = from_f64(f, -1.0);
            assert_eq!(intel.op(OpKind::Sqrt, minus_one, 0), canon, "{be:?} {f:?}");
            assert_eq!(intel.op(OpKind::Div, 0, 0), canon, "{be:?} {f:?}");
            let sqrt_core = arith(
                f,
                be,
                Conditioning {
                    nan_bits: Some(0x7F80_0001),
                    ..Conditioning::INTEL
                },
            );
            // A 16-bit NaN keeps the sign and top fraction bits and is forced quiet.
            assert_eq!(
                sqrt_core.op(OpKind::Sqrt, minus_one, 0),
                canon,
                "{be:?} {f:?}"
            );
        }
    }
}

#[cfg(feature = "softfloat")]
#[test]
fn softfloat_ieee_nans_follow_x86() {
    let ieee = arith(Format::Binary32, Backend::SoftFloat, Conditioning::IEEE);
    // Default NaN 0xFFC00000; a NaN operand's payload is kept and quieted.
    assert_eq!(ieee.op(OpKind::Div, 0, 0), 0xFFC0_0000);
    assert_eq!(ieee.op(OpKind::Add, 0x7F80_0005, ONE_B32), 0x7FC0_0005);
    let bf = arith(Format::Bfloat16, Backend::SoftFloat, Conditioning::IEEE);
    assert_eq!(bf.op(OpKind::Div, 0, 0), 0xFFC0);
    assert_eq!(bf.op(OpKind::Add, 0x7F81, 0x3F80), 0x7FC1);
    let (_, fl) = bf.op_flags(OpKind::Add, 0x7F81, 0x3F80);
    assert!(fl.invalid);
}

#[test]
fn abs_clears_the_sign_only() {
    for be in backends() {
        for c in [Conditioning::INTEL, Conditioning::IEEE] {
            let a = arith(Format::Binary32, be, c);
            assert_eq!(a.op(OpKind::Abs, 0xBF80_0000, 0), ONE_B32);
            assert_eq!(a.op(OpKind::Abs, ONE_B32, 0), ONE_B32);
            assert_eq!(a.op(OpKind::Abs, 0x8000_0000, 0), 0);
            assert_eq!(a.op(OpKind::Abs, 0xFF80_0000, 0), 0x7F80_0000);
            assert_eq!(a.op(OpKind::Abs, 0xFFC0_0001, 0), 0x7FC0_0001);
            assert_eq!(a.op_flags(OpKind::Abs, 0xFF80_0001, 0).1, Flags::default());
            let h = arith(Format::Bfloat16, be, c);
            assert_eq!(h.op(OpKind::Abs, 0xBF80, 0), 0x3F80);
            let h = arith(Format::Binary16, be, c);
            assert_eq!(h.op(OpKind::Abs, 0xBC00, 0), 0x3C00);
        }
        // A subnormal operand is flushed first under Intel conditioning.
        let intel = arith(Format::Binary32, be, Conditioning::INTEL);
        let ieee = arith(Format::Binary32, be, Conditioning::IEEE);
        assert_eq!(intel.op(OpKind::Abs, 0x8000_0001, 0), 0);
        assert_eq!(ieee.op(OpKind::Abs, 0x8000_0001, 0), MIN_SUB);
    }
}

#[test]
fn comparisons_with_nan_are_false() {
    for be in backends() {
        for f in FORMATS {
            for c in [Conditioning::INTEL, Conditioning::IEEE] {
                let a = arith(f, be, c);
                let one = a.from_f64(1.0);
                let qnan = a.from_f64(f64::NAN);
                let snan = match f {
                    Format::Binary32 => 0x7F80_0001,
                    Format::Binary16 => 0x7C01,
                    Format::Bfloat16 => 0x7F81,
                };
                let neg_nan = qnan | sign_bit(f);
                for n in [qnan, snan, neg_nan] {
                    for k in [OpKind::Lt, OpKind::Le] {
                        assert_eq!(a.op(k, n, one), 0, "{be:?} {f:?} {k:?}");
                        assert_eq!(a.op(k, one, n), 0, "{be:?} {f:?} {k:?}");
                        assert_eq!(a.op(k, n, n), 0, "{be:?} {f:?} {k:?}");
                    }
                }
                let zero = 0;
                let neg_zero = sign_bit(f);
                assert_eq!(a.op(OpKind::Lt, neg_zero, zero), 0);
                assert_eq!(a.op(OpKind::Le, zero, neg_zero), 1);
                assert_eq!(a.op(OpKind::Lt, zero, one), 1);
                assert_eq!(a.op(OpKind::Le, one, one), 1);
                assert_eq!(a.op(OpKind::Lt, one, one), 0);
                // Flushed operands compare as zeros.
                let want = u32::from(c == Conditioning::IEEE);
                assert_eq!(a.op(OpKind::Lt, 1, 2), want, "{be:?} {f:?}");
            }
        }
    }
}

#[test]
fn native_backend_rounds_to_nearest_even_only() {
    for f in FORMATS {
        for r in [
            Rounding::NearestAway,
            Rounding::TowardZero,
            Rounding::TowardPositive,
            Rounding::TowardNegative,
        ] {
            let cfg = ArithConfig {
                format: f,
                rounding: r,
                backend: Backend::Native,
                conditioning: Conditioning::INTEL,
            };
            let err = Arith::new(cfg).expect_err("native cannot round this way");
            assert!(err.to_string().contains("nearest even"), "{err}");
            let soft = Arith::new(ArithConfig {
                backend: Backend::SoftFloat,
                ..cfg
            });
            assert_eq!(soft.is_ok(), cfg!(feature = "softfloat"));
        }
        let cfg = ArithConfig {
            format: f,
            ..ArithConfig::default()
        };
        assert!(Arith::new(cfg).is_ok());
    }
}

#[test]
fn defaults_are_the_thesis_configuration() {
    let a = Arith::default();
    assert_eq!(
        a.config(),
        ArithConfig {
            format: Format::Binary32,
            rounding: Rounding::NearestEven,
            backend: Backend::Native,
            conditioning: Conditioning::INTEL,
        }
    );
    assert_eq!(Conditioning::default(), Conditioning::INTEL);
    assert_eq!(a.op_flags(OpKind::Div, 0, 0).1, Flags::default());
}

#[test]
fn conversions_are_exact_and_correctly_rounded() {
    // 1 + 2^-8 + 2^-40 lies just above a bfloat16 tie; the 2^-40 must not be lost.
    let v = 1.0 + 2f64.powi(-8) + 2f64.powi(-40);
    assert_eq!(from_f64(Format::Bfloat16, v), 0x3F81);
    assert_eq!(from_f64(Format::Bfloat16, 1.0 + 2f64.powi(-8)), 0x3F80);
    // binary16: 1 + 2^-11 + 2^-40 rounds up to 1 + 2^-10.
    assert_eq!(
        from_f64(Format::Binary16, 1.0 + 2f64.powi(-11) + 2f64.powi(-40)),
        0x3C01
    );
    assert_eq!(from_f64(Format::Binary16, 65520.0), 0x7C00); // tie above max: infinity
    assert_eq!(from_f64(Format::Binary16, 65519.99), 0x7BFF);
    assert_eq!(from_f64(Format::Binary16, 2f64.powi(-25)), 0); // tie with 0: even
    assert_eq!(from_f64(Format::Binary16, -3.0 * 2f64.powi(-25)), 0x8002);
    for f in [Format::Binary16, Format::Bfloat16] {
        for bits in 0..=0xFFFFu32 {
            if !is_nan(f, bits) {
                assert_eq!(from_f64(f, to_f64(f, bits)), bits, "{f:?} {bits:#06x}");
            }
        }
    }
    let a = Arith::default();
    assert_eq!(a.from_f64(0.1), 0x3DCC_CCCD);
    assert_eq!(a.to_f64(0x3DCC_CCCD), 0.1f32 as f64);
    assert!(a.is_non_finite(0xFF80_0000) && a.is_non_finite(0x7FC0_0000));
    assert!(!a.is_non_finite(0x7F7F_FFFF));
}

#[test]
fn flush_and_classification() {
    assert_eq!(flush(Format::Binary32, 0x807F_FFFF), 0x8000_0000);
    assert_eq!(flush(Format::Binary32, 0x0080_0000), 0x0080_0000);
    assert_eq!(flush(Format::Binary16, 0x83FF), 0x8000);
    assert_eq!(flush(Format::Bfloat16, 0x007F), 0);
    assert!(is_nan(Format::Binary32, 0x7F80_0001) && !is_nan(Format::Binary32, 0x7F80_0000));
    assert!(is_nan(Format::Binary16, 0xFC01) && !is_nan(Format::Binary16, 0x7C00));
    assert!(is_nan(Format::Bfloat16, 0x7FC0) && !is_nan(Format::Bfloat16, 0xFF80));
}
