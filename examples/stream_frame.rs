//! scratch
use std::time::Instant;
use normal_rtl::stream::{Drive, Frame, Stream, StreamParams, StreamUnit, run_fast};
use normal_rtl::unit::{Config, Hardware, SigmaMode};
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let fi: u32 = args.next().map_or(Ok(12), |s| s.parse())?;
    let ti: u32 = args.next().map_or(Ok(2), |s| s.parse())?;
    let clocked = args.next().is_some();
    let cloud = normal_rtl::io::cloud::read_cloud(std::path::Path::new("data/capture0001.pcd"), &Default::default())?;
    let mut c = Config::default();
    c.params.sigma_mode = SigmaMode::Trace; c.params.sigma = -0.017; c.params.d_thr = 0.05;
    let hw = Hardware::new(&c)?;
    let mut p = StreamParams::for_frame(cloud.width, cloud.height);
    p.front_ii = fi; p.trip_ii = ti;
    let s = Stream::new(&hw, &p)?;
    let f = Frame { width: cloud.width, height: cloud.height, points: cloud.points.clone() };
    let t = Instant::now();
    let run = run_fast(&s, &f, &mut Drive::full());
    println!("fast {:.3} s", t.elapsed().as_secs_f64());
    let r = &run.report;
    println!("{}", serde_json::to_string_pretty(&r.to_json(200.0))?);
    if clocked {
        let t = Instant::now();
        let run2 = StreamUnit::run_frame(&s, &f, &mut Drive::full());
        println!("clocked {:.3} s, equal {}", t.elapsed().as_secs_f64(), run2.results == run.results);
    }
    Ok(())
}
