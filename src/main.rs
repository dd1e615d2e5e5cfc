//! The `normal-rtl` command line.
fn main() -> std::process::ExitCode {
    normal_rtl::cli::main()
}
