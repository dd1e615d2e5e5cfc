//! The table of docs/stream.md: the thesis unit and the streaming unit at three core
//! budgets on the real frame (`data/capture0001.pcd`, `--sigma-mode trace --sigma -0.017
//! --d-thr 0.05`): cycles per pixel, frames per second at 200 MHz, cores, utilisation and
//! storage bits, as Markdown.
//!
//! `cargo run --release --example stream_budgets [-- CLOUD]`

use normal_rtl::cloud::Neighbourhoods;
use normal_rtl::stream::{Drive, Frame, KIND_NAMES, Stream, StreamParams, run_fast};
use normal_rtl::unit::{Config, Hardware, SigmaMode};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "data/capture0001.pcd".into());
    let cloud =
        normal_rtl::io::cloud::read_cloud(std::path::Path::new(&path), &Default::default())?;
    let mut config = Config::default();
    config.params.sigma_mode = SigmaMode::Trace;
    config.params.sigma = -0.017;
    config.params.d_thr = 0.05;
    let hw = Hardware::new(&config)?;
    let pixels = cloud.points.len() as f64;
    let frame = Frame {
        width: cloud.width,
        height: cloud.height,
        points: cloud.points.clone(),
    };
    let cores = |v: [u32; 8]| -> String {
        KIND_NAMES
            .iter()
            .zip(v)
            .map(|(k, n)| format!("{n} {k}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let util = |u: [f64; 8]| -> String {
        KIND_NAMES
            .iter()
            .zip(u)
            .map(|(k, x)| {
                if x < 0.1 {
                    format!("{k} {:.2} %", 100.0 * x)
                } else {
                    format!("{k} {:.0} %", 100.0 * x)
                }
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "| design | cycles per pixel | fps at 200 MHz | FP cores | utilisation | storage bits |"
    );
    println!("|---|---|---|---|---|---|");
    // The thesis unit: one neighbourhood after another, each for its cycle count; its
    // operations counted by kind on the same neighbourhoods.
    let hoods = Neighbourhoods::new(&cloud);
    let mut model = hw.untimed_model();
    let (mut cycles, mut ops) = (0u64, [0u64; 8]);
    for i in 0..cloud.points.len() {
        if let Ok(h) = hoods.get(i) {
            cycles += model.run(&h).cycles.total;
            let o = model.operations(&h);
            for k in 0..8 {
                ops[k] += o[k];
            }
        }
    }
    let s = Stream::new(&hw, &StreamParams::for_frame(cloud.width, cloud.height))?;
    let thesis = s.thesis_cores();
    let u: [f64; 8] =
        std::array::from_fn(|k| ops[k] as f64 / (f64::from(thesis[k]) * cycles as f64));
    println!(
        "| thesis unit | {:.0} | {:.2} | {} | {} | 405,152 (Table 15) |",
        cycles as f64 / pixels,
        200e6 / cycles as f64,
        cores(thesis),
        util(u)
    );
    for (fi, ti) in [(12, 2), (18, 3), (24, 4)] {
        let mut p = StreamParams::for_frame(cloud.width, cloud.height);
        (p.front_ii, p.trip_ii) = (fi, ti);
        let s = Stream::new(&hw, &p)?;
        let r = run_fast(&s, &frame, &mut Drive::full()).report;
        println!(
            "| stream, --front-ii {fi} --trip-ii {ti} | {:.2} | {:.1} | {} | {} | {} |",
            r.cycles_per_pixel(),
            r.fps(200.0),
            cores(r.fp_cores),
            util(r.utilisation()),
            r.buffer.total()
        );
    }
    Ok(())
}
