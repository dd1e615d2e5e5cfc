//! The unit against the thesis's published figures (5.2, 5.3) and its own state table.

use normal_rtl::thesis::regions;
use normal_rtl::unit::{Config, Hardware, Status, StopRule};

fn hw(rule: StopRule) -> Hardware {
    let mut c = Config::default();
    c.params.stop_rule = rule;
    Hardware::new(&c).unwrap()
}

/// Thesis 5.3: "the circuit needs for 104 clock cycles to return the first result about the
/// centroid computation". XC, YC, ZC take the centroid on the 104th rising edge.
#[test]
fn centroid_is_registered_on_the_104th_edge() {
    let hw = hw(StopRule::Relative);
    for r in regions() {
        // The centroid computed independently: the ROM-order sum in binary32 times 1/9
        // rounded to binary32 (CONSTANT_1).
        let mut expect = [0f32; 3];
        for a in 0..3 {
            let mut s = 0f32;
            for p in &r.points {
                s += p[a];
            }
            expect[a] = s * (1.0f64 / 9.0) as f32;
        }
        let mut u = hw.unit();
        u.load_points(&r.points);
        u.reset();
        for _ in 0..103 {
            u.tick();
        }
        assert_eq!(u.reg("XC"), Ok(0), "{}: XC before edge 104", r.id);
        assert_eq!(u.state_name(), "C_STORE");
        assert!(u.signal("LOAD_XC").unwrap());
        u.tick();
        assert_eq!(u.cycles().total, 104);
        for (a, name) in ["XC", "YC", "ZC"].into_iter().enumerate() {
            assert_eq!(u.reg(name), Ok(expect[a].to_bits()), "{}: {name}", r.id);
        }
    }
}

/// The state costs of the controller with the thesis's latencies (4.3.2), by hand: a wait
/// state lasts latency + 1 cycles (its counter runs 0..=latency), every other state 1.
#[test]
fn latency_formula_matches_the_state_table_by_hand() {
    let l = hw(StopRule::Relative).latency();
    // S0 + 9 x (C_FETCH + C_ADD (7+1) + C_ACC) + C_FETCH + C_MUL_SETUP + C_MUL (9+1) + C_STORE
    assert_eq!(l.centroid, 1 + 9 * (1 + 8 + 1) + 1 + 1 + 10 + 1);
    assert_eq!(l.centroid, 104);
    // D_FETCH, SUB (10+1), store, MULT (9+1), store, ADD (7+1), store, ADD (7+1), store,
    // CMP (2+1), store, D_DECIDE, D_SKIP
    assert_eq!(l.point, 1 + 11 + 1 + 10 + 1 + 8 + 1 + 8 + 1 + 3 + 1 + 1 + 1);
    // V_MUL (9+1) + store + V_SUM (7+1) + store, instead of D_SKIP
    assert_eq!(l.inside, 10 + 1 + 8 + 1 - 1);
    // NORM_COMPUTATION: S0, N_LOAD, MULT (9+1), store, ADD (7+1), store, ADD, store,
    // SQRT (9+1), store = 42 cycles to DONE, seen one cycle later.
    let norm = 1 + 1 + 10 + 1 + 8 + 1 + 8 + 1 + 10 + 1 + 1;
    let iteration = 1 // E_NEXT
        + norm + 1 // E_NORM, E_NORM_ST
        + 17 + 1 // divide by the norm
        + 10 + 1 + 8 + 1 + 8 + 1 // INV * EV
        + 10 + 1 + 8 + 1 + 8 + 1 // THETA
        + 10 + 1 + 11 + 1 // VEC_CHECK
        + norm + 1 // its norm
        + 2 + 1 // ABStheta
        + 10 + 1 // FINAL_THR
        + 3 + 1; // EV_CMP_THR, P_DECIDE
    assert_eq!(l.iteration, iteration);
    assert_eq!(l.iteration, 206);
    // k = 9: L(N) = 827 + 206 N; thesis 5.3 says "more than 925" cycles.
    assert_eq!(l.l0(9), 827);
    assert!(l.cycles(9, 1) > 925);
}

#[test]
fn every_region_costs_what_the_formula_says_and_more_than_925_cycles() {
    for rule in [StopRule::Relative, StopRule::Absolute] {
        let hw = hw(rule);
        let l = hw.latency();
        for r in regions() {
            let mut u = hw.unit();
            u.load_points(&r.points);
            let out = u.run(1_000_000).unwrap();
            assert_eq!(
                out.cycles.total,
                l.cycles(out.k, out.iterations),
                "{} {rule:?}",
                r.id
            );
            assert!(out.cycles.total > 925, "thesis 5.3: more than 925 clocks");
            assert_eq!(out.cycles.phase(normal_rtl::unit::Phase::Centroid), 104);
            let phases: u64 = out.cycles.phases.iter().sum();
            assert_eq!(phases, out.cycles.total);
            assert_eq!(hw.untimed(&r.points), out, "{} {rule:?}", r.id);
        }
    }
}

/// Thesis 5.2: the published normals, compared up to a global sign (the thesis itself
/// notes that region 3's sign is flipped with respect to region 4's).
#[test]
fn regions_reproduce_the_published_normals() {
    for rule in [StopRule::Relative, StopRule::Absolute] {
        let hw = hw(rule);
        for r in regions() {
            let out = hw.untimed(&r.points);
            assert_eq!(out.status, Status::Ok);
            assert_eq!(out.k, 9, "{}: all nine points lie within 0.3 m", r.id);
            let n = out.normal().map(|v| v as f64);
            let p = r.published;
            let sign = if n[2] * p[2] < 0.0 { -1.0 } else { 1.0 };
            let n = n.map(|v| v * sign);
            let near_published = |axis: usize, tol: f64| {
                let name = ["NX", "NY", "NZ"][axis];
                let (got, want) = (n[axis], p[axis]);
                assert!((got - want).abs() < tol, "{} {name} {got} vs {want}", r.id);
            };
            near_published(2, 2e-3);
            let sloped = p[0].abs() > 0.01;
            if sloped {
                // Regions 3 and 4: NX is the slope component, NY a flat one.
                near_published(0, 1e-3);
            }
            let flats: Vec<usize> = if sloped { vec![1] } else { vec![0, 1] };
            for a in flats {
                match rule {
                    StopRule::Relative => assert!(n[a].abs() < 1e-4, "{} {a}: {}", r.id, n[a]),
                    // Regions 3 and 4 publish NY = 0 (four decimals): below 1e-4 it is.
                    StopRule::Absolute if p[a] == 0.0 => {
                        assert!(n[a].abs() < 1e-4, "{} {a}: {}", r.id, n[a])
                    }
                    // The absolute rule iterates to 5, as the published 5.7e-8 implies.
                    StopRule::Absolute => {
                        let ratio = n[a].abs() / 5.7e-8;
                        assert!(
                            (1.0 / 1.1..1.1).contains(&ratio),
                            "{} {a}: {} (ratio {ratio})",
                            r.id,
                            n[a]
                        );
                    }
                }
            }
            let expect_iter = if rule == StopRule::Absolute { 5 } else { 3 };
            assert_eq!(out.iterations, expect_iter, "{} {rule:?}", r.id);
        }
    }
}

/// The inverse iteration's shift makes the normal's eigenvalue negative (lambda3 - sigma
/// < 0), so the estimate flips sign every iteration: the output's sign follows the parity
/// of N, which is how regions 3 and 4 come out with opposite signs in the thesis.
#[test]
fn output_sign_follows_iteration_parity() {
    let mut c = Config::default();
    let r = &regions()[0];
    let mut signs = Vec::new();
    for n_max in 1..=4 {
        c.params.n_max = n_max;
        c.params.stop_rule = StopRule::Absolute;
        let o = Hardware::new(&c).unwrap().untimed(&r.points);
        assert_eq!(o.iterations, n_max);
        signs.push(o.normal()[2].signum());
    }
    assert_eq!(signs[0], signs[2]);
    assert_eq!(signs[1], signs[3]);
    assert_ne!(signs[0], signs[1]);
}
