//! No silent slow path: every configuration whose speed the documentation quotes runs on
//! the generated code the figures were measured on (the lanes for `run_batch` in binary32,
//! the straight-line kernel for `run`), not on the interpreter. A design change that
//! leaves the generated kernels stale, or that gives a configuration a structure no kernel
//! has, fails here by name; `cargo xtask regen` then writes the kernels again.

use normal_rtl::arith::Format;
use normal_rtl::unit::{
    Config, Executor, Hardware, RomCoordinates, SigmaMode, StartVector, StopRule,
};
use normal_rtl::vectors::config_flags;

/// A configuration, where the docs quote its speed, and what must run it.
struct Quoted {
    config: Config,
    quoted_in: &'static str,
}

/// The thesis's configuration with the trace-following shift of the real frame
/// (`--sigma-mode trace --sigma -0.017 --d-thr 0.05`).
fn frame_config() -> Config {
    let mut c = Config::default();
    c.params.sigma_mode = SigmaMode::Trace;
    c.params.sigma = -0.017;
    c.params.d_thr = 0.05;
    c
}

fn quoted() -> Vec<Quoted> {
    let mut v = vec![Quoted {
        config: Config::default(),
        quoted_in: "docs/speed.md (normal-rtl bench, cargo bench --bench speed, scripts/compare.sh)",
    }];
    // docs/speed.md: the trace-following shift on the whole frame.
    let mut trace = Config::default();
    trace.params.sigma_mode = SigmaMode::Trace;
    trace.params.sigma = -0.017;
    v.push(Quoted {
        config: trace,
        quoted_in: "docs/speed.md (the trace-following shift on the frame)",
    });
    // README.md and docs/design-space.md: the design-space table's rows, each with its
    // model wall time.
    let rows: [(Format, RomCoordinates, StartVector, f64); 12] = [
        (
            Format::Binary32,
            RomCoordinates::Absolute,
            StartVector::Fixed,
            0.005,
        ),
        (
            Format::Binary32,
            RomCoordinates::Relative,
            StartVector::Fixed,
            0.005,
        ),
        (
            Format::Bfloat16,
            RomCoordinates::Absolute,
            StartVector::Fixed,
            0.005,
        ),
        (
            Format::Bfloat16,
            RomCoordinates::Relative,
            StartVector::Fixed,
            0.005,
        ),
        (
            Format::Bfloat16,
            RomCoordinates::Relative,
            StartVector::Fixed,
            0.015625,
        ),
        (
            Format::Binary16,
            RomCoordinates::Absolute,
            StartVector::Fixed,
            0.005,
        ),
        (
            Format::Binary16,
            RomCoordinates::Relative,
            StartVector::Fixed,
            0.005,
        ),
        (
            Format::Binary32,
            RomCoordinates::Absolute,
            StartVector::Data,
            0.005,
        ),
        (
            Format::Binary32,
            RomCoordinates::Relative,
            StartVector::Data,
            0.005,
        ),
        (
            Format::Bfloat16,
            RomCoordinates::Relative,
            StartVector::Data,
            0.005,
        ),
        (
            Format::Bfloat16,
            RomCoordinates::Relative,
            StartVector::Data,
            0.015625,
        ),
        (
            Format::Binary16,
            RomCoordinates::Relative,
            StartVector::Data,
            0.005,
        ),
    ];
    for (format, rom, start, delta) in rows {
        let mut config = frame_config();
        config.arith.format = format;
        config.params.rom_coordinates = rom;
        config.params.start_vector = start;
        config.params.delta = delta;
        let quoted_in = "README.md and docs/design-space.md (the design-space table)";
        v.push(Quoted { config, quoted_in });
    }
    // docs/design.md: the lanes run all eight structures (stop rule x shift x start).
    for i in 0..8 {
        let mut config = Config::default();
        config.params.stop_rule = [StopRule::Relative, StopRule::Absolute][i & 1];
        config.params.sigma_mode = [SigmaMode::Fixed, SigmaMode::Trace][i >> 1 & 1];
        config.params.start_vector = [StartVector::Fixed, StartVector::Data][i >> 2];
        let quoted_in = "docs/design.md (the eight structures on the lanes)";
        v.push(Quoted { config, quoted_in });
    }
    v
}

#[test]
fn every_configuration_the_docs_quote_runs_on_generated_code() {
    let mut slow = Vec::new();
    let all = quoted();
    for q in &all {
        let m = Hardware::new(&q.config).unwrap().untimed_model();
        // The lanes are for the thesis's arithmetic; the 16-bit formats run the
        // straight-line kernel one neighbourhood at a time.
        let batch = if q.config.arith.format == Format::Binary32 {
            Executor::Lanes
        } else {
            Executor::Kernel
        };
        let got = (m.executor(), m.batch_executor());
        if got != (Executor::Kernel, batch) {
            slow.push(format!(
                "`{}` (quoted in {}): run on {:?}, run_batch on {:?}; expected Kernel and {batch:?}",
                config_flags(&q.config).unwrap().join(" "),
                q.quoted_in,
                got.0,
                got.1,
            ));
        }
    }
    assert_eq!(all.len(), 22);
    assert!(
        slow.is_empty(),
        "configurations whose speed the docs quote run slower than the docs say:\n  {}\n\
         Regenerate the kernels with `cargo xtask regen` (or give the structure a kernel).",
        slow.join("\n  ")
    );
}

/// The interpreter still runs what no kernel has (a SoftFloat-free example: binary16
/// without Intel's flush), so the test above can tell the executors apart.
#[test]
fn a_configuration_without_a_kernel_reports_the_interpreter() {
    let mut c = Config::default();
    c.arith.format = Format::Binary16;
    c.arith.conditioning.flush_subnormal_outputs = false;
    let m = Hardware::new(&c).unwrap().untimed_model();
    assert_eq!(m.executor(), Executor::Interpreter);
    assert_eq!(m.batch_executor(), Executor::Interpreter);
    assert_eq!(m.lanes(), 1);
    let t = Hardware::new(&Config::default()).unwrap().untimed_model();
    assert_eq!(t.lanes(), 16);
}
