//! `UntimedModel::run_batch` (several neighbourhoods in flight) against `run` (one state
//! at a time): the same bits, status, k, iterations and cycles per phase, on every kind
//! of input and every structure of the design.

use normal_rtl::generate::{Kind, SplitMix64, neighbourhood};
use normal_rtl::io::cloud::{ReadOptions, read_cloud};
use normal_rtl::unit::{Config, Hardware, Latencies, Output, SigmaMode, StartVector, StopRule};
use proptest::prelude::*;

fn config(stop_rule: StopRule, sigma_mode: SigmaMode) -> Config {
    let mut c = Config::default();
    c.params.stop_rule = stop_rule;
    c.params.sigma_mode = sigma_mode;
    if sigma_mode == SigmaMode::Trace {
        // The shift that follows the data (see the README).
        c.params.sigma = -0.017;
    }
    c
}

/// The four structures: each stop rule with each shift option.
fn structures() -> Vec<Config> {
    let mut v = Vec::new();
    for r in [StopRule::Relative, StopRule::Absolute] {
        for m in [SigmaMode::Fixed, SigmaMode::Trace] {
            v.push(config(r, m));
        }
    }
    v
}

fn assert_batch_matches(hw: &Hardware, hoods: &[[[f32; 3]; 9]], what: &str) {
    let mut m = hw.untimed_model();
    let thesis_arith = hw.config().arith == Config::default().arith;
    assert_eq!(m.lanes(), if thesis_arith { 16 } else { 1 }, "{what}");
    let batch = m.run_batch(hoods);
    for (i, (h, b)) in hoods.iter().zip(&batch).enumerate() {
        let one: Output = m.run(h);
        assert_eq!(*b, one, "{what}: neighbourhood {i} {h:?}");
    }
}

/// Generated neighbourhoods of every kind, and the same with arbitrary bit patterns
/// mixed in (NaNs, infinities, subnormals), so that lanes of one batch diverge.
fn mixed(n: usize, seed: u64) -> Vec<[[f32; 3]; 9]> {
    let mut rng = SplitMix64(seed);
    (0..n)
        .map(|i| {
            let mut h = neighbourhood(Kind::ALL[i % Kind::ALL.len()], &mut rng).points;
            if i % 7 == 3 {
                let (p, a) = ((rng.next_u64() % 9) as usize, (rng.next_u64() % 3) as usize);
                h[p][a] = f32::from_bits(rng.next_u64() as u32);
            }
            if i % 11 == 5 {
                // A point nearly on top of another: tiny differences, subnormal products.
                h[1] = h[0].map(|v| v + 1e-30);
            }
            h
        })
        .collect()
}

#[test]
fn batches_match_one_at_a_time_on_every_structure() {
    for c in structures() {
        let hw = Hardware::new(&c).unwrap();
        let what = format!("{:?} {:?}", c.params.stop_rule, c.params.sigma_mode);
        assert_batch_matches(&hw, &mixed(4000, 7), &what);
    }
}

/// The lanes are emitted from the compiled program, so a structure the design table
/// gains is followed without an edit to them: the data start vector (another setup
/// branch on lane data, and another start of the iteration) runs eight lanes too, under
/// both stop rules and shift options, and gives the one-at-a-time model's outputs.
#[test]
fn the_lanes_follow_every_structure_of_the_table() {
    for mut c in structures() {
        c.params.start_vector = StartVector::Data;
        let hw = Hardware::new(&c).unwrap();
        let what = format!(
            "data start vector {:?} {:?}",
            c.params.stop_rule, c.params.sigma_mode
        );
        assert_batch_matches(&hw, &mixed(3000, 11), &what);
    }
}

#[test]
fn batches_match_with_other_parameters_and_latencies() {
    let mut rng = SplitMix64(99);
    for t in 0..12 {
        let mut c = structures()[t % 4].clone();
        c.params.n_max = 1 + (rng.next_u64() % 12) as u32;
        c.params.d_thr = rng.range(0.001, 1.0);
        c.params.delta = rng.range(1e-6, 0.1);
        c.params.sigma = rng.range(-0.05, 0.05);
        c.latencies = Latencies {
            add: 1 + (rng.next_u64() % 12) as u32,
            mul: 1 + (rng.next_u64() % 12) as u32,
            div: 1 + (rng.next_u64() % 20) as u32,
            ..Latencies::default()
        };
        let hw = Hardware::new(&c).unwrap();
        assert_batch_matches(&hw, &mixed(600, t as u64), &format!("{c:?}"));
    }
}

/// N_MAX = 1 (the stop test decides at its first visit that the iteration ends) runs in
/// lanes too, on every structure and both start vectors.
#[test]
fn one_iteration_runs_in_lanes() {
    for mut c in structures() {
        for start_vector in [StartVector::Fixed, StartVector::Data] {
            c.params.n_max = 1;
            c.params.start_vector = start_vector;
            let hw = Hardware::new(&c).unwrap();
            assert_batch_matches(&hw, &mixed(600, 7), &format!("{c:?}"));
        }
    }
}

/// Short and odd-length batches fill the idle lanes with a copy; their outputs are
/// still only those of the given neighbourhoods.
#[test]
fn batches_of_every_length_up_to_three_lanes_deep() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let deep = 3 * hw.untimed_model().lanes() + 1;
    let hoods = mixed(deep, 3);
    for n in 0..=deep {
        assert_batch_matches(&hw, &hoods[..n], &format!("length {n}"));
    }
}

/// The thesis's 25 x 25 surface (3.4) and a block of the real Kinect frame.
#[test]
fn batches_match_on_the_thesis_surface_and_real_data() {
    let s = normal_rtl::thesis::surface();
    let mut hoods = Vec::new();
    for i in 1..24 {
        for j in 1..24 {
            hoods.push(normal_rtl::thesis::neighbourhood(&s, 25, i, j));
        }
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/capture0001.pcd");
    let cloud = read_cloud(std::path::Path::new(path), &ReadOptions::default()).unwrap();
    let nb = normal_rtl::cloud::Neighbourhoods::new(&cloud);
    hoods.extend((200 * 640..206 * 640).filter_map(|i| nb.get(i).ok()));
    assert!(hoods.len() > 3000);
    for c in structures() {
        let hw = Hardware::new(&c).unwrap();
        assert_batch_matches(&hw, &hoods, &format!("{c:?}"));
    }
}

/// The arithmetic outside the lanes' reach (SoftFloat, IEEE conditioning) takes the
/// one-at-a-time path and so gives its own model's outputs.
#[test]
fn other_arithmetic_falls_back() {
    let mut c = Config::default();
    c.arith.conditioning = normal_rtl::arith::Conditioning::IEEE;
    let hw = Hardware::new(&c).unwrap();
    assert_batch_matches(&hw, &mixed(200, 5), "IEEE conditioning");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn batches_match_on_arbitrary_bits(words in proptest::collection::vec(any::<u32>(), 27 * 9)) {
        let hoods: Vec<[[f32; 3]; 9]> = words
            .chunks(27)
            .map(|w| std::array::from_fn(|p| std::array::from_fn(|a| f32::from_bits(w[p * 3 + a]))))
            .collect();
        for c in structures() {
            let hw = Hardware::new(&c).unwrap();
            assert_batch_matches(&hw, &hoods, "arbitrary bits");
        }
    }
}
