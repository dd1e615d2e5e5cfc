//! Whole real clouds: the Kinect frame `capture0001.pcd` (640 x 480, binary_compressed)
//! and the Stanford bunny `bun0.pcd` with PCL's stored normals (data/README.md).
//!
//! The thesis's constants (3.4: d_THR = 0.3, sigma = 0.001) were chosen for its 5 m test
//! surface. On the Kinect frame the points are about 4.6 mm apart, the covariance's
//! eigenvalues are near 1e-5, far below sigma, and inverse iteration moves towards the
//! eigenvector whose eigenvalue is nearest sigma: the largest, a tangent. The shift that
//! follows the data, sigma = -0.017 * trace(COV) (`SigmaMode::Trace`), sits below every
//! eigenvalue, so the nearest is always the smallest.

use std::path::Path;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use normal_rtl::cloud::{CloudOptions, Knn, PointStatus, estimate_normals, orient_towards};
use normal_rtl::generate::SplitMix64;
use normal_rtl::io::cloud::{Cloud, ReadOptions, read_cloud};
use normal_rtl::reference::{angle_deg, reference_normal, reference_normal_unfiltered};
use normal_rtl::unit::{Config, Hardware, SigmaMode, Status};

const CAPTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/capture0001.pcd");
const BUNNY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/bun0.pcd");

/// The thesis's d_THR (3.4).
const D_THR: f64 = 0.3;

fn capture() -> Cloud {
    read_cloud(Path::new(CAPTURE), &ReadOptions::default()).unwrap()
}

fn hardware(mode: SigmaMode, sigma: f64) -> Hardware {
    let mut cfg = Config::default();
    cfg.params.sigma_mode = mode;
    cfg.params.sigma = sigma;
    Hardware::new(&cfg).unwrap()
}

fn finite(p: &[f32; 3]) -> bool {
    p.iter().all(|v| v.is_finite())
}

/// The 3 x 3 window of (r, c) in ROM order, written out here rather than taken from the
/// library: index 3 * (dr + 1) + (dc + 1).
fn window(c: &Cloud, r: usize, col: usize) -> [[f32; 3]; 9] {
    let mut h = [[0.0; 3]; 9];
    for dr in 0..3 {
        for dc in 0..3 {
            h[3 * dr + dc] = c.points[(r + dr - 1) * c.width + (col + dc - 1)];
        }
    }
    h
}

fn to64(h: &[[f32; 3]]) -> Vec<[f64; 3]> {
    h.iter().map(|p| p.map(f64::from)).collect()
}

/// Inner points whose whole window is finite, as (row, column).
fn full_windows(c: &Cloud) -> Vec<(usize, usize)> {
    let mut v = Vec::new();
    for r in 1..c.height - 1 {
        for col in 1..c.width - 1 {
            if window(c, r, col).iter().all(finite) {
                v.push((r, col));
            }
        }
    }
    v
}

/// A fixed pseudo-random sample of `n` items.
fn sample<T: Copy>(v: &[T], n: usize) -> Vec<T> {
    let mut rng = SplitMix64(0x9E37_79B9_7F4A_7C15);
    (0..n)
        .map(|_| v[rng.below(v.len() as u32) as usize])
        .collect()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[(v.len() - 1) / 2]
}

/// Angles to the f64 reference and the reference's eigenvalues, for windows run
/// through one model.
struct Comparison {
    angles: Vec<f64>,
    eigenvalues: Vec<[f64; 3]>,
    statuses: Vec<Status>,
}

fn compare(hw: &Hardware, c: &Cloud, at: &[(usize, usize)]) -> Comparison {
    let mut m = hw.untimed_model();
    let mut out = Comparison {
        angles: vec![],
        eigenvalues: vec![],
        statuses: vec![],
    };
    for &(r, col) in at {
        let h = window(c, r, col);
        let o = m.run(&h);
        out.statuses.push(o.status);
        let Some(re) = reference_normal(&to64(&h), Some(D_THR)) else {
            continue;
        };
        if o.status == Status::Ok {
            out.angles
                .push(angle_deg(o.normal().map(f64::from), re.normal));
            out.eigenvalues.push(re.eigenvalues);
        }
    }
    out
}

/// lambda2 / lambda3 > 10: the smallest eigenvalue is well separated (the library's one
/// definition).
fn well_posed(e: &[f64; 3]) -> bool {
    normal_rtl::reference::is_well_posed(normal_rtl::reference::eigen_ratio(e))
}

fn within(angles: &[f64], posed: &[bool], deg: f64) -> (usize, usize) {
    let n = posed.iter().filter(|&&p| p).count();
    let ok = angles
        .iter()
        .zip(posed)
        .filter(|(a, p)| **p && **a < deg)
        .count();
    (ok, n)
}

#[test]
fn whole_frame_in_trace_mode_follows_the_reference() {
    let c = capture();
    let hw = hardware(SigmaMode::Trace, -0.017);
    let start = std::time::Instant::now();
    let r = estimate_normals(&hw, &c, &CloudOptions::default(), &|_| {}).unwrap();
    let wall = start.elapsed().as_secs_f64();
    assert_eq!(r.len(), 640 * 480);

    // Statuses, against counts taken here from the points alone.
    let nan = c.points.iter().filter(|p| !finite(p)).count();
    let full = full_windows(&c);
    let on_border = |i: usize| {
        let (row, col) = (i / 640, i % 640);
        row == 0 || col == 0 || row == 479 || col == 639
    };
    let finite_border = (0..r.len())
        .filter(|&i| on_border(i) && finite(&c.points[i]))
        .count();
    let count = |s: PointStatus| r.iter().filter(|p| p.status == s).count();
    let ran = r.iter().filter(|p| p.status.ran_unit()).count();
    assert_eq!(count(PointStatus::InvalidPoint), nan);
    assert_eq!(count(PointStatus::Border), finite_border);
    assert_eq!(ran, full.len());
    assert_eq!(
        count(PointStatus::InvalidNeighbourhood),
        640 * 480 - nan - finite_border - full.len()
    );

    // The unit against the f64 reference of each window.
    let mut angles = Vec::new();
    let mut posed = Vec::new();
    let mut k_disagree = 0;
    for &(row, col) in &full {
        let p = &r[row * 640 + col];
        let re = reference_normal(&to64(&window(&c, row, col)), Some(D_THR));
        // The unit outputs no normal exactly where the reference keeps six points or
        // fewer (thesis 3.3 step 4).
        if (p.status == PointStatus::Unit(Status::TooFewPoints)) != re.is_none() {
            k_disagree += 1;
        }
        if let (true, Some(re)) = (p.status.has_normal(), re) {
            angles.push(angle_deg(p.normal.map(f64::from), re.normal));
            posed.push(well_posed(&re.eigenvalues));
        }
    }
    let (good, n_posed) = within(&angles, &posed, 1.0);
    let all_within = angles.iter().filter(|&&a| a < 1.0).count();
    let mut posed_angles: Vec<f64> = angles
        .iter()
        .zip(&posed)
        .filter(|(_, p)| **p)
        .map(|(a, _)| *a)
        .collect();
    let posed_median = median(&mut posed_angles);
    let all_median = median(&mut angles.clone());
    eprintln!(
        "capture0001, trace -0.017: {wall:.2} s; {} NaN, {} full windows, {} ok, {} \
         too_few_points, {} not_converged; {n_posed} of {} normals well posed ({:.2}%), \
         {:.2}% of those within 1 degree (median {posed_median:.4}), {:.2}% of all (median \
         {all_median:.4}); k disagreements {k_disagree}",
        nan,
        full.len(),
        count(PointStatus::Unit(Status::Ok)),
        count(PointStatus::Unit(Status::TooFewPoints)),
        count(PointStatus::Unit(Status::NotConverged)),
        angles.len(),
        100.0 * n_posed as f64 / angles.len() as f64,
        100.0 * good as f64 / n_posed as f64,
        100.0 * all_within as f64 / angles.len() as f64,
    );
    // Measured: 68302 of 241483 normals (28.28%) well posed, 99.86% of them within
    // 1 degree (median 0.0029); 90.37% of all normals within 1 degree (median 0.106).
    assert!(good as f64 >= 0.99 * n_posed as f64, "{good} of {n_posed}");
    assert_eq!(k_disagree, 0);
}

#[test]
fn thesis_constants_fail_on_the_real_frame() {
    let c = capture();
    let at = sample(&full_windows(&c), 1500);
    let thesis = compare(&hardware(SigmaMode::Fixed, 0.001), &c, &at);
    let mut a = thesis.angles.clone();
    let med = median(&mut a);
    let within1 = thesis.angles.iter().filter(|&&x| x < 1.0).count();
    // Why: sigma = 0.001 is far above every eigenvalue, so the eigenvalue nearest sigma
    // is the largest and the unit returns its eigenvector, a tangent of the surface.
    let largest_below = thesis
        .eigenvalues
        .iter()
        .filter(|e| e[2] < 0.001 / 10.0)
        .count();
    let mut tangent = Vec::new();
    let mut m = hardware(SigmaMode::Fixed, 0.001).untimed_model();
    for &(r, col) in &at {
        let h = window(&c, r, col);
        let o = m.run(&h);
        if o.status != Status::Ok || o.k != 9 {
            continue;
        }
        let p = to64(&h);
        let cen = p
            .iter()
            .fold(Vector3::zeros(), |s, q| s + Vector3::from(*q))
            / 9.0;
        let cov = p.iter().fold(Matrix3::zeros(), |s, q| {
            let d = Vector3::from(*q) - cen;
            s + d * d.transpose()
        }) / 9.0;
        let e = SymmetricEigen::new(cov);
        let big = e.eigenvalues.imax();
        let v = e.eigenvectors.column(big);
        tangent.push(angle_deg(o.normal().map(f64::from), [v[0], v[1], v[2]]));
    }
    let tangent_median = median(&mut tangent);
    eprintln!(
        "thesis constants on {} windows: {} ok normals, median {med:.3} degrees from the \
         reference, {within1} within 1 degree; largest eigenvalue below sigma / 10 in {} of \
         {}; median {tangent_median:.3} degrees from the largest eigenvector",
        at.len(),
        thesis.angles.len(),
        largest_below,
        thesis.eigenvalues.len()
    );
    // Measured: median 85.4 degrees, 2 of 1493 within 1 degree; the largest eigenvalue
    // below sigma / 10 in 1111 of 1493 windows; the normal a median 8.9 degrees from
    // the largest eigenvector (the iteration creeps towards it: all three eigenvalues of
    // (COV - sigma I)^-1 are near -1/sigma).
    assert!(med > 80.0, "median {med}");
    assert!(within1 * 100 < thesis.angles.len(), "{within1}");
    assert!(
        largest_below * 3 > thesis.eigenvalues.len() * 2,
        "{largest_below}"
    );
    assert!(tangent_median < 20.0, "{tangent_median}");
}

#[test]
fn a_positive_trace_ratio_can_pick_the_middle_eigenvector() {
    let c = capture();
    let at = sample(&full_windows(&c), 20_000);
    let neg = compare(&hardware(SigmaMode::Trace, -0.017), &c, &at);
    let pos = compare(&hardware(SigmaMode::Trace, 0.017), &c, &at);
    let posed = |cmp: &Comparison| cmp.eigenvalues.iter().map(well_posed).collect::<Vec<_>>();
    let (n_good, n_n) = within(&neg.angles, &posed(&neg), 1.0);
    let (p_good, p_n) = within(&pos.angles, &posed(&pos), 1.0);
    // Where +0.017 misses, sigma = 0.017 * trace lies nearer lambda_1 than lambda_0.
    let mut misses = 0;
    let mut nearer_middle = 0;
    for (a, e) in pos.angles.iter().zip(&pos.eigenvalues) {
        if well_posed(e) && *a >= 1.0 {
            misses += 1;
            let s = 0.017 * (e[0] + e[1] + e[2]);
            if (e[1] - s).abs() < (e[0] - s).abs() {
                nearer_middle += 1;
            }
        }
    }
    let nc = |cmp: &Comparison| {
        cmp.statuses
            .iter()
            .filter(|&&s| s == Status::NotConverged)
            .count()
    };
    eprintln!(
        "trace ratio on {} windows: -0.017 {n_good} of {n_n} well posed within 1 degree, {} \
         not converged; +0.017 {p_good} of {p_n}, {} not converged; {misses} misses, \
         {nearer_middle} with sigma nearer lambda_1",
        at.len(),
        nc(&neg),
        nc(&pos)
    );
    // Measured: -0.017 5648 of 5655 well posed within 1 degree; +0.017 5467 of 5650,
    // and all 183 misses with sigma nearer lambda_1.
    assert!(n_good as f64 >= 0.99 * n_n as f64);
    assert!(p_good < n_good);
    assert!(
        nearer_middle * 10 >= misses * 9,
        "{nearer_middle} of {misses}"
    );
}

/// The bunny's points and PCL's stored normals, through this crate's PCD reader.
fn bunny() -> (Cloud, Vec<[f32; 3]>) {
    let c = read_cloud(Path::new(BUNNY), &ReadOptions::default()).unwrap();
    let n = c.normals.clone().expect("bun0.pcd stores normals");
    (c, n)
}

fn dist2(a: [f32; 3], b: [f32; 3]) -> f64 {
    (0..3).map(|t| (a[t] as f64 - b[t] as f64).powi(2)).sum()
}

#[test]
fn bunny_neighbourhoods_through_the_cloud_path_match_pcl() {
    // data/README.md: PCL's NormalEstimation with the 10 nearest neighbours (the
    // point among them), flipped towards the viewpoint (0, 0, 0).
    let (c, stored) = bunny();
    assert_eq!((c.len(), c.organized), (397, false));
    let knn = Knn::new(&c.points);
    let mut worst = 0.0f64;
    for (i, s) in stored.iter().enumerate() {
        let hood = knn.neighbourhood(&c.points, i, 10).unwrap();
        assert_eq!(hood[0], i);
        // The same set as sorting every point by distance.
        let mut brute: Vec<usize> = (0..c.len()).collect();
        brute.sort_by(|&a, &b| {
            dist2(c.points[a], c.points[i]).total_cmp(&dist2(c.points[b], c.points[i]))
        });
        let (mut a, mut b) = (hood.clone(), brute[..10].to_vec());
        a.sort();
        b.sort();
        assert_eq!(a, b, "point {i}");
        let pts: Vec<[f32; 3]> = hood.iter().map(|&j| c.points[j]).collect();
        let re = reference_normal_unfiltered(&to64(&pts)).unwrap();
        let n = re.normal.map(|v| v as f32);
        let n = orient_towards(n, c.points[i], [0.0; 3]);
        let dot: f64 = (0..3).map(|t| n[t] as f64 * s[t] as f64).sum();
        assert!(dot > 0.0, "point {i} faces away from PCL's normal");
        let a = angle_deg(n.map(f64::from), s.map(f64::from));
        worst = worst.max(a);
    }
    eprintln!("bunny, 10 neighbours: worst angle to PCL {worst:.4} degrees");
    assert!(worst < 0.1, "{worst}");
}

#[test]
fn bunny_through_the_unit_faces_the_viewpoint() {
    // The unorganized path: each point at the centre and its 8 nearest in the ring.
    let (c, _) = bunny();
    let hw = hardware(SigmaMode::Trace, -0.017);
    let opts = CloudOptions {
        orient: Some([0.0; 3]),
        ..CloudOptions::default()
    };
    let r = estimate_normals(&hw, &c, &opts, &|_| {}).unwrap();
    let knn = Knn::new(&c.points);
    let (mut good, mut posed) = (0, 0);
    for (i, p) in r.iter().enumerate() {
        assert!(p.status.ran_unit(), "point {i}: {}", p.status);
        if !p.status.has_normal() {
            continue;
        }
        let q = c.points[i];
        let facing: f64 = (0..3).map(|t| -(p.normal[t] as f64) * q[t] as f64).sum();
        assert!(facing >= 0.0, "point {i} faces away from (0, 0, 0)");
        let hood: Vec<[f32; 3]> = knn
            .neighbourhood(&c.points, i, 9)
            .unwrap()
            .iter()
            .map(|&j| c.points[j])
            .collect();
        let re = reference_normal(&to64(&hood), Some(D_THR)).unwrap();
        if well_posed(&re.eigenvalues) {
            posed += 1;
            if angle_deg(p.normal.map(f64::from), re.normal) < 1.0 {
                good += 1;
            }
        }
    }
    eprintln!("bunny, 9 neighbours through the unit: {good} of {posed} well posed within 1 degree");
    assert!(posed > 100);
    assert!(good as f64 >= 0.99 * posed as f64, "{good} of {posed}");
}
