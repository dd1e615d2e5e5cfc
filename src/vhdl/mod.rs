//! The unit as VHDL-2008, written from the same design tables the models run.
//!
//! [`emit`] reads a [`Hardware`] (the design tables of `src/unit/design.rs` under one
//! [`crate::unit::Config`]) and writes, for the unit and for every child block
//! (NORM_COMPUTATION), a datapath entity whose instances and signals carry the thesis's
//! names, a controller entity that is one state machine with the table's rows as its
//! states, and an entity joining the two; the unit's is the top entity
//! `normal_estimation`. Nothing is written per signal by hand: registers, IP cores,
//! counters, status comparators, multiplexers, ROMs, states and child blocks all come
//! from the tables, so a block added to a table comes out in the VHDL.
//!
//! What the VHDL means is what the cycle-accurate [`crate::unit::Unit`] does, edge for edge:
//!
//! - registers (`RegN`) and counters (`Counter3`..`Counter8`) clock on the rising edge,
//!   clear before load or increment, and power up cleared;
//! - the controller's outputs are functions of its state only; the state register is
//!   reset asynchronously by `RESET` to S0, as are the IP pipelines (`areset`);
//! - a wait state stays until its counter equals the latency the state counts to (the
//!   slowest core it enables), tested by an equality comparator on the counter; a state
//!   that waits for a child stays until the child's DONE;
//! - a child block (gated) is held in S0 while its START is low.
//!
//! The IP cores are components with the ports of Intel's ALTERA_FP_FUNCTIONS (`clk`,
//! `areset`, `en`, `a`, `b`, `q`) and a `LATENCY` generic, so that generated Intel cores
//! can replace the behavioural models of `hdl/cores/` in Quartus.

mod blocks;
mod controller;
pub mod cores;
mod datapath;
mod names;

use std::fmt::{self, Write as _};
use std::sync::Arc;

use crate::arith::{Conditioning, Format, OpKind, Rounding};
use crate::unit::Hardware;
use crate::unit::engine::{Design, Next, PlanStatus, Src, Static, StatusExpr};
use crate::vectors::GeneratedFile;

pub use names::is_basic_identifier;

/// The command that regenerates the committed VHDL in `hdl/gen/`.
pub const COMMAND: &str = "cargo run --release -- vhdl --out hdl/gen";

/// The top entity's name.
pub const TOP_ENTITY: &str = "normal_estimation";

/// A configuration the VHDL cannot express, or a design whose names VHDL cannot take.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VhdlError(pub String);

impl fmt::Display for VhdlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for VhdlError {}

/// The entity of each IP core kind: Intel's ALTERA_FP_FUNCTIONS functions, as the
/// behavioural models in `hdl/cores/` name them ([`cores::CORES`]).
pub fn core_entity(kind: OpKind) -> &'static str {
    cores::core_model(kind).entity
}

/// Whether a core of `kind` has a `b` operand (square root and absolute value do not).
pub fn has_b(kind: OpKind) -> bool {
    cores::core_model(kind).has_b
}

/// The width of a core's `q`: one bit for a comparator, a word otherwise.
pub fn q_bits(kind: OpKind) -> u32 {
    cores::core_model(kind).q_bits
}

/// The width in bits of the `STATE` number of a controller with `states` states.
pub fn state_bits(states: usize) -> u32 {
    (usize::BITS - states.saturating_sub(1).leading_zeros()).max(1)
}

/// The VHDL files of the unit under `hw`'s configuration, each with its name (no
/// directories): the package `normal_rtl_types`, the basic blocks, every block's datapath,
/// controller and joining entity, the top entity [`TOP_ENTITY`], a GTKWave translate file
/// per controller (`<block>_states.txt`: the `STATE` numbers as names) and
/// `compile_order.txt`, and [`SYNTH_TOP`] for synthesis. The IP core models (`hdl/cores/`)
/// are not among them ([`cores`] writes them).
///
/// Fails for a configuration other than binary32 with Intel's arithmetic (round to
/// nearest even, flush of subnormals both ways, NaN 0x7FC00000), which the cores model,
/// or for a design name that is no VHDL identifier or collides with another.
pub fn emit(hw: &Hardware) -> Result<Vec<GeneratedFile>, VhdlError> {
    let a = hw.arith().config();
    if a.format != Format::Binary32 {
        return Err(VhdlError(format!(
            "the VHDL datapath is binary32 (the Intel cores' single precision); the format \
             {:?} has no VHDL",
            a.format
        )));
    }
    if a.rounding != Rounding::NearestEven {
        return Err(VhdlError(format!(
            "the Intel cores round to nearest even only, not {:?}",
            a.rounding
        )));
    }
    if a.conditioning != Conditioning::INTEL {
        return Err(VhdlError(
            "the VHDL core models flush subnormals both ways and give the NaN 0x7FC00000 \
             (Intel's conditioning); this configuration differs"
                .into(),
        ));
    }
    let top = hw.unit_statics();
    let blocks = collect(top)?;
    let header = header(hw);
    let mut files: Vec<GeneratedFile> = blocks::files()
        .into_iter()
        .map(|(n, contents)| GeneratedFile {
            path: n.to_string(),
            contents,
        })
        .collect();
    let mut order: Vec<String> = files.iter().map(|f| f.path.clone()).collect();
    order.push("../cores/*.vhd".into());
    // Children before their parents, as VHDL analysis needs them.
    for b in blocks.iter().rev() {
        let lower = b.prefix.to_ascii_lowercase();
        let dp = datapath::emit(b, &blocks, &header)?;
        let ctl = controller::emit(b, &header)?;
        let wrap = if b.is_top {
            top_entity(b, &header)?
        } else {
            child_entity(b, &header)?
        };
        let wrap_name = if b.is_top {
            TOP_ENTITY.to_string()
        } else {
            lower.clone()
        };
        for (path, contents) in [
            (format!("{lower}_datapath.vhd"), dp),
            (format!("{lower}_controller.vhd"), ctl),
            (format!("{wrap_name}.vhd"), wrap),
        ] {
            order.push(path.clone());
            files.push(GeneratedFile { path, contents });
        }
        files.push(GeneratedFile {
            path: format!("{lower}_states.txt"),
            contents: translate_file(&b.st.design),
        });
        // The loadable unit has no ROM contents to fix.
        if b.is_top && !b.design().rom_ports {
            files.push(GeneratedFile {
                path: format!("{SYNTH_TOP}.vhd"),
                contents: synth_top(b, &header),
            });
        }
    }
    let mut o = String::from(
        "# The order in which to analyse the unit's VHDL (VHDL-2008), one file per line,\n\
         # relative to this directory; ../cores/*.vhd are the IP core models.\n",
    );
    for p in &order {
        let _ = writeln!(o, "{p}");
    }
    files.push(GeneratedFile {
        path: "compile_order.txt".into(),
        contents: o,
    });
    Ok(files)
}

/// A GTKWave translate filter file for a controller's `STATE`: each state's number in
/// hexadecimal (GTKWave's default display, as many digits as the vector needs), then its
/// name.
pub fn translate_file(d: &Design) -> String {
    let digits = state_bits(d.states.len()).div_ceil(4) as usize;
    d.states
        .iter()
        .enumerate()
        .map(|(i, s)| format!("{i:0digits$X} {}\n", s.name))
        .collect()
}

/// The comment lines at the head of every generated file.
fn header(hw: &Hardware) -> String {
    let mut s = String::new();
    let default = *hw.config() == crate::unit::Config::default();
    if default {
        let _ = writeln!(
            s,
            "-- Generated by `{COMMAND}` from the design tables (src/unit/design.rs); do not edit."
        );
    } else {
        let _ = writeln!(
            s,
            "-- Generated by `normal-rtl vhdl` from the design tables with a configuration other\n\
             -- than the default; do not edit."
        );
    }
    let _ = writeln!(s, "-- Configuration:");
    for (k, v) in crate::vectors::describe_config(hw.config()) {
        let _ = writeln!(s, "--   {k} = {v}");
    }
    s
}

/// One design under one configuration, with the names its VHDL gives it.
pub(crate) struct Block<'a> {
    /// The design and its configuration.
    pub st: &'a Arc<Static>,
    /// `NE1` or `NORM_COMPUTATION`: the datapath is `<prefix>_DATAPATH`, the controller
    /// `<prefix>_CONTROLLER`, a child's joining entity `<prefix>`.
    pub prefix: String,
    /// Whether this is the unit (its joining entity is [`TOP_ENTITY`]).
    pub is_top: bool,
    /// Index into the block list of each child.
    pub children: Vec<usize>,
    /// Registers whose `Q` leaves the block (a parent reads them, or a top port shows
    /// them), in the order of the design.
    pub export_regs: Vec<u16>,
    /// Counters whose count leaves the datapath.
    pub export_counters: Vec<u16>,
    /// Input ports `V1`, `V2`, ... (the design's `Src::Input`s).
    pub inputs: usize,
    /// For each state, the status its transition waits for (a wait's comparator or a
    /// child's DONE), if it waits.
    pub wait_status: Vec<Option<String>>,
    /// Comparators a wait needs that no status of the table provides: (status name,
    /// counter, constant).
    pub extra_cmps: Vec<(String, u16, u32)>,
    /// For each child, the status that carries its DONE.
    pub child_done: Vec<String>,
}

impl Block<'_> {
    pub fn design(&self) -> &Design {
        &self.st.design
    }
    /// Whether the block has a START input (a gated child, or a table that reads it).
    pub fn has_start(&self) -> bool {
        let d = self.design();
        d.gated || d.statuses.iter().any(|s| s.expr == StatusExpr::Start)
    }
    /// The constant a status comparator compares its counter with under this
    /// configuration, as the engine resolves it.
    pub fn status_constant(&self, e: StatusExpr) -> Option<(u16, u32)> {
        match e.resolve(&self.st.cfg) {
            PlanStatus::CounterEq(c, k) => Some((c, k)),
            _ => None,
        }
    }
}

/// Every source a design reads: register inputs, core operands, child inputs.
pub(crate) fn sources(d: &Design) -> Vec<Src> {
    let mut v: Vec<Src> = d.regs.iter().map(|r| r.d).collect();
    for c in &d.cores {
        v.push(c.a);
        if has_b(c.kind) {
            v.push(c.b);
        }
    }
    for ch in &d.children {
        v.extend(ch.inputs.iter().copied());
    }
    v
}

/// The blocks of the unit, the unit first, each distinct child (design and configuration)
/// once, children after the blocks that contain them.
fn collect(top: &Arc<Static>) -> Result<Vec<Block<'_>>, VhdlError> {
    let mut list: Vec<&Arc<Static>> = vec![top];
    let mut i = 0;
    while i < list.len() {
        for ch in list[i].children() {
            if !list.iter().any(|s| Arc::ptr_eq(s, ch)) {
                list.push(ch);
            }
        }
        i += 1;
    }
    // Exports: the registers of a child that a parent reads.
    let mut export_regs: Vec<Vec<u16>> = vec![Vec::new(); list.len()];
    let index = |s: &Arc<Static>| list.iter().position(|t| Arc::ptr_eq(t, s)).unwrap();
    for st in &list {
        for src in sources(&st.design) {
            if let Src::Child(ch, r) = src {
                let k = index(&st.children()[ch as usize]);
                if !export_regs[k].contains(&r) {
                    export_regs[k].push(r);
                }
            }
        }
    }
    let mut export_counters = vec![Vec::new(); list.len()];
    // The top entity's ports (see `top_entity`).
    {
        let d = &top.design;
        for n in TOP_REGS {
            let r = d
                .reg_id(n)
                .ok_or_else(|| VhdlError(format!("the unit has no register {n}")))?;
            export_regs[0].push(r);
        }
        for n in TOP_COUNTERS {
            let c = d
                .counter_id(n)
                .ok_or_else(|| VhdlError(format!("the unit has no counter {n}")))?;
            export_counters[0].push(c);
        }
    }
    let mut names: Vec<String> = Vec::new();
    let mut blocks = Vec::new();
    for (k, st) in list.iter().enumerate() {
        let d = &st.design;
        let mut prefix = d.name.to_string();
        let mut n = 2;
        while names.contains(&prefix) {
            prefix = format!("{}_{n}", d.name);
            n += 1;
        }
        names.push(prefix.clone());
        let mut regs = export_regs[k].clone();
        regs.sort_unstable();
        let inputs = sources(d)
            .iter()
            .filter_map(|s| match s {
                Src::Input(i) => Some(*i as usize + 1),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        let mut b = Block {
            st,
            prefix,
            is_top: k == 0,
            children: st.children().iter().map(index).collect(),
            export_regs: regs,
            export_counters: export_counters[k].clone(),
            inputs,
            wait_status: Vec::new(),
            extra_cmps: Vec::new(),
            child_done: Vec::new(),
        };
        resolve_waits(&mut b)?;
        blocks.push(b);
    }
    Ok(blocks)
}

/// The registers the top entity's ports NX, NY, NZ show.
const TOP_REGS: [&str; 3] = ["NX", "NY", "NZ"];
/// The counters the top entity's ports K and N_ITER are made of.
const TOP_COUNTERS: [&str; 2] = ["K_CNT", "N_CNT"];
/// The status that says the iteration ran (N_ITER is 0 otherwise).
const TOP_RAN: &str = "K_GT_6";

/// Finds, for every waiting state, the status its transition tests: a status comparator
/// of the table on the same counter and constant, else a new comparator named like the
/// thesis's (`OP3_EQS_20` for OP3_CNT and 20); and each child's DONE status.
fn resolve_waits(b: &mut Block) -> Result<(), VhdlError> {
    let d = &b.st.design;
    for ch in 0..d.children.len() {
        let name = d
            .statuses
            .iter()
            .find(|s| s.expr == StatusExpr::ChildDone(ch as u8))
            .map(|s| s.name.to_string())
            .unwrap_or_else(|| format!("DONE_{}", d.children[ch].name));
        b.child_done.push(name);
    }
    for (i, s) in d.states.iter().enumerate() {
        let w = match s.next {
            Next::Wait { counter, .. } => {
                let target = b.st.wait_target(i as u16);
                let found = d
                    .statuses
                    .iter()
                    .find(|st| b.status_constant(st.expr) == Some((counter, target)));
                Some(match found {
                    Some(st) => st.name.to_string(),
                    None => {
                        let cname = d.counters[counter as usize].name;
                        let stem = cname.strip_suffix("_CNT").unwrap_or(cname);
                        let name = format!("{stem}_EQS_{target}");
                        if !b.extra_cmps.iter().any(|e| e.0 == name) {
                            b.extra_cmps.push((name.clone(), counter, target));
                        }
                        name
                    }
                })
            }
            Next::WaitChild { child, .. } => Some(b.child_done[child as usize].clone()),
            _ => None,
        };
        b.wait_status.push(w);
    }
    Ok(())
}

/// The control signals a block's datapath reads (the others only leave the block, as
/// DONE does).
pub(crate) fn datapath_controls(d: &Design) -> Vec<u16> {
    let mut used = vec![false; d.signals.len()];
    for r in &d.regs {
        used[r.load as usize] = true;
        used[r.clear as usize] = true;
    }
    for c in &d.counters {
        used[c.inc as usize] = true;
        used[c.clear as usize] = true;
    }
    for c in &d.cores {
        used[c.en as usize] = true;
    }
    for ch in &d.children {
        used[ch.start as usize] = true;
    }
    for s in sources(d) {
        if let Src::Mux(m) = s {
            for &sel in &d.muxes[m as usize].sel {
                used[sel as usize] = true;
            }
        }
    }
    (0..d.signals.len() as u16)
        .filter(|&s| used[s as usize])
        .collect()
}

/// The statuses the datapath computes (all but START, an input of the block), then the
/// comparators only the waits need.
pub(crate) fn datapath_statuses(b: &Block) -> Vec<String> {
    let d = b.design();
    let mut v: Vec<String> = d
        .statuses
        .iter()
        .filter(|s| s.expr != StatusExpr::Start)
        .map(|s| s.name.to_string())
        .collect();
    v.extend(b.extra_cmps.iter().map(|e| e.0.clone()));
    for c in &b.child_done {
        if !v.contains(c) {
            v.push(c.clone());
        }
    }
    v
}

/// The statuses the controller reads, in order of first use.
pub(crate) fn controller_statuses(b: &Block) -> Vec<String> {
    let d = b.design();
    let mut v: Vec<String> = Vec::new();
    let mut add = |s: &str| {
        if !v.iter().any(|x| x == s) {
            v.push(s.to_string());
        }
    };
    for (i, s) in d.states.iter().enumerate() {
        if let Next::Cond(list, _) = &s.next {
            // START is an input of its own.
            for (st, _) in list {
                let spec = &d.statuses[*st as usize];
                if spec.expr != StatusExpr::Start {
                    add(spec.name);
                }
            }
        }
        if let Some(w) = &b.wait_status[i] {
            add(w);
        }
    }
    v
}

/// The name of the START status, if the table has one, else `START`.
pub(crate) fn start_name(d: &Design) -> &'static str {
    d.statuses
        .iter()
        .find(|s| s.expr == StatusExpr::Start)
        .map_or("START", |s| s.name)
}

/// The DONE control signal, checked to be asserted in the DONE state and nowhere else,
/// so that it is the block's DONE output.
fn done_signal(d: &Design) -> Result<u16, VhdlError> {
    let s = d
        .signal_id("DONE")
        .ok_or_else(|| VhdlError(format!("{} has no DONE signal", d.name)))?;
    for (i, st) in d.states.iter().enumerate() {
        if st.asserts.contains(&s) != (i == d.done_state as usize) {
            return Err(VhdlError(format!(
                "{}: DONE is asserted in {} but the DONE state is {}",
                d.name, st.name, d.states[d.done_state as usize].name
            )));
        }
    }
    Ok(s)
}

/// A VHDL port list: `name : mode type` lines joined.
pub(crate) fn port_list(ports: &[(String, &str, String)]) -> String {
    let w = ports.iter().map(|p| p.0.len()).max().unwrap_or(0);
    let lines: Vec<String> = ports
        .iter()
        .map(|(n, m, t)| format!("    {n:<w$} : {m:<3} {t}"))
        .collect();
    lines.join(";\n")
}

/// `std_logic_vector(n - 1 downto 0)`, or `std_logic` where `scalar` and one bit.
pub(crate) fn slv(bits: u32) -> String {
    format!("std_logic_vector({} downto 0)", bits - 1)
}

/// The signals between a block's datapath and controller, declared in the entity that
/// joins them, and the two instances.
fn join(b: &Block, region: &mut names::Region) -> Result<(String, String), VhdlError> {
    let d = b.design();
    let mut decls = String::new();
    let mut body = String::new();
    let done = done_signal(d)?;
    let _ = writeln!(decls, "  -- Control signals (controller to datapath).");
    for (i, s) in d.signals.iter().enumerate() {
        if i as u16 == done {
            continue;
        }
        region.declare(s)?;
        let _ = writeln!(decls, "  signal {s} : std_logic;");
    }
    let statuses = datapath_statuses(b);
    let _ = writeln!(decls, "  -- Status signals (datapath to controller).");
    for s in &statuses {
        region.declare(s)?;
        let _ = writeln!(decls, "  signal {s} : std_logic;");
    }
    let dp = format!("{}_DATAPATH", b.prefix);
    let ctl = format!("{}_CONTROLLER", b.prefix);
    region.declare("DATAPATH")?;
    region.declare("CONTROLLER")?;
    // The datapath: its ports have the names of the signals they carry.
    let mut dp_map: Vec<String> = vec!["CLOCK".into(), "RESET".into()];
    for s in datapath_controls(d) {
        dp_map.push(d.signals[s as usize].to_string());
    }
    for k in 0..b.inputs {
        dp_map.push(format!("V{}", k + 1));
    }
    dp_map.extend(statuses.iter().cloned());
    let mut dp_extra: Vec<(String, String)> = Vec::new();
    for &r in &b.export_regs {
        let n = d.regs[r as usize].name;
        dp_extra.push((format!("{n}_Q"), n.to_string()));
    }
    for &c in &b.export_counters {
        let n = d.counters[c as usize].name;
        dp_extra.push((format!("{n}_Q"), format!("{n}_Q")));
    }
    if d.rom_ports {
        dp_map.extend(datapath::rom_write_ports().into_iter().map(|p| p.0));
    }
    let generics = if b.is_top && !d.rom_ports {
        datapath::rom_axes(d)
            .iter()
            .map(|&ax| {
                let rom = crate::vectors::ROMS[ax as usize].0;
                format!("{rom}_CONTENTS => {rom}")
            })
            .collect::<Vec<_>>()
    } else {
        Vec::new()
    };
    let _ = writeln!(body, "  DATAPATH : entity work.{dp}");
    if !generics.is_empty() {
        let _ = writeln!(body, "    generic map ({})", generics.join(", "));
    }
    let mut assoc: Vec<String> = dp_map.iter().map(|n| format!("{n} => {n}")).collect();
    assoc.extend(dp_extra.iter().map(|(p, a)| format!("{p} => {a}")));
    let _ = writeln!(
        body,
        "    port map (\n      {});\n",
        assoc.join(",\n      ")
    );
    let mut cmap: Vec<String> = vec!["CLOCK".into(), "RESET".into()];
    if b.has_start() {
        cmap.push(start_name(d).to_string());
    }
    cmap.extend(controller_statuses(b));
    for s in &d.signals {
        cmap.push(s.to_string());
    }
    let _ = writeln!(body, "  CONTROLLER : entity work.{ctl}");
    let _ = writeln!(
        body,
        "    port map (\n      {});",
        cmap.iter()
            .map(|n| format!("{n} => {n}"))
            .collect::<Vec<_>>()
            .join(",\n      ")
    );
    Ok((decls, body))
}

/// A child block's joining entity (NORM_COMPUTATION): CLOCK, RESET, START, the inputs
/// `V1`.., the exported registers and DONE.
fn child_entity(b: &Block, header: &str) -> Result<String, VhdlError> {
    let d = b.design();
    let mut region = names::Region::new(format!("entity {}", b.prefix));
    let mut ports: Vec<(String, &str, String)> = vec![
        ("CLOCK".into(), "in", "std_logic".into()),
        ("RESET".into(), "in", "std_logic".into()),
    ];
    if b.has_start() {
        ports.push((start_name(d).into(), "in", "std_logic".into()));
    }
    for k in 0..b.inputs {
        ports.push((format!("V{}", k + 1), "in", slv(32)));
    }
    for &r in &b.export_regs {
        let reg = &d.regs[r as usize];
        ports.push((reg.name.into(), "out", slv(reg.bits)));
    }
    ports.push(("DONE".into(), "out", "std_logic".into()));
    for p in &ports {
        region.declare(&p.0)?;
    }
    let (decls, body) = join(b, &mut region)?;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "-- {}: its datapath and controller, joined (thesis 4.3.3.5).",
        b.prefix
    );
    s.push_str(header);
    let _ = write!(
        s,
        "\nlibrary ieee;\nuse ieee.std_logic_1164.all;\n\nentity {p} is\n  port (\n{}\n  );\nend entity {p};\n\n\
         architecture structure of {p} is\n{decls}begin\n{body}end architecture structure;\n",
        port_list(&ports),
        p = b.prefix
    );
    Ok(s)
}

/// The ports of the top entity [`TOP_ENTITY`] (and of [`SYNTH_TOP`]).
fn top_ports() -> Vec<(String, &'static str, String)> {
    vec![
        ("CLOCK".into(), "in", "std_logic".into()),
        ("RESET".into(), "in", "std_logic".into()),
        ("DONE".into(), "out", "std_logic".into()),
        ("NX".into(), "out", slv(32)),
        ("NY".into(), "out", slv(32)),
        ("NZ".into(), "out", slv(32)),
        ("K".into(), "out", slv(4)),
        ("N_ITER".into(), "out", slv(9)),
    ]
}

/// The entity `hdl/synth.sh` synthesises: [`TOP_ENTITY`] with the ROM contents of the
/// test vector [`SYNTH_VECTOR`] and the same ports, without generics.
pub const SYNTH_TOP: &str = "synth_top";

/// The test vector whose ROM contents [`SYNTH_TOP`] takes from the package `rom_vectors`
/// (`vectors/rom_vectors.vhd`): thesis region 1.
pub const SYNTH_VECTOR: &str = "region_1";

/// [`SYNTH_TOP`]'s file: the top entity instantiated with the ROM constants of
/// [`SYNTH_VECTOR`] (`X_ROM_region_1`, ...), its ports passed through. It is not in
/// `compile_order.txt`, since it needs the vectors' package.
fn synth_top(b: &Block, header: &str) -> String {
    let ports = top_ports();
    let generics: Vec<String> = datapath::rom_axes(b.design())
        .iter()
        .map(|&ax| {
            let (generic, rom, _) = crate::vectors::ROMS[ax as usize];
            format!("{generic} => {rom}_{SYNTH_VECTOR}")
        })
        .collect();
    let assoc: Vec<String> = ports
        .iter()
        .map(|p| format!("{n} => {n}", n = p.0))
        .collect();
    let mut s = format!(
        "-- {SYNTH_TOP}: {TOP_ENTITY} with the ROM contents of {SYNTH_VECTOR} (package rom_vectors,\n\
         -- vectors/rom_vectors.vhd), a top entity without generics for synthesis (hdl/synth.sh).\n"
    );
    s.push_str(header);
    let _ = write!(
        s,
        "\nlibrary ieee;\nuse ieee.std_logic_1164.all;\nuse work.normal_rtl_types.all;\nuse work.rom_vectors.all;\n\n\
         entity {SYNTH_TOP} is\n  port (\n{}\n  );\nend entity {SYNTH_TOP};\n\n\
         architecture structure of {SYNTH_TOP} is\nbegin\n  NE1 : entity work.{TOP_ENTITY}\n\
         \x20   generic map ({})\n    port map ({});\nend architecture structure;\n",
        port_list(&ports),
        generics.join(", "),
        wrapped(&assoc, 14, 90)
    );
    s
}

/// `items` joined by `, `, broken before an item that would end past column `width`, the
/// next line indented by `indent` spaces.
fn wrapped(items: &[String], indent: usize, width: usize) -> String {
    let mut s = String::new();
    let mut col = indent;
    for (i, it) in items.iter().enumerate() {
        if i > 0 {
            if col + 2 + it.len() + 1 > width {
                let _ = write!(s, ",\n{:indent$}", "");
                col = indent;
            } else {
                s.push_str(", ");
                col += 2;
            }
        }
        s.push_str(it);
        col += it.len();
    }
    s
}

/// The top entity [`TOP_ENTITY`]: the thesis's NE1 interface (CLOCK, RESET) and the
/// results DONE, NX, NY, NZ, K (K_CNT) and N_ITER (the iterations the model reports: N_CNT
/// + 1 when the iteration ran, K_GT_6, else 0).
fn top_entity(b: &Block, header: &str) -> Result<String, VhdlError> {
    let d = b.design();
    let mut region = names::Region::new(format!("entity {TOP_ENTITY}"));
    let generics: Vec<String> = if d.rom_ports {
        Vec::new()
    } else {
        datapath::rom_axes(d)
            .iter()
            .map(|&ax| crate::vectors::ROMS[ax as usize].0.to_string())
            .collect()
    };
    for g in &generics {
        region.declare(g)?;
    }
    let k_cnt = d.counter_id("K_CNT").expect("collect checked K_CNT");
    let n_cnt = d.counter_id("N_CNT").expect("collect checked N_CNT");
    let cbits = b.st.counter_bits();
    let mut ports = top_ports();
    if d.rom_ports {
        // The loadable unit's ports, in the order its bench drives them.
        ports.extend(datapath::rom_write_ports());
        ports.push((start_name(d).into(), "in", "std_logic".into()));
    }
    for p in &ports {
        region.declare(&p.0)?;
    }
    if d.status_id(TOP_RAN).is_none() {
        return Err(VhdlError(format!("the unit has no status {TOP_RAN}")));
    }
    for (r, n) in TOP_REGS.iter().zip(["NX", "NY", "NZ"]) {
        let id = d.reg_id(r).expect("collect checked the registers");
        if d.regs[id as usize].bits != 32 || *r != n {
            return Err(VhdlError(format!("{r} is not a 32-bit register")));
        }
    }
    let (mut decls, mut body) = join(b, &mut region)?;
    for (c, n) in [(k_cnt, "K_CNT"), (n_cnt, "N_CNT")] {
        region.declare(&format!("{n}_Q"))?;
        let _ = writeln!(decls, "  signal {n}_Q : {};", slv(cbits[c as usize]));
    }
    let _ = write!(
        body,
        "\n  -- K is K_CNT's value; N_ITER the iterations the model reports: N_CNT + 1 once\n\
         \x20 -- the iteration has run (more than six points, {TOP_RAN}), else 0.\n\
         \x20 K      <= std_logic_vector(resize(unsigned(K_CNT_Q), 4));\n\
         \x20 N_ITER <= std_logic_vector(resize(unsigned(N_CNT_Q), 9) + 1) when {TOP_RAN} = '1'\n\
         \x20           else (others => '0');\n"
    );
    let mut s = String::new();
    if d.rom_ports {
        let _ = writeln!(
            s,
            "-- {TOP_ENTITY}: the normal-estimation unit (thesis 4.3.3), its datapath and\n\
             -- controller joined through the NE1 interface (CLOCK, RESET), its ROMs loaded\n\
             -- through ROM_WE, ROM_ADDR, ROM_X, ROM_Y, ROM_Z and each run begun by START\n\
             -- (--rom-ports; the cycle convention is in hdl/README.md)."
        );
    } else {
        let _ = writeln!(
            s,
            "-- {TOP_ENTITY}: the normal-estimation unit (thesis 4.3.3), its datapath and\n\
             -- controller joined through the NE1 interface (CLOCK, RESET), with the ROM\n\
             -- contents as generics."
        );
    }
    s.push_str(header);
    let gens = if generics.is_empty() {
        String::new()
    } else {
        format!(
            "  generic (\n{}\n  );\n",
            generics
                .iter()
                .map(|g| format!("    {g} : ROM_ARRAY"))
                .collect::<Vec<_>>()
                .join(";\n")
        )
    };
    let _ = write!(
        s,
        "\nlibrary ieee;\nuse ieee.std_logic_1164.all;\nuse ieee.numeric_std.all;\nuse work.normal_rtl_types.all;\n\n\
         entity {TOP_ENTITY} is\n{gens}  port (\n{}\n  );\nend entity {TOP_ENTITY};\n\n\
         architecture structure of {TOP_ENTITY} is\n{decls}begin\n{body}end architecture structure;\n",
        port_list(&ports)
    );
    Ok(s)
}
