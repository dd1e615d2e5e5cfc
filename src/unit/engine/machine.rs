//! The cycle machine: a design resolved under a configuration ([`Static`], with a plan
//! per state) and the state of one instance ([`Machine`]), advanced one clock edge at a
//! time or a whole repeating visit at once.
//!
//! Each state's actions are resolved once per machine: its table sources become
//! [`PlanSrc`]s (multiplexer selects and configuration fixed, constants read), its
//! statuses [`PlanStatus`]es and its transition a [`PlanNext`].

use std::sync::Arc;

use super::table::{Design, Next, Operand, Phase, SigId, Src, StateSpec, StatusExpr};
use crate::arith::{Arith, OpKind};
use crate::blocks::{CHANGE_K, CMP_EQ, CMP_GT_6, CounterN, RegN, Rom9};
use crate::ip::{IpCore, kind_index};

/// A state's actions, resolved to indices once per machine.
#[derive(Clone, Debug)]
pub(super) struct Plan {
    pub(super) loads: Vec<(u16, Src)>,
    pub(super) clears: Vec<u16>,
    pub(super) incs: Vec<u16>,
    pub(super) counter_clears: Vec<u16>,
    pub(super) enables: Vec<u16>,
    /// The latency a wait state counts to (0 for other states).
    pub(super) wait_target: u32,
    pub(super) controls: [u64; 4],
    pub(super) starts: Vec<u8>,
    /// The enabled cores with their operands.
    pub(super) ops: Vec<(u16, Src, Src)>,
    /// For a wait state whose every edge but the last repeats the same thing (no load,
    /// no clear, only its own counter counting, operands that nothing in the state
    /// changes): the counter, for [`Machine::advance`].
    pub(super) repeat: Option<u16>,
    /// For a state that only waits for a child it holds started (nothing loaded,
    /// cleared, counted or enabled): the child, whose repeating wait edges can then run
    /// at once.
    pub(super) waits_for: Option<u8>,
    pub(super) phase: Phase,
}

/// A state's actions as the cycle model runs them: sources and statuses resolved, each
/// kind of action in a list of its own (a loop without a dispatch per action). Kept
/// apart from the plans, in a few cache lines per state.
#[derive(Debug)]
struct Fast {
    /// How [`Machine::advance`] runs a visit.
    visit: Visit,
    /// The transition.
    step: PlanNext,
    /// Whether the edge may update registers, cores and counters one after another
    /// (no load or operand reads a register this state loads or clears, nor the `q` of
    /// a core it clocks) rather than settling every input first.
    in_place: bool,
    /// The children this state starts, one bit each.
    start_mask: u64,
    /// The loads by source: (register, core) for a core's `q`, then the rest.
    core_loads: Box<[(u16, u16)]>,
    other_loads: Box<[(u16, PlanSrc)]>,
    clears: Box<[u16]>,
    /// The enabled cores by operands: two registers, a register and a word, the rest.
    reg_reg_ops: Box<[(u16, OpKind, u16, u16)]>,
    reg_word_ops: Box<[(u16, OpKind, u16, u32)]>,
    other_ops: Box<[CoreOp]>,
    counter_clears: Box<[u16]>,
    incs: Box<[u16]>,
    /// Every load and every enabled core, for an edge that settles its inputs first.
    rloads: Box<[(u16, PlanSrc)]>,
    rops: Box<[CoreOp]>,
    /// Each child's input ports' sources.
    child_inputs: Box<[Box<[PlanSrc]>]>,
}

/// A [`StatusExpr`] as a per-state plan tests it: configured constants are read and
/// configuration bits are fixed, once per machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PlanStatus {
    /// The counter equals the word.
    CounterEq(u16, u32),
    /// CMP_GT_6 of the counter.
    CounterGt6(u16),
    /// Bit 0 of the register.
    RegIsOne(u16),
    /// Bit 0 of the core's `q`.
    CoreBit(u16),
    /// The child is in its DONE state.
    ChildDone(u8),
    /// The START input port.
    Start,
    /// A configuration bit, fixed.
    Fixed(bool),
}

impl StatusExpr {
    /// The status under configuration `cfg`: the one place a comparator's configured
    /// constant (a latency, N_MAX - 1) and a configuration bit are read.
    pub(crate) fn resolve(self, cfg: &MachineConfig) -> PlanStatus {
        match self {
            StatusExpr::CounterEq(c, k) => PlanStatus::CounterEq(c, k),
            StatusExpr::CounterEqNLast(c) => PlanStatus::CounterEq(c, cfg.n_last),
            StatusExpr::CounterEqLatency(c, kind) => {
                PlanStatus::CounterEq(c, cfg.per_kind[kind_index(kind)])
            }
            StatusExpr::CounterGt6(c) => PlanStatus::CounterGt6(c),
            StatusExpr::RegIsOne(r) => PlanStatus::RegIsOne(r),
            StatusExpr::CoreBit(c) => PlanStatus::CoreBit(c),
            StatusExpr::ChildDone(ch) => PlanStatus::ChildDone(ch),
            StatusExpr::Start => PlanStatus::Start,
            StatusExpr::CfgBit(b) => PlanStatus::Fixed(cfg.cfg_bits[b as usize]),
        }
    }
}

/// A [`Next`] as a per-state plan takes it: statuses resolved, a wait's target read.
#[derive(Clone, Debug)]
enum PlanNext {
    Go(u16),
    Wait {
        counter: u16,
        target: u32,
        then: u16,
    },
    Cond(Box<[(PlanStatus, u16)]>, u16),
    WaitChild {
        child: u8,
        then: u16,
    },
    Halt,
}

/// A [`Src`] as a per-state plan reads it: the [`Operand`] the state's selects and the
/// configuration choose, with a constant's word read, once per machine.
#[derive(Clone, Copy, Debug)]
enum PlanSrc {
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
    a: PlanSrc,
    b: PlanSrc,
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
    /// The latency of each kind, indexed by [`kind_index`].
    pub per_kind: [u32; 8],
    /// The value `N_EQS_255` compares N_CNT with (N_MAX - 1).
    pub n_last: u32,
    /// The child machines' configurations.
    pub children: Vec<MachineConfig>,
}

/// The parts of a machine that do not change while it runs.
#[derive(Debug)]
pub struct Static {
    /// The design.
    pub design: Arc<Design>,
    /// The configuration.
    pub cfg: MachineConfig,
    pub(super) plans: Vec<Plan>,
    pub(super) counter_bits: Vec<u32>,
    pub(super) children: Vec<Arc<Static>>,
    pub(super) arith: Arith,
    /// CHANGE_K of every 4-bit count.
    change_k: [u32; 16],
    /// The cycle model's view of each state, indexed like `plans`.
    fast: Vec<Fast>,
    /// Each state's phase and [`Visit`], apart from the plans so that a run's dispatch
    /// reads a few cache lines.
    visits: Vec<(Visit, Phase)>,
}

/// `s` as the cycle model reads it in a state asserting `controls`.
fn resolve(s: Src, design: &Design, controls: &[u64; 4], cfg: &MachineConfig) -> PlanSrc {
    let on = |sel: SigId| controls[(sel / 64) as usize] >> (sel % 64) & 1 == 1;
    match s.operand(design, &cfg.cfg_bits, on) {
        Operand::Reg(r) => PlanSrc::Reg(r),
        Operand::Core(c) => PlanSrc::Core(c),
        Operand::Const(k) => PlanSrc::Word(cfg.constants[k as usize]),
        Operand::Rom(axis, c) => PlanSrc::Rom(axis, c),
        Operand::ChangeK(c) => PlanSrc::ChangeK(c),
        Operand::Input(k) => PlanSrc::Input(k),
        Operand::Child(ch, r) => PlanSrc::Child(ch, r),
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
    let test = |e: StatusExpr| e.resolve(cfg);
    let step = match &spec.next {
        &Next::Go(s) => PlanNext::Go(s),
        &Next::Wait { counter, then } => PlanNext::Wait {
            counter,
            target: p.wait_target,
            then,
        },
        Next::Cond(list, default) => PlanNext::Cond(
            list.iter()
                .map(|&(stat, to)| (test(design.statuses[stat as usize].expr), to))
                .collect(),
            *default,
        ),
        &Next::WaitChild { child, then } => PlanNext::WaitChild { child, then },
        Next::Halt => PlanNext::Halt,
    };
    let resolve = |s: Src| resolve(s, design, &p.controls, cfg);
    let rloads: Box<[(u16, PlanSrc)]> = p.loads.iter().map(|&(r, d)| (r, resolve(d))).collect();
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
    let written = |o: PlanSrc| match o {
        PlanSrc::Reg(r) => p.loads.iter().any(|l| l.0 == r) || p.clears.contains(&r),
        _ => false,
    };
    let clocked = |o: PlanSrc| matches!(o, PlanSrc::Core(c) if p.enables.contains(&c));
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
            PlanSrc::Core(c) => Some((r, c)),
            _ => None,
        })
        .collect();
    let other_loads = rloads
        .iter()
        .filter(|l| !matches!(l.1, PlanSrc::Core(_)))
        .copied()
        .collect();
    let reg_reg_ops = rops
        .iter()
        .filter_map(|op| match (op.a, op.b) {
            (PlanSrc::Reg(a), PlanSrc::Reg(b)) => Some((op.core, op.kind, a, b)),
            _ => None,
        })
        .collect();
    let reg_word_ops = rops
        .iter()
        .filter_map(|op| match (op.a, op.b) {
            (PlanSrc::Reg(a), PlanSrc::Word(b)) => Some((op.core, op.kind, a, b)),
            _ => None,
        })
        .collect();
    let other_ops = rops
        .iter()
        .filter(|op| {
            !matches!(
                (op.a, op.b),
                (PlanSrc::Reg(_), PlanSrc::Reg(_) | PlanSrc::Word(_))
            )
        })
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
                let steady = |s: Src| match s.operand(&design, &cfg.cfg_bits, on) {
                    Operand::Reg(_) | Operand::Const(_) => true,
                    Operand::Rom(_, c) | Operand::ChangeK(c) => c != counter,
                    Operand::Core(_) | Operand::Input(_) | Operand::Child(..) => false,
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

    /// The resolved child machine `i` (a NORM_COMPUTATION instance).
    pub fn child(&self, i: usize) -> &Arc<Static> {
        &self.children[i]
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
    pub(super) idle: bool,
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

/// The mask of a counter `bits` wide.
pub(super) fn counter_mask(bits: u32) -> u32 {
    (1u32 << bits) - 1
}

fn counter_bits_for(base: u32, max_target: u32) -> u32 {
    let need = 32 - max_target.leading_zeros();
    base.max(need)
}

impl Machine {
    /// A machine just after reset, in its reset state (S0, or IDLE under `--rom-ports`).
    pub fn new(st: Arc<Static>) -> Self {
        let design = &st.design;
        let reset_state = design.reset_state;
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
            state: reset_state,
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

    /// Asynchronous reset: the controller goes to its reset state (S0, or IDLE under
    /// `--rom-ports`) and every IP pipeline empties.
    /// Registers and counters are cleared by S0 on the next edge.
    pub fn areset(&mut self) {
        self.state = self.st.design.reset_state;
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
        self.test(e.resolve(&self.st.cfg))
    }

    /// A source's value in the cycle-accurate model (cores give their `q`), read in the
    /// current state.
    #[inline]
    fn eval(&self, s: Src) -> u32 {
        let st = &self.st;
        let controls = &st.plans[self.state as usize].controls;
        self.opnd(resolve(s, &st.design, controls, &st.cfg))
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
            &PlanNext::Go(s) => s,
            &PlanNext::Wait {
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
            PlanNext::Cond(list, default) => {
                for &(t, to) in list.iter() {
                    if self.test(t) {
                        return to;
                    }
                }
                *default
            }
            &PlanNext::WaitChild { child, then } => {
                if self.children[child as usize].is_done() {
                    then
                } else {
                    self.state
                }
            }
            PlanNext::Halt => self.state,
        }
    }

    /// A resolved status signal's value now.
    #[inline]
    fn test(&self, t: PlanStatus) -> bool {
        match t {
            PlanStatus::CounterEq(c, k) => CMP_EQ::eqs(self.counters[c as usize].q(), k),
            PlanStatus::CounterGt6(c) => CMP_GT_6::gt(self.counters[c as usize].q()),
            PlanStatus::RegIsOne(r) => CMP_EQ::eqs(self.regs[r as usize].q() & 1, 1),
            PlanStatus::CoreBit(c) if self.untimed => self.eval_untimed(Src::Core(c)) & 1 == 1,
            PlanStatus::CoreBit(c) => self.cores[c as usize].q() & 1 == 1,
            PlanStatus::ChildDone(ch) => self.children[ch as usize].is_done(),
            PlanStatus::Start => self.start,
            PlanStatus::Fixed(b) => b,
        }
    }

    /// A resolved source's value in the cycle-accurate model.
    #[inline(always)]
    fn opnd(&self, o: PlanSrc) -> u32 {
        match o {
            PlanSrc::Reg(r) => self.regs[r as usize].q(),
            PlanSrc::Core(c) => self.cores[c as usize].q(),
            PlanSrc::Word(w) => w,
            PlanSrc::Rom(axis, cnt) => self.roms[axis as usize].q(self.counters[cnt as usize].q()),
            PlanSrc::ChangeK(cnt) => {
                self.st.change_k[(self.counters[cnt as usize].q() & 0xF) as usize]
            }
            PlanSrc::Input(k) => self.inputs[k as usize],
            PlanSrc::Child(ch, r) => self.children[ch as usize].regs[r as usize].q(),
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
