//! `normal-rtl bench`.

use super::CliError;

/// Options of `bench`.
#[derive(clap::Args, Debug)]
pub struct Args {}

pub fn run(_a: Args) -> Result<(), CliError> {
    Err(CliError::run("`bench` is not available in this build"))
}
