//! The design representation: the tables a [`Design`] is written in.
//!
//! A [`Design`] is the structure of one thesis block: its registers, IP core instances and
//! counters with their thesis names, how they are wired (each register's `D` input and each
//! core's `a`/`b` inputs are a [`Src`]), its status comparators ([`StatusExpr`]) and the
//! controller's state table (the control signals each state asserts and its [`Next`]).
//! Both models and the VHDL emitter read these tables; nothing here runs.

use std::sync::Arc;

use crate::arith::OpKind;
use crate::blocks::BlockKind;

/// A control signal's index in its design.
pub type SigId = u16;

/// The source of a register's `D` input or a core's operand, as the table wires it
/// (multiplexers included).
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

/// A [`Src`] with its multiplexers resolved: the one element it reads in a state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operand {
    /// A register's `Q`.
    Reg(u16),
    /// A core's `q`.
    Core(u16),
    /// A constant word (index into the machine's constants).
    Const(u16),
    /// The ROM of an axis addressed by a counter.
    Rom(u8, u16),
    /// CHANGE_K of a counter.
    ChangeK(u16),
    /// An external input port.
    Input(u8),
    /// A register of a child machine.
    Child(u8, u16),
}

impl Src {
    /// A [`Src::CfgMux`] as the MUX_2TO1 it is: the configuration bit on its `SEL` and its
    /// inputs `[D1, D2]` (`SEL` high gives `D2`); `None` for any other source.
    pub fn cfg_mux(self) -> Option<(usize, [MuxIn; 2])> {
        let Src::CfgMux {
            bit,
            konst_when,
            konst,
            reg,
        } = self
        else {
            return None;
        };
        let (k, r) = (MuxIn::Const(konst), MuxIn::Reg(reg));
        Some((usize::from(bit), if konst_when { [r, k] } else { [k, r] }))
    }

    /// What the source reads in a state that asserts the control signals `on` reports,
    /// under the configuration bits `cfg_bits`: the one place a multiplexer is resolved.
    #[inline]
    pub fn operand(
        self,
        design: &Design,
        cfg_bits: &[bool],
        on: impl Fn(SigId) -> bool,
    ) -> Operand {
        let of = |i: MuxIn| match i {
            MuxIn::Reg(r) => Operand::Reg(r),
            MuxIn::Const(k) => Operand::Const(k),
        };
        match self {
            Src::Reg(r) => Operand::Reg(r),
            Src::Core(c) => Operand::Core(c),
            Src::Const(k) => Operand::Const(k),
            Src::Rom(axis, c) => Operand::Rom(axis, c),
            Src::ChangeK(c) => Operand::ChangeK(c),
            Src::Mux(m) => of(design.muxes[m as usize].pick(on)),
            Src::CfgMux { .. } => {
                let (bit, d) = self.cfg_mux().expect("a CfgMux");
                of(d[usize::from(cfg_bits[bit])])
            }
            Src::Input(k) => Operand::Input(k),
            Src::Child(ch, r) => Operand::Child(ch, r),
        }
    }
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

/// What decides the next state, as the table writes it (status and state indices).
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

/// A status signal as the table writes it: a comparator on a counter or register, or a
/// child's DONE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusExpr {
    /// Counter equals a constant (CMP_x).
    CounterEq(u16, u32),
    /// Counter equals a latency of the configuration (OPx_CMP_y).
    CounterEqLatency(u16, OpKind),
    /// Counter equals the configured N_MAX - 1 (N_CMP_255, whose constant is 255 at the
    /// thesis's N_MAX = 256).
    CounterEqNLast(u16),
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

impl StatusExpr {
    /// The basic block that computes the status, if one does (a core's bit, a child's
    /// DONE, START and a configuration bit are wires).
    pub fn block(self) -> Option<BlockKind> {
        match self {
            StatusExpr::CounterEq(..)
            | StatusExpr::CounterEqLatency(..)
            | StatusExpr::CounterEqNLast(_)
            | StatusExpr::RegIsOne(_) => Some(BlockKind::CmpEq),
            StatusExpr::CounterGt6(_) => Some(BlockKind::CmpGt6),
            StatusExpr::CoreBit(_)
            | StatusExpr::ChildDone(_)
            | StatusExpr::Start
            | StatusExpr::CfgBit(_) => None,
        }
    }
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
    /// Controller states; state 0 is S0.
    pub states: Vec<StateSpec>,
    /// The state RESET enters: S0, or IDLE in a unit whose ROMs are written through ports.
    pub reset_state: u16,
    /// Whether ROMx, ROMy and ROMz are memories written through the ports `ROM_WE`,
    /// `ROM_ADDR`, `ROM_X`, `ROM_Y`, `ROM_Z` (`--rom-ports`) rather than constants.
    pub rom_ports: bool,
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
    /// Names of the static configuration bits, indexed like [`MachineConfig::cfg_bits`](super::MachineConfig::cfg_bits)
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

/// The index of the item of `items` named `name`.
fn index_of<T>(items: &[T], name: &str, name_of: impl Fn(&T) -> &str) -> Option<u16> {
    items
        .iter()
        .position(|x| name_of(x) == name)
        .map(|i| i as u16)
}

impl Design {
    /// Looks a control signal up by name.
    pub fn signal_id(&self, name: &str) -> Option<SigId> {
        index_of(&self.signals, name, |s| s)
    }
    /// Looks a register up by name.
    pub fn reg_id(&self, name: &str) -> Option<u16> {
        index_of(&self.regs, name, |r| r.name)
    }
    /// Looks a core up by name.
    pub fn core_id(&self, name: &str) -> Option<u16> {
        index_of(&self.cores, name, |c| c.name)
    }
    /// Looks a counter up by name.
    pub fn counter_id(&self, name: &str) -> Option<u16> {
        index_of(&self.counters, name, |c| c.name)
    }
    /// Looks a state up by name.
    pub fn state_id(&self, name: &str) -> Option<u16> {
        index_of(&self.states, name, |s| s.name)
    }
    /// Looks a status up by name.
    pub fn status_id(&self, name: &str) -> Option<u16> {
        index_of(&self.statuses, name, |s| s.name)
    }
}
