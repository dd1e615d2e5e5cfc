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

#[test]
fn a_dominated_row_is_off_the_pareto_front() {
    let d = scratch("pareto");
    let r = rows(
        &d,
        &[
            "thesis:surface",
            "--format",
            "binary32,bfloat16",
            "--latency",
            "mul=5",
            "--latency",
            "mul=9",
        ],
    );
    let point = |x: &Value| {
        (
            x["cycles_median"].as_f64().unwrap(),
            x["accuracy_pct"].as_f64().unwrap(),
        )
    };
    for a in &r {
        let dominated = r.iter().any(|b| {
            let (pa, pb) = (point(a), point(b));
            pb.0 <= pa.0 && pb.1 >= pa.1 && (pb.0 < pa.0 || pb.1 > pa.1)
        });
        assert_eq!(a["pareto"], !dominated, "{}", a["label"]);
    }
    // Slower multipliers change no bit, only cycles: each mul=9 row is dominated by its
    // mul=5 row.
    for f in ["binary32", "bfloat16"] {
        let get = |m: u64| {
            r.iter()
                .find(|x| x["format"] == f && u(&x["latency_mul"]) == m)
                .unwrap()
        };
        assert_eq!(get(5)["accuracy_pct"], get(9)["accuracy_pct"]);
        assert!(u(&get(5)["cycles_median"]) < u(&get(9)["cycles_median"]));
        assert_eq!(get(9)["pareto"], false);
    }
    assert!(r.iter().any(|x| x["pareto"] == true));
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
