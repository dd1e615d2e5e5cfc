//! The VCD waveform of `normal-rtl trace`, read back with the `vcd` crate's parser.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use normal_rtl::thesis;
use normal_rtl::unit::{Config, Hardware};
use vcd::{IdCode, ScopeItem, TimescaleUnit, VarType};

/// A value in the dump: a vector as an integer, or a string.
#[derive(Clone, Debug, PartialEq)]
enum Val {
    Bits(u64),
    Str(String),
}

struct Dump {
    header: vcd::Header,
    /// Every change of every variable, in time order (time 0 holds the initial values).
    changes: HashMap<IdCode, Vec<(u64, Val)>>,
    /// Every timestamp, in file order.
    times: Vec<u64>,
    bytes: u64,
}

impl Dump {
    fn read(path: &Path) -> Dump {
        let bytes = std::fs::metadata(path).unwrap().len();
        let f = std::io::BufReader::new(std::fs::File::open(path).unwrap());
        let mut p = vcd::Parser::new(f);
        let header = p.parse_header().unwrap();
        let mut changes: HashMap<IdCode, Vec<(u64, Val)>> = HashMap::new();
        let mut times = Vec::new();
        let mut t = 0;
        for c in p {
            match c.unwrap() {
                vcd::Command::Timestamp(x) => {
                    t = x;
                    times.push(x);
                }
                vcd::Command::ChangeScalar(id, v) => {
                    let b = match v {
                        vcd::Value::V0 => 0,
                        vcd::Value::V1 => 1,
                        other => panic!("{other:?} in the dump"),
                    };
                    changes.entry(id).or_default().push((t, Val::Bits(b)));
                }
                vcd::Command::ChangeVector(id, v) => {
                    let mut b = 0u64;
                    for bit in v.iter() {
                        b = b << 1
                            | match bit {
                                vcd::Value::V0 => 0,
                                vcd::Value::V1 => 1,
                                other => panic!("{other:?} in the dump"),
                            };
                    }
                    changes.entry(id).or_default().push((t, Val::Bits(b)));
                }
                vcd::Command::ChangeString(id, s) => {
                    changes.entry(id).or_default().push((t, Val::Str(s)));
                }
                _ => {}
            }
        }
        Dump {
            header,
            changes,
            times,
            bytes,
        }
    }

    fn var(&self, path: &[&str]) -> &vcd::Var {
        self.header
            .find_var(path)
            .unwrap_or_else(|| panic!("no variable {}", path.join(".")))
    }

    fn history(&self, path: &[&str]) -> &[(u64, Val)] {
        &self.changes[&self.var(path).code]
    }

    /// The value at time `t`.
    fn at(&self, path: &[&str], t: u64) -> Val {
        let h = self.history(path);
        h.iter()
            .take_while(|(ct, _)| *ct <= t)
            .last()
            .unwrap_or_else(|| panic!("{} has no value at {t}", path.join(".")))
            .1
            .clone()
    }

    fn bits_at(&self, path: &[&str], t: u64) -> u64 {
        match self.at(path, t) {
            Val::Bits(b) => b,
            Val::Str(s) => panic!("{} is a string ({s})", path.join(".")),
        }
    }

    fn end(&self) -> u64 {
        *self.times.last().unwrap()
    }
}

fn tmp(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("trace");
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn normal_rtl(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args(args)
        .output()
        .unwrap()
}

/// Region 1 (thesis 5.2.1) traced through the command line, once for all tests.
fn region1() -> &'static Dump {
    static D: std::sync::OnceLock<Dump> = std::sync::OnceLock::new();
    D.get_or_init(|| {
        let path = tmp("region1.vcd");
        let out = normal_rtl(&["trace", "--region", "1", "--vcd", path.to_str().unwrap()]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        Dump::read(&path)
    })
}

/// The clock period in time steps of the dump (100 ps): 5 ns, thesis 5.3, 200 MHz.
const PERIOD: u64 = 50;

/// The number STATE shows for a state of the unit or of a NORM_COMPUTATION (`norm`):
/// its line in the translate file of the generated VHDL (hdl/gen/*_states.txt).
fn state_no(norm: bool, name: &str) -> Val {
    let file = if norm {
        "norm_computation_states.txt"
    } else {
        "ne1_states.txt"
    };
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("hdl/gen")
            .join(file),
    )
    .unwrap();
    let line = text
        .lines()
        .find(|l| l.split_whitespace().nth(1) == Some(name))
        .unwrap_or_else(|| panic!("state {name} in {file}"));
    Val::Bits(u64::from_str_radix(line.split_whitespace().next().unwrap(), 16).unwrap())
}

#[test]
fn centroid_is_registered_after_104_cycles() {
    // Thesis 5.3: the centroid is available after 104 clock cycles. The datapath adds the
    // nine coordinates in ROM order into XC1 and multiplies by CONSTANT_1 = 1/9 (4.3.3.1).
    let d = region1();
    let pts = thesis::regions()[0].points;
    for (a, name) in ["XC", "YC", "ZC"].iter().enumerate() {
        let sum = pts.iter().fold(0.0f32, |s, p| s + p[a]);
        let expected = (sum * (1.0f64 / 9.0) as f32).to_bits() as u64;
        assert_ne!(expected, 0);
        let path = ["NE1", "centroid", name];
        let h = d.history(&path);
        let first = h.iter().find(|(_, v)| *v != Val::Bits(0)).unwrap();
        assert_eq!(first.0, 104 * PERIOD, "{name} first non-zero");
        assert_eq!(first.1, Val::Bits(expected), "{name}");
        assert_eq!(d.bits_at(&path, 104 * PERIOD - PERIOD), 0);
        assert_eq!(d.bits_at(&path, 0), 0);
    }
}

#[test]
fn final_normal_matches_the_untimed_model() {
    let d = region1();
    let hw = Hardware::new(&Config::default()).unwrap();
    let o = hw.untimed(&thesis::regions()[0].points);
    assert_eq!(d.end(), o.cycles.total * PERIOD);
    for (i, n) in ["NX", "NY", "NZ"].iter().enumerate() {
        assert_eq!(
            d.bits_at(&["NE1", "output", n], d.end()),
            o.normal_bits[i] as u64,
            "{n}"
        );
    }
    assert_eq!(
        d.bits_at(&["NE1", "distance", "K_CNT"], d.end()),
        o.k as u64
    );
}

#[test]
fn header_timescale_and_scopes() {
    let d = region1();
    assert_eq!(d.header.timescale, Some((100, TimescaleUnit::PS)));
    let comment = d
        .header
        .items
        .iter()
        .find_map(|i| match i {
            ScopeItem::Comment(c) => Some(c.as_str()),
            _ => None,
        })
        .unwrap();
    assert!(comment.contains("5 ns"), "{comment}");
    for s in [
        "centroid",
        "distance",
        "covariance",
        "shift",
        "inverse",
        "eigenvector",
        "output",
        "NORM_COMPUTATION_EV0",
        "NORM_COMPUTATION_VEC_CHECK",
    ] {
        assert!(d.header.find_scope(&["NE1", s]).is_some(), "scope NE1.{s}");
    }
    // Each NORM_COMPUTATION has its own registers, signals and controller (4.3.3.5).
    for c in ["NORM_COMPUTATION_EV0", "NORM_COMPUTATION_VEC_CHECK"] {
        for v in [
            "NORM",
            "X",
            "SUMxyz",
            "SQR_ROOT1_q",
            "EN_MULT1",
            "LOAD_NORM",
            "OP1_CNT",
            "STATE",
        ] {
            d.var(&["NE1", c, v]);
        }
    }
    // Names and widths of the thesis (4.3.1.2, 4.3.3.1, 4.3.3.2).
    let w = |p: &[&str]| d.var(p).size;
    assert_eq!(w(&["NE1", "centroid", "XC1"]), 32);
    assert_eq!(w(&["NE1", "centroid", "ADDx_q"]), 32);
    assert_eq!(w(&["NE1", "distance", "RESULT_1"]), 1);
    assert_eq!(w(&["NE1", "centroid", "OP1_CNT"]), 3);
    assert_eq!(w(&["NE1", "centroid", "I_CNT"]), 4);
    assert_eq!(w(&["NE1", "eigenvector", "N_CNT"]), 8);
    for s in ["I_EQS_9", "EN_ADDER1", "LOAD_XC", "LOAD_XC1", "OP1_EQS_7"] {
        assert_eq!(w(&["NE1", "centroid", s]), 1, "{s}");
    }
    // STATE is a plain vector (no GTKWave string extension): 70 states in 7 bits.
    assert_eq!(d.var(&["NE1", "STATE"]).var_type, VarType::Reg);
    assert_eq!(w(&["NE1", "STATE"]), 7);
    assert_eq!(w(&["NE1", "NORM_COMPUTATION_EV0", "STATE"]), 4);
    assert_eq!(d.var(&["NE1", "CLOCK"]).var_type, VarType::Wire);
}

#[test]
fn clock_and_reset_like_the_test_bench() {
    // CLOCK low at time 0 and rising at every 5 ns up to the last edge, falling halfway;
    // RESET high at time 0, falling at 2.5 ns, before edge 1 (hdl/tb_normal_estimation.vhd).
    let d = region1();
    let clock = d.history(&["NE1", "CLOCK"]);
    let cycles = d.end() / PERIOD;
    assert_eq!(clock.len() as u64, 2 * cycles);
    assert_eq!(clock[0], (0, Val::Bits(0)));
    for c in 1..=cycles {
        assert_eq!(clock[(2 * c - 1) as usize], (c * PERIOD, Val::Bits(1)));
        if c < cycles {
            assert_eq!(
                clock[(2 * c) as usize],
                (c * PERIOD + PERIOD / 2, Val::Bits(0))
            );
        }
    }
    assert_eq!(
        d.history(&["NE1", "RESET"]),
        &[(0, Val::Bits(1)), (PERIOD / 2, Val::Bits(0))]
    );
}

#[test]
fn names_are_unique_in_each_scope() {
    fn walk(items: &[ScopeItem], path: &str) {
        let mut seen = std::collections::HashSet::new();
        for i in items {
            let name = match i {
                ScopeItem::Var(v) => v.reference.clone(),
                ScopeItem::Scope(s) => {
                    walk(&s.items, &format!("{path}.{}", s.identifier));
                    s.identifier.clone()
                }
                _ => continue,
            };
            assert!(seen.insert(name.clone()), "{path}.{name} twice");
        }
    }
    walk(&region1().header.items, "");
}

#[test]
fn state_runs_from_s0_to_done() {
    let d = region1();
    assert_eq!(d.at(&["NE1", "STATE"], 0), state_no(false, "S0"));
    assert_eq!(d.at(&["NE1", "STATE"], d.end()), state_no(false, "DONE"));
    // DONE is first entered on the last edge.
    let h = d.history(&["NE1", "STATE"]);
    assert_eq!(h.last().unwrap(), &(d.end(), state_no(false, "DONE")));
    assert_eq!(d.bits_at(&["NE1", "DONE"], d.end()), 1);
    assert_eq!(d.bits_at(&["NE1", "DONE"], d.end() - PERIOD), 0);
    let c = ["NE1", "NORM_COMPUTATION_EV0", "STATE"];
    assert_eq!(d.at(&c, 0), state_no(true, "S0"));
    assert!(
        d.history(&c)
            .iter()
            .any(|(_, v)| *v == state_no(true, "N_SQRT"))
    );
}

#[test]
fn status_and_control_signals_toggle() {
    let d = region1();
    // I_EQS_9 rises when I_CNT reaches 9 (4.3.3.1), twice: after the centroid's and the
    // distance loop's nine points.
    let i9 = d.history(&["NE1", "centroid", "I_EQS_9"]);
    assert_eq!(i9[0], (0, Val::Bits(0)));
    let rises = i9.windows(2).filter(|w| w[1].1 == Val::Bits(1)).count();
    assert!(rises >= 2, "{i9:?}");
    for t in i9.iter().filter(|(_, v)| *v == Val::Bits(1)).map(|x| x.0) {
        assert_eq!(d.bits_at(&["NE1", "centroid", "I_CNT"], t), 9);
    }
    // EN_ADDER1 is asserted while the nine additions of the centroid run.
    let en = d.history(&["NE1", "centroid", "EN_ADDER1"]);
    assert!(en.iter().filter(|(_, v)| *v == Val::Bits(1)).count() >= 9);
    assert!(d.history(&["NE1", "centroid", "LOAD_XC"]).len() >= 3);
}

/// Each NORM_COMPUTATION instance with the unit's control signal that drives its START.
const CHILD_STARTS: [(&str, &str); 2] = [
    ("NORM_COMPUTATION_EV0", "START_NORM_EV0"),
    ("NORM_COMPUTATION_VEC_CHECK", "START_NORM_VEC_CHECK"),
];

#[test]
fn child_start_is_the_units_signal_of_the_same_cycle() {
    // A NORM_COMPUTATION's START is its input port, decoded from the unit's state as the
    // generated VHDL wires it: it reads high in the same cycle as the unit's START_NORM_*,
    // while the child is still in S0, and the child leaves S0 on the next edge.
    let d = region1();
    for (child, start) in CHILD_STARTS {
        let h = d.history(&["NE1", child, "START"]);
        assert_eq!(h, d.history(&["NE1", start]), "{child}.START");
        let rises: Vec<u64> = h
            .windows(2)
            .filter(|w| w[0].1 == Val::Bits(0) && w[1].1 == Val::Bits(1))
            .map(|w| w[1].0)
            .collect();
        assert!(!rises.is_empty(), "{child} is started");
        let state = ["NE1", child, "STATE"];
        for t in rises {
            assert_eq!(d.at(&state, t), state_no(true, "S0"), "{child} at {t}");
            assert_eq!(d.at(&state, t - PERIOD), state_no(true, "S0"));
            assert_eq!(
                d.at(&state, t + PERIOD),
                state_no(true, "N_LOAD"),
                "{child} one edge after START rose at {t}"
            );
        }
    }
}

#[test]
fn only_changes_are_written() {
    let d = region1();
    for (id, h) in &d.changes {
        for w in h.windows(2) {
            assert_ne!(w[0].1, w[1].1, "{id:?} repeats its value at {}", w[1].0);
            assert!(w[0].0 < w[1].0, "{id:?} twice at one time");
        }
    }
    // Every variable has exactly one value at time 0.
    let vars = count_vars(&d.header.items);
    let at0 = d
        .changes
        .values()
        .filter(|h| h.first().map(|x| x.0) == Some(0))
        .count();
    assert_eq!(at0, vars);
    // Timestamps increase; between the edges only CLOCK and RESET change, at half periods.
    assert!(d.times.windows(2).all(|w| w[0] < w[1]));
    let pins = [d.var(&["NE1", "CLOCK"]).code, d.var(&["NE1", "RESET"]).code];
    for (id, h) in &d.changes {
        let step = if pins.contains(id) {
            PERIOD / 2
        } else {
            PERIOD
        };
        assert!(h.iter().all(|(t, _)| t % step == 0), "{id:?}");
    }
    // Size: about a hundred bytes per cycle, not a full dump per cycle.
    assert!(d.bytes > 20_000 && d.bytes < 1_000_000, "{} bytes", d.bytes);
}

fn count_vars(items: &[ScopeItem]) -> usize {
    items
        .iter()
        .map(|i| match i {
            ScopeItem::Var(_) => 1,
            ScopeItem::Scope(s) => count_vars(&s.items),
            _ => 0,
        })
        .sum()
}

#[test]
fn every_cycle_matches_the_unit() {
    // The value at time 5c is the unit after c edges, for the whole run.
    let d = region1();
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut unit = hw.unit();
    unit.load_points(&thesis::regions()[0].points);
    unit.reset();
    let mut c = 0;
    loop {
        let t = c * PERIOD;
        assert_eq!(
            d.at(&["NE1", "STATE"], t),
            state_no(false, unit.state_name()),
            "cycle {c}"
        );
        for r in ["XC1", "XI", "ZC"] {
            assert_eq!(
                d.bits_at(&["NE1", "centroid", r], t),
                unit.reg(r).unwrap() as u64
            );
        }
        assert_eq!(
            d.bits_at(&["NE1", "centroid", "OP1_CNT"], t),
            unit.counter("OP1_CNT").unwrap() as u64
        );
        assert_eq!(
            d.bits_at(&["NE1", "centroid", "ADDx_q"], t),
            unit.core_q("ADDx").unwrap() as u64
        );
        for s in ["EN_ADDER1", "LOAD_XC", "I_EQS_9"] {
            assert_eq!(
                d.bits_at(&["NE1", "centroid", s], t),
                unit.signal(s).unwrap() as u64,
                "{s} at cycle {c}"
            );
        }
        for (child, start) in CHILD_STARTS {
            let now = unit.signal(start).unwrap();
            assert_eq!(unit.signal(&format!("{child}.START")), Ok(now));
            assert_eq!(
                d.bits_at(&["NE1", child, "START"], t),
                now as u64,
                "{child}.START at cycle {c}"
            );
        }
        assert_eq!(
            d.bits_at(&["NE1", "NORM_COMPUTATION_VEC_CHECK", "NORM"], t),
            unit.reg("NORM_COMPUTATION_VEC_CHECK.NORM").unwrap() as u64
        );
        if unit.is_done() {
            break;
        }
        unit.tick();
        c += 1;
    }
    assert_eq!(c * PERIOD, d.end());
}

#[test]
fn input_file_and_index() {
    // The second neighbourhood of a file is region 4 (5.2.4): its trace ends like the
    // untimed model's run of region 4.
    let r = thesis::regions();
    let mut text = String::from("# two neighbourhoods\n");
    for p in r[0].points.iter().chain(r[4].points.iter()) {
        text += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    let input = tmp("two.txt");
    std::fs::write(&input, text).unwrap();
    let vcd = tmp("two.vcd");
    let trace_index = |i: &str| {
        normal_rtl(&[
            "trace",
            "--input",
            input.to_str().unwrap(),
            "--index",
            i,
            "--vcd",
            vcd.to_str().unwrap(),
        ])
    };
    let out = trace_index("1");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let d = Dump::read(&vcd);
    let o = Hardware::new(&Config::default())
        .unwrap()
        .untimed(&r[4].points);
    assert_eq!(
        d.bits_at(&["NE1", "output", "NX"], d.end()),
        o.normal_bits[0] as u64
    );
    // No neighbourhood 2: a usage error naming the file.
    let out = trace_index("2");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("two.txt") && err.contains("has 2"), "{err}");
}

#[test]
fn bad_input_names_file_and_line() {
    let input = tmp("bad.txt");
    std::fs::write(&input, "0 0 0\n0 zero 0\n").unwrap();
    let out = normal_rtl(&[
        "trace",
        "--input",
        input.to_str().unwrap(),
        "--vcd",
        tmp("bad.vcd").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.txt:2:"), "{err}");
    // Neither a region nor an input: a usage error.
    let out = normal_rtl(&["trace", "--vcd", tmp("none.vcd").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn region_2_as_printed_and_as_the_text_says() {
    // Thesis 5.2.2: the table prints z = 0.5, the text says z = 0.
    for (arg, z) in [("2", 0.5f32), ("2t", 0.0f32)] {
        let vcd = tmp(&format!("region{arg}.vcd"));
        let out = normal_rtl(&["trace", "--region", arg, "--vcd", vcd.to_str().unwrap()]);
        assert!(out.status.success());
        let d = Dump::read(&vcd);
        assert_eq!(
            d.bits_at(&["NE1", "centroid", "ZC"], 104 * PERIOD),
            (9.0 * z * (1.0f64 / 9.0) as f32).to_bits() as u64
        );
    }
}
