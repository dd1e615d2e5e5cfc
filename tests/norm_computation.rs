//! NORM_COMPUTATION (thesis 4.3.3.5) as a standalone block: its result bits against Rust's
//! binary32 arithmetic, and its cycle-exact handshake (START, DONE).

use normal_rtl::arith::{Arith, ArithConfig, Format};
use normal_rtl::generate::SplitMix64;
use normal_rtl::norm::NORM_COMPUTATION;
use normal_rtl::unit::{Latencies, NameError};

/// `sqrt((x^2 + y^2) + z^2)` in binary32, each operation rounded as the cores do.
fn f32_norm(x: f32, y: f32, z: f32) -> f32 {
    ((x * x + y * y) + z * z).sqrt()
}

/// The crate's seeded generator, so the vectors are the same on every run.
struct Rng(SplitMix64);

impl Rng {
    /// A binary32 of either sign with magnitude in [2^-9, 2^11): squares and sums stay
    /// normal, so Intel's subnormal flushing never applies.
    fn f32(&mut self) -> f32 {
        let r = self.0.next_u64();
        let sign = ((r >> 63) as u32) << 31;
        let exp = 118 + (r >> 32) as u32 % 20;
        let frac = r as u32 & 0x007F_FFFF;
        f32::from_bits(sign | exp << 23 | frac)
    }
}

/// Starts a computation and counts the edges until DONE, asserting DONE is low before.
fn run(n: &mut NORM_COMPUTATION, x: u32, y: u32, z: u32, limit: u64) -> u64 {
    n.set_inputs(x, y, z);
    n.set_start(true);
    let mut edges = 0;
    while !n.done() {
        assert!(edges < limit, "no DONE within {limit} edges");
        n.tick();
        edges += 1;
    }
    edges
}

/// A block with the thesis latencies `edges` edges into computing |(3, 4, 12)|, START high.
fn started_3_4_12(edges: usize) -> NORM_COMPUTATION {
    let mut n = NORM_COMPUTATION::new(Arith::default(), &Latencies::default());
    n.set_inputs(3.0f32.to_bits(), 4.0f32.to_bits(), 12.0f32.to_bits());
    n.set_start(true);
    for _ in 0..edges {
        n.tick();
    }
    n
}

/// Runs `n` on `v` from S0: DONE after the thesis's 42 edges, with `norm` the result.
#[track_caller]
fn assert_full_run(n: &mut NORM_COMPUTATION, v: [f32; 3], norm: f32) {
    let [x, y, z] = bits(v);
    assert_eq!(run(n, x, y, z, 1000), 42);
    assert_eq!(n.norm(), norm.to_bits());
}

fn bits(v: [f32; 3]) -> [u32; 3] {
    v.map(f32::to_bits)
}

#[test]
fn three_four_twelve_is_thirteen() {
    let lat = Latencies::default();
    let mut n = NORM_COMPUTATION::new(Arith::default(), &lat);
    assert_full_run(&mut n, [3.0, 4.0, 12.0], 13.0);
    assert_eq!(n.norm(), 0x4150_0000);
    // Every intermediate register holds its exact value.
    for (r, v) in [
        ("X", 3.0f32),
        ("Y", 4.0),
        ("Z", 12.0),
        ("X2", 9.0),
        ("Y2", 16.0),
        ("Z2", 144.0),
        ("SUMxy", 25.0),
        ("SUMxyz", 169.0),
        ("NORM", 13.0),
    ] {
        assert_eq!(n.reg(r), Ok(v.to_bits()), "{r}");
    }
    assert!(matches!(n.reg("NOPE"), Err(NameError::Unknown { .. })));
}

#[test]
fn three_four_twelve_in_the_16_bit_formats() {
    // binary16: 3 = 0x4200, 4 = 0x4400, 12 = 1.5 * 2^3 = 0x4A00, 13 = 1.625 * 2^3 = 0x4A80.
    // bfloat16: the top halves of the binary32 patterns (13.0f32 = 0x41500000).
    for (format, inputs, want) in [
        (Format::Binary16, [0x4200, 0x4400, 0x4A00], 0x4A80),
        (Format::Bfloat16, [0x4040, 0x4080, 0x4140], 0x4150),
    ] {
        let arith = Arith::new(ArithConfig {
            format,
            ..ArithConfig::default()
        })
        .unwrap();
        let mut n = NORM_COMPUTATION::new(arith, &Latencies::default());
        let [x, y, z] = inputs;
        assert_eq!(run(&mut n, x, y, z, 1000), 42, "{format:?}");
        assert_eq!(n.norm(), want, "{format:?}: {:#x}", n.norm());
    }
}

#[test]
fn random_vectors_match_binary32_rounding_at_each_step() {
    let lat = Latencies::default();
    let mut n = NORM_COMPUTATION::new(Arith::default(), &lat);
    let mut rng = Rng(SplitMix64(0x9E37_79B9_7F4A_7C15));
    let mut inexact = 0;
    for i in 0..2000 {
        let (x, y, z) = (rng.f32(), rng.f32(), rng.f32());
        let want = f32_norm(x, y, z);
        let [bx, by, bz] = bits([x, y, z]);
        assert_eq!(run(&mut n, bx, by, bz, 1000), 42, "vector {i}");
        assert_eq!(
            n.norm(),
            want.to_bits(),
            "vector {i}: ({x:e}, {y:e}, {z:e}) gave {:e}, want {want:e}",
            f32::from_bits(n.norm())
        );
        // The order of the additions matters in binary32: count the vectors where the
        // other order would round differently, so the test is known to tell them apart.
        if ((y * y + z * z) + x * x).sqrt() != want {
            inexact += 1;
        }
        // Back to S0 for the next vector.
        n.set_start(false);
        n.tick();
        assert!(!n.done());
    }
    assert!(inexact > 0, "no vector tells the addition orders apart");
}

// Needs Berkeley SoftFloat (the `softfloat` feature).
#[cfg(feature = "softfloat")]
#[test]
fn softfloat_backend_gives_the_same_bits() {
    let arith = Arith::new(ArithConfig {
        backend: normal_rtl::arith::Backend::SoftFloat,
        ..ArithConfig::default()
    })
    .unwrap();
    let mut n = NORM_COMPUTATION::new(arith, &Latencies::default());
    let mut rng = Rng(SplitMix64(12345));
    for _ in 0..200 {
        let v = [rng.f32(), rng.f32(), rng.f32()];
        let [x, y, z] = bits(v);
        run(&mut n, x, y, z, 1000);
        assert_eq!(n.norm(), f32_norm(v[0], v[1], v[2]).to_bits());
        n.set_start(false);
        n.tick();
    }
}

/// The states of cycles 1, 2, ... with the thesis's latencies (4.3.2: multiplier and
/// square root 9, adder 7), written out from the controller of 4.3.3.5: each wait state
/// lasts latency + 1 cycles (its counter runs 0..=latency).
fn thesis_state_sequence() -> Vec<&'static str> {
    let mut v = vec![];
    for (s, n) in [
        ("S0", 1),
        ("N_LOAD", 1),
        ("N_MUL", 10),
        ("N_MUL_ST", 1),
        ("N_ADD1", 8),
        ("N_ADD1_ST", 1),
        ("N_ADD2", 8),
        ("N_ADD2_ST", 1),
        ("N_SQRT", 10),
        ("N_SQRT_ST", 1),
    ] {
        v.extend(std::iter::repeat_n(s, n));
    }
    v
}

#[test]
fn done_rises_on_the_43rd_cycle_and_not_before() {
    let lat = Latencies::default();
    assert_eq!(NORM_COMPUTATION::cycles_to_done(&lat), 42);
    let seq = thesis_state_sequence();
    assert_eq!(seq.len(), 42);
    let mut n = NORM_COMPUTATION::new(Arith::default(), &lat);
    // START low: the block sits in S0 with DONE low.
    for _ in 0..25 {
        n.tick();
        assert_eq!(n.state_name(), "S0");
        assert!(!n.done());
    }
    n.set_inputs(1.0f32.to_bits(), 2.0f32.to_bits(), 2.0f32.to_bits());
    n.set_start(true);
    for (cycle, want) in seq.iter().enumerate() {
        assert_eq!(n.state_name(), *want, "cycle {}", cycle + 1);
        assert!(!n.done(), "DONE high in cycle {}", cycle + 1);
        n.tick();
    }
    // Cycle 43.
    assert_eq!(n.state_name(), "N_DONE");
    assert!(n.done());
    assert_eq!(n.norm(), 3.0f32.to_bits());
    // DONE and NORM hold while START stays high.
    for _ in 0..100 {
        n.tick();
        assert!(n.done());
        assert_eq!(n.norm(), 3.0f32.to_bits());
    }
    // One edge after START drops: back in S0, DONE low; NORM is cleared by S0 one edge on.
    n.set_start(false);
    n.tick();
    assert_eq!(n.state_name(), "S0");
    assert!(!n.done());
    assert_eq!(n.norm(), 3.0f32.to_bits());
    n.tick();
    assert_eq!(n.norm(), 0);
    for r in ["X", "Y", "Z", "X2", "Y2", "Z2", "SUMxy", "SUMxyz"] {
        assert_eq!(n.reg(r), Ok(0), "{r} cleared by S0");
    }
    // A second computation takes the same 42 edges.
    assert_full_run(&mut n, [2.0, 3.0, 6.0], 7.0);
}

#[test]
fn start_dropped_midway_aborts_and_a_restart_takes_the_full_count() {
    let mut n = started_3_4_12(15);
    assert_eq!(n.state_name(), "N_ADD1");
    n.set_start(false);
    n.tick();
    assert_eq!(n.state_name(), "S0");
    assert!(!n.done());
    // Restart at once with other inputs: stale pipeline contents must not leak.
    assert_full_run(&mut n, [1.0, 4.0, 8.0], 9.0);
}

#[test]
fn areset_midway_returns_to_s0() {
    let mut n = started_3_4_12(35);
    assert_eq!(n.state_name(), "N_SQRT");
    n.areset();
    assert_eq!(n.state_name(), "S0");
    assert_eq!(n.core_q("SQR_ROOT1"), Ok(0), "pipeline emptied");
    assert_eq!(n.core_q("ADDER2"), Ok(0));
    assert_full_run(&mut n, [2.0, 6.0, 9.0], 11.0);
}

#[test]
fn inputs_are_sampled_by_the_second_edge() {
    let mut n = NORM_COMPUTATION::new(Arith::default(), &Latencies::default());
    n.set_inputs(100.0f32.to_bits(), 0, 0);
    n.set_start(true);
    n.tick(); // S0 -> N_LOAD: nothing loaded yet.
    assert_eq!(n.reg("X"), Ok(0));
    n.set_inputs(2.0f32.to_bits(), 3.0f32.to_bits(), 6.0f32.to_bits());
    n.tick(); // N_LOAD -> N_MUL: X, Y, Z load.
    assert_eq!(n.reg("X"), Ok(2.0f32.to_bits()));
    assert_eq!(n.reg("Z"), Ok(6.0f32.to_bits()));
    // Later changes of the ports do not reach the result.
    n.set_inputs(50.0f32.to_bits(), 50.0f32.to_bits(), 50.0f32.to_bits());
    for _ in 2..42 {
        assert!(!n.done());
        n.tick();
    }
    assert!(n.done());
    assert_eq!(n.norm(), 7.0f32.to_bits());
}

/// Clocking discipline: a core's `q` changes on the edge that completes its latency, and a
/// register fed from it takes the value only on a later edge in which it is loaded.
#[test]
fn results_move_core_to_register_on_the_documented_edges() {
    let mut n = NORM_COMPUTATION::new(Arith::default(), &Latencies::default());
    let (x, y, z) = (1.25f32, -2.5f32, 3.75f32);
    n.set_inputs(x.to_bits(), y.to_bits(), z.to_bits());
    n.set_start(true);
    // Edge numbers from the state table with the thesis latencies: N_MUL on edges 3..=12
    // (MULT1 completes its 9th enabled edge on edge 11), N_MUL_ST on 13, N_ADD1 on
    // 14..=21 (ADDER1's 7th on 20), N_ADD1_ST 22, N_ADD2 23..=30 (ADDER2's 7th on 29),
    // N_ADD2_ST 31, N_SQRT 32..=41 (SQR_ROOT1's 9th on 40), N_SQRT_ST 42.
    let x2 = x * x;
    let sxy = x2 + y * y;
    let sxyz = sxy + z * z;
    let root = sxyz.sqrt();
    let steps: [(&str, &str, u64, u64, f32); 4] = [
        ("MULT1", "X2", 11, 13, x2),
        ("ADDER1", "SUMxy", 20, 22, sxy),
        ("ADDER2", "SUMxyz", 29, 31, sxyz),
        ("SQR_ROOT1", "NORM", 40, 42, root),
    ];
    for edge in 1..=42u64 {
        n.tick();
        for &(core, reg, q_edge, ld_edge, v) in &steps {
            let q = n.core_q(core).unwrap();
            let want_q = if edge >= q_edge { v.to_bits() } else { 0 };
            assert_eq!(q, want_q, "{core}.q after edge {edge}");
            let want_r = if edge >= ld_edge { v.to_bits() } else { 0 };
            assert_eq!(n.reg(reg), Ok(want_r), "{reg} after edge {edge}");
        }
    }
    assert!(n.done());
    assert_eq!(n.core_q("MULT2"), Ok((y * y).to_bits()));
    assert_eq!(n.core_q("MULT3"), Ok((z * z).to_bits()));
    assert!(matches!(n.core_q("NOPE"), Err(NameError::Unknown { .. })));
}

fn lat(mul: u32, add: u32, sqrt: u32) -> Latencies {
    Latencies {
        mul,
        add,
        sqrt,
        ..Latencies::default()
    }
}

#[test]
fn other_latencies_follow_the_formula() {
    // Hand sums of 1 + 1 + (mul+1) + 1 + (add+1) + 1 + (add+1) + 1 + (sqrt+1) + 1.
    let cases = [
        (lat(9, 7, 9), 42),
        (lat(3, 1, 20), 35),
        (lat(1, 20, 1), 52),
        (lat(1, 1, 1), 14),
        (lat(9, 200, 9), 428),
        (lat(16, 8, 1), 1 + 1 + 17 + 1 + 9 + 1 + 9 + 1 + 2 + 1),
        // The subtractor, divider, comparator and absolute value take no part.
        (
            Latencies {
                sub: 1,
                div: 50,
                cmp: 30,
                abs: 7,
                ..Latencies::default()
            },
            42,
        ),
    ];
    let mut rng = Rng(SplitMix64(77));
    for (l, want) in cases {
        assert_eq!(NORM_COMPUTATION::cycles_to_done(&l), want, "{l:?}");
        let mut n = NORM_COMPUTATION::new(Arith::default(), &l);
        for _ in 0..3 {
            let v = [rng.f32(), rng.f32(), rng.f32()];
            let [x, y, z] = bits(v);
            assert_eq!(run(&mut n, x, y, z, 10_000), want, "{l:?}");
            assert_eq!(n.norm(), f32_norm(v[0], v[1], v[2]).to_bits(), "{l:?}");
            n.set_start(false);
            n.tick();
        }
    }
}
