//! The committed test vectors in vectors/: current with the model, and right on their own.

use std::collections::BTreeMap;
use std::path::PathBuf;

mod common;

use normal_rtl::thesis;
use normal_rtl::unit::{Config, Hardware, Status};
use normal_rtl::vectors::{
    REGION_NAMES, committed_sets, config_flags, describe_config, vector_set,
};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn committed() -> PathBuf {
    root().join("vectors")
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(committed().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// A file of the set in `dir` (relative to the repository, e.g. `vectors/options`).
fn read_in(dir: &str, rel: &str) -> String {
    let p = root().join(dir).join(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The committed option sets, by directory: ROM coordinates relative to the centre point
/// and the data start vector, in binary32 and in binary16.
const OPTION_SETS: [(&str, &[&str]); 2] = [
    (
        "vectors/options",
        &["--rom-coordinates", "relative", "--start-vector", "data"],
    ),
    (
        "vectors/binary16",
        &[
            "--format",
            "binary16",
            "--rom-coordinates",
            "relative",
            "--start-vector",
            "data",
        ],
    ),
];

/// The committed sets are the thesis's unit and the two option sets, one directory each
/// (`regen::every_generated_file_is_current` checks that each is current).
#[test]
fn the_committed_sets_are_the_thesis_and_the_options() {
    let sets = committed_sets();
    let dirs: Vec<&str> = sets.iter().map(|(d, _)| d.trim_end_matches('/')).collect();
    assert_eq!(dirs, ["vectors", "vectors/options", "vectors/binary16"]);
    for ((dir, config), (option_dir, flags)) in sets[1..].iter().zip(OPTION_SETS) {
        assert_eq!(dir.trim_end_matches('/'), option_dir);
        assert_eq!(config_flags(config).unwrap(), flags);
    }
    assert!(config_flags(&sets[0].1).unwrap().is_empty());
}

#[test]
fn the_option_sets_name_their_command_and_options() {
    // The READMEs give the command that regenerates each set with its options, the way
    // `trace` reproduces a vector, and say what the ROM words are.
    for (dir, flags) in OPTION_SETS {
        let flags = flags.join(" ");
        let readme = read_in(dir, "README.md");
        let regenerate = format!("    cargo run --release -- vectors --out {dir} {flags}\n");
        assert!(readme.contains(&regenerate), "{dir}: no {regenerate:?}");
        let trace =
            format!("`normal-rtl trace --input {dir}/neighbourhoods.txt --index <n> {flags}`");
        assert!(readme.contains(&trace), "{dir}: no {trace}");
        assert!(readme.contains("the words the unit's ROMs hold, written by REL_COORD"));
        // The configuration shows the options: ROM coordinates, the scale, the start vector.
        let json: serde_json::Value = serde_json::from_str(&read_in(dir, "expected.json")).unwrap();
        let c = &json["configuration"];
        assert!(
            c["ROM coordinates"]
                .as_str()
                .unwrap()
                .starts_with("relative")
        );
        assert!(c["ROM scale"].as_str().unwrap().starts_with("2^5 = 32 "));
        assert!(c["start vector"].as_str().unwrap().starts_with("data"));
    }
    // The thesis's set mentions none of them.
    let json: serde_json::Value = serde_json::from_str(&read("expected.json")).unwrap();
    for k in ["ROM coordinates", "ROM scale", "start vector", "sigma mode"] {
        assert!(json["configuration"].get(k).is_none(), "{k}");
    }
}

/// Runs the binary, failing on an error; its standard output.
fn run_cli(args: &[String]) -> String {
    common::ok(common::bin().args(args))
}

fn strings(a: &[&str]) -> Vec<String> {
    a.iter().map(|s| s.to_string()).collect()
}

#[test]
fn the_cli_reproduces_every_set_from_its_neighbourhoods() {
    // The points of neighbourhoods.txt, as the sensor gives them, with each set's options
    // on the command line: the cycle-accurate model gives expected.csv's results.
    for (dir, config) in committed_sets() {
        let dir = dir.trim_end_matches('/');
        let mut args = strings(&["neighbourhood", "--json", "--model", "cycle"]);
        args.push(format!("{dir}/neighbourhoods.txt"));
        args.extend(config_flags(&config).unwrap());
        let runs: Vec<serde_json::Value> =
            serde_json::from_str(&run_cli(&args_in_root(&args))).unwrap();
        let rows = csv_in(dir);
        let names: Vec<String> = read_in(dir, "index.txt").lines().map(Into::into).collect();
        assert_eq!(runs.len(), names.len(), "{dir}");
        for (run, name) in runs.iter().zip(&names) {
            let row = &rows[name];
            for (i, c) in ["NX", "NY", "NZ"].iter().enumerate() {
                assert_eq!(
                    bits(run["normal_bits"][i].as_str().unwrap()),
                    bits(&row[*c]),
                    "{dir} {name} {c}"
                );
            }
            assert_eq!(run["k"].to_string(), row["k"], "{dir} {name}");
            assert_eq!(
                run["iterations"].to_string(),
                row["iterations"],
                "{dir} {name}"
            );
            assert_eq!(run["status"], row["status"].as_str(), "{dir} {name}");
            assert_eq!(
                run["cycles"]["total"].to_string(),
                row["cycles"],
                "{dir} {name}"
            );
        }
    }
    // `trace`, as the README gives it, on the vector cosim.sh compares waveforms of.
    let names: Vec<String> = read_in("vectors/options", "index.txt")
        .lines()
        .map(Into::into)
        .collect();
    let i = names
        .iter()
        .position(|n| n == "shift_at_eigenvalue")
        .unwrap();
    let vcd = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("options_trace.vcd");
    let mut args = strings(&["trace", "--input", "vectors/options/neighbourhoods.txt"]);
    args.extend(strings(&["--index", &i.to_string(), "--json", "--vcd"]));
    args.push(vcd.to_str().unwrap().to_string());
    args.extend(strings(OPTION_SETS[0].1));
    let run: serde_json::Value = serde_json::from_str(&run_cli(&args_in_root(&args))).unwrap();
    let row = &csv_in("vectors/options")["shift_at_eigenvalue"];
    assert_eq!(
        bits(run["normal_bits"][1].as_str().unwrap()),
        bits(&row["NY"])
    );
    assert_eq!(run["cycles"]["total"].to_string(), row["cycles"]);
    assert!(std::fs::metadata(&vcd).unwrap().len() > 0);
}

/// `args` with each path under `vectors/` made absolute, so that the binary finds it from
/// any working directory.
fn args_in_root(args: &[String]) -> Vec<String> {
    args.iter()
        .map(|a| {
            if a.starts_with("vectors/") {
                root().join(a).to_string_lossy().into_owned()
            } else {
                a.clone()
            }
        })
        .collect()
}

#[test]
fn config_flags_parse_back_to_the_same_configuration() {
    // Every option the flags can name, away from its default; the `vectors` command parses
    // them and writes the configuration it built and the command that gives it.
    let mut c = Config::default();
    let p = &mut c.params;
    p.d_thr = 0.05;
    p.sigma = -0.017;
    p.delta = 0.015625;
    p.n_max = 40;
    p.inv9 = 0.11;
    p.ev0 = [-1.0, 0.5, 2.0];
    p.stop_rule = normal_rtl::unit::StopRule::Absolute;
    p.sigma_mode = normal_rtl::unit::SigmaMode::Trace;
    p.rom_coordinates = normal_rtl::unit::RomCoordinates::Relative;
    p.rom_scale_log2 = Some(-3);
    p.start_vector = normal_rtl::unit::StartVector::Data;
    c.arith.format = normal_rtl::unit::Format::Bfloat16;
    c.arith.conditioning = normal_rtl::unit::Conditioning::IEEE;
    c.latencies.add = 3;
    c.latencies.abs = 2;
    c.latencies.overrides = vec![("DIV4_1".into(), 20)];
    let mut configs = vec![c];
    configs.extend(committed_sets().into_iter().map(|(_, c)| c));
    for (n, c) in configs.iter().enumerate() {
        let flags = config_flags(c).unwrap();
        let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("flags_{n}"));
        let _ = std::fs::remove_dir_all(&tmp);
        let mut args = strings(&["vectors", "--out", tmp.to_str().unwrap()]);
        args.extend(flags.iter().cloned());
        run_cli(&args);
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(tmp.join("expected.json")).unwrap())
                .unwrap();
        let parsed: Vec<(String, String)> = json["configuration"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(k, v)| (k.clone(), v.as_str().unwrap().to_string()))
            .collect();
        let mut want = describe_config(c);
        want.sort();
        assert_eq!(parsed, want, "{flags:?}");
        let generated = json["generated"].as_str().unwrap();
        let command = normal_rtl::vectors::command(c).unwrap();
        assert!(generated.contains(&format!("`{command}`")), "{generated}");
        assert!(command.ends_with(&flags.join(" ")), "{command}");
    }
    // A conditioning between Intel's and IEEE's has no option.
    let mut odd = Config::default();
    odd.arith.conditioning.nan_bits = None;
    let e = config_flags(&odd).unwrap_err();
    assert!(e.contains("conditioning"), "{e}");
    assert_eq!(normal_rtl::vectors::command(&odd), None);
    assert_eq!(
        config_flags(&configs[0]).unwrap().join(" "),
        "--format bfloat16 --conditioning ieee --rom-coordinates relative --rom-scale -3 \
         --start-vector data --stop-rule absolute --sigma-mode trace --sigma -0.017 \
         --d-thr 0.05 --delta 0.015625 --n-max 40 --constant-1 0.11 --ev0 -1,0.5,2 \
         --latency add=3,abs=2,DIV4_1=20"
    );
}

/// The words of a .mif file of the set in `dir`, `width` bits each, checking its header.
fn mif_words_in(dir: &str, rel: &str, width: u32) -> Vec<u32> {
    let text = read_in(dir, rel);
    let body: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with("--") && !l.trim().is_empty())
        .collect();
    let head = format!("WIDTH={width};");
    assert_eq!(
        &body[..5],
        &[
            head.as_str(),
            "DEPTH=9;",
            "ADDRESS_RADIX=UNS;",
            "DATA_RADIX=HEX;",
            "CONTENT BEGIN"
        ],
        "{dir}/{rel}"
    );
    assert_eq!(*body.last().unwrap(), "END;", "{dir}/{rel}");
    body[5..body.len() - 1]
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let (addr, word) = l.trim().split_once(':').unwrap();
            assert_eq!(addr.trim().parse::<usize>().unwrap(), i, "{rel}: address");
            let word = word.trim().strip_suffix(';').unwrap();
            assert_eq!(word.len() as u32, width / 4, "{dir}/{rel}");
            u32::from_str_radix(word, 16).unwrap()
        })
        .collect()
}

/// The points of neighbourhoods.txt of the set in `dir`, parsed here.
fn neighbourhoods_in(dir: &str) -> Vec<[[f32; 3]; 9]> {
    let pts: Vec<[f32; 3]> = read_in(dir, "neighbourhoods.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let v: Vec<f32> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    pts.chunks(9).map(|c| c.try_into().unwrap()).collect()
}

#[test]
fn option_set_roms_hold_the_centre_relative_scaled_words() {
    // Relative ROM coordinates: each ROM word is the point minus the centre point (ROM
    // address 4), subtracted in binary32, times 2^5 (d_THR = 0.3 m: 0.3 * 32 = 9.6 lies in
    // [8, 16)), rounded to the set's format; the sensor's points are neighbourhoods.txt's.
    // The thesis's points are those of vectors/ too.
    let bits_of = |dir| -> Vec<[[u32; 3]; 9]> {
        neighbourhoods_in(dir)
            .iter()
            .map(|h| h.map(|p| p.map(f32::to_bits)))
            .collect()
    };
    assert!(bits_of("vectors") == bits_of("vectors/options"));
    for (dir, width) in [("vectors/options", 32), ("vectors/binary16", 16)] {
        let names: Vec<String> = read_in(dir, "index.txt").lines().map(Into::into).collect();
        let hoods = neighbourhoods_in(dir);
        assert_eq!(hoods.len(), names.len());
        let vhd = read_in(dir, "rom_vectors.vhd");
        for (name, pts) in names.iter().zip(&hoods) {
            if pts.iter().flatten().any(|c| !c.is_finite()) {
                continue;
            }
            for (axis, rom) in ["ROMx", "ROMy", "ROMz"].iter().enumerate() {
                let words = mif_words_in(dir, &format!("mif/{name}_{rom}.mif"), width);
                let hex: Vec<u32> = read_in(dir, &format!("hex/{name}_{rom}.hex"))
                    .lines()
                    .map(|l| {
                        assert_eq!(l.len() as u32, width / 4);
                        u32::from_str_radix(l, 16).unwrap()
                    })
                    .collect();
                assert_eq!(hex, words, "{dir} {name} {rom}");
                for (i, &w) in words.iter().enumerate() {
                    let rel = (pts[i][axis] - pts[4][axis]) * 32.0;
                    let want = if width == 32 {
                        rel.to_bits()
                    } else {
                        half::f16::from_f32(rel).to_bits() as u32
                    };
                    assert_eq!(w, want, "{dir} {name} {rom}[{i}]: {rel}");
                }
                // The centre point is the origin.
                assert_eq!(words[4], 0, "{dir} {name} {rom}");
                let digits = (width / 4) as usize;
                let decl = format!(
                    "constant {}_ROM_{name} : ROM_ARRAY := (\n    x\"{:0digits$X}\"",
                    &rom[3..].to_uppercase(),
                    words[0]
                );
                assert!(vhd.contains(&decl), "{dir}: no {decl}");
            }
        }
    }
}

#[test]
fn the_data_start_takes_the_column_of_the_dominant_eigenvector() {
    // The inverse of the shifted covariance is dominated by v v^T / (lambda - sigma) for
    // the eigenvector v whose eigenvalue is nearest sigma, so its largest diagonal entry
    // lies on the axis of v's largest component, which is where the converged normal
    // points most (a tie keeps the first column: the coincident points). Every start
    // column occurs.
    for dir in ["vectors/options", "vectors/binary16"] {
        let rows = csv_in(dir);
        let mut seen = std::collections::BTreeSet::new();
        for (name, row) in &rows {
            let column: usize = row["start_column"].parse().unwrap();
            if row["status"] != "ok" {
                continue;
            }
            let n: Vec<f64> = ["NX_value", "NY_value", "NZ_value"]
                .iter()
                .map(|c| row[*c].parse::<f64>().unwrap().abs())
                .collect();
            let largest = (0..3).fold(0, |b, i| if n[i] > n[b] { i } else { b });
            assert_eq!(column, largest + 1, "{dir} {name}: normal {n:?}");
            seen.insert(column);
        }
        assert_eq!(seen.len(), 3, "{dir}: start columns {seen:?}");
        // No start without the iteration.
        for row in rows.values().filter(|r| r["iterations"] == "0") {
            assert_eq!(row["start_column"], "0", "{dir} {}", row["name"]);
        }
    }
}

/// The words of an Intel .mif file, checking its header; parsed here, independently of the
/// generator.
fn mif_words(rel: &str) -> Vec<u32> {
    mif_words_in("vectors", rel, 32)
}

fn hex_words(rel: &str) -> Vec<u32> {
    read(rel)
        .lines()
        .map(|l| {
            assert_eq!(l.len(), 8, "{rel}: {l:?}");
            u32::from_str_radix(l, 16).unwrap()
        })
        .collect()
}

fn names() -> Vec<String> {
    read("index.txt").lines().map(str::to_string).collect()
}

#[test]
fn mif_words_are_the_thesis_coordinates() {
    // Thesis 5.2: the printed neighbourhoods, written into ROMx, ROMy and ROMz in ROM order
    // as binary32 (4.3.1.5: 9 words of 32 bits).
    let regions = thesis::regions();
    for (r, name) in regions.iter().zip(REGION_NAMES) {
        // Each vector is named after its region's number in 5.2, and region 2's after its z.
        let number = r.id.split(' ').next().unwrap();
        assert!(
            name.starts_with(&format!("region_{number}")),
            "{name}: {}",
            r.id
        );
        assert_eq!(
            name.ends_with("_printed"),
            r.id.contains("as printed"),
            "{name}"
        );
        assert_eq!(
            name.ends_with("_text"),
            r.id.contains("as the text"),
            "{name}"
        );
        for (axis, rom) in ["ROMx", "ROMy", "ROMz"].iter().enumerate() {
            let w = mif_words(&format!("mif/{name}_{rom}.mif"));
            assert_eq!(w.len(), 9);
            for (i, &word) in w.iter().enumerate() {
                assert_eq!(
                    word,
                    r.points[i][axis].to_bits(),
                    "{name} {rom}[{i}] = {}",
                    f32::from_bits(word)
                );
            }
        }
    }
    // Region 2 as the text says lies on the plain z = 0 (5.2.2), as printed at 0.5.
    assert!(
        mif_words("mif/region_2_text_ROMz.mif")
            .iter()
            .all(|&w| w == 0)
    );
    assert!(
        mif_words("mif/region_2_printed_ROMz.mif")
            .iter()
            .all(|&w| w == 0.5f32.to_bits())
    );
}

#[test]
fn hex_files_and_package_hold_the_mif_words() {
    let vhd = read("rom_vectors.vhd");
    let names = names();
    assert_eq!(names.len(), vector_set().len());
    // The ROM types are the unit's own, from the package the VHDL emitter writes.
    assert!(vhd.contains("use work.normal_rtl_types.all;"));
    assert!(!vhd.contains("type ROM_ARRAY is"));
    let types = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/hdl/gen/normal_rtl_types.vhd"
    ))
    .unwrap();
    assert!(types.contains("type ROM_ARRAY is array (0 to 8) of ROM_WORD;"));
    assert!(types.contains("subtype ROM_WORD is std_logic_vector(31 downto 0);"));
    assert!(vhd.contains(&format!(
        "constant VECTOR_COUNT : natural := {};",
        names.len()
    )));
    for name in &names {
        for (rom, prefix) in [("ROMx", "X_ROM"), ("ROMy", "Y_ROM"), ("ROMz", "Z_ROM")] {
            let m = mif_words(&format!("mif/{name}_{rom}.mif"));
            assert_eq!(
                hex_words(&format!("hex/{name}_{rom}.hex")),
                m,
                "{name} {rom}"
            );
            // The package constant: nine x"..." words after its declaration.
            let decl = format!("constant {prefix}_{name} : ROM_ARRAY := (");
            let at = vhd.find(&decl).unwrap_or_else(|| panic!("no {decl}")) + decl.len();
            let end = at + vhd[at..].find(");").unwrap();
            let words: Vec<u32> = vhd[at..end]
                .split(',')
                .map(|w| {
                    let w = w
                        .trim()
                        .strip_prefix("x\"")
                        .unwrap()
                        .strip_suffix('"')
                        .unwrap();
                    u32::from_str_radix(w, 16).unwrap()
                })
                .collect();
            assert_eq!(words, m, "{prefix}_{name}");
        }
    }
}

/// The rows of expected.csv by name, as column -> value.
fn csv() -> BTreeMap<String, BTreeMap<String, String>> {
    csv_in("vectors")
}

/// The rows of expected.csv of the set in `dir`.
fn csv_in(dir: &str) -> BTreeMap<String, BTreeMap<String, String>> {
    let text = read_in(dir, "expected.csv");
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), head.len(), "{l}");
            let row: BTreeMap<String, String> = head
                .iter()
                .zip(&f)
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect();
            (row["name"].clone(), row)
        })
        .collect()
}

fn bits(s: &str) -> u32 {
    u32::from_str_radix(s.strip_prefix("0x").unwrap(), 16).unwrap()
}

#[test]
fn expected_results_agree_across_files() {
    let csv = csv();
    let names = names();
    assert_eq!(
        csv.keys()
            .cloned()
            .collect::<std::collections::BTreeSet<_>>(),
        names.iter().cloned().collect()
    );
    let json: serde_json::Value = serde_json::from_str(&read("expected.json")).unwrap();
    assert_eq!(json["configuration"]["stop rule"], "relative");
    let vectors = json["vectors"].as_array().unwrap();
    assert_eq!(vectors.len(), names.len());
    let vhd = read("rom_vectors.vhd");
    for (v, name) in vectors.iter().zip(&names) {
        assert_eq!(v["name"], name.as_str());
        let row = &csv[name];
        for (i, c) in ["NX", "NY", "NZ"].iter().enumerate() {
            assert_eq!(bits(v["normal_bits"][i].as_str().unwrap()), bits(&row[*c]));
            assert!(vhd.contains(&format!(
                "constant {c}_{name} : ROM_WORD := x\"{:08X}\";",
                bits(&row[*c])
            )));
        }
        assert_eq!(v["k"].to_string(), row["k"]);
        assert_eq!(v["iterations"].to_string(), row["iterations"]);
        assert_eq!(v["status"], row["status"].as_str());
        assert_eq!(v["cycles"]["total"].to_string(), row["cycles"]);
        // The phases add up to the total.
        let phases: u64 = row
            .iter()
            .filter(|(k, _)| k.starts_with("cycles_"))
            .map(|(_, v)| v.parse::<u64>().unwrap())
            .sum();
        assert_eq!(phases.to_string(), row["cycles"], "{name}");
        assert!(vhd.contains(&format!(
            "constant CYCLES_{name} : natural := {};",
            row["cycles"]
        )));
    }
}

#[test]
fn the_nmax_vectors_run_256_iterations() {
    // Thesis 3.4: N_MAX = 256 (N_CNT is a Counter8). Both vectors are built so that the
    // inverse power iteration cannot meet its stop rule (see their descriptions).
    let csv = csv();
    let hw = Hardware::new(&Config::default()).unwrap();
    let set = vector_set();
    for (name, status) in [
        ("nmax_slow", Status::NotConverged),
        ("nmax_midway", Status::NonFinite),
    ] {
        assert_eq!(csv[name]["iterations"], "256", "{name}");
        assert_eq!(csv[name]["status"], status.name(), "{name}");
        let v = set.iter().find(|v| v.name == name).unwrap();
        let o = hw.untimed(&v.points);
        assert_eq!((o.iterations, o.status), (256, status), "{name}");
        assert_eq!(o.cycles.total, hw.latency().cycles(9, 256));
    }
    // The slow one ends leaning towards the true normal, the z axis, but not there.
    let n = |c: &str| f32::from_bits(bits(&csv["nmax_slow"][c]));
    assert!(
        n("NZ").abs() > 0.99 && n("NY").abs() > 0.01,
        "{} {}",
        n("NY"),
        n("NZ")
    );
}

#[test]
fn k_is_the_count_of_points_within_d_thr() {
    // Thesis 3.3: a point is kept when its squared distance to the centroid is below
    // d_THR^2 (3.4: d_THR = 0.3 m), and a normal needs more than 6 of them. Counted here
    // in f64; every vector keeps its points well away from the threshold.
    let csv = csv();
    let d2 = 0.3f64 * 0.3;
    for v in vector_set() {
        let row = &csv[&v.name];
        let finite = v.points.iter().flatten().all(|c| c.is_finite());
        if !finite {
            assert_eq!(row["status"], "non_finite", "{}", v.name);
            continue;
        }
        let c: [f64; 3] =
            std::array::from_fn(|a| v.points.iter().map(|p| p[a] as f64).sum::<f64>() / 9.0);
        let mut k = 0;
        for p in &v.points {
            let d: f64 = (0..3).map(|a| (p[a] as f64 - c[a]).powi(2)).sum();
            assert!(
                (d - d2).abs() > 1e-4,
                "{}: a point at {d} m^2, too close to d_THR^2",
                v.name
            );
            k += (d < d2) as u32;
        }
        assert_eq!(row["k"], k.to_string(), "{}", v.name);
        if k <= 6 {
            assert_eq!(row["status"], "too_few_points", "{}", v.name);
            assert_eq!(row["iterations"], "0");
            for c in ["NX", "NY", "NZ"] {
                assert_eq!(bits(&row[c]), 0, "{} {c}", v.name);
            }
        } else {
            assert_ne!(row["status"], "too_few_points", "{}", v.name);
        }
    }
    // The set covers both sides of the k > 6 test and several k.
    let ks: std::collections::BTreeSet<&str> = csv.values().map(|r| r["k"].as_str()).collect();
    for k in ["4", "5", "6", "7", "8", "9"] {
        assert!(ks.contains(k), "no vector with k = {k}");
    }
}

#[test]
fn thesis_regions_give_the_published_orientation() {
    // Thesis 5.2: the flat regions give (0, 0, ~1), the ramps |NX| ~ 0.108 and NZ ~ 0.994;
    // region 2 gives one result whether z is 0 or 0.5 (5.2.2).
    let csv = csv();
    let n = |name: &str, c: &str| f32::from_bits(bits(&csv[name][c])) as f64;
    for (name, r) in REGION_NAMES.iter().zip(thesis::regions()) {
        assert_eq!(csv[*name]["status"], "ok");
        assert_eq!(csv[*name]["k"], "9");
        for (i, c) in ["NX", "NY", "NZ"].iter().enumerate() {
            assert!(
                (n(name, c).abs() - r.published[i].abs()).abs() < 0.01,
                "{name} {c}"
            );
        }
    }
    for c in ["NX", "NY", "NZ"] {
        assert_eq!(csv["region_2_printed"][c], csv["region_2_text"][c]);
    }
}

#[test]
fn the_cycle_accurate_unit_gives_the_expected_results() {
    // The files come from the untimed model; an HDL bench clocks the unit. Run the
    // cycle-accurate model on every vector and compare with expected.csv.
    let csv = csv();
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut unit = hw.unit();
    for v in vector_set() {
        let row = &csv[&v.name];
        unit.load_points(&v.points);
        let o = unit.run(1_000_000).unwrap();
        for (i, c) in ["NX", "NY", "NZ"].iter().enumerate() {
            assert_eq!(o.normal_bits[i], bits(&row[*c]), "{} {c}", v.name);
        }
        assert_eq!(o.cycles.total.to_string(), row["cycles"], "{}", v.name);
        assert_eq!(o.status.name(), row["status"], "{}", v.name);
    }
}

#[test]
fn the_shift_at_an_eigenvalue_finds_that_eigenvector() {
    // Thesis 3.2.3: the inverse power method converges to the eigenvector whose eigenvalue
    // is nearest the shift sigma. With an eigenvalue equal to sigma along y, that is y,
    // not the plane's normal z.
    let csv = csv();
    let n = |c: &str| f32::from_bits(bits(&csv["shift_at_eigenvalue"][c]));
    assert_eq!(csv["shift_at_eigenvalue"]["status"], "ok");
    assert!((n("NY").abs() - 1.0).abs() < 1e-3, "{}", n("NY"));
    assert!(n("NX").abs() < 1e-3 && n("NZ").abs() < 1e-3);
}

#[test]
fn names_are_vhdl_identifiers() {
    let names = names();
    let lower: std::collections::BTreeSet<String> =
        names.iter().map(|n| n.to_lowercase()).collect();
    assert_eq!(lower.len(), names.len(), "VHDL ignores case");
    for n in &names {
        assert!(n.len() <= 32, "{n}: longer than VECTOR_NAME");
        assert!(n.starts_with(|c: char| c.is_ascii_lowercase()), "{n}");
        assert!(!n.ends_with('_') && !n.contains("__"), "{n}");
        assert!(
            n.chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'),
            "{n}"
        );
    }
}

/// The bench recipe of vectors/README.md: the bench shown is hdl/tb_recipe.vhd whole, it
/// instantiates the generated top with the generics and ports hdl/gen declares, the
/// package has the EXPECTED_STATUS table it reads, and CI runs the README's commands
/// (hdl/run_recipe.sh, which fails on a difference or a GHDL warning).
#[test]
fn the_readme_bench_recipe_is_the_bench_ci_runs() {
    let readme = read("README.md");
    let bench = std::fs::read_to_string(root().join("hdl/tb_recipe.vhd")).unwrap();
    assert!(
        readme.contains(&format!("```vhdl\n{bench}```")),
        "vectors/README.md does not show hdl/tb_recipe.vhd whole"
    );
    assert!(
        !readme.contains("in X_ROM;"),
        "the old X_ROM wording is back"
    );
    for cmd in [
        "    ghdl -a --std=08 $(bash hdl/sources.sh) vectors/rom_vectors.vhd hdl/tb_recipe.vhd\n",
        "    ghdl -e --std=08 tb_recipe\n",
    ] {
        assert!(readme.contains(cmd), "{cmd}");
    }
    let top = std::fs::read_to_string(root().join("hdl/gen/normal_estimation.vhd")).unwrap();
    for name in [
        "ROMx", "ROMy", "ROMz", "CLOCK", "RESET", "DONE", "NX", "NY", "NZ", "K", "N_ITER",
    ] {
        assert!(top.contains(&format!("{name} ")), "the top has no {name}");
        let mapped = bench.lines().any(|l| {
            let t = l.trim_start().trim_start_matches("generic map (");
            t.starts_with(&format!("{name} ")) && t.contains("=>")
        }) || bench.contains(&format!("{name} => "));
        assert!(mapped, "the bench does not map {name}");
    }
    // The package's status table lists every vector's status in order, padded.
    let pkg = read("rom_vectors.vhd");
    let at = pkg
        .find("constant EXPECTED_STATUS : STATUS_TABLE(0 to ")
        .expect("EXPECTED_STATUS");
    let table: Vec<String> = pkg[at..]
        .lines()
        .skip(1)
        .take_while(|l| !l.trim_start().starts_with(')'))
        .map(|l| l.split('"').nth(1).unwrap().trim_end().to_string())
        .collect();
    let csv = csv();
    let by_name = names();
    assert_eq!(table.len(), by_name.len());
    for (name, status) in by_name.iter().zip(&table) {
        assert_eq!(&csv[name]["status"], status, "{name}");
    }
    let ci = std::fs::read_to_string(root().join(".ci/run")).unwrap();
    assert!(
        ci.contains("\nbash hdl/run_recipe.sh\n"),
        ".ci/run does not run the recipe"
    );
}
