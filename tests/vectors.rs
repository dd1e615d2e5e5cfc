//! The committed test vectors in vectors/: current with the model, and right on their own.

use std::collections::BTreeMap;
use std::path::PathBuf;

mod common;

use normal_rtl::thesis;
use normal_rtl::unit::{Config, Hardware, Status};
use normal_rtl::vectors::vector_set;

fn committed() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/vectors"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(committed().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

#[test]
fn committed_vectors_are_current() {
    let problems = common::stale("vectors", &committed(), "vectors");
    assert!(
        problems.is_empty(),
        "the committed test vectors are not what the model gives now:\n  {}\n\
         Regenerate them with `{}` (and delete the files no longer generated).",
        problems.join("\n  "),
        normal_rtl::vectors::COMMAND
    );
}

/// The words of an Intel .mif file, checking its header; parsed here, independently of the
/// generator.
fn mif_words(rel: &str) -> Vec<u32> {
    let text = read(rel);
    let body: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with("--") && !l.trim().is_empty())
        .collect();
    assert_eq!(
        &body[..5],
        &[
            "WIDTH=32;",
            "DEPTH=9;",
            "ADDRESS_RADIX=UNS;",
            "DATA_RADIX=HEX;",
            "CONTENT BEGIN"
        ],
        "{rel}"
    );
    assert_eq!(*body.last().unwrap(), "END;", "{rel}");
    body[5..body.len() - 1]
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let (addr, word) = l.trim().split_once(':').unwrap();
            assert_eq!(addr.trim().parse::<usize>().unwrap(), i, "{rel}: address");
            let word = word.trim().strip_suffix(';').unwrap();
            assert_eq!(word.len(), 8, "{rel}");
            u32::from_str_radix(word, 16).unwrap()
        })
        .collect()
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
    let names = [
        "region_1",
        "region_2_printed",
        "region_2_text",
        "region_3",
        "region_4",
    ];
    for (r, name) in regions.iter().zip(names) {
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
    let text = read("expected.csv");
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
    for (name, r) in [
        "region_1",
        "region_2_printed",
        "region_2_text",
        "region_3",
        "region_4",
    ]
    .iter()
    .zip(thesis::regions())
    {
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
