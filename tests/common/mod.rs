//! What the staleness tests share: run the binary's generator into a scratch directory and
//! list how the committed tree differs from what it writes now.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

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
#[allow(dead_code)] // not every test binary that includes this module calls it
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
    let out = Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args([subcommand, "--out", tmp.to_str().unwrap()])
        .args(options)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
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
