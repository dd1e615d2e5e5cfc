//! `normal-rtl stream`: its CSV against `cloud`'s as text, both models, the report's keys,
//! the waveform, and the inputs it refuses.

mod common;
use common::{bin, ok, ok_json, scratch};

const FRAME: [&str; 6] = [
    "--sigma-mode",
    "trace",
    "--sigma",
    "-0.017",
    "--d-thr",
    "0.05",
];

/// The first eight columns (point, normal, curvature, status) of each row.
fn columns(text: &str, n: usize) -> Vec<String> {
    text.lines()
        .map(|l| l.split(',').take(n).collect::<Vec<_>>().join(","))
        .collect()
}

/// On the thesis surface and on a crop of the real frame, the stream's CSV repeats
/// `cloud --no-reference`'s columns as text, row for row, for both models; its own
/// columns give one result per pixel on increasing edges.
#[test]
fn the_stream_writes_clouds_normals_as_text() {
    let d = scratch("text");
    for (name, input) in [
        ("surface", vec!["thesis:surface"]),
        (
            "crop",
            vec!["data/capture0001.pcd", "--crop", "200,300,30,40"],
        ),
    ] {
        let extra: Vec<&str> = if name == "crop" {
            FRAME.to_vec()
        } else {
            vec![]
        };
        let c = d.join(format!("{name}_cloud.csv"));
        ok(bin()
            .arg("cloud")
            .args(&input)
            .arg("--out")
            .arg(&c)
            .arg("--no-reference")
            .args(&extra));
        let cloud = std::fs::read_to_string(&c).unwrap();
        let mut texts = Vec::new();
        for model in ["fast", "clocked"] {
            let s = d.join(format!("{name}_{model}.csv"));
            ok(bin()
                .arg("stream")
                .args(&input)
                .args(["--model", model, "--out"])
                .arg(&s)
                .args(&extra));
            texts.push(std::fs::read_to_string(&s).unwrap());
        }
        assert_eq!(texts[0], texts[1], "{name}: the fast and clocked models");
        let stream = &texts[0];
        assert_eq!(columns(stream, 8), columns(&cloud, 8), "{name}");
        let header = stream.lines().next().unwrap();
        assert!(header.ends_with(",k,n_iter,cycle"), "{header}");
        let cycles: Vec<u64> = stream
            .lines()
            .skip(1)
            .map(|l| l.rsplit(',').next().unwrap().parse().unwrap())
            .collect();
        assert!(
            cycles.windows(2).all(|w| w[0] < w[1]),
            "{name}: edges increase"
        );
    }
}

/// `--json` has the keys the report promises, per kind where it says so, and its figures
/// hold together.
#[test]
fn the_json_report_has_its_keys() {
    let j = ok_json(bin().args(["stream", "thesis:surface", "--json"]));
    for k in [
        "frame_cycles",
        "pixels",
        "cycles_per_pixel",
        "fps",
        "latency_cycles",
        "fp_cores",
        "thesis_fp_cores",
        "utilisation",
        "buffer_bits",
    ] {
        assert!(j.get(k).is_some(), "{k}");
    }
    for kind in ["add", "sub", "mul", "div", "sqrt", "abs", "lt", "le"] {
        assert!(j["fp_cores"][kind].as_u64().is_some(), "{kind}");
        // Thesis 4.3.3: NE1 and two NORM_COMPUTATION instances.
        assert!(j["thesis_fp_cores"][kind].as_u64().unwrap() >= 1, "{kind}");
        let u = j["utilisation"][kind].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&u), "{kind}: {u}");
    }
    assert_eq!(j["pixels"], 625);
    let fc = j["frame_cycles"].as_f64().unwrap();
    assert!((j["cycles_per_pixel"].as_f64().unwrap() - fc / 625.0).abs() < 1e-9);
    assert!((j["fps"].as_f64().unwrap() - 200e6 / fc).abs() < 1e-6);
}

/// A waveform of the clocked model names the ports and cores, and covers the edges asked.
#[test]
fn the_vcd_shows_the_ports_and_cores() {
    let d = scratch("vcd");
    let v = d.join("s.vcd");
    ok(bin()
        .args(["stream", "thesis:surface", "--vcd"])
        .arg(&v)
        .args(["--vcd-cycles", "300"]));
    let text = std::fs::read_to_string(&v).unwrap();
    for n in [
        "S_TVALID",
        "S_TREADY",
        "M_TDATA",
        "EN_ADD1",
        "ADD1_q",
        "SLOTS_BUSY",
    ] {
        assert!(text.contains(&format!(" {n} $end")), "{n}");
    }
    assert!(text.contains("\n#15000\n"), "edge 300 at 1500 ns");
    assert!(!text.contains("\n#15050\n"), "nothing past the limit");
}

/// An unorganized cloud, a line width the unit was not given, too few cores and a bad
/// probability are refused with exit status 2, and nothing is written.
#[test]
fn bad_inputs_are_refused_and_nothing_is_written() {
    let d = scratch("bad");
    let out = d.join("x.csv");
    let cases: [(&[&str], &str); 9] = [
        (&["data/bun0.pcd"], "organized"),
        (&["thesis:surface", "--line-width", "24"], "--line-width 24"),
        (&["thesis:surface", "--cores", "mul=2"], "mul core(s)"),
        (&["thesis:surface", "--gaps", "1.5"], "probability"),
        (&["thesis:surface", "--crop", "20,20,10,10"], "--crop"),
        (
            &["thesis:surface", "--crop", "18446744073709551615,0,2,1"],
            "--crop",
        ),
        (
            &["thesis:surface", "--rob", "100000000000"],
            "--rob 100000000000: at most",
        ),
        (
            &[
                "thesis:surface",
                "--front-ii",
                "2147483648",
                "--trip-ii",
                "2147483648",
            ],
            "--front-ii 2147483648: at most",
        ),
        (
            &["thesis:surface", "--cores", "add=4000000000"],
            "cores of a kind",
        ),
    ];
    for (args, says) in cases {
        let o = bin()
            .arg("stream")
            .args(args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote its output");
    }
}
