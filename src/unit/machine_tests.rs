//! Tests of crate internals, so they live in `src/unit/` rather than under `tests/`:
//! the clocking discipline of the engine's machine on a design of one register and one
//! core (what a register loaded from an advancing core sees), and every generated kernel
//! against the interpreter of its program and the cycle model.

use std::sync::Arc;

use super::engine::{
    CoreSpec, Design, Machine, MachineConfig, Next, Phase, RegSpec, Src, StateSpec, Static,
};
use crate::arith::{Arith, OpKind};

/// A design with one register `R` loaded from core `ACC`'s `q` and `ACC` computing
/// `R + 1.0`, both active in every cycle.
fn accumulator(latency: u32) -> Machine {
    let design = Design {
        name: "ACCUMULATOR",
        signals: vec!["LOAD_R", "CLEAR_R", "EN_ACC"],
        regs: vec![RegSpec {
            name: "R",
            bits: 32,
            group: "test",
            load: 0,
            clear: 1,
            d: Src::Core(0),
        }],
        cores: vec![CoreSpec {
            name: "ACC",
            kind: OpKind::Add,
            group: "test",
            en: 2,
            a: Src::Reg(0),
            b: Src::Const(0),
        }],
        counters: vec![],
        statuses: vec![],
        states: vec![StateSpec {
            name: "RUN",
            phase: Phase::Centroid,
            asserts: vec![0, 2],
            next: Next::Halt,
            doc: "load R from ACC while ACC advances",
        }],
        muxes: Vec::new(),
        constants: vec!["ONE"],
        children: vec![],
        done_state: 0,
        reset_state: 0,
        rom_ports: false,
        gated: false,
        cfg_names: vec![],
    };
    let cfg = MachineConfig {
        constants: vec![1.0f32.to_bits()],
        cfg_bits: vec![],
        latencies: vec![latency],
        per_kind: [1; 8],
        n_last: 255,
        children: vec![],
    };
    Machine::new(Static::new(Arc::new(design), cfg, Arith::default()))
}

/// The clocking discipline of `blocks` and `engine`: on one edge a register loaded from a
/// core's `q` gets the `q` from before the edge, while the core advances on the register's
/// value from before the edge.
#[test]
fn register_loaded_from_an_advancing_core_sees_the_old_q() {
    for latency in [1u32, 2, 3] {
        let mut m = accumulator(latency);
        // Reference model of the discipline: R' = q, pipeline shifts in R + 1.
        let mut r = 0.0f32;
        let mut pipe = vec![0.0f32; latency as usize];
        for edge in 1..=20 {
            let q_before = f32::from_bits(m.cores[0].q());
            assert_eq!(q_before, pipe[0], "L={latency}: q before edge {edge}");
            let new_r = pipe[0];
            pipe.remove(0);
            pipe.push(r + 1.0);
            r = new_r;
            m.tick();
            assert_eq!(
                m.regs[0].q(),
                q_before.to_bits(),
                "L={latency}: R after edge {edge} must be the old q"
            );
            assert_eq!(f32::from_bits(m.regs[0].q()), r, "L={latency}: edge {edge}");
            assert_eq!(f32::from_bits(m.cores[0].q()), pipe[0], "L={latency}");
        }
    }
    // With latency 1 the values are easy to list by hand: R = 0, 1, 1, 2, 2, 3 and
    // q = 1, 1, 2, 2, 3, 3 after edges 1..6; a register seeing the new q would read 1 after
    // the first edge.
    let mut m = accumulator(1);
    let mut rs = vec![];
    let mut qs = vec![];
    for _ in 0..6 {
        m.tick();
        rs.push(f32::from_bits(m.regs[0].q()));
        qs.push(f32::from_bits(m.cores[0].q()));
    }
    assert_eq!(rs, [0.0, 1.0, 1.0, 2.0, 2.0, 3.0]);
    assert_eq!(qs, [1.0, 1.0, 2.0, 2.0, 3.0, 3.0]);
}

/// Neighbourhoods that reach every ending: generated ones of every kind, arbitrary bits,
/// too few
/// points inside d_THR, nine identical points, collinear points, a flat grid (singular
/// when sigma is its COVXX), a NaN coordinate and points far out.
fn every_ending(rng: &mut crate::generate::SplitMix64) -> Vec<[[f32; 3]; 9]> {
    use crate::generate::{Kind, neighbourhood};
    let mut v: Vec<_> = (0..400)
        .map(|i| neighbourhood(Kind::ALL[i % 4], rng).points)
        .collect();
    // Arbitrary bits: NaNs, infinities, subnormals.
    v.extend((0..32).map(|_| [(); 9].map(|_| [(); 3].map(|_| f32::from_bits(rng.next_u32())))));
    v.push(std::array::from_fn(|i| {
        if i < 5 {
            [0.0, 0.0, 1.0]
        } else {
            [100.0, 0.0, 1.0]
        }
    }));
    v.push([[0.5, -0.25, 2.0]; 9]);
    v.push(std::array::from_fn(|i| {
        [0.1 * i as f32, 0.2 * i as f32, 0.3]
    }));
    v.push(flat_grid());
    let mut nan = flat_grid();
    nan[3][1] = f32::NAN;
    v.push(nan);
    v.push(flat_grid().map(|p| p.map(|c| c + 1e6)));
    v
}

/// A 3 x 3 grid on z = 0.
fn flat_grid() -> [[f32; 3]; 9] {
    std::array::from_fn(|i| [(i / 3) as f32 * 0.2 - 0.2, (i % 3) as f32 * 0.1 - 0.1, 0.0])
}

/// Every structure of `generated.rs` (kernel `i` for `kernel_gen::variants()[i]`), under
/// its own parameters, N_MAX = 3 and other latencies, and a sigma that makes the flat grid
/// singular: the generated kernel leaves every slot word as the interpreter of the same
/// program does and counts the same cycles per phase, and the cycle model gives the same
/// output (bits, k, iterations, status, cycles per phase) and leaves the same registers
/// (the wait counters' last counts are the cycle model's own). Every ending (ok, too few points, non-finite, N_MAX, singular) is reached.
#[test]
fn every_generated_kernel_equals_the_interpreter_and_the_cycle_model() {
    use crate::generate::SplitMix64;
    use crate::unit::{Hardware, SigmaMode, Status};
    let mut rng = SplitMix64(0x5EED_0015);
    let hoods = every_ending(&mut rng);
    for (i, base) in super::kernel_gen::variants().into_iter().enumerate() {
        let mut short = base.clone();
        short.params.n_max = 3;
        short.latencies = crate::generate::other_latencies();
        // sigma at the flat grid's COVXX (Fixed) or a trace share of 0 (Trace) makes
        // its shifted matrix singular.
        let mut singular = base.clone();
        if base.params.sigma_mode == SigmaMode::Fixed {
            let mut u = Hardware::new(&base).unwrap().unit();
            u.load_points(&flat_grid());
            u.run(1 << 22).unwrap();
            singular.params.sigma = f32::from_bits(u.reg("COVXX").unwrap()) as f64;
        } else {
            singular.params.sigma = 0.0;
        }
        let mut seen = std::collections::BTreeSet::new();
        for (ci, cfg) in [base, short, singular].iter().enumerate() {
            let hw = Hardware::new(cfg).unwrap();
            let prog = &hw.prog;
            let chosen = prog.kernel.as_ref().map(|k| k.0);
            assert_eq!(
                chosen,
                Some(i),
                "variant {i}, config {ci}: kernel {chosen:?}"
            );
            let (mut kernel, mut interp) = (prog.new_state(), prog.new_state());
            let mut model = hw.untimed_model();
            let mut unit = hw.unit();
            let bound = 2 * hw.latency().cycles(9, cfg.params.n_max) + 1000;
            for (h, pts) in hoods.iter().enumerate() {
                let at = format!("variant {i}, config {ci}, neighbourhood {h}");
                let roms = hw.rom_words(pts);
                prog.set_roms(&mut kernel, &roms);
                prog.set_roms(&mut interp, &roms);
                let mut ck = [0u64; 8];
                assert!(prog.run_kernel(kernel.words_mut(), &mut ck), "{at}");
                let ci = prog.run_interpreted(&mut interp);
                assert_eq!(ck, ci, "{at}: cycles per phase");
                assert!(kernel.words() == interp.words(), "{at}: slot words");
                let untimed = model.run(pts);
                unit.load_points(pts);
                let timed = unit.run(bound).unwrap();
                assert_eq!(timed, untimed, "{at}: output");
                assert_eq!(timed.cycles.phases, ck, "{at}");
                let m = unit.machine();
                for (r, reg) in m.regs.iter().enumerate() {
                    let name = m.design().regs[r].name;
                    assert_eq!(reg.q(), prog.reg(&kernel, r as u16), "{at}: {name}");
                }
                seen.insert(format!("{:?}", timed.status));
                if timed.iterations == cfg.params.n_max {
                    seen.insert("N_MAX".into());
                }
            }
        }
        for s in [
            Status::Ok,
            Status::TooFewPoints,
            Status::NonFinite,
            Status::Singular,
        ] {
            assert!(
                seen.contains(&format!("{s:?}")),
                "variant {i} never {s:?}: {seen:?}"
            );
        }
        assert!(
            seen.contains("N_MAX"),
            "variant {i} never ran N_MAX iterations"
        );
    }
}
