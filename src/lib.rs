//! normal-rtl: a clock-by-clock, bit-by-bit model of the FPGA normal-estimation unit of the
//! thesis *Hardware acceleration for robotic perception* (Politecnico di Torino).
//!
//! For one point of an organized cloud and its eight grid neighbours, the unit computes the
//! centroid, drops points farther than d_THR from it, builds the 3 x 3 covariance, inverts
//! it with a small shift and runs inverse power iteration for the eigenvector of the
//! smallest eigenvalue: the normal. It is built from registers, counters, comparators,
//! multiplexers, three 9-word ROMs and pipelined Intel floating-point cores, sequenced by a
//! controller state machine.
//!
//! # Clocking discipline
//!
//! Every block, from a [`blocks::RegN`] to the whole [`unit::Unit`], follows one rule: its
//! outputs are functions of its current state (and, for combinational blocks, of its
//! inputs), and its `clock`/`tick` method is the rising edge, the only place state changes.
//! A cycle is two phases:
//!
//! 1. **settle**: the controller state's control signals, every status signal (comparator
//!    outputs, NORM_COMPUTATION's DONE), every register's `D` input and every enabled IP
//!    core's operands are read from the state before the edge;
//! 2. **edge**: registers, counters, IP pipelines, the child NORM_COMPUTATION blocks and
//!    the controller state all commit at once.
//!
//! No block sees another's next state within a cycle, so a register loaded from a core's
//! `q` in the same edge that the core advances takes the old `q`, as in the VHDL.
//!
//! # Map
//!
//! | module | thesis |
//! |---|---|
//! | [`arith`] | the IP cores' arithmetic (4.3.2), Intel's conditioning, binary32 / binary16 / bfloat16, Native or SoftFloat |
//! | [`blocks`] | the basic blocks of 4.3.1 |
//! | [`ip`] | the pipelined IP cores of 4.3.2 |
//! | [`norm`] | NORM_COMPUTATION (4.3.3.5) as a standalone block |
//! | [`unit`](mod@unit) | the datapath and controller of 4.3.3, the cycle-accurate and untimed models, the latency formula, names |
//! | [`reference`](mod@reference) | the f64 reference (nalgebra) |
//! | [`check`](mod@check) | one run against the reference, with a warning naming the likely cause |
//! | [`thesis`] | the test neighbourhoods of 5.2 and the surface of 3.4 |
//! | [`trace`], [`vectors`] | VCD waveforms and HDL test vectors |
//! | [`vcd_diff`] | a simulator's waveform against the model's |
//! | [`vhdl`] | the unit as VHDL-2008, written from the design tables |
//! | [`stream`] | the streaming unit (5.4 future work: pipelining, every point): a dataflow derived from the unit's compiled program, its modulo schedule, a clocked and a fast model |
//! | `io`, `cloud`, `point`, `picture` (feature `cloud`) | whole clouds (5.4 future work): readers, writers, normal and slope maps |
//! | `explore` (feature `cloud`) | a grid of configurations over the same neighbourhoods: cycles, accuracy, Pareto front |
//! | [`generate`] | seeded neighbourhood generators for tests and benchmarks; edge-biased binary32 operands ([`generate::operands`]) |
//! | [`report`] | one run's result as JSON |
//!
//! # Example
//!
//! A test bench against the model: clock the unit on thesis region 1 (5.2.1), read
//! thesis-named blocks, run to DONE and compare with the f64 reference.
//!
//! ```
//! use normal_rtl::reference::angle_deg;
//! use normal_rtl::unit::{Config, Hardware, Status};
//!
//! let hw = Hardware::new(&Config::default()).unwrap();
//! let pts = normal_rtl::thesis::regions()[0].points;
//! let mut unit = hw.unit();
//! unit.load_points(&pts);
//! unit.reset();
//! for _ in 0..104 {
//!     unit.tick(); // thesis 5.3: the centroid is registered on the 104th edge
//! }
//! assert_eq!(unit.reg("XC").unwrap(), 0x3E55_5555);
//! let out = unit.run_to_done(100_000).unwrap();
//! assert_eq!((out.status, out.k, out.cycles.total), (Status::Ok, 9, 1445));
//! assert_eq!(out.cycles.total, hw.latency().cycles(out.k, out.iterations));
//! let r = hw.reference(&pts).unwrap();
//! assert!(angle_deg(out.normal().map(f64::from), r.normal) < 0.01);
//! ```
//!
//! # Features
//!
//! `cloud` (default) adds the whole-cloud modules, `cli` (default) the binary's
//! dependencies, `softfloat` the Berkeley SoftFloat backend (see the README for building
//! it without cmake). With `default-features = false` the crate is the model alone.
#![warn(missing_docs)]

pub mod arith;
pub mod blocks;
pub mod check;
#[cfg(feature = "cloud")]
pub mod cloud;
#[cfg(feature = "cloud")]
pub mod explore;
pub mod generate;
#[cfg(feature = "cloud")]
pub mod io;
pub mod ip;
pub mod norm;
#[cfg(feature = "cloud")]
pub mod picture;
#[cfg(feature = "cloud")]
pub mod point;
pub mod reference;
#[cfg(any(test, feature = "regen"))]
pub mod regen;
pub mod report;
pub mod stream;
pub mod thesis;
pub mod trace;
pub mod unit;
pub mod vcd_diff;
pub mod vectors;
pub mod vhdl;

// The README's Rust example is compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
