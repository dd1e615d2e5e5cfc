//! A test bench written against the public API, as one would write it beside a VHDL one:
//! drive `Unit` clock by clock on thesis region 1 (5.2.1), print and assert thesis-named
//! signals at given edges, run to DONE and check the result against the f64 reference.
//!
//!     cargo run --release --example testbench

use normal_rtl::reference::angle_deg;
use normal_rtl::unit::{Config, Hardware, Phase, Status};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let hw = Hardware::new(&Config::default())?;
    let pts = normal_rtl::thesis::regions()[0].points;
    let mut unit = hw.unit();
    unit.load_points(&pts); // ROMx, ROMy, ROMz
    unit.reset();

    // Edge 1: S0 has cleared the registers and the first fetch is under way.
    unit.tick();
    println!(
        "edge   1: state {:<12} I_CNT {}",
        unit.state_name(),
        unit.counter("I_CNT")?
    );

    // The adders count their latency with OP1_CNT while EN_ADDER1 is high (4.3.3.1).
    let mut op1 = Vec::new();
    while unit.cycles().total < 103 {
        unit.tick();
        if unit.signal("EN_ADDER1")? && op1.len() < 8 {
            op1.push(unit.counter("OP1_CNT")?);
        }
    }
    println!("OP1_CNT under EN_ADDER1: {op1:?}");
    assert_eq!(op1, (0..8).collect::<Vec<u32>>(), "OP1_CNT counts 0..7");

    // Thesis 5.3: "104 clock cycles to return the first result about the centroid".
    assert_eq!(unit.reg("XC")?, 0, "XC is still clear before edge 104");
    unit.tick();
    let xc = f32::from_bits(unit.reg("XC")?);
    println!(
        "edge 104: state {:<12} XC = {:#010x} ({xc})",
        unit.state_name(),
        unit.reg("XC")?
    );
    let mean_x = pts.iter().map(|p| p[0]).sum::<f32>() / 9.0;
    assert!(
        (xc - mean_x).abs() < 1e-6,
        "XC is the mean of the x coordinates"
    );

    // A misspelt name is an error that names the nearest ones.
    if let Err(e) = unit.reg("XCC") {
        println!("reg(\"XCC\"): {e}");
    }

    let out = unit.run_to_done(100_000)?;
    println!(
        "DONE after {} cycles ({} in the centroid): k = {}, N = {}, status {}",
        out.cycles.total,
        out.cycles.phase(Phase::Centroid),
        out.k,
        out.iterations,
        out.status.name()
    );
    assert_eq!(out.status, Status::Ok);
    assert_eq!(out.cycles.total, hw.latency().cycles(out.k, out.iterations));

    let r = hw.reference(&pts).ok_or("the reference has no normal")?;
    let angle = angle_deg(out.normal().map(f64::from), r.normal);
    println!(
        "normal {:?}, f64 reference {:?}: {angle:.2e} degrees apart",
        out.normal(),
        r.normal
    );
    assert!(angle < 0.01);
    assert_eq!(
        hw.untimed(&pts),
        out,
        "the untimed model gives the same bits and cycles"
    );
    println!("testbench: ok");
    Ok(())
}
