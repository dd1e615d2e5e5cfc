//! Cycle-exact checks of the IP core model (thesis 4.3.2): when `q` changes and to which
//! bits, with the enable held, dropped and the pipeline reset. Expected results are Rust's
//! own `f32` arithmetic on the operands (IEEE binary32, round to nearest even, which is
//! what the Intel cores compute on normal numbers).

use normal_rtl::arith::{Arith, OpKind};
use normal_rtl::ip::{IpCore, default_latency, thesis_latency};

/// Every operator with the latency thesis 4.3.2 lists for it.
const THESIS: [(OpKind, u32); 8] = [
    (OpKind::Add, 7),
    (OpKind::Sub, 10),
    (OpKind::Mul, 9),
    (OpKind::Div, 16),
    (OpKind::Lt, 2),
    (OpKind::Le, 2),
    (OpKind::Sqrt, 9),
    (OpKind::Abs, 1),
];

/// The `i`-th operand pair fed to a core of `kind`: every result is distinct from the
/// previous one where the operator allows it, and none is the reset value 0 except a
/// comparator's "false".
fn operands(kind: OpKind, i: u32) -> (f32, f32) {
    let i = i as f32;
    match kind {
        // b - a cycles through -0.5, 0, +0.5, so the comparators change every cycle.
        OpKind::Lt | OpKind::Le => {
            let a = 1.5 + 0.75 * i;
            (a, a + (i % 3.0 - 1.0) * 0.5)
        }
        // Alternate signs so that the sign bit really is cleared.
        OpKind::Abs => {
            let m = 1.5 + 0.75 * i;
            (if i % 2.0 == 0.0 { -m } else { m }, 0.0)
        }
        _ => (1.5 + 0.75 * i, 0.3 + 0.1 * i),
    }
}

/// The result bits, computed by Rust.
fn expect(kind: OpKind, a: f32, b: f32) -> u32 {
    match kind {
        OpKind::Add => (a + b).to_bits(),
        OpKind::Sub => (a - b).to_bits(),
        OpKind::Mul => (a * b).to_bits(),
        OpKind::Div => (a / b).to_bits(),
        OpKind::Sqrt => a.sqrt().to_bits(),
        OpKind::Abs => a.abs().to_bits(),
        OpKind::Lt => u32::from(a < b),
        OpKind::Le => u32::from(a <= b),
    }
}

fn expect_i(kind: OpKind, i: u32) -> u32 {
    let (a, b) = operands(kind, i);
    expect(kind, a, b)
}

fn issue(core: &mut IpCore, arith: &Arith, i: u32) {
    let (a, b) = operands(core.kind(), i);
    core.clock_enabled(arith, a.to_bits(), b.to_bits());
}

#[test]
fn thesis_latencies_are_the_defaults() {
    for (kind, l) in THESIS {
        assert_eq!(thesis_latency(kind), l, "{kind:?}");
    }
    assert_eq!(
        [
            default_latency::ADD,
            default_latency::SUB,
            default_latency::MUL,
            default_latency::DIV,
            default_latency::CMP,
            default_latency::SQRT,
            default_latency::ABS
        ],
        [7, 10, 9, 16, 2, 9, 1]
    );
}

#[test]
fn operand_sequences_are_what_the_tests_assume() {
    // Hand-computed binary32 results of the first pairs: 1.5 + 0.3, 1.5 - 0.3, ...
    assert_eq!(expect_i(OpKind::Add, 0), (1.5f32 + 0.3f32).to_bits());
    assert_eq!(expect(OpKind::Add, 1.5, 2.25), 0x4070_0000); // 3.75
    assert_eq!(expect(OpKind::Mul, 1.5, 2.25), 0x4058_0000); // 3.375
    assert_eq!(expect(OpKind::Div, 2.25, 1.5), 0x3FC0_0000); // 1.5
    assert_eq!(expect(OpKind::Sqrt, 2.25, 0.0), 0x3FC0_0000); // 1.5
    assert_eq!(expect(OpKind::Abs, -2.25, 0.0), 0x4010_0000); // 2.25
    assert_eq!(expect_i(OpKind::Abs, 0), 1.5f32.to_bits());
    // Comparators: less, equal, greater, repeating.
    let lt: Vec<u32> = (0..6).map(|i| expect_i(OpKind::Lt, i)).collect();
    let le: Vec<u32> = (0..6).map(|i| expect_i(OpKind::Le, i)).collect();
    assert_eq!(lt, [0, 0, 1, 0, 0, 1]);
    assert_eq!(le, [0, 1, 1, 0, 1, 1]);
    // Arithmetic results never repeat the previous one and are never the reset value.
    for (kind, _) in THESIS {
        if matches!(kind, OpKind::Lt | OpKind::Le) {
            continue;
        }
        for i in 0..60 {
            assert_ne!(expect_i(kind, i), 0, "{kind:?} {i}");
            assert_ne!(expect_i(kind, i), expect_i(kind, i + 1), "{kind:?} {i}");
        }
    }
}

/// One operation whose operands stay on `a`/`b` while the enable is held, as the unit's
/// wait states do: `q` reads 0 for `latency - 1` edges and the result from edge `latency`.
fn single_issue(kind: OpKind, latency: u32) {
    let arith = Arith::default();
    let mut core = IpCore::new(kind, latency);
    assert_eq!(core.latency(), latency);
    assert_eq!(core.kind(), kind);
    assert_eq!(core.q(), 0, "{kind:?}: q after reset");
    let want = expect_i(kind, 3);
    for edge in 1..=latency + 5 {
        issue(&mut core, &arith, 3);
        let q = core.q();
        if edge < latency {
            assert_eq!(q, 0, "{kind:?} L={latency}: edge {edge} is too early");
        } else {
            assert_eq!(q, want, "{kind:?} L={latency}: edge {edge}");
        }
    }
}

#[test]
fn single_issue_thesis_latencies() {
    for (kind, l) in THESIS {
        single_issue(kind, l);
    }
}

/// One new pair per edge: after edge `t` the core shows the result of pair `t - latency`
/// (0-based), so results emerge one per cycle, in issue order.
fn back_to_back(kind: OpKind, latency: u32) {
    let arith = Arith::default();
    let mut core = IpCore::new(kind, latency);
    let n = latency + 12;
    for t in 1..=n {
        issue(&mut core, &arith, t - 1);
        let want = if t < latency {
            0
        } else {
            expect_i(kind, t - latency)
        };
        assert_eq!(core.q(), want, "{kind:?} L={latency}: after edge {t}");
    }
}

#[test]
fn back_to_back_thesis_latencies() {
    for (kind, l) in THESIS {
        back_to_back(kind, l);
    }
}

/// An enable pattern with runs of several lengths, both at the start and in the middle.
fn enable_at(edge: u32) -> bool {
    // 1 1 0 0 0 1 0 1 1 1 0 ... repeating every 11 edges, and one long pause.
    const P: [bool; 11] = [
        true, true, false, false, false, true, false, true, true, true, false,
    ];
    !(40..47).contains(&edge) && P[(edge as usize) % P.len()]
}

/// With the enable dropped the pipeline freezes and `q` holds; the result of the `j`-th
/// enabled issue appears after exactly `latency` enabled edges, however many disabled
/// edges come between.
fn enable_dropped(kind: OpKind, latency: u32) {
    let arith = Arith::default();
    let mut core = IpCore::new(kind, latency);
    let mut enabled = 0u32;
    for edge in 0..(latency * 3 + 60) {
        let before = core.q();
        if enable_at(edge) {
            issue(&mut core, &arith, enabled);
            enabled += 1;
        } else {
            // Operands on the ports while `en` is low must not enter the pipeline.
            core.clock(&arith, false, 0x4120_0000, 0x4120_0000);
            assert_eq!(
                core.q(),
                before,
                "{kind:?} L={latency}: q moved with en low"
            );
        }
        let want = if enabled < latency {
            0
        } else {
            expect_i(kind, enabled - latency)
        };
        assert_eq!(
            core.q(),
            want,
            "{kind:?} L={latency}: edge {edge}, {enabled} enabled edges"
        );
    }
    assert!(enabled > latency * 2);
}

#[test]
fn enable_dropped_thesis_latencies() {
    for (kind, l) in THESIS {
        enable_dropped(kind, l);
    }
}

#[test]
fn enable_dropped_right_after_a_single_issue() {
    let arith = Arith::default();
    for (kind, l) in THESIS {
        let mut core = IpCore::new(kind, l);
        issue(&mut core, &arith, 5);
        for _ in 0..20 {
            core.clock(&arith, false, 0, 0);
        }
        let shown = if l == 1 { expect_i(kind, 5) } else { 0 };
        assert_eq!(core.q(), shown, "{kind:?}: frozen after one issue");
        // `clock` with the enable high is `clock_enabled`.
        for k in 2..=l {
            core.clock(&arith, true, 0x3F80_0000, 0x3F80_0000);
            let want = if k == l { expect_i(kind, 5) } else { 0 };
            assert_eq!(core.q(), want, "{kind:?}: enabled edge {k}");
        }
    }
}

/// `areset` empties the pipeline at once: `q` reads 0 before any further edge, nothing
/// issued before the reset ever appears, and later issues come out `latency` edges on.
fn areset_midway(kind: OpKind, latency: u32, issued_before: u32) {
    let arith = Arith::default();
    let mut core = IpCore::new(kind, latency);
    for i in 0..issued_before {
        issue(&mut core, &arith, i);
    }
    core.areset();
    assert_eq!(core.q(), 0, "{kind:?} L={latency}: q right after areset");
    for t in 1..=latency + 6 {
        issue(&mut core, &arith, 100 + t - 1);
        let want = if t < latency {
            0
        } else {
            expect_i(kind, 100 + t - latency)
        };
        assert_eq!(
            core.q(),
            want,
            "{kind:?} L={latency}: edge {t} after areset at {issued_before}"
        );
    }
}

#[test]
fn areset_in_the_middle() {
    for (kind, l) in THESIS {
        // Partly filled, exactly full, and showing results.
        for before in [1, l.saturating_sub(1).max(1), l, l + 3] {
            areset_midway(kind, l, before);
        }
    }
}

#[test]
fn configurable_latencies() {
    for (kind, _) in THESIS {
        for l in [1, 2, 3, 20] {
            single_issue(kind, l);
            back_to_back(kind, l);
            enable_dropped(kind, l);
            areset_midway(kind, l, l / 2 + 1);
            areset_midway(kind, l, l + 2);
        }
    }
}

#[test]
#[should_panic(expected = "at least one pipeline stage")]
fn zero_latency_is_refused() {
    let _ = IpCore::new(OpKind::Add, 0);
}

/// A core's result depends on the arithmetic it is clocked with, even when the operands
/// repeat (the model caches the last computation for wait states).
#[test]
fn repeated_operands_under_another_arithmetic_are_recomputed() {
    use normal_rtl::arith::{ArithConfig, Format};
    let b32 = Arith::default();
    let b16 = Arith::new(ArithConfig {
        format: Format::Binary16,
        ..ArithConfig::default()
    })
    .unwrap();
    let mut core = IpCore::new(OpKind::Add, 1);
    // 0x3C00 is 1.0 in binary16 (exponent 15, bias 15) and a subnormal in binary32, which
    // the Intel conditioning flushes to zero.
    core.clock_enabled(&b16, 0x3C00, 0x3C00);
    assert_eq!(core.q(), 0x4000, "binary16 1 + 1 = 2");
    core.clock_enabled(&b32, 0x3C00, 0x3C00);
    assert_eq!(core.q(), 0, "binary32: two flushed subnormals add to +0");
    core.clock_enabled(&b16, 0x3C00, 0x3C00);
    assert_eq!(core.q(), 0x4000);
}
