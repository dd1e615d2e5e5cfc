//! What the tests that run the binary share: the binary, a scratch directory, a run that
//! must succeed.
// Each test binary that includes this module uses only part of it.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// The binary, to be given its arguments.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
}

/// An empty directory for the case `name` of this test binary (named after both, so that
/// test binaries running at once do not share one).
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("{}_{name}", env!("CARGO_CRATE_NAME")));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `cmd`, failing with the command and its standard error unless it succeeds; its
/// standard output.
pub fn ok(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// [`ok`], its standard output read as JSON.
pub fn ok_json(cmd: &mut Command) -> serde_json::Value {
    serde_json::from_str(&ok(cmd)).unwrap()
}
