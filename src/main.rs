//! The `normal-rtl` command line: one module per subcommand, over the library's public API.
mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
