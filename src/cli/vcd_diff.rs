//! `normal-rtl vcd-diff`: compares a simulator's VCD of the unit with the model's.

use std::path::PathBuf;

use super::CliError;
use normal_rtl::vcd_diff::{Options, compare_files};

/// Options of `vcd-diff`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The model's VCD (`normal-rtl trace`).
    pub model: PathBuf,
    /// The simulator's VCD of the same run (GHDL `--vcd`, ModelSim `vcd file`).
    pub sim: PathBuf,
    /// Compare every signal of the model's dump, not only registers, counters and states.
    #[arg(long)]
    pub all: bool,
    /// The clock period in ns, for the cycle numbers of the report.
    #[arg(long, default_value_t = normal_rtl::trace::CLOCK_PERIOD_NS)]
    pub period_ns: u64,
}

pub fn run(a: Args) -> Result<(), CliError> {
    let opts = Options {
        all: a.all,
        period_fs: a.period_ns.max(1) * 1_000_000,
    };
    let r = compare_files(&a.model, &a.sim, opts).map_err(|e| CliError::input(e.to_string()))?;
    print!("{r}");
    if r.equal() {
        Ok(())
    } else {
        Err(CliError::run("the waveforms differ"))
    }
}
