//! `normal-rtl trace`.

use super::CliError;

/// Options of `trace`.
#[derive(clap::Args, Debug)]
pub struct Args {}

pub fn run(_a: Args) -> Result<(), CliError> {
    Err(CliError::run("`trace` is not available in this build"))
}
