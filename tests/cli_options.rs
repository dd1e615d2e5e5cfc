//! Every subcommand that runs the unit takes the same configuration options; negative
//! values parse; a configuration the library refuses is one line on stderr, exit 2.

use std::process::Command;

mod common;

use common::{bin, ok, ok_json, scratch};
use normal_rtl::unit::{Config, Hardware, SigmaMode, StopRule};

/// Region 3 and region 4 of the thesis as a neighbourhood file, in the scratch directory
/// `name`.
fn regions_file(name: &str) -> String {
    let f = scratch(name).join("regions.txt");
    let mut s = String::new();
    for r in &normal_rtl::thesis::regions()[3..5] {
        for p in &r.points {
            s += &format!("{} {} {}\n", p[0], p[1], p[2]);
        }
    }
    std::fs::write(&f, s).unwrap();
    f.to_str().unwrap().to_string()
}

/// Every option, each with a value other than its default where that still runs.
const ALL: &[&str] = &[
    "--latency",
    "add=6,mul=5",
    "--latency",
    "DIV4_1=20,sqrt=11",
    "--format",
    "binary32",
    "--rounding",
    "nearest-even",
    "--backend",
    "native",
    "--conditioning",
    "intel",
    "--stop-rule",
    "absolute",
    "--sigma-mode",
    "trace",
    "--sigma",
    "-0.017",
    "--d-thr",
    "0.25",
    "--delta",
    "0.004",
    "--n-max",
    "200",
    "--constant-1",
    "0.1111111",
    "--ev0",
    "1,-1,1",
    "--rom-coordinates",
    "absolute",
    "--start-vector",
    "fixed",
];

/// The configuration ALL describes, built through the library.
fn all_config() -> Config {
    let mut c = Config::default();
    c.latencies.add = 6;
    c.latencies.mul = 5;
    c.latencies.sqrt = 11;
    c.latencies.overrides.push(("DIV4_1".into(), 20));
    c.params.stop_rule = StopRule::Absolute;
    c.params.sigma_mode = SigmaMode::Trace;
    c.params.sigma = -0.017;
    c.params.d_thr = 0.25;
    c.params.delta = 0.004;
    c.params.n_max = 200;
    c.params.inv9 = 0.1111111;
    c.params.ev0 = [1.0, -1.0, 1.0];
    c
}

/// Runs `cmd`: exit status 2 and exactly one line on stderr, which is returned.
fn refused(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap();
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    err
}

#[test]
fn neighbourhood_runs_the_configuration_given() {
    let f = regions_file("neighbourhood");
    let v = ok_json(bin().args(["neighbourhood", &f, "--json"]).args(ALL));
    let hw = Hardware::new(&all_config()).unwrap();
    let l = hw.latency();
    let thesis = Hardware::new(&Config::default()).unwrap().latency();
    assert_ne!(l, thesis);
    for (o, r) in v
        .as_array()
        .unwrap()
        .iter()
        .zip(&normal_rtl::thesis::regions()[3..5])
    {
        let (k, n) = (o["k"].as_u64().unwrap(), o["iterations"].as_u64().unwrap());
        assert_eq!(
            o["cycles"]["total"].as_u64().unwrap(),
            l.cycles(k as u32, n as u32)
        );
        assert_eq!(o["normal_bits"], {
            let u = hw.untimed(&r.points);
            serde_json::json!(u.normal_bits.map(|b| format!("0x{b:08x}")))
        });
    }
}

#[test]
fn trace_vectors_cloud_thesis_and_vhdl_take_the_same_options() {
    let d = scratch("others");
    let vcd = d.join("r.vcd");
    let v = ok_json(
        bin()
            .args([
                "trace",
                "--region",
                "3",
                "--vcd",
                vcd.to_str().unwrap(),
                "--json",
            ])
            .args(ALL),
    );
    let hw = Hardware::new(&all_config()).unwrap();
    let o = hw.untimed(&normal_rtl::thesis::regions()[3].points);
    assert_eq!(v["cycles"]["total"].as_u64().unwrap(), o.cycles.total);
    let vec_dir = d.join("vectors");
    ok(bin()
        .args(["vectors", "--out", vec_dir.to_str().unwrap()])
        .args(ALL));
    let expected = std::fs::read_to_string(vec_dir.join("expected.json")).unwrap();
    assert!(expected.contains("0.25"), "d_THR reaches the vectors");
    let s = ok_json(
        bin()
            .args(["cloud", "thesis:surface", "--json-summary"])
            .args(ALL),
    );
    assert_eq!(s["processed"], 529);
    ok(bin().args(["thesis", "--json"]).args(ALL));
    let vhdl_dir = d.join("vhdl");
    ok(bin()
        .args(["vhdl", "--out", vhdl_dir.to_str().unwrap()])
        .args(ALL));
    assert!(std::fs::read_dir(&vhdl_dir).unwrap().count() > 0);
}

#[test]
fn non_positive_d_thr_is_refused_however_written() {
    let f = regions_file("dthr");
    for args in [
        vec!["--d-thr", "-1"],
        vec!["--d-thr=-1"],
        vec!["--d-thr", "0"],
        vec!["--d-thr", "NaN"],
    ] {
        let err = refused(bin().args(["neighbourhood", &f]).args(&args));
        assert!(err.contains("d_THR must be a positive"), "{args:?}: {err}");
    }
    // The square is all the hardware sees, so before this check -1 acted as 1.
    let err = refused(bin().args([
        "trace",
        "--region",
        "1",
        "--vcd",
        "/nonexistent/x.vcd",
        "--d-thr",
        "-0.3",
    ]));
    assert!(err.contains("-0.3"), "{err}");
}

#[test]
fn refused_configurations_are_one_line() {
    let f = regions_file("refused");
    for (args, says) in [
        // A threshold whose relative-coordinate scale 2^s is beyond binary32's exponents.
        (
            vec!["--rom-coordinates", "relative", "--d-thr", "1e-40"],
            "ROM scale",
        ),
        // An explicit scale beyond binary32's exponents, likewise.
        (
            vec!["--rom-coordinates", "relative", "--rom-scale", "200"],
            "ROM scale",
        ),
        (vec!["--latency", "DIV4_9=3"], "DIV4_9"),
        (vec!["--latency", "mul=0"], "1..=1000"),
        (vec!["--n-max", "0"], "N_MAX"),
        (vec!["--rounding", "toward-zero"], "nearest even"),
    ] {
        let err = refused(bin().args(["neighbourhood", &f]).args(&args));
        assert!(err.starts_with("normal-rtl: "), "{err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    // The nearest instance names help with a typo.
    let err = refused(bin().args(["neighbourhood", &f, "--latency", "DIV4-1=3"]));
    assert!(err.contains("DIV4_1"), "{err}");
}

#[test]
fn flag_values_parse_to_the_library_options() {
    let f = regions_file("flags");
    // Each value is accepted by the parser (the library may still refuse it, with its own
    // message, which is not the parser's "invalid value").
    for (flag, values) in [
        ("--rom-coordinates", &["absolute", "relative"][..]),
        ("--start-vector", &["fixed", "data"][..]),
        ("--conditioning", &["intel", "ieee"][..]),
        ("--sigma-mode", &["fixed", "trace"][..]),
    ] {
        for v in values {
            let out = bin().args(["neighbourhood", &f, flag, v]).output().unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(!err.contains("invalid value"), "{flag} {v}: {err}");
        }
        let out = bin()
            .args(["neighbourhood", &f, flag, "sideways"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("sideways"));
    }
    let out = bin()
        .args(["neighbourhood", &f, "--latency", "mul=nine"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("\"nine\""));
    // The default of each new option is the thesis.
    let a = ok(bin().args(["neighbourhood", &f, "--json"]));
    let b = ok(bin().args([
        "neighbourhood",
        &f,
        "--json",
        "--rom-coordinates",
        "absolute",
        "--start-vector",
        "fixed",
    ]));
    assert_eq!(a, b);
}

/// `--rom-scale S` sets the relative coordinates' power of two: the command's results are
/// the library's with `rom_scale_log2 = Some(S)` (thesis regions 3 and 4).
#[test]
fn rom_scale_sets_the_power_of_two() {
    let f = regions_file("rom_scale");
    let run = |s: &str| -> serde_json::Value {
        ok_json(
            bin()
                .args([
                    "neighbourhood",
                    &f,
                    "--json",
                    "--rom-coordinates",
                    "relative",
                ])
                .args(["--rom-scale", s]),
        )
    };
    for s in ["-2", "0", "4"] {
        let mut c = Config::default();
        c.params.rom_coordinates = normal_rtl::unit::RomCoordinates::Relative;
        c.params.rom_scale_log2 = Some(s.parse().unwrap());
        let hw = Hardware::new(&c).unwrap();
        let v = run(s);
        let regions = &normal_rtl::thesis::regions()[3..5];
        assert_eq!(v.as_array().unwrap().len(), regions.len());
        for (o, r) in v.as_array().unwrap().iter().zip(regions) {
            let u = hw.untimed(&r.points);
            assert_eq!(
                o["normal_bits"],
                serde_json::json!(u.normal_bits.map(|b| format!("0x{b:08x}"))),
                "--rom-scale {s}: {}",
                r.id
            );
        }
    }
}

const SUBCOMMANDS: [&str; 9] = [
    "thesis",
    "neighbourhood",
    "trace",
    "vectors",
    "cloud",
    "bench",
    "explore",
    "vhdl",
    "vcd-diff",
];

#[test]
fn help_texts_define_rom_order_and_count_the_thesis_alike() {
    let mut saw_rom_order = 0;
    for sub in std::iter::once(None).chain(SUBCOMMANDS.map(Some)) {
        let mut cmd = bin();
        cmd.args(sub).arg("--help");
        let help = ok(&mut cmd).replace('\n', " ");
        let help = help.split_whitespace().collect::<Vec<_>>().join(" ");
        // "ROM order" is defined wherever it is used.
        for (at, _) in help.match_indices("ROM order") {
            saw_rom_order += 1;
            let near = &help[at..(at + 60).min(help.len())];
            assert!(
                near.contains("3 x row + column, centre at 4"),
                "{sub:?}: {near}"
            );
        }
        // One count of the thesis's neighbourhoods: four regions, region 2 two ways.
        assert!(
            !help.contains("five test neighbourhoods"),
            "{sub:?}: {help}"
        );
        if help.contains("test regions") {
            assert!(help.contains("four test regions"), "{sub:?}: {help}");
            assert!(help.contains("region 2"), "{sub:?}: {help}");
        }
    }
    assert!(saw_rom_order >= 3, "{saw_rom_order}");
    for sub in ["thesis", "explore"] {
        let help = ok(bin().args([sub, "--help"])).replace('\n', " ");
        let help = help.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(help.contains("four test regions"), "{sub}: {help}");
    }
    let main = ok(bin().arg("--help"));
    assert!(main.contains("four test regions"), "{main}");
    // --objective is described with its default.
    let help = ok(bin().args(["explore", "--help"]));
    assert!(
        help.contains("fpga-time") && help.contains("max-cycles"),
        "{help}"
    );
}

#[test]
fn headers_echo_the_options_that_differ() {
    let f = regions_file("headers");
    let d = scratch("headers_vcd");
    let vcd = d.join("r.vcd");
    let vcd = vcd.to_str().unwrap();
    for (args, says) in [
        (vec!["thesis"], "configuration: the thesis's"),
        (
            vec!["thesis", "--latency", "div=20"],
            "configuration: --latency div=20 (the thesis's otherwise)",
        ),
        (
            vec![
                "neighbourhood",
                &f,
                "--n-max",
                "40",
                "--latency",
                "DIV4_1=20",
            ],
            "configuration: --n-max 40 --latency DIV4_1=20",
        ),
        (
            vec![
                "trace", "--region", "1", "--vcd", vcd, "--format", "bfloat16",
            ],
            "configuration: --format bfloat16",
        ),
    ] {
        let out = ok(bin().args(&args));
        assert!(
            out.lines().take(3).any(|l| l.starts_with(says)),
            "{args:?}: {out}"
        );
    }
}

#[test]
fn errors_spell_values_as_the_options_do() {
    let f = regions_file("spellings");
    let e = refused(bin().args(["neighbourhood", &f, "--latency", "div=0"]));
    assert!(e.contains("latency of div "), "{e}");
    let e = refused(bin().args(["neighbourhood", &f, "--rounding", "toward-zero"]));
    assert!(e.contains("not toward-zero"), "{e}");
    for bad in ["Div", "NearestEven", "TowardZero", "Binary32"] {
        assert!(!e.contains(bad), "{e}");
    }
    // The generated files spell the configuration as the options do.
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/vectors/README.md")).unwrap();
    assert!(readme.contains("- format = binary32\n"), "{readme}");
    assert!(readme.contains("- rounding = nearest-even\n"), "{readme}");
    assert!(!readme.contains("NearestEven") && !readme.contains("Binary32"));
}
