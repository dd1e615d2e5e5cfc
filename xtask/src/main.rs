//! The repository's own tasks, run as `cargo xtask TASK` (the alias is in
//! `.cargo/config.toml`).
//!
//! - `regen`: rewrites every committed generated file (the untimed model's kernels,
//!   `hdl/gen/`, the IP core models, `docs/states.md`, the test vectors, the C ABI's
//!   header) and removes the
//!   files a family no longer writes. Run it once after a change to the design table,
//!   then the tests.
//!   It draws the docs' explore pictures with the binary (`cargo run --bin normal-rtl`).
//!   Where Graphviz's `dot` is installed, it also draws each state diagram
//!   (`docs/states_*.dot`) as the SVG beside it; without it, it says so and leaves them.
//! - `regen --check`: writes nothing; lists the stale files and fails if there are any.

use std::path::Path;
use std::process::{Command, ExitCode};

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
    let mut families = match normal_rtl::regen::families() {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    // The C ABI's header, which cbindgen writes from crates/capi (a crate the library's
    // own families cannot build); its test checks it too.
    families.push(normal_rtl::regen::Family {
        name: "the C ABI's header".into(),
        dir: "crates/capi/include".into(),
        files: vec![normal_rtl::regen::File {
            path: "normal_rtl.h".into(),
            bytes: normal_rtl_capi::header().into_bytes(),
        }],
        owns: normal_rtl::regen::Owns::Written,
    });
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
            match draw_doc_pictures(root) {
                ExitCode::SUCCESS => render_state_diagrams(root, &families),
                failed => failed,
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Draws every `docs/states_*.dot` as the SVG beside it with Graphviz, where it is
/// installed (Debian `graphviz`); its output depends on its version, so the SVGs are not
/// checked for staleness.
fn render_state_diagrams(root: &Path, families: &[normal_rtl::regen::Family]) -> ExitCode {
    let dots: Vec<_> = families
        .iter()
        .filter(|f| f.dir == "docs")
        .flat_map(|f| &f.files)
        .filter(|f| f.path.ends_with(".dot"))
        .map(|f| root.join("docs").join(&f.path))
        .collect();
    if Command::new("dot").arg("-V").output().is_err() {
        println!("Graphviz's dot is not installed: the state diagrams' SVGs are left as they are");
        return ExitCode::SUCCESS;
    }
    for dot in dots {
        let svg = dot.with_extension("svg");
        match Command::new("dot")
            .arg("-Tsvg")
            .arg(&dot)
            .arg("-o")
            .arg(&svg)
            .status()
        {
            Ok(s) if s.success() => println!(
                "drew    {}",
                svg.strip_prefix(root).unwrap_or(&svg).display()
            ),
            _ => {
                eprintln!("error: dot -Tsvg {} failed", dot.display());
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}

/// Draws the docs' explore pictures (`normal_rtl::explore::DOC_PICTURES`) with the
/// binary, as their pages say.
fn draw_doc_pictures(root: &Path) -> ExitCode {
    let table = std::env::temp_dir().join(format!("xtask_regen_{}.csv", std::process::id()));
    for p in normal_rtl::explore::DOC_PICTURES {
        let status = Command::new(env!("CARGO"))
            .current_dir(root)
            .args(["run", "--release", "--quiet", "--bin", "normal-rtl", "--"])
            .args(p.args())
            .arg("--out")
            .arg(&table)
            .args(["--plot", p.path])
            .stdout(std::process::Stdio::null())
            .status();
        match status {
            Ok(s) if s.success() => println!("drew    {}", p.path),
            _ => {
                eprintln!("error: normal-rtl {} failed", p.args().join(" "));
                return ExitCode::FAILURE;
            }
        }
    }
    let _ = std::fs::remove_file(&table);
    ExitCode::SUCCESS
}
