//! An exactly planar neighbourhood is well posed: its f64 smallest eigenvalue is a
//! rounding residue (often negative), which must not make the cloud summary's well-posed
//! set empty and its median NaN.

use normal_rtl::cloud::{CloudOptions, Summary, estimate_normals};
use normal_rtl::io::cloud::Cloud;
use normal_rtl::unit::{Config, Hardware, SigmaMode};

/// A 6 x 6 organized grid, 4 cm apart, on the plane z = 1.5 + a x + b y.
fn tilted_plane(a: f32, b: f32) -> Cloud {
    let mut pts = Vec::new();
    for i in 0..6 {
        for j in 0..6 {
            let (x, y) = (0.04 * j as f32 - 0.1, 0.04 * i as f32 + 0.3);
            pts.push([x, y, 1.5 + a * x + b * y]);
        }
    }
    Cloud::organized(pts, 6).unwrap()
}

#[test]
fn exactly_planar_neighbourhoods_are_well_posed() {
    let mut c = Config::default();
    c.params.sigma_mode = SigmaMode::Trace;
    c.params.sigma = -0.017;
    let hw = Hardware::new(&c).unwrap();
    let mut negative_residues = 0;
    for t in 0..12 {
        let (a, b) = (0.07 * t as f32, 0.3 - 0.05 * t as f32);
        let cloud = tilted_plane(a, b);
        for i in 0..cloud.len() {
            let Ok(h) = normal_rtl::cloud::Neighbourhoods::new(&cloud).get(i) else {
                continue;
            };
            let r = hw.reference(&h).unwrap();
            if r.eigenvalues[0] <= 0.0 {
                negative_residues += 1;
            }
            assert!(r.well_posed(), "tilt {a} {b}: {:?}", r.eigenvalues);
        }
        let res = estimate_normals(&hw, &cloud, &CloudOptions::default(), &|_| {}).unwrap();
        let s = Summary::of(&res);
        let r = s.reference.unwrap();
        assert_eq!(r.compared, 16);
        assert_eq!(r.well_posed, r.compared, "tilt {a} {b}");
        assert!(r.well_posed_median_deg.is_finite());
        assert!(!s.to_string().contains("NaN"), "{s}");
        assert!(s.to_string().contains("lambda2 / lambda3 > 10"), "{s}");
    }
    // The set must contain what the fix is about: residues at or below zero.
    assert!(negative_residues > 0);
}
