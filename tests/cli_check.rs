//! A wrong normal is never silent: `neighbourhood` and `trace` print the f64 reference's
//! normal and the angle beside the unit's, and warn when a well-posed neighbourhood's
//! normal is more than 1 degree off.

use std::process::Command;

mod common;

use common::{bin, scratch};
use normal_rtl::reference::{angle_deg, reference_normal};

/// Runs `cmd`, which must succeed without a word on stderr; its standard output.
fn quiet(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && err.is_empty(), "{cmd:?}: {err}");
    String::from_utf8(out.stdout).unwrap()
}

/// A level plane 5 cm across: a 3 x 3 grid 2.5 cm apart, at z = 1.2.
fn small_plane() -> Vec<[f64; 3]> {
    (0..9)
        .map(|i| {
            [
                0.3 + 0.025 * (i % 3) as f64,
                -0.1 + 0.025 * (i / 3) as f64,
                1.2,
            ]
        })
        .collect()
}

fn write_hood(dir: &std::path::Path, pts: &[[f64; 3]]) -> String {
    let f = dir.join("hood.txt");
    let s: String = pts
        .iter()
        .map(|p| format!("{} {} {}\n", p[0], p[1], p[2]))
        .collect();
    std::fs::write(&f, s).unwrap();
    f.to_str().unwrap().to_string()
}

#[test]
fn a_small_plane_under_the_thesis_sigma_warns_and_names_sigma() {
    let d = scratch("plane");
    let f = write_hood(&d, &small_plane());
    let out = bin()
        .args(["neighbourhood", &f, "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let o = &v[0];
    // The unit says ok; the angle shows it is a tangent.
    assert_eq!(o["status"], "ok");
    let unit: Vec<f64> = (0..3).map(|i| o["normal"][i].as_f64().unwrap()).collect();
    let angle = angle_deg([unit[0], unit[1], unit[2]], [0.0, 0.0, 1.0]);
    assert!(angle > 80.0, "{angle}");
    assert!((o["angle_deg"].as_f64().unwrap() - angle).abs() < 1e-6);
    // An exactly level plane: lambda3 is zero, and the JSON spells the unbounded ratio as
    // the text does.
    assert_eq!(o["reference"]["eigen_ratio"], "inf");
    assert_eq!(o["reference"]["well_posed"], true);
    let rn: Vec<f64> = (0..3)
        .map(|i| o["reference"]["normal"][i].as_f64().unwrap())
        .collect();
    assert!(angle_deg([rn[0], rn[1], rn[2]], [0.0, 0.0, 1.0]) < 1e-6);
    assert_eq!(o["reference"]["well_posed"], true);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("normal-rtl: warning: neighbourhood 0:"),
        "{err}"
    );
    assert!(
        err.contains("sigma = 0.001") && err.contains("tangent"),
        "{err}"
    );
    assert!(o["warning"].as_str().unwrap().contains("sigma = 0.001"));

    // trace says the same.
    let out = bin()
        .args([
            "trace",
            "--input",
            &f,
            "--vcd",
            d.join("p.vcd").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("f64 reference: normal"), "{text}");
    assert!(String::from_utf8(out.stderr).unwrap().contains("warning"));

    // The trace-following shift fixes it: no warning, the normal is right.
    let v: serde_json::Value = serde_json::from_str(&quiet(bin().args([
        "neighbourhood",
        &f,
        "--json",
        "--sigma-mode",
        "trace",
        "--sigma",
        "-0.017",
    ])))
    .unwrap();
    assert!(v[0]["angle_deg"].as_f64().unwrap() < 0.1);
    assert!(v[0]["warning"].is_null());
}

#[test]
fn thesis_region_1_has_no_warning_and_its_reference() {
    let d = scratch("region1");
    let r = normal_rtl::thesis::regions()[0];
    let pts: Vec<[f64; 3]> = r.points.iter().map(|p| p.map(f64::from)).collect();
    let f = write_hood(&d, &pts);
    let text = quiet(bin().args(["neighbourhood", &f]));
    assert!(text.contains("ref NZ") && text.contains("angle"), "{text}");
    let v: serde_json::Value = serde_json::from_str(&quiet(bin().args([
        "trace",
        "--region",
        "1",
        "--vcd",
        d.join("r1.vcd").to_str().unwrap(),
        "--json",
    ])))
    .unwrap();
    let re = reference_normal(&pts, Some(0.3)).unwrap();
    let a = v["angle_deg"].as_f64().unwrap();
    assert!(a < 0.01, "{a}");
    assert_eq!(v["reference"]["k"], re.k);
    assert!(v["warning"].is_null());
}

#[test]
fn an_ill_posed_neighbourhood_is_not_warned_about() {
    // Nine points on a line: no normal is defined, so no angle is a fault.
    let d = scratch("line");
    let pts: Vec<[f64; 3]> = (0..9).map(|i| [0.05 * i as f64, 0.0, 1.0]).collect();
    let f = write_hood(&d, &pts);
    let v: serde_json::Value =
        serde_json::from_str(&quiet(bin().args(["neighbourhood", &f, "--json"]))).unwrap();
    if !v[0]["reference"].is_null() {
        assert_eq!(v[0]["reference"]["well_posed"], false);
    }
}
