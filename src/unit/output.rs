//! What a run gives: the [`Status`] the hardware would signal, the [`Cycles`] per phase, the
//! [`Output`] words; and the one decision of the status from the words both models read
//! after a run (K_CNT, N_CNT, the determinant, NX/NY/NZ, the ROM words).

use super::*;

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

/// The words a run's status is decided on, read from either model.
pub(super) struct Readout {
    pub(super) k: u32,
    pub(super) n: u32,
    pub(super) det: u32,
    pub(super) normal_bits: [u32; 3],
    pub(super) roms: [[u32; 9]; 3],
}

impl Readout {
    pub(super) fn of(m: &Machine, ids: &Ids) -> Self {
        Self {
            k: m.counters[ids.k_cnt].q(),
            n: m.counters[ids.n_cnt].q(),
            det: m.regs[ids.det].q(),
            normal_bits: normal_bits_of(m, ids),
            roms: m.roms.map(|r| r.words()),
        }
    }
}

pub(super) fn status_of(
    r: &Readout,
    format: crate::arith::Format,
    converged: bool,
) -> (Status, u32, u32) {
    let input_bad = r.roms.iter().flatten().any(|&w| non_finite(format, w));
    readout_status(format, input_bad, r.k, r.n, r.det, r.normal_bits, converged)
}

/// Status, k and iterations from the words a run's status is read from (K_CNT, N_CNT,
/// the determinant register, NX..NZ and the last stop decision).
pub(super) fn readout_status(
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

/// Whether `bits` is a NaN or an infinity of `format`.
#[inline]
pub(super) fn non_finite(format: crate::arith::Format, bits: u32) -> bool {
    let inf = crate::arith::from_f64(format, f64::INFINITY);
    bits & inf == inf
}

/// A run's status from the words it is decided on: whether a ROM word is non-finite,
/// K_CNT, the determinant register, NX..NZ and the last stop decision.
#[inline]
pub(super) fn decide_status(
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
