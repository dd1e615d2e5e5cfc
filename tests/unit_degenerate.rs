//! Degenerate numbers inside the unit: what the thesis hardware does (IEEE results through
//! the Intel conditioning) and the status normal-rtl reports.

use normal_rtl::arith::Conditioning;
use normal_rtl::reference::angle_deg;
use normal_rtl::unit::{Config, Hardware, Output, SigmaMode, Status};

fn hw(c: Config) -> Hardware {
    Hardware::new(&c).unwrap()
}

/// Both models, checked against each other, and the cycle bound L(9, N_MAX).
fn run(hw: &Hardware, p: &[[f32; 3]; 9]) -> Output {
    let mut u = hw.unit();
    u.load_points(p);
    let bound = hw.latency().cycles(9, hw.config().params.n_max);
    let c = u.run(bound).expect("within L(N_MAX)");
    assert_eq!(c, hw.untimed(p));
    c
}

/// A tilted plane z = 0.3 x + 0.2 y on a grid of spacing `s` around `off`.
fn grid(s: f32, off: [f32; 3]) -> [[f32; 3]; 9] {
    std::array::from_fn(|i| {
        let (r, c) = ((i / 3) as f32 - 1.0, (i % 3) as f32 - 1.0);
        [
            off[0] + s * r,
            off[1] + s * c,
            off[2] + 0.3 * s * r + 0.2 * s * c,
        ]
    })
}

/// A NaN or an infinity anywhere makes the centroid non-finite on that axis; every squared
/// distance is then NaN or infinite, CMP_THR (a quiet less-than) answers 0 for all nine,
/// K_CNT stays 0 and the controller takes the zero-output path.
#[test]
fn non_finite_coordinates_give_the_zero_normal() {
    let hw = hw(Config::default());
    let base = grid(0.2, [1.0, 2.0, 3.0]);
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        for i in 0..9 {
            for a in 0..3 {
                let mut p = base;
                p[i][a] = bad;
                let o = run(&hw, &p);
                assert_eq!(o.normal_bits, [0, 0, 0]);
                assert_eq!(o.k, 0);
                assert_eq!(o.status, Status::NonFinite);
                assert_eq!(o.cycles.total, hw.latency().cycles(0, 0));
            }
        }
    }
}

/// Nine identical points: the covariance is zero, the shifted matrix is -sigma I, its
/// inverse -I / sigma, so EV0 = (1, 1, 1) is already an eigenvector: one iteration, and the
/// hardware outputs (1, 1, 1) / sqrt(3). There is no normal to find; the unit cannot tell.
#[test]
fn identical_points_return_the_start_vector() {
    let o = run(&hw(Config::default()), &[[1.0, 2.0, 3.0]; 9]);
    assert_eq!(o.status, Status::Ok);
    assert_eq!(o.iterations, 1);
    let s = 1.0 / 3f32.sqrt();
    for v in o.normal() {
        assert!((v - s).abs() < 1e-6, "{v}");
    }
}

/// Collinear points: two eigenvalues are zero, so the inverse has a two-dimensional
/// dominant eigenspace; the iteration converges to some direction perpendicular to the line.
#[test]
fn collinear_points_give_a_perpendicular() {
    let d = [0.05f32, 0.02, 0.0];
    let p: [[f32; 3]; 9] = std::array::from_fn(|i| d.map(|c| c * i as f32));
    let o = run(&hw(Config::default()), &p);
    assert_eq!(o.status, Status::Ok);
    let n = o.normal().map(|v| v as f64);
    let ang = angle_deg(n, d.map(|v| v as f64));
    assert!((ang - 90.0).abs() < 0.1, "{ang}");
}

/// sigma equal to an eigenvalue: a planar grid z = 0 whose COVXX (read from the unit) is
/// used as sigma makes COVXXs exactly 0, the determinant exactly 0, and DIV4_x divide by
/// zero: NaN entries, NaN comparisons, N_MAX iterations, NaN normal, status singular.
#[test]
fn sigma_equal_to_an_eigenvalue_is_singular() {
    let flat: [[f32; 3]; 9] =
        std::array::from_fn(|i| [(i / 3) as f32 * 0.2 - 0.2, (i % 3) as f32 * 0.1 - 0.1, 0.0]);
    let base = hw(Config::default());
    let mut u = base.unit();
    u.load_points(&flat);
    u.run(1 << 22).unwrap();
    let covxx = f32::from_bits(u.reg("COVXX").unwrap());
    let mut c = Config::default();
    c.params.sigma = covxx as f64;
    let h = hw(c);
    let mut u = h.unit();
    u.load_points(&flat);
    let o = u.run(1 << 22).unwrap();
    assert_eq!(u.reg("COVXXs"), Ok(0));
    assert_eq!(u.reg("AUX7_SUB3").map(|d| d & 0x7FFF_FFFF), Ok(0));
    assert_eq!(o.status, Status::Singular);
    assert_eq!(o.iterations, 256);
    assert!(o.normal().iter().all(|v| v.is_nan()));
    assert_eq!(o, h.untimed(&flat));
}

/// binary32 has 24 bits: at 1e4 m a coordinate's unit in the last place is about 1 mm, at
/// 1e6 m 6 cm, so the ROM words no longer hold the 0.2 m grid exactly and the normal of the
/// neighbourhood drifts from the true plane's.
#[test]
fn far_from_the_origin_binary32_loses_the_offsets() {
    let hw = hw(Config::default());
    let t = [-0.3f64, -0.2, 1.0];
    let angle = |off: f32| angle_deg(run(&hw, &grid(0.2, [off; 3])).normal().map(|v| v as f64), t);
    let (a0, a4, a6) = (angle(0.0), angle(1e4), angle(1e6));
    println!("angle to the true plane: {a0:.4} deg at 0, {a4:.4} at 1e4 m, {a6:.4} at 1e6 m");
    assert!(a0 < 0.05);
    assert!(a4 < 1.0 && a4 > a0);
    assert!(a6 > 1.0);
}

/// A 0.5 micrometre neighbourhood: its covariance (about 1e-13) is far below the fixed
/// sigma = 0.001, so the shifted matrix is about -sigma I and the unit returns the start
/// vector (as on the real Kinect frame, at a larger scale). With the shift following the
/// trace, the determinant (about 1e-39) is subnormal: the Intel cores flush
/// it to zero (singular), while plain IEEE arithmetic keeps the subnormal determinant and
/// still finds the plane.
#[test]
fn tiny_neighbourhoods_flush_subnormal_products() {
    let p = grid(5e-7, [0.0; 3]);
    let o = run(&hw(Config::default()), &p);
    assert_eq!(o.status, Status::Ok);
    let s = 1.0 / 3f32.sqrt();
    assert!(o.normal().iter().all(|v| (v - s).abs() < 1e-6));
    let mut c = Config::default();
    c.params.sigma_mode = SigmaMode::Trace;
    c.params.sigma = -0.017;
    let intel = hw(c.clone());
    assert_eq!(run(&intel, &p).status, Status::Singular);
    c.arith.conditioning = Conditioning::IEEE;
    let ieee = hw(c.clone());
    let mut u = ieee.unit();
    u.load_points(&p);
    let o = u.run(1 << 22).unwrap();
    let det = f32::from_bits(u.reg("AUX7_SUB3").unwrap());
    assert!(
        det != 0.0 && !det.is_normal(),
        "IEEE keeps a subnormal determinant: {det:e}"
    );
    assert_eq!(o.status, Status::Ok);
    assert!(angle_deg(o.normal().map(|v| v as f64), [-0.3, -0.2, 1.0]) < 0.1);
    // At 0.1 mm the same option works: all products stay normal.
    c.arith.conditioning = Conditioning::INTEL;
    let o = run(&hw(c), &grid(1e-4, [0.0; 3]));
    assert_eq!(o.status, Status::Ok);
    assert!(angle_deg(o.normal().map(|v| v as f64), [-0.3, -0.2, 1.0]) < 0.01);
}

/// A plane whose y spread puts an eigenvalue at 2 sigma: the shifted eigenvalues are
/// +sigma and -sigma, the inverse's two dominant eigenvalues have equal magnitude and
/// opposite sign, and the iteration oscillates: the unit stops at N_MAX = 256 and says so.
#[test]
fn oscillating_iteration_stops_at_n_max() {
    let b = (0.003f64).sqrt() as f32; // COVYY = 2 b^2 / 3 = 0.002
    let p: [[f32; 3]; 9] =
        std::array::from_fn(|i| [(i / 3) as f32 * 0.2 - 0.2, (i % 3) as f32 * b - b, 0.0]);
    let h = hw(Config::default());
    let o = run(&h, &p);
    assert_eq!(o.status, Status::NotConverged);
    assert_eq!(o.iterations, 256);
    assert_eq!(o.cycles.total, h.latency().cycles(9, 256));
    let mut u = h.unit();
    u.load_points(&p);
    u.reset();
    let mut n_eqs_seen = false;
    while !u.is_done() {
        n_eqs_seen |= u.signal("N_EQS_255").unwrap();
        u.tick();
    }
    assert!(
        n_eqs_seen,
        "N_EQS_255 rises on the last iteration (thesis 4.3.3.4)"
    );
}

/// The inverse iteration always starts from EV0 = (1, 1, 1). For a square grid the two
/// in-plane eigenvalues are equal, so the whole plane is one eigenspace; a normal exactly
/// perpendicular to (1, 1, 1) leaves EV0 inside that eigenspace, VEC_CHECK is zero at once,
/// and the unit reports a tangent after one iteration with status ok. The thesis's regions
/// never meet this (their normals are near z); a cloud of arbitrary orientation can.
#[test]
fn a_normal_perpendicular_to_the_start_vector_is_missed() {
    let n = [1.0f64 / 2f64.sqrt(), -1.0 / 2f64.sqrt(), 0.0];
    let u = [1.0 / 6f64.sqrt(), 1.0 / 6f64.sqrt(), -2.0 / 6f64.sqrt()];
    let v = [1.0 / 3f64.sqrt(); 3]; // in the plane: EV0's direction
    let p: [[f32; 3]; 9] = std::array::from_fn(|i| {
        let (r, c) = ((i / 3) as f64 - 1.0, (i % 3) as f64 - 1.0);
        std::array::from_fn(|a| (0.2 * (r * u[a] + c * v[a])) as f32)
    });
    let o = run(&hw(Config::default()), &p);
    assert_eq!(o.status, Status::Ok);
    assert_eq!(o.iterations, 1);
    let ang = angle_deg(o.normal().map(|x| x as f64), n);
    assert!(
        ang > 89.0,
        "the unit returns a tangent: {ang} deg from the normal"
    );
}
