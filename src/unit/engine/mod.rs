//! The register-transfer engine shared by the cycle-accurate and the untimed model.
//!
//! A [`Design`] is the structure of one thesis block: its registers, IP core instances and
//! counters with their thesis names, how they are wired (each register's `D` input and each
//! core's `a`/`b` inputs are a [`Src`]), and the controller's state table (the control
//! signals each state asserts and how it chooses the next state). A [`Machine`] holds the
//! state of one instance of a design.
//!
//! Both models walk the same state table and evaluate the same wiring with the same
//! [`Arith`](crate::arith::Arith): [`Machine::tick`] advances one clock edge with real
//! pipelines, while the compiled [`Program`] executes a whole state at once (a wait state
//! costs its counted cycles without simulating them, and a register fed by a core takes
//! the core's result directly). Since the controller loads no register while it waits, the
//! operands a core sees during the wait are exactly those the untimed model reads, so both
//! give the same bits and the same cycle count.
//!
//! The rooms, and the names each representation gives a source, a status and a
//! transition:
//!
//! | file | holds | source | status | transition |
//! |---|---|---|---|---|
//! | `table.rs` | the design tables | [`Src`] (resolved to an `Operand`) | [`StatusExpr`] | [`Next`] |
//! | `machine.rs` | the cycle machine and its per-state plans | `PlanSrc` | `PlanStatus` | `PlanNext` |
//! | `program.rs`, `compile.rs` | the compiled untimed program, its interpreter and compiler | `Slot` | `SlotTest` | `BlockExit` |
//!
//! A source's multiplexers are resolved in one place ([`Src::operand`]) and a status's
//! configured constant in one place ([`StatusExpr::resolve`]); each representation then
//! evaluates its own form once.

mod compile;
mod machine;
mod program;
mod table;
#[cfg(test)]
mod tests;

pub(crate) use machine::PlanStatus;
pub use machine::{Machine, MachineConfig, Static};
pub use program::{Program, UntimedState};
// The compiled program's whole shape, for what reads it outside the engine: the kernel
// emitters and the key that chooses their kernels (`kernel_gen.rs`, `lanes_gen.rs`, `lanes.rs`), the periodic
// tail (`periodic.rs`), the generated kernels, and the slots `hardware.rs` reads.
#[allow(unused_imports)]
pub(crate) use program::{
    Alu, Block, BlockExit, Inst, Layout, Num, Op, Origin, SLOTS, Slot, SlotTest, subnormal,
};
pub use table::{
    ChildSpec, CoreSpec, CounterSpec, Design, MuxIn, MuxSpec, Next, Phase, RegSpec, SigId, Src,
    StateSpec, StatusExpr, StatusSpec,
};
