//! The clocking discipline of the engine's machine on a design of one register and one
//! core: what a register loaded from an advancing core sees (tests of crate internals, so
//! they live beside the engine rather than under `tests/`).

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
        constants: vec!["ONE"],
        children: vec![],
        done_state: 0,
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
