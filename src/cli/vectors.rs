//! `normal-rtl vectors`.

use super::CliError;

/// Options of `vectors`.
#[derive(clap::Args, Debug)]
pub struct Args {}

pub fn run(_a: Args) -> Result<(), CliError> {
    Err(CliError::run("`vectors` is not available in this build"))
}
