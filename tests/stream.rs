//! The streaming unit (docs/stream.md): its derived dataflow against the thesis unit's
//! untimed model, its clocked model against its fast model under random gaps and
//! backpressure, every pixel against `Hardware::untimed`, and the schedule's promises.

use normal_rtl::arith::Format;
use normal_rtl::generate::{Kind, SplitMix64, neighbourhood, other_latencies};
use normal_rtl::stream::{
    Drive, Frame, PixelResult, Stream, StreamParams, StreamRun, StreamStatus, StreamUnit, run_fast,
};
use normal_rtl::unit::{
    Config, Hardware, Output, RomCoordinates, SigmaMode, StartVector, StopRule,
};

/// Configurations that change the program's structure or its numbers: every unit option.
fn configs() -> Vec<(&'static str, Config)> {
    let mut v = vec![("thesis", Config::default())];
    let mut c = Config::default();
    c.params.sigma_mode = SigmaMode::Trace;
    c.params.sigma = -0.017;
    c.params.d_thr = 0.05;
    v.push(("trace shift, d_THR 0.05", c));
    let mut c = Config::default();
    c.params.stop_rule = StopRule::Absolute;
    v.push(("absolute stop rule", c));
    let mut c = Config::default();
    c.params.start_vector = StartVector::Data;
    c.params.rom_coordinates = RomCoordinates::Relative;
    v.push(("data start vector, relative ROMs", c));
    let mut c = Config::default();
    c.params.n_max = 1;
    v.push(("N_MAX 1", c));
    let mut c = Config::default();
    c.params.n_max = 3;
    c.params.delta = 1e-7;
    v.push(("N_MAX 3, delta 1e-7", c));
    let c = Config {
        latencies: other_latencies(),
        ..Config::default()
    };
    v.push(("other latencies", c));
    let mut c = Config::default();
    c.arith.format = Format::Binary16;
    c.params.rom_coordinates = RomCoordinates::Relative;
    v.push(("binary16, relative ROMs", c));
    let mut c = Config::default();
    c.arith.format = Format::Binary16;
    v.push(("binary16, absolute ROMs", c));
    v
}

/// Neighbourhoods of every generated kind, a few degenerate ones among them.
fn hoods(seed: u64, n: usize) -> Vec<[[f32; 3]; 9]> {
    let mut rng = SplitMix64(seed);
    let mut v: Vec<_> = (0..n)
        .map(|i| neighbourhood(Kind::ALL[i % 4], &mut rng).points)
        .collect();
    v.push([[0.5; 3]; 9]); // one point nine times: a singular covariance
    let mut line = [[0.0f32; 3]; 9];
    for (i, p) in line.iter_mut().enumerate() {
        *p = [0.1 * i as f32, 0.0, 1.0]; // collinear
    }
    v.push(line);
    v
}

/// The derivation is exact: evaluating the dataflow (front, then trips until DONE) gives
/// the untimed model's output, normal bits, k, iterations and status (read off N_CNT, the
/// determinant and the last stop decision), on every option, and its trips are the
/// iterations after the front's.
#[test]
fn the_dataflow_gives_the_thesis_units_outputs() {
    for (name, cfg) in configs() {
        let hw = Hardware::new(&cfg).unwrap();
        let s = Stream::new(&hw, &StreamParams::for_frame(8, 8)).unwrap();
        let n0 = s.dataflow.n_at_first_trip;
        for (i, h) in hoods(7, 600).iter().enumerate() {
            let o = hw.untimed(h);
            let (got, trips) = s.evaluate(&hw.rom_words(h));
            assert_eq!(
                (got.normal_bits, got.k, got.iterations, got.status),
                (o.normal_bits, o.k, o.iterations, o.status),
                "{name}, neighbourhood {i}"
            );
            assert_eq!(
                trips,
                o.iterations.saturating_sub(1 + n0),
                "{name}, neighbourhood {i}: trips"
            );
        }
    }
}

/// A frame with planes, noise, a step, outliers and one NaN pixel.
fn frame(w: usize, h: usize, seed: u64) -> Frame {
    let mut rng = SplitMix64(seed);
    let mut f = Frame::from_fn(w, h, |r, c| {
        let (x, y) = (c as f32 * 0.1, r as f32 * 0.1);
        let z = if c > w / 2 {
            1.0 + 0.2 * x
        } else {
            1.0 + 0.05 * y
        };
        [x, y, z]
    });
    for p in f.points.iter_mut() {
        let n = (rng.next_u32() % 1000) as f32 * 1e-6;
        p[2] += n;
        if rng.next_u32().is_multiple_of(23) {
            p[2] += 0.8; // an outlier
        }
    }
    f.points[w + 2] = [f32::NAN, 0.0, 1.0];
    // Finite in binary32, infinite in binary16.
    if let Some(p) = f.points.get_mut(3 * w + w / 2) {
        *p = [0.3, 0.3, 70000.0];
    }
    f
}

/// Every pixel against the thesis unit, and the run's timing against what the untimed
/// model's iterations imply, independently of the controller the two models share.
fn check_against_unit(hw: &Hardware, s: &Stream, f: &Frame, run: &StreamRun) {
    let (w, h) = (f.width, f.height);
    let format = hw.arith().config().format;
    let (mut computed, mut trips) = (0, 0u64);
    let n0 = s.dataflow.n_at_first_trip;
    for (q, r) in run.results.iter().enumerate() {
        let (row, col) = (q / w, q % w);
        assert_eq!(r.user, q == 0, "TUSER of pixel {q}");
        assert_eq!(r.last, col == w - 1, "TLAST of pixel {q}");
        let zeros = (r.normal_bits, r.k, r.n_iter);
        if row == 0 || col == 0 || row == h - 1 || col == w - 1 {
            assert_eq!(
                (r.status, zeros),
                (StreamStatus::Border, ([0; 3], 0, 0)),
                "{q}"
            );
            continue;
        }
        let hood = f.neighbourhood(row, col);
        let roms = hw.rom_words(&hood);
        let finite = roms
            .iter()
            .flatten()
            .all(|&x| normal_rtl::arith::to_f64(format, x).is_finite());
        if !finite {
            assert_eq!(
                (r.status, zeros),
                (StreamStatus::NonFinite, ([0; 3], 0, 0)),
                "{q}"
            );
            continue;
        }
        let o: Output = hw.untimed(&hood);
        assert_eq!(
            (r.normal_bits, r.k, r.n_iter, r.status),
            (o.normal_bits, o.k, o.iterations, StreamStatus::of(o.status)),
            "pixel ({row}, {col})"
        );
        // Its window was complete when the pixel below and right of it entered; its result
        // cannot leave before the front is through.
        let formed = run.accepted[q + w + 1];
        assert!(
            r.cycle > formed + u64::from(s.schedule.front.latency),
            "pixel {q} left on edge {} before its front ended",
            r.cycle
        );
        computed += 1;
        trips += u64::from(o.iterations.saturating_sub(1 + n0));
    }
    assert!(computed > 0);
    assert_eq!(
        run.report.front_jobs, computed,
        "every finite interior pixel, once"
    );
    assert_eq!(
        run.report.trips, trips,
        "the trips the untimed iterations imply"
    );
    for p in run.results.windows(2) {
        assert!(
            p[0].cycle < p[1].cycle,
            "results leave one per edge, in order"
        );
    }
    for p in run.accepted.windows(2) {
        assert!(p[0] < p[1], "pixels enter one per edge, in order");
    }
}

/// The clocked model, every operation on its core, and the fast model give the same
/// results on the same edges, pixels accepted on the same edges, and the same report,
/// under random input gaps and output backpressure; both equal the thesis unit's untimed
/// model on every interior finite pixel (issue: "Results").
#[test]
fn clocked_and_fast_agree_under_random_gaps_and_backpressure() {
    for (name, cfg) in configs() {
        let hw = Hardware::new(&cfg).unwrap();
        let f = frame(11, 8, 3);
        let mut p = StreamParams::for_frame(11, 8);
        // Small buffers, so that every one of them fills.
        p.rob = 24;
        p.queue = 3;
        p.job_fifo = 1;
        let s = Stream::new(&hw, &p).unwrap();
        for (seed, gap, stall) in [(1, 0.0, 0.0), (2, 0.4, 0.3), (3, 0.1, 0.8)] {
            let a = StreamUnit::run_frame(&s, &f, &mut Drive::random(seed, gap, stall));
            let b = run_fast(&s, &f, &mut Drive::random(seed, gap, stall));
            assert_eq!(a.results, b.results, "{name}, seed {seed}");
            assert_eq!(a.accepted, b.accepted, "{name}, seed {seed}");
            assert_eq!(a.report, b.report, "{name}, seed {seed}");
            check_against_unit(&hw, &s, &f, &a);
            if stall > 0.5 {
                assert!(a.report.out_stall > 0 && a.report.in_stall > 0, "{name}");
            }
        }
    }
}

/// The thesis's 25 x 25 surface (5.1) streams to the thesis unit's normals.
#[test]
fn the_thesis_surface_streams_to_the_units_normals() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let pts = normal_rtl::thesis::surface();
    let f = Frame {
        width: 25,
        height: 25,
        points: pts,
    };
    let s = Stream::new(&hw, &StreamParams::for_frame(25, 25)).unwrap();
    let run = StreamUnit::run_frame(&s, &f, &mut Drive::full());
    check_against_unit(&hw, &s, &f, &run);
    assert_eq!(run.results, run_fast(&s, &f, &mut Drive::full()).results);
}

/// M_TDATA's fields sit where the interface table puts them.
#[test]
fn tdata_packs_the_fields_of_the_interface_table() {
    let r = PixelResult {
        normal_bits: [0x3F80_0000, 0xBF00_0000, 0x1234_5678],
        k: 9,
        n_iter: 300,
        status: StreamStatus::Singular,
        cycle: 0,
        user: false,
        last: false,
    };
    let d = r.tdata();
    let bits = |lo: u32, hi: u32| -> u32 {
        let word = u128::from(d[0])
            | u128::from(d[1]) << 32
            | u128::from(d[2]) << 64
            | u128::from(d[3]) << 96;
        ((word >> lo) & ((1u128 << (hi - lo + 1)) - 1)) as u32
    };
    assert_eq!(bits(0, 31), 0x3F80_0000);
    assert_eq!(bits(32, 63), 0xBF00_0000);
    assert_eq!(bits(64, 95), 0x1234_5678);
    assert_eq!(bits(96, 99), 9);
    assert_eq!(bits(100, 108), 300);
    assert_eq!(bits(109, 111), 5);
    assert_eq!(bits(112, 127), 0);
}

/// The schedule never gives one core two operations on one edge, in either region or
/// between them, and never issues an operation before its operands are there.
#[test]
fn the_schedule_never_overbooks_a_core_nor_reads_early() {
    for (name, cfg) in configs() {
        let hw = Hardware::new(&cfg).unwrap();
        for (fi, ti) in [(12, 2), (18, 3), (8, 4), (30, 1)] {
            let mut p = StreamParams::for_frame(8, 8);
            (p.front_ii, p.trip_ii) = (fi, ti);
            let s = Stream::new(&hw, &p).unwrap();
            let sc = &s.schedule;
            let mut used = vec![vec![false; fi as usize]; sc.cores.len()];
            let mut mark = |core: u16, r: u32, what: &str| {
                let u = &mut used[core as usize][r as usize];
                assert!(
                    !*u,
                    "{name}, {fi}/{ti}: core {core} twice at residue {r} ({what})"
                );
                *u = true;
            };
            if let Some(t) = &sc.trip {
                for o in &t.ops {
                    for j in 0..fi / ti {
                        mark(o.core, (o.at % ti) + j * ti, "trip");
                    }
                }
            }
            for o in &sc.front.ops {
                mark(o.core, o.at % fi, "front");
            }
            let regions = [(&s.dataflow.front, &sc.front)]
                .into_iter()
                .chain(s.dataflow.trip.as_ref().zip(sc.trip.as_ref()));
            for (region, rs) in regions {
                for o in &rs.ops {
                    let node = region.graph.nodes[o.node as usize];
                    for i in node.inputs() {
                        assert!(rs.ready[i as usize] <= o.at, "{name}: operand after issue");
                    }
                    let kind = sc.cores[o.core as usize];
                    assert!(
                        matches!(node, normal_rtl::stream::derive::Node::Core(k, ..) if k == kind),
                        "{name}: an operation on a core of another kind"
                    );
                }
            }
        }
    }
}

/// Too few cores for the intervals is refused with the count it needs.
#[test]
fn too_few_cores_is_refused_with_the_count_needed() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut p = StreamParams::for_frame(8, 8);
    p.cores = Some([1, 1, 1, 1, 1, 1, 1, 1]);
    let e = Stream::new(&hw, &p).unwrap_err().to_string();
    assert!(e.contains("add core(s) cannot take"), "{e}");
    assert!(e.contains("it needs"), "{e}");
    p.cores = None;
    p.trip_ii = 5;
    let e = Stream::new(&hw, &p).unwrap_err().to_string();
    assert!(e.contains("divide"), "{e}");
}

/// The clocked model's blocks answer to their names, and a misspelt one to the nearest.
#[test]
fn the_clocked_model_reads_by_name() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let s = Stream::new(&hw, &StreamParams::for_frame(5, 4)).unwrap();
    let mut u = StreamUnit::new(&s);
    let names = u.names();
    for n in [
        "S_TVALID",
        "M_TDATA",
        "EN_ADD1",
        "ADD1_q",
        "LE1_q",
        "SLOTS_BUSY",
    ] {
        assert!(names.iter().any(|x| x.name == n), "{n}");
        u.value(n).unwrap();
    }
    u.s_tvalid = true;
    for i in 0..3 {
        u.s_tdata = [i as f32, 0.0, 1.0].map(f32::to_bits);
        u.tick();
    }
    assert_eq!(u.value("IN_CNT").unwrap(), 3);
    let e = u.value("EN_ADD").unwrap_err().to_string();
    assert!(e.contains("EN_ADD1"), "{e}");
}

/// While M_TVALID is high and M_TREADY low, M_TDATA, M_TUSER and M_TLAST hold (UG934),
/// and every result is handed over exactly once.
#[test]
fn a_stalled_result_holds_until_it_is_taken() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let f = frame(9, 7, 5);
    let s = Stream::new(&hw, &StreamParams::for_frame(9, 7)).unwrap();
    let mut u = StreamUnit::new(&s);
    let mut rng = SplitMix64(11);
    let mut held: Option<u128> = None;
    let mut taken = 0usize;
    while !u.finished() {
        let p = u.value("IN_CNT").unwrap() as usize;
        u.s_tvalid = p < f.points.len();
        if u.s_tvalid {
            u.s_tdata = f.points[p].map(f32::to_bits);
        }
        u.m_tready = rng.next_u32().is_multiple_of(3);
        let valid = u.signal("M_TVALID").unwrap();
        let data = u.value("M_TDATA").unwrap() | u.value("M_TLAST").unwrap() << 127;
        if let Some(h) = held {
            assert!(valid, "a result offered is not withdrawn");
            assert_eq!(h, data, "edge {}: the offered result changed", u.cycle());
        }
        let out = u.tick();
        assert_eq!(out.is_some(), valid && u.m_tready);
        taken += usize::from(out.is_some());
        held = (valid && !u.m_tready).then_some(data);
        assert!(u.cycle() < 1_000_000, "the frame ends");
    }
    assert_eq!(taken, f.points.len());
    u.reset();
    assert_eq!((u.cycle(), u.value("IN_CNT").unwrap()), (0, 0));
}

/// Tiny frames, buffers of one place and frames of NaN neither lose nor duplicate a pixel,
/// and the models agree on them.
#[test]
fn tiny_frames_and_buffers_lose_nothing() {
    for (name, cfg) in configs().into_iter().take(5) {
        let hw = Hardware::new(&cfg).unwrap();
        for (w, h) in [
            (1, 1),
            (1, 5),
            (5, 1),
            (2, 2),
            (3, 3),
            (3, 4),
            (4, 3),
            (7, 2),
            (6, 6),
        ] {
            for nan in [false, true] {
                let mut f = frame(w.max(3), h.max(3), 9);
                f = Frame::from_fn(w, h, |r, c| f.points[r * f.width + c]);
                if nan {
                    f.points.iter_mut().for_each(|p| p[0] = f32::NAN);
                }
                let mut p = StreamParams::for_frame(w, h);
                (p.rob, p.queue, p.job_fifo) = (1, 1, 1);
                let s = Stream::new(&hw, &p).unwrap();
                let a = StreamUnit::run_frame(&s, &f, &mut Drive::random(4, 0.5, 0.5));
                let b = run_fast(&s, &f, &mut Drive::random(4, 0.5, 0.5));
                assert_eq!(a.results, b.results, "{name} {w} x {h}");
                assert_eq!(a.results.len(), w * h);
                if w >= 3 && h >= 3 {
                    check_against_unit_loose(&hw, &f, &a);
                }
            }
        }
    }
}

/// [`check_against_unit`]'s pixel checks without its timing (a frame may compute nothing).
fn check_against_unit_loose(hw: &Hardware, f: &Frame, run: &StreamRun) {
    let w = f.width;
    for (q, r) in run.results.iter().enumerate() {
        let (row, col) = (q / w, q % w);
        if row == 0 || col == 0 || row + 1 == f.height || col + 1 == w {
            assert_eq!(r.status, StreamStatus::Border);
            continue;
        }
        let hood = f.neighbourhood(row, col);
        if hood.iter().flatten().any(|v| !v.is_finite()) {
            assert_eq!(r.status, StreamStatus::NonFinite);
        } else {
            assert_eq!(r.normal_bits, hw.untimed(&hood).normal_bits);
        }
    }
}
