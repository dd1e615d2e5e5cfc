//! Checks of the thesis data (5.2 neighbourhoods, reconstructed 3.4 surface) and of the
//! f64 reference on them.

use normal_rtl::reference::{angle_deg, reference_normal};
use normal_rtl::thesis::{D_THR, SIZE, SPACING, Zone, neighbourhood, regions, surface, zone};

fn widen(points: &[[f32; 3]]) -> Vec<[f64; 3]> {
    points.iter().map(|p| p.map(f64::from)).collect()
}

/// Points passing the distance test as the unit does it: squared distance to the centroid
/// of all 9 points, strictly below d_THR^2 (thesis 3.3 step 3, 4.3.3.2).
fn kept(points: &[[f32; 3]; 9]) -> usize {
    let p = widen(points);
    let c: [f64; 3] = std::array::from_fn(|t| p.iter().map(|q| q[t]).sum::<f64>() / 9.0);
    p.iter()
        .filter(|q| (0..3).map(|t| (q[t] - c[t]).powi(2)).sum::<f64>() < D_THR * D_THR)
        .count()
}

#[test]
fn regions_are_the_printed_tables() {
    let r = regions();
    let ids: Vec<_> = r.iter().map(|r| r.id).collect();
    assert_eq!(
        ids,
        [
            "1 clear blue",
            "2 dark green (as printed)",
            "2 dark green (as the text says, z = 0)",
            "3 clear green",
            "4 purple"
        ]
    );
    let centres: Vec<_> = r.iter().map(|r| r.grid_centre()).collect();
    assert_eq!(centres, [(1, 1), (20, 12), (20, 12), (18, 1), (18, 20)]);
    // Region 3 prints 3.958 for its last row, not 3.9583.
    assert_eq!(r[3].points[6], [3.958, 0.0, 0.3864]);
    assert_eq!(r[4].points[8], [3.958, 4.375, 0.1818]);
    assert_eq!(r[1].points[0][2], 0.5);
    assert_eq!(r[2].points[0][2], 0.0);
}

#[test]
fn surface_formulas() {
    let s = surface();
    assert_eq!(s.len(), SIZE * SIZE);
    for i in 0..SIZE {
        for j in 0..SIZE {
            let p = s[i * SIZE + j];
            assert_eq!(p[0], (i as f64 * SPACING) as f32);
            assert_eq!(p[1], (j as f64 * SPACING) as f32);
            let z = f64::from(p[2]);
            match zone(i, j) {
                Zone::ClearBlue => assert_eq!(z, 0.5),
                Zone::DarkGreen => assert_eq!(z, 0.0),
                Zone::ClearGreen => assert!((0.25..=0.5).contains(&z) && i >= 14),
                Zone::Purple => assert!((0.0..=0.3).contains(&z) && i >= 11),
            }
        }
    }
    // The ramps leave their plains without a step.
    assert_eq!(Zone::ClearGreen.z(14), 0.5);
    assert_eq!(Zone::Purple.z(11), 0.0);
}

#[test]
fn printed_regions_sit_on_the_surface() {
    let s = surface();
    for r in regions() {
        let (i, j) = r.grid_centre();
        let block = neighbourhood(&s, SIZE, i, j);
        for (n, (p, q)) in r.points.iter().zip(block.iter()).enumerate() {
            for t in 0..3 {
                let d = (p[t] - q[t]).abs();
                if r.id == "2 dark green (as printed)" && t == 2 {
                    // The table's z = 0.5 contradicts the text and the dark green plain.
                    assert_eq!((p[t], q[t]), (0.5, 0.0));
                } else {
                    // Printed to 4 decimals (3 for 3.958).
                    assert!(
                        d < 6e-4,
                        "{} point {n} axis {t}: {} vs {}",
                        r.id,
                        p[t],
                        q[t]
                    );
                }
            }
        }
    }
}

#[test]
fn regions_keep_all_points() {
    let s = surface();
    for r in regions() {
        assert_eq!(kept(&r.points), 9, "{}", r.id);
        let (i, j) = r.grid_centre();
        assert_eq!(kept(&neighbourhood(&s, SIZE, i, j)), 9, "{}", r.id);
    }
}

#[test]
fn borders_reject_and_zones_accept() {
    let s = surface();
    let mut rejected_blue_green = 0;
    let mut rejected_green_purple = 0;
    for i in 1..SIZE - 1 {
        for j in 1..SIZE - 1 {
            let block = neighbourhood(&s, SIZE, i, j);
            let zones: Vec<Zone> = (0..9).map(|n| zone(i + n / 3 - 1, j + n % 3 - 1)).collect();
            let k = kept(&block);
            let r = reference_normal(&widen(&block), Some(D_THR));
            assert_eq!(r.is_some(), k >= 7, "({i}, {j})");
            if let Some(r) = r {
                assert_eq!(r.k, k);
            }
            if zones.iter().all(|&z| z == zones[0]) {
                // Inside one zone every point passes (corners at 0.2946 m < 0.3 m).
                assert_eq!(k, 9, "({i}, {j}) inside {:?}", zones[0]);
            }
            let has = |z| zones.contains(&z);
            if j == 9 || j == 10 {
                // The high side / low side step along columns 9 | 10.
                assert!(k <= 6, "({i}, {j}) keeps {k}");
            }
            if has(Zone::ClearBlue) && has(Zone::DarkGreen) {
                assert!(k <= 6, "({i}, {j}) keeps {k}");
                rejected_blue_green += 1;
            }
            if has(Zone::ClearGreen) && has(Zone::Purple) {
                assert!(k <= 6, "({i}, {j}) keeps {k}");
                rejected_green_purple += 1;
            }
        }
    }
    // Centres at columns 9 and 10 of rows 1-11 (blue/dark green, row 11 reaching up
    // to row 10) and of rows 13-19 (green/purple, rows 13 and 19 reaching across).
    assert_eq!(rejected_blue_green, 2 * 11);
    assert_eq!(rejected_green_purple, 2 * 7);
}

#[test]
fn reference_matches_published_normals() {
    // Geometry: the ramps change z by 0.25/11 m per row while x grows by 5/24 m, a slope
    // of (0.25/11) / (5/24) = 6/55 along x and none along y. Purple rises with x, so its
    // plane z = 6/55 x + c has the normal (-6/55, 0, 1) / sqrt(1 + (6/55)^2)
    // = (-0.108446, 0, 0.994102), the published (-0.1084, 0, 0.9941). Clear green falls
    // with x: (6/55, 0, 1) / ..., published with the opposite sign (-0.1084, 0, -0.9941),
    // the same direction. The plains give (0, 0, 1).
    let s6 = 6.0 / 55.0;
    let h = (1.0f64 + s6 * s6).sqrt();
    let flat = [0.0, 0.0, 1.0];
    let expected = [
        flat,
        flat,
        flat,
        [s6 / h, 0.0, 1.0 / h],
        [-s6 / h, 0.0, 1.0 / h],
    ];
    for (r, e) in regions().iter().zip(expected) {
        let got = reference_normal(&widen(&r.points), Some(D_THR)).unwrap();
        assert_eq!(got.k, 9);
        let pub_len = r.published.iter().map(|v| v * v).sum::<f64>().sqrt();
        let published = r.published.map(|v| v / pub_len);
        let to_pub = angle_deg(got.normal, published);
        let to_geom = angle_deg(got.normal, e);
        assert!(to_pub < 0.1, "{}: {to_pub} degrees from published", r.id);
        assert!(to_geom < 0.01, "{}: {to_geom} degrees from geometry", r.id);
        // Component-wise, after matching the published sign.
        let dot: f64 = (0..3).map(|t| got.normal[t] * published[t]).sum();
        let signed = if dot < 0.0 {
            got.normal.map(|v| -v)
        } else {
            got.normal
        };
        for t in 0..3 {
            assert!(
                (signed[t] - published[t]).abs() < 1e-3,
                "{}: {signed:?} vs {published:?}",
                r.id
            );
        }
        eprintln!(
            "{}: {:?}, {to_pub:.2e} deg from published, {to_geom:.2e} from geometry",
            r.id, got.normal
        );
    }
}
