//! The two hardware options beyond the thesis, relative ROM coordinates and the data start
//! vector: every model (cycle-accurate, untimed interpreter or generated kernel, batch
//! lanes or their fallback) gives the same bits and cycles, the latency formula predicts
//! the cycles, and the options do what they are for.

use normal_rtl::generate::{Kind, SplitMix64, neighbourhood};
use normal_rtl::reference::{angle_deg, reference_normal};
use normal_rtl::unit::{
    Config, Format, Hardware, Latencies, RomCoordinates, SigmaMode, StartVector, Status, StopRule,
};

fn config(
    format: Format,
    rom: RomCoordinates,
    start: StartVector,
    sigma_mode: SigmaMode,
    stop_rule: StopRule,
) -> Config {
    let mut c = Config::default();
    c.arith.format = format;
    c.params.rom_coordinates = rom;
    c.params.start_vector = start;
    c.params.sigma_mode = sigma_mode;
    c.params.stop_rule = stop_rule;
    if sigma_mode == SigmaMode::Trace {
        c.params.sigma = -0.017;
    }
    c
}

/// Every combination of the options with both shift modes and stop rules, in the three
/// formats: the cycle model, the untimed model one at a time and in a batch agree output
/// for output (bits, k, iterations, status, cycles per phase), and L(k, N) is the count.
#[test]
fn models_agree_under_every_option() {
    let mut rng = SplitMix64(0x0b7);
    let mut configs = 0;
    for format in [Format::Binary32, Format::Binary16, Format::Bfloat16] {
        for rom in [RomCoordinates::Absolute, RomCoordinates::Relative] {
            for start in [StartVector::Fixed, StartVector::Data] {
                for sigma_mode in [SigmaMode::Fixed, SigmaMode::Trace] {
                    for stop_rule in [StopRule::Relative, StopRule::Absolute] {
                        let c = config(format, rom, start, sigma_mode, stop_rule);
                        let hw = Hardware::new(&c).unwrap();
                        let l = hw.latency();
                        let hoods: Vec<_> = (0..60)
                            .map(|i| neighbourhood(Kind::ALL[i % 4], &mut rng).points)
                            .collect();
                        let mut model = hw.untimed_model();
                        let batch = model.run_batch(&hoods);
                        let mut unit = hw.unit();
                        for (h, b) in hoods.iter().zip(&batch) {
                            unit.load_points(h);
                            let cyc = unit.run(4_000_000).unwrap();
                            assert_eq!(cyc, model.run(h), "{c:?} {h:?}");
                            assert_eq!(cyc, *b, "batch, {c:?} {h:?}");
                            assert_eq!(cyc.cycles.total, l.cycles(cyc.k, cyc.iterations));
                        }
                        configs += 1;
                    }
                }
            }
        }
    }
    assert_eq!(configs, 48);
}

/// Arbitrary ROM words (NaNs, infinities, subnormals) under the data start vector.
#[test]
fn models_agree_on_arbitrary_words_with_the_data_start() {
    let mut rng = SplitMix64(3);
    for format in [Format::Binary32, Format::Binary16] {
        let c = config(
            format,
            RomCoordinates::Relative,
            StartVector::Data,
            SigmaMode::Trace,
            StopRule::Relative,
        );
        let hw = Hardware::new(&c).unwrap();
        let mask = if format == Format::Binary32 {
            u32::MAX
        } else {
            0xFFFF
        };
        for _ in 0..300 {
            let roms: [[u32; 9]; 3] =
                std::array::from_fn(|_| std::array::from_fn(|_| rng.next_u64() as u32 & mask));
            let mut u = hw.unit();
            u.load_roms(roms[0], roms[1], roms[2]);
            let out = u.run(hw.latency().cycles(9, 256) + 1).unwrap();
            assert_eq!(out, hw.untimed_model().run_roms(roms));
        }
    }
}

/// The start vector's cost, counted from its states: SV_CLR (1), SV_ABS (abs + 1),
/// SV_ABS_ST (1), SV_CMP (cmp + 1), SV_DECIDE and SV_DECIDE1 or 2 (1 each), and
/// E_START_X, _Y or _Z in place of E_START (1 each): abs + cmp + 6 more cycles, once.
#[test]
fn the_data_start_costs_abs_plus_cmp_plus_six_cycles() {
    for lat in [
        Latencies::default(),
        Latencies {
            abs: 3,
            cmp: 5,
            ..Latencies::default()
        },
    ] {
        let mut fixed = Config {
            latencies: lat.clone(),
            ..Config::default()
        };
        let mut data = fixed.clone();
        data.params.start_vector = StartVector::Data;
        fixed.params.start_vector = StartVector::Fixed;
        let (lf, ld) = (
            Hardware::new(&fixed).unwrap().latency(),
            Hardware::new(&data).unwrap().latency(),
        );
        let extra = u64::from(lat.abs + lat.cmp) + 6;
        assert_eq!(ld.start_vector, extra);
        assert_eq!(lf.start_vector, 0);
        for (k, n) in [(7, 1), (9, 3), (9, 40)] {
            assert_eq!(ld.cycles(k, n), lf.cycles(k, n) + extra);
        }
        // Too few points: no iteration, no start vector.
        assert_eq!(ld.cycles(5, 0), lf.cycles(5, 0));
    }
}

/// EV0 at the first NORM_COMPUTATION is the inverse's column whose diagonal entry has the
/// largest magnitude (the first of equals), read from the registers of the running unit.
#[test]
fn the_data_start_loads_the_column_of_the_largest_diagonal_entry() {
    let c = config(
        Format::Binary32,
        RomCoordinates::Absolute,
        StartVector::Data,
        SigmaMode::Fixed,
        StopRule::Relative,
    );
    let hw = Hardware::new(&c).unwrap();
    let mut rng = SplitMix64(11);
    let mut picked = [0; 3];
    for i in 0..400 {
        let g = neighbourhood(Kind::ALL[i % 2], &mut rng);
        let mut u = hw.unit();
        u.load_points(&g.points);
        u.reset();
        while !u.state_name().starts_with("E_START_") {
            u.tick();
            assert!(!u.is_done(), "no iteration");
        }
        // In E_START_x the multiplexers select the column, on the edge EV0 loads it.
        let mux: Vec<u32> = ["MUX_SV_1", "MUX_EV0_2", "MUX_SV_3"]
            .map(|n| u.component(n).unwrap())
            .into();
        u.tick();
        assert_eq!(u.state_name(), "E_NORM");
        let f = |n: &str| f32::from_bits(u.reg(n).unwrap());
        let m = [
            [f("INV_COVXX"), f("INV_COVXY"), f("INV_COVXZ")],
            [f("INV_COVXY"), f("INV_COVYY"), f("INV_COVYZ")],
            [f("INV_COVXZ"), f("INV_COVYZ"), f("INV_COVZZ")],
        ];
        let d = [m[0][0].abs(), m[1][1].abs(), m[2][2].abs()];
        let j = if d[0] < d[1] {
            if d[1] < d[2] { 2 } else { 1 }
        } else if d[0] < d[2] {
            2
        } else {
            0
        };
        picked[j] += 1;
        let ev0 = [f("EV0_1"), f("EV0_2"), f("EV0_3")];
        assert_eq!(
            ev0.map(f32::to_bits),
            m[j].map(f32::to_bits),
            "{:?}",
            g.points
        );
        assert_eq!(mux, m[j].map(f32::to_bits), "the multiplexers' outputs");
    }
    assert!(
        picked.iter().all(|&p| p > 50),
        "every column is exercised: {picked:?}"
    );
}

/// The case the thesis's start vector misses (tests/unit_degenerate.rs): a normal
/// perpendicular to (1, 1, 1) on a square grid. The data start finds it.
#[test]
fn the_data_start_finds_a_normal_perpendicular_to_one_one_one() {
    let n = [1.0f64 / 2f64.sqrt(), -1.0 / 2f64.sqrt(), 0.0];
    let u = [1.0 / 6f64.sqrt(), 1.0 / 6f64.sqrt(), -2.0 / 6f64.sqrt()];
    let v = [1.0 / 3f64.sqrt(); 3];
    let p: [[f32; 3]; 9] = std::array::from_fn(|i| {
        let (r, c) = ((i / 3) as f64 - 1.0, (i % 3) as f64 - 1.0);
        std::array::from_fn(|a| (0.2 * (r * u[a] + c * v[a])) as f32)
    });
    let mut c = Config::default();
    c.params.start_vector = StartVector::Data;
    let o = Hardware::new(&c).unwrap().untimed(&p);
    assert_eq!(o.status, Status::Ok);
    let ang = angle_deg(o.normal().map(f64::from), n);
    assert!(ang.min(180.0 - ang) < 0.01, "{ang} deg from the normal");
}

/// A flat patch of a Kinect-like frame, 2 to 4 m away with 2 to 8 mm between points: in
/// a 16-bit format the absolute ROM words lose it (binary16: every run singular), the
/// relative ones keep it within a degree of the f64 reference in binary16 and bfloat16.
#[test]
fn relative_coordinates_make_16_bit_formats_work_on_sensor_data() {
    let mut rng = SplitMix64(2024);
    for format in [Format::Binary16, Format::Bfloat16] {
        let mut worst = [0f64; 2];
        let mut singular_absolute = 0;
        for i in 0..300 {
            let n = rng.direction();
            let helper = if n[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let cross = |a: [f64; 3], b: [f64; 3]| {
                [
                    a[1] * b[2] - a[2] * b[1],
                    a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0],
                ]
            };
            let norm = |a: [f64; 3]| {
                let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
                a.map(|x| x / l)
            };
            let t1 = norm(cross(n, helper));
            let t2 = cross(n, t1);
            let centre = [
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(2.0, 4.0),
            ];
            let h = rng.range(0.002, 0.008);
            let pts: [[f32; 3]; 9] = std::array::from_fn(|j| {
                let (r, c) = ((j / 3) as f64 - 1.0, (j % 3) as f64 - 1.0);
                std::array::from_fn(|a| (centre[a] + h * (r * t1[a] + c * t2[a])) as f32)
            });
            let p64: Vec<[f64; 3]> = pts.iter().map(|p| p.map(f64::from)).collect();
            let r = reference_normal(&p64, Some(0.05)).unwrap();
            for (w, rom) in [RomCoordinates::Absolute, RomCoordinates::Relative]
                .into_iter()
                .enumerate()
            {
                let mut c = config(
                    format,
                    rom,
                    StartVector::Data,
                    SigmaMode::Trace,
                    StopRule::Relative,
                );
                c.params.d_thr = 0.05;
                let o = Hardware::new(&c).unwrap().untimed(&pts);
                if rom == RomCoordinates::Absolute {
                    singular_absolute += usize::from(o.status == Status::Singular);
                    continue;
                }
                assert_eq!(o.k, 9, "{format:?} point {i}");
                let a = angle_deg(o.normal().map(f64::from), r.normal);
                worst[w] = worst[w].max(a.min(180.0 - a));
            }
        }
        println!("{format:?}: worst angle, relative {:.3} deg", worst[1]);
        assert!(worst[1] < 1.0, "{format:?}: {worst:?}");
        if format == Format::Binary16 {
            assert_eq!(singular_absolute, 300);
        }
    }
}

/// The constants follow the scale: with the absolute stop rule (delta scaled by 4^-s) and
/// the fixed shift (sigma scaled by 4^s), binary32 relative coordinates give the
/// absolute coordinates' iterations, k and normal (to a few ulp) on the thesis's regions.
#[test]
fn scaled_constants_keep_the_thesis_results() {
    for stop_rule in [StopRule::Relative, StopRule::Absolute] {
        let mut abs = Config::default();
        abs.params.stop_rule = stop_rule;
        let mut rel = abs.clone();
        rel.params.rom_coordinates = RomCoordinates::Relative;
        // d_THR = 0.3 m: 2^5 puts the scaled threshold at 9.6.
        assert_eq!(rel.params.rom_scale(), 5);
        let (ha, hr) = (Hardware::new(&abs).unwrap(), Hardware::new(&rel).unwrap());
        for region in normal_rtl::thesis::regions() {
            let (a, r) = (ha.untimed(&region.points), hr.untimed(&region.points));
            assert_eq!((a.k, a.iterations, a.status), (r.k, r.iterations, r.status));
            let ang = angle_deg(a.normal().map(f64::from), r.normal().map(f64::from));
            assert!(ang < 1e-3, "{stop_rule:?}: {ang}");
        }
    }
}

/// The VCD shows the new blocks: registers, cores, select signals, statuses and states.
#[test]
fn the_waveform_shows_the_start_vector_blocks() {
    let mut c = Config::default();
    c.params.start_vector = StartVector::Data;
    let hw = Hardware::new(&c).unwrap();
    let pts = normal_rtl::thesis::regions()[2].points;
    let (out, vcd) = normal_rtl::trace::trace_neighbourhood(&hw, &pts, Vec::new()).unwrap();
    let text = String::from_utf8(vcd).unwrap();
    for name in [
        "ABS_DIAG1",
        "ABSdiag3_q",
        "CMPdiag12_q",
        "SEL_SV0",
        "SEL_SV1",
        "DIAG2_LT_DIAG3",
        "START_DATA",
    ] {
        assert!(text.contains(name), "{name} missing from the VCD");
    }
    // STATE is the state's number; the translate file GTKWave reads names the new states.
    let states = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/hdl/gen/ne1_states.txt"
    ))
    .unwrap();
    for s in ["SV_ABS", "SV_CMP", "SV_DECIDE2", "E_START_Z"] {
        assert!(states.lines().any(|l| l.ends_with(&format!(" {s}"))), "{s}");
    }
    assert_eq!(out, hw.untimed(&pts));
}
