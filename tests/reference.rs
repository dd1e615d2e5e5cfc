//! Checks of the f64 reference (thesis 3.2.2, 3.3) against exact planes and against the
//! Stanford bunny normals that PCL stores in `bun0.pcd`.

use normal_rtl::reference::{angle_deg, reference_normal, reference_normal_unfiltered};
use proptest::prelude::*;

struct Pcd {
    xyz: Vec<[f64; 3]>,
    normal: Vec<[f64; 3]>,
    curvature: Vec<f64>,
}

/// Reads the ASCII `bun0.pcd` (fields x y z normal_x normal_y normal_z curvature).
/// PCL holds these as f32, so the values go through f32 before widening.
fn read_bunny() -> Pcd {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/bun0.pcd");
    let text = std::fs::read_to_string(path).expect("read bun0.pcd");
    let mut lines = text.lines();
    let mut points = None;
    for l in lines.by_ref() {
        let mut w = l.split_whitespace();
        match w.next() {
            Some("FIELDS") => assert_eq!(
                w.collect::<Vec<_>>().join(" "),
                "x y z normal_x normal_y normal_z curvature"
            ),
            Some("POINTS") => points = Some(w.next().unwrap().parse::<usize>().unwrap()),
            Some("DATA") => {
                assert_eq!(w.next(), Some("ascii"));
                break;
            }
            _ => {}
        }
    }
    let mut pcd = Pcd {
        xyz: vec![],
        normal: vec![],
        curvature: vec![],
    };
    for l in lines.filter(|l| !l.trim().is_empty()) {
        let v: Vec<f64> = l
            .split_whitespace()
            .map(|t| f64::from(t.parse::<f32>().unwrap()))
            .collect();
        assert_eq!(v.len(), 7);
        pcd.xyz.push([v[0], v[1], v[2]]);
        pcd.normal.push([v[3], v[4], v[5]]);
        pcd.curvature.push(v[6]);
    }
    assert_eq!(Some(pcd.xyz.len()), points);
    pcd
}

fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|t| (a[t] - b[t]).powi(2)).sum()
}

#[test]
fn bunny_whole_cloud_matches_pcl() {
    // PCL's own figures, test/features/test_normal_estimation.cpp: all 397 points of
    // bun0.pcd as one neighbourhood give +/-(0.035592, 0.369596, 0.928511) and a
    // curvature of 0.0693136, each checked there within 1e-4.
    let bunny = read_bunny();
    assert_eq!(bunny.xyz.len(), 397);
    let r = reference_normal_unfiltered(&bunny.xyz).unwrap();
    assert_eq!(r.k, 397);
    let expected = [0.035592, 0.369596, 0.928511];
    // The sign convention (largest component positive) makes z positive here.
    for t in 0..3 {
        assert!(
            (r.normal[t] - expected[t]).abs() < 1e-4,
            "{:?} vs {expected:?}",
            r.normal
        );
    }
    assert!((r.curvature - 0.0693136).abs() < 1e-4, "{}", r.curvature);
    eprintln!(
        "bunny whole cloud: {:?}, curvature {}",
        r.normal, r.curvature
    );
}

#[test]
fn bunny_ten_neighbours_match_stored_normals() {
    // bun0.pcd's normals come from PCL's NormalEstimation with the 10 nearest neighbours
    // (the query point among them), flipped towards the viewpoint (0, 0, 0).
    let bunny = read_bunny();
    let n = bunny.xyz.len();
    let mut max_angle = 0.0f64;
    let mut max_rel_curv = 0.0f64;
    let mut max_abs_curv = 0.0f64;
    // Stored curvature per distinct neighbour set: (min, max).
    let mut stored_by_set = std::collections::HashMap::<Vec<usize>, (f64, f64)>::new();
    for p in 0..n {
        let mut idx: Vec<usize> = (0..n).collect();
        idx.sort_by(|&a, &b| {
            dist2(bunny.xyz[a], bunny.xyz[p]).total_cmp(&dist2(bunny.xyz[b], bunny.xyz[p]))
        });
        let nb: Vec<[f64; 3]> = idx[..10].iter().map(|&q| bunny.xyz[q]).collect();
        assert_eq!(idx[0], p);
        let r = reference_normal_unfiltered(&nb).unwrap();

        // Orientation towards the viewpoint: n . (vp - p) > 0 with vp = 0.
        let q = bunny.xyz[p];
        let facing = -(0..3).map(|t| r.normal[t] * q[t]).sum::<f64>();
        let oriented = if facing < 0.0 {
            r.normal.map(|v| -v)
        } else {
            r.normal
        };
        let stored = bunny.normal[p];
        let stored_dot: f64 = (0..3).map(|t| oriented[t] * stored[t]).sum();
        assert!(stored_dot > 0.0, "point {p}: orientation differs");
        let angle = angle_deg(oriented, stored);
        assert!(angle < 0.1, "point {p}: {angle} degrees");
        max_angle = max_angle.max(angle);

        let c = bunny.curvature[p];
        max_abs_curv = max_abs_curv.max((r.curvature - c).abs());
        max_rel_curv = max_rel_curv.max((r.curvature - c).abs() / c);
        let mut set = idx[..10].to_vec();
        set.sort_unstable();
        let e = stored_by_set.entry(set).or_insert((c, c));
        *e = (e.0.min(c), e.1.max(c));
    }
    // PCL computed the stored curvatures in f32, and they carry that noise: points whose
    // 10 nearest neighbours are the same set (e.g. 392 to 396) store curvatures that
    // differ by several 1e-3 relative, where the f64 reference gives one value.
    let stored_spread = stored_by_set
        .values()
        .map(|&(lo, hi)| (hi - lo) / lo)
        .fold(0.0f64, f64::max);
    eprintln!(
        "bunny k=10: max angle {max_angle:.3e} deg, curvature max abs {max_abs_curv:.3e}, \
         max rel {max_rel_curv:.3e}; stored spread over identical neighbourhoods \
         {stored_spread:.3e} rel"
    );
    assert!(stored_spread > 1e-3, "{stored_spread}");
    // Measured: 0.0175 degrees, 8.1e-5 absolute, 5.7e-3 relative.
    assert!(max_angle < 0.03, "{max_angle}");
    assert!(max_abs_curv < 1.5e-4, "{max_abs_curv}");
    assert!(max_rel_curv < 1e-2, "{max_rel_curv}");
}

/// A well-conditioned sample of a plane: a 5 x 5 grid of in-plane offsets, scaled,
/// rotated and shifted, plus noise far below the 1e-6 degree tolerance.
fn plane_points(
    normal: [f64; 3],
    origin: [f64; 3],
    scale: f64,
    spin: f64,
    noise: &[f64],
) -> Vec<[f64; 3]> {
    let n = nalgebra::Vector3::from(normal).normalize();
    let helper = if n.x.abs() < 0.9 {
        nalgebra::Vector3::x()
    } else {
        nalgebra::Vector3::y()
    };
    let a0 = n.cross(&helper).normalize();
    let b0 = n.cross(&a0);
    let (s, c) = spin.sin_cos();
    let a = a0 * c + b0 * s;
    let b = b0 * c - a0 * s;
    let o = nalgebra::Vector3::from(origin);
    let mut pts = Vec::new();
    for u in -2..=2 {
        for v in -2..=2 {
            let e = noise[pts.len()];
            let p = o + (a * f64::from(u) + b * f64::from(v)) * scale + n * e;
            pts.push([p.x, p.y, p.z]);
        }
    }
    pts
}

proptest! {
    // Regressions go next to this file; the default location needs a lib.rs beside it.
    #![proptest_config(ProptestConfig {
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions"),
        )),
        ..ProptestConfig::default()
    })]
    #[test]
    fn random_planes(
        normal in prop::array::uniform3(-1.0f64..1.0)
            .prop_filter("non-degenerate", |v| v.iter().map(|x| x * x).sum::<f64>() > 0.01),
        origin in prop::array::uniform3(-100.0f64..100.0),
        scale in 0.01f64..10.0,
        spin in 0.0f64..std::f64::consts::TAU,
        noise in prop::collection::vec(-1e-12f64..1e-12, 25),
    ) {
        let pts = plane_points(normal, origin, scale, spin, &noise);
        for d_thr in [None, Some(1e9)] {
            let r = reference_normal(&pts, d_thr).unwrap();
            prop_assert_eq!(r.k, 25);
            let angle = angle_deg(r.normal, normal);
            prop_assert!(angle < 1e-6, "angle {} deg", angle);
            let len: f64 = r.normal.iter().map(|v| v * v).sum::<f64>().sqrt();
            prop_assert!((len - 1.0).abs() < 1e-12);
            let big = r.normal.iter().copied().fold(0.0f64, |m, v| if v.abs() > m.abs() { v } else { m });
            prop_assert!(big > 0.0);
            // Noise of 1e-12 on a spread of at least 0.01 gives at most 1e-20; the rest is
            // the eigen solver's rounding, about f64::EPSILON relative to the trace.
            prop_assert!(r.curvature < 1e-14, "curvature {}", r.curvature);
        }
    }
}
