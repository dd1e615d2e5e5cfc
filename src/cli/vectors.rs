//! `normal-rtl vectors`: regenerates the HDL test vectors (ROM images, expected results).

use std::path::PathBuf;

use super::CliError;
use super::options::UnitArgs;
use normal_rtl::unit::Hardware;
use normal_rtl::vectors;

/// Options of `vectors`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Output directory (created if missing; files of the same names are replaced).
    #[arg(long, default_value = "vectors")]
    pub out: PathBuf,
    #[command(flatten)]
    pub unit: UnitArgs,
}

pub fn run(a: Args) -> Result<(), CliError> {
    let hw = Hardware::new(&a.unit.config(None))?;
    let set = vectors::vector_set();
    let files = vectors::generate(&hw, &set);
    vectors::write_files(&a.out, &files)
        .map_err(|e| CliError::run(format!("{}: {e}", a.out.display())))?;
    let bytes: usize = files.iter().map(|f| f.contents.len()).sum();
    println!(
        "wrote {} files ({bytes} bytes) for {} vectors to {}",
        files.len(),
        set.len(),
        a.out.display()
    );
    Ok(())
}
