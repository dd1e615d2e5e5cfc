//! Design-space exploration: a grid of configurations run over the same neighbourhoods,
//! one row per configuration (`normal-rtl explore`).
//!
//! Each row gives the cycles per normal (min, median, max: the unit's own count, the same
//! in both models), the FPGA time at a clock, the unit's statuses and its agreement with
//! the f64 reference: the share of well-posed neighbourhoods
//! ([`crate::reference::is_well_posed`]) whose normal is within 1 degree, and the median
//! angle there. A row is on the Pareto front when no other row has at most its cost
//! ([`Objective`]: the FPGA time of the input by default, or the median or worst-case
//! cycles per normal) and at least its accuracy, one of them strictly; equal accuracies
//! are told apart by the median angle over the well-posed neighbourhoods.

use rayon::prelude::*;
use serde_json::{Value, json};

use crate::arith::Conditioning;
use crate::cloud::{CloudError, CloudOptions, PointStatus, Summary, run_neighbourhoods};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::picture::Image;
use crate::reference::reference_of;
use crate::unit::{Config, Hardware, LatencyFormula, Status};

/// One configuration's results.
#[derive(Clone, Debug)]
pub struct Row {
    /// The values that distinguish it from the other rows, `name=value` separated by
    /// spaces.
    pub label: String,
    /// The configuration.
    pub config: Config,
    /// Its latency formula (from the state table).
    pub latency: LatencyFormula,
    /// Statuses, cycles and the comparison with the f64 reference.
    pub summary: Summary,
    /// The neighbourhoods run that are well posed by the f64 reference alone (with this
    /// configuration's d_THR), whether or not the unit gave them a normal.
    pub well_posed_input: usize,
    /// Whether no other row is at least as cheap (by [`TableInfo::objective`]) and as
    /// accurate, one strictly.
    pub pareto: bool,
}

/// The cost a Pareto front weighs against accuracy (`explore --objective`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Objective {
    /// The FPGA time of the whole input at the clock: the cycles of every normal, what a
    /// frame costs.
    #[default]
    FpgaTime,
    /// The median cycles per normal: the typical latency of one normal.
    MedianCycles,
    /// The worst-case cycles per normal: the latency a real-time schedule must allow.
    MaxCycles,
}

impl Objective {
    /// Every objective, in `--objective`'s order.
    pub const ALL: [Objective; 3] = [
        Objective::FpgaTime,
        Objective::MedianCycles,
        Objective::MaxCycles,
    ];

    /// The value of `--objective` that selects it.
    pub fn name(self) -> &'static str {
        match self {
            Objective::FpgaTime => "fpga-time",
            Objective::MedianCycles => "median-cycles",
            Objective::MaxCycles => "max-cycles",
        }
    }

    /// The column of the table that holds a row's cost.
    pub fn column(self) -> &'static str {
        match self {
            Objective::FpgaTime => "fpga_seconds_input",
            Objective::MedianCycles => "cycles_median",
            Objective::MaxCycles => "cycles_max",
        }
    }

    /// A row's cost: seconds of the whole input at the clock, or cycles per normal
    /// (NaN when the unit ran on nothing).
    pub fn cost(self, r: &Row, info: &TableInfo) -> f64 {
        let Some(c) = r.summary.cycles else {
            return f64::NAN;
        };
        match self {
            Objective::FpgaTime => r.fpga_seconds_input(info).unwrap_or(f64::NAN),
            Objective::MedianCycles => c.median as f64,
            Objective::MaxCycles => c.max as f64,
        }
    }

    /// What the cost is, in words (the picture's x axis and the table's legend).
    pub fn describe(self, info: &TableInfo) -> String {
        match self {
            Objective::FpgaTime => {
                format!("FPGA time of the input at {} MHz (s)", info.clock_mhz)
            }
            Objective::MedianCycles => "median cycles per normal".into(),
            Objective::MaxCycles => "worst-case cycles per normal".into(),
        }
    }
}

impl Row {
    /// The accuracy the Pareto front and the picture use: the percentage of the
    /// well-posed neighbourhoods ([`Row::well_posed_input`]) that the unit gave a normal
    /// within 1 degree of the reference's; a neighbourhood it gave no normal (`singular`,
    /// `too_few_points`, `non_finite`) counts as a miss. NaN when none is well posed.
    pub fn accuracy_pct(&self) -> f64 {
        if self.well_posed_input == 0 {
            return f64::NAN;
        }
        let hits = self
            .summary
            .reference
            .map_or(0, |r| r.well_posed_within_1deg);
        100.0 * hits as f64 / self.well_posed_input as f64
    }

    /// The median cycles per normal (NaN when the unit ran on nothing).
    pub fn median_cycles(&self) -> f64 {
        self.summary.cycles.map_or(f64::NAN, |c| c.median as f64)
    }

    /// The median angle to the reference over the well-posed neighbourhoods with a normal,
    /// in degrees: the tie-break between equal accuracies (NaN when there is none).
    pub fn median_deg(&self) -> f64 {
        self.summary
            .reference
            .map_or(f64::NAN, |r| r.well_posed_median_deg)
    }

    /// The FPGA time of the whole input at the clock: the run's mean cycles per normal
    /// times the input's neighbourhoods (`None` when the unit ran on nothing).
    pub fn fpga_seconds_input(&self, info: &TableInfo) -> Option<f64> {
        let s = &self.summary;
        s.cycles.map(|c| {
            c.total as f64 / s.processed.max(1) as f64 * info.input_neighbourhoods as f64
                / (info.clock_mhz * 1e6)
        })
    }
}

/// Runs every configuration over the neighbourhoods with the untimed model, rows and
/// neighbourhoods in parallel on the current rayon pool, and marks the Pareto front of
/// `info.objective` against accuracy. `progress` is called with the number of
/// neighbourhoods just finished (in all, `configs.len() * hoods.len()`).
pub fn explore(
    configs: &[(String, Hardware)],
    hoods: &[[[f32; 3]; 9]],
    info: &TableInfo,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Row>, CloudError> {
    let opts = CloudOptions::default();
    // Well-posedness is the reference's alone: once per distinct d_THR.
    let mut d_thrs: Vec<f64> = configs
        .iter()
        .map(|(_, hw)| hw.config().params.d_thr)
        .collect();
    d_thrs.sort_by(f64::total_cmp);
    d_thrs.dedup();
    let posed: Vec<(f64, usize)> = d_thrs
        .iter()
        .map(|&d| {
            let n = hoods
                .par_iter()
                .filter(|h| reference_of(h, d).is_some_and(|r| r.well_posed()))
                .count();
            (d, n)
        })
        .collect();
    let mut rows: Vec<Row> = configs
        .par_iter()
        .map(|(label, hw)| {
            let results = run_neighbourhoods(hw, hoods, &opts, progress)?;
            let d = hw.config().params.d_thr;
            Ok(Row {
                label: label.clone(),
                config: hw.config().clone(),
                latency: hw.latency(),
                summary: Summary::of(&results),
                well_posed_input: posed.iter().find(|p| p.0 == d).map_or(0, |p| p.1),
                pareto: false,
            })
        })
        .collect::<Result<_, CloudError>>()?;
    mark_pareto(&mut rows, info);
    Ok(rows)
}

/// Sets each row's [`Row::pareto`] for the front of `info.objective` against accuracy.
pub fn mark_pareto(rows: &mut [Row], info: &TableInfo) {
    let front = pareto_front(
        &rows
            .iter()
            .map(|r| {
                (
                    info.objective.cost(r, info),
                    r.accuracy_pct(),
                    r.median_deg(),
                )
            })
            .collect::<Vec<_>>(),
    );
    for (r, p) in rows.iter_mut().zip(front) {
        r.pareto = p;
    }
}

/// For points (cost, accuracy, median angle), whether each is on the Pareto front: no
/// other point has cost <= and quality >= with one of them strictly, where quality is the
/// accuracy, and between equal accuracies the smaller median angle (a NaN angle, no
/// normal to measure, is the worst). A point with a NaN cost or accuracy is never on it
/// and dominates nothing; equal points are on it together.
pub fn pareto_front(points: &[(f64, f64, f64)]) -> Vec<bool> {
    let valid = |p: &(f64, f64, f64)| !p.0.is_nan() && !p.1.is_nan();
    let angle = |p: &(f64, f64, f64)| if p.2.is_nan() { f64::INFINITY } else { p.2 };
    // Accuracy first, the angle only between equal accuracies.
    let better = |q: &(f64, f64, f64), p: &(f64, f64, f64)| {
        q.1.total_cmp(&p.1)
            .then_with(|| angle(p).total_cmp(&angle(q)))
    };
    points
        .iter()
        .map(|p| {
            valid(p)
                && !points.iter().any(|q| {
                    let b = better(q, p);
                    valid(q) && q.0 <= p.0 && b.is_ge() && (q.0 < p.0 || b.is_gt())
                })
        })
        .collect()
}

/// `n` indices spread evenly over `0..len`, ascending (all of them when `n >= len`): a
/// sample that is the same on every run and covers the whole input.
pub fn sample_evenly(len: usize, n: usize) -> Vec<usize> {
    if n >= len {
        return (0..len).collect();
    }
    (0..n).map(|i| i * len / n + len / (2 * n)).collect()
}

fn conditioning_name(c: Conditioning) -> &'static str {
    if c == Conditioning::INTEL {
        "intel"
    } else if c == Conditioning::IEEE {
        "ieee"
    } else {
        "custom"
    }
}

/// The columns of [`to_csv`], and the keys of each object of [`to_json`], in order.
pub const COLUMNS: [&str; 50] = [
    "label",
    "format",
    "rounding",
    "backend",
    "conditioning",
    "rom_coordinates",
    "start_vector",
    "stop_rule",
    "sigma_mode",
    "sigma",
    "d_thr",
    "delta",
    "n_max",
    "constant_1",
    "ev0",
    "latency_add",
    "latency_sub",
    "latency_mul",
    "latency_div",
    "latency_cmp",
    "latency_sqrt",
    "latency_abs",
    "latency_overrides",
    "neighbourhoods",
    "cycles_min",
    "cycles_median",
    "cycles_max",
    "cycles_total",
    "latency_l0_k9",
    "latency_iteration",
    "clock_mhz",
    "fpga_seconds",
    "input_neighbourhoods",
    "fpga_seconds_input",
    "ok",
    "too_few_points",
    "non_finite",
    "not_converged",
    "singular",
    "compared",
    "within_1deg_pct",
    "median_deg",
    "well_posed",
    "well_posed_within_1deg",
    "well_posed_within_1deg_pct",
    "well_posed_median_deg",
    "well_posed_input",
    "accuracy_pct",
    "objective",
    "pareto",
];

/// What a table of rows is about: the clock for the FPGA time, the number of
/// neighbourhoods of the whole input (more than each row's when the input was sampled)
/// and the cost of the Pareto front.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableInfo {
    /// Clock in MHz.
    pub clock_mhz: f64,
    /// Neighbourhoods of the whole input; `fpga_seconds_input` scales the run's mean
    /// cycles to them.
    pub input_neighbourhoods: usize,
    /// What the Pareto front weighs against accuracy.
    pub objective: Objective,
}

fn num(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

/// One row's values, in [`COLUMNS`] order (null where there is no value).
pub fn row_values(r: &Row, info: &TableInfo) -> Vec<Value> {
    let c = &r.config;
    let p = &c.params;
    let l = &c.latencies;
    let s = &r.summary;
    let cyc = s.cycles;
    let period = 1e-6 / info.clock_mhz;
    let count = |st: Status| s.count(PointStatus::Unit(st));
    let re = s.reference;
    let pct = |a: usize, b: usize| {
        if b == 0 {
            Value::Null
        } else {
            json!(100.0 * a as f64 / b as f64)
        }
    };
    vec![
        json!(r.label),
        json!(c.arith.format.name()),
        json!(c.arith.rounding.name()),
        json!(c.arith.backend.name()),
        json!(conditioning_name(c.arith.conditioning)),
        json!(p.rom_coordinates.name()),
        json!(p.start_vector.name()),
        json!(p.stop_rule.name()),
        json!(p.sigma_mode.name()),
        num(p.sigma),
        num(p.d_thr),
        num(p.delta),
        json!(p.n_max),
        num(p.inv9),
        json!(format!("{},{},{}", p.ev0[0], p.ev0[1], p.ev0[2])),
        json!(l.add),
        json!(l.sub),
        json!(l.mul),
        json!(l.div),
        json!(l.cmp),
        json!(l.sqrt),
        json!(l.abs),
        json!(
            l.overrides
                .iter()
                .map(|(n, v)| format!("{n}={v}"))
                .collect::<Vec<_>>()
                .join(",")
        ),
        json!(s.processed),
        json!(cyc.map(|c| c.min)),
        json!(cyc.map(|c| c.median)),
        json!(cyc.map(|c| c.max)),
        json!(cyc.map(|c| c.total)),
        json!(r.latency.l0(9)),
        json!(r.latency.iteration),
        num(info.clock_mhz),
        json!(cyc.map(|c| c.total as f64 * period)),
        json!(info.input_neighbourhoods),
        json!(r.fpga_seconds_input(info)),
        json!(count(Status::Ok)),
        json!(count(Status::TooFewPoints)),
        json!(count(Status::NonFinite)),
        json!(count(Status::NotConverged)),
        json!(count(Status::Singular)),
        json!(re.map_or(0, |r| r.compared)),
        re.map_or(Value::Null, |r| pct(r.within_1deg, r.compared)),
        re.map_or(Value::Null, |r| num(r.median_deg)),
        json!(re.map_or(0, |r| r.well_posed)),
        json!(re.map_or(0, |r| r.well_posed_within_1deg)),
        re.map_or(Value::Null, |r| pct(r.well_posed_within_1deg, r.well_posed)),
        re.map_or(Value::Null, |r| num(r.well_posed_median_deg)),
        json!(r.well_posed_input),
        num(r.accuracy_pct()),
        json!(info.objective.name()),
        json!(r.pareto),
    ]
}

fn csv_field(v: &Value) -> String {
    let s = match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

/// The rows as CSV: a header of [`COLUMNS`], then one line per row (empty fields where
/// there is no value; fields with commas quoted).
pub fn to_csv(rows: &[Row], info: &TableInfo) -> String {
    let mut out = COLUMNS.join(",");
    out.push('\n');
    for r in rows {
        let line: Vec<String> = row_values(r, info).iter().map(csv_field).collect();
        out += &line.join(",");
        out.push('\n');
    }
    out
}

/// The rows as a JSON array of objects keyed by [`COLUMNS`].
pub fn to_json(rows: &[Row], info: &TableInfo) -> Value {
    Value::Array(
        rows.iter()
            .map(|r| {
                let m: serde_json::Map<String, Value> = COLUMNS
                    .iter()
                    .map(|c| c.to_string())
                    .zip(row_values(r, info))
                    .collect();
                Value::Object(m)
            })
            .collect(),
    )
}

const FRONT: RGBColor = RGBColor(200, 30, 30);
const OTHER: RGBColor = RGBColor(90, 90, 90);
const GRID: RGBColor = RGBColor(225, 225, 225);
const LEADER: RGBColor = RGBColor(160, 160, 160);

/// The plotting area's width and height in pixels; the key table stands beside it.
pub const PLOT_SIZE: (usize, usize) = (900, 640);
/// Text sizes in pixels: title, axes and table, keys.
const TITLE_PX: u32 = 18;
const TEXT_PX: u32 = 14;
const KEY_PX: u32 = 13;
/// Line height of the key table.
const ROW_PX: usize = 19;

/// A round step for about five ticks over `span`.
fn tick_step(span: f64) -> f64 {
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag)
}

/// A tick's number: whole numbers as such, fractions of a second with the digits their
/// step needs (through f32, which drops the f64 noise of `k * step`).
fn tick_text(v: f64) -> String {
    if v.abs() >= 10.0 || v == v.round() {
        format!("{v:.0}")
    } else {
        format!("{}", v as f32)
    }
}

/// The plotted ranges: the objective's cost on x, accuracy in percent on y (up to 100,
/// down to a round value below the least accurate row).
#[derive(Clone, Copy, Debug)]
struct Frame {
    x: (f64, f64),
    /// Cycles on a logarithmic axis (when they span more than a factor of 8).
    log: bool,
    y: (f64, f64),
    y_step: f64,
}

impl Frame {
    fn of(rows: &[Row], info: &TableInfo) -> Self {
        let drawn: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (info.objective.cost(r, info), r.accuracy_pct()))
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        let range = |f: fn(&(f64, f64)) -> f64| {
            drawn
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                })
        };
        let (lo, hi) = range(|p| p.0);
        let log = lo.is_finite() && lo > 0.0 && hi / lo > 8.0;
        let x = if log {
            let pad = (hi / lo).powf(0.06);
            (lo / pad, hi * pad)
        } else if lo.is_finite() {
            // Cycles are whole; seconds may all lie below one.
            let least = if info.objective == Objective::FpgaTime {
                hi.abs() * 0.05
            } else {
                1.0
            };
            let pad = ((hi - lo) * 0.08).max(hi.abs() * 0.02).max(least);
            ((lo - pad).max(0.0), hi + pad)
        } else {
            (0.0, 1.0)
        };
        let (ylo, _) = range(|p| p.1);
        let ylo = if ylo.is_finite() { ylo } else { 0.0 };
        let y_step = tick_step((100.0 - ylo).max(10.0));
        let bottom = (((ylo - 0.02 * (100.0 - ylo)) / y_step).floor() * y_step).max(0.0);
        let bottom = bottom.min(100.0 - 5.0 * y_step).max(0.0);
        let top = 100.0 + 0.04 * (100.0 - bottom);
        Self {
            x,
            log,
            y: (bottom, top),
            y_step,
        }
    }
}

/// The formats `explore` draws its picture in, chosen by the file's extension: SVG (the
/// viewer draws the text) or PNG (drawn with the embedded font).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlotFormat {
    /// `.png`.
    Png,
    /// `.svg`.
    Svg,
}

impl PlotFormat {
    /// The format a path's extension names, if any.
    pub fn of_path(path: &std::path::Path) -> Option<Self> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "png" => Some(Self::Png),
            "svg" => Some(Self::Svg),
            _ => None,
        }
    }
}

/// A committed picture of the docs that `normal-rtl explore` draws: its path in the
/// repository and the options that draw it on a sample of the real frame (with
/// `--out TABLE --plot PATH` after them). `cargo xtask regen` runs each;
/// `tests/cli_explore.rs` checks that the committed file is what the command draws now.
#[derive(Clone, Copy, Debug)]
pub struct DocPicture {
    /// Path from the repository's root.
    pub path: &'static str,
    /// The options after [`DocPicture::FRAME`]'s.
    pub options: &'static str,
}

impl DocPicture {
    /// What every docs' explore picture runs: the three formats on 2,000 neighbourhoods of
    /// the Kinect frame with the trace-following shift.
    pub const FRAME: &'static str = "explore data/capture0001.pcd --sample 2000 \
        --sigma-mode trace --sigma -0.017 --d-thr 0.05 --format binary32,bfloat16,binary16";

    /// The arguments of `normal-rtl`, the subcommand first.
    pub fn args(&self) -> Vec<&'static str> {
        Self::FRAME
            .split_whitespace()
            .chain(self.options.split_whitespace())
            .collect()
    }
}

/// The explore pictures of README.md, docs/design-space.md and docs/explore.md.
pub const DOC_PICTURES: [DocPicture; 2] = [
    DocPicture {
        path: "docs/design-space.svg",
        options: "--rom-coordinates absolute,relative --start-vector fixed,data \
                  --objective median-cycles",
    },
    DocPicture {
        path: "docs/explore.svg",
        options: "--stop-rule relative,absolute",
    },
];

/// A row's text in the key table: its label, its cost and its accuracy.
fn table_line(r: &Row, info: &TableInfo) -> (String, String) {
    let cost = info.objective.cost(r, info);
    let unit = match info.objective {
        Objective::FpgaTime => " s",
        _ => " cycles",
    };
    let cost = if cost.is_finite() {
        format!("{}{unit}", tick_text(cost))
    } else {
        "-".into()
    };
    let acc = r.accuracy_pct();
    let acc = if acc.is_finite() {
        format!("{acc:.2} %")
    } else {
        "no well-posed neighbourhood".into()
    };
    (r.label.clone(), format!("{cost}, {acc}"))
}

/// The picture's size: the plotting area, and beside it the key table as wide as its
/// longest line.
fn picture_size(rows: &[Row], info: &TableInfo) -> (u32, u32) {
    let font = crate::picture::font_family();
    let width = |s: &str| {
        (font, TEXT_PX)
            .into_font()
            .box_size(s)
            .map_or(8 * s.len() as u32, |b| b.0)
    };
    let table_w = rows
        .iter()
        .map(|r| {
            let (l, v) = table_line(r, info);
            width(&format!("00  {l}")).max(width(&format!("00  {v}")))
        })
        .max()
        .unwrap_or(0)
        .max(width("key  configuration"));
    let (w, h) = PLOT_SIZE;
    let table_h = 80 + 2 * ROW_PX * rows.len();
    (w as u32 + 24 + table_w, h.max(table_h) as u32)
}

/// Draws the picture onto `root` and returns each row's marker centre in pixels.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    rows: &[Row],
    title: &str,
    info: &TableInfo,
) -> Result<Vec<Option<(i32, i32)>>, String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let font = crate::picture::font_family();
    let text = TextStyle::from((font, TEXT_PX).into_font()).color(&BLACK);
    let fr = Frame::of(rows, info);
    let (pw, ph) = PLOT_SIZE;
    let (plot_area, table_area) = root.split_horizontally(pw as u32);
    let cost = info.objective.describe(info);
    let x_desc = if fr.log {
        format!("{cost}, log scale")
    } else {
        cost
    };
    let y_desc = "well-posed neighbourhoods within 1\u{b0} of the f64 reference (%)";
    let subtitle = format!(
        "Pareto front (red) of --objective {} and accuracy: no other configuration has at \
         most its cost and at least its accuracy",
        info.objective.name()
    );
    let plot_area = plot_area.margin(8, 8, 8, 16);
    plot_area
        .draw_text(
            title,
            &TextStyle::from((font, TITLE_PX).into_font()).color(&BLACK),
            (0, 0),
        )
        .map_err(e)?;
    plot_area
        .draw_text(
            &subtitle,
            &TextStyle::from((font, KEY_PX).into_font()).color(&FRONT),
            (0, 24),
        )
        .map_err(e)?;
    let (_, plot_area) = plot_area.split_vertically(48);
    let points: Vec<Option<(f64, f64)>> = rows
        .iter()
        .map(|r| {
            let p = (info.objective.cost(r, info), r.accuracy_pct());
            (p.0.is_finite() && p.1.is_finite()).then_some(p)
        })
        .collect();
    let ticks = |v: &f64| tick_text(*v);
    let y_ticks = |v: &f64| {
        if fr.y_step < 1.0 {
            format!("{v:.1}")
        } else {
            format!("{v:.0}")
        }
    };
    let y_labels = ((fr.y.1 - fr.y.0) / fr.y_step).round() as usize + 1;
    // The same drawing on a linear or a logarithmic x axis.
    macro_rules! chart {
        ($x:expr) => {{
            let mut chart = ChartBuilder::on(&plot_area)
                .x_label_area_size(48)
                .y_label_area_size(64)
                .build_cartesian_2d($x, fr.y.0..fr.y.1)
                .map_err(e)?;
            chart
                .configure_mesh()
                .light_line_style(WHITE)
                .bold_line_style(GRID)
                .x_desc(x_desc.as_str())
                .y_desc(y_desc)
                .label_style(text.clone())
                .axis_desc_style(text.clone())
                .x_label_formatter(&ticks)
                .y_label_formatter(&y_ticks)
                .y_labels(y_labels)
                .draw()
                .map_err(e)?;
            let mut front: Vec<(f64, f64)> = rows
                .iter()
                .zip(&points)
                .filter_map(|(r, p)| if r.pareto { *p } else { None })
                .collect();
            front.sort_by(|a, b| a.0.total_cmp(&b.0));
            chart
                .draw_series(LineSeries::new(front, FRONT.stroke_width(2)))
                .map_err(e)?;
            points
                .iter()
                .map(|p| p.map(|p| chart.backend_coord(&p)))
                .collect::<Vec<_>>()
        }};
    }
    let at = if fr.log {
        // Round values, 1, 2 and 5 times a power of ten.
        let (lo, hi) = fr.x;
        let mut keys = Vec::new();
        let mut mag = 10f64.powf(lo.log10().floor());
        while mag <= hi {
            keys.extend(
                [mag, 2.0 * mag, 5.0 * mag]
                    .into_iter()
                    .filter(|v| (lo..=hi).contains(v)),
            );
            mag *= 10.0;
        }
        chart!((lo..hi).log_scale().with_key_points(keys))
    } else {
        chart!(fr.x.0..fr.x.1)
    };
    // Markers on top of the line: the front filled red, the others hollow grey.
    let mut taken: Vec<(i32, i32, i32, i32)> = Vec::new();
    for (r, p) in rows.iter().zip(&at) {
        let Some((x, y)) = *p else { continue };
        let c = if r.pareto { FRONT } else { OTHER };
        root.draw(&Rectangle::new(
            [(x - 4, y - 4), (x + 4, y + 4)],
            c.filled(),
        ))
        .map_err(e)?;
        if !r.pareto {
            root.draw(&Rectangle::new(
                [(x - 2, y - 2), (x + 2, y + 2)],
                WHITE.filled(),
            ))
            .map_err(e)?;
        }
        taken.push((x - 5, y - 5, 11, 11));
    }
    // Each marker's key where it overlaps no marker and no other key, inside the axes.
    let key_style = TextStyle::from((font, KEY_PX).into_font());
    let ((ax0, ax1), (ay0, ay1)) = {
        let (xr, yr) = plot_area.get_pixel_range();
        ((xr.start + 64, xr.end), (yr.start, yr.end - 48))
    };
    for (i, p) in at.iter().enumerate() {
        let Some((x, y)) = *p else { continue };
        let key = (i + 1).to_string();
        let (kw, kh) = root.estimate_text_size(&key, &key_style).map_err(e)?;
        let (kw, kh) = (kw as i32, kh as i32);
        let clear = |kx: i32, ky: i32, taken: &[(i32, i32, i32, i32)]| {
            kx >= ax0
                && kx + kw <= ax1
                && ky >= ay0
                && ky + kh <= ay1
                && taken
                    .iter()
                    .all(|b| kx + kw <= b.0 || b.0 + b.2 <= kx || ky + kh <= b.1 || b.1 + b.3 <= ky)
        };
        let mut place = None;
        'search: for ring in 0..12 {
            let d = 7 + 9 * ring;
            for (dx, dy) in [
                (d, -kh / 2),
                (-d - kw, -kh / 2),
                (-kw / 2, -d - kh),
                (-kw / 2, d),
                (d, -d - kh),
                (-d - kw, d),
            ] {
                if clear(x + dx, y + dy, &taken) {
                    place = Some((x + dx, y + dy));
                    break 'search;
                }
            }
        }
        let (kx, ky) = place.unwrap_or((x + 7, y - kh / 2));
        let colour = if rows[i].pareto { FRONT } else { BLACK };
        if (kx - x).abs() > 7 + kw || (ky + kh / 2 - y).abs() > kh {
            let end = (kx.clamp(x - 1, x + 1).max(kx.min(kx + kw)), ky + kh / 2);
            root.draw(&PathElement::new(vec![(x, y), end], LEADER))
                .map_err(e)?;
        }
        root.draw_text(&key, &key_style.color(&colour), (kx, ky))
            .map_err(e)?;
        taken.push((kx - 1, ky - 1, kw + 2, kh + 2));
    }
    // The key table beside the plot.
    let table = table_area.margin(16, 8, 8, 8);
    table
        .draw_text("key  configuration", &text, (0, 0))
        .map_err(e)?;
    table
        .draw_text(
            &format!("     {}, accuracy", info.objective.name()),
            &TextStyle::from((font, KEY_PX).into_font()).color(&OTHER),
            (0, ROW_PX as i32),
        )
        .map_err(e)?;
    for (i, r) in rows.iter().enumerate() {
        let y = (2 * ROW_PX * (i + 1) + 8) as i32;
        let (label, value) = table_line(r, info);
        let colour = if r.pareto { FRONT } else { BLACK };
        let key = if at[i].is_some() {
            format!("{:>2}", i + 1)
        } else {
            "  ".into()
        };
        table
            .draw_text(&format!("{key}  {label}"), &text.color(&colour), (0, y))
            .map_err(e)?;
        table
            .draw_text(
                &format!("     {value}"),
                &TextStyle::from((font, KEY_PX).into_font()).color(&OTHER),
                (0, y + ROW_PX as i32 - 2),
            )
            .map_err(e)?;
    }
    let _ = ph;
    root.present().map_err(e)?;
    Ok(at)
}

/// The picture in `format`: the objective's cost (x: [`Objective::describe`]) against
/// [`Row::accuracy_pct`] (y), each configuration a square with a short key, the Pareto
/// front filled red and joined by a line, the others hollow grey; beside the plot the
/// table of keys with each configuration's label, cost and accuracy. A key sits where it
/// overlaps no marker and no other key. Rows without an accuracy (no well-posed
/// neighbourhood) or no cycles have no marker and no key; the table still lists them.
pub fn plot_file(rows: &[Row], title: &str, info: &TableInfo, format: PlotFormat) -> Vec<u8> {
    let size = picture_size(rows, info);
    match format {
        PlotFormat::Png => plot(rows, title, info)
            .encode_png()
            .unwrap_or_else(|e| panic!("encoding a picture of its own size: {e}")),
        PlotFormat::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
                draw(&root, rows, title, info)
                    .unwrap_or_else(|e| panic!("drawing into an SVG string: {e}"));
            }
            svg.into_bytes()
        }
    }
}

/// [`plot_file`] as a raster image.
pub fn plot(rows: &[Row], title: &str, info: &TableInfo) -> Image {
    plot_raster(rows, title, info).0
}

fn plot_raster(rows: &[Row], title: &str, info: &TableInfo) -> (Image, Vec<Option<(i32, i32)>>) {
    let (w, h) = picture_size(rows, info);
    let mut img = Image::new(w as usize, h as usize, [255, 255, 255]);
    let at = {
        let root = BitMapBackend::with_buffer(&mut img.rgb, (w, h)).into_drawing_area();
        draw(&root, rows, title, info).unwrap_or_else(|e| panic!("drawing into a bitmap: {e}"))
    };
    (img, at)
}

/// Where each row's marker sits in [`plot`]'s picture: pixel column and row of its centre
/// (`None` for rows with no accuracy or no cycles, which are not drawn).
pub fn plot_positions(rows: &[Row], info: &TableInfo) -> Vec<Option<(usize, usize)>> {
    plot_raster(rows, "", info)
        .1
        .into_iter()
        .map(|p| p.map(|(x, y)| (x as usize, y as usize)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dominated_point_is_off_the_front() {
        // (cost, accuracy, median angle): b costs more and is no more accurate than a.
        let pts = [
            (100.0, 90.0, 0.1),
            (120.0, 90.0, 0.1),
            (150.0, 99.0, 0.1),
            (90.0, 10.0, 0.1),
        ];
        assert_eq!(pareto_front(&pts), [true, false, true, true]);
        // Equal points stay together; NaN is never on it and dominates nothing.
        let pts = [
            (100.0, 90.0, 0.1),
            (100.0, 90.0, 0.1),
            (f64::NAN, 100.0, 0.1),
            (50.0, f64::NAN, 0.1),
        ];
        assert_eq!(pareto_front(&pts), [true, true, false, false]);
        // Strictly better in one coordinate, equal in the other, dominates.
        assert_eq!(
            pareto_front(&[(1.0, 5.0, 0.1), (1.0, 6.0, 0.1)]),
            [false, true]
        );
        // Equal accuracy: the smaller median angle is the better quality, so a cheaper row
        // with twice the angle does not push the other off the front.
        assert_eq!(
            pareto_front(&[(1.0, 100.0, 0.2), (2.0, 100.0, 0.1)]),
            [true, true]
        );
        assert_eq!(
            pareto_front(&[(1.0, 100.0, 0.1), (2.0, 100.0, 0.2)]),
            [true, false]
        );
        // No angle at all is the worst angle.
        assert_eq!(
            pareto_front(&[(1.0, 0.0, f64::NAN), (1.0, 0.0, 50.0)]),
            [false, true]
        );
    }

    #[test]
    fn samples_are_spread_and_sorted() {
        assert_eq!(sample_evenly(5, 10), [0, 1, 2, 3, 4]);
        let s = sample_evenly(1000, 10);
        assert_eq!(s.len(), 10);
        assert!(s.windows(2).all(|w| w[1] > w[0] && w[1] - w[0] == 100));
        assert!(*s.last().unwrap() < 1000);
        assert_eq!(sample_evenly(0, 3), Vec::<usize>::new());
    }

    #[test]
    fn ticks_are_round() {
        assert_eq!(tick_step(1000.0), 200.0);
        assert_eq!(tick_step(7.0), 2.0);
        assert_eq!(tick_step(30_000.0), 10_000.0);
    }

    #[test]
    fn csv_quotes_commas() {
        assert_eq!(csv_field(&json!("a,b")), "\"a,b\"");
        assert_eq!(csv_field(&Value::Null), "");
        assert_eq!(csv_field(&json!(2.5)), "2.5");
    }

    const INFO: TableInfo = TableInfo {
        clock_mhz: 200.0,
        input_neighbourhoods: 5,
        objective: Objective::FpgaTime,
    };

    fn rows_for(latencies: &[u32]) -> Vec<Row> {
        let configs: Vec<(String, Hardware)> = latencies
            .iter()
            .map(|&m| {
                let mut c = Config::default();
                c.latencies.mul = m;
                (format!("mul={m}"), Hardware::new(&c).unwrap())
            })
            .collect();
        let hoods: Vec<_> = crate::thesis::regions().iter().map(|r| r.points).collect();
        explore(&configs, &hoods, &INFO, &|_| {}).unwrap()
    }

    #[test]
    fn the_picture_marks_the_front_red() {
        // The same arithmetic with slower multipliers: equally accurate, more cycles.
        let rows = rows_for(&[5, 9]);
        assert_eq!(rows[0].accuracy_pct(), rows[1].accuracy_pct());
        assert!(rows[0].median_cycles() < rows[1].median_cycles());
        assert!(rows[0].pareto && !rows[1].pareto);
        let img = plot(&rows, "Test", &INFO);
        let at = plot_positions(&rows, &INFO);
        let (fx, fy) = at[0].unwrap();
        let (ox, oy) = at[1].unwrap();
        let rgb = |c: RGBColor| [c.0, c.1, c.2];
        assert_eq!(img.pixel(fx, fy), rgb(FRONT));
        // A dominated row is a hollow grey square: white inside, grey at its edge.
        assert_eq!(img.pixel(ox, oy), [255, 255, 255]);
        assert_eq!(img.pixel(ox - 4, oy), rgb(OTHER));
        assert_ne!(fx, ox);
        // The SVG names the front in text and draws the same squares.
        let svg = String::from_utf8(plot_file(&rows, "Test", &INFO, PlotFormat::Svg)).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..40]);
        assert!(svg.contains("Pareto front (red)"));
        assert!(svg.contains(&rows[0].label) && svg.contains(&rows[1].label));
    }

    #[test]
    fn the_front_is_the_objectives() {
        let rows = rows_for(&[5, 9]);
        for o in Objective::ALL {
            let info = TableInfo {
                objective: o,
                ..INFO
            };
            let (a, b) = (o.cost(&rows[0], &info), o.cost(&rows[1], &info));
            assert!(a < b, "{}: {a} {b}", o.name());
            let v = row_values(&rows[0], &info);
            let col = |name: &str| COLUMNS.iter().position(|c| *c == name).unwrap();
            assert_eq!(v[col("objective")], json!(o.name()));
            assert_eq!(v[col(o.column())].as_f64(), Some(a), "{}", o.name());
        }
        let c = rows[0].summary.cycles.unwrap();
        let s = Objective::FpgaTime.cost(&rows[0], &INFO);
        assert!((s - c.total as f64 * 5e-9).abs() < 1e-15, "{s}");
    }

    #[test]
    fn ticks_say_fractions_of_a_second() {
        assert_eq!(tick_text(2000.0), "2000");
        assert_eq!(tick_text(3.0 * 0.2), "0.6");
        assert_eq!(tick_text(0.05), "0.05");
    }

    #[test]
    fn cycles_follow_the_latency_formula() {
        for r in rows_for(&[3, 9, 20]) {
            let c = r.summary.cycles.unwrap();
            for v in [c.min, c.median, c.max] {
                // Every thesis region keeps k = 9 points.
                let n = (v - r.latency.l0(9)) / r.latency.iteration;
                assert_eq!(r.latency.cycles(9, n as u32), v, "{}", r.label);
            }
        }
    }
}
