//! `normal-rtl explore`: the grid is the product of the values given, each row's cycles
//! follow the latency formula of its configuration, dominated rows are off the Pareto
//! front, a cloud's sample is deterministic, and bad grids are refused before anything
//! runs.

use std::path::Path;
use std::process::Output;

mod common;

use common::{bin, ok, scratch};
use normal_rtl::unit::{Config, Format, Hardware, StopRule};
use serde_json::Value;

const CAPTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/capture0001.pcd");

fn run(args: &[&str]) -> Output {
    bin().arg("explore").args(args).output().unwrap()
}

/// Runs explore with `--out DIR/rows.json` and returns the rows.
fn rows(dir: &Path, args: &[&str]) -> Vec<Value> {
    let out = dir.join("rows.json");
    ok(bin()
        .arg("explore")
        .args(args)
        .args(["--out", out.to_str().unwrap()]));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    v.as_array().unwrap().clone()
}

fn u(v: &Value) -> u64 {
    v.as_u64().unwrap_or_else(|| panic!("not a count: {v}"))
}

/// The configuration a row names, built through the library.
fn config_of(r: &Value) -> Config {
    let mut c = Config::default();
    c.arith.format = match r["format"].as_str().unwrap() {
        "binary32" => Format::Binary32,
        "bfloat16" => Format::Bfloat16,
        "binary16" => Format::Binary16,
        f => panic!("{f}"),
    };
    c.params.stop_rule = match r["stop_rule"].as_str().unwrap() {
        "relative" => StopRule::Relative,
        _ => StopRule::Absolute,
    };
    c.latencies.mul = u(&r["latency_mul"]) as u32;
    c.latencies.div = u(&r["latency_div"]) as u32;
    c
}

#[test]
fn the_grid_is_the_product_of_the_values() {
    let d = scratch("grid");
    let args = [
        "thesis:regions",
        "--format",
        "binary32,bfloat16",
        "--stop-rule",
        "relative,absolute",
        "--latency",
        "mul=5",
        "--latency",
        "mul=9",
        "--latency",
        "div=20",
    ];
    let r = rows(&d, &args);
    assert_eq!(r.len(), 2 * 2 * 3);
    let mut seen: Vec<String> = r
        .iter()
        .map(|x| {
            format!(
                "{} {} {} {}",
                x["format"], x["stop_rule"], x["latency_mul"], x["latency_div"]
            )
        })
        .collect();
    seen.sort();
    seen.dedup();
    assert_eq!(seen.len(), 12, "{seen:?}");
    // The labels tell the rows apart.
    let mut labels: Vec<&str> = r.iter().map(|x| x["label"].as_str().unwrap()).collect();
    labels.sort();
    labels.dedup();
    assert_eq!(labels.len(), 12);
    // The CSV has the same rows under a header.
    let csv = d.join("rows.csv");
    let o = run(&[&args[..], &["--out", csv.to_str().unwrap()]].concat());
    assert!(o.status.success());
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 1 + 12);
    assert!(text.starts_with("label,format,"));
}

#[test]
fn each_rows_cycles_follow_its_latency_formula() {
    let d = scratch("cycles");
    let r = rows(
        &d,
        &[
            "thesis:regions",
            "--format",
            "binary32,bfloat16",
            "--latency",
            "mul=3,div=30",
            "--latency",
            "mul=12",
            "--clock-mhz",
            "100",
        ],
    );
    let regions = normal_rtl::thesis::regions();
    for row in &r {
        let hw = Hardware::new(&config_of(row)).unwrap();
        let l = hw.latency();
        assert_eq!(u(&row["latency_l0_k9"]), l.l0(9));
        assert_eq!(u(&row["latency_iteration"]), l.iteration);
        // Each of min, median and max is L(k, N) for some k the regions can keep and some
        // N within N_MAX.
        for key in ["cycles_min", "cycles_median", "cycles_max"] {
            let v = u(&row[key]);
            let fits = (7..=9).any(|k| (1..=256).any(|n| l.cycles(k, n) == v));
            assert!(fits, "{} {key} = {v}", row["label"]);
        }
        // The total is the regions' cycles one after another, and the time at 100 MHz.
        let total: u64 = regions
            .iter()
            .map(|g| hw.untimed(&g.points).cycles.total)
            .sum();
        assert_eq!(u(&row["cycles_total"]), total);
        let s = row["fpga_seconds"].as_f64().unwrap();
        assert!((s - total as f64 * 10e-9).abs() < 1e-12, "{s}");
        assert_eq!(u(&row["neighbourhoods"]), 5);
    }
}

/// Whether `a` is dominated in the rows' table by the column `cost` against accuracy,
/// equal accuracies told apart by the median angle.
fn dominated(r: &[Value], a: &Value, cost: &str) -> bool {
    let angle = |x: &Value| x["well_posed_median_deg"].as_f64().unwrap_or(f64::INFINITY);
    let point = |x: &Value| {
        (
            x[cost].as_f64().unwrap(),
            x["accuracy_pct"].as_f64().unwrap(),
        )
    };
    r.iter().any(|b| {
        let (pa, pb) = (point(a), point(b));
        let ge = pb.1 > pa.1 || (pb.1 == pa.1 && angle(b) <= angle(a));
        let gt = pb.1 > pa.1 || (pb.1 == pa.1 && angle(b) < angle(a));
        pb.0 <= pa.0 && ge && (pb.0 < pa.0 || gt)
    })
}

#[test]
fn a_dominated_row_is_off_the_pareto_front() {
    let d = scratch("pareto");
    let grid = [
        "thesis:surface",
        "--format",
        "binary32,bfloat16",
        "--latency",
        "mul=5",
        "--latency",
        "mul=9",
    ];
    for (objective, cost) in [
        (None, "fpga_seconds_input"),
        (Some("fpga-time"), "fpga_seconds_input"),
        (Some("median-cycles"), "cycles_median"),
        (Some("max-cycles"), "cycles_max"),
    ] {
        let mut args = grid.to_vec();
        if let Some(o) = objective {
            args.extend(["--objective", o]);
        }
        let r = rows(&d, &args);
        for a in &r {
            assert_eq!(a["pareto"], !dominated(&r, a, cost), "{}", a["label"]);
            assert_eq!(a["objective"], objective.unwrap_or("fpga-time"));
        }
        // Slower multipliers change no bit, only cycles: each mul=9 row is dominated by
        // its mul=5 row.
        for f in ["binary32", "bfloat16"] {
            let get = |m: u64| {
                r.iter()
                    .find(|x| x["format"] == f && u(&x["latency_mul"]) == m)
                    .unwrap()
            };
            assert_eq!(get(5)["accuracy_pct"], get(9)["accuracy_pct"]);
            assert!(get(5)[cost].as_f64() < get(9)[cost].as_f64());
            assert_eq!(get(9)["pareto"], false);
        }
        assert!(r.iter().any(|x| x["pareto"] == true));
    }
}

#[test]
fn the_front_weighs_fpga_time_by_default() {
    let d = scratch("objective");
    let row = |r: &[Value], f: &str, div: u64| {
        r.iter()
            .find(|x| x["format"] == f && u(&x["latency_div"]) == div)
            .unwrap()
            .clone()
    };
    // On the surface bfloat16 with div=16 has the fewest median cycles but about twice
    // binary32's FPGA time: on the front by median cycles only.
    let grid = [
        "thesis:surface",
        "--format",
        "binary32,bfloat16",
        "--latency",
        "div=16",
        "--latency",
        "div=20",
    ];
    let r = rows(&d, &grid);
    let (b32, bf) = (row(&r, "binary32", 16), row(&r, "bfloat16", 16));
    assert!(bf["cycles_median"].as_f64() < b32["cycles_median"].as_f64());
    assert!(
        bf["fpga_seconds_input"].as_f64().unwrap()
            > 1.5 * b32["fpga_seconds_input"].as_f64().unwrap()
    );
    assert_eq!(
        (b32["pareto"].clone(), bf["pareto"].clone()),
        (true.into(), false.into())
    );
    let r = rows(&d, &[&grid[..], &["--objective", "median-cycles"]].concat());
    assert_eq!(row(&r, "bfloat16", 16)["pareto"], true);
    // On the regions accuracy saturates: the median angle decides, so binary32, with half
    // bfloat16's angle, stays on the front beside it.
    let r = rows(&d, &["thesis:regions", "--format", "binary32,bfloat16"]);
    assert_eq!(r[0]["accuracy_pct"], r[1]["accuracy_pct"]);
    assert!(r[0]["well_posed_median_deg"].as_f64() < r[1]["well_posed_median_deg"].as_f64());
    assert_eq!(r[0]["pareto"], true, "{}", r[0]["label"]);
    // The printed table names the objective, and its status columns add up.
    let o = run(&[
        &grid[..],
        &[
            "--objective",
            "max-cycles",
            "--out",
            d.join("t.csv").to_str().unwrap(),
        ],
    ]
    .concat());
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(text.contains("pareto (--objective max-cycles)"), "{text}");
    let header = text.lines().find(|l| l.starts_with("label")).unwrap();
    for c in ["ok", "too_few", "non_finite", "not_conv", "singular"] {
        assert!(header.split_whitespace().any(|h| h == c), "{header}");
    }
    let rows_printed: Vec<&str> = text.lines().filter(|l| l.starts_with("format=")).collect();
    assert_eq!(rows_printed.len(), 4, "{text}");
    for l in rows_printed {
        // label (two words), cycles, FPGA s, then the five statuses.
        let f: Vec<&str> = l.split_whitespace().collect();
        let sum: u64 = f[4..9].iter().map(|v| v.parse::<u64>().unwrap()).sum();
        assert_eq!(sum, 529, "{l}");
    }
}

#[test]
fn a_cloud_sample_is_deterministic_and_scaled() {
    let d = scratch("sample");
    let png = d.join("p.png");
    let args = [
        CAPTURE,
        "--sample",
        "300",
        "--sigma-mode",
        "trace",
        "--sigma",
        "-0.017",
        "--d-thr",
        "0.05",
        "--format",
        "binary32,bfloat16",
        "--png",
        png.to_str().unwrap(),
    ];
    let a = rows(&d, &args);
    let b = rows(&d, &args);
    assert_eq!(a, b);
    for row in &a {
        assert_eq!(u(&row["neighbourhoods"]), 300);
        let all = u(&row["input_neighbourhoods"]);
        assert!(all > 200_000, "{all}");
        let (s, si) = (
            row["fpga_seconds"].as_f64().unwrap(),
            row["fpga_seconds_input"].as_f64().unwrap(),
        );
        assert!((si / s - all as f64 / 300.0).abs() < 1e-6);
    }
    // The thesis's format agrees with the reference on the well-posed sample (issue 14:
    // 100 % on the whole frame); bfloat16 does not.
    assert!(a[0]["accuracy_pct"].as_f64().unwrap() > 99.0);
    assert!(a[1]["accuracy_pct"].as_f64().unwrap() < 90.0);
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
}

#[test]
fn bad_grids_are_refused_before_anything_is_written() {
    let d = scratch("bad");
    let out = d.join("rows.csv");
    let o = out.to_str().unwrap();
    for (args, says) in [
        (
            vec!["thesis:regions", "--format", "binary32,octal"],
            "octal",
        ),
        (
            vec![
                "thesis:regions",
                "--latency",
                "mul=5",
                "--latency",
                "DIV4_9=3",
            ],
            "DIV4_9",
        ),
        (vec!["thesis:regions", "--d-thr", "0.3,-1"], "d_THR"),
        (
            vec![
                "thesis:regions",
                "--rom-coordinates",
                "absolute,relative",
                "--d-thr",
                "1e-40",
            ],
            "ROM scale",
        ),
        (vec!["thesis:regions", "--clock-mhz", "0"], "--clock-mhz"),
        (vec!["no/such/file.pcd"], "no/such/file.pcd"),
        (vec!["thesis"], "thesis:surface and thesis:regions"),
        (
            vec!["thesis:regions", "--latency", "div=16,div=20"],
            "repeat the flag: --latency div=16 --latency div=20",
        ),
        (
            vec!["thesis:regions", "--latency", "DIV4_1=20,DIV4_1=30"],
            "DIV4_1 twice",
        ),
        (
            vec!["thesis:regions", "--format", "bfloat16,bfloat16"],
            "twice",
        ),
        (vec!["thesis:regions", "--objective", "cycles"], "fpga-time"),
    ] {
        let r = run(&[&args[..], &["--out", o]].concat());
        let err = String::from_utf8_lossy(&r.stderr).to_string();
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote {o}");
    }
    // A configuration the library refuses is one line naming the row.
    let r = run(&[
        "thesis:regions",
        "--latency",
        "mul=5",
        "--latency",
        "DIV4_9=3",
        "--out",
        o,
    ]);
    let err = String::from_utf8_lossy(&r.stderr).to_string();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("latency=DIV4_9=3"), "{err}");
    let r = run(&[
        "thesis:regions",
        "--out",
        d.join("rows.txt").to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains(".csv or .json"));
}

/// The docs' explore pictures are what their commands draw now (SVG: the same bytes on
/// every machine, the viewer draws the text); `cargo xtask regen` redraws them.
#[test]
fn the_docs_explore_pictures_are_current() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("docs_pictures_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for p in normal_rtl::explore::DOC_PICTURES {
        let svg = dir.join("now.svg");
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
            .current_dir(root)
            .args(p.args())
            .arg("--out")
            .arg(dir.join("table.csv"))
            .arg("--plot")
            .arg(&svg)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let now = std::fs::read(&svg).unwrap();
        let committed = std::fs::read(root.join(p.path)).unwrap_or_default();
        assert!(
            now == committed,
            "{} is stale: redraw it with `cargo xtask regen`",
            p.path
        );
        assert!(now.starts_with(b"<svg"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
