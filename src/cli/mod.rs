//! The `normal-rtl` command line: one module per subcommand.

mod bench;
mod cloud;
mod explore;
mod neighbourhood;
mod options;
mod progress;
mod stream;
mod thesis;
mod trace;
mod vcd_diff;
mod vectors;
mod vhdl;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// A failed command: the message and the exit status (2 for bad input or usage).
#[derive(Debug)]
pub struct CliError {
    /// Exit status.
    pub code: u8,
    /// One line for stderr.
    pub message: String,
}

impl CliError {
    /// Bad input or usage (exit status 2).
    pub fn input(message: impl Into<String>) -> Self {
        Self {
            code: 2,
            message: message.into(),
        }
    }
    /// A failure of the run itself (exit status 1).
    pub fn run(message: impl Into<String>) -> Self {
        Self {
            code: 1,
            message: message.into(),
        }
    }
}

impl From<normal_rtl::io::InputError> for CliError {
    fn from(e: normal_rtl::io::InputError) -> Self {
        CliError::input(e.to_string())
    }
}

impl From<normal_rtl::unit::ConfigError> for CliError {
    fn from(e: normal_rtl::unit::ConfigError) -> Self {
        CliError::input(format!("invalid configuration: {e}"))
    }
}

/// The options that differ from the thesis's configuration, for a command's header:
/// `configuration: the thesis's` or `configuration: --latency div=20 (the thesis's
/// otherwise)`, so that a printout says what it was run with.
fn configuration_line(c: &normal_rtl::unit::Config) -> String {
    match normal_rtl::vectors::config_flags(c) {
        Ok(f) if f.is_empty() => "configuration: the thesis's".into(),
        Ok(f) => format!("configuration: {} (the thesis's otherwise)", f.join(" ")),
        Err(e) => format!("configuration: {e}"),
    }
}

/// Prints `v` as indented JSON on standard output: what `--json` asks for.
fn print_json(v: &impl serde::Serialize) {
    println!(
        "{}",
        serde_json::to_string_pretty(v).expect("JSON of plain values")
    );
}

/// A rayon pool of `threads` workers (all cores when `None`).
fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, CliError> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(n);
    }
    b.build()
        .map_err(|e| CliError::run(format!("cannot start worker threads: {e}")))
}

/// A clock-by-clock model of the FPGA normal-estimation unit.
#[derive(Parser, Debug)]
#[command(name = "normal-rtl", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Runs the thesis's four test regions (5.2; region 2 two ways, as printed and as the
    /// text says: five neighbourhoods) and compares with the published normals and the f64
    /// reference.
    Thesis(thesis::Args),
    /// Runs the neighbourhoods of a text file (nine "x y z" lines each, ROM order: 3 x row
    /// + column, centre at 4).
    Neighbourhood(neighbourhood::Args),
    /// Writes a VCD waveform of one neighbourhood's run.
    Trace(trace::Args),
    /// Regenerates the HDL test vectors (ROM images, expected results).
    Vectors(vectors::Args),
    /// Computes a normal for every point of a point cloud file.
    Cloud(cloud::Args),
    /// Streams an organized cloud through the streaming unit (docs/stream.md): one result
    /// per pixel, the frame's cycles, cores, utilisation and buffers.
    Stream(stream::Args),
    /// Measures the models' speed side by side.
    Bench(bench::Args),
    /// Sweeps a grid of configurations over an input: cycles, accuracy, Pareto front.
    Explore(explore::Args),
    /// Writes the unit's VHDL (datapath, controller, blocks) for the configuration.
    Vhdl(vhdl::Args),
    /// Compares a simulator's VCD of the unit with the model's (`trace`), instant by instant.
    VcdDiff(vcd_diff::Args),
}

/// Parses the arguments, runs the command, prints errors as one line.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let r = match cli.command {
        Command::Thesis(a) => thesis::run(a),
        Command::Neighbourhood(a) => neighbourhood::run(a),
        Command::Trace(a) => trace::run(a),
        Command::Vectors(a) => vectors::run(a),
        Command::Cloud(a) => cloud::run(a),
        Command::Stream(a) => stream::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Explore(a) => explore::run(a),
        Command::Vhdl(a) => vhdl::run(a),
        Command::VcdDiff(a) => vcd_diff::run(a),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("normal-rtl: {}", e.message);
            ExitCode::from(e.code)
        }
    }
}
