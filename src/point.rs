//! The result at one point of a cloud, shared by whole-cloud processing ([`crate::cloud`])
//! and the writers ([`crate::io`]), so that neither depends on the other for it.

use crate::unit::Status;

/// What happened at one point: the unit's status, or why the unit did not run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PointStatus {
    /// The unit ran: its status (`ok`, `not_converged`, `too_few_points`, ...).
    Unit(Status),
    /// The point is on the border of an organized cloud: not run.
    Border,
    /// The point itself is NaN or infinite (no measurement): not run.
    InvalidPoint,
    /// A neighbour in the 3 x 3 window is NaN or infinite: not run.
    InvalidNeighbourhood,
    /// An unorganized cloud with fewer than 9 finite points: not run.
    TooFewNeighbours,
}

impl Default for PointStatus {
    fn default() -> Self {
        PointStatus::Unit(Status::Ok)
    }
}

impl PointStatus {
    /// The statuses of points the unit did not run on.
    pub const NOT_RUN: [PointStatus; 4] = [
        PointStatus::Border,
        PointStatus::InvalidPoint,
        PointStatus::InvalidNeighbourhood,
        PointStatus::TooFewNeighbours,
    ];

    /// Every status, in summary order: the unit's, then [`PointStatus::NOT_RUN`].
    pub fn all() -> impl Iterator<Item = PointStatus> {
        Status::ALL
            .into_iter()
            .map(PointStatus::Unit)
            .chain(Self::NOT_RUN)
    }

    /// The word used in CSV, JSON and the summary.
    pub fn name(self) -> &'static str {
        match self {
            PointStatus::Unit(s) => s.name(),
            PointStatus::Border => "border",
            PointStatus::InvalidPoint => "invalid_point",
            PointStatus::InvalidNeighbourhood => "invalid_neighbourhood",
            PointStatus::TooFewNeighbours => "too_few_neighbours",
        }
    }

    /// The status a word names.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::all().find(|p| p.name() == s)
    }

    /// Whether the unit ran on the point.
    pub fn ran_unit(self) -> bool {
        matches!(self, PointStatus::Unit(_))
    }

    /// Whether a normal is written for the point: the unit converged, or ran out of
    /// iterations and output its last estimate.
    pub fn has_normal(self) -> bool {
        matches!(
            self,
            PointStatus::Unit(Status::Ok) | PointStatus::Unit(Status::NotConverged)
        )
    }
}

impl std::fmt::Display for PointStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The result at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointNormal {
    /// The normal (NaN when there is none).
    pub normal: [f32; 3],
    /// The f64 reference's surface variation of the same filtered neighbourhood (NaN when
    /// there is no normal).
    pub curvature: f32,
    /// What happened.
    pub status: PointStatus,
    /// K_CNT: neighbourhood points inside the distance threshold (0 when not run).
    pub k: u8,
    /// Iterations of the inverse power method.
    pub iterations: u16,
    /// Clock cycles of the unit (0 when not run).
    pub cycles: u32,
    /// Angle in degrees between the unit's normal and the f64 reference's of the same
    /// filtered neighbourhood (NaN when either is missing).
    pub reference_angle: f32,
    /// The reference's middle eigenvalue over its smallest, lambda2 / lambda3: how well the
    /// smallest is separated ([`crate::reference::eigen_ratio`]: infinite for an exactly
    /// planar neighbourhood, NaN without a reference).
    pub eigen_ratio: f32,
}

impl PointNormal {
    /// A point the unit did not run on.
    pub fn skipped(status: PointStatus) -> Self {
        Self {
            normal: [f32::NAN; 3],
            curvature: f32::NAN,
            status,
            k: 0,
            iterations: 0,
            cycles: 0,
            reference_angle: f32::NAN,
            eigen_ratio: f32::NAN,
        }
    }
}
