//! The clocked machine: [`Unit`], the cycle-accurate unit a test bench drives one clock at a
//! time, and the lookup of every register, signal, counter, core and component by its
//! thesis name.

use super::*;

/// The cycle-accurate unit.
///
/// ```
/// use normal_rtl::unit::{Config, Unit};
/// let mut unit = Unit::new(&Config::default()).unwrap();
/// let pts = [[0.0, 0.0, 0.5], [0.0, 0.2, 0.5], [0.0, 0.4, 0.5],
///            [0.2, 0.0, 0.5], [0.2, 0.2, 0.5], [0.2, 0.4, 0.5],
///            [0.4, 0.0, 0.5], [0.4, 0.2, 0.5], [0.4, 0.4, 0.5]];
/// unit.load_points(&pts);
/// unit.reset();
/// for _ in 0..104 { unit.tick(); }
/// // The centroid is registered on the 104th clock edge (thesis 5.3).
/// assert_eq!(f32::from_bits(unit.reg("ZC").unwrap()), 0.5);
/// assert!(!unit.signal("I_EQS_9").unwrap());
/// let out = unit.run(100_000).unwrap();
/// assert!(unit.is_done());
/// assert!(out.normal()[2].abs() > 0.99);
/// ```
#[derive(Clone, Debug)]
pub struct Unit {
    /// The loadable unit's input ports (`--rom-ports`), sampled on every rising edge.
    pub(super) ports: Ports,
    pub(super) m: Machine,
    pub(super) cycles: Cycles,
    pub(super) format: crate::arith::Format,
    pub(super) ids: Ids,
    pub(super) rel_scale: Option<i32>,
}

/// The input ports of the loadable unit (`--rom-ports`) as a bench drives them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct Ports {
    start: bool,
    rom_we: bool,
    rom_addr: u32,
    rom: [u32; 3],
}

/// The input ports of the loadable unit, by name, with their widths.
pub const ROM_PORTS: [(&str, u32); 6] = [
    ("START", 1),
    ("ROM_WE", 1),
    ("ROM_ADDR", 4),
    ("ROM_X", 32),
    ("ROM_Y", 32),
    ("ROM_Z", 32),
];

/// An input port that does not exist, or a value too wide for it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PortError(pub String);

impl fmt::Display for PortError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for PortError {}

impl Unit {
    /// Whether the ROMs are memories written through ports and a run begins on START
    /// (`--rom-ports`).
    pub fn rom_ports(&self) -> bool {
        self.m.design().rom_ports
    }

    /// Drives an input port of the loadable unit (`START`, `ROM_WE`, `ROM_ADDR`, `ROM_X`,
    /// `ROM_Y`, `ROM_Z`; [`ROM_PORTS`]) with `value` for the following edges. On each
    /// rising edge with `ROM_WE` at 1, ROMx, ROMy and ROMz take `ROM_X`, `ROM_Y`, `ROM_Z`
    /// at `ROM_ADDR` (after that edge's reads); an edge that samples `START` at 1 in IDLE
    /// or DONE starts a run, S0 on the next edge.
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Hardware, Params};
    /// let config = Config { params: Params { rom_ports: true, ..Params::default() }, ..Config::default() };
    /// let hw = Hardware::new(&config).unwrap();
    /// let pts = normal_rtl::thesis::regions()[0].points;
    /// let mut u = hw.unit();
    /// u.reset();
    /// u.set_port("ROM_WE", 1).unwrap();
    /// for (i, p) in pts.iter().enumerate() {
    ///     u.set_port("ROM_ADDR", i as u32).unwrap();
    ///     for (port, v) in ["ROM_X", "ROM_Y", "ROM_Z"].into_iter().zip(p) {
    ///         u.set_port(port, v.to_bits()).unwrap();
    ///     }
    ///     u.tick();
    /// }
    /// u.set_port("ROM_WE", 0).unwrap();
    /// assert_eq!(u.state_name(), "IDLE"); // nothing runs before START
    /// u.set_port("START", 1).unwrap();
    /// u.tick();
    /// u.set_port("START", 0).unwrap();
    /// let out = u.run_to_done(100_000).unwrap();
    /// // The same bits and cycles as the generics unit (thesis 5.3: 1445 for region 1).
    /// assert_eq!(out, hw.untimed(&pts));
    /// assert_eq!(out.cycles.total, 1445);
    /// assert!(u.set_port("ROM_ADDR", 16).unwrap_err().to_string().contains("4 bits"));
    /// ```
    pub fn set_port(&mut self, name: &str, value: u32) -> Result<(), PortError> {
        let Some(&(_, bits)) = ROM_PORTS.iter().find(|(n, _)| *n == name) else {
            let hint = names::nearest_hint(ROM_PORTS.iter().map(|(n, _)| *n), name);
            return Err(PortError(format!("no input port named {name}{hint}")));
        };
        if !self.rom_ports() {
            return Err(PortError(format!(
                "{name} is a port of the unit with --rom-ports; this unit's ROMs are constants \
                 (load_points, load_roms)"
            )));
        }
        if bits < 32 && value >> bits != 0 {
            return Err(PortError(format!(
                "{name} is {bits} bits wide; {value} does not fit"
            )));
        }
        let p = &mut self.ports;
        match name {
            "START" => {
                p.start = value == 1;
                // The status START reads the port as driven now.
                self.m.start = p.start;
            }
            "ROM_WE" => p.rom_we = value == 1,
            "ROM_ADDR" => p.rom_addr = value,
            "ROM_X" => p.rom[0] = value,
            "ROM_Y" => p.rom[1] = value,
            _ => p.rom[2] = value,
        }
        Ok(())
    }

    /// The value an input port of the loadable unit is driven with.
    pub fn port(&self, name: &str) -> Result<u32, PortError> {
        let p = &self.ports;
        Ok(match name {
            "START" => p.start as u32,
            "ROM_WE" => p.rom_we as u32,
            "ROM_ADDR" => p.rom_addr,
            "ROM_X" => p.rom[0],
            "ROM_Y" => p.rom[1],
            "ROM_Z" => p.rom[2],
            _ => {
                let hint = names::nearest_hint(ROM_PORTS.iter().map(|(n, _)| *n), name);
                return Err(PortError(format!("no input port named {name}{hint}")));
            }
        })
    }

    /// Whether the loadable unit waits for START (in IDLE after RESET, or in DONE).
    fn at_rest(&self) -> bool {
        self.m.state == self.m.design().reset_state || self.m.is_done()
    }

    /// One edge of the loadable unit: START read in IDLE or DONE restarts the count (that
    /// edge is the one RESET's release is in the generics unit), the ROM write port
    /// writes after the edge's reads.
    fn tick_loadable(&mut self) {
        let rest = self.at_rest();
        if rest && self.ports.start {
            self.cycles = Cycles::default();
        } else if !rest {
            self.cycles.total += 1;
            self.cycles.phases[self.m.phase() as usize] += 1;
        }
        self.m.start = self.ports.start;
        self.m.tick();
        if self.ports.rom_we {
            let a = self.ports.rom_addr;
            for (rom, w) in self.m.roms.iter_mut().zip(self.ports.rom) {
                rom.write(a, w);
            }
        }
    }

    /// A unit of a configuration (see [`Hardware::unit`] to make many).
    pub fn new(config: &Config) -> Result<Self, ConfigError> {
        Ok(Hardware::new(config)?.unit())
    }

    /// Loads ROMx, ROMy and ROMz with raw words (the neighbourhood in ROM order).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Status, Unit};
    /// let mut u = Unit::new(&Config::default()).unwrap();
    /// // A horizontal 0.2 m grid at z = 0.5 as binary32 words.
    /// let w = |v: f32| v.to_bits();
    /// let x = [0.0, 0.0, 0.0, 0.2, 0.2, 0.2, 0.4, 0.4, 0.4].map(w);
    /// let y = [0.0, 0.2, 0.4, 0.0, 0.2, 0.4, 0.0, 0.2, 0.4].map(w);
    /// u.load_roms(x, y, [w(0.5); 9]);
    /// let out = u.run(100_000).unwrap();
    /// assert_eq!((out.status, out.k, out.iterations), (Status::Ok, 9, 3));
    /// assert_eq!(out.cycles.total, 827 + 3 * 206); // L(N) = L0 + N L_iter
    /// use normal_rtl::unit::Phase;
    /// assert_eq!(out.cycles.phase(Phase::Centroid), 104); // thesis 5.3
    /// assert_eq!(out.cycles.phase(Phase::Norm), 2 * 3 * 43); // two norms per iteration
    /// assert_eq!(u.normal_bits(), out.normal_bits);
    /// assert!(f32::from_bits(out.normal_bits[2]) > 0.999);
    /// ```
    pub fn load_roms(&mut self, x: [u32; 9], y: [u32; 9], z: [u32; 9]) {
        self.m.roms = [Rom9::new(x), Rom9::new(y), Rom9::new(z)];
    }

    /// Loads the ROMs with nine points, rounded to the configured format (through
    /// REL_COORD under relative ROM coordinates).
    pub fn load_points(&mut self, points: &[[f32; 3]; 9]) {
        let w = rom_words_of(self.m.arith(), self.rel_scale, points);
        self.load_roms(w[0], w[1], w[2]);
    }

    /// RESET: the controller returns to S0 and the IP pipelines empty (asynchronously);
    /// the cycle counts restart.
    pub fn reset(&mut self) {
        self.m.areset();
        self.cycles = Cycles::default();
    }

    /// One clock cycle.
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Unit};
    /// let mut u = Unit::new(&Config::default()).unwrap();
    /// u.reset();
    /// assert_eq!(u.state_name(), "S0");
    /// u.tick();
    /// assert_eq!(u.state_name(), "C_FETCH");
    /// assert!(u.signal("LOAD_XI").unwrap());
    /// u.tick();
    /// assert_eq!((u.state_name(), u.counter("OP1_CNT")), ("C_ADD", Ok(0)));
    /// u.tick();
    /// assert_eq!(u.counter("OP1_CNT"), Ok(1)); // INC_OP1 while the adders work
    /// assert_eq!(u.cycles().total, 3);
    /// ```
    #[inline]
    pub fn tick(&mut self) {
        if self.m.design().rom_ports {
            return self.tick_loadable();
        }
        if !self.m.is_done() {
            self.cycles.total += 1;
            self.cycles.phases[self.m.phase() as usize] += 1;
        }
        self.m.tick();
    }

    /// Resets, then ticks until DONE or `max_cycles` (the loadable unit with START high
    /// on the first edge, as a bench pulses it).
    pub fn run(&mut self, max_cycles: u64) -> Result<Output, Timeout> {
        self.reset();
        if self.rom_ports() {
            let held = self.ports;
            self.ports.start = true;
            self.ports.rom_we = false;
            self.tick();
            self.ports = held;
            self.ports.start = false;
        }
        self.run_to_done(max_cycles)
    }

    /// Ticks from the current state until DONE, at most `max_cycles` more cycles. The
    /// loadable unit at rest (IDLE, or DONE with START high) ticks until a run starts.
    pub fn run_to_done(&mut self, mut max_cycles: u64) -> Result<Output, Timeout> {
        if self.rom_ports() {
            if self.m.is_done() && !self.ports.start {
                return Ok(self.output());
            }
            // At rest, a run starts on the edge that samples START.
            while max_cycles > 0 && self.at_rest() {
                self.tick();
                max_cycles -= 1;
            }
            if self.at_rest() {
                return Err(Timeout {
                    cycles: self.cycles.total,
                });
            }
            // A write held on the ROM ports acts on the next edge exactly, then rewrites
            // the same word on every edge after it.
            if self.ports.rom_we && max_cycles > 0 {
                self.tick();
                max_cycles -= 1;
            }
            self.m.start = self.ports.start;
        }
        // Edges that repeat one another (a wait state's, a child's whole run) run at
        // once, with the same result as ticking them (see `Machine::advance`).
        let n = self.m.run_phased(max_cycles, &mut self.cycles.phases);
        self.cycles.total += n;
        if !self.m.is_done() {
            return Err(Timeout {
                cycles: self.cycles.total,
            });
        }
        Ok(self.output())
    }

    /// Whether the controller is in DONE.
    pub fn is_done(&self) -> bool {
        self.m.is_done()
    }

    /// Cycles since reset (stops counting at DONE).
    pub fn cycles(&self) -> Cycles {
        self.cycles
    }

    /// The controller state's name.
    pub fn state_name(&self) -> &'static str {
        self.m.design().states[self.m.state as usize].name
    }

    /// NX, NY, NZ as floats.
    pub fn normal(&self) -> [f32; 3] {
        self.output().normal()
    }

    /// NX, NY, NZ as raw bits.
    pub fn normal_bits(&self) -> [u32; 3] {
        normal_bits_of(&self.m, &self.ids)
    }

    /// The result as it stands (final once [`Unit::is_done`]).
    pub fn output(&self) -> Output {
        // EV_CMP_THR's q holds the last comparison after the loop (its enable stays low).
        let converged = self.m.cores[self.ids.ev_cmp].q() & 1 == 1;
        let (status, k, iterations) =
            status_of(&Readout::of(&self.m, &self.ids), self.format, converged);
        Output {
            normal_bits: self.normal_bits(),
            k,
            iterations,
            status,
            cycles: self.cycles,
            format: self.format,
        }
    }

    /// The machine underneath (registers, cores, counters, children), for observers.
    pub(crate) fn machine(&self) -> &Machine {
        &self.m
    }

    fn scoped(&self, name: &str) -> Option<(&Machine, String)> {
        if let Some((scope, rest)) = name.split_once('.') {
            let d = self.m.design();
            let i = d.children.iter().position(|c| c.name == scope)?;
            return Some((&self.m.children[i], rest.to_string()));
        }
        None
    }

    /// Looks `name` up with `f`: a scoped name (`CHILD.NAME`) in that child, an unscoped one
    /// at the top level, then in the first child that has it.
    fn find<T>(&self, name: &str, f: impl Fn(&Machine, &str) -> Option<T>) -> Option<T> {
        lookup(&self.m, name, &f).or_else(|| self.scoped(name).and_then(|(m, n)| f(m, &n)))
    }

    /// A register's word by thesis name (`"XC"`, or `"NORM_COMPUTATION_EV0.NORM"` inside a
    /// NORM_COMPUTATION; an unscoped name not found at the top is looked up in the first).
    pub fn reg(&self, name: &str) -> Result<u32, NameError> {
        self.reg_word(name)
            .ok_or_else(|| self.name_error(name, NameKind::Register))
    }

    fn reg_word(&self, name: &str) -> Option<u32> {
        self.find(name, |m, n| {
            m.design().reg_id(n).map(|i| m.regs[i as usize].q())
        })
    }

    /// A counter's value by name (`"I_CNT"`, `"OP1_CNT"`, ...).
    pub fn counter(&self, name: &str) -> Result<u32, NameError> {
        self.counter_value(name)
            .ok_or_else(|| self.name_error(name, NameKind::Counter))
    }

    fn counter_value(&self, name: &str) -> Option<u32> {
        self.find(name, |m, n| {
            m.design().counter_id(n).map(|i| m.counters[i as usize].q())
        })
    }

    /// An IP core's `q` by instance name (`"ADDx"`, `"EV_CMP_THR"`, ...).
    pub fn core_q(&self, name: &str) -> Result<u32, NameError> {
        self.core_word(name)
            .ok_or_else(|| self.name_error(name, NameKind::Core))
    }

    fn core_word(&self, name: &str) -> Option<u32> {
        self.find(name, |m, n| {
            m.design().core_id(n).map(|i| m.cores[i as usize].q())
        })
    }

    /// A control or status signal's value now, by thesis name (`"LOAD_XC"`, `"I_EQS_9"`,
    /// `"NORM_COMPUTATION_EV0.EN_MULT1"`, ...).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, NameError, Unit};
    /// let u = Unit::new(&Config::default()).unwrap();
    /// assert_eq!(u.signal("LOAD_XC"), Ok(false));
    /// // A misspelt name comes back with the nearest names...
    /// let e = u.signal("LAOD_XC").unwrap_err();
    /// assert_eq!(e.to_string(), "no control signal named LAOD_XC; did you mean LOAD_XC?");
    /// // ...a name of another kind says what it is.
    /// assert!(matches!(u.signal("XC"), Err(NameError::OtherKind { .. })));
    /// ```
    pub fn signal(&self, name: &str) -> Result<bool, NameError> {
        self.signal_value(name)
            .ok_or_else(|| self.name_error(name, NameKind::Control))
    }

    fn signal_value(&self, name: &str) -> Option<bool> {
        let top = &self.m;
        self.find(name, |m, n| {
            let d = m.design();
            d.status_id(n)
                .map(|i| {
                    // A child's START is its input port, the parent's control signal as
                    // the parent's state drives it now; the child holds the value it
                    // sampled on the last edge.
                    let child = top.children.iter().position(|c| std::ptr::eq(c, m));
                    match child {
                        Some(k) if d.statuses[i as usize].expr == engine::StatusExpr::Start => {
                            top.control(top.design().children[k].start)
                        }
                        _ => m.status(i),
                    }
                })
                .or_else(|| d.signal_id(n).map(|s| m.control(s)))
        })
    }

    /// Every name the lookups answer to, with its kind and width: the registers, counters,
    /// IP cores, control and status signals of the unit and of its NORM_COMPUTATION
    /// instances (scoped: `NORM_COMPUTATION_EV0.NORM`), and the other named components
    /// ([`Unit::component`]).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, NameKind, Unit};
    /// let u = Unit::new(&Config::default()).unwrap();
    /// let names = u.names();
    /// let xc = names.iter().find(|n| n.name == "XC").unwrap();
    /// assert_eq!((xc.kind, xc.width), (NameKind::Register, 32));
    /// assert!(names.iter().any(|n| n.name == "NORM_COMPUTATION_EV0.NORM"));
    /// ```
    pub fn names(&self) -> Vec<Name> {
        let mut v = Vec::new();
        let d = self.m.design();
        names::design_names(d, "", &mut v);
        for c in &d.children {
            names::design_names(&c.design, &format!("{}.", c.name), &mut v);
        }
        let comp = |name: &str, width| Name {
            name: name.to_string(),
            kind: NameKind::Component,
            width,
        };
        for n in ["ROMx", "ROMy", "ROMz", "CHANGE_K"] {
            v.push(comp(n, 32));
        }
        for mux in &d.muxes {
            v.push(comp(mux.name, 32));
            v.extend(mux.inner.map(|n| comp(n, 32)));
        }
        for (name, _) in comparators(d) {
            v.push(comp(&name, 1));
        }
        for (alias, target) in BLOCK_ALIASES {
            let width = d.reg_id(target).map_or(32, |i| d.regs[i as usize].bits);
            v.push(comp(alias, width));
        }
        v
    }

    fn name_error(&self, name: &str, asked: NameKind) -> NameError {
        names::error(&self.names(), name, asked)
    }
}

/// Thesis component names that are not a register, core or counter of the engine, beside
/// the comparators (named by [`comparator_name`] after the status they drive), the ROMs,
/// the EV0 multiplexers and CHANGE_K: names the OCR prints differently from the prose.
pub(super) const BLOCK_ALIASES: [(&str, &str); 4] = [
    // Table 11 prints THETAxDELTA for the register its signals call FINAL_THR.
    ("THETAxDELTA", "FINAL_THR"),
    // Table 11 prints MULTtheta_1, MULTtheta_2, MULTtheta3 and MULTpartcheck three times.
    ("MULTtheta_1", "MULTtheta1"),
    ("MULTtheta_2", "MULTtheta2"),
    ("MULTpartcheck", "MULTpartcheck1"),
];

/// Each comparator block of design `d` (a status that [`StatusExpr::block`] computes with
/// a comparator) under its thesis name, with the status it drives.
///
/// [`StatusExpr::block`]: engine::StatusExpr::block
pub(super) fn comparators(d: &engine::Design) -> impl Iterator<Item = (String, &'static str)> + '_ {
    d.statuses
        .iter()
        .filter(|s| s.expr.block().is_some())
        .map(|s| (comparator_name(s.name), s.name))
}

impl Unit {
    /// The output of any named block of the datapath: a register's `Q`, a core's `q`, a
    /// counter, a comparator's output (as 0 or 1), a ROM's word at the current address,
    /// MUX_EV0_x's output, or CHANGE_K's output.
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Unit};
    /// let mut u = Unit::new(&Config::default()).unwrap();
    /// u.load_points(&[[1.0, 2.0, 3.0]; 9]);
    /// assert_eq!(u.component("ROMy"), Ok(2.0f32.to_bits()));
    /// assert_eq!(u.component("I_CMP_9"), Ok(0));
    /// assert_eq!(u.component("MUX_EV0_1"), Ok(1.0f32.to_bits())); // SEL_EV0 low
    /// // A thesis name the model does not instantiate says why.
    /// assert!(u.component("MULT7_6").unwrap_err().to_string().contains("factoring"));
    /// ```
    pub fn component(&self, name: &str) -> Result<u32, NameError> {
        self.component_value(name)
            .ok_or_else(|| self.name_error(name, NameKind::Component))
    }

    fn component_value(&self, name: &str) -> Option<u32> {
        let name = BLOCK_ALIASES
            .iter()
            .find(|(a, _)| *a == name)
            .map(|(_, b)| *b)
            .or_else(|| {
                comparators(self.m.design())
                    .find(|(c, _)| c == name)
                    .map(|(_, s)| s)
            })
            .unwrap_or(name);
        // The Option lookups: a name that is no register is no error here.
        if let Some(v) = self
            .reg_word(name)
            .or_else(|| self.core_word(name))
            .or_else(|| self.counter_value(name))
        {
            return Some(v);
        }
        if self.m.design().status_id(name).is_some() {
            return self.signal_value(name).map(u32::from);
        }
        let m = &self.m;
        let d = m.design();
        let i_cnt = m.counters[d.counter_id("I_CNT")? as usize].q();
        let k_cnt = m.counters[d.counter_id("K_CNT")? as usize].q();
        match name {
            "ROMx" => Some(m.roms[0].q(i_cnt)),
            "ROMy" => Some(m.roms[1].q(i_cnt)),
            "ROMz" => Some(m.roms[2].q(i_cnt)),
            "CHANGE_K" => Some(crate::blocks::CHANGE_K::q(self.format, k_cnt)),
            _ => {
                let mux = d
                    .muxes
                    .iter()
                    .find(|x| x.name == name || x.inner == Some(name))?;
                let on = |s| m.control(s);
                // The inner multiplexer is the tree with its first select held low.
                let pick = if mux.inner == Some(name) {
                    mux.pick(|s| s != mux.sel[0] && on(s))
                } else {
                    mux.pick(on)
                };
                Some(match pick {
                    engine::MuxIn::Reg(r) => m.regs[r as usize].q(),
                    engine::MuxIn::Const(c) => m.statics().cfg.constants[c as usize],
                })
            }
        }
    }
}

/// Looks a name up at the top level, then in the first child that has it.
pub(super) fn lookup<T>(
    m: &Machine,
    name: &str,
    f: &dyn Fn(&Machine, &str) -> Option<T>,
) -> Option<T> {
    f(m, name).or_else(|| m.children.iter().find_map(|c| f(c, name)))
}
