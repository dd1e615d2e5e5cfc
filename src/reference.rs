//! Double-precision reference for the normal estimation of thesis 3.3 (steps 1 to 4 and
//! the smallest eigenvector of step 5), solved exactly with nalgebra's symmetric
//! eigendecomposition instead of the shifted inverse power iteration of the hardware.
//!
//! The reference keeps the hardware's order of operations where it changes the result:
//! the centroid is taken over all input points once, before the distance test
//! (thesis 3.3 steps 1 to 3, 4.3.3.1 to 4.3.3.3), and the covariance of the kept points
//! is taken about that centroid and divided by the number `k` of kept points
//! (3.3 step 4). The distance test compares the squared distance with `d_THR^2`
//! (CONSTANT_2) using a strict less-than, as CMP_THR does (4.3.3.2).

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// Minimum number of kept points for which a normal is computed: the unit needs "more
/// than six" points inside the distance threshold (thesis 3.3 step 4, K_CMP_6 / K_GT_6
/// in 4.3.3.3).
pub const MIN_KEPT: usize = 7;

/// Result of the f64 reference (thesis 3.3, 3.2.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Unit eigenvector of the smallest eigenvalue of the covariance (thesis 3.2.2),
    /// with the sign fixed so that its largest-magnitude component is positive (the first
    /// such component on a tie). The hardware does not orient its normals (thesis 5.2.5).
    pub normal: [f64; 3],
    /// Surface variation `lambda_min / (lambda_1 + lambda_2 + lambda_3)`, 0 when the trace
    /// is 0; the quantity PCL stores as `curvature`.
    pub curvature: f64,
    /// Eigenvalues of the covariance `(1/k) * sum (p - c)(p - c)^T`, ascending
    /// (thesis 3.3 step 4).
    pub eigenvalues: [f64; 3],
    /// Number of points that passed the distance test (K_CNT, thesis 3.3 step 3).
    pub k: usize,
    /// Centroid of all input points, before the distance test (thesis 3.3 step 1).
    pub centroid: [f64; 3],
}

/// A neighbourhood is well posed when its smallest covariance eigenvalue lambda3 is at
/// least this many times smaller than the middle one, lambda2 (the README's naming:
/// lambda1 >= lambda2 >= lambda3): its normal is then defined well enough to judge the
/// unit's against it.
pub const WELL_POSED_RATIO: f64 = 10.0;

/// An eigenvalue smaller in magnitude than this fraction of the largest one is the
/// rounding residue of a zero (an exactly planar neighbourhood gives, say, -1.6e-16
/// against 1e-2): f64's own error is about 1e-16 relative, and forming the covariance of
/// offsets from a centroid metres away loses a few more digits.
pub const RESIDUE: f64 = 1e-10;

/// lambda2 / lambda3 of eigenvalues in ascending order, with residues (see [`RESIDUE`])
/// taken as exact zeros: infinite for an exactly planar neighbourhood, 1 when both are
/// residues (points on a line or one point: no normal is defined), NaN when an
/// eigenvalue is NaN.
pub fn eigen_ratio(ascending: &[f64; 3]) -> f64 {
    let [l3, l2, l1] = *ascending;
    if ascending.iter().any(|v| v.is_nan()) {
        return f64::NAN;
    }
    let floor = RESIDUE * l1.abs();
    let clean = |v: f64| if v.abs() <= floor { 0.0 } else { v };
    let (l2, l3) = (clean(l2), clean(l3));
    if l2 == 0.0 && l3 == 0.0 {
        return 1.0;
    }
    l2 / l3.max(0.0)
}

/// Whether an eigenvalue ratio (from [`eigen_ratio`]) makes a neighbourhood well posed:
/// the one definition the cloud summary, `explore` and the warnings use.
pub fn is_well_posed(ratio: f64) -> bool {
    ratio > WELL_POSED_RATIO
}

impl Reference {
    /// lambda2 / lambda3 (see [`eigen_ratio`]).
    pub fn eigen_ratio(&self) -> f64 {
        eigen_ratio(&self.eigenvalues)
    }

    /// Whether the neighbourhood is well posed (see [`WELL_POSED_RATIO`]).
    pub fn well_posed(&self) -> bool {
        is_well_posed(self.eigen_ratio())
    }
}

/// Normal of a neighbourhood by PCA in f64 (thesis 3.3).
///
/// `points` is the neighbourhood (9 points in the unit's ROM order for the thesis data).
/// With `d_thr = Some(t)` the points whose squared distance to the centroid of all points
/// is `< t * t` are kept (thesis 3.3 steps 2 and 3) and `None` is returned when fewer
/// than [`MIN_KEPT`] points are kept, where the unit outputs `N = (0, 0, 0)` (step 4).
/// With `d_thr = None` every point is kept, whatever their number.
///
/// Returns `None` for an empty input, for non-finite coordinates, or when the covariance
/// overflows f64.
pub fn reference_normal(points: &[[f64; 3]], d_thr: Option<f64>) -> Option<Reference> {
    if points.is_empty() || points.iter().flatten().any(|v| !v.is_finite()) {
        return None;
    }

    // Step 1: centroid of all points, once.
    let n = points.len() as f64;
    let mut sum = Vector3::zeros();
    for p in points {
        sum += Vector3::from(*p);
    }
    let c = sum / n;

    // Steps 2 to 3: squared-distance test against the centroid of ALL points, then
    // accumulate the outer products of the kept points about that same centroid.
    let thr2 = d_thr.map(|t| t * t);
    let mut cov = Matrix3::zeros();
    let mut k = 0usize;
    for p in points {
        let d = Vector3::from(*p) - c;
        if let Some(t2) = thr2 {
            // NaN thresholds keep nothing, like a comparator that never asserts.
            if d.norm_squared().partial_cmp(&t2) != Some(std::cmp::Ordering::Less) {
                continue;
            }
        }
        cov += d * d.transpose();
        k += 1;
    }

    // Step 4: more than six points are needed when the filter is active.
    if k == 0 || (d_thr.is_some() && k < MIN_KEPT) {
        return None;
    }
    cov /= k as f64;
    if cov.iter().any(|v| !v.is_finite()) {
        return None;
    }

    // Bounded iteration count: a 3x3 symmetric QR converges in a handful of sweeps, and
    // a bound turns any pathological case into `None` instead of a hang.
    let eig = SymmetricEigen::try_new(cov, f64::EPSILON, 1000)?;
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let eigenvalues = order.map(|i| eig.eigenvalues[i]);

    let v = eig.eigenvectors.column(order[0]).into_owned();
    let norm = v.norm();
    if norm.is_nan() || norm <= 0.0 {
        return None;
    }
    // Adding +0.0 turns -0.0 into +0.0, so equal normals also print equal.
    let mut normal = [v[0] / norm + 0.0, v[1] / norm + 0.0, v[2] / norm + 0.0];
    orient_largest_positive(&mut normal);

    let trace: f64 = eigenvalues.iter().sum();
    let curvature = if trace == 0.0 {
        0.0
    } else {
        eigenvalues[0] / trace
    };

    Some(Reference {
        normal,
        curvature,
        eigenvalues,
        k,
        centroid: [c[0], c[1], c[2]],
    })
}

/// The reference for exactly what the unit takes: the nine points of its ROMs (ROM
/// order, f32, as [`crate::unit::Unit::load_points`] takes them), widened to f64 without
/// rounding, and the distance test with `d_thr` (the unit's CONSTANT_2 is its square).
/// [`crate::unit::Hardware::reference`] calls it with the configuration's d_THR.
///
/// ```
/// use normal_rtl::reference::{angle_deg, reference_of};
/// let pts = normal_rtl::thesis::regions()[0].points;
/// let r = reference_of(&pts, 0.3).unwrap();
/// assert_eq!(r.k, 9);
/// assert!(angle_deg(r.normal, [0.0, 0.0, 1.0]) < 1e-9);
/// ```
pub fn reference_of(points: &[[f32; 3]; 9], d_thr: f64) -> Option<Reference> {
    let pts = points.map(|p| p.map(f64::from));
    reference_normal(&pts, Some(d_thr))
}

/// Normal of a whole set of points without the distance test (thesis 3.2.2: plain PCA,
/// as PCL's `NormalEstimation` does); the same as `reference_normal(points, None)`.
pub fn reference_normal_unfiltered(points: &[[f64; 3]]) -> Option<Reference> {
    reference_normal(points, None)
}

/// Angle in degrees, in `0..=90`, between the lines spanned by `a` and `b` (normals are
/// directions up to sign, thesis 5.2.5). Inputs need not be unit vectors; each is scaled
/// by its largest component first so that large or tiny inputs neither overflow nor
/// underflow. Returns NaN when either input is zero or not finite.
pub fn angle_deg(a: [f64; 3], b: [f64; 3]) -> f64 {
    let (Some(a), Some(b)) = (prescale(a), prescale(b)) else {
        return f64::NAN;
    };
    // atan2 of |a x b| and |a . b| stays accurate near 0 and near 90 degrees, where
    // acos of a normalised dot product loses precision.
    let cross = a.cross(&b).norm();
    let dot = a.dot(&b).abs();
    cross.atan2(dot).to_degrees()
}

fn prescale(v: [f64; 3]) -> Option<Vector3<f64>> {
    if v.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 {
        return None;
    }
    Some(Vector3::new(v[0] / m, v[1] / m, v[2] / m))
}

/// Sign convention of [`Reference::normal`]: the largest-magnitude component is made
/// positive (the first one on an exact tie).
fn orient_largest_positive(n: &mut [f64; 3]) {
    let mut idx = 0;
    for i in 1..3 {
        if n[i].abs() > n[idx].abs() {
            idx = i;
        }
    }
    if n[idx] < 0.0 {
        for v in n.iter_mut() {
            *v = -*v + 0.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(z: f64) -> Vec<[f64; 3]> {
        let mut v = Vec::new();
        for i in 0..3 {
            for j in 0..3 {
                v.push([i as f64 * 0.2, j as f64 * 0.2, z]);
            }
        }
        v
    }

    #[test]
    fn flat_grid_gives_z() {
        let r = reference_normal(&grid(0.5), Some(0.3)).unwrap();
        assert_eq!(r.k, 9);
        assert!(angle_deg(r.normal, [0.0, 0.0, 1.0]) < 1e-12);
        assert_eq!(r.normal[2], r.normal[2].abs());
        assert!(r.curvature.abs() < 1e-15);
        assert!(r.eigenvalues[0] <= r.eigenvalues[1] && r.eigenvalues[1] <= r.eigenvalues[2]);
    }

    #[test]
    fn rejects_bad_input() {
        assert!(reference_normal(&[], None).is_none());
        let mut g = grid(0.0);
        g[3][1] = f64::NAN;
        assert!(reference_normal(&g, None).is_none());
        g[3][1] = f64::INFINITY;
        assert!(reference_normal(&g, None).is_none());
        // 1e200 squared overflows the covariance.
        let g: Vec<_> = grid(0.0)
            .iter()
            .map(|p| [p[0] * 1e200, p[1], p[2]])
            .collect();
        assert!(reference_normal(&g, None).is_none());
    }

    #[test]
    fn threshold_is_strict_and_counts_kept_points() {
        // Centroid exactly 0; four points at squared distance exactly 1, four at 0.5.
        let pts = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.5, 0.5, 0.0],
            [-0.5, 0.5, 0.0],
            [0.5, -0.5, 0.0],
            [-0.5, -0.5, 0.0],
        ];
        // Strict less-than drops the four at the threshold: k = 5 < 7.
        assert!(reference_normal(&pts, Some(1.0)).is_none());
        assert_eq!(reference_normal(&pts, Some(1.000_000_1)).unwrap().k, 9);
        assert!(reference_normal(&pts, Some(f64::NAN)).is_none());
        // Without the filter any non-empty input gives a result.
        assert_eq!(reference_normal(&pts[..2], None).unwrap().k, 2);
    }

    #[test]
    fn centroid_is_taken_before_filtering() {
        // Eight points on z = 0 and one far outlier that the filter drops: the centroid
        // still includes it, so the kept points sit 1 below the centroid and the
        // covariance gains zz = 1, making z the largest axis instead of the smallest.
        let mut pts = grid(0.0);
        pts[8] = [0.4, 0.4, 9.0];
        let r = reference_normal(&pts, Some(1.5)).unwrap();
        assert_eq!(r.k, 8);
        assert!((r.centroid[2] - 1.0).abs() < 1e-15);
        assert!(r.eigenvalues[2] > 0.9);
        let kept_only = reference_normal(&pts[..8], None).unwrap();
        assert!(kept_only.eigenvalues[2] < 0.1);
        assert!(angle_deg(kept_only.normal, [0.0, 0.0, 1.0]) < 1e-9);
    }

    #[test]
    fn angle_is_sign_and_scale_free() {
        assert!(angle_deg([1.0, 0.0, 0.0], [-3.0, 0.0, 0.0]).abs() < 1e-12);
        assert!((angle_deg([1.0, 0.0, 0.0], [0.0, 1e-300, 0.0]) - 90.0).abs() < 1e-12);
        assert!((angle_deg([1e300, 1e300, 0.0], [1.0, 0.0, 0.0]) - 45.0).abs() < 1e-12);
        assert!((angle_deg([1.0, 0.0, 0.0], [-1.0, 1.0, 0.0]) - 45.0).abs() < 1e-12);
        assert!(angle_deg([0.0; 3], [1.0, 0.0, 0.0]).is_nan());
        assert!(angle_deg([f64::NAN, 0.0, 0.0], [1.0, 0.0, 0.0]).is_nan());
        let tiny = angle_deg([1.0, 1e-10, 0.0], [1.0, 0.0, 0.0]);
        assert!((tiny - 1e-10f64.to_degrees()).abs() < 1e-22);
    }

    #[test]
    fn sign_convention() {
        // Plane x = const: normal +x.
        let pts: Vec<_> = grid(0.0).iter().map(|p| [-2.0, p[0], p[1]]).collect();
        let r = reference_normal(&pts, None).unwrap();
        assert!((r.normal[0] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn well_posed_takes_residues_as_zeros() {
        // Exactly planar with a negative residue: well posed, not a negative ratio.
        assert_eq!(eigen_ratio(&[-1.6e-16, 1e-2, 2e-2]), f64::INFINITY);
        assert!(is_well_posed(eigen_ratio(&[-1.6e-16, 1e-2, 2e-2])));
        // A line: both small eigenvalues are residues, no normal.
        assert_eq!(eigen_ratio(&[-1e-18, 2e-18, 1e-2]), 1.0);
        assert!(!is_well_posed(eigen_ratio(&[-1e-18, 2e-18, 1e-2])));
        // Nine identical points.
        assert!(!is_well_posed(eigen_ratio(&[0.0; 3])));
        // A genuine small eigenvalue is kept.
        assert!((eigen_ratio(&[1e-6, 1e-4, 1e-3]) - 100.0).abs() < 1e-9);
        assert!(!is_well_posed(eigen_ratio(&[1e-5, 5e-5, 1e-3])));
        assert!(eigen_ratio(&[f64::NAN, 1.0, 1.0]).is_nan());
        assert!(!is_well_posed(f64::NAN));
    }
}
