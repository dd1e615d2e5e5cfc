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
//! `relative/data` or `bfloat16/relative/fixed`; a third sets the relative coordinates'
//! scale exponent s (default: from d_THR, 8 for 5 cm).

use std::path::Path;
use std::time::Instant;

use normal_rtl::cloud::{CloudOptions, PointStatus, Summary, estimate_normals};
use normal_rtl::io::cloud::{ReadOptions, read_cloud};
use normal_rtl::unit::{Config, Format, Hardware, RomCoordinates, SigmaMode, StartVector, Status};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let input = args.get(1).map_or("data/capture0001.pcd", String::as_str);
    let only = args.get(2).cloned();
    let scale: Option<i32> = args.get(3).map(|a| a.parse()).transpose()?;
    let cloud = read_cloud(Path::new(input), &ReadOptions::default())?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build()?;
    let mut rows = Vec::new();
    let delta = 0.005;
    for format in [Format::Binary32, Format::Bfloat16, Format::Binary16] {
        for rom in [RomCoordinates::Absolute, RomCoordinates::Relative] {
            rows.push((format, rom, StartVector::Fixed, delta));
        }
    }
    for format in [Format::Binary32, Format::Bfloat16, Format::Binary16] {
        rows.push((format, RomCoordinates::Relative, StartVector::Data, delta));
    }
    rows.push((
        Format::Binary32,
        RomCoordinates::Absolute,
        StartVector::Data,
        delta,
    ));
    // bfloat16's 8-bit significand cannot certify delta = 0.005 (its rounding noise in
    // VEC_CHECK is about 2^-8 of |THETA|): the same rows with delta = 2^-6.
    for start in [StartVector::Fixed, StartVector::Data] {
        rows.push((Format::Bfloat16, RomCoordinates::Relative, start, 0.015625));
    }
    println!(
        "| `--format` | `--rom-coordinates` | `--start-vector` | `--delta` | well-posed within \
         1 degree | median angle, well posed | statuses | FPGA time at 200 MHz | model wall \
         time, 2 threads (CPU time) | iterations per normal (mean, median) | cycles per normal \
         (median) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for (format, rom, start, delta) in rows {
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
        c.params.delta = delta;
        c.params.rom_scale_log2 = scale;
        let hw = Hardware::new(&c)?;
        let (t, cpu) = (Instant::now(), cpu_seconds());
        let results =
            pool.install(|| estimate_normals(&hw, &cloud, &CloudOptions::default(), &|_| {}))?;
        let wall = t.elapsed().as_secs_f64();
        let cpu = cpu_seconds() - cpu;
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
            "| {} | {} | {} | {delta} | {within} | {median} | {} | {:.2} s | {wall:.2} s ({cpu:.2} s) | {mean} | {} |",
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

/// User plus system CPU time of this process so far (Linux: /proc/self/stat, in clock
/// ticks of 1/100 s), which a loaded machine inflates less than the wall time.
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // The fields after the command name (which may hold spaces) follow the last ')'.
    let rest = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    // utime and stime, fields 14 and 15 of the line, are the 12th and 13th after it.
    (ticks(11) + ticks(12)) / 100.0
}
