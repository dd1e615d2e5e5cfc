//! The configuration of the unit: the parameters the thesis fixes as constants (d_THR,
//! sigma, delta, N_MAX, CONSTANT_1, EV0), the options beyond it (stop rule, shift mode, ROM
//! coordinates, start vector), the IP cores' latencies, and the arithmetic, as one
//! [`Config`] that [`Hardware::new`] resolves.

use super::*;

/// The stop rule of the inverse power iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum StopRule {
    /// `||VEC_CHECK|| <= |THETA| * delta`: what chapter 4 builds (3.3 step 5.6).
    #[default]
    Relative,
    /// `||VEC_CHECK|| <= delta`: what the published numbers of 5.2 imply.
    Absolute,
}

impl StopRule {
    /// `relative` or `absolute`.
    pub fn name(self) -> &'static str {
        match self {
            StopRule::Relative => "relative",
            StopRule::Absolute => "absolute",
        }
    }
}

/// How the shift sigma of the inverse power method is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum SigmaMode {
    /// CONSTANT_6 = `sigma` (the thesis).
    #[default]
    Fixed,
    /// sigma = `sigma` * trace(COV), computed in hardware by ADDtrace1, ADDtrace2 and
    /// MULTsigma (an option beyond the thesis, for data whose scale is not the thesis's).
    Trace,
}

impl SigmaMode {
    /// The value of `--sigma-mode` that selects it.
    pub fn name(self) -> &'static str {
        match self {
            SigmaMode::Fixed => "fixed",
            SigmaMode::Trace => "trace",
        }
    }
}

/// What the ROMs hold (`--rom-coordinates`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum RomCoordinates {
    /// The points' coordinates as the sensor gives them (the thesis).
    #[default]
    Absolute,
    /// Coordinates relative to the centre point (ROM address 4), formed in binary32 by
    /// [`REL_COORD`](crate::blocks::REL_COORD) while the ROMs are written and scaled by
    /// 2^[`Params::rom_scale`] (an option beyond the thesis, for narrow number formats).
    /// The constants follow the scale: CONSTANT_2 = (d_THR 2^s)^2, CONSTANT_6 = sigma 4^s
    /// in the fixed shift mode, CONSTANT_5 = delta 4^-s under the absolute stop rule.
    Relative,
}

impl RomCoordinates {
    /// The value of `--rom-coordinates` that selects it.
    pub fn name(self) -> &'static str {
        match self {
            RomCoordinates::Absolute => "absolute",
            RomCoordinates::Relative => "relative",
        }
    }
}

/// Where the inverse power iteration starts (`--start-vector`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum StartVector {
    /// EV0 = `Params::ev0`, (1, 1, 1) in the thesis.
    #[default]
    Fixed,
    /// EV0 = the column of the inverse whose diagonal entry is largest in magnitude,
    /// chosen by ABSdiag1..3, CMPdiag12/13/23 and MUX_SV_1..3 (an option beyond the
    /// thesis: that column is dominated by the wanted eigenvector, so no orientation of
    /// the normal is missed). Costs [`LatencyFormula::start_vector`] cycles once.
    Data,
}

impl StartVector {
    /// The value of `--start-vector` that selects it.
    pub fn name(self) -> &'static str {
        match self {
            StartVector::Fixed => "fixed",
            StartVector::Data => "data",
        }
    }
}

/// The algorithm's constants (thesis 3.4), with the thesis's values as defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Distance threshold d_THR in metres; CONSTANT_2 holds its square.
    pub d_thr: f64,
    /// The shift sigma (CONSTANT_6).
    pub sigma: f64,
    /// The stop threshold delta (CONSTANT_5).
    pub delta: f64,
    /// The maximum number of iterations N_MAX (N_CNT is a Counter8: 1..=256).
    pub n_max: u32,
    /// CONSTANT_1, the centroid's factor (the thesis: 1/9, "approximately equal to 0.11").
    pub inv9: f64,
    /// The first eigenvector estimate EV0.
    pub ev0: [f64; 3],
    /// The stop rule.
    pub stop_rule: StopRule,
    /// Whether `sigma` is the shift itself or its ratio to the covariance's trace.
    pub sigma_mode: SigmaMode,
    /// What the ROMs hold.
    pub rom_coordinates: RomCoordinates,
    /// Where the iteration starts.
    pub start_vector: StartVector,
    /// The exponent s of the relative ROM coordinates' scale 2^s; `None` chooses it from
    /// d_THR (see [`Params::rom_scale`]). Unused with absolute coordinates.
    pub rom_scale_log2: Option<i32>,
    /// ROMx, ROMy and ROMz are memories written through ports and a run begins on START
    /// (`--rom-ports`, beyond the thesis; the ports and the cycle convention are in
    /// hdl/README.md). Results and cycle counts are the same; only the clocked [`Unit`]
    /// and the VHDL differ.
    pub rom_ports: bool,
}

impl Params {
    /// The exponent s of the relative ROM coordinates' scale: `rom_scale_log2`, else the
    /// one that puts the scaled threshold d_THR 2^s in [8, 16). Then a neighbourhood inside
    /// the threshold has coordinates below 16, squares and covariance entries below 256,
    /// and the determinant of the shifted covariance (sixth power of the scale) of a
    /// 3 x 3 grid of spacing h stays a normal binary16 number for h down to about
    /// d_THR / 35 (1.4 mm for d_THR = 5 cm); measured on the real frame in
    /// docs/design-space.md.
    pub fn rom_scale(&self) -> i32 {
        self.rom_scale_log2
            .unwrap_or_else(|| (8.0 / self.d_thr).log2().ceil() as i32)
    }
}

impl Default for Params {
    fn default() -> Self {
        Self {
            d_thr: 0.3,
            sigma: 0.001,
            delta: 0.005,
            n_max: 256,
            inv9: 1.0 / 9.0,
            ev0: [1.0, 1.0, 1.0],
            stop_rule: StopRule::Relative,
            sigma_mode: SigmaMode::Fixed,
            rom_coordinates: RomCoordinates::Absolute,
            start_vector: StartVector::Fixed,
            rom_scale_log2: None,
            rom_ports: false,
        }
    }
}

/// IP core latencies in clock cycles (thesis 4.3.2), per kind, with per-instance overrides.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Latencies {
    /// Adder.
    pub add: u32,
    /// Subtractor.
    pub sub: u32,
    /// Multiplier.
    pub mul: u32,
    /// Divider.
    pub div: u32,
    /// Comparator.
    pub cmp: u32,
    /// Square root.
    pub sqrt: u32,
    /// Absolute value.
    pub abs: u32,
    /// Per-instance latencies by thesis name (e.g. `("DIV4_1", 6)`); a wait state then
    /// counts to the slowest instance it enables.
    pub overrides: Vec<(String, u32)>,
}

impl Default for Latencies {
    fn default() -> Self {
        Self {
            add: default_latency::ADD,
            sub: default_latency::SUB,
            mul: default_latency::MUL,
            div: default_latency::DIV,
            cmp: default_latency::CMP,
            sqrt: default_latency::SQRT,
            abs: default_latency::ABS,
            overrides: Vec::new(),
        }
    }
}

impl Latencies {
    /// One latency per core type, indexed like [`crate::ip::CORE_KINDS`].
    fn by_type(&self) -> [u32; 7] {
        [
            self.add, self.sub, self.mul, self.div, self.cmp, self.sqrt, self.abs,
        ]
    }
    /// The latency of a kind.
    pub fn of(&self, kind: OpKind) -> u32 {
        self.by_type()[crate::ip::core_type(kind)]
    }
    /// The latencies per kind, indexed by [`kind_index`](crate::ip::kind_index).
    pub(crate) fn per_kind(&self) -> [u32; 8] {
        OpKind::ALL.map(|k| self.of(k))
    }
}

/// Everything that configures the unit.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Config {
    /// Algorithm constants.
    pub params: Params,
    /// Number format, backend, rounding, Intel conditioning.
    pub arith: ArithConfig,
    /// IP latencies.
    pub latencies: Latencies,
}

/// A configuration that cannot be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConfigError(pub String);

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for ConfigError {}

impl From<ArithError> for ConfigError {
    fn from(e: ArithError) -> Self {
        ConfigError(e.0)
    }
}
