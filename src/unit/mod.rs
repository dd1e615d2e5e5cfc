//! The normal-estimation unit of thesis 4.3.3: datapath, controller, and the two models
//! that run it.
//!
//! [`Hardware`] is one configuration of the unit (parameters, arithmetic, IP latencies),
//! resolved once. From it come the cycle-accurate [`Unit`], which a test bench drives one
//! clock at a time, and the [`UntimedModel`], which executes each controller state at once
//! and returns the same bits, the same k, iterations and status, and the same cycle count.
//!
//! | submodule | holds |
//! |---|---|
//! | `design` | the design table: every register, core, counter, status and state row of NE1 and NORM_COMPUTATION by thesis name, and the checks that it holds together |
//! | `engine` | the register-transfer engine the table is written in: the table's types, the clocked machine, the compiled untimed program and its compiler |
//! | `config` | [`Config`]: parameters, options, latencies, arithmetic |
//! | `hardware` | [`Hardware`]: a configuration resolved once, from which units and models are made |
//! | `clocked` | [`Unit`], the clocked machine, and the lookup by thesis name |
//! | `untimed` | [`UntimedModel`], the untimed program, and [`Executor`] |
//! | `output` | [`Status`], [`Cycles`], [`Output`], and the status decision both models share |
//! | `latency` | [`LatencyFormula`], read off the clocked machine |
//! | `states` | [`state_table_markdown`] |
//! | `names` | every thesis name a unit answers to, and the errors of a lookup |
//! | `kernel_gen`, `generated` | the straight-line kernels emitted from the compiled program, and the emitter |
//! | `lanes`, `lanes_gen`, `reroll`, `generated_lanes` | the lanes: the lane driver and the choice of its kernel by the program's key, the emitter of the lane kernels, the point loop written back as a loop, the kernels |
//! | `periodic` | the periodic tail the kernels skip |
//! | `machine_tests` | the kernels against the interpreter and the clocked machine (tests only) |
//!
//! ```
//! use normal_rtl::unit::{Config, Hardware, Status};
//! let hw = Hardware::new(&Config::default()).unwrap();
//! // A tilted plane z = 0.1 x on the thesis's 0.2083 m grid, in ROM order.
//! let mut pts = [[0.0f32; 3]; 9];
//! for (i, p) in pts.iter_mut().enumerate() {
//!     let (x, y) = ((i / 3) as f32 * 0.2083, (i % 3) as f32 * 0.2083);
//!     *p = [x, y, 0.1 * x];
//! }
//! let mut unit = hw.unit();
//! unit.load_points(&pts);
//! let out = unit.run(100_000).unwrap();
//! assert_eq!(out.status, Status::Ok);
//! assert_eq!(out.k, 9);
//! assert_eq!(hw.untimed(&pts), out); // same bits, same cycles
//! ```

mod clocked;
mod config;
pub(crate) mod design;
pub(crate) mod engine;
mod generated;
mod generated_lanes;
mod hardware;
mod kernel_gen;
mod lanes;
#[cfg(any(test, feature = "regen"))]
mod lanes_gen;
mod latency;
#[cfg(test)]
mod machine_tests;
pub(crate) mod names;
mod options;
mod output;
mod periodic;
#[cfg(any(test, feature = "regen"))]
mod reroll;
mod states;
mod untimed;

use std::fmt;
use std::sync::Arc;

use crate::arith::{Arith, ArithError, OpKind};
use crate::blocks::Rom9;
use crate::blocks::comparator_name;
use crate::ip::default_latency;
use engine::{Machine, MachineConfig, Next, Static};

/// The text of `src/unit/generated.rs` as the emitter writes it now (see [`crate::regen`]).
#[cfg(any(test, feature = "regen"))]
pub(crate) fn generated_kernel_text() -> String {
    kernel_gen::generated_text()
}

/// The text of `src/unit/generated_lanes.rs` as the emitter writes it now.
#[cfg(any(test, feature = "regen"))]
pub(crate) fn generated_lanes_text() -> String {
    lanes_gen::generated_text()
}

pub use crate::arith::{ArithConfig, Backend, Conditioning, Format, Rounding};
pub use clocked::{PortError, ROM_PORTS, Unit};
pub use config::{
    Config, ConfigError, Latencies, Params, RomCoordinates, SigmaMode, StartVector, StopRule,
};
pub use engine::Phase;
pub use hardware::Hardware;
pub use latency::LatencyFormula;
pub use names::{Name, NameError, NameKind};
pub use options::{OPTION_NAMES, apply_latency, config_from_options, parse_latency, parse_vec3};
pub use output::{Cycles, Output, Status, Timeout};
pub use states::{state_diagrams_dot, state_table_markdown};
pub use untimed::{Executor, UntimedModel};

pub(crate) use hardware::norm_config;
use hardware::*;
use output::*;
