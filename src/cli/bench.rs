//! `normal-rtl bench`: the models' speed side by side, on the same neighbourhoods in one
//! process, with their ratios.

use std::hint::black_box;
use std::time::{Duration, Instant};

use serde_json::json;

use super::CliError;
use normal_rtl::arith::{Backend, OpKind};
use normal_rtl::cloud::Neighbourhoods;
use normal_rtl::generate::bench_workload as workload;
use normal_rtl::io::cloud::{ReadOptions, read_cloud};
use normal_rtl::reference::reference_normal;
use normal_rtl::unit::{Config, Hardware};

/// Options of `bench`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// About one second in all, for smoke tests (the figures are rougher).
    #[arg(long, conflicts_with = "seconds")]
    quick: bool,
    /// Seconds for the whole comparison (split evenly between the measurements).
    #[arg(long, default_value_t = 20.0, value_parser = parse_seconds)]
    seconds: f64,
    /// Also measure every 100th neighbourhood of this cloud (e.g. the real frame
    /// data/capture0001.pcd), whose points iterate longer.
    #[arg(long, value_name = "FILE")]
    frame: Option<std::path::PathBuf>,
}

fn parse_seconds(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .parse()
        .map_err(|_| format!("not a number of seconds: {s}"))?;
    if !(0.01..=600.0).contains(&v) {
        return Err(format!("{v} is outside 0.01..=600 seconds"));
    }
    Ok(v)
}

/// One measurement: whole passes over the workload until `budget` has elapsed (at least
/// one); `pass` returns the units (cycles or normals) it did.
fn rate(budget: Duration, mut pass: impl FnMut() -> u64) -> f64 {
    let t = Instant::now();
    let mut units = 0u64;
    loop {
        units += pass();
        let dt = t.elapsed();
        if dt >= budget {
            return units as f64 / dt.as_secs_f64();
        }
    }
}

fn hardware(backend: Backend) -> Result<Hardware, CliError> {
    let mut c = Config::default();
    c.arith.backend = backend;
    Hardware::new(&c).map_err(|e| CliError::run(format!("{backend:?} backend: {e}")))
}

/// The figures of one run.
#[derive(Debug)]
struct Figures {
    cycle_native: f64,
    cycle_native_ticked: f64,
    cycle_soft: f64,
    cycle_normals: f64,
    untimed_native: f64,
    untimed_native_single: f64,
    untimed_soft: f64,
    reference: f64,
    cycles_per_normal: f64,
    /// Neighbourhoods the native untimed model has in flight.
    lanes: usize,
    /// IP-core operations per normal, by kind (indexed like [`OpKind::ALL`]).
    operations: [f64; 8],
    /// What one operation costs through softfloat-wrapper's own calls, by kind (ns).
    softfloat_ns: [f64; 8],
}

/// What one operation costs through softfloat-wrapper itself, by kind, in ns (`Abs` is a
/// sign-bit operation: 0): the floor under any model whose arithmetic is SoftFloat's,
/// however it is organised. Normal operands near 1, round to nearest even.
#[cfg(feature = "softfloat")]
fn softfloat_ns(budget: Duration) -> [f64; 8] {
    use softfloat_wrapper::{F32, Float, RoundingMode};
    let rnd = RoundingMode::TiesToEven;
    let xs: Vec<F32> = (0..1024u32)
        .map(|i| F32::from_bits(0x3F80_0000 + i * 977))
        .collect();
    OpKind::ALL.map(|kind| {
        if kind == OpKind::Abs {
            return 0.0;
        }
        let ops = rate(budget, || {
            let mut sink = 0u32;
            for (a, b) in xs.iter().zip(xs.iter().rev()) {
                sink ^= match kind {
                    OpKind::Add => a.add(b, rnd).to_bits(),
                    OpKind::Sub => a.sub(b, rnd).to_bits(),
                    OpKind::Mul => a.mul(b, rnd).to_bits(),
                    OpKind::Div => a.div(b, rnd).to_bits(),
                    OpKind::Sqrt => a.sqrt(rnd).to_bits(),
                    OpKind::Lt => u32::from(a.lt_quiet(b)),
                    _ => u32::from(a.le_quiet(b)),
                };
            }
            black_box(sink);
            xs.len() as u64
        });
        1e9 / ops
    })
}

fn measure(hoods: &[[[f32; 3]; 9]], budget: Duration) -> Result<Figures, CliError> {
    let native = hardware(Backend::Native)?;
    // Without the `softfloat` feature the SoftFloat figures are absent (NaN, null in JSON).
    let soft = if cfg!(feature = "softfloat") {
        Some(hardware(Backend::SoftFloat)?)
    } else {
        None
    };
    let bound = native.latency().cycles(9, native.config().params.n_max) + 1;
    let n = hoods.len() as u64;
    let cycle_run = |hw: &Hardware| {
        let mut u = hw.unit();
        move || {
            let mut c = 0;
            for h in hoods {
                u.load_points(h);
                c += black_box(u.run(bound).map(|o| o.cycles.total).unwrap_or(bound));
            }
            c
        }
    };
    let cycle_native = rate(budget, cycle_run(&native));
    let cycle_soft = soft
        .as_ref()
        .map_or(f64::NAN, |hw| rate(budget, cycle_run(hw)));
    // Every edge through `Unit::tick`, as a test bench or a waveform sees them.
    let mut u = native.unit();
    let cycle_native_ticked = rate(budget, || {
        let mut c = 0;
        for h in hoods {
            u.load_points(h);
            u.reset();
            while !u.is_done() && u.cycles().total < bound {
                u.tick();
            }
            c += black_box(u.cycles().total);
        }
        c
    });
    let untimed_run = |hw: &Hardware| {
        let mut m = hw.untimed_model();
        let mut out = m.run_batch(&hoods[..1]);
        out.resize(hoods.len(), out[0]);
        move || {
            m.run_batch_into(hoods, &mut out);
            black_box(&out);
            n
        }
    };
    let untimed_native = rate(budget, untimed_run(&native));
    // The same model one neighbourhood at a time, to show what the lanes add.
    let mut m = native.untimed_model();
    let untimed_native_single = rate(budget, || {
        for h in hoods {
            black_box(m.run(h));
        }
        n
    });
    let untimed_soft = soft
        .as_ref()
        .map_or(f64::NAN, |hw| rate(budget, untimed_run(hw)));
    let d_thr = native.config().params.d_thr;
    let reference = rate(budget, || {
        for h in hoods {
            let p: [[f64; 3]; 9] = h.map(|q| q.map(f64::from));
            black_box(reference_normal(&p, Some(d_thr)));
        }
        n
    });
    let mut m = native.untimed_model();
    let total: u64 = hoods.iter().map(|h| m.run(h).cycles.total).sum();
    let cycles_per_normal = total as f64 / n as f64;
    let mut operations = [0.0; 8];
    for h in hoods {
        for (sum, c) in operations.iter_mut().zip(m.operations(h)) {
            *sum += c as f64 / n as f64;
        }
    }
    // About one measurement's time, shared by the seven kinds.
    #[cfg(feature = "softfloat")]
    let softfloat_ns = softfloat_ns((budget / 7).max(Duration::from_millis(10)));
    #[cfg(not(feature = "softfloat"))]
    let softfloat_ns = [f64::NAN; 8];
    Ok(Figures {
        cycle_native,
        cycle_native_ticked,
        cycle_soft,
        cycle_normals: cycle_native / cycles_per_normal,
        untimed_native,
        untimed_native_single,
        untimed_soft,
        reference,
        cycles_per_normal,
        lanes: native.untimed_model().lanes(),
        operations,
        softfloat_ns,
    })
}

/// `x / y`, NaN (null in JSON) when `y` was not measured.
fn ratio(x: f64, y: f64) -> f64 {
    if y > 0.0 { x / y } else { f64::NAN }
}

impl Figures {
    /// IP-core operations per normal.
    fn operations_per_normal(&self) -> f64 {
        self.operations.iter().sum()
    }

    /// The most normals per second a model whose every operation is one softfloat-wrapper
    /// call could reach: the operations of a normal at SoftFloat's own cost each.
    fn softfloat_ceiling(&self) -> f64 {
        let ns: f64 = self
            .operations
            .iter()
            .zip(self.softfloat_ns)
            .map(|(n, t)| n * t)
            .sum();
        // NaN (null in JSON) when SoftFloat was not measured (no `softfloat` feature).
        if ns > 0.0 { 1e9 / ns } else { f64::NAN }
    }

    /// The figures as JSON (the keys scripts read).
    fn to_json(&self, neighbourhoods: usize, budget: Duration) -> serde_json::Value {
        json!({
            "neighbourhoods": neighbourhoods,
            "cycles_per_normal": self.cycles_per_normal,
            "seconds_per_measurement": budget.as_secs_f64(),
            "threads": 1,
            "cycle_model_cycles_per_s": self.cycle_native,
            "cycle_model_ticked_cycles_per_s": self.cycle_native_ticked,
            "cycle_model_softfloat_cycles_per_s": self.cycle_soft,
            "cycle_model_normals_per_s": self.cycle_normals,
            "untimed_native_normals_per_s": self.untimed_native,
            "untimed_native_one_at_a_time_normals_per_s": self.untimed_native_single,
            "untimed_lanes": self.lanes,
            "untimed_softfloat_normals_per_s": self.untimed_soft,
            "reference_normals_per_s": self.reference,
            "operations_per_normal": self.operations_per_normal(),
            "softfloat_ns_per_operation": OpKind::ALL
                .iter()
                .zip(self.softfloat_ns)
                .map(|(k, t)| (format!("{k:?}"), json!(t)))
                .collect::<serde_json::Map<_, _>>(),
            "untimed_softfloat_ceiling_normals_per_s": self.softfloat_ceiling(),
            "ratios": {
                "untimed_native_over_reference": ratio(self.untimed_native, self.reference),
                "untimed_native_over_cycle_model": ratio(self.untimed_native, self.cycle_normals),
                "untimed_native_over_softfloat": ratio(self.untimed_native, self.untimed_soft),
                "untimed_native_batch_over_one_at_a_time":
                    ratio(self.untimed_native, self.untimed_native_single),
                "cycle_model_native_over_softfloat": ratio(self.cycle_native, self.cycle_soft),
                "cycle_model_batched_over_ticked":
                    ratio(self.cycle_native, self.cycle_native_ticked),
            },
        })
    }

    /// The figures as a table.
    fn print(&self) {
        let rows = [
            ("cycle model, native", self.cycle_native / 1e6, "M cycles/s"),
            (
                "cycle model, native, every edge ticked",
                self.cycle_native_ticked / 1e6,
                "M cycles/s",
            ),
            (
                "cycle model, SoftFloat",
                self.cycle_soft / 1e6,
                "M cycles/s",
            ),
            (
                "cycle model, native",
                self.cycle_normals / 1e3,
                "k normals/s",
            ),
            (
                "untimed model, native (run_batch)",
                self.untimed_native / 1e3,
                "k normals/s",
            ),
            (
                "untimed model, native, one at a time",
                self.untimed_native_single / 1e3,
                "k normals/s",
            ),
            (
                "untimed model, SoftFloat",
                self.untimed_soft / 1e3,
                "k normals/s",
            ),
            (
                "nalgebra f64 reference",
                self.reference / 1e3,
                "k normals/s",
            ),
        ];
        for (name, v, unit) in rows {
            println!("  {name:<40} {v:>10.2} {unit}");
        }
        println!(
            "  untimed native / reference {:.2}, untimed / cycle model {:.1}, native / \
             SoftFloat {:.2} (untimed) {:.2} (cycle)",
            ratio(self.untimed_native, self.reference),
            ratio(self.untimed_native, self.cycle_normals),
            ratio(self.untimed_native, self.untimed_soft),
            ratio(self.cycle_native, self.cycle_soft),
        );
        let ns = |k: OpKind| self.softfloat_ns[k as usize];
        if self.untimed_soft.is_nan() {
            println!(
                "  {:.0} operations per normal; SoftFloat not built (cargo feature `softfloat`)",
                self.operations_per_normal()
            );
            return;
        }
        println!(
            "  {:.0} operations per normal; softfloat-wrapper's own calls take {:.1} ns an \
             add, {:.1} a multiply, {:.1} a divide, {:.1} a square root: at most {:.2} k \
             normals/s through SoftFloat",
            self.operations_per_normal(),
            ns(OpKind::Add),
            ns(OpKind::Mul),
            ns(OpKind::Div),
            ns(OpKind::Sqrt),
            self.softfloat_ceiling() / 1e3,
        );
    }
}

/// Every 100th neighbourhood of a cloud file that the unit runs on.
fn frame_workload(path: &std::path::Path) -> Result<Vec<[[f32; 3]; 9]>, CliError> {
    let cloud = read_cloud(path, &ReadOptions::default())?;
    let n = Neighbourhoods::new(&cloud);
    let hoods: Vec<_> = (0..cloud.points.len())
        .step_by(100)
        .filter_map(|i| n.get(i).ok())
        .collect();
    if hoods.is_empty() {
        return Err(CliError::input(format!(
            "{}: no point of every 100th has a full neighbourhood",
            path.display()
        )));
    }
    Ok(hoods)
}

/// Runs `bench`.
pub fn run(a: Args) -> Result<(), CliError> {
    let total = if a.quick { 1.0 } else { a.seconds };
    let frame = a.frame.as_deref().map(frame_workload).transpose()?;
    // Eight measurements per workload share the time.
    let sets = if frame.is_some() { 2.0 } else { 1.0 };
    let budget = Duration::from_secs_f64(total / 8.0 / sets);
    let hoods = workload();
    let f = measure(&hoods, budget)?;
    let ff = frame.as_ref().map(|h| measure(h, budget)).transpose()?;
    if a.json {
        let mut j = f.to_json(hoods.len(), budget);
        if let (Some(ff), Some(h), Some(p)) = (&ff, &frame, &a.frame) {
            j["frame"] = ff.to_json(h.len(), budget);
            j["frame"]["input"] = json!(p.display().to_string());
        }
        println!("{j:#}");
        return Ok(());
    }
    println!(
        "{} neighbourhoods (529 of the 3.4 surface, 1000 generated), {:.0} cycles each on \
         average, one thread, {:.2} s per figure",
        hoods.len(),
        f.cycles_per_normal,
        budget.as_secs_f64()
    );
    f.print();
    if let (Some(ff), Some(h), Some(p)) = (&ff, &frame, &a.frame) {
        println!(
            "{}: every 100th point, {} neighbourhoods, {:.0} cycles each on average",
            p.display(),
            h.len(),
            ff.cycles_per_normal
        );
        ff.print();
    }
    Ok(())
}
