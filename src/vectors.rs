//! HDL test vectors: ROM images of neighbourhoods and the results the unit gives for them.
//!
//! The thesis loads each test neighbourhood into the constants ROMx, ROMy and ROMz of the
//! X_ROM, Y_ROM and Z_ROM components (4.3.1.5: 9 words of 32 bits, ROM order
//! `3 * row + column`, centre at 4) and simulates the unit in ModelSim (5.2). This module
//! makes, for a fixed set of neighbourhoods ([`vector_set`]), the files an HDL test bench
//! needs to do the same and to check the unit's outputs bit for bit:
//!
//! - `mif/<name>_ROMx.mif` (and `_ROMy`, `_ROMz`): Intel Memory Initialization Files;
//! - `hex/<name>_ROMx.hex`: one word per line in hexadecimal, for Verilog's `$readmemh`
//!   and VHDL's `hread`;
//! - `rom_vectors.vhd`: a VHDL package with the ROM contents as constants
//!   (`X_ROM_<name>`, ...) and the expected NX, NY, NZ, k, iterations and cycles;
//! - `expected.csv`, `expected.json`: the expected results;
//! - `index.txt`: the names in order; `README.md`: what all this is.
//!
//! Everything is computed by the untimed model, which gives the same bits and cycle
//! counts as the cycle-accurate unit. [`generate`] returns the files in memory; the
//! `normal-rtl vectors` command writes them.

use std::fmt::Write as _;
use std::io;
use std::path::Path;

use serde_json::{Map, Value, json};

use crate::arith::{Conditioning, Format};
use crate::thesis;
use crate::unit::engine::Phase;
use crate::unit::{
    Config, Hardware, Latencies, Output, RomCoordinates, SigmaMode, StartVector, Status, StopRule,
};

/// The bench of the recipe in the default set's README, shown there whole
/// (`hdl/tb_recipe.vhd`; `.ci/run` runs it in GHDL).
const RECIPE_BENCH: &str = include_str!("../hdl/tb_recipe.vhd");

/// One test neighbourhood.
#[derive(Clone, Debug, PartialEq)]
pub struct TestVector {
    /// A name usable in file names and as part of a VHDL identifier (lower case, digits,
    /// single underscores).
    pub name: String,
    /// How it is built and what it tests.
    pub description: String,
    /// The nine points in ROM order.
    pub points: [[f32; 3]; 9],
}

/// The grid spacing of the thesis's surface, 5/24 m (thesis 3.4).
const H: f64 = thesis::SPACING;

/// A 3 x 3 grid in ROM order: row `r` at `x0 + r * hx`, column `c` at `y0 + c * hy`, height
/// `z(r, c)`; computed in f64 and rounded once to f32, like the surface of 3.4.
fn grid(x0: f64, y0: f64, hx: f64, hy: f64, z: impl Fn(f64, f64) -> f64) -> [[f32; 3]; 9] {
    std::array::from_fn(|i| {
        let (r, c) = ((i / 3) as f64, (i % 3) as f64);
        [
            (x0 + r * hx) as f32,
            (y0 + c * hy) as f32,
            z(r * hx, c * hy) as f32,
        ]
    })
}

/// A tilted plane `z = z0 + a * dx + b * dy` on the thesis's grid, origin `(x0, y0)`.
fn plane(x0: f64, y0: f64, z0: f64, a: f64, b: f64) -> [[f32; 3]; 9] {
    grid(x0, y0, H, H, |dx, dy| z0 + a * dx + b * dy)
}

/// The names of the vectors of the five neighbourhoods of thesis 5.2, in the order of
/// [`thesis::regions`]: region 2 twice, with z as printed and as the text says.
pub const REGION_NAMES: [&str; 5] = [
    "region_1",
    "region_2_printed",
    "region_2_text",
    "region_3",
    "region_4",
];

/// The fixed set of test vectors: the five neighbourhoods of thesis 5.2 (region 2 with z as
/// printed and as the text says), then generated ones, each from a closed formula.
pub fn vector_set() -> Vec<TestVector> {
    let mut v = Vec::new();
    let mut add = |name: &str, description: String, points: [[f32; 3]; 9]| {
        v.push(TestVector {
            name: name.to_string(),
            description,
            points,
        })
    };
    for (name, r) in REGION_NAMES.iter().zip(thesis::regions()) {
        add(
            name,
            format!("thesis {}, region {}", r.section, r.id),
            r.points,
        );
    }
    // Tilted planes on the thesis grid (spacing 5/24 m). Up to a slope of 0.2 all nine
    // points pass the distance test (the corners lie at sqrt(2 h^2 (1 + slope^2)) < 0.3 m).
    add(
        "plane_x010",
        "plane z = 0.1 dx on the thesis grid (spacing 5/24 m), origin (1, 1, 0)".into(),
        plane(1.0, 1.0, 0.0, 0.1, 0.0),
    );
    add(
        "plane_y020",
        "plane z = 0.5 + 0.2 dy on the thesis grid, origin (2, -1)".into(),
        plane(2.0, -1.0, 0.5, 0.0, 0.2),
    );
    add(
        "plane_xy",
        "plane z = 1 - 0.15 dx + 0.1 dy on the thesis grid, origin (-3, 4)".into(),
        plane(-3.0, 4.0, 1.0, -0.15, 0.1),
    );
    add(
        "plane_far",
        "plane z = 10 + 0.05 dx + 0.05 dy on the thesis grid, far from the origin: \
         (100, 200); binary32 keeps about 1e-5 m of the coordinates"
            .into(),
        plane(100.0, 200.0, 10.0, 0.05, 0.05),
    );
    add(
        "plane_steep",
        "plane z = dx (45 degrees) on the thesis grid: the four corners lie at \
         sqrt(3) * 5/24 = 0.36 m > d_THR from the centroid, 5 points remain, too few"
            .into(),
        plane(0.0, 0.0, 0.0, 1.0, 0.0),
    );
    // Outliers on a 0.1 m grid, far inside the threshold, so that only the outliers drop.
    let s = 0.1;
    add(
        "outlier_one",
        "plane z = 0 on a 0.1 m grid, point 1 raised by 0.5 m: it fails the distance test, \
         k = 8"
            .into(),
        grid(
            0.0,
            0.0,
            s,
            s,
            |dx, dy| {
                if (dx, dy) == (0.0, s) { 0.5 } else { 0.0 }
            },
        ),
    );
    add(
        "outlier_two",
        "plane z = 0 on a 0.1 m grid, point 0 raised and point 8 lowered by 0.5 m: k = 7, \
         the fewest points that give a normal"
            .into(),
        grid(0.0, 0.0, s, s, |dx, dy| {
            if dx == 0.0 && dy == 0.0 {
                0.5
            } else if dx == 2.0 * s && dy == 2.0 * s {
                -0.5
            } else {
                0.0
            }
        }),
    );
    add(
        "outlier_tilted",
        "plane z = 0.2 + 0.3 dx on a 0.1 m grid, point 5 raised by 0.6 m: k = 8".into(),
        grid(2.0, 3.0, s, s, |dx, dy| {
            0.2 + 0.3 * dx + if dx == s && dy == 2.0 * s { 0.6 } else { 0.0 }
        }),
    );
    add(
        "step_row",
        "step edge on a 0.1 m grid: row 0 at z = 0.6, rows 1 and 2 at 0; the centroid sits \
         0.4 m below row 0, which drops, leaving k = 6: too few"
            .into(),
        grid(0.0, 0.0, s, s, |dx, _| if dx == 0.0 { 0.6 } else { 0.0 }),
    );
    add(
        "step_column",
        "the border of the thesis surface between clear blue and dark green (3.4): columns \
         0 and 1 at z = 0.5, column 2 at 0, thesis grid; k = 4"
            .into(),
        plane_step_column(),
    );
    // The covariance of a flat 3 x 3 grid of spacings hx, hy has eigenvalues 0 (along z),
    // 2 hy^2 / 3 and 2 hx^2 / 3. With 2 hy^2 / 3 = (2 + eps) sigma the shifted matrix has
    // eigenvalues -sigma and (1 + eps) sigma, so its inverse has -1/sigma and
    // 1/((1 + eps) sigma): EV0 = (1, 1, 1) holds equal parts of both and the iteration
    // separates them by a factor 1 + eps per step only.
    let sigma = crate::unit::Params::default().sigma;
    let midway = |eps: f64| {
        grid(0.5, 0.5, 0.2, (1.5 * sigma * (2.0 + eps)).sqrt(), |_, _| {
            0.0
        })
    };
    add(
        "nmax_slow",
        "flat grid, spacings 0.2 m (x) and sqrt(3.015 sigma) = 0.0549 m (y): covariance \
         eigenvalues 0 and 2.01 sigma, so the shifted inverse's two largest eigenvalues \
         differ by 1%; after N_MAX = 256 iterations the estimate still leans 8% towards y \
         and neither stop rule holds"
            .into(),
        midway(0.01),
    );
    add(
        "nmax_midway",
        "flat grid, spacings 0.2 m (x) and sqrt(3 sigma) = 0.0548 m (y): covariance \
         eigenvalues 0 and 2 sigma, the shift sigma sits midway, the shifted inverse has \
         eigenvalues -1/sigma and +1/sigma, the iteration flips between them with THETA \
         near 0 and stops at N_MAX = 256; the division by THETA gives a NaN and infinities"
            .into(),
        midway(0.0),
    );
    add(
        "shift_at_eigenvalue",
        "flat grid, spacings 0.2 m (x) and sqrt(1.5 sigma) = 0.0387 m (y): the covariance \
         eigenvalue along y is 2 hy^2 / 3 = sigma, the shifted matrix is nearly singular and \
         the iteration finds y, the eigenvector whose eigenvalue is nearest sigma, not the \
         normal z"
            .into(),
        grid(0.5, 0.5, 0.2, (1.5 * sigma).sqrt(), |_, _| 0.0),
    );
    add(
        "coincident",
        "all nine points at (1, 2, 3): zero covariance, the shifted matrix is -sigma I and \
         EV0 = (1, 1, 1) is already an eigenvector"
            .into(),
        [[1.0, 2.0, 3.0]; 9],
    );
    let mut nan = thesis::regions()[0].points;
    nan[3][0] = f32::NAN;
    add(
        "nonfinite_nan",
        "region 1 with x of point 3 a quiet NaN (0x7FC00000)".into(),
        nan,
    );
    let mut inf = thesis::regions()[0].points;
    inf[5][2] = f32::INFINITY;
    add(
        "nonfinite_inf",
        "region 1 with z of point 5 +infinity (0x7F800000)".into(),
        inf,
    );
    v
}

fn plane_step_column() -> [[f32; 3]; 9] {
    // Surface rows 0-2, columns 8-10 (3.4): columns 8 and 9 clear blue, 10 dark green.
    let s = thesis::surface();
    thesis::neighbourhood(&s, thesis::SIZE, 1, 9)
}

/// One generated file: its path relative to the output directory (`/`-separated) and its
/// contents.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// Relative path, e.g. `mif/region_1_ROMx.mif`.
    pub path: String,
    /// Contents.
    pub contents: String,
}

/// The three ROMs as the thesis names them (4.3.1.5), with the axis they hold.
pub const ROMS: [(&str, &str, char); 3] = [
    ("ROMx", "X_ROM", 'x'),
    ("ROMy", "Y_ROM", 'y'),
    ("ROMz", "Z_ROM", 'z'),
];

/// Width in bits of a ROM word in a format.
pub fn word_bits(f: Format) -> u32 {
    match f {
        Format::Binary32 => 32,
        Format::Binary16 | Format::Bfloat16 => 16,
    }
}

/// The command that regenerates the committed vectors of the default configuration.
pub const COMMAND: &str = "cargo run --release -- vectors --out vectors/";

/// The committed vector sets: the directory `--out` names (relative to the repository) and
/// the configuration. `vectors/` is the thesis's unit; `vectors/options` switches on both
/// options beyond the thesis (relative ROM coordinates, the data start vector) in binary32,
/// so that it co-simulates with `normal-rtl vhdl`; `vectors/binary16` is the same in
/// binary16, with 16-bit words, for a 16-bit datapath (which the VHDL emitter does not
/// build).
pub fn committed_sets() -> Vec<(&'static str, Config)> {
    let mut options = Config::default();
    options.params.rom_coordinates = RomCoordinates::Relative;
    options.params.start_vector = StartVector::Data;
    let mut binary16 = options.clone();
    binary16.arith.format = Format::Binary16;
    vec![
        ("vectors/", Config::default()),
        ("vectors/options", options),
        ("vectors/binary16", binary16),
    ]
}

/// The command-line options that select `c` (those of `neighbourhood`, `trace`,
/// `vectors`, `cloud`, `vhdl`), one argument per element: every option whose value is not
/// the default, in the order of `explore`'s grid; none for the default. Numbers are written
/// so that they parse back to the same value. An error names what no option can give (a
/// conditioning other than `intel` and `ieee`).
pub fn config_flags(c: &Config) -> Result<Vec<String>, String> {
    let (p, a, l) = (&c.params, &c.arith, &c.latencies);
    let d = Config::default();
    let mut f: Vec<String> = Vec::new();
    let mut flag = |name: &str, value: String| {
        f.push(format!("--{name}"));
        f.push(value);
    };
    if a.format != d.arith.format {
        flag("format", a.format.name().into());
    }
    if a.rounding != d.arith.rounding {
        flag("rounding", a.rounding.name().into());
    }
    if a.backend != d.arith.backend {
        flag("backend", a.backend.name().into());
    }
    if a.conditioning != d.arith.conditioning {
        if a.conditioning == Conditioning::IEEE {
            flag("conditioning", "ieee".into());
        } else {
            return Err(format!(
                "no option gives the conditioning {:?} (only intel and ieee)",
                a.conditioning
            ));
        }
    }
    if p.rom_coordinates != d.params.rom_coordinates {
        flag("rom-coordinates", p.rom_coordinates.name().into());
    }
    if let Some(s) = p.rom_scale_log2 {
        flag("rom-scale", s.to_string());
    }
    if p.start_vector != d.params.start_vector {
        flag("start-vector", p.start_vector.name().into());
    }
    if p.stop_rule != d.params.stop_rule {
        flag("stop-rule", p.stop_rule.name().into());
    }
    if p.sigma_mode != d.params.sigma_mode {
        flag("sigma-mode", p.sigma_mode.name().into());
    }
    // Rust prints the shortest decimal that reads back as the same f64.
    let num = |v: f64| format!("{v}");
    for (name, v, dv) in [
        ("sigma", p.sigma, d.params.sigma),
        ("d-thr", p.d_thr, d.params.d_thr),
        ("delta", p.delta, d.params.delta),
    ] {
        if v.to_bits() != dv.to_bits() {
            flag(name, num(v));
        }
    }
    if p.n_max != d.params.n_max {
        flag("n-max", p.n_max.to_string());
    }
    if p.inv9.to_bits() != d.params.inv9.to_bits() {
        flag("constant-1", num(p.inv9));
    }
    if p.ev0.map(f64::to_bits) != d.params.ev0.map(f64::to_bits) {
        flag(
            "ev0",
            format!("{},{},{}", num(p.ev0[0]), num(p.ev0[1]), num(p.ev0[2])),
        );
    }
    let dl = Latencies::default();
    let mut lat: Vec<String> = [
        ("add", l.add, dl.add),
        ("sub", l.sub, dl.sub),
        ("mul", l.mul, dl.mul),
        ("div", l.div, dl.div),
        ("cmp", l.cmp, dl.cmp),
        ("sqrt", l.sqrt, dl.sqrt),
        ("abs", l.abs, dl.abs),
    ]
    .iter()
    .filter(|(_, v, dv)| v != dv)
    .map(|(n, v, _)| format!("{n}={v}"))
    .collect();
    lat.extend(l.overrides.iter().map(|(n, v)| format!("{n}={v}")));
    if !lat.is_empty() {
        flag("latency", lat.join(","));
    }
    if p.rom_ports {
        f.push("--rom-ports".into());
    }
    Ok(f)
}

/// The command that writes the vectors of `c`: for a committed set (see
/// [`committed_sets`]) `cargo run --release -- vectors --out <its directory>` with
/// [`config_flags`], else `normal-rtl vectors --out DIR` with them; `None` when no option
/// gives `c`.
pub fn command(c: &Config) -> Option<String> {
    let flags = config_flags(c).ok()?;
    let mut s = match committed_sets().into_iter().find(|(_, sc)| sc == c) {
        Some((dir, _)) => format!("cargo run --release -- vectors --out {dir}"),
        None => "normal-rtl vectors --out DIR".to_string(),
    };
    for f in &flags {
        s.push(' ');
        s.push_str(f);
    }
    Some(s)
}

/// An Intel Memory Initialization File of one ROM (Quartus: WIDTH, DEPTH, radixes,
/// CONTENT BEGIN ... END;), preceded by `--` comment lines.
pub fn mif(words: &[u32], width: u32, comments: &[String]) -> String {
    let mut s = String::new();
    for c in comments {
        let _ = writeln!(s, "-- {c}");
    }
    let digits = (width / 4) as usize;
    let _ = write!(
        s,
        "WIDTH={width};\nDEPTH={};\n\nADDRESS_RADIX=UNS;\nDATA_RADIX=HEX;\n\nCONTENT BEGIN\n",
        words.len()
    );
    for (a, w) in words.iter().enumerate() {
        let _ = writeln!(s, "\t{a} : {w:0digits$X};");
    }
    s.push_str("END;\n");
    s
}

/// A `$readmemh` file: one word per line, `width / 4` hexadecimal digits, nothing else
/// (so that VHDL's `hread` reads it line by line too).
pub fn readmemh(words: &[u32], width: u32) -> String {
    let digits = (width / 4) as usize;
    words.iter().map(|w| format!("{w:0digits$X}\n")).collect()
}

/// The configuration in words, one `key = value` per entry, for file headers. The options
/// beyond the thesis (sigma mode, ROM coordinates and scale, start vector) appear only when
/// switched on, so that the thesis's configuration reads as the thesis gives it.
pub fn describe_config(c: &Config) -> Vec<(String, String)> {
    let p = &c.params;
    let a = &c.arith;
    let l = &c.latencies;
    let mut options: Vec<(String, String)> = Vec::new();
    if p.sigma_mode == SigmaMode::Trace {
        options.push((
            "sigma mode".into(),
            "trace: the shift is sigma times the covariance's trace (ADDtrace1, ADDtrace2, \
             MULTsigma)"
                .into(),
        ));
    }
    if p.rom_coordinates == RomCoordinates::Relative {
        let s = p.rom_scale();
        options.push((
            "ROM coordinates".into(),
            "relative: REL_COORD writes each point minus the centre point (ROM address 4), \
             subtracted in binary32, times the ROM scale, rounded to the format"
                .into(),
        ));
        options.push((
            "ROM scale".into(),
            format!(
                "2^{s} = {}{}; CONSTANT_2 = (d_THR 2^s)^2{}{}",
                2f64.powi(s),
                if p.rom_scale_log2.is_some() {
                    " (--rom-scale)"
                } else {
                    " (chosen so that d_THR 2^s lies in [8, 16))"
                },
                if p.sigma_mode == SigmaMode::Fixed {
                    ", CONSTANT_6 = sigma 4^s"
                } else {
                    ""
                },
                if p.stop_rule == StopRule::Absolute {
                    ", CONSTANT_5 = delta 4^-s"
                } else {
                    ""
                }
            ),
        ));
    }
    if p.rom_ports {
        options.push((
            "ROM ports".into(),
            "ROMx, ROMy, ROMz are memories written through ROM_WE, ROM_ADDR, ROM_X, ROM_Y, \
             ROM_Z; a run begins on START (--rom-ports)"
                .into(),
        ));
    }
    if p.start_vector == StartVector::Data {
        options.push((
            "start vector".into(),
            "data: the column of the inverse with the largest |diagonal| entry (ABSdiag1..3, \
             CMPdiag12/13/23, MUX_SV_1..3), not EV0"
                .into(),
        ));
    }
    let mut v = vec![
        ("d_THR".into(), format!("{} m", p.d_thr)),
        ("sigma".into(), format!("{}", p.sigma)),
        ("delta".into(), format!("{}", p.delta)),
        ("N_MAX".into(), format!("{}", p.n_max)),
        ("CONSTANT_1".into(), format!("{}", p.inv9)),
        (
            "EV0".into(),
            format!("({}, {}, {})", p.ev0[0], p.ev0[1], p.ev0[2]),
        ),
        ("stop rule".into(), p.stop_rule.name().to_string()),
        ("format".into(), a.format.name().to_string()),
        ("rounding".into(), a.rounding.name().to_string()),
        ("backend".into(), a.backend.name().to_string()),
        (
            "conditioning".into(),
            format!(
                "subnormal inputs {}, subnormal outputs {}, NaN {}",
                if a.conditioning.flush_subnormal_inputs {
                    "flushed"
                } else {
                    "kept"
                },
                if a.conditioning.flush_subnormal_outputs {
                    "flushed"
                } else {
                    "kept"
                },
                match a.conditioning.nan_bits {
                    Some(b) => format!("0x{b:08X}"),
                    None => "as computed".into(),
                }
            ),
        ),
        (
            "latencies".into(),
            format!(
                "add {}, sub {}, mul {}, div {}, cmp {}, sqrt {}, abs {}{}",
                l.add,
                l.sub,
                l.mul,
                l.div,
                l.cmp,
                l.sqrt,
                l.abs,
                if l.overrides.is_empty() {
                    String::new()
                } else {
                    let o: Vec<String> = l
                        .overrides
                        .iter()
                        .map(|(n, v)| format!("{n} {v}"))
                        .collect();
                    format!(", overrides {}", o.join(", "))
                }
            ),
        ),
    ];
    // After the stop rule, the last of the algorithm's entries.
    let at = v
        .iter()
        .position(|(k, _)| k == "stop rule")
        .map_or(0, |i| i + 1);
    v.splice(at..at, options);
    v
}

/// Where a set of vectors lives and how it is made, for the texts that refer to it.
struct SetInfo {
    /// The command that writes it ([`command`]).
    command: Option<String>,
    /// The configuration's options ([`config_flags`]), each after a space.
    flags: String,
    /// Its directory, without a final `/` (`DIR` for a set that is not committed).
    dir: String,
    /// The way from that directory to the repository root (`../`, `../../`; empty when
    /// not committed: paths are then from the root).
    up: String,
    /// Whether it is the default configuration.
    default: bool,
    /// Whether REL_COORD writes the ROMs.
    relative: bool,
    /// Whether the iteration starts from the data.
    data_start: bool,
}

impl SetInfo {
    fn of(c: &Config) -> Self {
        let flags: String = config_flags(c)
            .unwrap_or_default()
            .iter()
            .map(|f| format!(" {f}"))
            .collect();
        let committed = committed_sets()
            .into_iter()
            .find(|(_, sc)| sc == c)
            .map(|(d, _)| d.trim_end_matches('/'));
        Self {
            command: command(c),
            flags,
            dir: committed.unwrap_or("DIR").to_string(),
            up: committed.map_or(String::new(), |d| "../".repeat(d.split('/').count())),
            default: *c == Config::default(),
            relative: c.params.rom_coordinates == RomCoordinates::Relative,
            data_start: c.params.start_vector == StartVector::Data,
        }
    }
}

/// One vector with its ROM words and result.
struct Row<'a> {
    v: &'a TestVector,
    roms: [[u32; 9]; 3],
    out: Output,
    /// With the data start vector, the column of the inverse EV0 was loaded from (1, 2, 3;
    /// `None` when the iteration never started).
    start: Option<u8>,
}

/// The column the data start vector takes for `roms`, from the states the cycle-accurate
/// controller passes through (E_START_X, E_START_Y or E_START_Z).
fn start_column(hw: &Hardware, roms: [[u32; 9]; 3]) -> Option<u8> {
    let mut unit = hw.unit();
    unit.load_roms(roms[0], roms[1], roms[2]);
    unit.reset();
    while !unit.is_done() {
        match unit.state_name() {
            "E_START_X" => return Some(1),
            "E_START_Y" => return Some(2),
            "E_START_Z" => return Some(3),
            _ => unit.tick(),
        }
    }
    None
}

/// Makes every file of the test vectors for `set` under the configuration of `hw`.
pub fn generate(hw: &Hardware, set: &[TestVector]) -> Vec<GeneratedFile> {
    let width = word_bits(hw.arith().config().format);
    let mut model = hw.untimed_model();
    let info = SetInfo::of(hw.config());
    let rows: Vec<Row> = set
        .iter()
        .map(|v| {
            let roms = hw.rom_words(&v.points);
            let out = model.run_roms(roms);
            let start = if info.data_start {
                start_column(hw, roms)
            } else {
                None
            };
            Row {
                v,
                roms,
                out,
                start,
            }
        })
        .collect();
    let config = describe_config(hw.config());
    let set = info;
    let mut files = Vec::new();
    let origin = match &set.command {
        Some(c) => format!("Generated by `{c}`; do not edit."),
        None => "Generated by `normal-rtl vectors` with a configuration no command-line option \
                 gives; do not edit."
            .to_string(),
    };
    for r in &rows {
        for (axis, (rom, _, c)) in ROMS.iter().enumerate() {
            let comments = vec![
                format!(
                    "{}: {rom} ({c} coordinates), ROM order 3*row+column",
                    r.v.name
                ),
                r.v.description.clone(),
                origin.clone(),
            ];
            files.push(GeneratedFile {
                path: format!("mif/{}_{rom}.mif", r.v.name),
                contents: mif(&r.roms[axis], width, &comments),
            });
            files.push(GeneratedFile {
                path: format!("hex/{}_{rom}.hex", r.v.name),
                contents: readmemh(&r.roms[axis], width),
            });
        }
    }
    files.push(GeneratedFile {
        path: "index.txt".into(),
        contents: rows.iter().map(|r| format!("{}\n", r.v.name)).collect(),
    });
    files.push(GeneratedFile {
        path: "rom_vectors.vhd".into(),
        contents: vhdl_package(&rows, width, &config, &origin),
    });
    if width == 32 {
        files.push(GeneratedFile {
            path: "norm_vectors.vhd".into(),
            contents: norm_package(hw, &config, &origin),
        });
    }
    files.push(GeneratedFile {
        path: "neighbourhoods.txt".into(),
        contents: neighbourhoods_text(&rows),
    });
    files.push(GeneratedFile {
        path: "expected.csv".into(),
        contents: csv(&rows, set.data_start),
    });
    files.push(GeneratedFile {
        path: "expected.json".into(),
        contents: json_file(&rows, &config, &origin),
    });
    files.push(GeneratedFile {
        path: "README.md".into(),
        contents: readme(&rows, width, &config, &origin, &set),
    });
    files
}

/// Writes generated files under `dir`, creating the subdirectories.
pub fn write_files(dir: &Path, files: &[GeneratedFile]) -> io::Result<()> {
    for f in files {
        let p = dir.join(&f.path);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(&p, &f.contents)?;
    }
    Ok(())
}

fn vhdl_word(w: u32, width: u32) -> String {
    let digits = (width / 4) as usize;
    format!("x\"{w:0digits$X}\"")
}

/// The length of the names in `VECTOR_NAMES` (padded with spaces).
const NAME_LEN: usize = 32;

fn vhdl_package(rows: &[Row], width: u32, config: &[(String, String)], origin: &str) -> String {
    let n = rows.len();
    let top = width - 1;
    // STATUS_NAME holds the longest status name.
    let status_len = Status::ALL
        .iter()
        .map(|s| s.name().len())
        .max()
        .unwrap_or(2);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "-- Test vectors of the normal-estimation unit: ROM contents and"
    );
    let _ = writeln!(s, "-- expected results.");
    let _ = writeln!(s, "-- {origin}");
    let _ = writeln!(s, "-- Configuration:");
    for (k, v) in config {
        let _ = writeln!(s, "--   {k} = {v}");
    }
    if config.iter().any(|(k, _)| k == "ROM ports") {
        // The loadable unit (--rom-ports) takes the words through its ports.
        s.push_str(
            "--\n\
             -- X_ROM_<name>, Y_ROM_<name> and Z_ROM_<name> are the ROM contents (thesis 4.3.1.5)\n\
             -- the loadable unit takes through its ports, address a on one edge each:\n\
             --   ROM_WE <= '1'; ROM_ADDR <= std_logic_vector(to_unsigned(a, 4));\n\
             --   ROM_X <= X_ROMS(i)(a); ROM_Y <= Y_ROMS(i)(a); ROM_Z <= Z_ROMS(i)(a);\n\
             -- then START for one edge; DONE rises CYCLES_<name> edges after it\n\
             -- (hdl/tb_loadable.vhd). The tables at the end index every vector by its number.\n\n\
             library ieee;\nuse ieee.std_logic_1164.all;\n",
        );
    } else {
        s.push_str(
            "--\n\
             -- X_ROM_<name>, Y_ROM_<name> and Z_ROM_<name> are the ROM contents (thesis 4.3.1.5)\n\
             -- as the generics ROMx, ROMy and ROMz of normal_estimation take them, e.g.\n\
             --   generic map (ROMx => X_ROM_region_1, ROMy => Y_ROM_region_1, ROMz => Z_ROM_region_1)\n\
             -- The tables at the end index every vector by its number (its line in index.txt):\n\
             --   generic map (ROMx => X_ROMS(i), ROMy => Y_ROMS(i), ROMz => Z_ROMS(i))\n\n\
             library ieee;\nuse ieee.std_logic_1164.all;\n",
        );
    }
    if width == 32 {
        // The unit's own ROM types (hdl/gen/normal_rtl_types.vhd), so that a constant of
        // this package is a generic of normal_estimation.
        s.push_str(
            "use work.normal_rtl_types.all;\n\npackage rom_vectors is\n\n\
             \x20 -- ROM_WORD and ROM_ARRAY (9 words, ROM order 3*row+column, thesis \
             4.3.1.5) are those of\n\
             \x20 -- normal_rtl_types.\n",
        );
    } else {
        s.push_str("\npackage rom_vectors is\n\n");
        let _ = writeln!(
            s,
            "  -- 9 words of {width} bits, ROM order 3*row+column (thesis 4.3.1.5)."
        );
        let _ = writeln!(s, "  subtype ROM_WORD is std_logic_vector({top} downto 0);");
        s.push_str("  type ROM_ARRAY is array (0 to 8) of ROM_WORD;\n");
    }
    s.push_str(
        "  type ROM_TABLE is array (natural range <>) of ROM_ARRAY;\n\
         \x20 type WORD_TABLE is array (natural range <>) of ROM_WORD;\n\
         \x20 type NATURAL_TABLE is array (natural range <>) of natural;\n",
    );
    let _ = writeln!(s, "  subtype VECTOR_NAME is string(1 to {NAME_LEN});");
    s.push_str("  type NAME_TABLE is array (natural range <>) of VECTOR_NAME;\n");
    let _ = writeln!(
        s,
        "  -- A status name, padded with spaces: ok, too_few_points, not_converged, non_finite,\n\
         \x20 -- singular (the unit has no status port; it says what the outputs mean).\n\
         \x20 subtype STATUS_NAME is string(1 to {status_len});\n\
         \x20 type STATUS_TABLE is array (natural range <>) of STATUS_NAME;\n"
    );
    let _ = writeln!(s, "  constant VECTOR_COUNT : natural := {n};\n");
    for r in rows {
        let name = &r.v.name;
        let _ = writeln!(s, "  -- {name}: {}", r.v.description);
        for (axis, (_, prefix, _)) in ROMS.iter().enumerate() {
            let words: Vec<String> = r.roms[axis].iter().map(|&w| vhdl_word(w, width)).collect();
            let _ = writeln!(
                s,
                "  constant {prefix}_{name} : ROM_ARRAY := (\n    {},\n    {},\n    {});",
                words[..3].join(", "),
                words[3..6].join(", "),
                words[6..].join(", ")
            );
        }
        for (i, c) in ["NX", "NY", "NZ"].iter().enumerate() {
            let _ = writeln!(
                s,
                "  constant {c}_{name} : ROM_WORD := {};",
                vhdl_word(r.out.normal_bits[i], width)
            );
        }
        let _ = writeln!(s, "  constant K_{name} : natural := {};", r.out.k);
        let _ = writeln!(
            s,
            "  constant ITERATIONS_{name} : natural := {};",
            r.out.iterations
        );
        let _ = writeln!(
            s,
            "  constant CYCLES_{name} : natural := {};",
            r.out.cycles.total
        );
        let _ = writeln!(
            s,
            "  constant STATUS_{name} : string := \"{}\";\n",
            r.out.status.name()
        );
    }
    let table = |s: &mut String, decl: &str, item: &dyn Fn(&Row) -> String| {
        let _ = writeln!(s, "  constant {decl}(0 to {}) := (", n - 1);
        for (i, r) in rows.iter().enumerate() {
            let sep = if i + 1 == n { "" } else { "," };
            let _ = writeln!(s, "    {i} => {}{sep}", item(r));
        }
        s.push_str("  );\n");
    };
    table(&mut s, "VECTOR_NAMES : NAME_TABLE", &|r| {
        format!("\"{:<NAME_LEN$}\"", r.v.name)
    });
    for (_, prefix, c) in ROMS {
        let upper = c.to_ascii_uppercase();
        table(&mut s, &format!("{upper}_ROMS : ROM_TABLE"), &|r| {
            format!("{prefix}_{}", r.v.name)
        });
    }
    for c in ["NX", "NY", "NZ"] {
        table(&mut s, &format!("EXPECTED_{c} : WORD_TABLE"), &|r| {
            format!("{c}_{}", r.v.name)
        });
    }
    table(&mut s, "EXPECTED_STATUS : STATUS_TABLE", &|r| {
        format!("\"{:<status_len$}\"", r.out.status.name())
    });
    for c in ["K", "ITERATIONS", "CYCLES"] {
        table(&mut s, &format!("EXPECTED_{c} : NATURAL_TABLE"), &|r| {
            format!("{c}_{}", r.v.name)
        });
    }
    s.push_str("\nend package rom_vectors;\n");
    s
}

/// Every vector's nine points as `x y z` lines (ROM order), a `#` line with its name
/// before each: the neighbourhood file `normal-rtl trace --input` reads, vector `n` of
/// index.txt being `--index n`. Coordinates are printed so that they read back as the
/// same binary32 values.
fn neighbourhoods_text(rows: &[Row]) -> String {
    let mut s = String::from(
        "# The test vectors' neighbourhoods in ROM order, in the order of index.txt.\n",
    );
    for (i, r) in rows.iter().enumerate() {
        let _ = writeln!(s, "# {i}: {}", r.v.name);
        for p in &r.v.points {
            let _ = writeln!(s, "{:?} {:?} {:?}", p[0], p[1], p[2]);
        }
    }
    s
}

/// Inputs (X, Y, Z) of the NORM_COMPUTATION test cases: hand-picked edges, then
/// pseudo-random words of every exponent.
fn norm_inputs() -> Vec<[u32; 3]> {
    let w = |v: f32| v.to_bits();
    let mut v = vec![
        [w(3.0), w(4.0), w(12.0)],
        [0, 0, 0],
        [0x8000_0000, 0, 0x8000_0000],
        [w(1.0), w(1.0), w(1.0)],
        [w(-3.0), w(4.0), w(-12.0)],
        // Subnormal inputs (flushed), squares below the normal range, overflow.
        [0x0000_0001, 0x8040_0000, w(1.0)],
        [w(1e-20), w(1e-20), w(1e-20)],
        [w(1.2e-19), w(-1.1e-19), w(1.0e-19)],
        [w(1e20), w(1e20), w(1e20)],
        [w(f32::MAX), 0, 0],
        // NaN and infinities.
        [0x7FC0_0000, w(1.0), w(1.0)],
        [0x7F80_0000, 0, 0],
        [0xFF80_0000, 0x7F80_0000, w(2.0)],
        [0x7F80_0001, 0, 0],
        // The thesis's first EV0.
        [w(1.0), w(1.0), w(1.0)],
        [w(0.577_350_3), w(0.577_350_3), w(0.577_350_3)],
    ];
    let mut rng = crate::generate::SplitMix64(0x4E4F_524D);
    for i in 0..240 {
        let mut word = || {
            let r = rng.next_u64();
            let sign = ((r >> 63) as u32) << 31;
            // Every fourth word of any exponent, the others near 1 where the sums of
            // squares round in every way.
            let exp = if i % 4 == 0 {
                (r >> 40) as u32 & 0xFF
            } else {
                110 + (r >> 40) as u32 % 36
            };
            sign | exp << 23 | (r as u32 & 0x007F_FFFF)
        };
        v.push([word(), word(), word()]);
    }
    v
}

/// VHDL package `norm_vectors`: NORM_COMPUTATION cases (inputs, NORM, edges from the
/// first edge with START high to DONE) from the standalone model ([`crate::norm`]).
fn norm_package(hw: &Hardware, config: &[(String, String)], origin: &str) -> String {
    use crate::norm::NORM_COMPUTATION;
    let mut n = NORM_COMPUTATION::new(*hw.arith(), &hw.config().latencies);
    let mut s = String::from(
        "-- NORM_COMPUTATION (thesis 4.3.3.5) test cases: inputs X, Y, Z, the NORM the block\n\
         -- gives and the rising edges from the first one with START high until DONE reads\n\
         -- high, from the standalone model (src/norm.rs). Each case starts from the state the\n\
         -- previous one left after START was held low for two edges.\n",
    );
    let _ = writeln!(s, "-- {origin}\n-- Configuration:");
    for (k, v) in config {
        let _ = writeln!(s, "--   {k} = {v}");
    }
    let cases = norm_inputs();
    let _ = write!(
        s,
        "\nlibrary ieee;\nuse ieee.std_logic_1164.all;\n\npackage norm_vectors is\n\n\
         \x20 type NORM_CASE is record\n    X, Y, Z, NORM : std_logic_vector(31 downto 0);\n\
         \x20   EDGES : natural;\n  end record NORM_CASE;\n\
         \x20 type NORM_CASE_TABLE is array (natural range <>) of NORM_CASE;\n\n\
         \x20 constant NORM_CASE_COUNT : natural := {};\n\
         \x20 constant NORM_CASES : NORM_CASE_TABLE(0 to {}) := (\n",
        cases.len(),
        cases.len() - 1
    );
    for (i, c) in cases.iter().enumerate() {
        n.set_inputs(c[0], c[1], c[2]);
        n.set_start(true);
        let mut edges = 0u64;
        while !n.done() {
            assert!(edges < 10_000, "NORM_COMPUTATION never DONE");
            n.tick();
            edges += 1;
        }
        let sep = if i + 1 == cases.len() { "" } else { "," };
        let _ = writeln!(
            s,
            "    {i} => (x\"{:08X}\", x\"{:08X}\", x\"{:08X}\", x\"{:08X}\", {edges}){sep}",
            c[0],
            c[1],
            c[2],
            n.norm()
        );
        n.set_start(false);
        n.tick();
        n.tick();
    }
    s.push_str("  );\n\nend package norm_vectors;\n");
    s
}

fn csv(rows: &[Row], data_start: bool) -> String {
    let mut s = String::from("name,status,k,iterations,NX,NY,NZ,NX_value,NY_value,NZ_value,cycles");
    for p in Phase::ALL {
        let _ = write!(s, ",cycles_{}", p.name());
    }
    if data_start {
        s.push_str(",start_column");
    }
    s.push('\n');
    for r in rows {
        let o = &r.out;
        let n = o.normal();
        let _ = write!(
            s,
            "{},{},{},{},0x{:08x},0x{:08x},0x{:08x},{:e},{:e},{:e},{}",
            r.v.name,
            o.status.name(),
            o.k,
            o.iterations,
            o.normal_bits[0],
            o.normal_bits[1],
            o.normal_bits[2],
            n[0],
            n[1],
            n[2],
            o.cycles.total
        );
        for p in Phase::ALL {
            let _ = write!(s, ",{}", o.cycles.phase(p));
        }
        if data_start {
            let _ = write!(s, ",{}", r.start.map_or(0, u8::from));
        }
        s.push('\n');
    }
    s
}

fn json_file(rows: &[Row], config: &[(String, String)], origin: &str) -> String {
    let mut cfg = Map::new();
    for (k, v) in config {
        cfg.insert(k.clone(), json!(v));
    }
    let vectors: Vec<Value> = rows
        .iter()
        .map(|r| {
            let mut m = crate::report::output_json(&r.out);
            m.insert("name".into(), json!(r.v.name));
            m.insert("description".into(), json!(r.v.description));
            let mut roms = Map::new();
            for (axis, (rom, _, _)) in ROMS.iter().enumerate() {
                roms.insert(
                    rom.to_string(),
                    json!(
                        r.roms[axis]
                            .iter()
                            .map(|w| format!("0x{w:08x}"))
                            .collect::<Vec<_>>()
                    ),
                );
            }
            m.insert("roms".into(), Value::Object(roms));
            if let Some(c) = r.start {
                m.insert("start_column".into(), json!(c));
            }
            Value::Object(m)
        })
        .collect();
    let doc = json!({
        "generated": origin,
        "configuration": Value::Object(cfg),
        "vectors": vectors,
    });
    let mut s = serde_json::to_string_pretty(&doc).expect("JSON of plain values");
    s.push('\n');
    s
}

/// The default set's bench recipe: the analysis order, the top's generics and ports as
/// a complete bench, the commands that run it.
fn recipe(s: &mut String) {
    s.push_str(
        "## A bench in VHDL\n\n\
         The generated unit is `../hdl/gen/` with the core models of `../hdl/cores/`. \
         Analyse (VHDL-2008) in the order `bash hdl/sources.sh` prints, from the \
         repository root: the order of `../hdl/gen/compile_order.txt` (types, basic blocks, \
         then the cores: `fp_pkg.vhd` and `fp_pipe.vhd` before `fp_add.vhd` ... \
         `fp_le.vhd`, then NORM_COMPUTATION and the unit); then this `rom_vectors.vhd`, \
         which uses `normal_rtl_types`; then the bench. The top entity \
         `normal_estimation` takes the ROM contents as generics `ROMx`, `ROMy`, `ROMz` \
         (`ROM_ARRAY`) and has the ports `CLOCK`, `RESET` (asynchronous, active high), \
         `DONE`, `NX`, `NY`, `NZ` (32 bits), `K` (4 bits) and `N_ITER` (9 bits). With GHDL \
         (the LLVM or GCC back end writes the executable `tb_recipe` into the current \
         directory; with mcode, run `ghdl -r --std=08 tb_recipe -gV=9`):\n\n\
         \x20   ghdl -a --std=08 $(bash hdl/sources.sh) vectors/rom_vectors.vhd hdl/tb_recipe.vhd\n\
         \x20   ghdl -e --std=08 tb_recipe\n\
         \x20   ./tb_recipe -gV=9\n\n\
         `V` is the vector's number (the `#` of the table below, 0 by default: `region_1`); \
         the bench reports `tb_recipe: plane_steep (too_few_points) ok, DONE after edge 634` \
         and stops with a failure on any difference. The unit has no status port: \
         `EXPECTED_STATUS` says what the outputs mean (a `too_few_points` vector gives \
         K <= 6 and (0, 0, 0)). `bash hdl/run_recipe.sh` (in `.ci/run`) runs these commands \
         on vectors 0 and 9 and fails on a difference or any GHDL warning. The whole bench, \
         `../hdl/tb_recipe.vhd`:\n\n```vhdl\n",
    );
    s.push_str(RECIPE_BENCH);
    s.push_str("```\n\n");
}

fn readme(
    rows: &[Row],
    width: u32,
    config: &[(String, String)],
    origin: &str,
    set: &SetInfo,
) -> String {
    let SetInfo { flags, dir, up, .. } = set;
    let mut s = String::from("# Test vectors\n\n");
    match &set.command {
        Some(c) => {
            let _ = writeln!(s, "{origin} Regenerate with:\n\n    {c}\n");
        }
        None => {
            let _ = writeln!(s, "{origin}\n");
        }
    }
    s.push_str(
        "`cargo xtask regen` rewrites this set with every other generated file of the \
         repository, and `cargo test --release --lib every_generated_file_is_current` fails \
         when these files differ from what the model produces.\n\n",
    );
    s.push_str(
        "Each vector is one neighbourhood: nine points in ROM order (index `3 * row + \
         column`, centre point at 4), loaded into the unit's ROMx, ROMy and ROMz (thesis \
         4.3.1.5), with the result the unit gives for it. The results come from the untimed \
         model, which is bit- and cycle-identical to the cycle-accurate one.\n\n",
    );
    s.push_str("## Configuration\n\n");
    if set.default {
        s.push_str(
            "The default configuration: the thesis's parameters (3.4) and IP latencies \
             (4.3.2), the stop rule as chapter 4 builds it (relative), binary32:\n\n",
        );
    } else if flags.is_empty() {
        s.push_str("Not the default configuration:\n\n");
    } else {
        let _ = writeln!(
            s,
            "The thesis's unit with the options `{}`, which every command takes \
             (`neighbourhood`, `trace`, `cloud`, `vhdl`, ...):\n",
            flags.trim_start()
        );
    }
    for (k, v) in config {
        let _ = writeln!(s, "- {k} = {v}");
    }
    let digits = width / 4;
    let types = if set.default || width != 32 {
        format!(
            "for binary32 the type of `{up}hdl/gen/normal_rtl_types.vhd`, which must be \
             analysed first"
        )
    } else {
        format!(
            "the type of `normal_rtl_types.vhd` as `normal-rtl vhdl --out DIR{flags}` writes \
             it (the same package as `{up}hdl/gen/normal_rtl_types.vhd`), which must be \
             analysed first"
        )
    };
    let _ = write!(
        s,
        "\n## Files\n\n\
         | file | contents |\n|---|---|\n\
         | `index.txt` | the vector names, one per line; line n (from 0) is vector number n \
         in the tables of `rom_vectors.vhd` |\n\
         | `mif/<name>_ROMx.mif`, `_ROMy`, `_ROMz` | Intel Memory Initialization Files \
         (WIDTH={width}, DEPTH=9, ADDRESS_RADIX=UNS, DATA_RADIX=HEX): the ROM contents for \
         Quartus or a ModelSim memory |\n\
         | `hex/<name>_ROMx.hex`, `_ROMy`, `_ROMz` | the same words, one per line, {digits} \
         hexadecimal digits, address 0 first: for `$readmemh` or VHDL `hread` |\n\
         | `rom_vectors.vhd` | VHDL package `rom_vectors`: with `ROM_ARRAY` (9 words of {} \
         downto 0; {types}), per vector `X_ROM_<name>`, `Y_ROM_<name>`, \
         `Z_ROM_<name>`, `NX_<name>`, `NY_<name>`, `NZ_<name>`, `K_<name>`, \
         `ITERATIONS_<name>`, `CYCLES_<name>`, `STATUS_<name>`, and tables indexed by vector \
         number (`X_ROMS`, `Y_ROMS`, `Z_ROMS`, `EXPECTED_NX`, `EXPECTED_NY`, `EXPECTED_NZ`, \
         `EXPECTED_K`, `EXPECTED_ITERATIONS`, `EXPECTED_CYCLES`, `EXPECTED_STATUS` (names \
         padded to `STATUS_NAME`), `VECTOR_NAMES`) |\n",
        width - 1
    );
    if width == 32 {
        let _ = writeln!(
            s,
            "| `norm_vectors.vhd` | VHDL package `norm_vectors` (binary32 only): \
             NORM_COMPUTATION test cases, inputs, NORM and the edges from START to DONE, from \
             the standalone block model; `{up}hdl/tb_norm_computation.vhd` runs them |"
        );
    }
    let _ = write!(
        s,
        "| `neighbourhoods.txt` | every vector's nine points as `x y z` lines{}, for \
         `normal-rtl trace --input {dir}/neighbourhoods.txt --index <n>{flags}` |\n\
         | `expected.csv` | one row per vector: status, k, iterations, NX, NY, NZ as bits \
         and as numbers, total cycles from reset to DONE and the cycles of each phase{} |\n\
         | `expected.json` | the same with the ROM words and this configuration, one object \
         per vector as `normal-rtl neighbourhood --json{flags}` prints it plus `name`, \
         `description`{} and `roms` |\n\n",
        if set.relative {
            " as the sensor gives them (before REL_COORD)"
        } else {
            ""
        },
        if set.data_start {
            "; `start_column`: the inverse's column EV0 starts from (1, 2 or 3; 0 when the \
             iteration does not run)"
        } else {
            ""
        },
        if set.data_start {
            ", `start_column`"
        } else {
            ""
        },
    );
    if set.relative {
        let _ = write!(
            s,
            "The words in `mif/`, `hex/`, `rom_vectors.vhd` and `expected.json` are the \
             words the unit's ROMs hold, written by REL_COORD (`src/blocks.rs`, in front of \
             X_ROM, Y_ROM and Z_ROM, upstream of the unit): each point minus the centre \
             point (ROM address 4), subtracted in binary32, times the ROM scale above \
             (exact), rounded to {}. They are not the sensor's coordinates: those are in \
             `neighbourhoods.txt` (binary32, computed in f64 from the formulas below and \
             rounded once), from which `normal-rtl trace --input {dir}/neighbourhoods.txt \
             --index <n>{flags}` forms the same words and reproduces vector n.\n\n",
            if width == 32 {
                "binary32 (the format of this set)"
            } else {
                "the format of this set"
            }
        );
    } else {
        s.push_str(
            "Words are the raw bits of the points' coordinates (IEEE binary32 unless the \
             configuration says otherwise), the coordinates computed in f64 from the formulas \
             below and rounded once.\n\n",
        );
    }
    s.push_str("## Using them in a test bench\n\n");
    let _ = write!(
        s,
        "- VHDL, package: analyse `rom_vectors.vhd` after the unit's files and give its \
         constants to the generics of the top entity, `generic map (ROMx => X_ROM_region_1, \
         ROMy => Y_ROM_region_1, ROMz => Z_ROM_region_1)` (or `X_ROMS(i)` ... for vector i; \
         the top passes them on to X_ROM, Y_ROM and Z_ROM); after DONE compare NX with \
         `NX_region_1` (`EXPECTED_NX(i)`), and the rising edges since reset with \
         `CYCLES_region_1` (`EXPECTED_CYCLES(i)`), as the bench below does.\n\
         - VHDL, files: read `hex/<name>_ROMx.hex` with `std.textio` (`readline`) and \
         `ieee.std_logic_textio` (`hread`) into a `ROM_ARRAY` signal{}.\n\
         - Verilog/SystemVerilog: `reg [{}:0] romx [0:8]; initial $readmemh(\"{dir}/hex/\
         region_1_ROMx.hex\", romx);`.\n\
         - Quartus: point the ROM's memory initialization file at `mif/<name>_ROMx.mif`.\n",
        if set.default {
            format!(
                "; `{up}hdl/tb_rom_vectors.vhd` does this for every vector and checks each \
                 word against the package (run it with `bash hdl/run_ghdl.sh`)"
            )
        } else if width == 32 {
            // The bench reads the directory its DIR generic names, relative to the root.
            format!(
                "; `{up}hdl/tb_rom_vectors.vhd` does this for every vector and checks each \
                 word against the package: analyse it after this `rom_vectors.vhd` and run it \
                 with `-gDIR={dir}` (`bash hdl/run_ghdl.sh` does so for `vectors/`)"
            )
        } else {
            String::new()
        },
        width - 1
    );
    if !set.default && width == 32 && set.command.is_some() {
        let _ = writeln!(
            s,
            "- Co-simulation: `bash hdl/cosim.sh` emits the unit with `normal-rtl vhdl --out \
             DIR{flags}`, runs `{up}hdl/tb_normal_estimation.vhd` on every vector of this set \
             (NX, NY, NZ bit for bit, K, N_ITER, the edge of DONE) and compares one vector's \
             waveform with `normal-rtl trace --vcd{flags}`."
        );
    } else if width != 32 {
        s.push_str(
            "- `normal-rtl vhdl` emits binary32 only (the cores are single precision): these \
             words are for a 16-bit datapath built otherwise.\n",
        );
    }
    s.push('\n');
    if set.default {
        recipe(&mut s);
    }
    if set.data_start {
        s.push_str(
            "With the data start vector, EV0 is the column of the inverse whose diagonal entry \
             is largest in magnitude; the table below names it (`start`: 1, 2 or 3).\n\n",
        );
    }
    s.push_str(
        "Cycles count the rising clock edges from reset (state S0) until the controller is \
         in DONE, at 5 ns per cycle (thesis 5.3: 200 MHz). Status is `ok` (converged), \
         `too_few_points` (6 or fewer points passed the distance test: the unit outputs \
         (0, 0, 0)), `not_converged` (N_MAX iterations: the last estimate) or `non_finite` \
         (a NaN or an infinity in the input or the output) or `singular` (the shifted \
         covariance matrix has a zero determinant).\n\n",
    );
    s.push_str("## Vectors\n\n");
    if !set.default {
        s.push_str(
            "The descriptions say how each vector is built and what it tests in the thesis's \
             configuration (`vectors/`); the results are this configuration's.\n\n",
        );
    }
    let start_head = if set.data_start { " start |" } else { "" };
    let _ = write!(
        s,
        "| # | name | status | k | N | cycles |{start_head} built from |\n\
         |---|---|---|---|---|---|{}---|\n",
        if set.data_start { "---|" } else { "" }
    );
    for (i, r) in rows.iter().enumerate() {
        let start = match (set.data_start, r.start) {
            (false, _) => String::new(),
            (true, Some(c)) => format!(" {c} |"),
            (true, None) => " - |".to_string(),
        };
        let _ = writeln!(
            s,
            "| {i} | `{}` | {} | {} | {} | {} |{start} {} |",
            r.v.name,
            r.out.status.name(),
            r.out.k,
            r.out.iterations,
            r.out.cycles.total,
            r.v.description
        );
    }
    s
}
