//! The normal-estimation unit of thesis 4.3.3: datapath, controller, and the two models
//! that run it.
//!
//! [`Hardware`] is one configuration of the unit (parameters, arithmetic, IP latencies),
//! resolved once. From it come the cycle-accurate [`Unit`], which a test bench drives one
//! clock at a time, and the [`UntimedModel`], which executes each controller state at once
//! and returns the same bits, the same k, iterations and status, and the same cycle count.
//!
//! ```
//! use normal_rtl::unit::{Config, Hardware, Status};
//! let hw = Hardware::new(&Config::default()).unwrap();
//! // A tilted plane z = 0.1 x on the thesis's 0.2083 m grid, in ROM order.
//! let mut pts = [[0.0f32; 3]; 9];
//! for (i, p) in pts.iter_mut().enumerate() {
//!     let (x, y) = ((i / 3) as f32 * 0.2083, (i % 3) as f32 * 0.2083);
//!     *p = [x, y, 0.1 * x];
//! }
//! let mut unit = hw.unit();
//! unit.load_points(&pts);
//! let out = unit.run(100_000).unwrap();
//! assert_eq!(out.status, Status::Ok);
//! assert_eq!(out.k, 9);
//! assert_eq!(hw.untimed(&pts), out); // same bits, same cycles
//! ```

pub(crate) mod design;
pub(crate) mod engine;
mod generated;
mod generated_lanes;
mod kernel_gen;
mod lanes;
#[cfg(any(test, feature = "regen"))]
mod lanes_gen;
#[cfg(test)]
mod machine_tests;
pub(crate) mod names;
mod periodic;
#[cfg(any(test, feature = "regen"))]
mod reroll;

use std::fmt;
use std::sync::Arc;

use crate::arith::{Arith, ArithError, OpKind};
use crate::blocks::Rom9;
use crate::blocks::comparator_name;
use crate::ip::default_latency;
use engine::{Machine, MachineConfig, Next, Static};

/// The text of `src/unit/generated.rs` as the emitter writes it now (see [`crate::regen`]).
#[cfg(any(test, feature = "regen"))]
pub(crate) fn generated_kernel_text() -> String {
    kernel_gen::generated_text()
}

/// The text of `src/unit/generated_lanes.rs` as the emitter writes it now.
#[cfg(any(test, feature = "regen"))]
pub(crate) fn generated_lanes_text() -> String {
    lanes_gen::generated_text()
}

pub use crate::arith::{ArithConfig, Backend, Conditioning, Format, Rounding};
pub use engine::Phase;
pub use names::{Name, NameError, NameKind};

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

/// What the unit reports besides the normal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Status {
    /// Converged within N_MAX iterations.
    Ok,
    /// Six or fewer points passed the distance test: the unit outputs (0, 0, 0).
    TooFewPoints,
    /// A coordinate or a component of the normal is a NaN or an infinity.
    NonFinite,
    /// N_MAX iterations without meeting the stop rule: the last estimate is output.
    NotConverged,
    /// The shifted covariance matrix is singular (its determinant AUX7_SUB3 is zero, for
    /// instance when sigma equals an eigenvalue): the dividers DIV4_x return infinities or
    /// NaNs and so does the normal.
    Singular,
}

impl Status {
    /// Every status.
    pub const ALL: [Status; 5] = [
        Status::Ok,
        Status::TooFewPoints,
        Status::NonFinite,
        Status::NotConverged,
        Status::Singular,
    ];
    /// The word used in CSV and JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::TooFewPoints => "too_few_points",
            Status::NonFinite => "non_finite",
            Status::NotConverged => "not_converged",
            Status::Singular => "singular",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Clock cycles of one run, in total and per phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Cycles {
    /// From reset to the DONE state.
    pub total: u64,
    /// Indexed like [`Phase::ALL`].
    pub phases: [u64; 8],
}

impl Cycles {
    /// The cycles of one phase.
    pub fn phase(&self, p: Phase) -> u64 {
        self.phases[p as usize]
    }
}

/// The result of one neighbourhood.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Output {
    /// NX, NY, NZ as raw bits of the configured format.
    pub normal_bits: [u32; 3],
    /// K_CNT: points inside the distance threshold.
    pub k: u32,
    /// Iterations of the inverse power method (0 when it did not run).
    pub iterations: u32,
    /// What happened.
    pub status: Status,
    /// Clock cycles.
    pub cycles: Cycles,
    /// The format the bits are in.
    pub format: crate::arith::Format,
}

impl Output {
    /// NX, NY, NZ as `f32` (exact for every supported format).
    pub fn normal(&self) -> [f32; 3] {
        self.normal_bits
            .map(|b| crate::arith::to_f64(self.format, b) as f32)
    }
}

/// Running the cycle model ran past its cycle bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Timeout {
    /// Cycles simulated.
    pub cycles: u64,
}

impl fmt::Display for Timeout {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the unit was not done after {} cycles", self.cycles)
    }
}
impl std::error::Error for Timeout {}

/// Indices of the elements the models read after a run, resolved once.
#[derive(Clone, Copy, Debug)]
struct Ids {
    k_cnt: usize,
    n_cnt: usize,
    nxyz: [usize; 3],
    ev_cmp: usize,
    det: usize,
    p_decide: u16,
    lt_thr: u16,
}

impl Ids {
    fn of(d: &engine::Design) -> Self {
        let reg = |n: &str| d.reg_id(n).unwrap_or_else(|| panic!("register {n}")) as usize;
        Self {
            k_cnt: d.counter_id("K_CNT").expect("K_CNT") as usize,
            n_cnt: d.counter_id("N_CNT").expect("N_CNT") as usize,
            nxyz: [reg("NX"), reg("NY"), reg("NZ")],
            ev_cmp: d.core_id("EV_CMP_THR").expect("EV_CMP_THR") as usize,
            det: reg("AUX7_SUB3"),
            p_decide: d.state_id("P_DECIDE").expect("P_DECIDE"),
            lt_thr: d.status_id("NORM_VEC_CHECK_LT_THR").expect("status"),
        }
    }
}

/// One configuration of the unit, resolved: make [`Unit`]s and [`UntimedModel`]s from it.
#[derive(Clone, Debug)]
pub struct Hardware {
    st: Arc<Static>,
    /// The untimed model compiled from the same tables.
    prog: Arc<engine::Program>,
    /// The same, sixteen neighbourhoods at a time, where the generated kernel applies.
    lanes: Option<lanes::LaneKernel>,
    config: Config,
    arith: Arith,
    ids: Ids,
    /// The scale exponent of relative ROM coordinates (`None`: absolute).
    rel_scale: Option<i32>,
}

/// The ROM contents for nine points: rounded to `arith`'s format, made relative by
/// REL_COORD first when `rel_scale` is set.
fn rom_words_of(arith: &Arith, rel_scale: Option<i32>, points: &[[f32; 3]; 9]) -> [[u32; 9]; 3] {
    let format = arith.config().format;
    match rel_scale {
        Some(s) => crate::blocks::REL_COORD::words(points, s, format),
        None => {
            std::array::from_fn(|a| std::array::from_fn(|i| arith.from_f64(points[i][a] as f64)))
        }
    }
}

impl Hardware {
    /// Resolves a configuration. Fails on an impossible arithmetic configuration, on a
    /// latency of 0, on an unknown instance in the overrides, on N_MAX outside 1..=256, or
    /// on a d_THR that is not a positive number.
    pub fn new(config: &Config) -> Result<Self, ConfigError> {
        let arith = Arith::new(config.arith)?;
        let p = &config.params;
        if !(1..=256).contains(&p.n_max) {
            return Err(ConfigError(format!(
                "N_MAX must be 1..=256 (N_CNT is a Counter8), not {}",
                p.n_max
            )));
        }
        // Only d_THR^2 reaches the hardware, so a negative d_THR would silently act as its
        // magnitude; zero and NaN keep no point at all.
        if p.d_thr.is_nan() || p.d_thr <= 0.0 {
            return Err(ConfigError(format!(
                "d_THR must be a positive distance in metres, not {}",
                p.d_thr
            )));
        }
        let rel_scale = match p.rom_coordinates {
            RomCoordinates::Absolute => None,
            RomCoordinates::Relative => {
                let s = p.rom_scale();
                if !(-100..=100).contains(&s) {
                    return Err(ConfigError(format!(
                        "the ROM scale exponent must be -100..=100, not {s} (d_THR {})",
                        p.d_thr
                    )));
                }
                Some(s)
            }
        };
        let lat = &config.latencies;
        for op in crate::ip::CORE_KINDS {
            if lat.of(op) == 0 || lat.of(op) > 1000 {
                return Err(ConfigError(format!(
                    "latency of {op:?} must be 1..=1000, not {}",
                    lat.of(op)
                )));
            }
        }
        let design = design::unit_design();
        for (name, l) in &lat.overrides {
            if design.core_id(name).is_none() {
                let upper = name.to_ascii_uppercase();
                let mut near: Vec<(usize, &str)> = design
                    .cores
                    .iter()
                    .map(|c| {
                        (
                            strsim::levenshtein(&c.name.to_ascii_uppercase(), &upper),
                            c.name,
                        )
                    })
                    .filter(|(d, _)| *d <= 3)
                    .collect();
                near.sort();
                let hint = match &near[..near.len().min(3)] {
                    [] => String::new(),
                    n => format!(
                        " (nearest: {})",
                        n.iter().map(|(_, s)| *s).collect::<Vec<_>>().join(", ")
                    ),
                };
                return Err(ConfigError(format!(
                    "no IP core instance named {name}{hint}"
                )));
            }
            if *l == 0 || *l > 1000 {
                return Err(ConfigError(format!(
                    "latency of {name} must be 1..=1000, not {l}"
                )));
            }
        }
        let latency_of = |name: &str, kind: OpKind| {
            lat.overrides
                .iter()
                .rev()
                .find(|(n, _)| n == name)
                .map(|(_, l)| *l)
                .unwrap_or_else(|| lat.of(kind))
        };
        let f = |v: f64| arith.from_f64(v);
        // Relative coordinates scaled by 2^s scale squared distances and the covariance by
        // 4^s, its inverse (and so VEC_CHECK) by 4^-s; powers of two, so exact in f64.
        let area = 4f64.powi(rel_scale.unwrap_or(0));
        let sigma_scale = if p.sigma_mode == SigmaMode::Fixed {
            area
        } else {
            1.0
        };
        let delta_scale = if p.stop_rule == StopRule::Absolute {
            1.0 / area
        } else {
            1.0
        };
        let mut constants = vec![0u32; design.constants.len()];
        constants[design::konst::INV9 as usize] = f(p.inv9);
        constants[design::konst::DTHR2 as usize] = f(p.d_thr * p.d_thr * area);
        constants[design::konst::DELTA as usize] = f(p.delta * delta_scale);
        constants[design::konst::SIGMA as usize] = f(p.sigma * sigma_scale);
        constants[design::konst::EV0_X as usize] = f(p.ev0[0]);
        constants[design::konst::EV0_Y as usize] = f(p.ev0[1]);
        constants[design::konst::EV0_Z as usize] = f(p.ev0[2]);
        constants[design::konst::ZERO as usize] = 0;
        constants[design::konst::TWO as usize] = f(2.0);
        let norm_cfg = crate::norm::norm_config(lat);
        let cfg = MachineConfig {
            constants,
            cfg_bits: vec![
                p.stop_rule == StopRule::Absolute,
                p.sigma_mode == SigmaMode::Trace,
                p.start_vector == StartVector::Data,
            ],
            latencies: design
                .cores
                .iter()
                .map(|c| latency_of(c.name, c.kind))
                .collect(),
            per_kind: lat.per_kind(),
            n_last: p.n_max - 1,
            children: vec![norm_cfg.clone(), norm_cfg],
        };
        let ids = Ids::of(&design);
        let st = Static::new(design, cfg, arith);
        // The untimed model records NORM_VEC_CHECK_LT_THR as P_DECIDE reads it.
        let prog = Arc::new(engine::Program::new(&st, &[(ids.p_decide, ids.lt_thr)]));
        // The lanes, where the emitter finds the program's shape (binary32, native, Intel
        // conditioning); relative coordinates reach them as points already made relative.
        let nan = crate::arith::Binary32Intel::of(&arith).map_or(0, |k| k.nan());
        let lanes = lanes::lane_kernel(&prog, nan);
        Ok(Self {
            st,
            prog,
            lanes,
            config: config.clone(),
            arith,
            ids,
            rel_scale,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The arithmetic.
    pub fn arith(&self) -> &Arith {
        &self.arith
    }

    /// The resolved design and configuration.
    pub(crate) fn statics(&self) -> &Arc<Static> {
        &self.st
    }

    /// The f64 reference (nalgebra's eigendecomposition) of the same neighbourhood with
    /// this configuration's distance threshold: the golden check of a run, with no
    /// conversion code.
    ///
    /// ```
    /// use normal_rtl::reference::angle_deg;
    /// use normal_rtl::unit::{Config, Hardware};
    /// let hw = Hardware::new(&Config::default()).unwrap();
    /// let pts = normal_rtl::thesis::regions()[2].points;
    /// let out = hw.untimed(&pts);
    /// let r = hw.reference(&pts).unwrap();
    /// assert_eq!(r.k as u32, out.k);
    /// assert!(angle_deg(out.normal().map(f64::from), r.normal) < 0.01);
    /// ```
    pub fn reference(&self, points: &[[f32; 3]; 9]) -> Option<crate::reference::Reference> {
        crate::reference::reference_of(points, self.config.params.d_thr)
    }

    /// A cycle-accurate unit just after reset, its ROMs holding zeros.
    pub fn unit(&self) -> Unit {
        Unit {
            m: Machine::new(self.st.clone()),
            cycles: Cycles::default(),
            format: self.arith.config().format,
            ids: self.ids,
            rel_scale: self.rel_scale,
        }
    }

    /// An untimed model of this configuration.
    pub fn untimed_model(&self) -> UntimedModel {
        UntimedModel {
            s: self.prog.new_state(),
            prog: self.prog.clone(),
            lanes: self.lanes.clone(),
            prepared: Vec::new(),
            arith: self.arith,
            format: self.arith.config().format,
            ids: self.ids,
            rel_scale: self.rel_scale,
        }
    }

    /// One neighbourhood through the untimed model.
    pub fn untimed(&self, points: &[[f32; 3]; 9]) -> Output {
        self.untimed_model().run(points)
    }

    /// ROM words for nine points in this configuration's format (relative to the centre
    /// point and scaled, under relative ROM coordinates).
    pub fn rom_words(&self, points: &[[f32; 3]; 9]) -> [[u32; 9]; 3] {
        rom_words_of(&self.arith, self.rel_scale, points)
    }

    /// The slots the status is read from in the compiled program (for the lane emitter).
    #[cfg(any(test, feature = "regen"))]
    pub(crate) fn readout_slots(&self) -> [engine::Slot; lanes::READOUT] {
        readout_slots(&self.prog, &self.ids)
    }

    /// The slots of the counters the wait states count on (for the lane emitter).
    #[cfg(any(test, feature = "regen"))]
    pub(crate) fn wait_slots(&self) -> Vec<engine::Slot> {
        wait_slots(&self.st, &self.prog)
    }

    /// The latency formula of this configuration, from the state table.
    pub fn latency(&self) -> LatencyFormula {
        LatencyFormula::of(self)
    }
}

/// The words a run's status is decided on, read from either model.
struct Readout {
    k: u32,
    n: u32,
    det: u32,
    normal_bits: [u32; 3],
    roms: [[u32; 9]; 3],
}

impl Readout {
    fn of(m: &Machine, ids: &Ids) -> Self {
        Self {
            k: m.counters[ids.k_cnt].q(),
            n: m.counters[ids.n_cnt].q(),
            det: m.regs[ids.det].q(),
            normal_bits: normal_bits_of(m, ids),
            roms: m.roms.map(|r| r.words()),
        }
    }
}

fn status_of(r: &Readout, format: crate::arith::Format, converged: bool) -> (Status, u32, u32) {
    let input_bad = r.roms.iter().flatten().any(|&w| non_finite(format, w));
    readout_status(format, input_bad, r.k, r.n, r.det, r.normal_bits, converged)
}

/// Status, k and iterations from the words a run's status is read from (K_CNT, N_CNT,
/// the determinant register, NX..NZ and the last stop decision).
fn readout_status(
    format: crate::arith::Format,
    input_bad: bool,
    k: u32,
    n: u32,
    det: u32,
    normal_bits: [u32; 3],
    converged: bool,
) -> (Status, u32, u32) {
    let ran_iteration = crate::blocks::CMP_GT_6::gt(k);
    let iterations = if ran_iteration { n + 1 } else { 0 };
    let status = decide_status(format, input_bad, k, det, normal_bits, converged);
    (status, k, iterations)
}

/// The slots of the counters the wait states of `st` (and of its children) count on, in
/// the program compiled from it.
#[cfg(any(test, feature = "regen"))]
fn wait_slots(st: &Static, prog: &engine::Program) -> Vec<engine::Slot> {
    let mut out: Vec<engine::Slot> = st
        .design
        .states
        .iter()
        .filter_map(|s| match s.next {
            Next::Wait { counter, .. } => Some(prog.counter_slot(counter)),
            _ => None,
        })
        .collect();
    for (cs, cp) in st.children().iter().zip(&prog.children) {
        out.extend(wait_slots(cs, cp));
    }
    out
}

/// The slots [`readout_status`] reads in a compiled program, in the lanes' order.
#[cfg(any(test, feature = "regen"))]
fn readout_slots(prog: &engine::Program, ids: &Ids) -> [engine::Slot; lanes::READOUT] {
    [
        prog.counter_slot(ids.k_cnt as u16),
        prog.counter_slot(ids.n_cnt as u16),
        prog.reg_slot(ids.det as u16),
        prog.reg_slot(ids.nxyz[0] as u16),
        prog.reg_slot(ids.nxyz[1] as u16),
        prog.reg_slot(ids.nxyz[2] as u16),
        prog.probe_slot(0),
    ]
}

/// Whether `bits` is a NaN or an infinity of `format`.
#[inline]
fn non_finite(format: crate::arith::Format, bits: u32) -> bool {
    let inf = crate::arith::from_f64(format, f64::INFINITY);
    bits & inf == inf
}

/// A run's status from the words it is decided on: whether a ROM word is non-finite,
/// K_CNT, the determinant register, NX..NZ and the last stop decision.
#[inline]
fn decide_status(
    format: crate::arith::Format,
    input_bad: bool,
    k: u32,
    det: u32,
    normal_bits: [u32; 3],
    converged: bool,
) -> Status {
    if input_bad {
        Status::NonFinite
    } else if !crate::blocks::CMP_GT_6::gt(k) {
        Status::TooFewPoints
    } else if det & !crate::arith::sign_bit(format) == 0 {
        Status::Singular
    } else if normal_bits.iter().any(|&b| non_finite(format, b)) {
        Status::NonFinite
    } else if converged {
        Status::Ok
    } else {
        Status::NotConverged
    }
}

fn normal_bits_of(m: &Machine, ids: &Ids) -> [u32; 3] {
    ids.nxyz.map(|r| m.regs[r].q())
}

/// The cycle-accurate unit.
///
/// ```
/// use normal_rtl::unit::{Config, Unit};
/// let mut unit = Unit::new(&Config::default()).unwrap();
/// let pts = [[0.0, 0.0, 0.5], [0.0, 0.2, 0.5], [0.0, 0.4, 0.5],
///            [0.2, 0.0, 0.5], [0.2, 0.2, 0.5], [0.2, 0.4, 0.5],
///            [0.4, 0.0, 0.5], [0.4, 0.2, 0.5], [0.4, 0.4, 0.5]];
/// unit.load_points(&pts);
/// unit.reset();
/// for _ in 0..104 { unit.tick(); }
/// // The centroid is registered on the 104th clock edge (thesis 5.3).
/// assert_eq!(f32::from_bits(unit.reg("ZC").unwrap()), 0.5);
/// assert!(!unit.signal("I_EQS_9").unwrap());
/// let out = unit.run(100_000).unwrap();
/// assert!(unit.is_done());
/// assert!(out.normal()[2].abs() > 0.99);
/// ```
#[derive(Clone, Debug)]
pub struct Unit {
    m: Machine,
    cycles: Cycles,
    format: crate::arith::Format,
    ids: Ids,
    rel_scale: Option<i32>,
}

impl Unit {
    /// A unit of a configuration (see [`Hardware::unit`] to make many).
    pub fn new(config: &Config) -> Result<Self, ConfigError> {
        Ok(Hardware::new(config)?.unit())
    }

    /// Loads ROMx, ROMy and ROMz with raw words (the neighbourhood in ROM order).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Status, Unit};
    /// let mut u = Unit::new(&Config::default()).unwrap();
    /// // A horizontal 0.2 m grid at z = 0.5 as binary32 words.
    /// let w = |v: f32| v.to_bits();
    /// let x = [0.0, 0.0, 0.0, 0.2, 0.2, 0.2, 0.4, 0.4, 0.4].map(w);
    /// let y = [0.0, 0.2, 0.4, 0.0, 0.2, 0.4, 0.0, 0.2, 0.4].map(w);
    /// u.load_roms(x, y, [w(0.5); 9]);
    /// let out = u.run(100_000).unwrap();
    /// assert_eq!((out.status, out.k, out.iterations), (Status::Ok, 9, 3));
    /// assert_eq!(out.cycles.total, 827 + 3 * 206); // L(N) = L0 + N L_iter
    /// use normal_rtl::unit::Phase;
    /// assert_eq!(out.cycles.phase(Phase::Centroid), 104); // thesis 5.3
    /// assert_eq!(out.cycles.phase(Phase::Norm), 2 * 3 * 43); // two norms per iteration
    /// assert_eq!(u.normal_bits(), out.normal_bits);
    /// assert!(f32::from_bits(out.normal_bits[2]) > 0.999);
    /// ```
    pub fn load_roms(&mut self, x: [u32; 9], y: [u32; 9], z: [u32; 9]) {
        self.m.roms = [Rom9::new(x), Rom9::new(y), Rom9::new(z)];
    }

    /// Loads the ROMs with nine points, rounded to the configured format (through
    /// REL_COORD under relative ROM coordinates).
    pub fn load_points(&mut self, points: &[[f32; 3]; 9]) {
        let w = rom_words_of(self.m.arith(), self.rel_scale, points);
        self.load_roms(w[0], w[1], w[2]);
    }

    /// RESET: the controller returns to S0 and the IP pipelines empty (asynchronously);
    /// the cycle counts restart.
    pub fn reset(&mut self) {
        self.m.areset();
        self.cycles = Cycles::default();
    }

    /// One clock cycle.
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Unit};
    /// let mut u = Unit::new(&Config::default()).unwrap();
    /// u.reset();
    /// assert_eq!(u.state_name(), "S0");
    /// u.tick();
    /// assert_eq!(u.state_name(), "C_FETCH");
    /// assert!(u.signal("LOAD_XI").unwrap());
    /// u.tick();
    /// assert_eq!((u.state_name(), u.counter("OP1_CNT")), ("C_ADD", Ok(0)));
    /// u.tick();
    /// assert_eq!(u.counter("OP1_CNT"), Ok(1)); // INC_OP1 while the adders work
    /// assert_eq!(u.cycles().total, 3);
    /// ```
    #[inline]
    pub fn tick(&mut self) {
        if !self.m.is_done() {
            self.cycles.total += 1;
            self.cycles.phases[self.m.phase() as usize] += 1;
        }
        self.m.tick();
    }

    /// Resets, then ticks until DONE or `max_cycles`.
    pub fn run(&mut self, max_cycles: u64) -> Result<Output, Timeout> {
        self.reset();
        self.run_to_done(max_cycles)
    }

    /// Ticks from the current state until DONE, at most `max_cycles` more cycles.
    pub fn run_to_done(&mut self, max_cycles: u64) -> Result<Output, Timeout> {
        // Edges that repeat one another (a wait state's, a child's whole run) run at
        // once, with the same result as ticking them (see `Machine::advance`).
        let n = self.m.run_phased(max_cycles, &mut self.cycles.phases);
        self.cycles.total += n;
        if !self.m.is_done() {
            return Err(Timeout {
                cycles: self.cycles.total,
            });
        }
        Ok(self.output())
    }

    /// Whether the controller is in DONE.
    pub fn is_done(&self) -> bool {
        self.m.is_done()
    }

    /// Cycles since reset (stops counting at DONE).
    pub fn cycles(&self) -> Cycles {
        self.cycles
    }

    /// The controller state's name.
    pub fn state_name(&self) -> &'static str {
        self.m.design().states[self.m.state as usize].name
    }

    /// NX, NY, NZ as floats.
    pub fn normal(&self) -> [f32; 3] {
        self.output().normal()
    }

    /// NX, NY, NZ as raw bits.
    pub fn normal_bits(&self) -> [u32; 3] {
        normal_bits_of(&self.m, &self.ids)
    }

    /// The result as it stands (final once [`Unit::is_done`]).
    pub fn output(&self) -> Output {
        // EV_CMP_THR's q holds the last comparison after the loop (its enable stays low).
        let converged = self.m.cores[self.ids.ev_cmp].q() & 1 == 1;
        let (status, k, iterations) =
            status_of(&Readout::of(&self.m, &self.ids), self.format, converged);
        Output {
            normal_bits: self.normal_bits(),
            k,
            iterations,
            status,
            cycles: self.cycles,
            format: self.format,
        }
    }

    /// The machine underneath (registers, cores, counters, children), for observers.
    pub(crate) fn machine(&self) -> &Machine {
        &self.m
    }

    fn scoped(&self, name: &str) -> Option<(&Machine, String)> {
        if let Some((scope, rest)) = name.split_once('.') {
            let d = self.m.design();
            let i = d.children.iter().position(|c| c.name == scope)?;
            return Some((&self.m.children[i], rest.to_string()));
        }
        None
    }

    /// Looks `name` up with `f`: a scoped name (`CHILD.NAME`) in that child, an unscoped one
    /// at the top level, then in the first child that has it.
    fn find<T>(&self, name: &str, f: impl Fn(&Machine, &str) -> Option<T>) -> Option<T> {
        lookup(&self.m, name, &f).or_else(|| self.scoped(name).and_then(|(m, n)| f(m, &n)))
    }

    /// A register's word by thesis name (`"XC"`, or `"NORM_COMPUTATION_EV0.NORM"` inside a
    /// NORM_COMPUTATION; an unscoped name not found at the top is looked up in the first).
    pub fn reg(&self, name: &str) -> Result<u32, NameError> {
        self.reg_word(name)
            .ok_or_else(|| self.name_error(name, NameKind::Register))
    }

    fn reg_word(&self, name: &str) -> Option<u32> {
        self.find(name, |m, n| {
            m.design().reg_id(n).map(|i| m.regs[i as usize].q())
        })
    }

    /// A counter's value by name (`"I_CNT"`, `"OP1_CNT"`, ...).
    pub fn counter(&self, name: &str) -> Result<u32, NameError> {
        self.counter_value(name)
            .ok_or_else(|| self.name_error(name, NameKind::Counter))
    }

    fn counter_value(&self, name: &str) -> Option<u32> {
        self.find(name, |m, n| {
            m.design().counter_id(n).map(|i| m.counters[i as usize].q())
        })
    }

    /// An IP core's `q` by instance name (`"ADDx"`, `"EV_CMP_THR"`, ...).
    pub fn core_q(&self, name: &str) -> Result<u32, NameError> {
        self.core_word(name)
            .ok_or_else(|| self.name_error(name, NameKind::Core))
    }

    fn core_word(&self, name: &str) -> Option<u32> {
        self.find(name, |m, n| {
            m.design().core_id(n).map(|i| m.cores[i as usize].q())
        })
    }

    /// A control or status signal's value now, by thesis name (`"LOAD_XC"`, `"I_EQS_9"`,
    /// `"NORM_COMPUTATION_EV0.EN_MULT1"`, ...).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, NameError, Unit};
    /// let u = Unit::new(&Config::default()).unwrap();
    /// assert_eq!(u.signal("LOAD_XC"), Ok(false));
    /// // A misspelt name comes back with the nearest names...
    /// let e = u.signal("LAOD_XC").unwrap_err();
    /// assert_eq!(e.to_string(), "no control signal named LAOD_XC; did you mean LOAD_XC?");
    /// // ...a name of another kind says what it is.
    /// assert!(matches!(u.signal("XC"), Err(NameError::OtherKind { .. })));
    /// ```
    pub fn signal(&self, name: &str) -> Result<bool, NameError> {
        self.signal_value(name)
            .ok_or_else(|| self.name_error(name, NameKind::Control))
    }

    fn signal_value(&self, name: &str) -> Option<bool> {
        let top = &self.m;
        self.find(name, |m, n| {
            let d = m.design();
            d.status_id(n)
                .map(|i| {
                    // A child's START is its input port, the parent's control signal as
                    // the parent's state drives it now; the child holds the value it
                    // sampled on the last edge.
                    let child = top.children.iter().position(|c| std::ptr::eq(c, m));
                    match child {
                        Some(k) if d.statuses[i as usize].expr == engine::StatusExpr::Start => {
                            top.control(top.design().children[k].start)
                        }
                        _ => m.status(i),
                    }
                })
                .or_else(|| d.signal_id(n).map(|s| m.control(s)))
        })
    }

    /// Every name the lookups answer to, with its kind and width: the registers, counters,
    /// IP cores, control and status signals of the unit and of its NORM_COMPUTATION
    /// instances (scoped: `NORM_COMPUTATION_EV0.NORM`), and the other named components
    /// ([`Unit::component`]).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, NameKind, Unit};
    /// let u = Unit::new(&Config::default()).unwrap();
    /// let names = u.names();
    /// let xc = names.iter().find(|n| n.name == "XC").unwrap();
    /// assert_eq!((xc.kind, xc.width), (NameKind::Register, 32));
    /// assert!(names.iter().any(|n| n.name == "NORM_COMPUTATION_EV0.NORM"));
    /// ```
    pub fn names(&self) -> Vec<Name> {
        let mut v = Vec::new();
        let d = self.m.design();
        names::design_names(d, "", &mut v);
        for c in &d.children {
            names::design_names(&c.design, &format!("{}.", c.name), &mut v);
        }
        let comp = |name: &str, width| Name {
            name: name.to_string(),
            kind: NameKind::Component,
            width,
        };
        for n in ["ROMx", "ROMy", "ROMz", "CHANGE_K"] {
            v.push(comp(n, 32));
        }
        for mux in &d.muxes {
            v.push(comp(mux.name, 32));
            v.extend(mux.inner.map(|n| comp(n, 32)));
        }
        for (name, _) in comparators(d) {
            v.push(comp(&name, 1));
        }
        for (alias, target) in BLOCK_ALIASES {
            let width = d.reg_id(target).map_or(32, |i| d.regs[i as usize].bits);
            v.push(comp(alias, width));
        }
        v
    }

    fn name_error(&self, name: &str, asked: NameKind) -> NameError {
        names::error(&self.names(), name, asked)
    }
}

/// Thesis component names that are not a register, core or counter of the engine, beside
/// the comparators (named by [`comparator_name`] after the status they drive), the ROMs,
/// the EV0 multiplexers and CHANGE_K: names the OCR prints differently from the prose.
const BLOCK_ALIASES: [(&str, &str); 4] = [
    // Table 11 prints THETAxDELTA for the register its signals call FINAL_THR.
    ("THETAxDELTA", "FINAL_THR"),
    // Table 11 prints MULTtheta_1, MULTtheta_2, MULTtheta3 and MULTpartcheck three times.
    ("MULTtheta_1", "MULTtheta1"),
    ("MULTtheta_2", "MULTtheta2"),
    ("MULTpartcheck", "MULTpartcheck1"),
];

/// Each comparator block of design `d` (a status that [`StatusExpr::block`] computes with
/// a comparator) under its thesis name, with the status it drives.
///
/// [`StatusExpr::block`]: engine::StatusExpr::block
fn comparators(d: &engine::Design) -> impl Iterator<Item = (String, &'static str)> + '_ {
    d.statuses
        .iter()
        .filter(|s| s.expr.block().is_some())
        .map(|s| (comparator_name(s.name), s.name))
}

impl Unit {
    /// The output of any named block of the datapath: a register's `Q`, a core's `q`, a
    /// counter, a comparator's output (as 0 or 1), a ROM's word at the current address,
    /// MUX_EV0_x's output, or CHANGE_K's output.
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Unit};
    /// let mut u = Unit::new(&Config::default()).unwrap();
    /// u.load_points(&[[1.0, 2.0, 3.0]; 9]);
    /// assert_eq!(u.component("ROMy"), Ok(2.0f32.to_bits()));
    /// assert_eq!(u.component("I_CMP_9"), Ok(0));
    /// assert_eq!(u.component("MUX_EV0_1"), Ok(1.0f32.to_bits())); // SEL_EV0 low
    /// // A thesis name the model does not instantiate says why.
    /// assert!(u.component("MULT7_6").unwrap_err().to_string().contains("factoring"));
    /// ```
    pub fn component(&self, name: &str) -> Result<u32, NameError> {
        self.component_value(name)
            .ok_or_else(|| self.name_error(name, NameKind::Component))
    }

    fn component_value(&self, name: &str) -> Option<u32> {
        let name = BLOCK_ALIASES
            .iter()
            .find(|(a, _)| *a == name)
            .map(|(_, b)| *b)
            .or_else(|| {
                comparators(self.m.design())
                    .find(|(c, _)| c == name)
                    .map(|(_, s)| s)
            })
            .unwrap_or(name);
        // The Option lookups: a name that is no register is no error here.
        if let Some(v) = self
            .reg_word(name)
            .or_else(|| self.core_word(name))
            .or_else(|| self.counter_value(name))
        {
            return Some(v);
        }
        if self.m.design().status_id(name).is_some() {
            return self.signal_value(name).map(u32::from);
        }
        let m = &self.m;
        let d = m.design();
        let i_cnt = m.counters[d.counter_id("I_CNT")? as usize].q();
        let k_cnt = m.counters[d.counter_id("K_CNT")? as usize].q();
        match name {
            "ROMx" => Some(m.roms[0].q(i_cnt)),
            "ROMy" => Some(m.roms[1].q(i_cnt)),
            "ROMz" => Some(m.roms[2].q(i_cnt)),
            "CHANGE_K" => Some(crate::blocks::CHANGE_K::q(self.format, k_cnt)),
            _ => {
                let mux = d
                    .muxes
                    .iter()
                    .find(|x| x.name == name || x.inner == Some(name))?;
                let on = |s| m.control(s);
                // The inner multiplexer is the tree with its first select held low.
                let pick = if mux.inner == Some(name) {
                    mux.pick(|s| s != mux.sel[0] && on(s))
                } else {
                    mux.pick(on)
                };
                Some(match pick {
                    engine::MuxIn::Reg(r) => m.regs[r as usize].q(),
                    engine::MuxIn::Const(c) => m.statics().cfg.constants[c as usize],
                })
            }
        }
    }
}

/// Looks a name up at the top level, then in the first child that has it.
fn lookup<T>(m: &Machine, name: &str, f: &dyn Fn(&Machine, &str) -> Option<T>) -> Option<T> {
    f(m, name).or_else(|| m.children.iter().find_map(|c| f(c, name)))
}

/// The untimed model: the same state table and arithmetic, one state at a time.
///
/// ```
/// use normal_rtl::unit::{Config, Hardware};
/// let hw = Hardware::new(&Config::default()).unwrap();
/// let mut model = hw.untimed_model();
/// let pts = [[0.0f32, 0.0, 0.0]; 9];
/// let out = model.run(&pts);
/// assert_eq!(out.k, 9); // all nine points coincide with the centroid
/// ```
#[derive(Clone, Debug)]
pub struct UntimedModel {
    prog: Arc<engine::Program>,
    s: engine::UntimedState,
    lanes: Option<lanes::LaneKernel>,
    prepared: Vec<lanes::Records>,
    arith: Arith,
    format: crate::arith::Format,
    ids: Ids,
    rel_scale: Option<i32>,
}

impl UntimedModel {
    /// One neighbourhood (nine points in ROM order).
    pub fn run(&mut self, points: &[[f32; 3]; 9]) -> Output {
        self.run_roms(self.roms_of(points))
    }

    /// The ROM words of nine points.
    fn roms_of(&self, points: &[[f32; 3]; 9]) -> [[u32; 9]; 3] {
        rom_words_of(&self.arith, self.rel_scale, points)
    }

    /// The IP-core operations (arithmetic, absolute values, comparisons) the unit performs
    /// on one neighbourhood, by kind (indexed like [`OpKind::ALL`]): what any software
    /// model must compute per normal, whatever its arithmetic costs.
    ///
    /// [`OpKind::ALL`]: crate::arith::OpKind::ALL
    pub fn operations(&mut self, points: &[[f32; 3]; 9]) -> [u64; 8] {
        let w = self.roms_of(points);
        self.prog.set_roms(&mut self.s, &w);
        self.prog.run_counting(&mut self.s).1
    }

    /// Many neighbourhoods, `out[i]` for `hoods[i]`: the same outputs as [`Self::run`] on
    /// each, faster (several neighbourhoods in flight at once) where the configuration
    /// is the thesis's arithmetic (binary32, native, Intel conditioning).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Hardware};
    /// let hw = Hardware::new(&Config::default()).unwrap();
    /// let mut model = hw.untimed_model();
    /// let plane: [[f32; 3]; 9] = std::array::from_fn(|i| {
    ///     [0.1 * (i % 3) as f32, 0.1 * (i / 3) as f32, 0.5]
    /// });
    /// let hoods = vec![plane; 20];
    /// let outs = model.run_batch(&hoods);
    /// assert!(outs.iter().all(|o| *o == model.run(&plane)));
    /// ```
    pub fn run_batch(&mut self, hoods: &[[[f32; 3]; 9]]) -> Vec<Output> {
        let mut out = vec![self.zero_output(); hoods.len()];
        self.run_batch_into(hoods, &mut out);
        out
    }

    /// [`Self::run_batch`] into `out` (as long as `hoods`).
    ///
    /// # Panics
    /// When `out` is not as long as `hoods`.
    pub fn run_batch_into(&mut self, hoods: &[[[f32; 3]; 9]], out: &mut [Output]) {
        assert_eq!(hoods.len(), out.len(), "one output per neighbourhood");
        match &self.lanes {
            Some(k) => match self.rel_scale {
                None => k.run(hoods, out, &mut self.prepared),
                Some(s) => {
                    let rel: Vec<[[f32; 3]; 9]> = hoods
                        .iter()
                        .map(|h| crate::blocks::REL_COORD::points(h, s))
                        .collect();
                    k.run(&rel, out, &mut self.prepared)
                }
            },
            None => {
                for (h, o) in hoods.iter().zip(out) {
                    *o = self.run(h);
                }
            }
        }
    }

    /// Neighbourhoods [`Self::run_batch`] has in flight at once: 8 with the thesis's
    /// arithmetic, 1 otherwise.
    pub fn lanes(&self) -> usize {
        if self.lanes.is_some() {
            lanes::LANES
        } else {
            1
        }
    }

    fn zero_output(&self) -> Output {
        Output {
            normal_bits: [0; 3],
            k: 0,
            iterations: 0,
            status: Status::TooFewPoints,
            cycles: Cycles::default(),
            format: self.format,
        }
    }

    /// One neighbourhood given as ROM words (ROMx, ROMy, ROMz).
    pub fn run_roms(&mut self, roms: [[u32; 9]; 3]) -> Output {
        let (prog, ids) = (&self.prog, &self.ids);
        prog.set_roms(&mut self.s, &roms);
        let phases = prog.run(&mut self.s);
        let cycles = Cycles {
            total: phases.iter().sum(),
            phases,
        };
        let reg = |r: usize| prog.reg(&self.s, r as u16);
        let readout = Readout {
            k: prog.counter(&self.s, ids.k_cnt as u16),
            n: prog.counter(&self.s, ids.n_cnt as u16),
            det: reg(ids.det),
            normal_bits: ids.nxyz.map(reg),
            roms,
        };
        let (status, k, iterations) = status_of(&readout, self.format, prog.probe(&self.s, 0));
        Output {
            normal_bits: readout.normal_bits,
            k,
            iterations,
            status,
            cycles,
            format: self.format,
        }
    }
}

/// A run of the cycle model on one neighbourhood, a state per counted cycle.
struct StateTrace {
    states: Vec<u16>,
    out: Output,
}

impl StateTrace {
    fn of(hw: &Hardware, points: &[[f32; 3]; 9]) -> Self {
        let mut u = hw.unit();
        u.load_points(points);
        u.reset();
        let mut states = Vec::new();
        // N_MAX bounds the iteration: a run longer than this is no run of the table.
        while !u.is_done() && states.len() < 1 << 22 {
            states.push(u.m.state);
            u.tick();
        }
        let out = u.output();
        Self { states, out }
    }

    /// The cycles at which the controller enters `s`.
    fn entries(&self, s: u16) -> Vec<usize> {
        (0..self.states.len())
            .filter(|&i| self.states[i] == s && (i == 0 || self.states[i - 1] != s))
            .collect()
    }

    /// The first state of `phase` the run visits.
    fn first_of(&self, hw: &Hardware, phase: Phase) -> Option<u16> {
        let d = &hw.st.design;
        self.states
            .iter()
            .copied()
            .find(|&s| d.states[s as usize].phase == phase)
    }
}

/// The probe neighbourhoods [`LatencyFormula::measured`] runs, in units of the distance
/// threshold `d`: nine points on a circle of radius 4 d (all beyond it: k = 0), and the
/// corners and centre of a box within it (k = 9). Around the origin, so that a word of any
/// format holds them. Which normal the box has does not matter: the probes' stop rule
/// never stops the iteration before N_MAX.
fn latency_probes(d: f64) -> ([[f32; 3]; 9], [[f32; 3]; 9]) {
    let circle = std::array::from_fn(|j| {
        let a = j as f64 * std::f64::consts::TAU / 9.0;
        [(4.0 * d * a.cos()) as f32, (4.0 * d * a.sin()) as f32, 0.0]
    });
    let cube = std::array::from_fn(|j| {
        let side = |bit: usize, s: f64| {
            let v = if j == 8 {
                0.0
            } else if j >> bit & 1 == 1 {
                s
            } else {
                -s
            };
            (v * d) as f32
        };
        [side(0, 0.35), side(1, 0.30), side(2, 0.05)]
    });
    (circle, cube)
}

/// The unit's latency in clock cycles as a function of k (points inside the threshold) and
/// N (iterations), read off the cycle model's runs (see `LatencyFormula::of`):
/// `L(k, N) = fixed + 9 * point + k * inside + N * iteration` when k > 6, and
/// `fixed_few + 9 * point + k * inside` otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LatencyFormula {
    /// From reset to XC, YC, ZC registered (thesis 5.3: 104).
    pub centroid: u64,
    /// Distance test of one point, discarded or not.
    pub point: u64,
    /// Extra covariance accumulation of a point inside the threshold.
    pub inside: u64,
    /// Loop exit, k test, covariance division, shift, inverse and output, when k > 6.
    pub setup_and_output: u64,
    /// Loop exit, k test and the zero output, when k <= 6.
    pub too_few_tail: u64,
    /// One iteration of the inverse power method.
    pub iteration: u64,
    /// The trace-following shift option's extra cycles (0 when off), part of
    /// `setup_and_output`.
    pub sigma_trace: u64,
    /// The data start vector option's extra cycles (0 when off), part of
    /// `setup_and_output`.
    pub start_vector: u64,
    /// Cycles the controller waits for a NORM_COMPUTATION (its 42 cycles to DONE with the
    /// thesis's latencies, plus the cycle in which DONE is seen).
    pub norm_wait: u64,
}

impl LatencyFormula {
    /// The formula read off the cycle model's runs on [`latency_probes`], segmented by the
    /// states it visits: the point loop's head is the first state of the distance phase
    /// (entered once per point and once more to leave), the iteration's the first state
    /// of the norm phase (entered once per trip). An option's extra cycles are the
    /// difference to the same configuration without it.
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Hardware};
    /// let l = Hardware::new(&Config::default()).unwrap().latency();
    /// // Thesis 4.3.2 and 5.3: L(N) = 827 + 206 N for nine points inside.
    /// assert_eq!((l.l0(9), l.iteration), (827, 206));
    /// ```
    fn of(hw: &Hardware) -> Self {
        let c = hw.config();
        let m = Self::measured(c);
        let without = |off: fn(&mut Config)| {
            let mut c = c.clone();
            off(&mut c);
            m.setup_and_output - Self::measured(&c).setup_and_output
        };
        Self {
            sigma_trace: match c.params.sigma_mode {
                SigmaMode::Fixed => 0,
                SigmaMode::Trace => without(|c| c.params.sigma_mode = SigmaMode::Fixed),
            },
            start_vector: match c.params.start_vector {
                StartVector::Fixed => 0,
                StartVector::Data => without(|c| c.params.start_vector = StartVector::Fixed),
            },
            ..m
        }
    }

    /// The terms of `c` but the options' (zero here).
    fn measured(c: &Config) -> Self {
        // The probes run on the configuration with the thesis's constants, which change
        // no state's cost, except for a negative stop threshold, which no residual's norm
        // meets, and N_MAX = 2: the iteration runs exactly twice.
        let mut probe = c.clone();
        let thesis = Params::default();
        probe.params = Params {
            delta: -1.0,
            n_max: 2,
            sigma: match c.params.sigma_mode {
                SigmaMode::Fixed => thesis.sigma,
                SigmaMode::Trace => -0.017,
            },
            stop_rule: c.params.stop_rule,
            sigma_mode: c.params.sigma_mode,
            rom_coordinates: c.params.rom_coordinates,
            start_vector: c.params.start_vector,
            ..thesis
        };
        let hw = &Hardware::new(&probe).expect("the configuration with the thesis's constants");
        let (circle, cube) = latency_probes(thesis.d_thr);
        let few = StateTrace::of(hw, &circle);
        let head = |t: &StateTrace| {
            let h = t.first_of(hw, Phase::Distance).expect("a distance phase");
            let e = t.entries(h);
            assert_eq!(e.len(), 10, "the point loop's head is entered 10 times");
            e
        };
        let fe = head(&few);
        assert_eq!(few.out.k, 0, "the circle's points are all beyond d_THR");
        let centroid = fe[0] as u64;
        let point = (fe[1] - fe[0]) as u64;
        let too_few_tail = (few.states.len() - fe[9]) as u64;
        let full = StateTrace::of(hw, &cube);
        assert_eq!(full.out.k, 9, "the box's points are all within d_THR");
        let norm = full.first_of(hw, Phase::Norm).expect("a norm phase");
        let trips = full.entries(norm);
        assert_eq!(trips.len(), 2, "N_MAX = 2 iterations");
        let ke = head(&full);
        let inside = (ke[1] - ke[0]) as u64 - point;
        let iteration = (trips[1] - trips[0]) as u64;
        let norm = full.states[trips[0]];
        let norm_wait = full.states[trips[0]..]
            .iter()
            .take_while(|&&s| s == norm)
            .count() as u64;
        let setup_and_output =
            (full.states.len() - ke[9]) as u64 - u64::from(full.out.iterations) * iteration;
        Self {
            centroid,
            point,
            inside,
            setup_and_output,
            too_few_tail,
            iteration,
            sigma_trace: 0,
            start_vector: 0,
            norm_wait,
        }
    }

    /// L(k, N).
    pub fn cycles(&self, k: u32, iterations: u32) -> u64 {
        let base = self.centroid + 9 * self.point + k as u64 * self.inside;
        if k > 6 {
            base + self.setup_and_output + iterations as u64 * self.iteration
        } else {
            base + self.too_few_tail
        }
    }

    /// L0 of `L(N) = L0 + N * L_iter` for a given k > 6.
    pub fn l0(&self, k: u32) -> u64 {
        self.cycles(k, 0)
    }
}

/// The controller's state table as Markdown: each state, its phase, the signals it asserts,
/// its next state and its cost in cycles under this configuration (docs/states.md).
pub fn state_table_markdown(hw: &Hardware) -> String {
    use std::fmt::Write;
    let st = hw.statics();
    let d = &st.design;
    let l = hw.latency();
    let mut s = String::new();
    let _ = writeln!(s, "| state | phase | asserts | next | cycles | what |");
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for (i, row) in d.states.iter().enumerate() {
        let i = i as u16;
        let asserts: Vec<&str> = if row.name == "S0" {
            vec!["every CLEAR_*"]
        } else {
            row.asserts.iter().map(|&a| d.signals[a as usize]).collect()
        };
        let name = |s: u16| d.states[s as usize].name;
        let (next, cost) = match &row.next {
            Next::Go(t) => (name(*t).to_string(), "1".to_string()),
            Next::Wait { counter, then } => (
                format!(
                    "{} when {} = {}",
                    name(*then),
                    d.counters[*counter as usize].name,
                    st.wait_target(i)
                ),
                format!("{}", st.wait_target(i) + 1),
            ),
            Next::Cond(list, default) => {
                let mut t: Vec<String> = list
                    .iter()
                    .map(|(c, to)| format!("{} if {}", name(*to), d.statuses[*c as usize].name))
                    .collect();
                t.push(format!("else {}", name(*default)));
                (t.join(", "), "1".to_string())
            }
            Next::WaitChild { child, then } => (
                format!(
                    "{} when {} is DONE",
                    name(*then),
                    d.children[*child as usize].name
                ),
                format!("{}", l.norm_wait),
            ),
            Next::Halt => ("stays".to_string(), "-".to_string()),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            row.name,
            row.phase.name(),
            asserts.join(", "),
            next,
            cost,
            row.doc
        );
    }
    s
}
