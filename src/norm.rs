//! NORM_COMPUTATION (thesis 4.3.3.5) as a standalone block with its own clock.
//!
//! Inside the unit the two NORM_COMPUTATION instances are child machines driven by the
//! unit's controller. This module exposes the same design, built under the same
//! configuration, to a test bench that drives the block's ports itself: the three inputs,
//! START, the clock, and reads DONE and NORM.
#![allow(non_camel_case_types)]

use crate::arith::{Arith, OpKind};
use crate::unit::Latencies;
use crate::unit::design::norm_design;
use crate::unit::engine::{Machine, Static};
use crate::unit::norm_config;
use crate::unit::{Name, NameError, NameKind};

/// The NORM_COMPUTATION block of thesis 4.3.3.5: `NORM = sqrt((X^2 + Y^2) + Z^2)`, each
/// operation rounded by its IP core (MULT1..3, ADDER1, ADDER2, SQR_ROOT1).
///
/// # Timing convention
///
/// Ports are set before a clock edge and [`tick`](Self::tick) is that edge: everything the
/// edge samples (START, the inputs, the cores' `q`) is read from the values before it.
/// Cycle *n* is the clock period that ends with edge *n*; cycle 1 is the first one in which
/// START is high. With START held high the controller walks
///
/// | state | edges |
/// |---|---|
/// | S0 (clears everything, samples START) | 1 |
/// | N_LOAD (X, Y, Z load the inputs) | 1 |
/// | N_MUL (MULT1..3, OP2_CNT counts 0..=mul) | mul + 1 |
/// | N_MUL_ST | 1 |
/// | N_ADD1 (ADDER1, OP1_CNT counts 0..=add) | add + 1 |
/// | N_ADD1_ST | 1 |
/// | N_ADD2 (ADDER2) | add + 1 |
/// | N_ADD2_ST | 1 |
/// | N_SQRT (SQR_ROOT1, OP2_CNT) | sqrt + 1 |
/// | N_SQRT_ST (NORM loads) | 1 |
///
/// so after [`cycles_to_done`](Self::cycles_to_done) edges (42 with the thesis's
/// latencies) the block is in N_DONE: DONE is high from the cycle after that edge, the
/// 43rd cycle after START rose, and not before. The inputs are sampled by the second
/// edge (the one leaving N_LOAD). DONE and NORM hold while START stays high; the first
/// edge with START low returns the controller to S0 (DONE low) and the next one clears
/// the registers, NORM included.
///
/// # Example (thesis 4.3.3.5)
///
/// ```
/// use normal_rtl::arith::Arith;
/// use normal_rtl::norm::NORM_COMPUTATION;
/// use normal_rtl::unit::Latencies;
///
/// let lat = Latencies::default();
/// let mut n = NORM_COMPUTATION::new(Arith::default(), &lat);
/// n.set_inputs(3.0f32.to_bits(), 4.0f32.to_bits(), 12.0f32.to_bits());
/// n.set_start(true);
/// let cycles = NORM_COMPUTATION::cycles_to_done(&lat);
/// assert_eq!(cycles, 42);
/// for _ in 0..cycles {
///     assert!(!n.done());
///     n.tick();
/// }
/// assert!(n.done());
/// assert_eq!(n.state_name(), "N_DONE");
/// assert_eq!(f32::from_bits(n.norm()), 13.0);
/// ```
#[derive(Clone, Debug)]
pub struct NORM_COMPUTATION {
    m: Machine,
    norm: usize,
}

impl NORM_COMPUTATION {
    /// A block just after reset (in S0, every register and pipeline cleared), its cores
    /// built with the per-kind latencies of `latencies`.
    ///
    /// The per-instance `overrides` of [`Latencies`] name the unit's own cores and are not
    /// applied here, as inside the unit.
    ///
    /// # Panics
    ///
    /// If the multiplier, adder or square-root latency is 0 (an IP core has at least one
    /// stage; [`crate::unit::Hardware::new`] rejects such a configuration with an error).
    pub fn new(arith: Arith, latencies: &Latencies) -> Self {
        let design = norm_design();
        let cfg = norm_config(latencies);
        let norm = design.reg_id("NORM").expect("NORM_COMPUTATION has NORM") as usize;
        Self {
            m: Machine::new(Static::new(design, cfg, arith)),
            norm,
        }
    }

    /// Sets the input ports to raw words of the arithmetic's format (binary16 and
    /// bfloat16 in the low 16 bits); registers X, Y, Z load them in N_LOAD.
    pub fn set_inputs(&mut self, x: u32, y: u32, z: u32) {
        self.m.inputs.copy_from_slice(&[x, y, z]);
    }

    /// Sets the START input.
    pub fn set_start(&mut self, start: bool) {
        self.m.start = start;
    }

    /// One rising clock edge.
    pub fn tick(&mut self) {
        self.m.tick();
    }

    /// Asynchronous reset: the controller returns to S0 and every IP pipeline empties.
    pub fn areset(&mut self) {
        self.m.areset();
    }

    /// The DONE output.
    pub fn done(&self) -> bool {
        self.m.is_done()
    }

    /// The NORM register (the block's output word).
    pub fn norm(&self) -> u32 {
        self.m.regs[self.norm].q()
    }

    /// The controller's current state (S0, N_LOAD, N_MUL, ..., N_DONE).
    pub fn state_name(&self) -> &'static str {
        self.m.design().states[self.m.state as usize].name
    }

    /// A register of the block by thesis name (X, Y, Z, X2, Y2, Z2, SUMxy, SUMxyz, NORM).
    pub fn reg(&self, name: &str) -> Result<u32, NameError> {
        let d = self.m.design();
        d.reg_id(name)
            .map(|r| self.m.regs[r as usize].q())
            .ok_or_else(|| self.name_error(name, NameKind::Register))
    }

    /// The `q` port of an IP core by thesis name (MULT1..3, ADDER1, ADDER2, SQR_ROOT1).
    pub fn core_q(&self, name: &str) -> Result<u32, NameError> {
        let d = self.m.design();
        d.core_id(name)
            .map(|c| self.m.cores[c as usize].q())
            .ok_or_else(|| self.name_error(name, NameKind::Core))
    }

    /// Every register, core, control and status signal name of the block.
    pub fn names(&self) -> Vec<Name> {
        let mut v = Vec::new();
        crate::unit::names::design_names(self.m.design(), "", &mut v);
        v
    }

    fn name_error(&self, name: &str, asked: NameKind) -> NameError {
        crate::unit::names::error(&self.names(), name, asked)
    }

    /// Clock edges from the first edge that samples START high to the edge after which
    /// DONE is high, with START held high (see the timing convention above):
    /// `1 + 1 + (mul + 1) + 1 + (add + 1) + 1 + (add + 1) + 1 + (sqrt + 1) + 1`,
    /// 42 with the thesis's latencies (4.3.2).
    pub fn cycles_to_done(latencies: &Latencies) -> u64 {
        let l = |k| u64::from(latencies.of(k));
        // S0, N_LOAD, then each wait state counts latency + 1 edges and is followed by its
        // one-edge store state.
        1 + 1
            + (l(OpKind::Mul) + 1)
            + 1
            + (l(OpKind::Add) + 1)
            + 1
            + (l(OpKind::Add) + 1)
            + 1
            + (l(OpKind::Sqrt) + 1)
            + 1
    }
}
