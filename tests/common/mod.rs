//! What the tests that run the binary share: the binary, a scratch directory, a run that
//! must succeed; and the staleness check, which runs the binary's generator into a scratch
//! directory and lists how the committed tree differs from what it writes now.
// Each test binary that includes this module uses only part of it.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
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

/// Every file under `dir` (recursively), by path relative to it.
pub fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(base, &p, out);
            } else {
                let rel = p
                    .strip_prefix(base)
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/");
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Runs `normal-rtl SUBCOMMAND --out SCRATCH` and compares what it writes with the
/// committed directory `committed` (shown as `shown/...`): one line per missing,
/// differing (with the first differing line) or no longer generated file.
pub fn stale(subcommand: &str, committed: &Path, shown: &str) -> Vec<String> {
    stale_with(subcommand, &[], committed, shown, &[])
}

/// [`stale`] with `options` after `--out SCRATCH`, leaving the committed files under the
/// subdirectories `skip` (other generated sets) out of the comparison.
pub fn stale_with(
    subcommand: &str,
    options: &[String],
    committed: &Path,
    shown: &str,
    skip: &[&str],
) -> Vec<String> {
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("stale_{subcommand}_{}", shown.replace('/', "_")));
    let _ = std::fs::remove_dir_all(&tmp);
    ok(bin()
        .args([subcommand, "--out", tmp.to_str().unwrap()])
        .args(options));
    let fresh = files(&tmp);
    let mut old = files(committed);
    old.retain(|p, _| !skip.iter().any(|d| p.starts_with(&format!("{d}/"))));
    let mut problems = Vec::new();
    for (path, new) in &fresh {
        match old.get(path) {
            None => problems.push(format!("{shown}/{path}: missing")),
            Some(o) if o != new => {
                let (o, n) = (String::from_utf8_lossy(o), String::from_utf8_lossy(new));
                let line = o
                    .lines()
                    .zip(n.lines())
                    .position(|(a, b)| a != b)
                    .map(|i| {
                        format!(
                            "line {}: committed {:?}, now {:?}",
                            i + 1,
                            o.lines().nth(i).unwrap(),
                            n.lines().nth(i).unwrap()
                        )
                    })
                    .unwrap_or_else(|| {
                        format!(
                            "{} lines committed, {} now",
                            o.lines().count(),
                            n.lines().count()
                        )
                    });
                problems.push(format!("{shown}/{path} differs: {line}"));
            }
            _ => {}
        }
    }
    for path in old.keys().filter(|p| !fresh.contains_key(*p)) {
        problems.push(format!("{shown}/{path}: not generated any more"));
    }
    problems
}
