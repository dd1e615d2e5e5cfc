//! `normal-rtl bench --json --quick` reports every figure, each a positive rate.

use std::process::Command;

#[test]
fn quick_bench_reports_every_figure() {
    let out = Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args(["bench", "--json", "--quick"])
        .output()
        .expect("run normal-rtl");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    for key in [
        "cycle_model_cycles_per_s",
        "cycle_model_ticked_cycles_per_s",
        "cycle_model_softfloat_cycles_per_s",
        "cycle_model_normals_per_s",
        "untimed_native_normals_per_s",
        "untimed_softfloat_normals_per_s",
        "reference_normals_per_s",
    ] {
        let v = j[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key} missing: {j}"));
        assert!(v > 0.0 && v.is_finite(), "{key} = {v}");
    }
    for key in [
        "untimed_native_over_reference",
        "untimed_native_over_cycle_model",
        "untimed_native_over_softfloat",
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
}

#[test]
fn bench_rejects_a_bad_duration() {
    let out = Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args(["bench", "--seconds", "-3"])
        .output()
        .expect("run normal-rtl");
    assert_eq!(out.status.code(), Some(2));
}
