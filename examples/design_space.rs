//! The precision and start-vector options measured on a whole frame: one row per
//! configuration with the statuses, the well-posed neighbourhoods within 1 degree of the
//! f64 reference, their median angle, the FPGA time at 200 MHz, the model's wall time
//! on 2 threads, and the iterations and cycles per normal (docs/design-space.md).
//!
//!     cargo run --release --example design_space -- data/capture0001.pcd
//!
//! Every configuration runs `cloud`'s settings for sensor data, `--sigma-mode trace
//! --sigma -0.017 --d-thr 0.05`, and `estimate_normals` as `cloud` does. An optional
//! second argument restricts the rows to those with every word of it, e.g. `binary16`,
//! `relative/data` or `bfloat16/relative/fixed`.

use std::path::Path;
use std::time::Instant;

use normal_rtl::cloud::{CloudOptions, PointStatus, Summary, estimate_normals};
use normal_rtl::io::cloud::{ReadOptions, read_cloud};
use normal_rtl::unit::{Config, Format, Hardware, RomCoordinates, SigmaMode, StartVector, Status};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let input = args.get(1).map_or("data/capture0001.pcd", String::as_str);
    let only = args.get(2).cloned();
    let cloud = read_cloud(Path::new(input), &ReadOptions::default())?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build()?;
    let mut rows = Vec::new();
    for format in [Format::Binary32, Format::Bfloat16, Format::Binary16] {
        for rom in [RomCoordinates::Absolute, RomCoordinates::Relative] {
            rows.push((format, rom, StartVector::Fixed));
        }
    }
    for format in [Format::Binary32, Format::Bfloat16, Format::Binary16] {
        rows.push((format, RomCoordinates::Relative, StartVector::Data));
    }
    rows.push((
        Format::Binary32,
        RomCoordinates::Absolute,
        StartVector::Data,
    ));
    println!(
        "| `--format` | `--rom-coordinates` | `--start-vector` | well-posed within 1 degree | \
         median angle, well posed | statuses | FPGA time at 200 MHz | model wall time, 2 threads | \
         iterations per normal (mean, median) | cycles per normal (median) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for (format, rom, start) in rows {
        let name = |f: Format| match f {
            Format::Binary32 => "binary32",
            Format::Binary16 => "binary16",
            Format::Bfloat16 => "bfloat16",
        };
        let rom_name = match rom {
            RomCoordinates::Absolute => "absolute",
            RomCoordinates::Relative => "relative",
        };
        let start_name = match start {
            StartVector::Fixed => "fixed",
            StartVector::Data => "data",
        };
        if let Some(o) = &only {
            let row = [name(format), rom_name, start_name];
            if !o.split('/').all(|w| row.contains(&w)) {
                continue;
            }
        }
        let mut c = Config::default();
        c.arith.format = format;
        c.params.sigma_mode = SigmaMode::Trace;
        c.params.sigma = -0.017;
        c.params.d_thr = 0.05;
        c.params.rom_coordinates = rom;
        c.params.start_vector = start;
        let hw = Hardware::new(&c)?;
        let t = Instant::now();
        let results =
            pool.install(|| estimate_normals(&hw, &cloud, &CloudOptions::default(), &|_| {}))?;
        let wall = t.elapsed().as_secs_f64();
        let s = Summary::of(&results);
        let mut statuses = Vec::new();
        for st in Status::ALL {
            let n = s.count(PointStatus::Unit(st));
            if n > 0 && st != Status::TooFewPoints {
                statuses.push(format!("{n} {}", st.name()));
            }
        }
        let mut iters: Vec<u16> = results
            .iter()
            .filter(|r| r.status.has_normal())
            .map(|r| r.iterations)
            .collect();
        iters.sort_unstable();
        let mean = if iters.is_empty() {
            "(none)".to_string()
        } else {
            let m = iters.iter().map(|&i| i as f64).sum::<f64>() / iters.len() as f64;
            format!("{m:.2}, {}", iters[iters.len() / 2])
        };
        let (within, median) = match s.reference {
            Some(r) if r.well_posed > 0 => (
                format!(
                    "{:.2} % of {}",
                    100.0 * r.well_posed_within_1deg as f64 / r.well_posed as f64,
                    r.well_posed
                ),
                format!("{:.2e} degrees", r.well_posed_median_deg),
            ),
            _ => ("(none)".into(), "(none)".into()),
        };
        let cycles = s.cycles.expect("the unit ran");
        println!(
            "| {} | {} | {} | {within} | {median} | {} | {:.2} s | {wall:.2} s | {mean} | {} |",
            name(format),
            rom_name,
            start_name,
            statuses.join(", "),
            cycles.seconds_at_200mhz(),
            cycles.median,
        );
    }
    Ok(())
}
