//! `normal-rtl vhdl`: writes the unit's VHDL for a configuration.

use std::path::PathBuf;

use super::CliError;
use super::options::UnitArgs;
use normal_rtl::unit::Hardware;

/// Options of `vhdl`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output directory (created if missing; files of the same names are replaced).
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub unit: UnitArgs,
}

pub fn run(a: Args) -> Result<(), CliError> {
    let hw = Hardware::new(&a.unit.config(None))?;
    let files = normal_rtl::vhdl::emit(&hw).map_err(|e| CliError::input(e.to_string()))?;
    normal_rtl::vectors::write_files(&a.out, &files)
        .map_err(|e| CliError::run(format!("{}: {e}", a.out.display())))?;
    let bytes: usize = files.iter().map(|f| f.contents.len()).sum();
    println!(
        "wrote {} files ({bytes} bytes) to {}",
        files.len(),
        a.out.display()
    );
    Ok(())
}
