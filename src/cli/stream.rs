//! `normal-rtl stream INPUT --out FILE`: an organized cloud through the streaming unit
//! (docs/stream.md), one result per pixel, and the frame's cycles, cores and buffers.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use clap::ValueEnum;

use super::CliError;
use super::cloud::{Input, PcdDataArg, PlyFormatArg, check_output};
use super::options::UnitArgs;
use normal_rtl::arith::OpKind;
use normal_rtl::cloud::Neighbourhoods;
use normal_rtl::io::cloud::{PcdData, PlyEncoding, WriteOptions, write_atomically, write_cloud};
use normal_rtl::point::{PointNormal, PointStatus};
use normal_rtl::stream::{
    Drive, Frame, KIND_NAMES, Stream, StreamParams, StreamRun, StreamStatus, StreamUnit, Tracer,
    run_fast,
};
use normal_rtl::unit::Hardware;

/// Which model runs the streaming unit (the same results on the same edges).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StreamModel {
    /// The controller with the untimed model's results: whole frames.
    Fast,
    /// Every operation on its core, edge by edge (`--vcd` traces it).
    Clocked,
}

/// Options of `stream`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub source: Input,
    /// Output file: .pcd, .ply or .csv (`cloud`'s columns, then k, n_iter and the edge
    /// on which the result was handed over).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Which model runs the unit.
    #[arg(long, value_enum, default_value = "fast")]
    pub model: StreamModel,
    /// Cycles between two neighbourhoods entering the front.
    #[arg(long, default_value_t = 12)]
    pub front_ii: u32,
    /// Cycles between two trips entering the iteration engine (divides --front-ii).
    #[arg(long, default_value_t = 2)]
    pub trip_ii: u32,
    /// Cores per kind, KIND=N,... (add, sub, mul, div, sqrt, abs, lt, le); the kinds not
    /// given get the fewest the intervals allow.
    #[arg(long, value_name = "KIND=N,...", value_parser = parse_cores)]
    pub cores: Option<Cores>,
    /// The unit's line width; the input must have it (default: the input's).
    #[arg(long)]
    pub line_width: Option<usize>,
    /// Places in the job FIFO (neighbourhoods formed, waiting for the front).
    #[arg(long, default_value_t = 4)]
    pub job_fifo: usize,
    /// Places in the iteration queue (neighbourhoods between the front and the slots).
    #[arg(long, default_value_t = 64)]
    pub queue: usize,
    /// Places in the reorder buffer.
    #[arg(long, default_value_t = 2048)]
    pub rob: usize,
    /// The clock for the frame rate, in MHz.
    #[arg(long, default_value_t = 200.0)]
    pub clock_mhz: f64,
    /// Random input gaps: the probability that S_TVALID is low on an edge.
    #[arg(long, default_value_t = 0.0)]
    pub gaps: f64,
    /// Random backpressure: the probability that M_TREADY is low on an edge.
    #[arg(long, default_value_t = 0.0)]
    pub backpressure: f64,
    /// The seed of --gaps and --backpressure.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write a VCD waveform of the clocked model (implies --model clocked).
    #[arg(long, value_name = "FILE.vcd")]
    pub vcd: Option<PathBuf>,
    /// Edges the VCD covers, from reset.
    #[arg(long, default_value_t = 20_000)]
    pub vcd_cycles: u64,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Encoding of .pcd output.
    #[arg(long, value_enum, default_value = "binary")]
    pub pcd_data: PcdDataArg,
    /// Encoding of .ply output.
    #[arg(long, value_enum, default_value = "binary")]
    pub ply_format: PlyFormatArg,
    #[command(flatten)]
    pub unit: UnitArgs,
}

/// `--cores`: (kind index, count) pairs.
#[derive(Clone, Debug)]
pub struct Cores(Vec<(usize, u32)>);

fn parse_cores(s: &str) -> Result<Cores, String> {
    s.split(',')
        .map(|kv| {
            let (k, v) = kv
                .split_once('=')
                .ok_or_else(|| format!("{kv:?}: give KIND=N"))?;
            let i = KIND_NAMES
                .iter()
                .position(|n| *n == k.trim())
                .ok_or_else(|| format!("{k:?}: the kinds are {}", KIND_NAMES.join(", ")))?;
            let n = v
                .trim()
                .parse()
                .map_err(|_| format!("{v:?}: a number of cores"))?;
            Ok((i, n))
        })
        .collect::<Result<_, _>>()
        .map(Cores)
}

/// The row a pixel's result gives the cloud writers, with `cloud`'s statuses for the
/// pixels the unit does not run on (`Neighbourhoods::get`, which `cloud` reads them off),
/// the unit's for the others; the normal in the configured format read as f32.
fn point_normal(
    r: &normal_rtl::stream::PixelResult,
    skipped: Option<PointStatus>,
    hw: &Hardware,
) -> PointNormal {
    let format = hw.arith().config().format;
    let status = skipped.unwrap_or(PointStatus::Unit(status_of(r.status)));
    let mut p = PointNormal {
        status,
        k: r.k.min(255) as u8,
        iterations: r.n_iter.min(u32::from(u16::MAX)) as u16,
        ..PointNormal::skipped(status)
    };
    if status.has_normal() {
        p.normal = r
            .normal_bits
            .map(|b| normal_rtl::arith::to_f64(format, b) as f32);
    }
    p
}

fn status_of(s: StreamStatus) -> normal_rtl::unit::Status {
    use normal_rtl::unit::Status;
    match s {
        StreamStatus::Ok => Status::Ok,
        StreamStatus::TooFewPoints => Status::TooFewPoints,
        StreamStatus::NotConverged => Status::NotConverged,
        StreamStatus::Singular => Status::Singular,
        StreamStatus::NonFinite | StreamStatus::Border => Status::NonFinite,
    }
}

pub fn run(a: Args) -> Result<(), CliError> {
    if let Some(out) = &a.out {
        check_output(out)?;
    }
    for (name, p) in [("--gaps", a.gaps), ("--backpressure", a.backpressure)] {
        if !(0.0..1.0).contains(&p) {
            return Err(CliError::input(format!(
                "{name} {p}: a probability in [0, 1)"
            )));
        }
    }
    let (input, cloud) = a.source.read()?;
    if !cloud.organized {
        return Err(CliError::input(format!(
            "{}: the streaming unit takes an organized cloud (a sensor image in raster \
             order); this one has no grid (give --width for CSV, XYZ or PLY input)",
            input.display()
        )));
    }
    if let Some(w) = a.line_width
        && w != cloud.width
    {
        return Err(CliError::input(format!(
            "{}: its lines are {} pixels, the unit's --line-width {w}",
            input.display(),
            cloud.width
        )));
    }
    let hw = Hardware::new(&a.unit.config(None))?;
    let mut params = StreamParams::for_frame(cloud.width, cloud.height);
    params.front_ii = a.front_ii;
    params.trip_ii = a.trip_ii;
    params.job_fifo = a.job_fifo;
    params.queue = a.queue;
    params.rob = a.rob;
    if let Some(c) = &a.cores {
        let probe = Stream::new(&hw, &params).map_err(|e| CliError::input(e.to_string()));
        let mut per = match probe {
            Ok(s) => s.schedule.cores_per_kind(),
            Err(_) => [0; 8],
        };
        for &(k, n) in &c.0 {
            per[k] = n;
        }
        params.cores = Some(per);
    }
    let s = Stream::new(&hw, &params).map_err(|e| CliError::input(e.to_string()))?;
    let frame = Frame {
        width: cloud.width,
        height: cloud.height,
        points: cloud.points.clone(),
    };
    let mut drive = if a.gaps == 0.0 && a.backpressure == 0.0 {
        Drive::full()
    } else {
        Drive::random(a.seed, a.gaps, a.backpressure)
    };
    let model = if a.vcd.is_some() {
        StreamModel::Clocked
    } else {
        a.model
    };
    let start = Instant::now();
    let run: StreamRun = match (model, &a.vcd) {
        (StreamModel::Fast, _) => run_fast(&s, &frame, &mut drive),
        (StreamModel::Clocked, None) => StreamUnit::run_frame(&s, &frame, &mut drive),
        (StreamModel::Clocked, Some(path)) => {
            let io = |e: std::io::Error| CliError::run(format!("{}: {e}", path.display()));
            let file = std::fs::File::create(path).map_err(io)?;
            let out = std::io::BufWriter::new(file);
            let mut tracer = Tracer::new(out, &StreamUnit::new(&s), a.vcd_cycles).map_err(io)?;
            let run = StreamUnit::run_traced(&s, &frame, &mut drive, &mut |u| tracer.sample(u))
                .map_err(io)?;
            tracer.finish().map_err(io)?;
            run
        }
    };
    let wall = start.elapsed().as_secs_f64();
    if let Some(out) = &a.out {
        let hoods = Neighbourhoods::new(&cloud);
        let rows: Vec<PointNormal> = run
            .results
            .iter()
            .enumerate()
            .map(|(q, r)| point_normal(r, hoods.get(q).err(), &hw))
            .collect();
        let csv = out
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
        if csv {
            let text = normal_rtl::io::csv::encode_csv(&cloud, &rows);
            let text = String::from_utf8(text).expect("the CSV writer writes text");
            let mut s = String::with_capacity(text.len() + 24 * rows.len());
            for (i, line) in text.lines().enumerate() {
                s.push_str(line);
                if i == 0 {
                    s.push_str(",k,n_iter,cycle\n");
                } else {
                    let r = &run.results[i - 1];
                    let _ = writeln!(s, ",{},{},{}", r.k, r.n_iter, r.cycle);
                }
            }
            write_atomically(out, s.as_bytes()).map_err(|e| CliError::run(e.to_string()))?;
        } else {
            let w = WriteOptions {
                pcd: match a.pcd_data {
                    PcdDataArg::Ascii => PcdData::Ascii,
                    PcdDataArg::Binary => PcdData::Binary,
                    PcdDataArg::BinaryCompressed => PcdData::BinaryCompressed,
                },
                ply: match a.ply_format {
                    PlyFormatArg::Ascii => PlyEncoding::Ascii,
                    PlyFormatArg::Binary => PlyEncoding::BinaryLittleEndian,
                },
            };
            write_cloud(out, &cloud, &rows, &w).map_err(|e| CliError::run(e.to_string()))?;
        }
    }
    let r = &run.report;
    if a.json {
        let mut j = r.to_json(a.clock_mhz);
        j["input"] = serde_json::json!(input.display().to_string());
        j["width"] = serde_json::json!(cloud.width);
        j["height"] = serde_json::json!(cloud.height);
        j["model"] = serde_json::json!(match model {
            StreamModel::Fast => "fast",
            StreamModel::Clocked => "clocked",
        });
        j["wall_seconds"] = serde_json::json!(wall);
        let mut counts = serde_json::Map::new();
        for st in StreamStatus::ALL {
            let n = run.results.iter().filter(|x| x.status == st).count();
            counts.insert(st.name().to_string(), n.into());
        }
        j["statuses"] = serde_json::Value::Object(counts);
        super::print_json(&j);
    } else {
        println!("{}: {} x {}", input.display(), cloud.width, cloud.height);
        println!("{}", super::configuration_line(hw.config()));
        print!("{}", summary(&run, a.clock_mhz));
        println!(
            "wall time {wall:.3} s ({} model)",
            match model {
                StreamModel::Fast => "fast",
                StreamModel::Clocked => "clocked",
            }
        );
        for p in a.out.iter().chain(a.vcd.iter()) {
            println!("wrote {}", p.display());
        }
    }
    Ok(())
}

/// The report as text.
fn summary(run: &StreamRun, mhz: f64) -> String {
    let r = &run.report;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "frame: {} cycles for {} pixels = {:.2} cycles a pixel, {:.1} fps at {mhz} MHz; \
         first result {} cycles after the first pixel",
        r.frame_cycles,
        r.pixels,
        r.cycles_per_pixel(),
        r.fps(mhz),
        r.latency_cycles
    );
    let _ = writeln!(
        o,
        "schedule: a neighbourhood every {} cycles through a {}-cycle front, a trip every {} \
         cycles through {} slots of {} cycles; {} neighbourhoods, {} trips",
        r.front_ii, r.front_latency, r.trip_ii, r.slots, r.trip_period, r.front_jobs, r.trips
    );
    let _ = writeln!(o, "kind   cores  thesis  utilisation");
    let u = r.utilisation();
    for i in 0..OpKind::ALL.len() {
        let _ = writeln!(
            o,
            "{:<6} {:>5}  {:>6}  {:>10.1} %",
            KIND_NAMES[i],
            r.fp_cores[i],
            r.thesis_fp_cores[i],
            100.0 * u[i]
        );
    }
    let b = &r.buffer;
    let _ = writeln!(
        o,
        "buffers: {} bits (line buffers {}, job FIFO {}, iteration queue {}, trip slots {}, \
         reorder buffer {}, pipelines {})",
        b.total(),
        b.line,
        b.jobs,
        b.queue,
        b.slots,
        b.rob,
        b.pipeline
    );
    let _ = writeln!(
        o,
        "stalls: input {} edges, output {} edges",
        r.in_stall, r.out_stall
    );
    let mut counts: Vec<String> = Vec::new();
    for st in StreamStatus::ALL {
        let n = run.results.iter().filter(|x| x.status == st).count();
        if n > 0 {
            counts.push(format!("{n} {}", st.name()));
        }
    }
    let _ = writeln!(o, "results: {}", counts.join(", "));
    o
}
