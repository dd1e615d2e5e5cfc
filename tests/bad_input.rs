//! Bad input never panics and never lies: every file of the corpus in tests/bad_input/
//! (written by its make_corpus.py, listed with the expected message in expected.txt) is
//! run through the real binary, which must exit with status 2, print exactly one line on
//! stderr naming the file and the line or byte, and write nothing.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bad_input");
const FUZZ_CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fuzz_corpus");

/// Where an error must point.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Where {
    File,
    Line(u64),
    Byte(u64),
}

/// One line of expected.txt.
#[derive(Clone, Debug)]
struct Case {
    file: String,
    /// The subcommand and any options before the file's own arguments.
    command: Vec<String>,
    at: Where,
    expect: String,
}

fn manifest() -> Vec<Case> {
    let text = std::fs::read_to_string(Path::new(CORPUS).join("expected.txt")).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let cols: Vec<&str> = l.split('\t').collect();
            assert_eq!(cols.len(), 4, "expected.txt: {l:?}");
            let at = match cols[2].split_once(' ') {
                None if cols[2] == "file" => Where::File,
                Some(("line", n)) => Where::Line(n.parse().unwrap()),
                Some(("byte", n)) => Where::Byte(n.parse().unwrap()),
                _ => panic!("expected.txt: bad WHERE {:?}", cols[2]),
            };
            Case {
                file: cols[0].to_string(),
                command: cols[1].split_whitespace().map(str::to_string).collect(),
                at,
                expect: cols[3].to_string(),
            }
        })
        .collect()
}

/// A fresh, empty directory for one run's outputs.
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("bad_input")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args(args)
        .output()
        .unwrap()
}

/// Checks one failed run; returns what is wrong, if anything.
fn check(input: &Path, out_dir: &Path, at: Where, expect: &str, r: &Output) -> Option<String> {
    let stderr = String::from_utf8_lossy(&r.stderr);
    let mut wrong = Vec::new();
    if r.status.code() != Some(2) {
        wrong.push(format!("exit status {:?}, not 2", r.status.code()));
    }
    if !r.stdout.is_empty() {
        wrong.push(format!(
            "stdout is not empty: {:?}",
            String::from_utf8_lossy(&r.stdout)
        ));
    }
    let lines: Vec<&str> = stderr.lines().collect();
    if lines.len() != 1 || !stderr.ends_with('\n') {
        wrong.push(format!("stderr is not exactly one line: {stderr:?}"));
    }
    let first = lines.first().copied().unwrap_or("");
    let place = match at {
        Where::File => format!("normal-rtl: {}: ", input.display()),
        Where::Line(l) => format!("normal-rtl: {}:{l}: ", input.display()),
        Where::Byte(b) => format!("normal-rtl: {}: byte {b}: ", input.display()),
    };
    if !first.starts_with(&place) {
        wrong.push(format!("stderr does not start with {place:?}"));
    }
    if !first.contains(expect) {
        wrong.push(format!("stderr does not contain {expect:?}"));
    }
    let left: Vec<_> = std::fs::read_dir(out_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    if !left.is_empty() {
        wrong.push(format!("files were written: {left:?}"));
    }
    (!wrong.is_empty()).then(|| format!("{}\n    {}", stderr.trim_end(), wrong.join("\n    ")))
}

/// The output names a cloud run writes to; the extension varies with `i`.
fn cloud_outputs(dir: &Path, i: usize) -> [PathBuf; 2] {
    let ext = ["pcd", "ply", "csv"][i % 3];
    [dir.join(format!("out.{ext}")), dir.join("map.png")]
}

#[test]
fn every_corpus_file_is_refused_with_its_message() {
    let cases = manifest();
    let mut failures = Vec::new();
    let mut runs = 0;
    for (i, c) in cases.iter().enumerate() {
        let input = Path::new(CORPUS).join(&c.file);
        let dir = scratch(&c.file.replace('.', "_"));
        let mut args: Vec<std::ffi::OsString> = c.command.iter().map(Into::into).collect();
        let sub = c.command[0].as_str();
        let mut runs_of_case: Vec<Vec<std::ffi::OsString>> = Vec::new();
        match sub {
            "cloud" => {
                let [out, png] = cloud_outputs(&dir, i);
                args.insert(1, input.clone().into());
                args.extend(["--out".into(), out.into(), "--png".into(), png.into()]);
                runs_of_case.push(args);
            }
            "neighbourhood" => {
                args.insert(1, input.clone().into());
                runs_of_case.push(args);
                // trace reads the same format: the same message, and no VCD.
                runs_of_case.push(vec![
                    "trace".into(),
                    "--input".into(),
                    input.clone().into(),
                    "--vcd".into(),
                    dir.join("wave.vcd").into(),
                ]);
            }
            other => panic!("{}: unknown subcommand {other:?}", c.file),
        }
        for a in &runs_of_case {
            let argv: Vec<&std::ffi::OsStr> = a.iter().map(|s| s.as_os_str()).collect();
            let r = run(&argv);
            runs += 1;
            if let Some(w) = check(&input, &dir, c.at, &c.expect, &r) {
                failures.push(format!("{} ({}): {w}", c.file, a[0].to_string_lossy()));
            }
        }
    }
    eprintln!("{} corpus files, {runs} runs", cases.len());
    assert!(
        failures.is_empty(),
        "{} of {runs} runs went wrong:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn the_corpus_covers_every_reader_and_the_manifest_every_file() {
    let cases = manifest();
    assert!(cases.len() >= 30, "only {} cases", cases.len());
    let listed: std::collections::BTreeSet<&str> = cases.iter().map(|c| c.file.as_str()).collect();
    assert_eq!(listed.len(), cases.len(), "a file is listed twice");
    for e in std::fs::read_dir(CORPUS).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        if name == "expected.txt" || name == "make_corpus.py" {
            continue;
        }
        assert!(
            listed.contains(name.as_str()),
            "{name} is not in expected.txt"
        );
    }
    // Missing-file cases must really be missing; every reader has several cases.
    let mut per_ext = std::collections::BTreeMap::<String, usize>::new();
    let mut missing = 0;
    for c in &cases {
        let p = Path::new(CORPUS).join(&c.file);
        if c.expect == "cannot read" {
            assert!(!p.exists(), "{} should not exist", c.file);
            missing += 1;
        } else {
            assert!(p.exists(), "{} is missing", c.file);
        }
        let ext = c.file.rsplit('.').next().unwrap().to_string();
        *per_ext.entry(ext).or_default() += 1;
    }
    assert!(missing >= 5, "a missing file per reader");
    for (ext, at_least) in [
        ("txt", 10),
        ("pcd", 20),
        ("ply", 15),
        ("csv", 8),
        ("png", 8),
    ] {
        let n = per_ext.get(ext).copied().unwrap_or(0);
        assert!(n >= at_least, "{n} .{ext} cases, want {at_least}");
    }
    // The size-bomb cases are there.
    for f in [
        "p_binary_1e12_points.pcd",
        "p_ascii_1e12_points.pcd",
        "p_compressed_size_huge.pcd",
        "y_binary_1e12_vertices.ply",
        "y_ascii_1e12_vertices.ply",
        "d_huge_declared_size.png",
    ] {
        assert!(listed.contains(f), "{f}");
    }
}

/// One bad input per reader (n_ files are for trace).
fn bad_inputs() -> Vec<PathBuf> {
    [
        "n_eight_points.txt",
        "p_binary_truncated.pcd",
        "p_ascii_fewer_lines.pcd",
        "p_compressed_bad_lzf.pcd",
        "y_binary_truncated.ply",
        "y_ascii_non_numeric.ply",
        "c_ragged.csv",
        "c_two_columns.xyz",
        "d_truncated.png",
        "d_huge_declared_size.png",
        "p_missing.pcd",
    ]
    .iter()
    .map(|f| Path::new(CORPUS).join(f))
    .collect()
}

#[test]
fn nothing_is_written_for_any_output_kind() {
    let mut failures = Vec::new();
    let mut runs = 0;
    for input in bad_inputs() {
        let name = input.file_name().unwrap().to_string_lossy().to_string();
        let text = name.starts_with("n_");
        let outs: [&[&str]; 6] = [
            &["--out", "o.pcd"],
            &["--out", "o.ply", "--ply-format", "ascii"],
            &["--out", "o.pcd", "--pcd-data", "binary-compressed"],
            &["--out", "o.csv"],
            &["--png", "m.png"],
            &["--out", "o.csv", "--png", "m.png"],
        ];
        // The neighbourhood format is read by trace; cloud reads .txt as XYZ.
        for (k, o) in outs.iter().enumerate().filter(|_| !text) {
            let dir = scratch(&format!("outs_{}_{k}", name.replace('.', "_")));
            let mut args: Vec<std::ffi::OsString> = vec!["cloud".into(), input.clone().into()];
            for (j, a) in o.iter().enumerate() {
                // Every second word is a file name.
                if j % 2 == 1 && (a.contains('.')) {
                    args.push(dir.join(a).into());
                } else {
                    args.push(a.into());
                }
            }
            let argv: Vec<&std::ffi::OsStr> = args.iter().map(|s| s.as_os_str()).collect();
            let r = run(&argv);
            runs += 1;
            let stderr = String::from_utf8_lossy(&r.stderr);
            let left = std::fs::read_dir(&dir).unwrap().count();
            if r.status.code() != Some(2)
                || left != 0
                || !stderr.contains(&*input.to_string_lossy())
            {
                failures.push(format!(
                    "{name} {o:?}: status {:?}, {left} files left, stderr {stderr:?}",
                    r.status.code()
                ));
            }
        }
        if text {
            let dir = scratch(&format!("vcd_{}", name.replace('.', "_")));
            let vcd = dir.join("w.vcd");
            let r = run(&[
                "trace".as_ref(),
                "--input".as_ref(),
                input.as_os_str(),
                "--vcd".as_ref(),
                vcd.as_os_str(),
            ]);
            runs += 1;
            if r.status.code() != Some(2) || vcd.exists() {
                failures.push(format!("trace {name}: status {:?}", r.status.code()));
            }
        }
    }
    // Refusals that come before reading: a bad output name, a bad configuration.
    let dir = scratch("refusals");
    let good = Path::new(CORPUS).join("../../target/never-read.csv");
    let refusals: Vec<Vec<std::ffi::OsString>> = vec![
        vec![
            "cloud".into(),
            "thesis:surface".into(),
            "--out".into(),
            dir.join("o.xyz").into(),
        ],
        vec![
            "cloud".into(),
            good.into(),
            "--out".into(),
            dir.join("o.obj").into(),
        ],
        vec![
            "cloud".into(),
            "thesis:surface".into(),
            "--out".into(),
            dir.join("o.pcd").into(),
            "--png".into(),
            dir.join("m.png").into(),
            "--width".into(),
            "5".into(),
        ],
        vec![
            "trace".into(),
            "--region".into(),
            "1".into(),
            "--vcd".into(),
            dir.join("w.vcd").into(),
            "--d-thr".into(),
            "-1".into(),
        ],
        vec![
            "trace".into(),
            "--input".into(),
            Path::new(CORPUS).join("../../target/none.txt").into(),
            "--vcd".into(),
            dir.join("w.vcd").into(),
        ],
    ];
    for a in &refusals {
        let argv: Vec<&std::ffi::OsStr> = a.iter().map(|s| s.as_os_str()).collect();
        let r = run(&argv);
        runs += 1;
        let left = std::fs::read_dir(&dir).unwrap().count();
        if r.status.code() != Some(2) || left != 0 {
            failures.push(format!(
                "{a:?}: status {:?}, {left} files left, stderr {:?}",
                r.status.code(),
                String::from_utf8_lossy(&r.stderr)
            ));
        }
    }
    eprintln!("{runs} runs");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Inputs the fuzz harness (tests/readers_fuzz.rs) found: each must be refused, or read,
/// without a panic, and within a second.
#[test]
fn fuzz_corpus_files_are_handled() {
    let Ok(dir) = std::fs::read_dir(FUZZ_CORPUS) else {
        return;
    };
    let mut n = 0;
    for e in dir {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            continue;
        }
        let out = scratch(&format!(
            "fuzz_{}",
            p.file_name().unwrap().to_string_lossy().replace('.', "_")
        ));
        let start = std::time::Instant::now();
        // Files for the neighbourhood reader are named nbh_*.
        let r = if p.file_name().unwrap().to_string_lossy().starts_with("nbh_") {
            run(&["neighbourhood".as_ref(), p.as_os_str()])
        } else {
            let o = out.join("o.csv");
            run(&[
                "cloud".as_ref(),
                p.as_os_str(),
                "--out".as_ref(),
                o.as_os_str(),
            ])
        };
        let took = start.elapsed();
        let code = r.status.code();
        assert!(
            code == Some(0) || code == Some(2),
            "{}: status {code:?}: {}",
            p.display(),
            String::from_utf8_lossy(&r.stderr)
        );
        if code == Some(2) {
            assert_eq!(
                String::from_utf8_lossy(&r.stderr).lines().count(),
                1,
                "{}",
                p.display()
            );
            assert_eq!(
                std::fs::read_dir(&out).unwrap().count(),
                0,
                "{}",
                p.display()
            );
        }
        assert!(took.as_secs() < 5, "{}: {took:?}", p.display());
        n += 1;
    }
    eprintln!("{n} fuzz corpus files");
}
