//! A block's datapath entity, instance by instance from its design table.
//!
//! Every register is a `RegN` labelled with its thesis name whose `Q` is the signal
//! `<name>_Q`; every IP core an Intel-port component labelled with its name, `q` on
//! `<name>_q` (as the model's waveform names it); every counter a `Counter<N>` whose count
//! is `<name>_Q`; every status comparator (`I_CMP_9`, `K_CMP_6`, ...) drives the status
//! signal of the table (`I_EQS_9`, `K_GT_6`); the multiplexers, ROMs and CHANGE_K that
//! the registers' and cores' sources name are instantiated once each; child blocks are
//! instances of their own joining entity.

use std::fmt::Write as _;

use super::names::Region;
use super::{
    Block, VhdlError, core_entity, datapath_controls, datapath_statuses, has_b, port_list, q_bits,
    slv,
};
use crate::arith::OpKind;
use crate::blocks::{CMP_EQ, CounterN, comparator_name};
use crate::unit::engine::{Design, MuxIn, MuxSpec, Src, StatusExpr};
use crate::vectors::ROMS;

/// The write port of the loadable unit's ROMs (`--rom-ports`): `ROM_WE`, `ROM_ADDR`,
/// `ROM_X`, `ROM_Y`, `ROM_Z`, inputs of the datapath and of the top entity.
pub(crate) fn rom_write_ports() -> Vec<(String, &'static str, String)> {
    vec![
        ("ROM_WE".into(), "in", "std_logic".into()),
        ("ROM_ADDR".into(), "in", slv(4)),
        ("ROM_X".into(), "in", slv(32)),
        ("ROM_Y".into(), "in", slv(32)),
        ("ROM_Z".into(), "in", slv(32)),
    ]
}

/// The ROM axes (0 = ROMx, 1 = ROMy, 2 = ROMz) a design reads, in order.
pub(crate) fn rom_axes(d: &Design) -> Vec<u8> {
    let mut v: Vec<u8> = super::sources(d)
        .iter()
        .filter_map(|s| match s {
            Src::Rom(ax, _) => Some(*ax),
            _ => None,
        })
        .collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// The VHDL expression of a multiplexer input.
fn mux_input(d: &Design, i: MuxIn) -> String {
    match i {
        MuxIn::Reg(r) => format!("{}_Q", d.regs[r as usize].name),
        MuxIn::Const(k) => d.constants[k as usize].to_string(),
    }
}

/// A source that is the output of a block of its own (multiplexer, ROM, CHANGE_K).
struct Derived {
    src: Src,
    label: String,
    out: String,
    bits: u32,
}

struct Net<'a> {
    b: &'a Block<'a>,
    blocks: &'a [Block<'a>],
    region: Region,
    decls: String,
    body: String,
    derived: Vec<Derived>,
}

/// The datapath entity of block `b` (`blocks` gives its children's entities).
pub(crate) fn emit(b: &Block, blocks: &[Block], header: &str) -> Result<String, VhdlError> {
    let d = b.design();
    let name = format!("{}_DATAPATH", b.prefix);
    let mut net = Net {
        b,
        blocks,
        region: Region::new(format!("entity {name}")),
        decls: String::new(),
        body: String::new(),
        derived: Vec::new(),
    };
    // Ports.
    let mut ports: Vec<(String, &str, String)> = vec![
        ("CLOCK".into(), "in", "std_logic".into()),
        ("RESET".into(), "in", "std_logic".into()),
    ];
    for s in datapath_controls(d) {
        ports.push((d.signals[s as usize].into(), "in", "std_logic".into()));
    }
    for k in 0..b.inputs {
        ports.push((format!("V{}", k + 1), "in", slv(32)));
    }
    for s in datapath_statuses(b) {
        ports.push((s, "out", "std_logic".into()));
    }
    let cbits = b.st.counter_bits();
    for &r in &b.export_regs {
        let reg = &d.regs[r as usize];
        ports.push((format!("{}_Q", reg.name), "out", slv(reg.bits)));
    }
    for &c in &b.export_counters {
        ports.push((
            format!("{}_Q", d.counters[c as usize].name),
            "out",
            slv(cbits[c as usize]),
        ));
    }
    let axes = rom_axes(d);
    if !b.is_top && !axes.is_empty() {
        return Err(VhdlError(format!(
            "{}: only the unit itself may read ROMs",
            d.name
        )));
    }
    let generics: Vec<String> = if d.rom_ports {
        // The loadable unit: the ROMs' write port instead of their contents.
        for p in rom_write_ports() {
            ports.push(p);
        }
        Vec::new()
    } else {
        axes.iter()
            .map(|&ax| format!("{}_CONTENTS", ROMS[ax as usize].0))
            .collect()
    };
    for g in &generics {
        net.region.declare(g)?;
    }
    for p in &ports {
        net.region.declare(&p.0)?;
    }
    net.declarations()?;
    net.registers()?;
    net.cores()?;
    net.counters()?;
    net.statuses()?;
    net.derived_blocks()?;
    net.children()?;

    let mut s = String::new();
    let _ = writeln!(
        s,
        "-- {name}: the datapath of {} (thesis {}), every instance under its thesis name.",
        d.name,
        if b.is_top { "4.3.3" } else { "4.3.3.5" }
    );
    s.push_str(header);
    s.push_str(
        "\nlibrary ieee;\nuse ieee.std_logic_1164.all;\nuse ieee.numeric_std.all;\n\
         use work.normal_rtl_types.all;\n\n",
    );
    let _ = writeln!(s, "entity {name} is");
    if !generics.is_empty() {
        let g = generics
            .iter()
            .map(|g| format!("    {g} : ROM_ARRAY"))
            .collect::<Vec<_>>()
            .join(";\n");
        let _ = writeln!(s, "  generic (\n{g}\n  );");
    }
    let _ = write!(
        s,
        "  port (\n{}\n  );\nend entity {name};\n\narchitecture structure of {name} is\n\n{}\nbegin\n{}\nend architecture structure;\n",
        port_list(&ports),
        net.decls,
        net.body
    );
    Ok(s)
}

impl Net<'_> {
    fn design(&self) -> &Design {
        self.b.design()
    }

    fn signal(&mut self, name: &str, bits: u32, init: bool) -> Result<(), VhdlError> {
        self.region.declare(name)?;
        let init = if init { " := (others => '0')" } else { "" };
        let _ = writeln!(self.decls, "  signal {name} : {}{init};", slv(bits));
        Ok(())
    }

    /// Constants, configuration bits, the signals of every register, core and counter,
    /// and the IP core components.
    fn declarations(&mut self) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        let cfg = &self.b.st.cfg;
        if !d.constants.is_empty() {
            let _ = writeln!(self.decls, "  -- Constants (binary32).");
        }
        for (i, n) in d.constants.iter().enumerate() {
            self.region.declare(n)?;
            let w = cfg.constants[i];
            let _ = writeln!(
                self.decls,
                "  constant {n} : std_logic_vector(31 downto 0) := x\"{w:08X}\"; -- {:e}",
                f32::from_bits(w)
            );
        }
        if !d.cfg_names.is_empty() {
            let _ = writeln!(
                self.decls,
                "  -- Build options ('1' = on), fixed by the configuration."
            );
        }
        for (i, n) in d.cfg_names.iter().enumerate() {
            let c = format!("CFG_{n}");
            self.region.declare(&c)?;
            let v = if cfg.cfg_bits[i] { '1' } else { '0' };
            let _ = writeln!(self.decls, "  constant {c} : std_logic := '{v}';");
        }
        let _ = writeln!(self.decls, "  -- Register outputs.");
        for (i, r) in d.regs.iter().enumerate() {
            if !self.b.export_regs.contains(&(i as u16)) {
                self.signal(&format!("{}_Q", r.name), r.bits, true)?;
            }
        }
        let _ = writeln!(self.decls, "  -- IP core outputs.");
        for c in &d.cores {
            self.signal(&format!("{}_q", c.name), q_bits(c.kind), true)?;
        }
        let _ = writeln!(self.decls, "  -- Counter outputs.");
        let cbits = self.b.st.counter_bits().to_vec();
        for (i, c) in d.counters.iter().enumerate() {
            if !self.b.export_counters.contains(&(i as u16)) {
                self.signal(&format!("{}_Q", c.name), cbits[i], true)?;
            }
        }
        // The blocks the sources name, in order of first use.
        let mut srcs: Vec<Src> = d.regs.iter().map(|r| r.d).collect();
        for c in &d.cores {
            srcs.push(c.a);
            if has_b(c.kind) {
                srcs.push(c.b);
            }
        }
        for ch in &d.children {
            srcs.extend(ch.inputs.iter().copied());
        }
        for src in srcs {
            self.derive(src, &d)?;
        }
        if !self.derived.is_empty() {
            let _ = writeln!(self.decls, "  -- Multiplexer, ROM and CHANGE_K outputs.");
        }
        for i in 0..self.derived.len() {
            let (out, bits) = (self.derived[i].out.clone(), self.derived[i].bits);
            self.signal(&out, bits, false)?;
            if let Src::Mux(m) = self.derived[i].src
                && let Some(inner) = d.muxes[m as usize].inner
            {
                self.signal(&format!("{inner}_Q"), bits, false)?;
            }
        }
        // The children's outputs.
        for (ch, spec) in d.children.iter().enumerate() {
            let cb = &self.blocks[self.b.children[ch]];
            for &r in &cb.export_regs {
                let reg = &cb.design().regs[r as usize];
                self.signal(&format!("{}_{}", spec.name, reg.name), reg.bits, true)?;
            }
        }
        let mut kinds: Vec<OpKind> = Vec::new();
        for c in &d.cores {
            if !kinds.contains(&c.kind) {
                kinds.push(c.kind);
            }
        }
        let _ = writeln!(
            self.decls,
            "\n  -- The IP cores (ALTERA_FP_FUNCTIONS ports; LATENCY is the pipeline depth)."
        );
        for k in kinds {
            let e = core_entity(k);
            let b = if has_b(k) {
                "\n      b      : in  std_logic_vector(31 downto 0);"
            } else {
                ""
            };
            let _ = writeln!(
                self.decls,
                "  component {e} is\n    generic (LATENCY : positive);\n    port (\n\
                 \x20     clk    : in  std_logic;\n      areset : in  std_logic;\n\
                 \x20     en     : in  std_logic;\n      a      : in  std_logic_vector(31 downto 0);{b}\n\
                 \x20     q      : out {});\n  end component {e};",
                slv(q_bits(k))
            );
        }
        Ok(())
    }

    /// Registers a multiplexer, ROM or CHANGE_K for `src` if it needs one.
    fn derive(&mut self, src: Src, d: &Design) -> Result<(), VhdlError> {
        if self.derived.iter().any(|x| x.src == src) {
            return Ok(());
        }
        let (stem, bits) = match src {
            // A named multiplexer (MUX_EV0_1 feeds EV0_1).
            Src::Mux(m) => (d.muxes[m as usize].name.to_string(), 32),
            Src::CfgMux { reg, .. } => (format!("MUX_{}", d.regs[reg as usize].name), 32),
            Src::Rom(ax, c) => {
                let rom = ROMS[ax as usize].0;
                let first = !self
                    .derived
                    .iter()
                    .any(|x| matches!(x.src, Src::Rom(a, _) if a == ax));
                if first {
                    (rom.to_string(), 32)
                } else {
                    (format!("{rom}_{}", d.counters[c as usize].name), 32)
                }
            }
            Src::ChangeK(c) => {
                let first = !self
                    .derived
                    .iter()
                    .any(|x| matches!(x.src, Src::ChangeK(_)));
                if first {
                    ("CHANGE_K".to_string(), 32)
                } else {
                    (format!("CHANGE_K_{}", d.counters[c as usize].name), 32)
                }
            }
            _ => return Ok(()),
        };
        let mut label = stem.clone();
        let mut n = 2;
        while self.derived.iter().any(|x| x.label == label) {
            label = format!("{stem}_{n}");
            n += 1;
        }
        self.derived.push(Derived {
            src,
            out: format!("{label}_Q"),
            label,
            bits,
        });
        Ok(())
    }

    /// The VHDL name of a source and its width.
    fn expr(&self, s: Src) -> (String, u32) {
        let d = self.design();
        match s {
            Src::Reg(r) => {
                let reg = &d.regs[r as usize];
                (format!("{}_Q", reg.name), reg.bits)
            }
            Src::Core(c) => {
                let core = &d.cores[c as usize];
                (format!("{}_q", core.name), q_bits(core.kind))
            }
            Src::Const(k) => (d.constants[k as usize].to_string(), 32),
            Src::Input(k) => (format!("V{}", k + 1), 32),
            Src::Child(ch, r) => {
                let cb = &self.blocks[self.b.children[ch as usize]];
                let reg = &cb.design().regs[r as usize];
                (
                    format!("{}_{}", d.children[ch as usize].name, reg.name),
                    reg.bits,
                )
            }
            Src::Rom(..) | Src::ChangeK(_) | Src::Mux(_) | Src::CfgMux { .. } => {
                let x = self
                    .derived
                    .iter()
                    .find(|x| x.src == s)
                    .expect("every derived source has its block");
                (x.out.clone(), x.bits)
            }
        }
    }

    /// `e` (of `from` bits) as `to` bits: itself, its low bits, or a zero-extended copy in
    /// a signal of its own named after its user.
    fn fit(&mut self, e: String, from: u32, to: u32, user: &str) -> Result<String, VhdlError> {
        use std::cmp::Ordering::*;
        Ok(match from.cmp(&to) {
            Equal => e,
            Greater => format!("{e}({} downto 0)", to - 1),
            Less => {
                let n = format!("{user}_D");
                self.signal(&n, to, false)?;
                let _ = writeln!(
                    self.body,
                    "  {n} <= std_logic_vector(resize(unsigned({e}), {to}));"
                );
                n
            }
        })
    }

    /// Counter `c` as the 4-bit address of the ROM or CHANGE_K labelled `user`.
    fn counter_address(&mut self, d: &Design, c: u16, user: &str) -> Result<String, VhdlError> {
        let bits = self.b.st.counter_bits()[c as usize];
        let cnt = format!("{}_Q", d.counters[c as usize].name);
        self.fit(cnt, bits, 4, user)
    }

    fn registers(&mut self) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        let mut group = "";
        for r in &d.regs {
            if r.group != group {
                group = r.group;
                let _ = writeln!(self.body, "\n  -- Registers: {group}.");
            }
            self.region.declare(r.name)?;
            let (e, w) = self.expr(r.d);
            let dsrc = self.fit(e, w, r.bits, r.name)?;
            let _ = writeln!(
                self.body,
                "  {n} : entity work.RegN generic map (N => {b})\n    port map (Clk => CLOCK, Rst => {c}, Ld => {l}, D => {dsrc}, Q => {n}_Q);",
                n = r.name,
                b = r.bits,
                c = d.signals[r.clear as usize],
                l = d.signals[r.load as usize],
            );
        }
        Ok(())
    }

    fn cores(&mut self) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        let lat = self.b.st.cfg.latencies.clone();
        let mut group = "";
        for (i, c) in d.cores.iter().enumerate() {
            if c.group != group {
                group = c.group;
                let _ = writeln!(self.body, "\n  -- IP cores: {group}.");
            }
            self.region.declare(c.name)?;
            let (a, wa) = self.expr(c.a);
            let a = self.fit(a, wa, 32, &format!("{}_a", c.name))?;
            let mut ops = format!("a => {a}");
            if has_b(c.kind) {
                let (bb, wb) = self.expr(c.b);
                let bb = self.fit(bb, wb, 32, &format!("{}_b", c.name))?;
                let _ = write!(ops, ", b => {bb}");
            }
            let _ = writeln!(
                self.body,
                "  {n} : {e} generic map (LATENCY => {l})\n    port map (clk => CLOCK, areset => RESET, en => {en}, {ops}, q => {n}_q);",
                n = c.name,
                e = core_entity(c.kind),
                l = lat[i],
                en = d.signals[c.en as usize],
            );
        }
        Ok(())
    }

    fn counters(&mut self) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        let cbits = self.b.st.counter_bits().to_vec();
        let _ = writeln!(self.body, "\n  -- Counters.");
        for (i, c) in d.counters.iter().enumerate() {
            self.region.declare(c.name)?;
            let bits = cbits[i];
            let ent = CounterN::entity(bits);
            let ent = if CounterN::THESIS_WIDTHS.contains(&bits) {
                ent
            } else {
                format!("{ent} generic map (N => {bits})")
            };
            let _ = writeln!(
                self.body,
                "  {n} : entity work.{ent}\n    port map (Clk => CLOCK, Rst => {r}, Ld => {l}, I => {n}_Q);",
                n = c.name,
                r = d.signals[c.clear as usize],
                l = d.signals[c.inc as usize],
            );
        }
        Ok(())
    }

    /// An equality comparator of a counter with a constant, driving `status`.
    fn equality(&mut self, status: &str, counter: u16, k: u32) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        let label = comparator_name(status);
        self.region.declare(&label)?;
        let bits = self.b.st.counter_bits()[counter as usize];
        let cnt = format!("{}_Q", d.counters[counter as usize].name);
        let ent = CMP_EQ::entity(k);
        if CMP_EQ::THESIS.contains(&k) {
            let _ = writeln!(
                self.body,
                "  {label} : entity work.{ent} generic map (N => {bits})\n    port map (D => {cnt}, D_EQS_{k} => {status});"
            );
        } else {
            let _ = writeln!(
                self.body,
                "  {label} : entity work.{ent} generic map (N => {bits}, K => {k})\n    port map (D => {cnt}, D_EQS => {status});"
            );
        }
        Ok(())
    }

    fn statuses(&mut self) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        let _ = writeln!(self.body, "\n  -- Status signals.");
        for s in &d.statuses {
            match s.expr {
                StatusExpr::CounterEq(..)
                | StatusExpr::CounterEqLatency(..)
                | StatusExpr::CounterEqNLast(_) => {
                    let (c, k) = self
                        .b
                        .status_constant(s.expr)
                        .expect("a counter comparator");
                    self.equality(s.name, c, k)?;
                }
                StatusExpr::CounterGt6(c) => {
                    let label = comparator_name(s.name);
                    self.region.declare(&label)?;
                    let bits = self.b.st.counter_bits()[c as usize];
                    let cnt = format!("{}_Q", d.counters[c as usize].name);
                    let dd = self.fit(cnt, bits, 4, &label)?;
                    let _ = writeln!(
                        self.body,
                        "  {label} : entity work.CMP_GT_6\n    port map (D => {dd}, D_GT_6 => {});",
                        s.name
                    );
                }
                StatusExpr::RegIsOne(r) => {
                    // Bit 0 of the register equals 1.
                    let label = comparator_name(s.name);
                    self.region.declare(&label)?;
                    let reg = d.regs[r as usize].name;
                    let _ = writeln!(
                        self.body,
                        "  {label} : entity work.CMP_1 generic map (N => 1)\n    port map (D => {reg}_Q(0 downto 0), D_EQS_1 => {});",
                        s.name
                    );
                }
                StatusExpr::CoreBit(c) => {
                    let _ = writeln!(
                        self.body,
                        "  {} <= {}_q(0);",
                        s.name, d.cores[c as usize].name
                    );
                }
                StatusExpr::CfgBit(bit) => {
                    let _ = writeln!(
                        self.body,
                        "  {} <= CFG_{};",
                        s.name, d.cfg_names[bit as usize]
                    );
                }
                // Driven by the child instance; START is an input of the controller.
                StatusExpr::ChildDone(_) | StatusExpr::Start => {}
            }
        }
        for (name, c, k) in self.b.extra_cmps.clone() {
            self.equality(&name, c, k)?;
        }
        Ok(())
    }

    /// A named multiplexer: MUX_2TO1 on one select, MUX_4TO1 on two, and on three a
    /// MUX_2TO1 whose first select picks one input, fed on `D1` by the MUX_4TO1 `inner`
    /// of the other inputs (MUX_EV0_x after MUX_SV_x).
    fn mux(&mut self, d: &Design, m: &MuxSpec, label: &str, out: &str) -> Result<(), VhdlError> {
        let input = |i: MuxIn| mux_input(d, i);
        let sig = |s: u16| d.signals[s as usize];
        let mux4 = |this: &mut Self, label: &str, sel: [u16; 2], dd: &[MuxIn], out: &str| {
            let _ = writeln!(
                this.body,
                "  {label} : entity work.MUX_4TO1 generic map (N => 32)\n    port map (SEL(1) => {}, SEL(0) => {}, D1 => {}, D2 => {}, D3 => {}, D4 => {}, Q => {out});",
                sig(sel[1]),
                sig(sel[0]),
                input(dd[0]),
                input(dd[1]),
                input(dd[2]),
                input(dd[3])
            );
        };
        match (m.sel.len(), m.inner) {
            (1, _) => {
                let _ = writeln!(
                    self.body,
                    "  {label} : entity work.MUX_2TO1 generic map (N => 32)\n    port map (SEL => {}, D1 => {}, D2 => {}, Q => {out});",
                    sig(m.sel[0]),
                    input(m.d[0]),
                    input(m.d[1])
                );
            }
            (2, _) => mux4(self, label, [m.sel[0], m.sel[1]], &m.d, out),
            (3, Some(inner)) if (1..8).step_by(2).all(|i| m.d[i] == m.d[1]) => {
                self.region.declare(inner)?;
                let even: Vec<MuxIn> = m.d.iter().step_by(2).copied().collect();
                let inner_out = format!("{inner}_Q");
                mux4(self, inner, [m.sel[1], m.sel[2]], &even, &inner_out);
                let _ = writeln!(
                    self.body,
                    "  {label} : entity work.MUX_2TO1 generic map (N => 32)\n    port map (SEL => {}, D1 => {inner_out}, D2 => {}, Q => {out});",
                    sig(m.sel[0]),
                    input(m.d[1])
                );
            }
            _ => {
                return Err(VhdlError(format!(
                    "multiplexer {} has no VHDL form here",
                    m.name
                )));
            }
        }
        Ok(())
    }

    fn derived_blocks(&mut self) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        if !self.derived.is_empty() {
            let _ = writeln!(self.body, "\n  -- Multiplexers, ROMs, CHANGE_K.");
        }
        let list: Vec<(Src, String, String)> = self
            .derived
            .iter()
            .map(|x| (x.src, x.label.clone(), x.out.clone()))
            .collect();
        for (src, label, out) in list {
            self.region.declare(&label)?;
            match src {
                Src::Mux(m) => self.mux(&d, &d.muxes[m as usize], &label, &out)?,
                Src::CfgMux { .. } => {
                    // The build option selects: D2 when it is on.
                    let (bit, [d1, d2]) = src.cfg_mux().expect("a CfgMux");
                    let _ = writeln!(
                        self.body,
                        "  {label} : entity work.MUX_2TO1 generic map (N => 32)\n    port map (SEL => CFG_{}, D1 => {}, D2 => {}, Q => {out});",
                        d.cfg_names[bit],
                        mux_input(&d, d1),
                        mux_input(&d, d2)
                    );
                }
                Src::Rom(ax, c) if d.rom_ports => {
                    let a = self.counter_address(&d, c, &label)?;
                    let port = rom_write_ports()[2 + ax as usize].0.clone();
                    let _ = writeln!(
                        self.body,
                        "  {label} : entity work.ROM9_PORTS\n    port map (Clk => CLOCK, We => ROM_WE, WAddress => ROM_ADDR, D => {port},\n              Address => {a}, Q => {out});"
                    );
                }
                Src::Rom(ax, c) => {
                    let (rom, ent, _) = ROMS[ax as usize];
                    let a = self.counter_address(&d, c, &label)?;
                    let _ = writeln!(
                        self.body,
                        "  {label} : entity work.{ent} generic map ({rom} => {rom}_CONTENTS)\n    port map (Address => {a}, Q => {out});"
                    );
                }
                Src::ChangeK(c) => {
                    let a = self.counter_address(&d, c, &label)?;
                    let _ = writeln!(
                        self.body,
                        "  {label} : entity work.CHANGE_K\n    port map (D_4 => {a}, D_16 => {out});"
                    );
                }
                _ => unreachable!("only these sources have blocks"),
            }
        }
        Ok(())
    }

    fn children(&mut self) -> Result<(), VhdlError> {
        let d = self.b.st.design.clone();
        for (ch, spec) in d.children.iter().enumerate() {
            let cb = &self.blocks[self.b.children[ch]];
            self.region.declare(spec.name)?;
            let mut assoc = vec!["CLOCK => CLOCK".to_string(), "RESET => RESET".to_string()];
            if cb.has_start() {
                assoc.push(format!(
                    "{} => {}",
                    super::start_name(cb.design()),
                    d.signals[spec.start as usize]
                ));
            }
            for (k, &src) in spec.inputs.iter().enumerate() {
                let (e, w) = self.expr(src);
                let e = self.fit(e, w, 32, &format!("{}_V{}", spec.name, k + 1))?;
                assoc.push(format!("V{} => {e}", k + 1));
            }
            for &r in &cb.export_regs {
                let n = cb.design().regs[r as usize].name;
                assoc.push(format!("{n} => {}_{n}", spec.name));
            }
            assoc.push(format!("DONE => {}", self.b.child_done[ch]));
            let _ = writeln!(
                self.body,
                "\n  -- {}: a {} block.\n  {} : entity work.{}\n    port map (\n      {});",
                spec.name,
                cb.prefix,
                spec.name,
                cb.prefix,
                assoc.join(",\n      ")
            );
        }
        Ok(())
    }
}
