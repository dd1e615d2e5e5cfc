//! The loadable unit (`--rom-ports`): ROMx, ROMy, ROMz written through ROM_WE, ROM_ADDR,
//! ROM_X, ROM_Y, ROM_Z, each run begun by START, in the model and in the emitted VHDL.
//! (GHDL runs the emitted unit on every test vector: hdl/cosim.sh, tb_loadable.vhd.)

use normal_rtl::generate::{Kind, SplitMix64, neighbourhood};
use normal_rtl::unit::{Config, Hardware, Output, Params, ROM_PORTS, Unit};
use normal_rtl::vhdl::emit;

fn loadable() -> Hardware {
    Hardware::new(&Config {
        params: Params {
            rom_ports: true,
            ..Params::default()
        },
        ..Config::default()
    })
    .unwrap()
}

/// Writes nine points through the ROM ports, one address an edge, as a bench does.
fn write_points(u: &mut Unit, pts: &[[f32; 3]; 9]) {
    u.set_port("ROM_WE", 1).unwrap();
    for (a, p) in pts.iter().enumerate() {
        u.set_port("ROM_ADDR", a as u32).unwrap();
        for (port, v) in ["ROM_X", "ROM_Y", "ROM_Z"].into_iter().zip(p) {
            u.set_port(port, v.to_bits()).unwrap();
        }
        u.tick();
    }
    u.set_port("ROM_WE", 0).unwrap();
}

/// One START pulse, then the run to DONE, ticking edge by edge; returns the output and
/// the number of edges after the one that sampled START until DONE read high.
fn start_and_wait(u: &mut Unit) -> (Output, u64) {
    u.set_port("START", 1).unwrap();
    u.tick();
    u.set_port("START", 0).unwrap();
    assert!(
        !u.is_done(),
        "DONE must fall on the edge that samples START"
    );
    let mut edges = 0;
    while !u.is_done() {
        u.tick();
        edges += 1;
        assert!(edges < 100_000, "no DONE");
    }
    (u.output(), edges)
}

/// Thesis 5.3: the centroid is registered on the 104th clock edge, counted here from the
/// edge that samples START; every region's result and cycle count are the generics
/// unit's.
#[test]
fn the_thesis_regions_through_the_rom_ports() {
    let hw = loadable();
    let plain = Hardware::new(&Config::default()).unwrap();
    let mut u = hw.unit();
    u.reset();
    assert_eq!(u.state_name(), "IDLE");
    for r in normal_rtl::thesis::regions() {
        write_points(&mut u, &r.points);
        u.set_port("START", 1).unwrap();
        u.tick();
        u.set_port("START", 0).unwrap();
        for _ in 0..104 {
            u.tick();
        }
        let xc = f32::from_bits(u.reg("XC").unwrap());
        let mean = r.points.iter().map(|p| f64::from(p[0])).sum::<f64>() / 9.0;
        assert!((f64::from(xc) - mean).abs() < 1e-6, "{}: XC = {xc}", r.id);
        let out = u.run_to_done(100_000).unwrap();
        let mut fresh = plain.unit();
        fresh.load_points(&r.points);
        assert_eq!(out, fresh.run(100_000).unwrap(), "{}", r.id);
        assert_eq!(out, plain.untimed(&r.points), "{}", r.id);
        assert_eq!(
            out.cycles.total,
            plain.latency().cycles(out.k, out.iterations),
            "{}",
            r.id
        );
    }
}

/// 240 generated neighbourhoods (planes, noisy planes, outliers, step edges) and a few
/// degenerate ones, one after another on one unit without RESET: each result, and the
/// edge DONE rises on counted from START, is a fresh generics unit's; the previous
/// results hold while the next neighbourhood is written.
#[test]
fn neighbourhood_after_neighbourhood_without_reset() {
    let hw = loadable();
    let plain = Hardware::new(&Config::default()).unwrap();
    let mut rng = SplitMix64::with_stream(24, 0);
    let mut all: Vec<[[f32; 3]; 9]> = (0..240)
        .map(|i| neighbourhood(Kind::ALL[i % 4], &mut rng).points)
        .collect();
    all.push([[1.0, 2.0, 3.0]; 9]); // coincident: singular
    all.push([[0.0; 3]; 9]);
    let mut line = [[0f32; 3]; 9];
    for (i, p) in line.iter_mut().enumerate() {
        *p = [i as f32 * 0.05, 0.0, 0.5]; // collinear
    }
    all.push(line);
    let mut far = line;
    far[0] = [f32::NAN, 0.0, 0.0];
    all.push(far);
    let mut u = hw.unit();
    u.reset();
    let mut previous: Option<Output> = None;
    for pts in &all {
        u.set_port("ROM_WE", 1).unwrap();
        for (a, p) in pts.iter().enumerate() {
            u.set_port("ROM_ADDR", a as u32).unwrap();
            for (port, v) in ["ROM_X", "ROM_Y", "ROM_Z"].into_iter().zip(p) {
                u.set_port(port, v.to_bits()).unwrap();
            }
            u.tick();
            if let Some(prev) = &previous {
                assert!(u.is_done(), "DONE holds while the next is written");
                assert_eq!(u.normal_bits(), prev.normal_bits);
            }
        }
        u.set_port("ROM_WE", 0).unwrap();
        let (out, edges) = start_and_wait(&mut u);
        let mut fresh = plain.unit();
        fresh.load_points(pts);
        let want = fresh.run(200_000).unwrap();
        assert_eq!(out, want, "{pts:?}");
        assert_eq!(edges, want.cycles.total, "{pts:?}");
        previous = Some(out);
    }
}

/// Unit::run on the loadable unit pulses START itself; run_to_done in IDLE waits for it.
#[test]
fn run_pulses_start_and_idle_waits_for_it() {
    let hw = loadable();
    let pts = normal_rtl::thesis::regions()[1].points;
    let mut u = hw.unit();
    u.load_points(&pts);
    assert_eq!(u.run(100_000).unwrap(), hw.untimed(&pts));
    let mut idle = hw.unit();
    idle.load_points(&pts);
    idle.reset();
    let e = idle.run_to_done(50).unwrap_err();
    assert_eq!(idle.state_name(), "IDLE");
    assert_eq!(e.cycles, 0, "nothing counts before START");
}

/// A write to addresses 9..15 changes no word (they read as zero and hold nothing), and a
/// word written after a run's reads does not change that run.
#[test]
fn addresses_past_eight_write_nothing() {
    let hw = loadable();
    let mut u = hw.unit();
    u.reset();
    let pts = normal_rtl::thesis::regions()[0].points;
    write_points(&mut u, &pts);
    u.set_port("ROM_WE", 1).unwrap();
    u.set_port("ROM_X", 0x4120_0000).unwrap();
    for a in 9..16 {
        u.set_port("ROM_ADDR", a).unwrap();
        u.tick();
    }
    u.set_port("ROM_WE", 0).unwrap();
    let (out, _) = start_and_wait(&mut u);
    assert_eq!(out, hw.untimed(&pts));
}

#[test]
fn bad_ports_are_named() {
    let hw = loadable();
    let mut u = hw.unit();
    let e = u.set_port("ROM_ADR", 1).unwrap_err().to_string();
    assert!(e.contains("no input port named ROM_ADR"), "{e}");
    assert!(e.contains("ROM_ADDR"), "{e}");
    let e = u.set_port("ROM_ADDR", 16).unwrap_err().to_string();
    assert_eq!(e, "ROM_ADDR is 4 bits wide; 16 does not fit");
    let e = u.set_port("START", 2).unwrap_err().to_string();
    assert_eq!(e, "START is 1 bits wide; 2 does not fit");
    let mut plain = Unit::new(&Config::default()).unwrap();
    let e = plain.set_port("START", 1).unwrap_err().to_string();
    assert!(e.contains("--rom-ports"), "{e}");
    assert_eq!(
        ROM_PORTS.map(|p| p.0),
        ["START", "ROM_WE", "ROM_ADDR", "ROM_X", "ROM_Y", "ROM_Z"]
    );
    assert_eq!(u.port("ROM_ADDR"), Ok(0));
    assert!(
        u.signal("START").is_ok(),
        "START is a status of the loadable unit"
    );
}

/// The emitted top entity has the ports and no generics; the controller resets to
/// IDLE; the ROMs are ROM9_PORTS instances under their thesis names; there is no
/// synthesis top (it would fix ROM contents).
#[test]
fn the_emitted_loadable_unit_has_the_ports() {
    let files = emit(&loadable()).unwrap();
    let get = |n: &str| {
        files
            .iter()
            .find(|f| f.path == n)
            .map(|f| f.contents.clone())
            .unwrap_or_else(|| panic!("no {n}"))
    };
    let top = get("normal_estimation.vhd");
    let entity = &top[top.find("entity normal_estimation is").unwrap()..];
    let entity = &entity[..entity.find("end entity").unwrap()];
    assert!(!entity.contains("generic"), "{entity}");
    for port in [
        "ROM_WE   : in  std_logic;",
        "ROM_ADDR : in  std_logic_vector(3 downto 0);",
        "ROM_X    : in  std_logic_vector(31 downto 0);",
        "ROM_Y    : in  std_logic_vector(31 downto 0);",
        "ROM_Z    : in  std_logic_vector(31 downto 0);",
        "START    : in  std_logic",
        "DONE     : out std_logic;",
    ] {
        assert!(entity.contains(port), "{port} missing from\n{entity}");
    }
    let ctl = get("ne1_controller.vhd");
    assert!(ctl.contains("if RESET = '1' then\n      CURRENT_STATE <= ST_IDLE;"));
    let dp = get("ne1_datapath.vhd");
    for rom in ["ROMx", "ROMy", "ROMz"] {
        assert!(
            dp.contains(&format!("  {rom} : entity work.ROM9_PORTS")),
            "{rom}"
        );
    }
    assert!(files.iter().all(|f| f.path != "synth_top.vhd"));
    // The generics unit is unchanged: no ROM port, no IDLE.
    let plain = emit(&Hardware::new(&Config::default()).unwrap()).unwrap();
    let top = &plain
        .iter()
        .find(|f| f.path == "normal_estimation.vhd")
        .unwrap()
        .contents;
    assert!(!top.contains("ROM_WE") && top.contains("ROMx : ROM_ARRAY"));
}

/// The vectors of the loadable unit: the same ROM words and expected results and cycles as
/// the generics unit's (the cycles counted from START), the package saying how to write
/// them through the ports.
#[test]
fn the_vectors_of_the_loadable_unit() {
    use normal_rtl::vectors::{generate, vector_set};
    let set = vector_set();
    let get = |hw: &Hardware, name: &str| {
        generate(hw, &set)
            .into_iter()
            .find(|f| f.path == name)
            .map(|f| f.contents)
            .unwrap_or_else(|| panic!("no {name}"))
    };
    let plain = Hardware::new(&Config::default()).unwrap();
    let hw = loadable();
    assert_eq!(get(&hw, "expected.csv"), get(&plain, "expected.csv"));
    let pkg = get(&hw, "rom_vectors.vhd");
    assert!(pkg.contains("ROM_X <= X_ROMS(i)(a)"), "{}", &pkg[..2000]);
    assert!(pkg.contains("--rom-ports"), "the header names the option");
    assert!(!get(&plain, "rom_vectors.vhd").contains("ROM_WE"));
}

/// `trace --rom-ports` drives the ports as hdl/tb_loadable.vhd does (nine writes on edges 1
/// to 9, START for edge 10), so its waveform ends with DONE on edge cycles + 10
/// (hdl/cosim.sh compares it with GHDL's).
#[test]
fn the_loadable_units_trace_writes_the_roms_first() {
    let hw = loadable();
    let pts = normal_rtl::thesis::regions()[0].points;
    let (out, vcd) = normal_rtl::trace::trace_neighbourhood(&hw, &pts, Vec::new()).unwrap();
    assert_eq!(out, hw.untimed(&pts));
    let vcd = String::from_utf8(vcd).unwrap();
    // 100 ps timescale: edge n at n * 50.
    let last = vcd
        .lines()
        .filter_map(|l| l.strip_prefix('#')?.parse::<u64>().ok())
        .max()
        .unwrap();
    assert_eq!(last, (out.cycles.total + 10) * 50);
}
