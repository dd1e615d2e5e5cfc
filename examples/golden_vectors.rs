//! The committed test vectors as golden data: read `vectors/expected.json` (what a VHDL
//! test bench compares with) and check that the model reproduces every entry bit for bit:
//! NX, NY, NZ, k, N, status and the cycle count of every phase.
//!
//!     cargo run --release --example golden_vectors

use normal_rtl::unit::{Config, Hardware, Phase};
use serde_json::Value;

fn hex(v: &Value) -> Result<u32, String> {
    let s = v.as_str().ok_or("not a string")?;
    u32::from_str_radix(s.trim_start_matches("0x"), 16).map_err(|e| format!("{s}: {e}"))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/vectors/expected.json");
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(path)?)?;
    // The vectors were generated with the default configuration (see "configuration").
    let hw = Hardware::new(&Config::default())?;
    let vectors = doc["vectors"].as_array().ok_or("no vectors")?;
    let mut checked = 0;
    for v in vectors {
        let name = v["name"].as_str().ok_or("vector without a name")?;
        let rom = |r: &str| -> Result<[u32; 9], String> {
            let words = v["roms"][r].as_array().ok_or(format!("{name}: no {r}"))?;
            let w: Vec<u32> = words.iter().map(hex).collect::<Result<_, _>>()?;
            w.try_into()
                .map_err(|_| format!("{name}: {r} is not nine words"))
        };
        let mut unit = hw.unit();
        unit.load_roms(rom("ROMx")?, rom("ROMy")?, rom("ROMz")?);
        unit.reset();
        let out = unit.run_to_done(1_000_000)?;
        let want: Vec<u32> = v["normal_bits"]
            .as_array()
            .ok_or("no normal_bits")?
            .iter()
            .map(hex)
            .collect::<Result<_, _>>()?;
        assert_eq!(out.normal_bits.to_vec(), want, "{name}: NX, NY, NZ");
        assert_eq!(Some(out.k as u64), v["k"].as_u64(), "{name}: k");
        assert_eq!(
            Some(out.iterations as u64),
            v["iterations"].as_u64(),
            "{name}: N"
        );
        assert_eq!(
            Some(out.status.name()),
            v["status"].as_str(),
            "{name}: status"
        );
        assert_eq!(
            Some(out.cycles.total),
            v["cycles"]["total"].as_u64(),
            "{name}: cycles"
        );
        for p in Phase::ALL {
            assert_eq!(
                Some(out.cycles.phase(p)),
                v["cycles"][p.name()].as_u64(),
                "{name}: cycles of {}",
                p.name()
            );
        }
        println!(
            "{name:<22} {:>6} cycles  k={} N={:<3} {}",
            out.cycles.total,
            out.k,
            out.iterations,
            out.status.name()
        );
        checked += 1;
    }
    assert!(checked > 0, "no vectors in {path}");
    println!(
        "golden_vectors: {checked} of {} vectors reproduced bit for bit",
        vectors.len()
    );
    Ok(())
}
