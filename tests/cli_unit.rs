//! The `thesis` and `neighbourhood` subcommands as a script sees them.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = bin().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn thesis_json_has_every_region_with_its_published_normal() {
    let v = json(&["thesis", "--json", "--stop-rule", "absolute"]);
    let arr = v.as_array().unwrap();
    // Region 2 twice: as printed (z = 0.5) and as the text says (z = 0), thesis 5.2.2.
    assert_eq!(arr.len(), 5);
    let ids: Vec<&str> = arr.iter().map(|o| o["region"].as_str().unwrap()).collect();
    for (id, first) in ids.iter().zip(["1", "2", "2", "3", "4"]) {
        assert!(id.starts_with(first), "{id}");
    }
    for o in arr {
        assert_eq!(o["normal"].as_array().unwrap().len(), 3);
        assert_eq!(o["published"].as_array().unwrap().len(), 3);
        let bits = o["normal_bits"].as_array().unwrap();
        for (b, n) in bits.iter().zip(o["normal"].as_array().unwrap()) {
            let b = b.as_str().unwrap();
            assert!(b.starts_with("0x") && b.len() == 10, "{b}");
            let f = f32::from_bits(u32::from_str_radix(&b[2..], 16).unwrap());
            assert_eq!(f, n.as_f64().unwrap() as f32);
        }
        assert_eq!(o["k"], 9);
        assert_eq!(o["iterations"], 5);
        assert_eq!(o["status"], "ok");
        assert_eq!(o["cycles"]["centroid"], 104, "thesis 5.3");
        assert_eq!(o["cycles"]["total"], 827 + 5 * 206);
    }
}

#[test]
fn neighbourhood_file_runs_in_both_models_alike() {
    let dir = std::env::temp_dir().join(format!("nrtl-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("two.txt");
    let mut s = String::from("# two neighbourhoods\n");
    for r in &normal_rtl::thesis::regions()[3..5] {
        for p in &r.points {
            s += &format!("{}\t{},{}\n", p[0], p[1], p[2]);
        }
    }
    std::fs::write(&f, s).unwrap();
    let fs = f.to_str().unwrap();
    let a = json(&["neighbourhood", fs, "--json", "--model", "cycle"]);
    let b = json(&["neighbourhood", fs, "--json", "--model", "untimed"]);
    assert_eq!(a, b);
    assert_eq!(a.as_array().unwrap().len(), 2);
    // Region 4 (thesis 5.2.4): NX = -0.1084.
    let nx = a[1]["normal"][0].as_f64().unwrap();
    assert!((nx + 0.1084).abs() < 1e-3, "{nx}");
}

#[test]
fn malformed_neighbourhood_file_exits_2_naming_file_and_line() {
    let dir = std::env::temp_dir().join(format!("nrtl-cli-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.txt");
    std::fs::write(&f, "0 0 0\n0 0 zero\n").unwrap();
    let out = bin()
        .args(["neighbourhood", f.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(&format!("{}:2:", f.display())), "{err}");
    assert!(out.stdout.is_empty());
}

/// `thesis --states dot` prints the two controllers' diagrams as the library draws them
/// for the configuration given, the options' states included when they are on; a form
/// it does not know is refused.
#[test]
fn thesis_states_as_dot_follows_the_options() {
    let run = |args: &[&str]| {
        let out = bin().args(args).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let thesis = run(&["thesis", "--states", "dot"]);
    let dots = normal_rtl::unit::state_diagrams_dot(
        &normal_rtl::unit::Hardware::new(&normal_rtl::unit::Config::default()).unwrap(),
    );
    assert_eq!(thesis, format!("{}{}", dots[0].1, dots[1].1));
    assert!(!thesis.contains("SV_CLR ["));
    let options = run(&["thesis", "--states", "dot", "--start-vector", "data"]);
    assert!(options.contains("SV_CLR ["));
    // The Markdown table is the default form.
    assert_eq!(
        run(&["thesis", "--states"]),
        run(&["thesis", "--states", "markdown"])
    );
    let out = bin().args(["thesis", "--states", "svg"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("dot"));
}
