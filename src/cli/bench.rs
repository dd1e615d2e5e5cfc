//! `normal-rtl bench`: the models' speed side by side, on the same neighbourhoods in one
//! process, with their ratios.

use std::hint::black_box;
use std::time::{Duration, Instant};

use serde_json::json;

use super::CliError;
use crate::arith::Backend;
use crate::generate::{Kind, SplitMix64, neighbourhood};
use crate::reference::reference_normal;
use crate::unit::{Config, Hardware};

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

/// The neighbourhoods every model runs: the 529 inner points of the thesis's 25 x 25
/// surface (3.4), then 250 generated neighbourhoods of each kind (seed 1).
pub fn workload() -> Vec<[[f32; 3]; 9]> {
    let s = crate::thesis::surface();
    let mut hoods = Vec::new();
    for i in 1..24 {
        for j in 1..24 {
            hoods.push(crate::thesis::neighbourhood(&s, 25, i, j));
        }
    }
    let mut rng = SplitMix64(1);
    for n in 0..1000 {
        hoods.push(neighbourhood(Kind::ALL[n % 4], &mut rng).points);
    }
    hoods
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
}

fn measure(hoods: &[[[f32; 3]; 9]], budget: Duration) -> Result<Figures, CliError> {
    let native = hardware(Backend::Native)?;
    let soft = hardware(Backend::SoftFloat)?;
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
    let cycle_soft = rate(budget, cycle_run(&soft));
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
    let untimed_soft = rate(budget, untimed_run(&soft));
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
    })
}

/// Runs `bench`.
pub fn run(a: Args) -> Result<(), CliError> {
    let total = if a.quick { 1.0 } else { a.seconds };
    // Eight measurements share the time.
    let budget = Duration::from_secs_f64(total / 8.0);
    let hoods = workload();
    let f = measure(&hoods, budget)?;
    let ratio = |x: f64, y: f64| if y > 0.0 { x / y } else { 0.0 };
    if a.json {
        let j = json!({
            "neighbourhoods": hoods.len(),
            "cycles_per_normal": f.cycles_per_normal,
            "seconds_per_measurement": budget.as_secs_f64(),
            "threads": 1,
            "cycle_model_cycles_per_s": f.cycle_native,
            "cycle_model_ticked_cycles_per_s": f.cycle_native_ticked,
            "cycle_model_softfloat_cycles_per_s": f.cycle_soft,
            "cycle_model_normals_per_s": f.cycle_normals,
            "untimed_native_normals_per_s": f.untimed_native,
            "untimed_native_one_at_a_time_normals_per_s": f.untimed_native_single,
            "untimed_lanes": hardware(Backend::Native)?.untimed_model().lanes(),
            "untimed_softfloat_normals_per_s": f.untimed_soft,
            "reference_normals_per_s": f.reference,
            "ratios": {
                "untimed_native_over_reference": ratio(f.untimed_native, f.reference),
                "untimed_native_over_cycle_model": ratio(f.untimed_native, f.cycle_normals),
                "untimed_native_over_softfloat": ratio(f.untimed_native, f.untimed_soft),
                "untimed_native_batch_over_one_at_a_time":
                    ratio(f.untimed_native, f.untimed_native_single),
                "cycle_model_native_over_softfloat": ratio(f.cycle_native, f.cycle_soft),
                "cycle_model_batched_over_ticked": ratio(f.cycle_native, f.cycle_native_ticked),
            },
        });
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
    let rows = [
        ("cycle model, native", f.cycle_native / 1e6, "M cycles/s"),
        (
            "cycle model, native, every edge ticked",
            f.cycle_native_ticked / 1e6,
            "M cycles/s",
        ),
        ("cycle model, SoftFloat", f.cycle_soft / 1e6, "M cycles/s"),
        ("cycle model, native", f.cycle_normals / 1e3, "k normals/s"),
        (
            "untimed model, native (run_batch)",
            f.untimed_native / 1e3,
            "k normals/s",
        ),
        (
            "untimed model, native, one at a time",
            f.untimed_native_single / 1e3,
            "k normals/s",
        ),
        (
            "untimed model, SoftFloat",
            f.untimed_soft / 1e3,
            "k normals/s",
        ),
        ("nalgebra f64 reference", f.reference / 1e3, "k normals/s"),
    ];
    for (name, v, unit) in rows {
        println!("  {name:<40} {v:>10.2} {unit}");
    }
    println!(
        "  untimed native / reference {:.2}, untimed / cycle model {:.1}, native / SoftFloat \
         {:.2} (untimed) {:.2} (cycle)",
        ratio(f.untimed_native, f.reference),
        ratio(f.untimed_native, f.cycle_normals),
        ratio(f.untimed_native, f.untimed_soft),
        ratio(f.cycle_native, f.cycle_soft),
    );
    Ok(())
}
