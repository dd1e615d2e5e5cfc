//! Floating-point arithmetic of the Intel IP cores (thesis 4.3.2), bit-exact.
//!
//! Every value in the unit travels as raw bits in a `u32` (a 32-bit `RegN`); binary16 and
//! bfloat16 values use the low 16 bits. An [`Arith`] is one arithmetic configuration: a
//! [`Format`], a [`Backend`] that computes correctly rounded IEEE results, and the
//! [`Conditioning`] that the Intel cores apply around them (denormal flushing, the NaN they
//! emit). Both the cycle-accurate and the untimed model call [`Arith::op`], so their
//! arithmetic cannot differ.
//!
//! The conditioning defaults ([`Conditioning::INTEL`]) follow Intel's *Floating-Point IP
//! Cores User Guide* (document 683750): section 1.4, "Floating-Point IP Cores General
//! Features", states that the cores do not support denormal inputs and force a denormal
//! input to zero before any operation; section 1.5.3, "Rounding", states that round to
//! nearest with ties to even is the only rounding the cores implement. The defaults also
//! flush denormal results to zero and give every NaN result one pattern, 0x7FC00000;
//! the pattern differs between cores (one square-root core emits 0x7F800001), so it is
//! configurable ([`Conditioning::nan_bits`]), as are both flushes.
//!
//! Both backends give correctly rounded results in every format: binary16 and bfloat16
//! are computed in binary64 and rounded once more by an integer narrowing that does not
//! depend on the host CPU (see the `native` and `soft` module sources for why the two
//! roundings cannot differ from one).

mod intel16;
pub(crate) use intel16::Narrow16Intel;
mod narrow;
mod native;
#[cfg(feature = "softfloat")]
mod soft;
#[cfg(test)]
mod tests;

use std::fmt;

/// The number format of every datapath word.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Format {
    /// IEEE 754 binary32, the thesis's format.
    #[default]
    Binary32,
    /// IEEE 754 binary16 (half precision), in the low 16 bits.
    Binary16,
    /// bfloat16 (8-bit exponent, 7-bit fraction), in the low 16 bits.
    Bfloat16,
}

impl Format {
    /// The value of `--format` that selects it.
    pub fn name(self) -> &'static str {
        match self {
            Format::Binary32 => "binary32",
            Format::Binary16 => "binary16",
            Format::Bfloat16 => "bfloat16",
        }
    }
}

/// IEEE 754 rounding-direction attributes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Rounding {
    /// roundTiesToEven: the only mode the Intel cores offer.
    #[default]
    NearestEven,
    /// roundTiesToAway.
    NearestAway,
    /// roundTowardZero.
    TowardZero,
    /// roundTowardPositive.
    TowardPositive,
    /// roundTowardNegative.
    TowardNegative,
}

impl Rounding {
    /// Every rounding direction.
    pub const ALL: [Rounding; 5] = [
        Rounding::NearestEven,
        Rounding::NearestAway,
        Rounding::TowardZero,
        Rounding::TowardPositive,
        Rounding::TowardNegative,
    ];

    /// The value of `--rounding` that selects it.
    pub fn name(self) -> &'static str {
        match self {
            Rounding::NearestEven => "nearest-even",
            Rounding::NearestAway => "nearest-away",
            Rounding::TowardZero => "toward-zero",
            Rounding::TowardPositive => "toward-positive",
            Rounding::TowardNegative => "toward-negative",
        }
    }
}

/// Which library computes the IEEE results.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Backend {
    /// Rust's own `f32` arithmetic: round to nearest even only, fastest.
    #[default]
    Native,
    /// Berkeley SoftFloat 3 through `softfloat-wrapper`: every rounding mode and the
    /// exception flags.
    SoftFloat,
}

impl Backend {
    /// The value of `--backend` that selects it.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Native => "native",
            Backend::SoftFloat => "softfloat",
        }
    }
}

/// An operation an IP core performs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OpKind {
    /// `a + b` (ALTERA_FP_FUNCTIONS adder).
    Add,
    /// `a - b` (subtractor).
    Sub,
    /// `a * b` (multiplier).
    Mul,
    /// `a / b` (divider).
    Div,
    /// `sqrt(a)` (square root; `b` ignored).
    Sqrt,
    /// `|a|` (absolute value; `b` ignored): clears the sign bit, NaNs included.
    Abs,
    /// `a < b` as 1 or 0 (comparator, "less than" output); false when either is NaN.
    Lt,
    /// `a <= b` as 1 or 0 (comparator, "less or equal" output); false when either is NaN.
    Le,
}

impl OpKind {
    /// Every operation, in declaration order (so `kind as usize` indexes it).
    pub const ALL: [OpKind; 8] = [
        OpKind::Add,
        OpKind::Sub,
        OpKind::Mul,
        OpKind::Div,
        OpKind::Sqrt,
        OpKind::Abs,
        OpKind::Lt,
        OpKind::Le,
    ];
}

/// IEEE exception flags raised by one operation (SoftFloat backend only; the native
/// backend reports none). They describe the IEEE operation on the operands after input
/// conditioning, before output conditioning: a subnormal result flushed to zero still
/// reports what the IEEE operation raised. Underflow means tiny after rounding and
/// inexact, as in SoftFloat's x86 specialisation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Flags {
    /// Invalid operation (0/0, inf - inf, 0 * inf, sqrt(-1), a signalling NaN operand; the
    /// comparisons are quiet, so a quiet NaN compared raises nothing).
    pub invalid: bool,
    /// Division of a finite non-zero number by zero.
    pub div_by_zero: bool,
    /// Overflow.
    pub overflow: bool,
    /// Underflow (tiny and inexact).
    pub underflow: bool,
    /// Inexact.
    pub inexact: bool,
}

/// What the Intel cores do around the IEEE operation.
///
/// Intel's Floating-Point IP Cores User Guide (document 683750, UG-01058)
/// documents round to nearest even as the only rounding (section 1.5.3) and that a
/// denormal input is forced to zero before the operation (section 1.4). The defaults
/// ([`Conditioning::INTEL`]) follow it, flush denormal results as well and emit one
/// canonical quiet NaN.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Conditioning {
    /// Treat a subnormal operand as a zero of the same sign.
    pub flush_subnormal_inputs: bool,
    /// Replace a subnormal result by a zero of the same sign.
    pub flush_subnormal_outputs: bool,
    /// The bits of the NaN a core emits for any NaN result (`None`: keep the backend's
    /// IEEE result). Default: 0x7FC00000 (binary32), the quiet NaN with a positive sign.
    /// Given as a binary32 pattern; binary16 and bfloat16 keep its sign and top fraction
    /// bits and force their quiet bit. Any binary32 pattern is emitted as is, even a
    /// signalling one such as 0x7F800001.
    pub nan_bits: Option<u32>,
}

impl Default for Conditioning {
    /// [`Conditioning::INTEL`].
    fn default() -> Self {
        Self::INTEL
    }
}

impl Conditioning {
    /// Intel's documented behaviour: flush both ways, one canonical quiet NaN.
    pub const INTEL: Self = Self {
        flush_subnormal_inputs: true,
        flush_subnormal_outputs: true,
        nan_bits: Some(0x7FC0_0000),
    };
    /// Plain IEEE 754: no flushing, the backend's NaN.
    pub const IEEE: Self = Self {
        flush_subnormal_inputs: false,
        flush_subnormal_outputs: false,
        nan_bits: None,
    };
}

/// An arithmetic configuration of the whole unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct ArithConfig {
    /// Number format.
    pub format: Format,
    /// Rounding direction (the native backend supports only [`Rounding::NearestEven`]).
    pub rounding: Rounding,
    /// Which library computes.
    pub backend: Backend,
    /// Intel conditioning.
    pub conditioning: Conditioning,
}

/// A configuration that cannot be built; the message says why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArithError(
    /// What is wrong with the configuration.
    pub String,
);

impl fmt::Display for ArithError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for ArithError {}

/// A validated [`ArithConfig`], ready to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Arith {
    cfg: ArithConfig,
    /// True for the common binary32 / native / nearest-even case, checked once per op.
    fast: bool,
    /// The thesis's configuration exactly, computed by [`Binary32Intel`].
    intel32: Option<Binary32Intel>,
    /// The same conditioning in a 16-bit format, computed in `f32`.
    intel16: Option<intel16::Narrow16Intel>,
}

/// The thesis's arithmetic in one inlined step: binary32 on the native backend (round to
/// nearest even, the host's `f32`) with Intel's conditioning: subnormal operands and
/// results flushed to a zero of their sign, every NaN result replaced by one pattern.
/// [`Arith::op`] uses it whenever the configuration is exactly this one, and the models'
/// inner loops call it directly, so that the conditioning is written once.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Binary32Intel {
    nan: u32,
}

impl Binary32Intel {
    /// The kernel for `a`'s configuration, if it is binary32, native, flushing both ways
    /// and emitting one NaN pattern.
    pub fn of(a: &Arith) -> Option<Self> {
        a.intel32
    }

    fn for_config(c: &ArithConfig) -> Option<Self> {
        let cd = c.conditioning;
        let exact = c.format == Format::Binary32
            && c.backend == Backend::Native
            && cd.flush_subnormal_inputs
            && cd.flush_subnormal_outputs;
        if exact {
            cd.nan_bits.map(|nan| Self { nan })
        } else {
            None
        }
    }

    /// The NaN pattern every result that is a NaN takes.
    pub fn nan(&self) -> u32 {
        self.nan
    }

    /// One operation, as [`Arith::op`] computes it for this configuration.
    #[inline(always)]
    pub fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        let (a, b) = (flush32(a), flush32(b));
        let r = native::op_f32(kind, a, b);
        match kind {
            // A sign-bit operation and the comparator's 1 or 0 take no output conditioning.
            OpKind::Abs | OpKind::Lt | OpKind::Le => r,
            _ if r & 0x7FFF_FFFF > 0x7F80_0000 => self.nan,
            _ => flush32(r),
        }
    }
}

/// A binary32 subnormal becomes a zero of its sign: with a zero exponent field, keeping
/// only the sign is the identity on zeros, so no test of the fraction is needed.
#[inline(always)]
fn flush32(x: u32) -> u32 {
    if x & 0x7F80_0000 == 0 {
        x & 0x8000_0000
    } else {
        x
    }
}

impl Default for Arith {
    /// binary32, round to nearest even, native backend, Intel conditioning.
    fn default() -> Self {
        Self::new(ArithConfig::default()).expect("the default configuration is valid")
    }
}

impl Arith {
    /// Validates `cfg`: the native backend rounds to nearest even only, and the SoftFloat
    /// backend needs the `softfloat` feature.
    pub fn new(cfg: ArithConfig) -> Result<Self, ArithError> {
        if cfg.backend == Backend::Native && cfg.rounding != Rounding::NearestEven {
            return Err(ArithError(format!(
                "the native backend rounds to nearest even only, not {} (--backend \
                 softfloat has every rounding)",
                cfg.rounding.name()
            )));
        }
        #[cfg(not(feature = "softfloat"))]
        if cfg.backend == Backend::SoftFloat {
            return Err(ArithError(
                "the SoftFloat backend needs the `softfloat` cargo feature".into(),
            ));
        }
        let fast = cfg.format == Format::Binary32 && cfg.backend == Backend::Native;
        Ok(Self {
            cfg,
            fast,
            intel32: Binary32Intel::for_config(&cfg),
            intel16: match cfg.conditioning {
                Conditioning {
                    flush_subnormal_inputs: true,
                    flush_subnormal_outputs: true,
                    nan_bits: Some(n),
                } if cfg.backend == Backend::Native => {
                    intel16::Narrow16Intel::new(cfg.format, canonical_nan(cfg.format, n))
                }
                _ => None,
            },
        })
    }

    /// The configuration.
    pub fn config(&self) -> ArithConfig {
        self.cfg
    }

    /// The inlinable kernel of a 16-bit format with Intel's conditioning, if this is one.
    pub(crate) fn intel16(&self) -> Option<Narrow16Intel> {
        self.intel16
    }

    /// One IP operation on raw bits, Intel conditioning included: operands flushed (if
    /// configured), the IEEE operation, then the result flushed and its NaN replaced (if
    /// configured). `Abs` only clears the sign bit; `Lt` and `Le` give 1 or 0 (0 when an
    /// operand is a NaN) and skip output conditioning.
    #[inline]
    pub fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        if let Some(k) = self.intel32 {
            return k.op(kind, a, b);
        }
        if let Some(k) = self.intel16 {
            return k.op(kind, a, b);
        }
        // Nobody reads the flags: SoftFloat's flag register is neither cleared nor read,
        // which halves its cost per operation.
        self.op_general::<false>(kind, a, b).0
    }

    /// One IP operation and the IEEE flags it raised (see [`Flags`]; always clear for the
    /// native backend and for `Abs`).
    #[inline]
    pub fn op_flags(&self, kind: OpKind, a: u32, b: u32) -> (u32, Flags) {
        if let Some(k) = self.intel32 {
            return (k.op(kind, a, b), Flags::default());
        }
        self.op_flags_general(kind, a, b)
    }

    /// [`Arith::op_flags`] for every configuration, step by step.
    pub(crate) fn op_flags_general(&self, kind: OpKind, a: u32, b: u32) -> (u32, Flags) {
        self.op_general::<true>(kind, a, b)
    }

    /// One operation, step by step; the flags only when `FLAGS` (else clear).
    #[inline]
    fn op_general<const FLAGS: bool>(&self, kind: OpKind, a: u32, b: u32) -> (u32, Flags) {
        let c = self.cfg.conditioning;
        let fmt = self.cfg.format;
        let (a, b) = if c.flush_subnormal_inputs {
            (flush(fmt, a), flush(fmt, b))
        } else {
            (a, b)
        };
        if matches!(kind, OpKind::Abs) {
            // A sign-bit operation: no rounding, no flags (IEEE 754 abs is quiet).
            return (a & !sign_bit(fmt), Flags::default());
        }
        let (r, flags) = if self.fast {
            (native::op_f32(kind, a, b), Flags::default())
        } else {
            self.backend_op::<FLAGS>(kind, a, b)
        };
        if matches!(kind, OpKind::Lt | OpKind::Le) {
            return (r, flags);
        }
        let r = if c.flush_subnormal_outputs {
            flush(fmt, r)
        } else {
            r
        };
        let r = match c.nan_bits {
            Some(n) if is_nan(fmt, r) => canonical_nan(fmt, n),
            _ => r,
        };
        (r, flags)
    }

    fn backend_op<const FLAGS: bool>(&self, kind: OpKind, a: u32, b: u32) -> (u32, Flags) {
        match self.cfg.backend {
            Backend::Native => (native::op(self.cfg.format, kind, a, b), Flags::default()),
            #[cfg(feature = "softfloat")]
            Backend::SoftFloat if FLAGS => soft::op(self.cfg.format, self.cfg.rounding, kind, a, b),
            #[cfg(feature = "softfloat")]
            Backend::SoftFloat => (
                soft::op_quiet(self.cfg.format, self.cfg.rounding, kind, a, b),
                Flags::default(),
            ),
            #[cfg(not(feature = "softfloat"))]
            Backend::SoftFloat => unreachable!("rejected by Arith::new"),
        }
    }

    /// Converts an `f64` to this format's bits (round to nearest even), for constants and
    /// ROM contents.
    pub fn from_f64(&self, v: f64) -> u32 {
        from_f64(self.cfg.format, v)
    }

    /// This format's bits as an `f64` (exact).
    pub fn to_f64(&self, bits: u32) -> f64 {
        to_f64(self.cfg.format, bits)
    }

    /// Whether `bits` is a NaN or an infinity in this format.
    pub fn is_non_finite(&self, bits: u32) -> bool {
        let f = self.cfg.format;
        (bits & exp_mask(f)) == exp_mask(f)
    }
}

/// The sign bit of a format.
pub fn sign_bit(f: Format) -> u32 {
    match f {
        Format::Binary32 => 0x8000_0000,
        Format::Binary16 | Format::Bfloat16 => 0x8000,
    }
}

fn exp_mask(f: Format) -> u32 {
    match f {
        Format::Binary32 => 0x7F80_0000,
        Format::Binary16 => 0x7C00,
        Format::Bfloat16 => 0x7F80,
    }
}

fn frac_mask(f: Format) -> u32 {
    match f {
        Format::Binary32 => 0x007F_FFFF,
        Format::Binary16 => 0x03FF,
        Format::Bfloat16 => 0x007F,
    }
}

/// Whether `bits` is a NaN of format `f`.
pub fn is_nan(f: Format, bits: u32) -> bool {
    (bits & exp_mask(f)) == exp_mask(f) && (bits & frac_mask(f)) != 0
}

/// A subnormal becomes a zero of the same sign; other values pass.
pub fn flush(f: Format, bits: u32) -> u32 {
    if bits & exp_mask(f) == 0 && bits & frac_mask(f) != 0 {
        bits & sign_bit(f)
    } else {
        bits
    }
}

/// The configured binary32 NaN pattern, narrowed to a 16-bit format by keeping its sign,
/// setting the exponent and keeping the top fraction bits (at least the quiet bit).
fn canonical_nan(f: Format, n: u32) -> u32 {
    match f {
        Format::Binary32 => n,
        Format::Binary16 => {
            let frac = ((n >> 13) & 0x3FF) | 0x200;
            ((n >> 16) & 0x8000) | 0x7C00 | frac
        }
        Format::Bfloat16 => {
            let frac = ((n >> 16) & 0x7F) | 0x40;
            ((n >> 16) & 0x8000) | 0x7F80 | frac
        }
    }
}

/// An `f64` rounded to nearest even into format `f` (correctly rounded, subnormals and
/// overflow to infinity included; a NaN keeps its sign and top payload bits and is
/// quieted).
pub fn from_f64(f: Format, v: f64) -> u32 {
    match f {
        Format::Binary32 => (v as f32).to_bits(),
        Format::Binary16 | Format::Bfloat16 => {
            narrow::narrow(f, v.to_bits(), false, Rounding::NearestEven).0
        }
    }
}

/// The exact `f64` value of bits of format `f` (a 16-bit NaN keeps its sign and payload).
pub fn to_f64(f: Format, bits: u32) -> f64 {
    match f {
        Format::Binary32 => f32::from_bits(bits) as f64,
        Format::Binary16 | Format::Bfloat16 => f64::from_bits(narrow::widen(f, bits)),
    }
}
