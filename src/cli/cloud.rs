//! `normal-rtl cloud`.

use super::CliError;

/// Options of `cloud`.
#[derive(clap::Args, Debug)]
pub struct Args {}

pub fn run(_a: Args) -> Result<(), CliError> {
    Err(CliError::run("`cloud` is not available in this build"))
}
