//! The figures of `docs/speed.md` on the lanes: nanoseconds a normal of
//! `UntimedModel::run_batch_into` (the median and the least of PASSES passes) on the bench's
//! neighbourhoods, or on every 100th neighbourhood of a cloud file, and the least time of
//! `Hardware::new` for the thesis configuration (which chooses the lane kernel).
//!
//! `cargo run --release --example lane_speed -- [PASSES] [CLOUD]`; to compare two builds,
//! run each binary in turn, several times, and compare the least of the medians.

use std::time::Instant;

use normal_rtl::unit::{Config, Hardware};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let passes: usize = args.next().map_or(Ok(50), |s| s.parse())?;
    let hoods = match args.next() {
        None => normal_rtl::generate::bench_workload(),
        Some(path) => {
            let cloud = normal_rtl::io::cloud::read_cloud(
                std::path::Path::new(&path),
                &normal_rtl::io::cloud::ReadOptions::default(),
            )?;
            let n = normal_rtl::cloud::Neighbourhoods::new(&cloud);
            (0..cloud.points.len())
                .step_by(100)
                .filter_map(|i| n.get(i).ok())
                .collect()
        }
    };
    let config = Config::default();
    let mut new = f64::INFINITY;
    for _ in 0..20 {
        let t = Instant::now();
        std::hint::black_box(Hardware::new(&config)?);
        new = new.min(t.elapsed().as_secs_f64());
    }
    let hw = Hardware::new(&config)?;
    let mut m = hw.untimed_model();
    let mut out = m.run_batch(&hoods);
    let mut times: Vec<f64> = (0..passes.max(1))
        .map(|_| {
            let t = Instant::now();
            m.run_batch_into(&hoods, &mut out);
            std::hint::black_box(&out);
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let ns = |s: f64| s / hoods.len() as f64 * 1e9;
    println!(
        "run_batch_into, {} neighbourhoods, {} lanes: median {:.1} ns a normal, least {:.1}",
        hoods.len(),
        m.lanes(),
        ns(times[times.len() / 2]),
        ns(times[0]),
    );
    println!("Hardware::new: least {:.3} ms of 20", new * 1e3);
    Ok(())
}
