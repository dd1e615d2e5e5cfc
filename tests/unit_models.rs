//! The cycle-accurate and the untimed model agree bit for bit and cycle for cycle, and
//! both agree with the f64 reference.

use normal_rtl::generate::{Kind, SplitMix64, neighbourhood};
use normal_rtl::reference::{angle_deg, reference_normal};
use normal_rtl::unit::{Config, Hardware, Latencies, Status};
use proptest::prelude::*;

#[test]
fn ten_thousand_random_neighbourhoods_agree_bit_for_bit() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let l = hw.latency();
    let mut unit = hw.unit();
    let mut model = hw.untimed_model();
    let mut rng = SplitMix64(0x5eed);
    let mut by_status = std::collections::BTreeMap::new();
    for i in 0..10_000 {
        let kind = Kind::ALL[i % 4];
        let g = neighbourhood(kind, &mut rng);
        unit.load_points(&g.points);
        let c = unit.run(2_000_000).unwrap();
        let u = model.run(&g.points);
        assert_eq!(c, u, "neighbourhood {i} ({kind:?}): {:?}", g.points);
        assert_eq!(c.cycles.total, l.cycles(c.k, c.iterations));
        *by_status.entry(c.status).or_insert(0) += 1;
    }
    println!("10000 neighbourhoods, identical in both models: {by_status:?}");
    // The generators must exercise both the normal path and the too-few-points path.
    assert!(by_status.get(&Status::Ok).copied().unwrap_or(0) > 5000);
    assert!(by_status.get(&Status::TooFewPoints).copied().unwrap_or(0) > 100);
}

#[test]
fn models_agree_with_other_latencies() {
    let c = Config {
        latencies: Latencies {
            sub: 4,
            overrides: vec![("DIV4_3".into(), 31), ("ADDx".into(), 1)],
            ..normal_rtl::generate::other_latencies()
        },
        ..Config::default()
    };
    let hw = Hardware::new(&c).unwrap();
    let mut rng = SplitMix64(7);
    for _ in 0..300 {
        let g = neighbourhood(Kind::NoisyPlane, &mut rng);
        let mut u = hw.unit();
        u.load_points(&g.points);
        let out = u.run(2_000_000).unwrap();
        assert_eq!(out, hw.untimed(&g.points));
        assert_eq!(out.cycles.total, hw.latency().cycles(out.k, out.iterations));
    }
    // The centroid with these latencies: C_ADD waits for the slowest of ADDx (1), ADDy and
    // ADDz (3), so S0 + 9 x (1 + (3 + 1) + 1) + C_FETCH + C_MUL_SETUP + (5 + 1) + C_STORE.
    assert_eq!(hw.latency().centroid, 1 + 9 * (1 + 4 + 1) + 1 + 1 + 6 + 1);
}

/// Well-conditioned planes (all nine points inside d_THR, in-plane spacing 0.14..0.2 m so
/// that sigma = 0.001 is far below the in-plane eigenvalues): the unit's normal is within
/// 0.05 degrees of the f64 reference.
#[test]
fn unit_matches_the_f64_reference_on_planes() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut model = hw.untimed_model();
    let mut rng = SplitMix64(42);
    let mut worst = 0f64;
    for kind in [Kind::Plane, Kind::NoisyPlane] {
        for _ in 0..2000 {
            let g = neighbourhood(kind, &mut rng);
            let o = model.run(&g.points);
            assert_eq!(o.status, Status::Ok);
            let pts: Vec<[f64; 3]> = g.points.iter().map(|p| p.map(|v| v as f64)).collect();
            let r = reference_normal(&pts, Some(0.3)).unwrap();
            assert_eq!(r.k as u32, o.k);
            let a = angle_deg(o.normal().map(|v| v as f64), r.normal);
            worst = worst.max(a);
        }
    }
    println!("worst angle to the f64 reference: {worst:.5} deg");
    assert!(worst < 0.05, "{worst}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// Arbitrary bit patterns for the 27 coordinates, NaNs and infinities included.
    #[test]
    fn models_agree_on_arbitrary_bits(words in proptest::collection::vec(any::<u32>(), 27)) {
        let hw = Hardware::new(&Config::default()).unwrap();
        let mut roms = [[0u32; 9]; 3];
        for (i, w) in words.iter().enumerate() {
            roms[i / 9][i % 9] = *w;
        }
        let mut u = hw.unit();
        u.load_roms(roms[0], roms[1], roms[2]);
        let bound = hw.latency().cycles(9, 256);
        let c = u.run(bound).unwrap();
        let m = hw.untimed_model().run_roms(roms);
        prop_assert_eq!(c, m);
        prop_assert!(c.cycles.total <= bound);
    }
}

/// The IP-core operations the unit performs: a setup that depends only on how many points
/// pass the distance test (their products alone enter the sums), then the same operations
/// in every iteration, among them the two square roots (the estimate's norm and the
/// residual's, 4.3.3.5) and the three divisions of the normalisation (DIVx); a
/// neighbourhood with too few points stops after the setup.
#[test]
fn operations_are_a_setup_by_points_inside_plus_the_same_per_iteration() {
    use normal_rtl::arith::OpKind;
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut model = hw.untimed_model();
    let mut rng = SplitMix64(77);
    // (k, iterations) -> operations by kind.
    let mut seen = std::collections::BTreeMap::new();
    for i in 0..2000 {
        let g = neighbourhood(Kind::ALL[i % 4], &mut rng);
        let out = model.run(&g.points);
        let ops = model.operations(&g.points);
        let first = *seen.entry((out.k, out.iterations)).or_insert(ops);
        assert_eq!(first, ops, "k {} iterations {}", out.k, out.iterations);
    }
    let nine: Vec<_> = seen.iter().filter(|((k, _), _)| *k == 9).collect();
    assert!(
        nine.len() >= 3,
        "too few distinct iteration counts: {seen:?}"
    );
    let (&(_, n0), o0) = nine[0];
    let (&(_, n1), o1) = nine[1];
    let per: Vec<u64> = (0..8)
        .map(|k| (o1[k] - o0[k]) / u64::from(n1 - n0))
        .collect();
    for &(&(k, n), o) in &seen
        .iter()
        .filter(|((k, _), _)| *k >= 7)
        .collect::<Vec<_>>()
    {
        // The same increment per iteration whatever k; for k = 9 the same base too.
        let base = seen
            .iter()
            .find(|((kk, _), _)| *kk == k)
            .map(|(&(_, nb), ob)| (nb, *ob))
            .unwrap();
        for j in 0..8 {
            assert_eq!(
                o[j],
                base.1[j] + per[j] * u64::from(n - base.0),
                "{:?} k {k} iterations {n}",
                OpKind::ALL[j]
            );
        }
    }
    assert_eq!(per[OpKind::Sqrt as usize], 2);
    assert_eq!(per[OpKind::Div as usize], 3);
    // Too few points: fewer operations than any neighbourhood that iterates.
    let few = seen
        .iter()
        .find(|((k, _), _)| *k < 7)
        .expect("a neighbourhood with too few points");
    assert!(few.1.iter().sum::<u64>() < o0.iter().sum::<u64>());
}
