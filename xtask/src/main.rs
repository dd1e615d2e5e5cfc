//! The repository's own tasks, run as `cargo xtask TASK` (the alias is in
//! `.cargo/config.toml`).
//!
//! - `regen`: rewrites every committed generated file (the untimed model's kernels,
//!   `hdl/gen/`, the IP core models, `docs/states.md`, the test vectors) and removes the
//!   files a family no longer writes. Run it once after a change to the design table,
//!   then the tests.
//! - `regen --check`: writes nothing; lists the stale files and fails if there are any.

use std::path::Path;
use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask regen [--check]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let check = match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["regen"] => false,
        ["regen", "--check"] => true,
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask/ lies in the repository");
    let families = match normal_rtl::regen::families() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    if check {
        let stale = normal_rtl::regen::stale(root, &families);
        for s in &stale {
            println!("{s}");
        }
        if stale.is_empty() {
            let n: usize = families.iter().map(|f| f.files.len()).sum();
            println!("all {n} generated files are current");
            return ExitCode::SUCCESS;
        }
        eprintln!(
            "{} stale; run `{}`",
            stale.len(),
            normal_rtl::regen::COMMAND
        );
        return ExitCode::FAILURE;
    }
    match normal_rtl::regen::write(root, &families) {
        Ok(ch) => {
            for p in &ch.written {
                println!("wrote   {p}");
            }
            for p in &ch.removed {
                println!("removed {p}");
            }
            println!(
                "{} written, {} removed, {} already current",
                ch.written.len(),
                ch.removed.len(),
                ch.unchanged
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
