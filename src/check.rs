//! A wrong normal is never silent: one run's normal against the f64 reference of the same
//! neighbourhood, and when a well-posed neighbourhood's normal is more than
//! [`WARN_DEG`] off, a warning that names the likely cause.
//!
//! The unit cannot tell a tangent from a normal: a shift far from the covariance's scale
//! makes the inverse iteration converge, with status `ok`, to the eigenvector whose
//! eigenvalue lies nearest sigma (the thesis's sigma = 0.001 with d_THR = 0.3 m suits
//! points about 0.2 m apart; a plane of 2.5 cm spacing comes out 90 degrees off). The
//! causes looked for, in this order: the shift, a start vector nearly perpendicular to
//! the normal, a number format too coarse for the coordinates or whose smallest normal
//! number is above the covariance's entries, and the iteration running out (N_MAX, often
//! the symptom of one of the others).

use crate::arith::Format;
use crate::reference::{Reference, angle_deg};
use crate::unit::{Hardware, Output, RomCoordinates, SigmaMode, StartVector, Status};

/// A well-posed neighbourhood whose normal is more than this many degrees from the
/// reference's is warned about.
pub const WARN_DEG: f64 = 1.0;

/// One run against the f64 reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// The f64 reference of the neighbourhood with the configuration's d_THR (`None`
    /// when it keeps six or fewer points, or a coordinate is not finite).
    pub reference: Option<Reference>,
    /// The reference's normal, negated when that puts it on the unit's normal's side
    /// (normals are lines: this only makes them easier to read side by side).
    pub reference_normal: Option<[f64; 3]>,
    /// Degrees between the unit's normal and the reference's, 0 to 90 (NaN when either
    /// is missing or the unit's is zero or not finite).
    pub angle_deg: f64,
    /// Whether the reference's neighbourhood is well posed (lambda2 / lambda3 > 10).
    pub well_posed: bool,
    /// Set when the neighbourhood is well posed and the angle exceeds [`WARN_DEG`]:
    /// what is wrong and the likely cause, one line.
    pub warning: Option<String>,
}

/// Compares `out`, the unit's run on `points` under `hw`, with the f64 reference.
pub fn check(hw: &Hardware, points: &[[f32; 3]; 9], out: &Output) -> Check {
    let reference = hw.reference(points);
    let unit = out.normal().map(f64::from);
    let angle = match (&reference, out.status) {
        (Some(r), Status::Ok | Status::NotConverged) => angle_deg(unit, r.normal),
        _ => f64::NAN,
    };
    let reference_normal = reference.as_ref().map(|r| {
        let dot: f64 = (0..3).map(|i| r.normal[i] * unit[i]).sum();
        if dot < 0.0 {
            r.normal.map(|v| -v + 0.0)
        } else {
            r.normal
        }
    });
    let well_posed = reference.as_ref().is_some_and(Reference::well_posed);
    let warning = match &reference {
        Some(r) if well_posed && angle > WARN_DEG => Some(format!(
            "the unit's normal is {angle:.3} degrees from the f64 reference's (status {}, \
             well posed: lambda2 / lambda3 = {:.3e}); likely cause: {}",
            out.status.name(),
            r.eigen_ratio(),
            causes(hw, points, out, r).join("; ")
        )),
        _ => None,
    };
    Check {
        reference,
        reference_normal,
        angle_deg: angle,
        well_posed,
        warning,
    }
}

/// The shift the hardware subtracts for a covariance of this trace.
fn effective_shift(hw: &Hardware, trace: f64) -> f64 {
    let p = &hw.config().params;
    match p.sigma_mode {
        SigmaMode::Fixed => p.sigma,
        SigmaMode::Trace => p.sigma * trace,
    }
}

fn layout(f: Format) -> (i32, i32) {
    // Fraction bits and the exponent of the smallest normal number.
    match f {
        Format::Binary32 => (23, -126),
        Format::Binary16 => (10, -14),
        Format::Bfloat16 => (7, -126),
    }
}

/// Every cause that applies, most likely first; one sentence when none is found.
fn causes(hw: &Hardware, points: &[[f32; 3]; 9], out: &Output, r: &Reference) -> Vec<String> {
    let p = &hw.config().params;
    let [l3, l2, l1] = r.eigenvalues;
    let trace = l1 + l2 + l3;
    let mut why = Vec::new();

    let s = effective_shift(hw, trace);
    if (l2 - s).abs() <= (l3 - s).abs() {
        let given = match p.sigma_mode {
            SigmaMode::Fixed => format!("sigma = {}", p.sigma),
            SigmaMode::Trace => format!("sigma = {} x trace = {s:.3e}", p.sigma),
        };
        why.push(format!(
            "{given} is far from this covariance's scale (eigenvalues {l3:.2e}, {l2:.2e}, \
             {l1:.2e}): it lies nearer lambda2 than lambda3, so the iteration converges to a \
             tangent (the thesis's sigma = 0.001 with d_THR = 0.3 m suits points about 0.2 m \
             apart; for other scales try --sigma-mode trace --sigma -0.017)"
        ));
    }
    if p.start_vector == StartVector::Fixed {
        let off = 90.0 - angle_deg(p.ev0, r.normal);
        if off < 3.0 {
            why.push(format!(
                "EV0 = ({}, {}, {}) is within {off:.2} degrees of the normal's plane, so the \
                 iteration starts with almost none of the normal in it (try --start-vector \
                 data)",
                p.ev0[0], p.ev0[1], p.ev0[2]
            ));
        }
    }
    let format = hw.config().arith.format;
    let (frac, min_exp) = layout(format);
    let centre = points[4];
    let reach = points
        .iter()
        .flat_map(|q| {
            (0..3).map(move |a| match p.rom_coordinates {
                RomCoordinates::Absolute => q[a].abs(),
                RomCoordinates::Relative => (q[a] - centre[a]).abs(),
            })
        })
        .fold(0.0f32, f32::max) as f64;
    let spread = l2.max(0.0).sqrt();
    if reach > 0.0 && spread > 0.0 {
        let spacing = 2f64.powi(reach.log2().floor() as i32 - frac);
        if spacing > 0.05 * spread {
            why.push(format!(
                "{} spaces the coordinates near {reach:.3} m {spacing:.2e} m apart, against \
                 {spread:.2e} m of spread in the neighbourhood: the ROM words lose its shape",
                format.name()
            ));
        }
    }
    let min_normal = 2f64.powi(min_exp);
    if l2 < 100.0 * min_normal && hw.config().arith.conditioning.flush_subnormal_outputs {
        why.push(format!(
            "the covariance's entries (about {l2:.2e}) come near or below {}'s smallest \
             normal number {min_normal:.2e}, which the cores flush to zero",
            format.name()
        ));
    }
    if out.status == Status::NotConverged {
        why.push(format!(
            "the iteration met no stop rule within N_MAX = {} iterations",
            p.n_max
        ));
    }
    if why.is_empty() {
        why.push("none of the known ones (shift, N_MAX, start vector, format)".into());
    }
    why
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unit::Config;

    /// A horizontal 3 x 3 grid at height 1, `step` apart.
    fn plane(step: f32) -> [[f32; 3]; 9] {
        std::array::from_fn(|i| [step * (i % 3) as f32, step * (i / 3) as f32, 1.0])
    }

    /// The thesis configuration's run on `pts`, checked.
    fn thesis_check(pts: &[[f32; 3]; 9]) -> Check {
        let hw = Hardware::new(&Config::default()).unwrap();
        check(&hw, pts, &hw.untimed(pts))
    }

    #[test]
    fn the_thesis_shift_on_a_small_plane_is_named() {
        let pts = plane(0.025);
        let c = thesis_check(&pts);
        assert!(c.well_posed);
        assert!(c.angle_deg > 80.0, "{}", c.angle_deg);
        let w = c.warning.unwrap();
        assert!(w.contains("sigma = 0.001 is far"), "{w}");
        assert!(!w.contains("EV0"), "{w}");
    }

    #[test]
    fn a_good_normal_has_no_warning() {
        let pts = plane(0.2);
        let c = thesis_check(&pts);
        assert!(c.well_posed);
        assert!(c.angle_deg < 0.01, "{}", c.angle_deg);
        assert_eq!(c.warning, None);
        // The reference is shown on the unit's side.
        let n = Hardware::new(&Config::default())
            .unwrap()
            .untimed(&pts)
            .normal();
        assert!(c.reference_normal.unwrap()[2] * n[2] as f64 > 0.0);
    }

    #[test]
    fn no_normal_no_angle() {
        let mut pts = plane(0.2);
        pts[0][0] = f32::NAN;
        let c = thesis_check(&pts);
        assert!(c.reference.is_none() && c.angle_deg.is_nan() && c.warning.is_none());
    }

    #[test]
    fn a_start_vector_in_the_plane_is_named() {
        // A square grid on the plane x = y: its normal (1, -1, 0) is perpendicular to
        // EV0 = (1, 1, 1), which lies in the tangents' eigenspace.
        let pts: [[f32; 3]; 9] = std::array::from_fn(|i| {
            let (a, b) = (0.2 * (i % 3) as f32, 0.2 * (i / 3) as f32);
            let t = a / std::f32::consts::SQRT_2;
            [1.0 + t, 1.0 + t, b]
        });
        let c = thesis_check(&pts);
        assert!(c.well_posed);
        assert!(c.angle_deg > 45.0, "{}", c.angle_deg);
        let w = c.warning.unwrap();
        assert!(
            w.contains("EV0 = (1, 1, 1)") && w.contains("--start-vector data"),
            "{w}"
        );
        assert!(!w.contains("sigma"), "{w}");
    }
}
