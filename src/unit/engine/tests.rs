//! Tests of the engine: batched visits against edge-by-edge ticking, the compiled
//! program against the state interpreter, the inlined arithmetic against `Arith::op`.

use super::*;
use crate::arith::{Arith, Binary32Intel, OpKind};
use crate::blocks::Rom9;
use crate::generate::{Kind, SplitMix64, neighbourhood};
use crate::unit::{Config, Hardware};

/// Runs `step_untimed` from S0 to DONE; returns the cycles per phase.
fn interpret(m: &mut Machine) -> [u64; 8] {
    m.state = 0;
    let mut c = [0u64; 8];
    while !m.is_done() {
        let p = m.phase() as usize;
        c[p] += m.step_untimed();
    }
    c
}

fn compare(hw: &Hardware, roms: [[u32; 9]; 3], prog: &Program, s: &mut UntimedState) {
    let st = hw.statics();
    let mut m = Machine::new(st.clone());
    m.untimed = true;
    for c in &mut m.children {
        c.untimed = true;
    }
    m.roms = roms.map(Rom9::new);
    let ci = interpret(&mut m);
    prog.set_roms(s, &roms);
    let cp = prog.run(s);
    let d = &st.design;
    for (i, r) in m.regs.iter().enumerate() {
        assert_eq!(prog.reg(s, i as u16), r.q(), "register {}", d.regs[i].name);
    }
    for (i, c) in m.counters.iter().enumerate() {
        assert_eq!(prog.counter(s, i as u16), c.q(), "{}", d.counters[i].name);
    }
    assert_eq!(cp, ci, "cycles per phase");
}

/// Ticks until DONE, one edge at a time.
fn tick_to_done(u: &mut crate::unit::Unit) -> crate::unit::Output {
    u.reset();
    while !u.is_done() {
        u.tick();
    }
    u.output()
}

/// Running with repeated wait edges batched (`Unit::run`) ends in exactly the machine
/// state, outputs and cycle counts of ticking every edge, pipelines included.
#[test]
fn batched_wait_edges_equal_single_ticks() {
    let other = crate::unit::Config {
        latencies: crate::generate::other_latencies(),
        ..Config::default()
    };
    let mut rng = SplitMix64(5);
    for cfg in [Config::default(), other] {
        let hw = Hardware::new(&cfg).unwrap();
        let (mut a, mut b) = (hw.unit(), hw.unit());
        for i in 0..120 {
            let g = neighbourhood(Kind::ALL[i % 4], &mut rng);
            a.load_points(&g.points);
            b.load_points(&g.points);
            let oa = tick_to_done(&mut a);
            let ob = b.run(1 << 30).unwrap();
            assert_eq!(oa, ob);
            assert_eq!(oa, hw.untimed(&g.points));
            let (ma, mb) = (a.machine(), b.machine());
            assert_eq!(ma.regs, mb.regs);
            assert_eq!(ma.counters, mb.counters);
            assert_eq!(format!("{:?}", ma.cores), format!("{:?}", mb.cores));
            for (ca, cb) in ma.children.iter().zip(&mb.children) {
                assert_eq!(ca.regs, cb.regs);
                assert_eq!(ca.counters, cb.counters);
                assert_eq!(ca.state, cb.state);
                assert_eq!(format!("{:?}", ca.cores), format!("{:?}", cb.cores));
            }
        }
    }
}

/// A budget that ends inside a batched wait gives the same timeout and state as
/// ticking.
#[test]
fn batched_run_stops_at_the_budget() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let pts = neighbourhood(Kind::Plane, &mut SplitMix64(3)).points;
    for budget in [5u64, 13, 104, 300, 777] {
        let (mut a, mut b) = (hw.unit(), hw.unit());
        a.load_points(&pts);
        b.load_points(&pts);
        a.reset();
        for _ in 0..budget {
            a.tick();
        }
        let t = b.run(budget).unwrap_err();
        assert_eq!(t.cycles, budget);
        assert_eq!(a.cycles(), b.cycles());
        assert_eq!(a.state_name(), b.state_name());
        assert_eq!(a.machine().regs, b.machine().regs);
        assert_eq!(a.machine().counters, b.machine().counters);
        let (ca, cb) = (&a.machine().cores, &b.machine().cores);
        assert_eq!(format!("{ca:?}"), format!("{cb:?}"));
    }
}

/// Two machines are in the same state: controller, registers, counters, pipelines,
/// ports and flags, children included.
fn assert_same(a: &Machine, b: &Machine, at: &str) {
    assert_eq!(a.state, b.state, "{at}: state");
    assert_eq!(a.regs, b.regs, "{at}: registers");
    assert_eq!(a.counters, b.counters, "{at}: counters");
    let cores = |m: &Machine| format!("{:?}", m.cores);
    assert_eq!(cores(a), cores(b), "{at}: cores");
    assert_eq!(a.inputs, b.inputs, "{at}: input ports");
    assert_eq!((a.start, a.idle), (b.start, b.idle), "{at}: START, idle");
    for (i, (ca, cb)) in a.children.iter().zip(&b.children).enumerate() {
        assert_same(ca, cb, &format!("{at}: child {i}"));
    }
}

/// Configurations that move the batching's corners: other latencies (a wait
/// counting to a core slower than the others, one-cycle cores, a counter widened
/// for a latency), the trace-following shift, the absolute stop rule, and
/// arithmetics other than the inlined binary32 one.
fn corner_configs() -> Vec<Config> {
    use crate::unit::{Latencies, SigmaMode, StopRule};
    let other = Latencies {
        overrides: vec![("DIV4_3".into(), 31), ("ADDx".into(), 1)],
        ..crate::generate::other_latencies()
    };
    let mut cs = vec![
        Config::default(),
        Config {
            latencies: other.clone(),
            ..Config::default()
        },
    ];
    let mut c = Config::default();
    c.params.sigma_mode = SigmaMode::Trace;
    c.params.sigma = 0.05;
    cs.push(c.clone());
    c.latencies = other;
    cs.push(c);
    let mut c = Config::default();
    c.params.stop_rule = StopRule::Absolute;
    c.params.n_max = 12;
    cs.push(c);
    let mut c = Config::default();
    c.arith.format = crate::arith::Format::Binary16;
    cs.push(c);
    #[cfg(feature = "softfloat")]
    {
        let mut c = Config::default();
        c.arith.backend = crate::arith::Backend::SoftFloat;
        cs.push(c);
    }
    cs
}

/// Generated neighbourhoods of every kind, then arbitrary bits (NaNs, infinities,
/// subnormals), as ROM words.
fn corner_roms(hw: &Hardware, rng: &mut SplitMix64, n: usize) -> Vec<[[u32; 9]; 3]> {
    let mut v: Vec<_> = (0..n)
        .map(|i| hw.rom_words(&neighbourhood(Kind::ALL[i % 4], rng).points))
        .collect();
    for _ in 0..n / 8 {
        let mut roms = [[0u32; 9]; 3];
        for w in roms.iter_mut().flatten() {
            *w = rng.next_u64() as u32;
        }
        v.push(roms);
    }
    v
}

/// Loads the same ROM words into two units.
fn load_both(a: &mut crate::unit::Unit, b: &mut crate::unit::Unit, roms: [[u32; 9]; 3]) {
    let [x, y, z] = roms;
    a.load_roms(x, y, z);
    b.load_roms(x, y, z);
}

/// `Unit::run` (whole visits through `Machine::advance`) ends in exactly the state
/// of ticking every edge, with the same output and per-phase cycles, in every
/// corner configuration.
#[test]
fn advance_equals_ticking_in_corner_configurations() {
    let mut rng = SplitMix64(0xC0FFEE);
    for (ci, cfg) in corner_configs().iter().enumerate() {
        let hw = Hardware::new(cfg).unwrap();
        let bound = 2 * hw.latency().cycles(9, cfg.params.n_max) + 1000;
        let (mut a, mut b) = (hw.unit(), hw.unit());
        for (i, roms) in corner_roms(&hw, &mut rng, 80).into_iter().enumerate() {
            load_both(&mut a, &mut b, roms);
            a.reset();
            while !a.is_done() && a.cycles().total < bound {
                a.tick();
            }
            let ob = b.run(bound).unwrap();
            let at = format!("config {ci}, neighbourhood {i}");
            assert_eq!(a.output(), ob, "{at}");
            assert_same(a.machine(), b.machine(), &at);
        }
    }
}

/// A run stopped by its budget, then resumed in short random steps, is at every
/// stop exactly where ticking is: inside a wait, inside a child's run, on the edge
/// after either.
#[test]
fn advance_stops_and_resumes_anywhere() {
    let mut rng = SplitMix64(77);
    for (ci, cfg) in corner_configs().iter().enumerate() {
        let hw = Hardware::new(cfg).unwrap();
        let (mut a, mut b) = (hw.unit(), hw.unit());
        for (i, roms) in corner_roms(&hw, &mut rng, 8).into_iter().enumerate() {
            load_both(&mut a, &mut b, roms);
            a.reset();
            b.reset();
            let mut step = 0;
            loop {
                let k = 1 + rng.next_u64() % if step % 2 == 0 { 3 } else { 60 };
                step += 1;
                let mut ticked = 0;
                while ticked < k && !a.is_done() {
                    a.tick();
                    ticked += 1;
                }
                let r = b.run_to_done(k);
                let at = format!("config {ci}, neighbourhood {i}, step {step}");
                assert_eq!(a.cycles(), b.cycles(), "{at}");
                assert_same(a.machine(), b.machine(), &at);
                if a.is_done() {
                    assert_eq!(r.unwrap(), a.output(), "{at}");
                    break;
                }
                assert_eq!(r.unwrap_err().cycles, a.cycles().total, "{at}");
            }
        }
    }
}

/// `Unit::run` with every budget up to a whole run stops where that many ticks do.
#[test]
fn advance_stops_at_every_budget() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let pts = neighbourhood(Kind::NoisyPlane, &mut SplitMix64(12)).points;
    let (mut a, mut b) = (hw.unit(), hw.unit());
    a.load_points(&pts);
    b.load_points(&pts);
    a.reset();
    let total = hw.untimed(&pts).cycles.total;
    for budget in 0..=total {
        let r = b.run(budget);
        let at = format!("budget {budget}");
        assert_eq!(a.cycles(), b.cycles(), "{at}");
        assert_same(a.machine(), b.machine(), &at);
        assert_eq!(r.is_ok(), budget == total, "{at}");
        a.tick();
    }
}

/// The inlined binary32 arithmetic equals the general conditioning path bit for bit,
/// on special values and random bits.
#[test]
fn binary32_intel_equals_arith_op() {
    let ar = Arith::default();
    let fast = Binary32Intel::of(&ar).expect("the default is the Intel configuration");
    let special = [
        0u32,
        0x8000_0000,
        1,
        0x8000_0001,
        0x007F_FFFF,
        0x807F_FFFF,
        0x0080_0000,
        0x3F80_0000,
        0xBF80_0000,
        0x7F7F_FFFF,
        0xFF7F_FFFF,
        0x7F80_0000,
        0xFF80_0000,
        0x7FC0_0000,
        0xFFC0_0000,
        0x7F80_0001,
        0x7FBF_FFFF,
        0x0040_0000,
        0x3400_0000,
    ];
    let kinds = OpKind::ALL;
    let mut rng = SplitMix64(11);
    let mut pairs: Vec<(u32, u32)> = special
        .iter()
        .flat_map(|&a| special.iter().map(move |&b| (a, b)))
        .collect();
    for _ in 0..200_000 {
        let r = rng.next_u64();
        // Small exponents too, so that results land among the subnormals.
        let (a, b) = (r as u32, (r >> 32) as u32);
        pairs.push((a, b));
        pairs.push((a & 0x81FF_FFFF, b & 0x81FF_FFFF));
        pairs.push((a & 0x81FF_FFFF, b | 0x3F00_0000));
    }
    for &(a, b) in &pairs {
        for k in kinds {
            // Against the step-by-step conditioning, which `Arith::op` skips for this
            // configuration.
            let general = ar.op_flags_general(k, a, b).0;
            assert_eq!(fast.op(k, a, b), general, "{k:?} {a:#x} {b:#x}");
        }
    }
    let mut c = crate::arith::ArithConfig::default();
    c.conditioning.flush_subnormal_outputs = false;
    assert!(Binary32Intel::of(&Arith::new(c).unwrap()).is_none());
}

/// The compiled program leaves every register and counter as the interpreter does and
/// counts the same cycles.
#[test]
fn compiled_untimed_model_equals_the_state_interpreter() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let prog = Program::new(hw.statics(), &[]);
    let mut s = prog.new_state();
    let mut rng = SplitMix64(99);
    for i in 0..400 {
        let g = neighbourhood(Kind::ALL[i % 4], &mut rng);
        compare(&hw, hw.rom_words(&g.points), &prog, &mut s);
    }
    for _ in 0..200 {
        let mut roms = [[0u32; 9]; 3];
        for w in roms.iter_mut().flatten() {
            *w = rng.next_u64() as u32;
        }
        compare(&hw, roms, &prog, &mut s);
    }
}
