//! Design changes before a Quartus run: other IP latencies and number formats, with the
//! cycles each costs (measured by the cycle model and predicted by the latency formula)
//! and the angle of the normal to the f64 reference, on the thesis's four regions (5.2).
//!
//!     cargo run --release --example explore_latency

use normal_rtl::reference::angle_deg;
use normal_rtl::unit::{ArithConfig, Config, Format, Hardware, Latencies};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let thesis = Latencies::default();
    let designs: Vec<(&str, Format, Latencies)> = vec![
        ("thesis (4.3.2)", Format::Binary32, thesis.clone()),
        (
            "faster divider",
            Format::Binary32,
            Latencies {
                div: 6,
                ..thesis.clone()
            },
        ),
        (
            "deeper pipelines",
            Format::Binary32,
            Latencies {
                add: 14,
                mul: 18,
                ..thesis.clone()
            },
        ),
        (
            "DIV4_1 alone slower",
            Format::Binary32,
            Latencies {
                overrides: vec![("DIV4_1".into(), 24)],
                ..thesis.clone()
            },
        ),
        ("bfloat16", Format::Bfloat16, thesis.clone()),
        ("binary16", Format::Binary16, thesis.clone()),
    ];
    println!(
        "{:<20} {:>9} {:<18} {:>7} {:>13}  status",
        "design", "format", "region (5.2)", "cycles", "angle (deg)"
    );
    let mut thesis_cycles = 0;
    for (name, format, latencies) in designs {
        let hw = Hardware::new(&Config {
            arith: ArithConfig {
                format,
                ..ArithConfig::default()
            },
            latencies,
            ..Config::default()
        })?;
        for (i, region) in normal_rtl::thesis::regions().iter().enumerate() {
            let mut unit = hw.unit();
            unit.load_points(&region.points);
            unit.reset();
            let out = unit.run_to_done(1_000_000)?;
            // The cycle model and the latency formula agree on every design.
            assert_eq!(out.cycles.total, hw.latency().cycles(out.k, out.iterations));
            let r = hw.reference(&region.points).ok_or("no reference normal")?;
            let angle = angle_deg(out.normal().map(f64::from), r.normal);
            println!(
                "{name:<20} {:>9} {:<18} {:>7} {angle:>13.3e}  {}",
                format!("{format:?}"),
                region.id.chars().take(18).collect::<String>(),
                out.cycles.total,
                out.status.name()
            );
            if name.starts_with("thesis") && i == 0 {
                thesis_cycles = out.cycles.total;
            }
            if name == "faster divider" && i == 0 {
                // Ten fewer cycles per division wait: fewer cycles in all.
                assert!(out.cycles.total < thesis_cycles);
            }
            if format == Format::Binary32 {
                assert!(angle < 0.01, "{name}: binary32 stays on the normal");
            }
        }
    }
    println!("explore_latency: ok");
    Ok(())
}
