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
//! the compiled [`Program`] executes a whole state at once (a wait state costs its counted
//! cycles without simulating them, and a register fed by a core takes the core's result
//! directly). Since the controller loads no register while it waits, the operands a core
//! sees during the wait are exactly those the untimed model reads, so both give the same
//! bits and the same cycle count.

use std::sync::Arc;

use crate::arith::{Arith, Binary32Intel, Format, Narrow16Intel, OpKind};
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
    /// A multiplexer selected by control signals ([`Design::muxes`]).
    Mux(u16),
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

/// An input of a [`MuxSpec`]: a constant or a register.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MuxIn {
    /// A constant word (index into the machine's constants).
    Const(u16),
    /// A register's `Q`.
    Reg(u16),
}

/// A multiplexer (or a tree of them, flattened) whose selects are control signals: its
/// output is `d[i]`, where bit j of i is the value of `sel[j]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MuxSpec {
    /// Instance name.
    pub name: &'static str,
    /// For a tree whose first select picks one input when high: the name of the
    /// multiplexer of the other inputs on the remaining selects, on its `D1` side.
    pub inner: Option<&'static str>,
    /// Select signals, least significant first.
    pub sel: Vec<SigId>,
    /// Data inputs, `2^sel.len()` of them.
    pub d: Vec<MuxIn>,
}

impl MuxSpec {
    /// The input selected by the control signals `on` reports asserted.
    pub fn pick(&self, on: impl Fn(SigId) -> bool) -> MuxIn {
        let i = self
            .sel
            .iter()
            .enumerate()
            .fold(0, |i, (j, &s)| i | usize::from(on(s)) << j);
        self.d[i]
    }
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
    /// Multiplexers selected by control signals, indexed by `Src::Mux`.
    pub muxes: Vec<MuxSpec>,
    /// Names of the constants, indexed by `Src::Const`.
    pub constants: Vec<&'static str>,
    /// The child machines' designs, their START signal and their data inputs.
    pub children: Vec<ChildSpec>,
    /// Index of the DONE state.
    pub done_state: u16,
    /// Whether the controller is held in S0 while its START input is low (a child block).
    pub gated: bool,
    /// Names of the static configuration bits, indexed like [`MachineConfig::cfg_bits`]
    /// (the build options a [`Src::CfgMux`] or [`StatusExpr::CfgBit`] reads).
    pub cfg_names: Vec<&'static str>,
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
#[derive(Clone, Debug)]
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
    /// The enabled cores with their operands.
    ops: Vec<(u16, Src, Src)>,
    /// For a wait state whose every edge but the last repeats the same thing (no load,
    /// no clear, only its own counter counting, operands that nothing in the state
    /// changes): the counter, for [`Machine::advance`] and [`Machine::advance_wait`].
    repeat: Option<u16>,
    /// For a state that only waits for a child it holds started (nothing loaded,
    /// cleared, counted or enabled): the child, whose repeating wait edges can then run
    /// at once.
    waits_for: Option<u8>,
    phase: Phase,
}

/// A state's actions as the cycle model runs them: sources and statuses resolved, each
/// kind of action in a list of its own (a loop without a dispatch per action). Kept
/// apart from the plans, in a few cache lines per state.
#[derive(Debug)]
struct Fast {
    /// How [`Machine::advance`] runs a visit.
    visit: Visit,
    /// The transition.
    step: Step,
    /// Whether the edge may update registers, cores and counters one after another
    /// (no load or operand reads a register this state loads or clears, nor the `q` of
    /// a core it clocks) rather than settling every input first.
    in_place: bool,
    /// The children this state starts, one bit each.
    start_mask: u64,
    /// The loads by source: (register, core) for a core's `q`, then the rest.
    core_loads: Box<[(u16, u16)]>,
    other_loads: Box<[(u16, Opnd)]>,
    clears: Box<[u16]>,
    /// The enabled cores by operands: two registers, a register and a word, the rest.
    reg_reg_ops: Box<[(u16, OpKind, u16, u16)]>,
    reg_word_ops: Box<[(u16, OpKind, u16, u32)]>,
    other_ops: Box<[CoreOp]>,
    counter_clears: Box<[u16]>,
    incs: Box<[u16]>,
    /// Every load and every enabled core, for an edge that settles its inputs first.
    rloads: Box<[(u16, Opnd)]>,
    rops: Box<[CoreOp]>,
    /// Each child's input ports' sources.
    child_inputs: Box<[Box<[Opnd]>]>,
}

/// A status signal resolved for the cycle model: configured constants are read and
/// configuration bits are fixed, once per machine.
#[derive(Clone, Copy, Debug)]
enum StatusTest {
    CounterEq(u16, u32),
    CounterGt6(u16),
    RegIsOne(u16),
    CoreBit(u16),
    ChildDone(u8),
    Start,
    Fixed(bool),
}

/// [`Next`] resolved for the cycle model.
#[derive(Clone, Debug)]
enum Step {
    Go(u16),
    Wait {
        counter: u16,
        target: u32,
        then: u16,
    },
    Cond(Box<[(StatusTest, u16)]>, u16),
    WaitChild {
        child: u8,
        then: u16,
    },
    Halt,
}

/// A source resolved for one state: the multiplexer selects that the state or the
/// configuration fix are chosen and constants are read, once per machine.
#[derive(Clone, Copy, Debug)]
enum Opnd {
    Reg(u16),
    Core(u16),
    Word(u32),
    Rom(u8, u16),
    ChangeK(u16),
    Input(u8),
    Child(u8, u16),
}

/// An enabled core of a state with its resolved operands.
#[derive(Clone, Copy, Debug)]
struct CoreOp {
    core: u16,
    kind: OpKind,
    a: Opnd,
    b: Opnd,
}

/// How a visit of a state can run.
#[derive(Clone, Copy, Debug)]
enum Visit {
    /// Edge by edge.
    Edges,
    /// One edge that starts no child and updates in place (`Fast::in_place`): with the
    /// children idle, nothing but this machine's own registers, cores and counters.
    Plain,
    /// A wait state whose edges all repeat one another (`Plan::repeat`): the whole
    /// visit at once, its last edge included.
    Repeat {
        counter: u16,
        then: u16,
        target: u32,
        /// The counter's mask.
        mask: u32,
        /// Whether `then` is a [`Visit::Plain`] state of the same phase, whose edge the
        /// visit then runs too.
        fuse: bool,
    },
    /// A state that only holds a child started (`Plan::waits_for`): the child's run at
    /// once, then the edge that sees its DONE.
    Child { child: u8, then: u16 },
}

/// Per-configuration values of a machine.
#[derive(Clone, Debug, PartialEq)]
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
    /// CHANGE_K of every 4-bit count.
    change_k: [u32; 16],
    /// The cycle model's view of each state, indexed like `plans`.
    fast: Vec<Fast>,
    /// Each state's phase and [`Visit`], apart from the plans so that a run's dispatch
    /// reads a few cache lines.
    visits: Vec<(Visit, Phase)>,
}

/// `s` as the cycle model reads it in a state asserting `controls`.
fn resolve(s: Src, design: &Design, controls: &[u64; 4], cfg: &MachineConfig) -> Opnd {
    match s {
        Src::Reg(r) => Opnd::Reg(r),
        Src::Core(c) => Opnd::Core(c),
        Src::Const(k) => Opnd::Word(cfg.constants[k as usize]),
        Src::Rom(axis, c) => Opnd::Rom(axis, c),
        Src::ChangeK(c) => Opnd::ChangeK(c),
        Src::Mux(m) => match design.muxes[m as usize]
            .pick(|sel| controls[(sel / 64) as usize] >> (sel % 64) & 1 == 1)
        {
            MuxIn::Reg(r) => Opnd::Reg(r),
            MuxIn::Const(k) => Opnd::Word(cfg.constants[k as usize]),
        },
        Src::CfgMux {
            bit,
            konst_when,
            konst,
            reg,
        } => {
            if cfg.cfg_bits[bit as usize] == konst_when {
                Opnd::Word(cfg.constants[konst as usize])
            } else {
                Opnd::Reg(reg)
            }
        }
        Src::Input(k) => Opnd::Input(k),
        Src::Child(ch, r) => Opnd::Child(ch, r),
    }
}

/// The cycle model's view of state `spec` with plan `p`.
fn fast_of(
    design: &Design,
    cfg: &MachineConfig,
    spec: &StateSpec,
    p: &Plan,
    counter_bits: &[u32],
) -> Fast {
    assert!(design.children.len() <= 64, "at most 64 children");
    let test = |e: StatusExpr| match e {
        // N_CMP_255 follows the configured N_MAX.
        StatusExpr::CounterEq(c, 255) => StatusTest::CounterEq(c, cfg.n_last),
        StatusExpr::CounterEq(c, k) => StatusTest::CounterEq(c, k),
        StatusExpr::CounterEqLatency(c, kind) => {
            StatusTest::CounterEq(c, cfg.per_kind[kind_index(kind)])
        }
        StatusExpr::CounterGt6(c) => StatusTest::CounterGt6(c),
        StatusExpr::RegIsOne(r) => StatusTest::RegIsOne(r),
        StatusExpr::CoreBit(c) => StatusTest::CoreBit(c),
        StatusExpr::ChildDone(ch) => StatusTest::ChildDone(ch),
        StatusExpr::Start => StatusTest::Start,
        StatusExpr::CfgBit(b) => StatusTest::Fixed(cfg.cfg_bits[b as usize]),
    };
    let step = match &spec.next {
        &Next::Go(s) => Step::Go(s),
        &Next::Wait { counter, then } => Step::Wait {
            counter,
            target: p.wait_target,
            then,
        },
        Next::Cond(list, default) => Step::Cond(
            list.iter()
                .map(|&(stat, to)| (test(design.statuses[stat as usize].expr), to))
                .collect(),
            *default,
        ),
        &Next::WaitChild { child, then } => Step::WaitChild { child, then },
        Next::Halt => Step::Halt,
    };
    let resolve = |s: Src| resolve(s, design, &p.controls, cfg);
    let rloads: Box<[(u16, Opnd)]> = p.loads.iter().map(|&(r, d)| (r, resolve(d))).collect();
    let rops: Box<[CoreOp]> = p
        .ops
        .iter()
        .map(|&(c, a, b)| CoreOp {
            core: c,
            kind: design.cores[c as usize].kind,
            a: resolve(a),
            b: resolve(b),
        })
        .collect();
    let written = |o: Opnd| match o {
        Opnd::Reg(r) => p.loads.iter().any(|l| l.0 == r) || p.clears.contains(&r),
        _ => false,
    };
    let clocked = |o: Opnd| matches!(o, Opnd::Core(c) if p.enables.contains(&c));
    let in_place = !rloads.iter().any(|&(_, o)| written(o))
        && !rops
            .iter()
            .any(|op| written(op.a) || written(op.b) || clocked(op.a) || clocked(op.b));
    let start_mask = p.starts.iter().fold(0u64, |m, &c| m | 1 << c);
    let visit = match (p.repeat, p.waits_for, &spec.next) {
        (Some(counter), _, &Next::Wait { then, .. }) => Visit::Repeat {
            counter,
            then,
            target: p.wait_target,
            mask: counter_mask(counter_bits[counter as usize]),
            fuse: false,
        },
        (_, Some(child), &Next::WaitChild { then, .. }) => Visit::Child { child, then },
        _ if in_place && start_mask == 0 => Visit::Plain,
        _ => Visit::Edges,
    };
    let core_loads = rloads
        .iter()
        .filter_map(|&(r, o)| match o {
            Opnd::Core(c) => Some((r, c)),
            _ => None,
        })
        .collect();
    let other_loads = rloads
        .iter()
        .filter(|l| !matches!(l.1, Opnd::Core(_)))
        .copied()
        .collect();
    let reg_reg_ops = rops
        .iter()
        .filter_map(|op| match (op.a, op.b) {
            (Opnd::Reg(a), Opnd::Reg(b)) => Some((op.core, op.kind, a, b)),
            _ => None,
        })
        .collect();
    let reg_word_ops = rops
        .iter()
        .filter_map(|op| match (op.a, op.b) {
            (Opnd::Reg(a), Opnd::Word(b)) => Some((op.core, op.kind, a, b)),
            _ => None,
        })
        .collect();
    let other_ops = rops
        .iter()
        .filter(|op| !matches!((op.a, op.b), (Opnd::Reg(_), Opnd::Reg(_) | Opnd::Word(_))))
        .copied()
        .collect();
    let child_inputs = design
        .children
        .iter()
        .map(|c| c.inputs.iter().map(|&s| resolve(s)).collect())
        .collect();
    Fast {
        visit,
        step,
        in_place,
        start_mask,
        core_loads,
        other_loads,
        clears: p.clears.clone().into(),
        reg_reg_ops,
        reg_word_ops,
        other_ops,
        counter_clears: p.counter_clears.clone().into(),
        incs: p.incs.clone().into(),
        rloads,
        rops,
        child_inputs,
    }
}

impl Static {
    /// Resolves a design under a configuration.
    pub fn new(design: Arc<Design>, cfg: MachineConfig, arith: Arith) -> Arc<Self> {
        let mut plans = Vec::with_capacity(design.states.len());
        for st in &design.states {
            let mut p = Plan {
                loads: vec![],
                clears: vec![],
                incs: vec![],
                counter_clears: vec![],
                enables: vec![],
                wait_target: 0,
                controls: [0; 4],
                starts: vec![],
                ops: vec![],
                repeat: None,
                waits_for: None,
                phase: st.phase,
            };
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
            p.ops = p
                .enables
                .iter()
                .map(|&c| {
                    let spec = &design.cores[c as usize];
                    (c, spec.a, spec.b)
                })
                .collect();
            p.phase = st.phase;
            if let Next::Wait { counter, .. } = st.next {
                // Operands that stay put while only `counter` counts.
                let steady = |s: Src| match s {
                    Src::Reg(_) | Src::Const(_) | Src::Mux(_) | Src::CfgMux { .. } => true,
                    Src::Rom(_, c) | Src::ChangeK(c) => c != counter,
                    Src::Core(_) | Src::Input(_) | Src::Child(..) => false,
                };
                let quiet = p.loads.is_empty()
                    && p.clears.is_empty()
                    && p.counter_clears.is_empty()
                    && p.incs == [counter]
                    && p.starts.is_empty()
                    && p.ops.iter().all(|&(_, a, b)| steady(a) && steady(b));
                if quiet {
                    p.repeat = Some(counter);
                }
            }
            if let Next::WaitChild { child, .. } = st.next
                && p.loads.is_empty()
                && p.clears.is_empty()
                && p.counter_clears.is_empty()
                && p.incs.is_empty()
                && p.ops.is_empty()
                && p.starts == [child]
            {
                p.waits_for = Some(child);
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
        let counter_bits: Vec<u32> = design
            .counters
            .iter()
            .zip(&max_target)
            .map(|(c, &m)| counter_bits_for(c.bits, m))
            .collect();
        let mut fast: Vec<Fast> = design
            .states
            .iter()
            .zip(&plans)
            .map(|(spec, p)| fast_of(&design, &cfg, spec, p, &counter_bits))
            .collect();
        for i in 0..fast.len() {
            if let Visit::Repeat { then, .. } = fast[i].visit {
                let store = matches!(fast[then as usize].visit, Visit::Plain)
                    && plans[then as usize].phase == plans[i].phase;
                if let Visit::Repeat { fuse, .. } = &mut fast[i].visit {
                    *fuse = store;
                }
            }
        }
        let visits = fast
            .iter()
            .zip(&plans)
            .map(|(f, p)| (f.visit, p.phase))
            .collect();
        // Children of one design and configuration share their static part.
        let mut children: Vec<Arc<Static>> = Vec::new();
        for (c, cc) in design.children.iter().zip(&cfg.children) {
            let same = children
                .iter()
                .find(|s| Arc::ptr_eq(&s.design, &c.design) && s.cfg == *cc)
                .cloned();
            children.push(same.unwrap_or_else(|| Static::new(c.design.clone(), cc.clone(), arith)));
        }
        let format = arith.config().format;
        let change_k = std::array::from_fn(|k| CHANGE_K::q(format, k as u32));
        Arc::new(Self {
            design,
            cfg,
            plans,
            counter_bits,
            children,
            arith,
            change_k,
            fast,
            visits,
        })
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
    /// Each core's last operands and their result: a wait state feeds a core the same
    /// operands on every edge, which then compute once. The arithmetic is the machine's
    /// and never changes, so it is no part of the key.
    memo: Vec<(u32, u32, u32)>,
}

/// `kind` on `a`, `b`, computed unless `memo` holds these operands already.
#[inline(always)]
fn remembered(memo: &mut (u32, u32, u32), arith: &Arith, kind: OpKind, a: u32, b: u32) -> u32 {
    if memo.0 == a && memo.1 == b {
        return memo.2;
    }
    let r = arith.op(kind, a, b);
    *memo = (a, b, r);
    r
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
        // Operands 0 and 0 with their true result: a valid entry from the start.
        let memo = design
            .cores
            .iter()
            .map(|c| (0, 0, st.arith.op(c.kind, 0, 0)))
            .collect();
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
            memo,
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
        self.st.visits[self.state as usize].1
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
    #[inline(always)]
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
            Src::Mux(m) => match self.st.design.muxes[m as usize].pick(|s| self.control(s)) {
                MuxIn::Reg(r) => self.regs[r as usize].q(),
                MuxIn::Const(k) => cfg.constants[k as usize],
            },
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
    #[cfg(test)]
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

    /// [`Machine::next_state`] from the resolved transition.
    #[inline(always)]
    fn next_timed(&self, f: &Fast) -> u16 {
        if self.st.design.gated && !self.start {
            return 0;
        }
        match &f.step {
            &Step::Go(s) => s,
            &Step::Wait {
                counter,
                target,
                then,
            } => {
                if self.counters[counter as usize].q() == target {
                    then
                } else {
                    self.state
                }
            }
            Step::Cond(list, default) => {
                for &(t, to) in list.iter() {
                    if self.test(t) {
                        return to;
                    }
                }
                *default
            }
            &Step::WaitChild { child, then } => {
                if self.children[child as usize].is_done() {
                    then
                } else {
                    self.state
                }
            }
            Step::Halt => self.state,
        }
    }

    /// A resolved status signal's value now.
    #[inline]
    fn test(&self, t: StatusTest) -> bool {
        match t {
            StatusTest::CounterEq(c, k) => self.counters[c as usize].q() == k,
            StatusTest::CounterGt6(c) => CMP_GT_6::gt(self.counters[c as usize].q()),
            StatusTest::RegIsOne(r) => self.regs[r as usize].q() & 1 == 1,
            StatusTest::CoreBit(c) if self.untimed => self.eval_untimed(Src::Core(c)) & 1 == 1,
            StatusTest::CoreBit(c) => self.cores[c as usize].q() & 1 == 1,
            StatusTest::ChildDone(ch) => self.children[ch as usize].is_done(),
            StatusTest::Start => self.start,
            StatusTest::Fixed(b) => b,
        }
    }

    /// A resolved source's value in the cycle-accurate model.
    #[inline(always)]
    fn opnd(&self, o: Opnd) -> u32 {
        match o {
            Opnd::Reg(r) => self.regs[r as usize].q(),
            Opnd::Core(c) => self.cores[c as usize].q(),
            Opnd::Word(w) => w,
            Opnd::Rom(axis, cnt) => self.roms[axis as usize].q(self.counters[cnt as usize].q()),
            Opnd::ChangeK(cnt) => {
                self.st.change_k[(self.counters[cnt as usize].q() & 0xF) as usize]
            }
            Opnd::Input(k) => self.inputs[k as usize],
            Opnd::Child(ch, r) => self.children[ch as usize].regs[r as usize].q(),
        }
    }

    /// Whether the controller follows its state table: it is not gated, or its START
    /// is high (a gated machine with START low is held in S0).
    #[inline]
    fn running(&self) -> bool {
        !self.st.design.gated || self.start
    }

    /// Whether further edges with START low change nothing: a gated machine idle in S0.
    #[inline]
    fn quiescent(&self) -> bool {
        self.idle && !self.start && self.state == 0
    }

    /// One rising clock edge of the cycle-accurate model.
    pub fn tick(&mut self) {
        let gated_idle = self.st.design.gated && !self.start && self.state == 0;
        if gated_idle && self.idle {
            return;
        }
        self.idle = gated_idle;
        let running = self.running();
        let st: &Static = &self.st;
        let f = &st.fast[self.state as usize];
        // Settle: every value below is read from the state before the edge.
        let next = self.next_timed(f);
        match f.visit {
            // Only the child moves (this state does nothing else), reading the ports it
            // holds.
            Visit::Child { child, .. } if running && self.others_quiescent(child as usize) => {
                let c = child as usize;
                self.drive_inputs(c);
                self.children[c].start = true;
                self.children[c].tick();
            }
            // Children that are not started and stay idle read no input port on this
            // edge and change nothing on it.
            _ if f.start_mask == 0 && self.children_quiescent() => self.edge(),
            _ => {
                self.drive_children();
                self.edge();
                for ch in &mut self.children {
                    ch.tick();
                }
            }
        }
        self.state = next;
    }

    /// This machine's registers, cores and counters on the current state's edge.
    #[inline(always)]
    fn edge(&mut self) {
        if self.st.fast[self.state as usize].in_place {
            self.edge_in_place();
        } else {
            self.edge_settled();
        }
        self.edge_counters();
    }

    /// The counters on the current state's edge: clears, then increments.
    #[inline(always)]
    fn edge_counters(&mut self) {
        let st: &Static = &self.st;
        let f = &st.fast[self.state as usize];
        for &c in &f.counter_clears {
            self.counters[c as usize].clock(true, false);
        }
        for &c in &f.incs {
            self.counters[c as usize].clock(false, true);
        }
    }

    /// The registers and cores of an edge that is not `in_place`: every input settled
    /// first, then clocked.
    #[inline(never)]
    fn edge_settled(&mut self) {
        let st: &Static = &self.st;
        let f = &st.fast[self.state as usize];
        let mut loads = std::mem::take(&mut self.scratch_loads);
        let mut ops = std::mem::take(&mut self.scratch_ops);
        loads.clear();
        ops.clear();
        for &(r, o) in &f.rloads {
            loads.push((r, self.opnd(o)));
        }
        for (i, op) in f.rops.iter().enumerate() {
            ops.push((i as u16, self.opnd(op.a), self.opnd(op.b)));
        }
        for &r in &f.clears {
            self.regs[r as usize].clock(true, false, 0);
        }
        for &(r, v) in &loads {
            self.regs[r as usize].clock(false, true, v);
        }
        for &(i, a, b) in &ops {
            let op = &f.rops[i as usize];
            let r = st.arith.op(op.kind, a, b);
            self.memo[op.core as usize] = (a, b, r);
            self.cores[op.core as usize].push(r);
        }
        self.scratch_loads = loads;
        self.scratch_ops = ops;
    }

    /// Whether every child but `except` is idle with START low.
    #[inline(always)]
    fn others_quiescent(&self, except: usize) -> bool {
        let settled = |(i, c): (usize, &Machine)| i == except || c.quiescent();
        self.children.iter().enumerate().all(settled)
    }

    /// Whether every child is idle with START low.
    #[inline(always)]
    fn children_quiescent(&self) -> bool {
        self.children.iter().all(|c| c.quiescent())
    }

    /// Sets the children's START and input ports as the current state drives them
    /// (before the edge).
    #[inline(never)]
    fn drive_children(&mut self) {
        let mask = self.st.fast[self.state as usize].start_mask;
        for ch in 0..self.children.len() {
            let start = mask >> ch & 1 == 1;
            if start || !self.children[ch].idle {
                self.drive_inputs(ch);
            }
            self.children[ch].start = start;
        }
    }

    /// One edge of a [`Visit::Plain`] state whose children are idle and whose START (if
    /// gated) is high: [`Machine::tick`] without the children.
    #[inline(always)]
    fn plain_edge(&mut self) {
        let st: &Static = &self.st;
        let next = self.next_timed(&st.fast[self.state as usize]);
        self.edge_in_place();
        self.edge_counters();
        self.idle = false;
        self.state = next;
    }

    /// The registers and cores of an `in_place` state's edge, one after another: loads
    /// read the cores before they move and the counters before they count, and no core
    /// reads a register this edge writes. The counters are left to the caller.
    #[inline(always)]
    fn edge_in_place(&mut self) {
        let st: &Static = &self.st;
        let f = &st.fast[self.state as usize];
        for &(r, c) in &f.core_loads {
            let v = self.cores[c as usize].q();
            self.regs[r as usize].clock(false, true, v);
        }
        for &(r, o) in &f.other_loads {
            let v = self.opnd(o);
            self.regs[r as usize].clock(false, true, v);
        }
        for &r in &f.clears {
            self.regs[r as usize].clock(true, false, 0);
        }
        let ar = &st.arith;
        for &(c, kind, a, b) in &f.reg_reg_ops {
            let (a, b) = (self.regs[a as usize].q(), self.regs[b as usize].q());
            let r = remembered(&mut self.memo[c as usize], ar, kind, a, b);
            self.cores[c as usize].push(r);
        }
        for &(c, kind, a, b) in &f.reg_word_ops {
            let a = self.regs[a as usize].q();
            let r = remembered(&mut self.memo[c as usize], ar, kind, a, b);
            self.cores[c as usize].push(r);
        }
        for op in &f.other_ops {
            let (a, b) = (self.opnd(op.a), self.opnd(op.b));
            let r = remembered(&mut self.memo[op.core as usize], ar, op.kind, a, b);
            self.cores[op.core as usize].push(r);
        }
    }

    /// Runs the next edges of the current state, as many as can run at once: at least
    /// one and at most `max` (>= 1), every one with the controller in this state before
    /// it, or in the state after it if that has the same phase. Returns how many; the
    /// machine is then exactly as after that many [`Machine::tick`]s (registers,
    /// counters, pipelines, children).
    ///
    /// A wait state whose edges repeat one another (see `Plan::repeat`) runs its whole
    /// visit, the edge that leaves it included: every edge sees the same operands, so
    /// each enabled core takes one result as many times as there are edges, and the
    /// counter counts once per edge. A state that only holds a child started (see
    /// `Plan::waits_for`) runs the child up to its DONE at once, then the edge that sees
    /// it. Idle children change nothing on these edges; a child that is still settling
    /// after its START dropped ticks through its own few edges. A wait's visit also runs
    /// the edge of the state it goes to when that is a plain store of the same phase.
    #[inline(always)]
    pub fn advance(&mut self, max: u64) -> u64 {
        debug_assert!(max >= 1);
        let running = self.running();
        match self.st.visits[self.state as usize].0 {
            Visit::Repeat {
                counter,
                then,
                target,
                mask,
                fuse,
            } if running => self.run_repeat(counter, then, target, mask, fuse, max),
            Visit::Child { child, then } if running => {
                self.run_child_wait(child as usize, then, max)
            }
            Visit::Plain if running && self.children_quiescent() => {
                self.plain_edge();
                1
            }
            _ => {
                self.tick();
                1
            }
        }
    }

    /// Runs until DONE or `max` edges with [`Machine::advance`], adding each edge to
    /// `phases` (indexed like [`Phase::ALL`]) by the phase of the state it ran in;
    /// returns how many ran.
    pub fn run_phased(&mut self, max: u64, phases: &mut [u64; 8]) -> u64 {
        let done = self.st.design.done_state;
        let mut n = 0;
        while n < max && self.state != done {
            let p = self.st.visits[self.state as usize].1 as usize;
            let k = self.advance(max - n);
            phases[p] += k;
            n += k;
        }
        n
    }

    /// Runs until DONE or `max` edges; returns how many ran.
    #[inline(never)]
    fn run_edges(&mut self, max: u64) -> u64 {
        self.run_phased(max, &mut [0; 8])
    }

    /// [`Machine::advance`] in a repeating wait state.
    #[inline(always)]
    fn run_repeat(
        &mut self,
        counter: u16,
        then: u16,
        target: u32,
        mask: u32,
        fuse: bool,
        max: u64,
    ) -> u64 {
        let st: &Static = &self.st;
        let f = &st.fast[self.state as usize];
        let mask = mask as u64;
        let cnt = &mut self.counters[counter as usize];
        // The edges up to and including the one that sees the target.
        let visit = ((target as u64).wrapping_sub(cnt.q() as u64) & mask) + 1;
        let n = visit.min(max);
        // No operand reads this counter.
        cnt.force(((cnt.q() as u64 + n) & mask) as u32);
        let ar = &st.arith;
        for &(c, kind, a, b) in &f.reg_reg_ops {
            let (a, b) = (self.regs[a as usize].q(), self.regs[b as usize].q());
            let r = remembered(&mut self.memo[c as usize], ar, kind, a, b);
            self.cores[c as usize].push_n(r, n);
        }
        for &(c, kind, a, b) in &f.reg_word_ops {
            let a = self.regs[a as usize].q();
            let r = remembered(&mut self.memo[c as usize], ar, kind, a, b);
            self.cores[c as usize].push_n(r, n);
        }
        for op in &f.other_ops {
            let (a, b) = (self.opnd(op.a), self.opnd(op.b));
            let r = remembered(&mut self.memo[op.core as usize], ar, op.kind, a, b);
            self.cores[op.core as usize].push_n(r, n);
        }
        self.idle = false;
        self.settle_children(n, usize::MAX);
        if n < visit {
            return n;
        }
        self.state = then;
        // The state after a wait usually stores what it waited for: its edge runs here
        // when nothing but this machine takes part in it.
        if fuse && n < max && self.children_quiescent() {
            self.plain_edge();
            return n + 1;
        }
        n
    }

    /// [`Machine::advance`] in a state that only holds child `c` started.
    fn run_child_wait(&mut self, c: usize, then: u16, max: u64) -> u64 {
        // The parent drives the same ports on every edge: its registers hold while it
        // waits.
        self.drive_inputs(c);
        self.children[c].start = true;
        self.idle = false;
        let n = self.children[c].run_edges(max);
        if n == max {
            self.settle_children(n, c);
            return n;
        }
        // The child is DONE: the edge on which this state sees it, and on which the child,
        // START still high, holds in DONE.
        self.children[c].advance(1);
        self.settle_children(n + 1, c);
        self.state = then;
        n + 1
    }

    /// Sets child `ch`'s input ports from their sources as the current state reads them.
    #[inline]
    fn drive_inputs(&mut self, ch: usize) {
        let st: &Static = &self.st;
        let ports = &st.fast[self.state as usize].child_inputs[ch];
        for (k, &o) in ports.iter().enumerate() {
            let v = self.opnd(o);
            self.children[ch].inputs[k] = v;
        }
    }

    /// `n` edges of the children other than `except`, whose START this state holds
    /// low: each ticks (reading its ports) until it is idle, after which its edges
    /// change nothing.
    #[inline(always)]
    fn settle_children(&mut self, n: u64, except: usize) {
        if !self.others_quiescent(except) {
            self.settle_busy_children(n, except);
        }
    }

    #[inline(never)]
    fn settle_busy_children(&mut self, n: u64, except: usize) {
        for ch in 0..self.children.len() {
            if ch == except {
                continue;
            }
            self.children[ch].start = false;
            let mut k = 0;
            while k < n && !self.children[ch].quiescent() {
                if !self.children[ch].idle {
                    self.drive_inputs(ch);
                }
                self.children[ch].tick();
                k += 1;
            }
        }
    }

    /// Executes the current state as a whole in the untimed model and returns the clock
    /// cycles the cycle-accurate model spends in it: the oracle the compiled program is
    /// tested against.
    #[cfg(test)]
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

// ---------------------------------------------------------------------------------------
// The untimed model compiled.
//
// `Machine::step_untimed` interprets the design tables state by state, resolving every
// `Src` on every visit. `Program` resolves them once: every register, counter, constant,
// ROM word, input port and controller state of the machine and of its children gets a
// slot in one flat word array, and each chain of states that the controller walks without
// a data-dependent decision becomes one block of slot operations. Values the tables fix
// (constants, multiplexer selects that a state asserts, counters a state clears, the
// START a parent holds high) are propagated while compiling, so a wait state whose
// counter is known on entry costs a constant number of cycles and no operation, and a
// comparator on a known counter picks the next state at compile time. The operations
// and their order are those of `step_untimed`; only the bookkeeping is done once.
// ---------------------------------------------------------------------------------------

/// Number of word slots of a compiled program (registers, counters, constants, ROMs,
/// ports and temporaries of the machine and its children). A power of two, so that a
/// masked index needs no bounds check.
pub(crate) const SLOTS: usize = 1024;

/// A slot index.
pub(crate) type Slot = u16;

#[inline(always)]
fn ix(s: Slot) -> usize {
    s as usize & (SLOTS - 1)
}

/// Where one machine's elements live in the slot array.
#[derive(Clone, Debug)]
pub(crate) struct Layout {
    regs: Slot,
    counters: Slot,
    consts: Slot,
    roms: Slot,
    inputs: Slot,
    pub(crate) state: Slot,
    children: Vec<Layout>,
}

impl Layout {
    fn of(st: &Static, m_inputs: usize, next: &mut usize) -> Self {
        let d = &st.design;
        let mut take = |n: usize| {
            let s = *next as Slot;
            *next += n;
            s
        };
        let regs = take(d.regs.len());
        let counters = take(d.counters.len());
        let consts = take(d.constants.len());
        let roms = take(27);
        let inputs = take(m_inputs);
        let state = take(1);
        let children = st
            .children
            .iter()
            .zip(&d.children)
            .map(|(c, spec)| Layout::of(c, spec.inputs.len(), next))
            .collect();
        Self {
            regs,
            counters,
            consts,
            roms,
            inputs,
            state,
            children,
        }
    }
}

/// A status signal resolved to slots.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Test {
    /// `v[slot] == k`.
    Eq(Slot, u32),
    /// CMP_GT_6 of `v[slot]`.
    Gt6(Slot),
    /// Bit 0 of `v[slot]`.
    Bit0(Slot),
    /// Bit 0 of a comparator core's result on two slots.
    Core(OpKind, Slot, Slot),
}

/// One slot operation of a compiled block.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Op {
    Add(Slot, Slot, Slot),
    Sub(Slot, Slot, Slot),
    Mul(Slot, Slot, Slot),
    Div(Slot, Slot, Slot),
    Sqrt(Slot, Slot),
    Abs(Slot, Slot),
    Lt(Slot, Slot, Slot),
    Le(Slot, Slot, Slot),
    Copy(Slot, Slot),
    Set(Slot, u32),
    Mask(Slot, u32),
    /// A counter of unknown value increments: `v = (v + 1) & mask`.
    Inc(Slot, u32),
    /// ROM word at the address a counter holds: (dst, first ROM slot, counter).
    Rom(Slot, Slot, Slot),
    /// CHANGE_K of a counter.
    ChangeK(Slot, Slot),
    /// A wait state entered with its counter unknown.
    Wait {
        counter: Slot,
        target: u32,
        forced: u32,
        phase: u8,
    },
    /// Cycles known at compile time.
    Cycles(u8, u32),
    /// Runs a child from its current state to DONE (START held high); its cycles and one
    /// more go to `phase`.
    RunChild(u8, u8),
    /// Records a status (as 0 or 1) in a slot.
    Probe(Slot, Test),
}

/// The slot an operation writes, for the arithmetic and copy operations.
fn op_dst(o: &Op) -> Option<Slot> {
    match *o {
        Op::Add(d, ..)
        | Op::Sub(d, ..)
        | Op::Mul(d, ..)
        | Op::Div(d, ..)
        | Op::Lt(d, ..)
        | Op::Le(d, ..)
        | Op::Sqrt(d, _)
        | Op::Abs(d, _)
        | Op::Copy(d, _)
        | Op::Rom(d, ..)
        | Op::ChangeK(d, _) => Some(d),
        _ => None,
    }
}

/// Sort key grouping independent operations by kind.
fn op_rank(o: &Op) -> u8 {
    match o {
        Op::Copy(..) => 0,
        Op::Add(..) => 1,
        Op::Sub(..) => 2,
        Op::Mul(..) => 3,
        Op::Div(..) => 4,
        Op::Sqrt(..) => 5,
        Op::Abs(..) => 6,
        Op::Lt(..) => 7,
        Op::Le(..) => 8,
        _ => 9,
    }
}

/// A lowered operation: runs of one arithmetic kind, of copies or of stores become one
/// instruction over a range of operand triples.
#[derive(Clone, Copy, Debug)]
enum Inst {
    /// `v[d] = op(v[a], v[b])` for each triple of the range.
    Bin(OpKind, u32, u32),
    /// `v[d] = v[a]` for each triple of the range.
    Copy(u32, u32),
    /// `v[d] = k` for each pair of the range.
    Set(u32, u32),
    /// Anything else.
    One(Op),
}

fn lower(ops: &[Op], args: &mut Vec<[Slot; 3]>, sets: &mut Vec<(Slot, u32)>) -> Vec<Inst> {
    let mut out: Vec<Inst> = Vec::new();
    for &o in ops {
        let bin = match o {
            Op::Add(d, a, b) => Some((OpKind::Add, [d, a, b])),
            Op::Sub(d, a, b) => Some((OpKind::Sub, [d, a, b])),
            Op::Mul(d, a, b) => Some((OpKind::Mul, [d, a, b])),
            Op::Div(d, a, b) => Some((OpKind::Div, [d, a, b])),
            Op::Lt(d, a, b) => Some((OpKind::Lt, [d, a, b])),
            Op::Le(d, a, b) => Some((OpKind::Le, [d, a, b])),
            Op::Sqrt(d, a) => Some((OpKind::Sqrt, [d, a, a])),
            Op::Abs(d, a) => Some((OpKind::Abs, [d, a, a])),
            _ => None,
        };
        let end = args.len() as u32;
        match (bin, o, out.last_mut()) {
            (Some((k, t)), _, Some(Inst::Bin(lk, _, e))) if *lk == k && *e == end => {
                args.push(t);
                *e += 1;
            }
            (Some((k, t)), _, _) => {
                args.push(t);
                out.push(Inst::Bin(k, end, end + 1));
            }
            (None, Op::Copy(d, a), Some(Inst::Copy(_, e))) if *e == end => {
                args.push([d, a, a]);
                *e += 1;
            }
            (None, Op::Copy(d, a), _) => {
                args.push([d, a, a]);
                out.push(Inst::Copy(end, end + 1));
            }
            (None, Op::Set(d, k), last) => {
                let se = sets.len() as u32;
                sets.push((d, k));
                match last {
                    Some(Inst::Set(_, e)) if *e == se => *e += 1,
                    _ => out.push(Inst::Set(se, se + 1)),
                }
            }
            (None, o, _) => out.push(Inst::One(o)),
        }
    }
    out
}

/// The IP arithmetic as the compiled model calls it: [`Arith::op`] itself, or, for the
/// thesis's configuration (binary32, native backend, Intel conditioning), the same
/// operation with the configuration fixed at compile time so that it inlines into the
/// model's loop (the unit tests check it against [`Arith::op`] bit for bit).
pub(crate) trait Alu: Copy {
    /// One IP operation on raw bits.
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32;
    /// The number format (for CHANGE_K).
    fn format(&self) -> Format;
}

impl Alu for Arith {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        Arith::op(self, kind, a, b)
    }
    fn format(&self) -> Format {
        self.config().format
    }
}

impl Alu for Binary32Intel {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        Binary32Intel::op(self, kind, a, b)
    }
    #[inline(always)]
    fn format(&self) -> Format {
        Format::Binary32
    }
}

impl Alu for Narrow16Intel {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        Narrow16Intel::op(*self, kind, a, b)
    }
    #[inline(always)]
    fn format(&self) -> Format {
        Narrow16Intel::format(*self)
    }
}

/// An [`Alu`] that counts the operations it performs by kind (one per IP-core operation:
/// every arithmetic result, absolute value and comparison the controller asks for).
#[derive(Clone, Copy)]
struct Counting<'a, A> {
    alu: A,
    ops: &'a std::cell::Cell<[u64; 8]>,
}

impl<A: Alu> Alu for Counting<'_, A> {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        let mut n = self.ops.get();
        n[kind as usize] += 1;
        self.ops.set(n);
        self.alu.op(kind, a, b)
    }
    fn format(&self) -> Format {
        self.alu.format()
    }
}

/// How a block ends.
#[derive(Clone, Debug)]
pub(crate) enum Exit {
    Goto(u32),
    /// The first true test wins, else the default; evaluated before the last state's
    /// operations, as the controller decides on the values before the edge.
    Cond(Vec<(Test, u32)>, u32),
    /// The DONE state is reached.
    Done,
}

#[derive(Clone, Debug)]
pub(crate) struct Block {
    pub(crate) ops: Vec<Op>,
    /// Index into `ops` where `Exit::Cond` is evaluated.
    pub(crate) split: usize,
    pub(crate) exit: Exit,
    /// `ops[..split]` and `ops[split..]` lowered.
    pre: Vec<Inst>,
    post: Vec<Inst>,
}

/// The untimed model of a design compiled to blocks of slot operations (see the module
/// source for how): the same results, the same counters and the same cycle counts as
/// [`Machine::step_untimed`] run from S0 to DONE, with the bookkeeping done once.
#[derive(Debug)]
pub struct Program {
    pub(crate) arith: Arith,
    pub(crate) fast: Option<Binary32Intel>,
    /// Operand triples and stores of the lowered blocks.
    args: Vec<[Slot; 3]>,
    sets: Vec<(Slot, u32)>,
    pub(crate) blocks: Vec<Block>,
    /// The block that starts at each state (`u32::MAX`: none).
    pub(crate) state_block: Vec<u32>,
    pub(crate) children: Vec<Program>,
    pub(crate) layout: Layout,
    /// Slot values of a fresh machine (its and its children's constants).
    init: Vec<(Slot, u32)>,
    probes: Vec<Slot>,
    /// The generated kernel's parameters, when this program has its structure.
    pub(crate) kernel: Option<(usize, Box<[u32]>)>,
}

/// The words of one compiled untimed machine (see [`Program`]).
#[derive(Clone, Debug)]
pub struct UntimedState {
    v: Box<[u32; SLOTS]>,
}

impl UntimedState {
    /// Every slot word, to compare two runs whole.
    #[cfg(test)]
    pub(crate) fn words(&self) -> &[u32; SLOTS] {
        &self.v
    }

    /// Every slot word, to run a kernel on directly.
    #[cfg(test)]
    pub(crate) fn words_mut(&mut self) -> &mut [u32; SLOTS] {
        &mut self.v
    }
}

/// Most states a block unrolls before it jumps to a fresh one.
const MAX_BLOCK_STATES: usize = 2048;

struct Compiler<'a> {
    st: &'a Static,
    lay: &'a Layout,
    /// Whether START is held high (a child run by its parent).
    started: bool,
    /// The value of each slot where compile-time knowledge fixes it, and whether the
    /// slot still has to be written.
    known: Vec<Option<(u32, bool)>>,
    dirty: Vec<Slot>,
    temp_base: usize,
    temp_next: usize,
    temp_max: usize,
    blocks: Vec<Block>,
    state_block: Vec<u32>,
    work: Vec<(u16, u32)>,
    probes: &'a [(u16, u16, Slot)],
    cycles: [u64; 8],
}

/// A compiled source: a slot and, if known, its value.
#[derive(Clone, Copy)]
struct Val {
    slot: Slot,
    known: Option<u32>,
}

impl<'a> Compiler<'a> {
    fn fresh_knowledge(&mut self) {
        for k in self.known.iter_mut() {
            *k = None;
        }
        self.dirty.clear();
        self.mark_consts(self.lay.clone(), self.st);
    }

    fn mark_consts(&mut self, lay: Layout, st: &Static) {
        for (i, &c) in st.cfg.constants.iter().enumerate() {
            self.known[lay.consts as usize + i] = Some((c, false));
        }
        for (cl, cs) in lay.children.iter().zip(&st.children) {
            self.mark_consts(cl.clone(), cs);
        }
    }

    fn block_for(&mut self, state: u16) -> u32 {
        let b = self.state_block[state as usize];
        if b != u32::MAX {
            return b;
        }
        let id = self.blocks.len() as u32;
        self.blocks.push(Block {
            ops: vec![],
            split: 0,
            exit: Exit::Done,
            pre: vec![],
            post: vec![],
        });
        self.state_block[state as usize] = id;
        self.work.push((state, id));
        id
    }

    fn temp(&mut self) -> Slot {
        let s = self.temp_base + self.temp_next;
        self.temp_next += 1;
        self.temp_max = self.temp_max.max(self.temp_next);
        assert!(s < SLOTS, "design too large for the compiled untimed model");
        s as Slot
    }

    fn value(&self, s: Slot) -> Option<u32> {
        self.known[s as usize].map(|(v, _)| v)
    }

    fn val(&self, s: Slot) -> Val {
        Val {
            slot: s,
            known: self.value(s),
        }
    }

    /// Records that `dst` holds `v` from here on, written at the block's end.
    fn set_known(&mut self, dst: Slot, v: u32) {
        if self.known[dst as usize] == Some((v, false)) {
            return;
        }
        if !matches!(self.known[dst as usize], Some((_, true))) {
            self.dirty.push(dst);
        }
        self.known[dst as usize] = Some((v, true));
    }

    /// A slot an operation reads from memory: a pending write of it goes first.
    fn need(&mut self, ops: &mut Vec<Op>, s: Slot) -> Slot {
        if let Some((v, true)) = self.known[s as usize] {
            ops.push(Op::Set(s, v));
            self.known[s as usize] = Some((v, false));
        }
        s
    }

    fn forget(&mut self, dst: Slot) {
        self.known[dst as usize] = None;
    }

    fn flush(&mut self, ops: &mut Vec<Op>) {
        for s in std::mem::take(&mut self.dirty) {
            if let Some((v, true)) = self.known[s as usize] {
                ops.push(Op::Set(s, v));
                self.known[s as usize] = Some((v, false));
            }
        }
    }

    /// A source evaluated as the untimed model does, into `dst` (a fresh temporary when
    /// `None`), in the state `state`.
    fn src(&mut self, ops: &mut Vec<Op>, state: u16, s: Src, dst: Option<Slot>) -> Val {
        let lay = self.lay;
        let st = self.st;
        // Sources that are plain slots.
        let plain = match s {
            Src::Reg(r) => Some(lay.regs + r),
            Src::Const(k) => Some(lay.consts + k),
            Src::Input(k) => Some(lay.inputs + k as Slot),
            Src::Child(ch, r) => Some(lay.children[ch as usize].regs + r),
            Src::Mux(m) => Some(
                match st.design.muxes[m as usize].pick(|s| st.asserts(state, s)) {
                    MuxIn::Reg(r) => lay.regs + r,
                    MuxIn::Const(k) => lay.consts + k,
                },
            ),
            Src::CfgMux {
                bit,
                konst_when,
                konst,
                reg,
            } => Some(MUX_2TO1::q(
                st.cfg.cfg_bits[bit as usize] == konst_when,
                (lay.regs + reg) as u32,
                (lay.consts + konst) as u32,
            ) as Slot),
            _ => None,
        };
        if let Some(p) = plain {
            return match dst {
                None => self.val(p),
                Some(d) => {
                    match self.value(p) {
                        Some(v) => self.set_known(d, v),
                        None => {
                            ops.push(Op::Copy(d, p));
                            self.forget(d);
                        }
                    }
                    self.val(d)
                }
            };
        }
        let d = match dst {
            Some(d) => d,
            None => self.temp(),
        };
        match s {
            Src::Rom(axis, cnt) => {
                let c = lay.counters + cnt;
                let base = lay.roms + 9 * axis as Slot;
                match self.value(c) {
                    Some(a) => {
                        let a = a & 0xF;
                        if a < 9 {
                            return self.src_copy(ops, d, base + a as Slot);
                        }
                        self.set_known(d, 0);
                    }
                    None => {
                        ops.push(Op::Rom(d, base, c));
                        self.forget(d);
                    }
                }
            }
            Src::ChangeK(cnt) => {
                let c = lay.counters + cnt;
                match self.value(c) {
                    Some(k) => self.set_known(d, CHANGE_K::q(st.arith.config().format, k)),
                    None => {
                        ops.push(Op::ChangeK(d, c));
                        self.forget(d);
                    }
                }
            }
            Src::Core(c) => {
                let spec = &st.design.cores[c as usize];
                let a = self.src(ops, state, spec.a, None);
                let b = self.src(ops, state, spec.b, None);
                if let (Some(x), Some(y)) = (a.known, b.known) {
                    self.set_known(d, st.arith.op(spec.kind, x, y));
                } else {
                    let (a, b) = (self.need(ops, a.slot), self.need(ops, b.slot));
                    ops.push(match spec.kind {
                        OpKind::Add => Op::Add(d, a, b),
                        OpKind::Sub => Op::Sub(d, a, b),
                        OpKind::Mul => Op::Mul(d, a, b),
                        OpKind::Div => Op::Div(d, a, b),
                        OpKind::Sqrt => Op::Sqrt(d, a),
                        OpKind::Abs => Op::Abs(d, a),
                        OpKind::Lt => Op::Lt(d, a, b),
                        OpKind::Le => Op::Le(d, a, b),
                    });
                    self.forget(d);
                }
            }
            _ => unreachable!("plain sources are handled above"),
        }
        self.val(d)
    }

    fn src_copy(&mut self, ops: &mut Vec<Op>, d: Slot, p: Slot) -> Val {
        match self.value(p) {
            Some(v) => self.set_known(d, v),
            None => {
                ops.push(Op::Copy(d, p));
                self.forget(d);
            }
        }
        self.val(d)
    }

    /// The slots a source reads (through cores), for the same-state hazard check.
    fn reads(&self, s: Src, out: &mut Vec<Slot>) {
        let lay = self.lay;
        match s {
            Src::Reg(r) => out.push(lay.regs + r),
            Src::Core(c) => {
                let spec = &self.st.design.cores[c as usize];
                self.reads(spec.a, out);
                self.reads(spec.b, out);
            }
            Src::Rom(axis, cnt) => {
                out.push(lay.counters + cnt);
                out.extend((0..9).map(|i| lay.roms + 9 * axis as Slot + i));
            }
            Src::ChangeK(cnt) => out.push(lay.counters + cnt),
            // Every register input, whichever the state selects.
            Src::Mux(m) => {
                for &i in &self.st.design.muxes[m as usize].d {
                    if let MuxIn::Reg(r) = i {
                        out.push(lay.regs + r);
                    }
                }
            }
            Src::CfgMux { reg, .. } => out.push(lay.regs + reg),
            Src::Input(k) => out.push(lay.inputs + k as Slot),
            Src::Child(ch, r) => out.push(lay.children[ch as usize].regs + r),
            Src::Const(_) => {}
        }
    }

    /// A status as a test, or its value when compile-time knowledge fixes it.
    fn test(&mut self, ops: &mut Vec<Op>, state: u16, i: u16) -> Result<Test, bool> {
        let st = self.st;
        let lay = self.lay;
        let cfg = &st.cfg;
        let counter_eq = |this: &Self, c: u16, k: u32| {
            let s = lay.counters + c;
            this.value(s).map_or(Ok(Test::Eq(s, k)), |v| Err(v == k))
        };
        match st.design.statuses[i as usize].expr {
            StatusExpr::CounterEq(c, 255) => counter_eq(self, c, cfg.n_last),
            StatusExpr::CounterEq(c, k) => counter_eq(self, c, k),
            StatusExpr::CounterEqLatency(c, kind) => {
                counter_eq(self, c, cfg.per_kind[kind_index(kind)])
            }
            StatusExpr::CounterGt6(c) => {
                let s = lay.counters + c;
                self.value(s)
                    .map_or(Ok(Test::Gt6(s)), |v| Err(CMP_GT_6::gt(v)))
            }
            StatusExpr::RegIsOne(r) => {
                let s = lay.regs + r;
                self.value(s).map_or(Ok(Test::Bit0(s)), |v| Err(v & 1 == 1))
            }
            StatusExpr::CoreBit(c) => {
                let spec = &st.design.cores[c as usize];
                let a = self.src(ops, state, spec.a, None);
                let b = self.src(ops, state, spec.b, None);
                match (a.known, b.known) {
                    (Some(x), Some(y)) => Err(st.arith.op(spec.kind, x, y) & 1 == 1),
                    _ => {
                        let (a, b) = (self.need(ops, a.slot), self.need(ops, b.slot));
                        Ok(Test::Core(spec.kind, a, b))
                    }
                }
            }
            StatusExpr::ChildDone(ch) => {
                let s = lay.children[ch as usize].state;
                let done = st.children[ch as usize].design.done_state as u32;
                self.value(s)
                    .map_or(Ok(Test::Eq(s, done)), |v| Err(v == done))
            }
            StatusExpr::Start if self.started => Err(true),
            // An ungated machine's START port is never set in the untimed model.
            StatusExpr::Start => Err(false),
            StatusExpr::CfgBit(b) => Err(cfg.cfg_bits[b as usize]),
        }
    }

    /// The operations of state `s` after its transition is decided (`step_untimed`'s
    /// loads, clears, counter updates and child resets).
    fn state_ops(&mut self, ops: &mut Vec<Op>, s: u16, is_wait: bool) {
        let st = self.st;
        let lay = self.lay;
        let plan = &st.plans[s as usize];
        // Every load reads the values before the edge: when one load writes what another
        // reads, all go through temporaries.
        let dsts: Vec<Slot> = plan.loads.iter().map(|&(r, _)| lay.regs + r).collect();
        let mut hazard = false;
        for (j, &(_, src)) in plan.loads.iter().enumerate() {
            let mut r = Vec::new();
            self.reads(src, &mut r);
            if dsts
                .iter()
                .enumerate()
                .any(|(i, d)| i != j && r.contains(d))
            {
                hazard = true;
            }
        }
        let mut staged = Vec::new();
        let mark = ops.len();
        for &(r, src) in &plan.loads {
            let dst = lay.regs + r;
            let into = if hazard { self.temp() } else { dst };
            let v = self.src(ops, s, src, Some(into));
            staged.push((dst, v));
        }
        if !hazard {
            // The loads are independent: operations of one kind go together, so that the
            // lowered block runs them as one batch. What writes a temporary or a pending
            // value (read by the loads) goes first.
            let temp_base = self.temp_base as Slot;
            let mut tail = ops.split_off(mark);
            let is_prep =
                |o: &Op| matches!(o, Op::Set(..)) || op_dst(o).is_some_and(|d| d >= temp_base);
            let (mut prep, mut fin): (Vec<Op>, Vec<Op>) = tail.drain(..).partition(is_prep);
            fin.sort_by_key(op_rank);
            ops.append(&mut prep);
            ops.append(&mut fin);
        }
        for (i, &(dst, v)) in staged.iter().enumerate() {
            let r = plan.loads[i].0 as usize;
            let mask = st.design.regs[r].bits;
            let mask = if mask == 32 {
                u32::MAX
            } else {
                (1 << mask) - 1
            };
            match v.known {
                Some(x) => self.set_known(dst, x & mask),
                None => {
                    if v.slot != dst {
                        ops.push(Op::Copy(dst, v.slot));
                    }
                    if mask != u32::MAX {
                        ops.push(Op::Mask(dst, mask));
                    }
                    self.forget(dst);
                }
            }
        }
        for &r in &plan.clears {
            self.set_known(lay.regs + r, 0);
        }
        for &c in &plan.counter_clears {
            self.set_known(lay.counters + c, 0);
        }
        if !is_wait {
            for &c in &plan.incs {
                let slot = lay.counters + c;
                let mask = counter_mask(st.counter_bits[c as usize]);
                match self.value(slot) {
                    Some(v) => self.set_known(slot, (v + 1) & mask),
                    None => ops.push(Op::Inc(slot, mask)),
                }
            }
        }
        for (i, cl) in lay.children.iter().enumerate() {
            if !plan.starts.contains(&(i as u8)) {
                self.set_known(cl.state, 0);
            }
        }
        self.temp_next = 0;
    }

    fn build(&mut self, start: u16, id: u32) {
        self.fresh_knowledge();
        self.cycles = [0; 8];
        let st = self.st;
        let lay = self.lay;
        let mut ops = Vec::new();
        let mut cur = start;
        let mut count = 0;
        let (split, exit) = loop {
            if cur == st.design.done_state {
                self.set_known(lay.state, cur as u32);
                break (usize::MAX, Exit::Done);
            }
            if count == MAX_BLOCK_STATES {
                let b = self.block_for(cur);
                break (usize::MAX, Exit::Goto(b));
            }
            count += 1;
            let spec = &st.design.states[cur as usize];
            let phase = spec.phase as usize;
            for &(ps, status, slot) in self.probes {
                if ps == cur {
                    match self.test(&mut ops, cur, status) {
                        Ok(t) => {
                            ops.push(Op::Probe(slot, t));
                            self.forget(slot);
                        }
                        Err(v) => self.set_known(slot, v as u32),
                    }
                }
            }
            match &spec.next {
                Next::Go(n) => {
                    self.cycles[phase] += 1;
                    self.state_ops(&mut ops, cur, false);
                    cur = *n;
                }
                Next::Wait { counter, then } => {
                    let slot = lay.counters + counter;
                    let target = st.plans[cur as usize].wait_target;
                    let forced = target & counter_mask(st.counter_bits[*counter as usize]);
                    match self.value(slot) {
                        Some(v) => self.cycles[phase] += target.wrapping_sub(v) as u64 + 1,
                        None => {
                            ops.push(Op::Wait {
                                counter: slot,
                                target,
                                forced,
                                phase: phase as u8,
                            });
                            self.known[slot as usize] = Some((forced, false));
                        }
                    }
                    self.set_known(slot, forced);
                    self.state_ops(&mut ops, cur, true);
                    cur = *then;
                }
                Next::WaitChild { child, then } => {
                    let ch = *child as usize;
                    let cl = &lay.children[ch];
                    for (k, &src) in st.design.children[ch].inputs.iter().enumerate() {
                        self.src(&mut ops, cur, src, Some(cl.inputs + k as Slot));
                    }
                    self.temp_next = 0;
                    self.flush(&mut ops);
                    ops.push(Op::RunChild(*child, phase as u8));
                    for s in cl.regs as usize..=cl.state as usize {
                        self.known[s] = None;
                    }
                    self.mark_consts(cl.clone(), &st.children[ch]);
                    let done = st.children[ch].design.done_state as u32;
                    self.known[cl.state as usize] = Some((done, false));
                    self.state_ops(&mut ops, cur, false);
                    cur = *then;
                }
                Next::Cond(list, default) => {
                    let mut tests = Vec::new();
                    let mut fallback = *default;
                    for &(status, to) in list {
                        match self.test(&mut ops, cur, status) {
                            Ok(t) => tests.push((t, to)),
                            Err(false) => {}
                            Err(true) => {
                                fallback = to;
                                break;
                            }
                        }
                    }
                    self.temp_next = 0;
                    self.cycles[phase] += 1;
                    if tests.is_empty() {
                        self.state_ops(&mut ops, cur, false);
                        cur = fallback;
                        continue;
                    }
                    // Pending writes go before the decision, which reads memory.
                    self.flush(&mut ops);
                    let split = ops.len();
                    self.state_ops(&mut ops, cur, false);
                    let tests = tests
                        .into_iter()
                        .map(|(t, to)| (t, self.block_for(to)))
                        .collect();
                    let d = self.block_for(fallback);
                    break (split, Exit::Cond(tests, d));
                }
                Next::Halt => {
                    self.cycles[phase] += 1;
                    self.state_ops(&mut ops, cur, false);
                    let b = self.block_for(cur);
                    break (usize::MAX, Exit::Goto(b));
                }
            }
        };
        self.flush(&mut ops);
        for (p, &c) in self.cycles.iter().enumerate() {
            if c > 0 {
                ops.push(Op::Cycles(p as u8, c as u32));
            }
        }
        let split = split.min(ops.len());
        self.blocks[id as usize] = Block {
            ops,
            split,
            exit,
            pre: vec![],
            post: vec![],
        };
    }
}

fn counter_mask(bits: u32) -> u32 {
    (1u32 << bits) - 1
}

impl Program {
    /// Compiles a machine's design under its configuration. `probes` are (state, status)
    /// pairs: each time the model enters the state, the status's value (as 0 or 1) is
    /// recorded, readable with [`Program::probe`].
    pub fn new(st: &Static, probes: &[(u16, u16)]) -> Self {
        let mut next = 0;
        let layout = Layout::of(st, 0, &mut next);
        let probe_slots: Vec<Slot> = probes
            .iter()
            .map(|_| {
                next += 1;
                (next - 1) as Slot
            })
            .collect();
        let mut temp_base = next;
        let prog = Self::compile(st, &layout, false, probes, &probe_slots, &mut temp_base);
        let mut init = Vec::new();
        fn consts(st: &Static, lay: &Layout, init: &mut Vec<(Slot, u32)>) {
            for (i, &c) in st.cfg.constants.iter().enumerate() {
                init.push((lay.consts + i as Slot, c));
            }
            for (cs, cl) in st.children.iter().zip(&lay.children) {
                consts(cs, cl, init);
            }
        }
        consts(st, &layout, &mut init);
        let mut prog = Self { init, ..prog };
        prog.kernel = super::kernel_gen::kernel_params(&prog);
        prog
    }

    fn compile(
        st: &Static,
        lay: &Layout,
        started: bool,
        probes: &[(u16, u16)],
        probe_slots: &[Slot],
        temp_base: &mut usize,
    ) -> Self {
        let children: Vec<Program> = st
            .children
            .iter()
            .zip(&lay.children)
            .map(|(cs, cl)| Self::compile(cs, cl, true, &[], &[], temp_base))
            .collect();
        let probes: Vec<(u16, u16, Slot)> = probes
            .iter()
            .zip(probe_slots)
            .map(|(&(s, t), &slot)| (s, t, slot))
            .collect();
        let n = st.design.states.len();
        let mut c = Compiler {
            st,
            lay,
            started,
            known: vec![None; SLOTS],
            dirty: Vec::new(),
            temp_base: *temp_base,
            temp_next: 0,
            temp_max: 0,
            blocks: Vec::new(),
            state_block: vec![u32::MAX; n],
            work: Vec::new(),
            probes: &probes,
            cycles: [0; 8],
        };
        // A parent enters its children in whatever state they are in: every state of a
        // child starts a block; a top-level machine starts in S0.
        if started {
            for s in 0..n as u16 {
                c.block_for(s);
            }
        } else {
            c.block_for(0);
        }
        while let Some((s, id)) = c.work.pop() {
            c.build(s, id);
        }
        *temp_base += c.temp_max;
        let (mut args, mut sets) = (Vec::new(), Vec::new());
        let mut blocks = c.blocks;
        for b in &mut blocks {
            b.pre = lower(&b.ops[..b.split], &mut args, &mut sets);
            b.post = lower(&b.ops[b.split..], &mut args, &mut sets);
        }
        Self {
            arith: st.arith,
            fast: Binary32Intel::of(&st.arith),
            args,
            sets,
            blocks,
            state_block: c.state_block,
            children,
            layout: lay.clone(),
            init: Vec::new(),
            probes: probe_slots.to_vec(),
            kernel: None,
        }
    }

    /// A machine just after power-up: every register and counter 0, in S0.
    pub fn new_state(&self) -> UntimedState {
        let mut v = Box::new([0u32; SLOTS]);
        for &(s, c) in &self.init {
            v[ix(s)] = c;
        }
        UntimedState { v }
    }

    /// Loads ROMx, ROMy and ROMz.
    pub fn set_roms(&self, s: &mut UntimedState, roms: &[[u32; 9]; 3]) {
        for (a, rom) in roms.iter().enumerate() {
            for (i, &w) in rom.iter().enumerate() {
                s.v[ix(self.layout.roms + (9 * a + i) as Slot)] = w;
            }
        }
    }

    /// A register's word.
    pub fn reg(&self, s: &UntimedState, r: u16) -> u32 {
        s.v[ix(self.layout.regs + r)]
    }

    /// A counter's value.
    pub fn counter(&self, s: &UntimedState, c: u16) -> u32 {
        s.v[ix(self.layout.counters + c)]
    }

    /// The value probe `i` recorded last.
    pub fn probe(&self, s: &UntimedState, i: usize) -> bool {
        s.v[ix(self.probes[i])] & 1 == 1
    }

    /// Runs from S0 to DONE; returns the cycles the cycle-accurate model spends, per
    /// phase (indexed like [`Phase::ALL`]). Uses the generated straight-line kernel when
    /// it applies (the program has its structure and the binary32 native Intel-conditioned
    /// arithmetic), the interpreter otherwise.
    pub fn run(&self, s: &mut UntimedState) -> [u64; 8] {
        let mut cycles = [0u64; 8];
        if self.run_kernel(&mut s.v, &mut cycles) {
            return cycles;
        }
        self.run_interpreted(s)
    }

    /// The generated kernel on `v`, adding its cycles to `cycles`; false (and nothing
    /// run) when none applies.
    pub(crate) fn run_kernel(&self, v: &mut [u32; SLOTS], cycles: &mut [u64; 8]) -> bool {
        let Some((i, p)) = &self.kernel else {
            return false;
        };
        match (self.fast, self.arith.intel16()) {
            (Some(f), _) => super::generated::run(*i, f, p, v, cycles),
            (None, Some(f)) => super::generated::run(*i, f, p, v, cycles),
            (None, None) => false,
        }
    }

    /// Whether [`Program::run`] uses the generated straight-line kernel (the program has
    /// its structure and a native Intel-conditioned arithmetic).
    #[cfg(test)]
    pub fn uses_generated_kernel(&self) -> bool {
        self.kernel.is_some()
    }

    /// [`Program::run`] on the interpreter, whether or not the generated kernel applies.
    pub fn run_interpreted(&self, s: &mut UntimedState) -> [u64; 8] {
        match (self.fast, self.arith.intel16()) {
            (Some(f), _) => self.run_from_s0(f, s),
            // The 16-bit formats' Intel arithmetic inlined into the interpreter.
            (None, Some(f)) => self.run_from_s0(f, s),
            (None, None) => self.run_from_s0(self.arith, s),
        }
    }

    /// [`Program::run_interpreted`], counting the IP-core operations it performs by kind
    /// (indexed like [`OpKind::ALL`]).
    pub fn run_counting(&self, s: &mut UntimedState) -> ([u64; 8], [u64; 8]) {
        let ops = std::cell::Cell::new([0; 8]);
        let alu = Counting {
            alu: self.arith,
            ops: &ops,
        };
        let cycles = self.run_from_s0(alu, s);
        (cycles, ops.get())
    }

    /// The generated kernel on `s` (which must apply), counting the IP-core operations
    /// it performs by kind: fewer than [`Program::run_counting`]'s where it skips a
    /// periodic tail (`periodic.rs`).
    #[cfg(test)]
    pub(crate) fn run_kernel_counting(&self, s: &mut UntimedState) -> ([u64; 8], [u64; 8]) {
        let (i, p) = self.kernel.as_ref().expect("a generated kernel applies");
        let ops = std::cell::Cell::new([0; 8]);
        let mut cycles = [0u64; 8];
        let ran = match (self.fast, self.arith.intel16()) {
            (Some(f), _) => {
                super::generated::run(*i, Counting { alu: f, ops: &ops }, p, &mut s.v, &mut cycles)
            }
            (None, Some(f)) => {
                super::generated::run(*i, Counting { alu: f, ops: &ops }, p, &mut s.v, &mut cycles)
            }
            (None, None) => false,
        };
        assert!(ran, "the kernel's parameter table fits");
        (cycles, ops.get())
    }

    /// The interpreter from S0 to DONE with `alu`; the cycles per phase.
    fn run_from_s0<A: Alu>(&self, alu: A, s: &mut UntimedState) -> [u64; 8] {
        let mut cycles = [0u64; 8];
        self.exec(alu, &mut s.v, self.state_block[0], &mut cycles);
        cycles
    }

    fn exec<A: Alu>(&self, alu: A, v: &mut [u32; SLOTS], mut b: u32, cycles: &mut [u64; 8]) {
        loop {
            let blk = &self.blocks[b as usize];
            self.insts(alu, v, &blk.pre, cycles);
            let next = match &blk.exit {
                Exit::Goto(n) => *n,
                Exit::Cond(tests, d) => tests
                    .iter()
                    .find(|(t, _)| eval_test(alu, v, *t))
                    .map_or(*d, |&(_, n)| n),
                Exit::Done => {
                    self.insts(alu, v, &blk.post, cycles);
                    return;
                }
            };
            self.insts(alu, v, &blk.post, cycles);
            b = next;
        }
    }

    #[inline(always)]
    fn insts<A: Alu>(&self, alu: A, v: &mut [u32; SLOTS], insts: &[Inst], cycles: &mut [u64; 8]) {
        macro_rules! run {
            ($k:expr, $s:expr, $e:expr) => {
                for &[d, a, b] in &self.args[$s as usize..$e as usize] {
                    v[ix(d)] = alu.op($k, v[ix(a)], v[ix(b)]);
                }
            };
        }
        for inst in insts {
            match *inst {
                Inst::Bin(k, s, e) => match k {
                    OpKind::Add => run!(OpKind::Add, s, e),
                    OpKind::Sub => run!(OpKind::Sub, s, e),
                    OpKind::Mul => run!(OpKind::Mul, s, e),
                    OpKind::Div => run!(OpKind::Div, s, e),
                    OpKind::Sqrt => run!(OpKind::Sqrt, s, e),
                    OpKind::Abs => run!(OpKind::Abs, s, e),
                    OpKind::Lt => run!(OpKind::Lt, s, e),
                    OpKind::Le => run!(OpKind::Le, s, e),
                },
                Inst::Copy(s, e) => {
                    for &[d, a, _] in &self.args[s as usize..e as usize] {
                        v[ix(d)] = v[ix(a)];
                    }
                }
                Inst::Set(s, e) => {
                    for &(d, k) in &self.sets[s as usize..e as usize] {
                        v[ix(d)] = k;
                    }
                }
                Inst::One(op) => self.one(alu, v, op, cycles),
            }
        }
    }

    fn one<A: Alu>(&self, alu: A, v: &mut [u32; SLOTS], op: Op, cycles: &mut [u64; 8]) {
        let ar = &self.arith;
        match op {
            Op::Add(d, a, b) => v[ix(d)] = alu.op(OpKind::Add, v[ix(a)], v[ix(b)]),
            Op::Sub(d, a, b) => v[ix(d)] = alu.op(OpKind::Sub, v[ix(a)], v[ix(b)]),
            Op::Mul(d, a, b) => v[ix(d)] = alu.op(OpKind::Mul, v[ix(a)], v[ix(b)]),
            Op::Div(d, a, b) => v[ix(d)] = alu.op(OpKind::Div, v[ix(a)], v[ix(b)]),
            Op::Sqrt(d, a) => v[ix(d)] = alu.op(OpKind::Sqrt, v[ix(a)], v[ix(a)]),
            Op::Abs(d, a) => v[ix(d)] = alu.op(OpKind::Abs, v[ix(a)], v[ix(a)]),
            Op::Lt(d, a, b) => v[ix(d)] = alu.op(OpKind::Lt, v[ix(a)], v[ix(b)]),
            Op::Le(d, a, b) => v[ix(d)] = alu.op(OpKind::Le, v[ix(a)], v[ix(b)]),
            Op::Copy(d, a) => v[ix(d)] = v[ix(a)],
            Op::Set(d, k) => v[ix(d)] = k,
            Op::Mask(d, m) => v[ix(d)] &= m,
            Op::Inc(d, m) => v[ix(d)] = v[ix(d)].wrapping_add(1) & m,
            Op::Rom(d, base, c) => {
                let a = v[ix(c)] & 0xF;
                v[ix(d)] = if a < 9 { v[ix(base + a as Slot)] } else { 0 };
            }
            Op::ChangeK(d, c) => v[ix(d)] = CHANGE_K::q(ar.config().format, v[ix(c)]),
            Op::Wait {
                counter,
                target,
                forced,
                phase,
            } => {
                cycles[phase as usize & 7] += target.wrapping_sub(v[ix(counter)]) as u64 + 1;
                v[ix(counter)] = forced;
            }
            Op::Cycles(p, n) => cycles[p as usize & 7] += n as u64,
            Op::RunChild(ch, phase) => {
                let child = &self.children[ch as usize];
                let mut c = [0u64; 8];
                let at = v[ix(child.layout.state)] as usize;
                child.exec(alu, v, child.state_block[at], &mut c);
                cycles[phase as usize & 7] += c.iter().sum::<u64>() + 1;
            }
            Op::Probe(d, t) => v[ix(d)] = eval_test(alu, v, t) as u32,
        }
    }
}

#[inline(always)]
fn eval_test<A: Alu>(alu: A, v: &[u32; SLOTS], t: Test) -> bool {
    match t {
        Test::Eq(s, k) => v[ix(s)] == k,
        Test::Gt6(s) => CMP_GT_6::gt(v[ix(s)]),
        Test::Bit0(s) => v[ix(s)] & 1 == 1,
        Test::Core(kind, a, b) => alu.op(kind, v[ix(a)], v[ix(b)]) & 1 == 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{Kind, SplitMix64, neighbourhood};
    use crate::unit::{Config, Hardware};

    /// Runs `step_untimed` from S0 to DONE; returns the cycles per phase.
    fn interpret(m: &mut Machine) -> [u64; 8] {
        m.state = 0;
        let mut c = [0u64; 8];
        while !m.is_done() {
            let p = m.phase() as usize;
            c[p] += m.step_untimed();
        }
        c
    }

    fn compare(hw: &Hardware, roms: [[u32; 9]; 3], prog: &Program, s: &mut UntimedState) {
        let st = hw.statics();
        let mut m = Machine::new(st.clone());
        m.untimed = true;
        for c in &mut m.children {
            c.untimed = true;
        }
        m.roms = roms.map(Rom9::new);
        let ci = interpret(&mut m);
        prog.set_roms(s, &roms);
        let cp = prog.run(s);
        let d = &st.design;
        for (i, r) in m.regs.iter().enumerate() {
            assert_eq!(prog.reg(s, i as u16), r.q(), "register {}", d.regs[i].name);
        }
        for (i, c) in m.counters.iter().enumerate() {
            assert_eq!(prog.counter(s, i as u16), c.q(), "{}", d.counters[i].name);
        }
        assert_eq!(cp, ci, "cycles per phase");
    }

    /// Ticks until DONE, one edge at a time.
    fn tick_to_done(u: &mut crate::unit::Unit) -> crate::unit::Output {
        u.reset();
        while !u.is_done() {
            u.tick();
        }
        u.output()
    }

    /// Running with repeated wait edges batched (`Unit::run`) ends in exactly the machine
    /// state, outputs and cycle counts of ticking every edge, pipelines included.
    #[test]
    fn batched_wait_edges_equal_single_ticks() {
        let other = crate::unit::Config {
            latencies: crate::unit::Latencies {
                add: 3,
                sub: 1,
                mul: 5,
                div: 20,
                cmp: 1,
                sqrt: 12,
                abs: 2,
                overrides: vec![("DIV4_3".into(), 31)],
            },
            ..Config::default()
        };
        let mut rng = SplitMix64(5);
        for cfg in [Config::default(), other] {
            let hw = Hardware::new(&cfg).unwrap();
            let (mut a, mut b) = (hw.unit(), hw.unit());
            for i in 0..120 {
                let g = neighbourhood(Kind::ALL[i % 4], &mut rng);
                a.load_points(&g.points);
                b.load_points(&g.points);
                let oa = tick_to_done(&mut a);
                let ob = b.run(1 << 30).unwrap();
                assert_eq!(oa, ob);
                assert_eq!(oa, hw.untimed(&g.points));
                let (ma, mb) = (a.machine(), b.machine());
                assert_eq!(ma.regs, mb.regs);
                assert_eq!(ma.counters, mb.counters);
                assert_eq!(format!("{:?}", ma.cores), format!("{:?}", mb.cores));
                for (ca, cb) in ma.children.iter().zip(&mb.children) {
                    assert_eq!(ca.regs, cb.regs);
                    assert_eq!(ca.counters, cb.counters);
                    assert_eq!(ca.state, cb.state);
                    assert_eq!(format!("{:?}", ca.cores), format!("{:?}", cb.cores));
                }
            }
        }
    }

    /// A budget that ends inside a batched wait gives the same timeout and state as
    /// ticking.
    #[test]
    fn batched_run_stops_at_the_budget() {
        let hw = Hardware::new(&Config::default()).unwrap();
        let pts = neighbourhood(Kind::Plane, &mut SplitMix64(3)).points;
        for budget in [5u64, 13, 104, 300, 777] {
            let (mut a, mut b) = (hw.unit(), hw.unit());
            a.load_points(&pts);
            b.load_points(&pts);
            a.reset();
            for _ in 0..budget {
                a.tick();
            }
            let t = b.run(budget).unwrap_err();
            assert_eq!(t.cycles, budget);
            assert_eq!(a.cycles(), b.cycles());
            assert_eq!(a.state_name(), b.state_name());
            assert_eq!(a.machine().regs, b.machine().regs);
            assert_eq!(a.machine().counters, b.machine().counters);
            let (ca, cb) = (&a.machine().cores, &b.machine().cores);
            assert_eq!(format!("{ca:?}"), format!("{cb:?}"));
        }
    }

    /// Two machines are in the same state: controller, registers, counters, pipelines,
    /// ports and flags, children included.
    fn assert_same(a: &Machine, b: &Machine, at: &str) {
        assert_eq!(a.state, b.state, "{at}: state");
        assert_eq!(a.regs, b.regs, "{at}: registers");
        assert_eq!(a.counters, b.counters, "{at}: counters");
        let cores = |m: &Machine| format!("{:?}", m.cores);
        assert_eq!(cores(a), cores(b), "{at}: cores");
        assert_eq!(a.inputs, b.inputs, "{at}: input ports");
        assert_eq!((a.start, a.idle), (b.start, b.idle), "{at}: START, idle");
        for (i, (ca, cb)) in a.children.iter().zip(&b.children).enumerate() {
            assert_same(ca, cb, &format!("{at}: child {i}"));
        }
    }

    /// Configurations that move the batching's corners: other latencies (a wait
    /// counting to a core slower than the others, one-cycle cores, a counter widened
    /// for a latency), the trace-following shift, the absolute stop rule, and
    /// arithmetics other than the inlined binary32 one.
    fn corner_configs() -> Vec<Config> {
        use crate::unit::{Latencies, SigmaMode, StopRule};
        let other = Latencies {
            add: 3,
            sub: 1,
            mul: 5,
            div: 20,
            cmp: 1,
            sqrt: 12,
            abs: 2,
            overrides: vec![("DIV4_3".into(), 31), ("ADDx".into(), 1)],
        };
        let mut cs = vec![
            Config::default(),
            Config {
                latencies: other.clone(),
                ..Config::default()
            },
        ];
        let mut c = Config::default();
        c.params.sigma_mode = SigmaMode::Trace;
        c.params.sigma = 0.05;
        cs.push(c.clone());
        c.latencies = other;
        cs.push(c);
        let mut c = Config::default();
        c.params.stop_rule = StopRule::Absolute;
        c.params.n_max = 12;
        cs.push(c);
        let mut c = Config::default();
        c.arith.format = crate::arith::Format::Binary16;
        cs.push(c);
        #[cfg(feature = "softfloat")]
        {
            let mut c = Config::default();
            c.arith.backend = crate::arith::Backend::SoftFloat;
            cs.push(c);
        }
        cs
    }

    /// Generated neighbourhoods of every kind, then arbitrary bits (NaNs, infinities,
    /// subnormals), as ROM words.
    fn corner_roms(hw: &Hardware, rng: &mut SplitMix64, n: usize) -> Vec<[[u32; 9]; 3]> {
        let mut v: Vec<_> = (0..n)
            .map(|i| hw.rom_words(&neighbourhood(Kind::ALL[i % 4], rng).points))
            .collect();
        for _ in 0..n / 8 {
            let mut roms = [[0u32; 9]; 3];
            for w in roms.iter_mut().flatten() {
                *w = rng.next_u64() as u32;
            }
            v.push(roms);
        }
        v
    }

    /// `Unit::run` (whole visits through `Machine::advance`) ends in exactly the state
    /// of ticking every edge, with the same output and per-phase cycles, in every
    /// corner configuration.
    #[test]
    fn advance_equals_ticking_in_corner_configurations() {
        let mut rng = SplitMix64(0xC0FFEE);
        for (ci, cfg) in corner_configs().iter().enumerate() {
            let hw = Hardware::new(cfg).unwrap();
            let bound = 2 * hw.latency().cycles(9, cfg.params.n_max) + 1000;
            let (mut a, mut b) = (hw.unit(), hw.unit());
            for (i, roms) in corner_roms(&hw, &mut rng, 80).into_iter().enumerate() {
                let [x, y, z] = roms;
                a.load_roms(x, y, z);
                b.load_roms(x, y, z);
                a.reset();
                while !a.is_done() && a.cycles().total < bound {
                    a.tick();
                }
                let ob = b.run(bound).unwrap();
                let at = format!("config {ci}, neighbourhood {i}");
                assert_eq!(a.output(), ob, "{at}");
                assert_same(a.machine(), b.machine(), &at);
            }
        }
    }

    /// A run stopped by its budget, then resumed in short random steps, is at every
    /// stop exactly where ticking is: inside a wait, inside a child's run, on the edge
    /// after either.
    #[test]
    fn advance_stops_and_resumes_anywhere() {
        let mut rng = SplitMix64(77);
        for (ci, cfg) in corner_configs().iter().enumerate() {
            let hw = Hardware::new(cfg).unwrap();
            let (mut a, mut b) = (hw.unit(), hw.unit());
            for (i, roms) in corner_roms(&hw, &mut rng, 8).into_iter().enumerate() {
                let [x, y, z] = roms;
                a.load_roms(x, y, z);
                b.load_roms(x, y, z);
                a.reset();
                b.reset();
                let mut step = 0;
                loop {
                    let k = 1 + rng.next_u64() % if step % 2 == 0 { 3 } else { 60 };
                    step += 1;
                    let mut ticked = 0;
                    while ticked < k && !a.is_done() {
                        a.tick();
                        ticked += 1;
                    }
                    let r = b.run_to_done(k);
                    let at = format!("config {ci}, neighbourhood {i}, step {step}");
                    assert_eq!(a.cycles(), b.cycles(), "{at}");
                    assert_same(a.machine(), b.machine(), &at);
                    if a.is_done() {
                        assert_eq!(r.unwrap(), a.output(), "{at}");
                        break;
                    }
                    assert_eq!(r.unwrap_err().cycles, a.cycles().total, "{at}");
                }
            }
        }
    }

    /// `Unit::run` with every budget up to a whole run stops where that many ticks do.
    #[test]
    fn advance_stops_at_every_budget() {
        let hw = Hardware::new(&Config::default()).unwrap();
        let pts = neighbourhood(Kind::NoisyPlane, &mut SplitMix64(12)).points;
        let (mut a, mut b) = (hw.unit(), hw.unit());
        a.load_points(&pts);
        b.load_points(&pts);
        a.reset();
        let total = hw.untimed(&pts).cycles.total;
        for budget in 0..=total {
            let r = b.run(budget);
            let at = format!("budget {budget}");
            assert_eq!(a.cycles(), b.cycles(), "{at}");
            assert_same(a.machine(), b.machine(), &at);
            assert_eq!(r.is_ok(), budget == total, "{at}");
            a.tick();
        }
    }

    /// The inlined binary32 arithmetic equals the general conditioning path bit for bit,
    /// on special values and random bits.
    #[test]
    fn binary32_intel_equals_arith_op() {
        let ar = Arith::default();
        let fast = Binary32Intel::of(&ar).expect("the default is the Intel configuration");
        let special = [
            0u32,
            0x8000_0000,
            1,
            0x8000_0001,
            0x007F_FFFF,
            0x807F_FFFF,
            0x0080_0000,
            0x3F80_0000,
            0xBF80_0000,
            0x7F7F_FFFF,
            0xFF7F_FFFF,
            0x7F80_0000,
            0xFF80_0000,
            0x7FC0_0000,
            0xFFC0_0000,
            0x7F80_0001,
            0x7FBF_FFFF,
            0x0040_0000,
            0x3400_0000,
        ];
        let kinds = OpKind::ALL;
        let mut rng = SplitMix64(11);
        let mut pairs: Vec<(u32, u32)> = special
            .iter()
            .flat_map(|&a| special.iter().map(move |&b| (a, b)))
            .collect();
        for _ in 0..200_000 {
            let r = rng.next_u64();
            // Small exponents too, so that results land among the subnormals.
            let (a, b) = (r as u32, (r >> 32) as u32);
            pairs.push((a, b));
            pairs.push((a & 0x81FF_FFFF, b & 0x81FF_FFFF));
            pairs.push((a & 0x81FF_FFFF, b | 0x3F00_0000));
        }
        for &(a, b) in &pairs {
            for k in kinds {
                // Against the step-by-step conditioning, which `Arith::op` skips for this
                // configuration.
                let general = ar.op_flags_general(k, a, b).0;
                assert_eq!(fast.op(k, a, b), general, "{k:?} {a:#x} {b:#x}");
            }
        }
        let mut c = crate::arith::ArithConfig::default();
        c.conditioning.flush_subnormal_outputs = false;
        assert!(Binary32Intel::of(&Arith::new(c).unwrap()).is_none());
    }

    /// The compiled program leaves every register and counter as the interpreter does and
    /// counts the same cycles.
    #[test]
    fn compiled_untimed_model_equals_the_state_interpreter() {
        let hw = Hardware::new(&Config::default()).unwrap();
        let prog = Program::new(hw.statics(), &[]);
        let mut s = prog.new_state();
        let mut rng = SplitMix64(99);
        for i in 0..400 {
            let g = neighbourhood(Kind::ALL[i % 4], &mut rng);
            compare(&hw, hw.rom_words(&g.points), &prog, &mut s);
        }
        for _ in 0..200 {
            let mut roms = [[0u32; 9]; 3];
            for w in roms.iter_mut().flatten() {
                *w = rng.next_u64() as u32;
            }
            compare(&hw, roms, &prog, &mut s);
        }
    }
}
