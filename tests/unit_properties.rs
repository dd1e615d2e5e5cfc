//! Properties of the unit (proptest): determinism, invariance, and no panics.

use normal_rtl::generate::{Kind, SplitMix64, neighbourhood};
use normal_rtl::reference::angle_deg;
use normal_rtl::unit::{
    Config, Hardware, RomCoordinates, SigmaMode, StartVector, Status, StopRule,
};
use proptest::prelude::*;

fn rotate(p: [f32; 3], axis: [f64; 3], angle: f64) -> [f32; 3] {
    // Rodrigues' rotation, in f64.
    let (s, c) = angle.sin_cos();
    let v = p.map(|x| x as f64);
    let k = axis;
    let kv = [
        k[1] * v[2] - k[2] * v[1],
        k[2] * v[0] - k[0] * v[2],
        k[0] * v[1] - k[1] * v[0],
    ];
    let kd = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    std::array::from_fn(|i| (v[i] * c + kv[i] * s + k[i] * kd * (1.0 - c)) as f32)
}

fn rot_vec(v: [f64; 3], axis: [f64; 3], angle: f64) -> [f64; 3] {
    rotate(v.map(|x| x as f32), axis, angle).map(|x| x as f64)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, max_global_rejects: 4096, ..ProptestConfig::default() })]

    /// Translating a well-conditioned neighbourhood by up to 10 m, or rotating it, changes
    /// the normal by less than 0.1 degree (up to sign).
    #[test]
    fn translation_and_rotation_move_the_normal_with_the_points(seed in any::<u64>(), t in proptest::array::uniform3(-10.0f64..10.0), angle in -std::f64::consts::PI..std::f64::consts::PI) {
        let hw = Hardware::new(&Config::default()).unwrap();
        let mut rng = SplitMix64(seed);
        let g = neighbourhood(Kind::Plane, &mut rng);
        let base = hw.untimed(&g.points);
        let n0 = base.normal().map(|v| v as f64);
        let moved = g.points.map(|p| [p[0] + t[0] as f32, p[1] + t[1] as f32, p[2] + t[2] as f32]);
        let n1 = hw.untimed(&moved).normal().map(|v| v as f64);
        prop_assert!(angle_deg(n0, n1) < 0.1, "translation: {}", angle_deg(n0, n1));
        let axis = rng.direction();
        let turned = g.points.map(|p| rotate(p, axis, angle));
        // The inverse iteration starts from EV0 = (1, 1, 1): a plane whose normal is
        // (nearly) perpendicular to it is ill-conditioned for this unit (its start vector
        // already lies in the plane's eigenspace; tests/unit_degenerate.rs shows it), so
        // "well-conditioned" here also means a normal at least 3 degrees off that plane.
        let ev0 = [1.0 / 3f64.sqrt(); 3];
        let off_ev0_plane = |n: [f64; 3]| 90.0 - angle_deg(n, ev0) > 3.0;
        prop_assume!(off_ev0_plane(g.plane_normal) && off_ev0_plane(rot_vec(g.plane_normal, axis, angle)));
        let n2 = hw.untimed(&turned).normal().map(|v| v as f64);
        let expect = rot_vec(n0, axis, angle);
        prop_assert!(angle_deg(expect, n2) < 0.1, "rotation: {}", angle_deg(expect, n2));
    }

    /// With the data start vector (the inverse's column of largest diagonal entry) the
    /// rotation property holds for every orientation, with no band excluded: a random
    /// rotation, and one that turns the normal into the band the fixed start (1, 1, 1)
    /// misses (within 3 degrees of perpendicular to it, `tests/unit_degenerate.rs`).
    #[test]
    fn with_the_data_start_rotation_moves_the_normal_everywhere(seed in any::<u64>(), angle in -std::f64::consts::PI..std::f64::consts::PI, phi in 0.0f64..std::f64::consts::TAU, tilt in -3.0f64..3.0) {
        let mut c = Config::default();
        c.params.start_vector = StartVector::Data;
        let hw = Hardware::new(&c).unwrap();
        let mut rng = SplitMix64(seed);
        let g = neighbourhood(Kind::Plane, &mut rng);
        let n0 = hw.untimed(&g.points).normal().map(|v| v as f64);
        let axis = rng.direction();
        // Into the band: a target normal `tilt` degrees off the plane perpendicular to
        // (1, 1, 1), reached by the rotation about n0 x target.
        let (u, v) = ([1.0 / 2f64.sqrt(), -1.0 / 2f64.sqrt(), 0.0], [1.0 / 6f64.sqrt(), 1.0 / 6f64.sqrt(), -2.0 / 6f64.sqrt()]);
        let (t, e) = (tilt.to_radians(), 1.0 / 3f64.sqrt());
        let target: [f64; 3] = std::array::from_fn(|i| t.cos() * (phi.cos() * u[i] + phi.sin() * v[i]) + t.sin() * e);
        let p = g.plane_normal;
        let cr = [p[1] * target[2] - p[2] * target[1], p[2] * target[0] - p[0] * target[2], p[0] * target[1] - p[1] * target[0]];
        let len = (cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]).sqrt();
        let dot = p[0] * target[0] + p[1] * target[1] + p[2] * target[2];
        let mut rotations = vec![(axis, angle)];
        if len > 1e-9 {
            rotations.push((cr.map(|x| x / len), len.atan2(dot)));
        }
        for (axis, angle) in rotations {
            let turned = g.points.map(|p| rotate(p, axis, angle));
            let out = hw.untimed(&turned);
            prop_assert_eq!(out.status, Status::Ok);
            let n2 = out.normal().map(|v| v as f64);
            let expect = rot_vec(n0, axis, angle);
            let a = angle_deg(expect, n2);
            prop_assert!(a.min(180.0 - a) < 0.1, "rotation: {} deg", a);
        }
    }

    /// The untimed model never panics, whatever the 27 coordinates, the parameters
    /// (zero, negative, NaN and infinite thresholds included) and the options, and its
    /// cycle count stays within L(9, N_MAX).
    #[test]
    fn untimed_model_never_panics(words in proptest::collection::vec(any::<u32>(), 27),
                                  d_thr in prop_oneof![Just(f64::NAN), Just(0.0), Just(-0.3), Just(f64::INFINITY), -1e3f64..0.0, 1e-6f64..1e3, 1e-6f64..1e3],
                                  sigma in prop_oneof![Just(f64::NAN), Just(0.0), Just(-1.0), -1e3f64..1e3],
                                  delta in prop_oneof![Just(f64::NAN), Just(0.0), Just(-0.005), 0.0f64..1.0],
                                  n_max in 1u32..=256, trace in any::<bool>(), absolute in any::<bool>(),
                                  relative in any::<bool>(), data in any::<bool>()) {
        let mut c = Config::default();
        c.params.d_thr = d_thr;
        c.params.sigma = sigma;
        c.params.delta = delta;
        c.params.n_max = n_max;
        c.params.sigma_mode = if trace { SigmaMode::Trace } else { SigmaMode::Fixed };
        c.params.stop_rule = if absolute { StopRule::Absolute } else { StopRule::Relative };
        c.params.rom_coordinates = if relative { RomCoordinates::Relative } else { RomCoordinates::Absolute };
        c.params.start_vector = if data { StartVector::Data } else { StartVector::Fixed };
        // Only d_THR^2 reaches the hardware: a d_THR that is not positive is refused
        // rather than silently taken as its magnitude; with relative coordinates, so is a
        // threshold without a power-of-two scale (infinite). Refused, not a panic.
        let hw = match Hardware::new(&c) {
            Ok(hw) => hw,
            Err(e) => {
                prop_assert!(d_thr.is_nan() || d_thr <= 0.0 || relative, "{e}");
                prop_assert!(e.to_string().contains("d_THR"), "{e}");
                return Ok(());
            }
        };
        prop_assert!(d_thr > 0.0);
        let mut roms = [[0u32; 9]; 3];
        for (i, w) in words.iter().enumerate() {
            roms[i / 9][i % 9] = *w;
        }
        let o = hw.untimed_model().run_roms(roms);
        prop_assert!(o.cycles.total <= hw.latency().cycles(9, n_max));
        prop_assert!(o.iterations <= n_max);
    }
}

/// The same input gives the same bits and cycles, on one thread or many.
#[test]
fn determinism_across_threads() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut rng = SplitMix64(99);
    let hoods: Vec<_> = (0..2000)
        .map(|i| neighbourhood(Kind::ALL[i % 4], &mut rng).points)
        .collect();
    let mut m = hw.untimed_model();
    let serial: Vec<_> = hoods.iter().map(|h| m.run(h)).collect();
    let again: Vec<_> = hoods.iter().map(|h| m.run(h)).collect();
    assert_eq!(serial, again);
    let chunks: Vec<Vec<_>> = std::thread::scope(|s| {
        let handles: Vec<_> = hoods
            .chunks(500)
            .map(|c| {
                let hw = &hw;
                s.spawn(move || {
                    let mut u = hw.unit();
                    c.iter()
                        .map(|h| {
                            u.load_points(h);
                            u.run(1 << 24).unwrap()
                        })
                        .collect()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let parallel: Vec<_> = chunks.into_iter().flatten().collect();
    assert_eq!(serial, parallel);
}
