//! `normal-rtl explore INPUT --out FILE`: a grid of configurations over one input, one
//! row per configuration (CSV or JSON), and a picture of cycles against accuracy.

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::CliError;
use super::options::GridArgs;
use super::progress::Progress;
use normal_rtl::cloud::{Neighbourhoods, runnable};
use normal_rtl::explore::{
    Objective, PlotFormat, Row, TableInfo, explore, plot_file, sample_evenly, to_csv, to_json,
};
use normal_rtl::io::cloud::{Cloud, ReadOptions, read_cloud, write_atomically};
use normal_rtl::unit::Hardware;

/// The INPUT that names the thesis's 25 x 25 surface.
const SURFACE: &str = "thesis:surface";
/// The INPUT that names the thesis's test neighbourhoods (5.2).
const REGIONS: &str = "thesis:regions";

/// What the Pareto front weighs against accuracy, on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ObjectiveArg {
    /// The FPGA time of the whole input at --clock-mhz (every normal's cycles): what a
    /// frame costs.
    FpgaTime,
    /// The median cycles per normal.
    MedianCycles,
    /// The worst-case cycles per normal.
    MaxCycles,
}

impl From<ObjectiveArg> for Objective {
    fn from(o: ObjectiveArg) -> Self {
        match o {
            ObjectiveArg::FpgaTime => Objective::FpgaTime,
            ObjectiveArg::MedianCycles => Objective::MedianCycles,
            ObjectiveArg::MaxCycles => Objective::MaxCycles,
        }
    }
}

/// Options of `explore`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// `thesis:surface` (its 529 inner points), `thesis:regions` (the four test regions
    /// of 5.2, region 2 run two ways: five neighbourhoods) or a cloud file (.pcd, .ply,
    /// .csv/.xyz/.txt, depth .png).
    pub input: String,
    /// The table: .csv (a header, one line per configuration) or .json (an array).
    #[arg(long)]
    pub out: PathBuf,
    /// Run N neighbourhoods of the input, spread evenly over it (the same ones every
    /// run), instead of all.
    #[arg(long, value_name = "N")]
    pub sample: Option<usize>,
    /// The clock for the FPGA time, in MHz.
    #[arg(long, default_value_t = 200.0)]
    pub clock_mhz: f64,
    /// The cost the Pareto front weighs against accuracy (the share of well-posed
    /// normals within 1 degree of the f64 reference, equal shares told apart by the
    /// median angle).
    #[arg(long, value_enum, default_value = "fpga-time")]
    pub objective: ObjectiveArg,
    /// Draw the objective against accuracy, the Pareto front marked, to this picture:
    /// SVG or PNG, chosen by the file's extension (`--png` is the same option).
    #[arg(long = "plot", visible_alias = "png", value_name = "FILE.svg|FILE.png")]
    pub plot: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Columns of an organized cloud for CSV, XYZ and PLY input.
    #[arg(long)]
    pub width: Option<usize>,
    #[command(flatten)]
    pub grid: GridArgs,
}

/// CSV or JSON, by the output's extension.
fn table_kind(path: &Path) -> Result<bool, CliError> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("csv") => Ok(false),
        Some("json") => Ok(true),
        _ => Err(CliError::input(format!(
            "{}: the table must end in .csv or .json",
            path.display()
        ))),
    }
}

/// The input's runnable neighbourhoods.
fn neighbourhoods(a: &Args) -> Result<Vec<[[f32; 3]; 9]>, CliError> {
    if a.input == REGIONS {
        return Ok(normal_rtl::thesis::regions()
            .iter()
            .map(|r| r.points)
            .collect());
    }
    let cloud = if a.input == SURFACE {
        Cloud::thesis_surface()
    } else {
        let opts = ReadOptions {
            width: a.width,
            ..ReadOptions::default()
        };
        // A misspelt built-in input reads as a file name: say what the built-ins are.
        read_cloud(Path::new(&a.input), &opts).map_err(|e| {
            CliError::input(format!(
                "{e} (the built-in inputs are {SURFACE} and {REGIONS})"
            ))
        })?
    };
    let hoods = Neighbourhoods::new(&cloud);
    Ok(runnable(&cloud)
        .into_iter()
        .filter_map(|i| hoods.get(i).ok())
        .collect())
}

fn print_table(rows: &[Row], info: &TableInfo) {
    let w = rows.iter().map(|r| r.label.len()).max().unwrap_or(5).max(5);
    println!(
        "{:<w$}  {:>20}  {:>9}  {:>7} {:>8} {:>10} {:>8} {:>8}  {:>9}  {:>9}  pareto",
        "label",
        "cycles min/med/max",
        "FPGA s",
        "ok",
        "too_few",
        "non_finite",
        "not_conv",
        "singular",
        "accuracy",
        "median °"
    );
    let text = |v: &serde_json::Value, d: usize| match v {
        serde_json::Value::Null => "-".to_string(),
        serde_json::Value::Number(n) if n.is_f64() => {
            format!("{:.d$}", n.as_f64().unwrap_or(f64::NAN))
        }
        other => other.to_string(),
    };
    for r in rows {
        let v = normal_rtl::explore::row_values(r, info);
        let col = |name: &str, d: usize| {
            let i = normal_rtl::explore::COLUMNS
                .iter()
                .position(|c| *c == name)
                .expect("a column");
            text(&v[i], d)
        };
        let cyc = match r.summary.cycles {
            Some(c) => format!("{}/{}/{}", c.min, c.median, c.max),
            None => "-".into(),
        };
        println!(
            "{:<w$}  {:>20}  {:>9}  {:>7} {:>8} {:>10} {:>8} {:>8}  {:>8}%  {:>9}  {}",
            r.label,
            cyc,
            seconds(r.fpga_seconds_input(info)),
            col("ok", 0),
            col("too_few_points", 0),
            col("non_finite", 0),
            col("not_converged", 0),
            col("singular", 0),
            col("accuracy_pct", 2),
            col("well_posed_median_deg", 4),
            if r.pareto { "*" } else { "" }
        );
    }
    let (column, what) = match info.objective {
        Objective::FpgaTime => ("FPGA s", info.objective.describe(info)),
        Objective::MedianCycles => ("med cycles", info.objective.describe(info)),
        Objective::MaxCycles => ("max cycles", info.objective.describe(info)),
    };
    println!(
        "pareto (--objective {}): no other row has at most its {column} and at least its \
         accuracy, one strictly; equal accuracies are ranked by median °. {column}: the {what}; \
         the other objectives: {}",
        info.objective.name(),
        Objective::ALL
            .iter()
            .filter(|o| **o != info.objective)
            .map(|o| o.name())
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!(
        "accuracy: well-posed neighbourhoods (lambda2 / lambda3 > 10) given a normal within \
         1 degree of the f64 reference; median °: over the well-posed ones with a normal"
    );
}

/// Seconds with four significant digits whatever the input's size.
fn seconds(s: Option<f64>) -> String {
    match s {
        Some(v) if v >= 0.1 => format!("{v:.3}"),
        Some(v) => format!("{v:.3e}"),
        None => "-".into(),
    }
}

/// The options every row shares that differ from the thesis's, as flags (`None` when a
/// row has a configuration no flag gives).
fn common_flags(configs: &[(String, Hardware)]) -> Option<Vec<String>> {
    let pairs = |hw: &Hardware| -> Option<Vec<(String, String)>> {
        let f = normal_rtl::vectors::config_flags(hw.config()).ok()?;
        Some(
            f.chunks(2)
                .map(|p| (p[0].clone(), p.get(1).cloned().unwrap_or_default()))
                .collect(),
        )
    };
    let mut common = pairs(&configs.first()?.1)?;
    for (_, hw) in &configs[1..] {
        let p = pairs(hw)?;
        common.retain(|c| p.contains(c));
    }
    Some(common.into_iter().flat_map(|(a, b)| [a, b]).collect())
}

pub fn run(a: Args) -> Result<(), CliError> {
    let json = table_kind(&a.out)?;
    // The picture's format, from its extension, before anything runs.
    let plot = a
        .plot
        .as_ref()
        .map(|p| {
            PlotFormat::of_path(p).map(|f| (p, f)).ok_or_else(|| {
                CliError::input(format!(
                    "--plot {}: the picture's format is chosen by its extension, .svg or .png",
                    p.display()
                ))
            })
        })
        .transpose()?;
    if !a.clock_mhz.is_finite() || a.clock_mhz <= 0.0 {
        return Err(CliError::input(format!(
            "--clock-mhz must be a positive number, not {}",
            a.clock_mhz
        )));
    }
    if a.threads == Some(0) {
        return Err(CliError::input("--threads must be at least 1"));
    }
    if a.sample == Some(0) {
        return Err(CliError::input("--sample must be at least 1"));
    }
    // Every configuration is resolved before anything runs, so a bad one costs nothing.
    let points = a.grid.points().map_err(CliError::input)?;
    let configs: Vec<(String, Hardware)> = points
        .into_iter()
        .map(|p| {
            Hardware::new(&p.args.config(None))
                .map(|hw| (p.label.clone(), hw))
                .map_err(|e| CliError::input(format!("invalid configuration ({}): {e}", p.label)))
        })
        .collect::<Result<_, _>>()?;
    let all = neighbourhoods(&a)?;
    if all.is_empty() {
        return Err(CliError::input(format!(
            "{}: no neighbourhood the unit can take (all points are on the border or \
             next to a missing one)",
            a.input
        )));
    }
    let total = all.len();
    let hoods: Vec<[[f32; 3]; 9]> = match a.sample {
        Some(n) => sample_evenly(total, n)
            .into_iter()
            .map(|i| all[i])
            .collect(),
        None => all,
    };
    let info = TableInfo {
        clock_mhz: a.clock_mhz,
        input_neighbourhoods: total,
        objective: a.objective.into(),
    };
    let pool = super::thread_pool(a.threads)?;
    let progress = Progress::new(configs.len() * hoods.len(), "neighbourhoods");
    let start = Instant::now();
    let rows = pool.install(|| explore(&configs, &hoods, &info, &|n| progress.inc(n)));
    progress.finish();
    let rows = rows.map_err(|e| CliError::run(e.to_string()))?;
    let wall = start.elapsed().as_secs_f64();
    let table = if json {
        serde_json::to_string_pretty(&to_json(&rows, &info)).expect("JSON of plain values") + "\n"
    } else {
        to_csv(&rows, &info)
    };
    write_atomically(&a.out, table.as_bytes()).map_err(|e| CliError::run(e.to_string()))?;
    if let Some((path, format)) = plot {
        let title = format!("{} ({} neighbourhoods)", a.input, hoods.len());
        let bytes = plot_file(&rows, &title, &info, format);
        write_atomically(path, &bytes).map_err(|e| CliError::run(e.to_string()))?;
    }
    println!(
        "{}: {} configuration{} x {} neighbourhoods{}, untimed model, {} MHz",
        a.input,
        rows.len(),
        if rows.len() == 1 { "" } else { "s" },
        hoods.len(),
        if hoods.len() < total {
            format!(" (sampled from {total}; FPGA s scaled to all)")
        } else {
            String::new()
        },
        a.clock_mhz
    );
    match common_flags(&configs) {
        Some(f) if f.is_empty() => println!("every row: the thesis's configuration otherwise"),
        Some(f) => println!("every row: {} (the thesis's otherwise)", f.join(" ")),
        None => {}
    }
    print_table(&rows, &info);
    println!("wall time {wall:.3} s");
    for p in std::iter::once(&a.out).chain(a.plot.iter()) {
        println!("wrote {}", p.display());
    }
    Ok(())
}
