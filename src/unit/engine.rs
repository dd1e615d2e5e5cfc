//! The register-transfer engine shared by the cycle-accurate and the untimed model.
//!
//! A [`Design`] is the structure of one thesis block: its registers, IP core instances and
//! counters with their thesis names, how they are wired (each register's `D` input and each
//! core's `a`/`b` inputs are a [`Src`]), and the controller's state table (the control
//! signals each state asserts and how it chooses the next state). A [`Machine`] holds the
//! state of one instance of a design.
//!
//! Both models walk the same state table and evaluate the same wiring with the same
//! [`Arith`]: [`Machine::tick`] advances one clock edge with real pipelines, while
//! [`Machine::step_untimed`] executes a whole state at once (a wait state costs its counted
//! cycles without simulating them, and a register fed by a core takes the core's result
//! directly). Since the controller loads no register while it waits, the operands a core
//! sees during the wait are exactly those the untimed model reads, so both give the same
//! bits and the same cycle count.

use std::sync::Arc;

use crate::arith::{Arith, OpKind};
use crate::blocks::{CHANGE_K, CMP_GT_6, CounterN, MUX_2TO1, RegN, Rom9};
use crate::ip::IpCore;

/// A control signal's index in its design.
pub type SigId = u16;

/// The source of a register's `D` input or a core's operand.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Src {
    /// A register's `Q`.
    Reg(u16),
    /// A core's `q`.
    Core(u16),
    /// A constant word (index into the machine's constants).
    Const(u16),
    /// The ROM of an axis (0 = ROMx, 1 = ROMy, 2 = ROMz) addressed by a counter.
    Rom(u8, u16),
    /// CHANGE_K of a counter.
    ChangeK(u16),
    /// MUX_2TO1: `sel` low gives the constant, high the register.
    MuxConstReg {
        /// The selection signal.
        sel: SigId,
        /// `D1`.
        d1: u16,
        /// `D2`.
        d2: u16,
    },
    /// MUX_2TO1 whose select is a static configuration bit (a build option of the unit):
    /// the constant when the bit equals `konst_when`, else the register.
    CfgMux {
        /// Index into the machine's configuration bits.
        bit: u8,
        /// The bit value that selects the constant.
        konst_when: bool,
        /// The constant.
        konst: u16,
        /// The register.
        reg: u16,
    },
    /// An external input port of the machine (set by its parent).
    Input(u8),
    /// A register of a child machine.
    Child(u8, u16),
}

/// What decides the next state.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Next {
    /// Unconditional.
    Go(u16),
    /// Stay while the counter differs from the state's target (the slowest enabled core's
    /// latency), then go on; the counter must be 0 on entry.
    Wait {
        /// The counting counter.
        counter: u16,
        /// Where to go once the counter reaches the target.
        then: u16,
    },
    /// The first true status wins; otherwise `default`.
    Cond(Vec<(u16, u16)>, u16),
    /// Stay until a child machine signals DONE.
    WaitChild {
        /// The child.
        child: u8,
        /// Where to go then.
        then: u16,
    },
    /// Stay forever (DONE).
    Halt,
}

/// A status signal: a comparator on a counter or register, or a child's DONE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusExpr {
    /// Counter equals a constant (CMP_x).
    CounterEq(u16, u32),
    /// Counter equals a latency of the configuration (OPx_CMP_y).
    CounterEqLatency(u16, OpKind),
    /// CMP_GT_6 of a counter.
    CounterGt6(u16),
    /// Bit 0 of a register equals 1 (CMP_1).
    RegIsOne(u16),
    /// Bit 0 of a core's `q` (a comparator core's result).
    CoreBit(u16),
    /// A child machine is in its DONE state.
    ChildDone(u8),
    /// The machine's START input port.
    Start,
    /// A static configuration bit (a build option of the unit).
    CfgBit(u8),
}

/// Which step of the algorithm a state belongs to, for per-phase cycle counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Phase {
    /// 4.3.3.1.
    Centroid,
    /// 4.3.3.2.
    Distance,
    /// 4.3.3.3.
    Covariance,
    /// 4.3.3.4, corrected covariance matrix.
    Shift,
    /// 4.3.3.4 and Appendix A, inverse of the shifted matrix.
    Inverse,
    /// 4.3.3.4, inverse power iteration (all but the norm computations).
    Eigenvector,
    /// Waiting for NORM_COMPUTATION (4.3.3.5).
    Norm,
    /// The final division by THETA, or the zero normal.
    Output,
}

impl Phase {
    /// Every phase, in order.
    pub const ALL: [Phase; 8] = [
        Phase::Centroid,
        Phase::Distance,
        Phase::Covariance,
        Phase::Shift,
        Phase::Inverse,
        Phase::Eigenvector,
        Phase::Norm,
        Phase::Output,
    ];
    /// The lower-case name used in JSON and tables.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Centroid => "centroid",
            Phase::Distance => "distance",
            Phase::Covariance => "covariance",
            Phase::Shift => "shift",
            Phase::Inverse => "inverse",
            Phase::Eigenvector => "eigenvector",
            Phase::Norm => "norm",
            Phase::Output => "output",
        }
    }
}

/// A register of a design.
#[derive(Clone, Debug)]
pub struct RegSpec {
    /// Thesis name.
    pub name: &'static str,
    /// Width in bits.
    pub bits: u32,
    /// Algorithm step it belongs to (its scope in a waveform).
    pub group: &'static str,
    /// Load signal.
    pub load: SigId,
    /// Clear signal.
    pub clear: SigId,
    /// `D` input.
    pub d: Src,
}

/// An IP core instance of a design.
#[derive(Clone, Debug)]
pub struct CoreSpec {
    /// Thesis name.
    pub name: &'static str,
    /// Operation.
    pub kind: OpKind,
    /// Algorithm step.
    pub group: &'static str,
    /// Enable signal.
    pub en: SigId,
    /// Operand `a`.
    pub a: Src,
    /// Operand `b`.
    pub b: Src,
}

/// A counter of a design.
#[derive(Clone, Debug)]
pub struct CounterSpec {
    /// Thesis name.
    pub name: &'static str,
    /// The thesis's width in bits (it grows if a configured latency does not fit).
    pub bits: u32,
    /// Algorithm step.
    pub group: &'static str,
    /// Increment signal (`Ld`).
    pub inc: SigId,
    /// Clear signal (`Rst`).
    pub clear: SigId,
}

/// A status signal of a design.
#[derive(Clone, Debug)]
pub struct StatusSpec {
    /// Thesis name.
    pub name: &'static str,
    /// How it is computed.
    pub expr: StatusExpr,
}

/// A controller state.
#[derive(Clone, Debug)]
pub struct StateSpec {
    /// Name, shown in waveforms.
    pub name: &'static str,
    /// Algorithm step, for cycle accounting.
    pub phase: Phase,
    /// The control signals this state asserts.
    pub asserts: Vec<SigId>,
    /// The transition.
    pub next: Next,
    /// What the state is for, for the documentation's state table.
    pub doc: &'static str,
}

/// The static structure of a block.
#[derive(Clone, Debug)]
pub struct Design {
    /// Block name.
    pub name: &'static str,
    /// Control signal names, indexed by [`SigId`].
    pub signals: Vec<&'static str>,
    /// Registers.
    pub regs: Vec<RegSpec>,
    /// IP cores.
    pub cores: Vec<CoreSpec>,
    /// Counters.
    pub counters: Vec<CounterSpec>,
    /// Status signals.
    pub statuses: Vec<StatusSpec>,
    /// Controller states; state 0 is S0, entered on reset.
    pub states: Vec<StateSpec>,
    /// Names of the constants, indexed by `Src::Const`.
    pub constants: Vec<&'static str>,
    /// The child machines' designs, their START signal and their data inputs.
    pub children: Vec<ChildSpec>,
    /// Index of the DONE state.
    pub done_state: u16,
    /// Whether the controller is held in S0 while its START input is low (a child block).
    pub gated: bool,
}

/// A child block instance (NORM_COMPUTATION inside the unit).
#[derive(Clone, Debug)]
pub struct ChildSpec {
    /// Instance name.
    pub name: &'static str,
    /// Its design.
    pub design: Arc<Design>,
    /// The parent's signal that drives the child's START.
    pub start: SigId,
    /// The parent's sources of the child's input ports.
    pub inputs: Vec<Src>,
}

impl Design {
    /// Looks a control signal up by name.
    pub fn signal_id(&self, name: &str) -> Option<SigId> {
        self.signals
            .iter()
            .position(|&s| s == name)
            .map(|i| i as SigId)
    }
    /// Looks a register up by name.
    pub fn reg_id(&self, name: &str) -> Option<u16> {
        self.regs
            .iter()
            .position(|r| r.name == name)
            .map(|i| i as u16)
    }
    /// Looks a core up by name.
    pub fn core_id(&self, name: &str) -> Option<u16> {
        self.cores
            .iter()
            .position(|r| r.name == name)
            .map(|i| i as u16)
    }
    /// Looks a counter up by name.
    pub fn counter_id(&self, name: &str) -> Option<u16> {
        self.counters
            .iter()
            .position(|r| r.name == name)
            .map(|i| i as u16)
    }
    /// Looks a state up by name.
    pub fn state_id(&self, name: &str) -> Option<u16> {
        self.states
            .iter()
            .position(|r| r.name == name)
            .map(|i| i as u16)
    }
    /// Looks a status up by name.
    pub fn status_id(&self, name: &str) -> Option<u16> {
        self.statuses
            .iter()
            .position(|r| r.name == name)
            .map(|i| i as u16)
    }
}

/// A state's actions, resolved to indices once per machine.
#[derive(Clone, Debug, Default)]
struct Plan {
    loads: Vec<(u16, Src)>,
    clears: Vec<u16>,
    incs: Vec<u16>,
    counter_clears: Vec<u16>,
    enables: Vec<u16>,
    /// The latency a wait state counts to (0 for other states).
    wait_target: u32,
    controls: [u64; 4],
    starts: Vec<u8>,
}

/// Per-configuration values of a machine.
#[derive(Clone, Debug)]
pub struct MachineConfig {
    /// Constant words, indexed like [`Design::constants`].
    pub constants: Vec<u32>,
    /// Static configuration bits for [`Src::CfgMux`].
    pub cfg_bits: Vec<bool>,
    /// Latency of each core, indexed like [`Design::cores`].
    pub latencies: Vec<u32>,
    /// The thesis's default latencies, overridden per kind.
    pub per_kind: [u32; 8],
    /// The value `N_EQS_255` compares N_CNT with (N_MAX - 1).
    pub n_last: u32,
    /// The child machines' configurations.
    pub children: Vec<MachineConfig>,
}

/// Index of an op kind into [`MachineConfig::per_kind`].
pub fn kind_index(k: OpKind) -> usize {
    match k {
        OpKind::Add => 0,
        OpKind::Sub => 1,
        OpKind::Mul => 2,
        OpKind::Div => 3,
        OpKind::Lt | OpKind::Le => 4,
        OpKind::Sqrt => 5,
        OpKind::Abs => 6,
    }
}

/// The parts of a machine that do not change while it runs.
#[derive(Debug)]
pub struct Static {
    /// The design.
    pub design: Arc<Design>,
    /// The configuration.
    pub cfg: MachineConfig,
    plans: Vec<Plan>,
    counter_bits: Vec<u32>,
    children: Vec<Arc<Static>>,
    arith: Arith,
}

impl Static {
    /// Resolves a design under a configuration.
    pub fn new(design: Arc<Design>, cfg: MachineConfig, arith: Arith) -> Arc<Self> {
        let mut plans = Vec::with_capacity(design.states.len());
        for st in &design.states {
            let mut p = Plan::default();
            for &s in &st.asserts {
                p.controls[(s / 64) as usize] |= 1 << (s % 64);
            }
            let on = |s: SigId| st.asserts.contains(&s);
            for (i, r) in design.regs.iter().enumerate() {
                if on(r.clear) {
                    p.clears.push(i as u16);
                } else if on(r.load) {
                    p.loads.push((i as u16, r.d));
                }
            }
            for (i, c) in design.counters.iter().enumerate() {
                if on(c.clear) {
                    p.counter_clears.push(i as u16);
                } else if on(c.inc) {
                    p.incs.push(i as u16);
                }
            }
            for (i, c) in design.cores.iter().enumerate() {
                if on(c.en) {
                    p.enables.push(i as u16);
                    p.wait_target = p.wait_target.max(cfg.latencies[i]);
                }
            }
            for (i, c) in design.children.iter().enumerate() {
                if on(c.start) {
                    p.starts.push(i as u8);
                }
            }
            plans.push(p);
        }
        // A wait counter must be able to reach the longest latency it counts.
        let mut max_target = vec![0u32; design.counters.len()];
        for (st, p) in design.states.iter().zip(&plans) {
            if let Next::Wait { counter, .. } = st.next {
                let m = &mut max_target[counter as usize];
                *m = (*m).max(p.wait_target);
            }
        }
        let counter_bits = design
            .counters
            .iter()
            .zip(&max_target)
            .map(|(c, &m)| counter_bits_for(c.bits, m))
            .collect();
        let children = design
            .children
            .iter()
            .zip(&cfg.children)
            .map(|(c, cc)| Static::new(c.design.clone(), cc.clone(), arith))
            .collect();
        Arc::new(Self {
            design,
            cfg,
            plans,
            counter_bits,
            children,
            arith,
        })
    }

    /// The arithmetic.
    pub fn arith(&self) -> &Arith {
        &self.arith
    }

    /// The latency a wait state counts to (0 for other states).
    pub fn wait_target(&self, state: u16) -> u32 {
        self.plans[state as usize].wait_target
    }

    /// Whether state `state` asserts control signal `s`.
    #[inline]
    pub fn asserts(&self, state: u16, s: SigId) -> bool {
        self.plans[state as usize].controls[(s / 64) as usize] >> (s % 64) & 1 == 1
    }

    /// The width each counter was built with.
    pub fn counter_bits(&self) -> &[u32] {
        &self.counter_bits
    }

    /// The child blocks' static parts.
    pub fn children(&self) -> &[Arc<Static>] {
        &self.children
    }
}

/// The state of one instance of a design.
#[derive(Clone, Debug)]
pub struct Machine {
    st: Arc<Static>,
    /// Registers, indexed like the design's.
    pub regs: Vec<RegN>,
    /// IP cores.
    pub cores: Vec<IpCore>,
    /// Counters.
    pub counters: Vec<CounterN>,
    /// Current controller state.
    pub state: u16,
    /// Child machines.
    pub children: Vec<Machine>,
    /// ROM contents (ROMx, ROMy, ROMz).
    pub roms: [Rom9; 3],
    /// External input ports (set by the parent before each edge).
    pub inputs: Vec<u32>,
    /// START input (set by the parent before each edge).
    pub start: bool,
    /// A gated machine held in S0 with everything cleared: further edges change nothing.
    idle: bool,
    /// Set for the untimed model: a comparator core's result is computed when it is read.
    pub untimed: bool,
    scratch_loads: Vec<(u16, u32)>,
    scratch_ops: Vec<(u16, u32, u32)>,
}

fn counter_bits_for(base: u32, max_target: u32) -> u32 {
    let need = 32 - max_target.leading_zeros();
    base.max(need)
}

impl Machine {
    /// A machine just after reset, in state S0.
    pub fn new(st: Arc<Static>) -> Self {
        let design = &st.design;
        let regs = design.regs.iter().map(|r| RegN::new(r.bits)).collect();
        let cores = design
            .cores
            .iter()
            .zip(&st.cfg.latencies)
            .map(|(c, &l)| IpCore::new(c.kind, l))
            .collect();
        let counters = st.counter_bits.iter().map(|&b| CounterN::new(b)).collect();
        let children = st
            .children
            .iter()
            .map(|c| Machine::new(c.clone()))
            .collect();
        let n_inputs = design
            .regs
            .iter()
            .filter_map(|r| match r.d {
                Src::Input(k) => Some(k as usize + 1),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        Self {
            st,
            regs,
            cores,
            counters,
            state: 0,
            children,
            roms: [Rom9::default(); 3],
            inputs: vec![0; n_inputs],
            start: false,
            idle: false,
            untimed: false,
            scratch_loads: Vec::with_capacity(32),
            scratch_ops: Vec::with_capacity(32),
        }
    }

    /// The static part.
    pub fn statics(&self) -> &Arc<Static> {
        &self.st
    }

    /// The design.
    pub fn design(&self) -> &Design {
        &self.st.design
    }

    /// The arithmetic.
    pub fn arith(&self) -> &Arith {
        &self.st.arith
    }

    /// Asynchronous reset: the controller goes to S0 and every IP pipeline empties.
    /// Registers and counters are cleared by S0 on the next edge.
    pub fn areset(&mut self) {
        self.state = 0;
        self.idle = false;
        for c in &mut self.cores {
            c.areset();
        }
        for ch in &mut self.children {
            ch.areset();
        }
    }

    /// Whether the controller is in its DONE state.
    #[inline]
    pub fn is_done(&self) -> bool {
        self.state == self.st.design.done_state
    }

    /// The phase of the current state.
    #[inline]
    pub fn phase(&self) -> Phase {
        self.st.design.states[self.state as usize].phase
    }

    /// Whether control signal `s` is asserted in the current state.
    #[inline]
    pub fn control(&self, s: SigId) -> bool {
        self.st.asserts(self.state, s)
    }

    /// The value of status signal `i` now.
    pub fn status(&self, i: u16) -> bool {
        self.eval_status(self.st.design.statuses[i as usize].expr)
    }

    /// The constant a counter comparator compares with under this configuration.
    pub fn status_constant(&self, i: u16) -> Option<u32> {
        match self.st.design.statuses[i as usize].expr {
            StatusExpr::CounterEq(_, 255) => Some(self.st.cfg.n_last),
            StatusExpr::CounterEq(_, k) => Some(k),
            StatusExpr::CounterEqLatency(_, kind) => Some(self.st.cfg.per_kind[kind_index(kind)]),
            _ => None,
        }
    }

    #[inline]
    fn eval_status(&self, e: StatusExpr) -> bool {
        let cfg = &self.st.cfg;
        match e {
            // N_CMP_255 follows the configured N_MAX.
            StatusExpr::CounterEq(c, 255) => self.counters[c as usize].q() == cfg.n_last,
            StatusExpr::CounterEq(c, k) => self.counters[c as usize].q() == k,
            StatusExpr::CounterEqLatency(c, kind) => {
                self.counters[c as usize].q() == cfg.per_kind[kind_index(kind)]
            }
            StatusExpr::CounterGt6(c) => CMP_GT_6::gt(self.counters[c as usize].q()),
            StatusExpr::RegIsOne(r) => self.regs[r as usize].q() & 1 == 1,
            StatusExpr::CoreBit(c) if self.untimed => self.eval_untimed(Src::Core(c)) & 1 == 1,
            StatusExpr::CoreBit(c) => self.cores[c as usize].q() & 1 == 1,
            StatusExpr::ChildDone(ch) => self.children[ch as usize].is_done(),
            StatusExpr::Start => self.start,
            StatusExpr::CfgBit(b) => cfg.cfg_bits[b as usize],
        }
    }

    /// A source's value in the cycle-accurate model (cores give their `q`).
    #[inline]
    fn eval(&self, s: Src) -> u32 {
        let cfg = &self.st.cfg;
        match s {
            Src::Reg(r) => self.regs[r as usize].q(),
            Src::Core(c) => self.cores[c as usize].q(),
            Src::Const(k) => cfg.constants[k as usize],
            Src::Rom(axis, cnt) => self.roms[axis as usize].q(self.counters[cnt as usize].q()),
            Src::ChangeK(cnt) => CHANGE_K::q(
                self.st.arith.config().format,
                self.counters[cnt as usize].q(),
            ),
            Src::MuxConstReg { sel, d1, d2 } => MUX_2TO1::q(
                self.control(sel),
                cfg.constants[d1 as usize],
                self.regs[d2 as usize].q(),
            ),
            Src::CfgMux {
                bit,
                konst_when,
                konst,
                reg,
            } => MUX_2TO1::q(
                cfg.cfg_bits[bit as usize] == konst_when,
                self.regs[reg as usize].q(),
                cfg.constants[konst as usize],
            ),
            Src::Input(k) => self.inputs[k as usize],
            Src::Child(ch, r) => self.children[ch as usize].regs[r as usize].q(),
        }
    }

    /// A source's value in the untimed model: a core computes its operation on its current
    /// operands, which the cycle model's pipeline would be holding on `q` by now.
    #[inline]
    fn eval_untimed(&self, s: Src) -> u32 {
        match s {
            Src::Core(c) => {
                let spec = &self.st.design.cores[c as usize];
                let a = self.eval_untimed(spec.a);
                let b = self.eval_untimed(spec.b);
                self.st.arith.op(spec.kind, a, b)
            }
            other => self.eval(other),
        }
    }

    /// The next state; a gated machine whose START is low is held in S0 (a synchronous
    /// reset of its state register).
    fn next_state(&self) -> u16 {
        let st = &self.st;
        if st.design.gated && !self.start {
            return 0;
        }
        let spec = &st.design.states[self.state as usize];
        match &spec.next {
            Next::Go(s) => *s,
            Next::Wait { counter, then } => {
                if self.counters[*counter as usize].q() == st.plans[self.state as usize].wait_target
                {
                    *then
                } else {
                    self.state
                }
            }
            Next::Cond(list, default) => {
                for &(stat, to) in list {
                    if self.status(stat) {
                        return to;
                    }
                }
                *default
            }
            Next::WaitChild { child, then } => {
                if self.children[*child as usize].is_done() {
                    *then
                } else {
                    self.state
                }
            }
            Next::Halt => self.state,
        }
    }

    /// One rising clock edge of the cycle-accurate model.
    pub fn tick(&mut self) {
        let gated_idle = self.st.design.gated && !self.start && self.state == 0;
        if gated_idle && self.idle {
            return;
        }
        self.idle = gated_idle;
        let st: &Static = &self.st;
        let plan = &st.plans[self.state as usize];
        // Settle: every value below is read from the state before the edge.
        let next = self.next_state();
        let mut loads = std::mem::take(&mut self.scratch_loads);
        let mut ops = std::mem::take(&mut self.scratch_ops);
        loads.clear();
        ops.clear();
        for &(r, src) in &plan.loads {
            loads.push((r, self.eval(src)));
        }
        for &c in &plan.enables {
            let spec = &st.design.cores[c as usize];
            ops.push((c, self.eval(spec.a), self.eval(spec.b)));
        }
        for (ch, spec) in st.design.children.iter().enumerate() {
            for (k, &src) in spec.inputs.iter().enumerate() {
                let v = self.eval(src);
                self.children[ch].inputs[k] = v;
            }
            self.children[ch].start = plan.starts.contains(&(ch as u8));
        }
        // Edge.
        for &r in &plan.clears {
            self.regs[r as usize].clock(true, false, 0);
        }
        for &(r, v) in &loads {
            self.regs[r as usize].clock(false, true, v);
        }
        for &c in &plan.counter_clears {
            self.counters[c as usize].clock(true, false);
        }
        for &c in &plan.incs {
            self.counters[c as usize].clock(false, true);
        }
        for &(c, a, b) in &ops {
            self.cores[c as usize].clock_enabled(&st.arith, a, b);
        }
        for ch in &mut self.children {
            ch.tick();
        }
        self.state = next;
        self.scratch_loads = loads;
        self.scratch_ops = ops;
    }

    /// Executes the current state as a whole in the untimed model and returns the clock
    /// cycles the cycle-accurate model spends in it.
    pub fn step_untimed(&mut self) -> u64 {
        let st: &Static = &self.st;
        let si = self.state as usize;
        let plan = &st.plans[si];
        let spec = &st.design.states[si];
        let mut cycles = 1u64;
        let next = if st.design.gated && !self.start {
            0
        } else {
            match &spec.next {
                Next::Wait { counter, then } => {
                    // The counter runs from its value on entry up to the target.
                    let c = *counter as usize;
                    cycles = (plan.wait_target - self.counters[c].q()) as u64 + 1;
                    self.counters[c].force(plan.wait_target);
                    *then
                }
                Next::WaitChild { child, then } => {
                    let ch = *child as usize;
                    for (k, &src) in st.design.children[ch].inputs.iter().enumerate() {
                        let v = self.eval(src);
                        self.children[ch].inputs[k] = v;
                    }
                    self.children[ch].start = true;
                    let mut c = 0;
                    while !self.children[ch].is_done() {
                        c += self.children[ch].step_untimed();
                    }
                    cycles = c + 1;
                    *then
                }
                _ => self.next_state(),
            }
        };
        let mut loads = std::mem::take(&mut self.scratch_loads);
        loads.clear();
        for &(r, src) in &plan.loads {
            loads.push((r, self.eval_untimed(src)));
        }
        for &r in &plan.clears {
            self.regs[r as usize].clock(true, false, 0);
        }
        for &(r, v) in &loads {
            self.regs[r as usize].clock(false, true, v);
        }
        for &c in &plan.counter_clears {
            self.counters[c as usize].clock(true, false);
        }
        if !matches!(spec.next, Next::Wait { .. }) {
            for &c in &plan.incs {
                self.counters[c as usize].clock(false, true);
            }
        }
        // A child left in DONE returns to S0 once START drops, as in the cycle model.
        for (i, ch) in self.children.iter_mut().enumerate() {
            if !plan.starts.contains(&(i as u8)) && ch.state != 0 {
                ch.state = 0;
                ch.start = false;
            }
        }
        self.scratch_loads = loads;
        self.state = next;
        cycles
    }
}
