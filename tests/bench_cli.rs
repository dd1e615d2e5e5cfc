//! `normal-rtl bench --json --quick` reports every figure, each a positive rate.

use normal_rtl::unit::{Config, Hardware};
use std::process::{Command, Output};

/// Runs the `normal-rtl` binary with `args`.
fn normal_rtl_cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args(args)
        .output()
        .expect("run normal-rtl")
}

#[test]
fn quick_bench_reports_every_figure() {
    let out = normal_rtl_cli(&["bench", "--json", "--quick"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    for key in [
        "cycle_model_cycles_per_s",
        "cycle_model_ticked_cycles_per_s",
        "cycle_model_normals_per_s",
        "untimed_native_normals_per_s",
        "reference_normals_per_s",
    ] {
        let v = j[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} missing: {j}"));
        assert!(v > 0.0 && v.is_finite(), "{key} = {v}");
    }
    for key in [
        "cycle_model_softfloat_cycles_per_s",
        "untimed_softfloat_normals_per_s",
    ] {
        assert_softfloat_figure(&j[key], key);
    }
    for key in [
        "untimed_native_over_reference",
        "untimed_native_over_cycle_model",
    ] {
        let v = j["ratios"][key]
            .as_f64()
            .unwrap_or_else(|| panic!("ratio {key} missing"));
        assert!(v > 0.0 && v.is_finite(), "{key} = {v}");
    }
    // 529 surface points (3.4) and 1000 generated neighbourhoods.
    assert_eq!(j["neighbourhoods"], 1529);
    // Every neighbourhood costs at least the 104 cycles of the centroid (thesis 5.3).
    assert!(j["cycles_per_normal"].as_f64().unwrap() > 104.0);
    // The operations per normal are the model's own count on the same neighbourhoods.
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut m = hw.untimed_model();
    let hoods = normal_rtl::generate::bench_workload();
    let ops: u64 = hoods
        .iter()
        .map(|h| m.operations(h).iter().sum::<u64>())
        .sum();
    let per = j["operations_per_normal"].as_f64().unwrap();
    assert!(
        (per - ops as f64 / hoods.len() as f64).abs() < 1e-6,
        "{per}"
    );
    assert_softfloat_figure(
        &j["ratios"]["untimed_native_over_softfloat"],
        "untimed_native_over_softfloat",
    );
    // SoftFloat's cost per operation, and the ceiling it sets, are reported for the
    // arithmetic operations (Abs is a sign-bit operation and costs nothing).
    for k in ["Add", "Sub", "Mul", "Div", "Sqrt", "Lt", "Le"] {
        assert_softfloat_figure(&j["softfloat_ns_per_operation"][k], k);
    }
    assert_softfloat_figure(
        &j["untimed_softfloat_ceiling_normals_per_s"],
        "untimed_softfloat_ceiling_normals_per_s",
    );
}

/// A SoftFloat figure: a positive rate when the `softfloat` feature is built, `null`
/// (not measured) without it.
fn assert_softfloat_figure(v: &serde_json::Value, key: &str) {
    if cfg!(feature = "softfloat") {
        let x = v.as_f64().unwrap_or_else(|| panic!("{key} missing: {v}"));
        assert!(x > 0.0 && x.is_finite(), "{key} = {x}");
    } else {
        assert!(v.is_null(), "{key} is {v} without the softfloat feature");
    }
}

#[test]
fn bench_rejects_a_bad_duration() {
    let out = normal_rtl_cli(&["bench", "--seconds", "-3"]);
    assert_eq!(out.status.code(), Some(2));
}

const FRAME: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/capture0001.pcd");

#[test]
fn quick_bench_measures_a_frame_too() {
    let out = normal_rtl_cli(&["bench", "--json", "--quick", "--frame", FRAME]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let f = &j["frame"];
    // Every 100th point of the frame whose 3 x 3 neighbourhood is complete.
    let cloud = normal_rtl::io::cloud::read_cloud(
        std::path::Path::new(FRAME),
        &normal_rtl::io::cloud::ReadOptions::default(),
    )
    .unwrap();
    let n = normal_rtl::cloud::Neighbourhoods::new(&cloud);
    let expected = (0..cloud.points.len())
        .step_by(100)
        .filter(|&i| n.get(i).is_ok())
        .count();
    assert_eq!(f["neighbourhoods"], expected);
    for key in [
        "cycle_model_cycles_per_s",
        "untimed_native_normals_per_s",
        "reference_normals_per_s",
    ] {
        let v = f[key].as_f64().unwrap_or_else(|| panic!("{key}: {f}"));
        assert!(v > 0.0 && v.is_finite(), "{key} = {v}");
    }
    assert_softfloat_figure(
        &f["untimed_softfloat_normals_per_s"],
        "untimed_softfloat_normals_per_s",
    );
    // The frame's points iterate longer than the mixed set's (thesis constants).
    assert!(f["cycles_per_normal"].as_f64() > j["cycles_per_normal"].as_f64());
}

#[test]
fn bench_names_a_frame_it_cannot_read() {
    let out = normal_rtl_cli(&["bench", "--quick", "--frame", "no/such/frame.pcd"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no/such/frame.pcd"), "{err}");
}
