//! Waveforms of the cycle-accurate unit as Value Change Dump (VCD) files.
//!
//! A [`Tracer`] observes a [`Unit`] from outside: after every clock edge the test bench
//! calls [`Tracer::sample`], which reads the machine's registers, IP core outputs,
//! counters, control and status signals and controller states through the design tables
//! and writes what changed. The unit itself knows nothing of files, so an untraced run
//! costs nothing.
//!
//! The dump follows the thesis's simulation (5.3) and lines up with a simulator's dump of
//! the VHDL test bench (`hdl/tb_normal_estimation.vhd`): a 5 ns clock (200 MHz) on a
//! 100 ps timescale, `CLOCK` low at time 0 and rising at `5 * c` ns, RESET high from time
//! 0 and falling at 2.5 ns, before edge 1. The values at `5 * c` ns are the state after `c`
//! rising edges (time 0 is the state just after reset, before the first edge). Names are
//! the thesis's:
//!
//! - top scope `NE1`: `CLOCK`, `RESET`, the controller state `STATE` (the state's number,
//!   its row in the design table, as the generated VHDL's controller shows it; the
//!   translate files `hdl/gen/ne1_states.txt` and `norm_computation_states.txt` give
//!   GTKWave the names), the signals that belong to no step (`DONE`,
//!   `START_NORM_EV0`, ...), and one scope per algorithm step (`centroid`, `distance`,
//!   `covariance`, `shift`, `inverse`, `eigenvector`, `output`: the `group` of each
//!   register, core and counter) holding its registers (`XC1`, at their built width, so
//!   `RESULT_1` is 1 bit), the `q` of its IP cores (`ADDx_q`, 32 bits; a comparator's
//!   result, `CMP_THR_q`, 1 bit), its counters (`OP1_CNT`, at the width
//!   the design gives them), the control signals that drive them
//!   (`LOAD_XC1`, `EN_ADDER1`) and the status signals computed from them (`I_EQS_9`);
//! - the scopes `NE1.NORM_COMPUTATION_EV0` and `NE1.NORM_COMPUTATION_VEC_CHECK`: the same
//!   for each NORM_COMPUTATION instance, with its own `STATE`; its `START` is its input
//!   port, the unit's `START_NORM_EV0` (`START_NORM_VEC_CHECK`) of the same instant, as
//!   the VHDL wires it.
//!
//! ```
//! use normal_rtl::trace::trace_neighbourhood;
//! use normal_rtl::unit::{Config, Hardware, Status};
//! let hw = Hardware::new(&Config::default()).unwrap();
//! let pts: [[f32; 3]; 9] =
//!     std::array::from_fn(|i| [(i / 3) as f32 * 0.2, (i % 3) as f32 * 0.2, 0.0]);
//! let (out, vcd) = trace_neighbourhood(&hw, &pts, Vec::new()).unwrap();
//! assert_eq!(out.status, Status::Ok);
//! let text = String::from_utf8(vcd).unwrap();
//! assert!(text.contains("$timescale 100 ps $end"));
//! assert!(text.contains("$var wire 1 ! CLOCK $end"));
//! assert!(text.contains("$var reg 7 # STATE $end"));
//! ```

use std::io::{self, Write};

use vcd::{IdCode, Value, VarType};

use crate::arith::OpKind;
use crate::unit::engine::{Design, Machine, SigId, Static, StatusExpr};
use crate::unit::{Hardware, Output, Unit};

/// The clock period in nanoseconds (thesis 5.3: 5 ns, 200 MHz).
pub const CLOCK_PERIOD_NS: u64 = 5;

/// The clock period in time steps of the dump (its timescale is 100 ps).
pub const CLOCK_PERIOD_STEPS: u64 = 50;

/// The name of the top scope: the unit (thesis 4.3.3).
pub const TOP_SCOPE: &str = "NE1";

/// The name of the controller-state variable in each scope that has a controller.
pub const STATE_VAR: &str = "STATE";

/// What a variable shows.
#[derive(Clone, Copy, Debug)]
enum Probe {
    Reg(u16),
    Core(u16),
    Counter(u16),
    Control(SigId),
    Status(u16),
    State,
    Clock,
    Reset,
}

#[derive(Clone, Debug)]
struct Var {
    id: IdCode,
    width: u32,
    /// 0 for the unit, `k + 1` for its child `k`.
    machine: usize,
    probe: Probe,
    last: u32,
}

/// Writes a VCD of one run, one [`Tracer::sample`] per clock edge.
///
/// ```
/// use normal_rtl::trace::Tracer;
/// use normal_rtl::unit::{Config, Hardware};
/// let hw = Hardware::new(&Config::default()).unwrap();
/// let mut unit = hw.unit();
/// unit.load_points(&[[0.0, 0.0, 1.0]; 9]);
/// unit.reset();
/// let mut tracer = Tracer::new(Vec::new(), &unit).unwrap();
/// while !unit.is_done() {
///     unit.tick();
///     tracer.sample(&unit).unwrap();
/// }
/// assert_eq!(tracer.cycle(), unit.cycles().total);
/// let vcd = String::from_utf8(tracer.finish().unwrap()).unwrap();
/// // The last timestamp is the last edge's, 5 ns per cycle in steps of 100 ps.
/// let end = format!("#{}", 50 * unit.cycles().total);
/// assert_eq!(vcd.lines().filter(|l| l.starts_with('#')).last(), Some(end.as_str()));
/// ```
pub struct Tracer<W: Write> {
    w: vcd::Writer<Sink<W>>,
    vars: Vec<Var>,
    cycle: u64,
    /// The last timestamp written.
    stamped: u64,
    /// The indices of CLOCK and RESET in `vars`.
    clock: usize,
    reset: usize,
}

fn machine_of(unit: &Unit, k: usize) -> &Machine {
    let m = unit.machine();
    if k == 0 { m } else { &m.children[k - 1] }
}

/// The group of the first element a control signal drives, if any.
fn signal_group(d: &Design, s: SigId) -> Option<&'static str> {
    use crate::unit::engine::Src;
    d.regs
        .iter()
        .find(|r| r.load == s || r.clear == s)
        .map(|r| r.group)
        .or_else(|| d.cores.iter().find(|c| c.en == s).map(|c| c.group))
        .or_else(|| {
            d.counters
                .iter()
                .find(|c| c.inc == s || c.clear == s)
                .map(|c| c.group)
        })
        .or_else(|| {
            d.regs
                .iter()
                .find(|r| matches!(r.d, Src::Mux(m) if d.muxes[m as usize].sel.contains(&s)))
                .map(|r| r.group)
        })
}

/// The group of what a status signal compares.
fn status_group(d: &Design, e: StatusExpr) -> Option<&'static str> {
    match e {
        StatusExpr::CounterEq(c, _)
        | StatusExpr::CounterEqLatency(c, _)
        | StatusExpr::CounterEqNLast(c) => Some(d.counters[c as usize].group),
        StatusExpr::CounterGt6(c) => Some(d.counters[c as usize].group),
        StatusExpr::RegIsOne(r) => Some(d.regs[r as usize].group),
        StatusExpr::CoreBit(c) => Some(d.cores[c as usize].group),
        _ => None,
    }
}

/// One variable to declare: name, width, probe.
type Item = (String, u32, Probe);

/// A machine's variables sorted into scopes: those at its own level, then one list per
/// group in order of first appearance.
fn scoped_items(st: &Static) -> (Vec<Item>, Vec<(&'static str, Vec<Item>)>) {
    let d = &st.design;
    let mut top: Vec<Item> = vec![(
        STATE_VAR.to_string(),
        crate::vhdl::state_bits(d.states.len()),
        Probe::State,
    )];
    let mut groups: Vec<(&'static str, Vec<Item>)> = Vec::new();
    let mut put = |g: Option<&'static str>, item: Item| match g {
        None => top.push(item),
        Some(g) => match groups.iter_mut().find(|(n, _)| *n == g) {
            Some((_, v)) => v.push(item),
            None => groups.push((g, vec![item])),
        },
    };
    for (i, r) in d.regs.iter().enumerate() {
        put(
            Some(r.group),
            (r.name.to_string(), r.bits, Probe::Reg(i as u16)),
        );
    }
    for (i, c) in d.cores.iter().enumerate() {
        // A comparator core's q is its 1-bit result; every other core's is a word.
        let bits = match c.kind {
            OpKind::Lt | OpKind::Le => 1,
            _ => 32,
        };
        put(
            Some(c.group),
            (format!("{}_q", c.name), bits, Probe::Core(i as u16)),
        );
    }
    for (i, c) in d.counters.iter().enumerate() {
        let bits = st.counter_bits()[i];
        put(
            Some(c.group),
            (c.name.to_string(), bits, Probe::Counter(i as u16)),
        );
    }
    for (i, &s) in d.signals.iter().enumerate() {
        let s_id = i as SigId;
        put(
            signal_group(d, s_id),
            (s.to_string(), 1, Probe::Control(s_id)),
        );
    }
    for (i, s) in d.statuses.iter().enumerate() {
        put(
            status_group(d, s.expr),
            (s.name.to_string(), 1, Probe::Status(i as u16)),
        );
    }
    (top, groups)
}

fn read(m: &Machine, p: Probe) -> u32 {
    match p {
        Probe::Reg(i) => m.regs[i as usize].q(),
        Probe::Core(i) => m.cores[i as usize].q(),
        Probe::Counter(i) => m.counters[i as usize].q(),
        Probe::Control(s) => m.control(s) as u32,
        Probe::Status(i) => m.status(i) as u32,
        Probe::State => m.state as u32,
        // Written by the tracer itself.
        Probe::Clock | Probe::Reset => 0,
    }
}

impl<W: Write> Tracer<W> {
    /// Writes the header and the values at time 0 (the unit as it is now, before the
    /// first edge: normally just after [`Unit::reset`]).
    pub fn new(out: W, unit: &Unit) -> io::Result<Self> {
        let mut w = vcd::Writer::new(Sink(Some(out)));
        w.version(concat!("normal-rtl ", env!("CARGO_PKG_VERSION")))?;
        w.comment(
            "clock period 5 ns (200 MHz, thesis 5.3), rising edge c at 5*c ns, RESET \
             falling at 2.5 ns; the values at 5*c ns are the unit's state after c rising \
             clock edges; STATE is the controller state's number (hdl/gen/*_states.txt)",
        )?;
        w.timescale(100, vcd::TimescaleUnit::PS)?;
        let top = unit.machine().statics();
        let mut vars = Vec::new();
        let declare = |w: &mut vcd::Writer<Sink<W>>,
                       items: Vec<Item>,
                       machine: usize,
                       vars: &mut Vec<Var>|
         -> io::Result<()> {
            for (name, width, probe) in items {
                let ty = match probe {
                    Probe::State | Probe::Reg(_) | Probe::Counter(_) => VarType::Reg,
                    _ => VarType::Wire,
                };
                let id = w.add_var(ty, width, &name, None)?;
                vars.push(Var {
                    id,
                    width,
                    machine,
                    probe,
                    last: 0,
                });
            }
            Ok(())
        };
        w.add_module(TOP_SCOPE)?;
        // The test bench's inputs, first as in a simulator's dump of the bench.
        let pins = vec![
            ("CLOCK".to_string(), 1, Probe::Clock),
            ("RESET".to_string(), 1, Probe::Reset),
        ];
        declare(&mut w, pins, 0, &mut vars)?;
        let (own, groups) = scoped_items(top);
        declare(&mut w, own, 0, &mut vars)?;
        for (g, items) in groups {
            w.add_module(g)?;
            declare(&mut w, items, 0, &mut vars)?;
            w.upscope()?;
        }
        for (k, (spec, st)) in top.design.children.iter().zip(top.children()).enumerate() {
            // A child block is one step of the algorithm: its variables sit directly in
            // its instance scope.
            w.add_module(spec.name)?;
            let (own, groups) = scoped_items(st);
            // The child's START is its input port: the parent's control signal, decoded
            // from the parent's state now, as the VHDL's port shows it (the child itself
            // holds the value it sampled on the last edge).
            for (name, width, probe) in own {
                let (probe, machine) = match probe {
                    Probe::Status(i)
                        if st.design.statuses[i as usize].expr == StatusExpr::Start =>
                    {
                        (Probe::Control(spec.start), 0)
                    }
                    p => (p, k + 1),
                };
                declare(&mut w, vec![(name, width, probe)], machine, &mut vars)?;
            }
            for (_, items) in groups {
                declare(&mut w, items, k + 1, &mut vars)?;
            }
            w.upscope()?;
        }
        w.upscope()?;
        w.enddefinitions()?;
        let mut t = Self {
            w,
            vars,
            cycle: 0,
            stamped: 0,
            clock: 0,
            reset: 1,
        };
        t.w.timestamp(0)?;
        t.w.begin(vcd::SimulationCommand::Dumpvars)?;
        for i in 0..t.vars.len() {
            let v = match t.vars[i].probe {
                // CLOCK low, RESET high.
                Probe::Clock => 0,
                Probe::Reset => 1,
                p => read(machine_of(unit, t.vars[i].machine), p),
            };
            t.vars[i].last = v;
            t.write_value(i, v)?;
        }
        t.w.end()?;
        Ok(t)
    }

    fn write_value(&mut self, i: usize, v: u32) -> io::Result<()> {
        let var = &self.vars[i];
        match var.probe {
            _ if var.width == 1 => self.w.change_scalar(var.id, v & 1 == 1),
            _ => {
                // VCD left-extends a shorter vector with zeros, so leading zeros are not
                // written (as simulators do); this keeps the dump small.
                let n = (32 - v.leading_zeros()).clamp(1, var.width);
                let bits = (0..n).rev().map(|b| {
                    if v >> b & 1 == 1 {
                        Value::V1
                    } else {
                        Value::V0
                    }
                });
                self.w.change_vector(var.id, bits)
            }
        }
    }

    /// Sets a pin (CLOCK or RESET) at time `t`.
    fn pin(&mut self, i: usize, t: u64, v: u32) -> io::Result<()> {
        if self.stamped != t {
            self.w.timestamp(t)?;
            self.stamped = t;
        }
        self.vars[i].last = v;
        self.write_value(i, v)
    }

    /// Records the unit after one more clock edge: writes the clock's falling edge in the
    /// middle of the last period (RESET's, before the first edge), then the timestamp of
    /// `5 * c` ns with CLOCK rising and the values that changed since the last sample.
    pub fn sample(&mut self, unit: &Unit) -> io::Result<()> {
        let half = CLOCK_PERIOD_STEPS / 2;
        let mid = self.cycle * CLOCK_PERIOD_STEPS + half;
        if self.cycle == 0 {
            self.pin(self.reset, mid, 0)?;
        } else {
            self.pin(self.clock, mid, 0)?;
        }
        self.cycle += 1;
        let t = self.cycle * CLOCK_PERIOD_STEPS;
        self.pin(self.clock, t, 1)?;
        for i in 0..self.vars.len() {
            let var = &self.vars[i];
            if matches!(var.probe, Probe::Clock | Probe::Reset) {
                continue;
            }
            let v = read(machine_of(unit, var.machine), var.probe);
            if v != var.last {
                if self.stamped != t {
                    self.w.timestamp(t)?;
                    self.stamped = t;
                }
                self.vars[i].last = v;
                self.write_value(i, v)?;
            }
        }
        Ok(())
    }

    /// Clock edges sampled so far.
    pub fn cycle(&self) -> u64 {
        self.cycle
    }

    /// Ends the dump at the last sampled edge (so the waveform's end time is the run's
    /// length even if nothing changed on the last edges) and returns the writer, flushed.
    pub fn finish(mut self) -> io::Result<W> {
        let t = self.cycle * CLOCK_PERIOD_STEPS;
        if self.stamped != t {
            self.w.timestamp(t)?;
        }
        self.w.flush()?;
        Ok(self.w.writer().0.take().expect("open sink"))
    }
}

/// Owns the output so that [`Tracer::finish`] can hand it back (`vcd::Writer` keeps its
/// writer).
struct Sink<W>(Option<W>);

impl<W: Write> Write for Sink<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.0.as_mut().expect("open sink").write(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.0.as_mut().expect("open sink").flush()
    }
}

/// Runs one neighbourhood on a fresh cycle-accurate unit of `hw` from reset to DONE and
/// writes its VCD to `out`; returns the unit's output and the writer.
///
/// Fails only when writing fails.
pub fn trace_neighbourhood<W: Write>(
    hw: &Hardware,
    points: &[[f32; 3]; 9],
    out: W,
) -> io::Result<(Output, W)> {
    let mut unit = hw.unit();
    if !unit.rom_ports() {
        unit.load_points(points);
    }
    unit.reset();
    // The loadable unit's ten edges of writes and START come first.
    let bound = hw.latency().cycles(9, hw.config().params.n_max) + 11;
    let mut tracer = Tracer::new(out, &unit)?;
    if unit.rom_ports() {
        // The loadable unit as hdl/tb_loadable.vhd drives it: the nine words written
        // through the ROM ports on edges 1 to 9, START high for edge 10, S0 on edge 11.
        // The bench drives the inputs just after an edge, so each sample shows those
        // driven for the next one.
        let port =
            |u: &mut crate::unit::Unit, n: &str, v: u32| u.set_port(n, v).map_err(io::Error::other);
        let words = hw.rom_words(points);
        port(&mut unit, "ROM_WE", 1)?;
        let [xs, ys, zs] = words;
        for (a, ((x, y), z)) in xs.into_iter().zip(ys).zip(zs).enumerate() {
            port(&mut unit, "ROM_ADDR", a as u32)?;
            port(&mut unit, "ROM_X", x)?;
            port(&mut unit, "ROM_Y", y)?;
            port(&mut unit, "ROM_Z", z)?;
            unit.tick();
            if a == 8 {
                port(&mut unit, "ROM_WE", 0)?;
                port(&mut unit, "START", 1)?;
            }
            tracer.sample(&unit)?;
        }
        unit.tick();
        port(&mut unit, "START", 0)?;
        tracer.sample(&unit)?;
    }
    while !unit.is_done() {
        if tracer.cycle() >= bound {
            return Err(io::Error::other(format!(
                "the unit was not done after {bound} cycles"
            )));
        }
        unit.tick();
        tracer.sample(&unit)?;
    }
    let out = unit.output();
    Ok((out, tracer.finish()?))
}
