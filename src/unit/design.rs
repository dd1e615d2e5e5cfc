//! The datapath and controller of the normal-estimation unit (thesis 4.3.3) and of
//! NORM_COMPUTATION (4.3.3.5), as [`Design`] tables.
//!
//! Every register, IP instance and counter keeps its thesis name. Where the OCR of the
//! thesis tables garbles a row, the prose decides; each such decision is a comment at the
//! line it concerns. Names the thesis does not print (it describes an operation without
//! naming its block) are marked "not named in the thesis".

use std::sync::{Arc, OnceLock};

use super::engine::{
    ChildSpec, CoreSpec, CounterSpec, Design, MuxIn, MuxSpec, Next, Phase, RegSpec, Src, StateSpec,
    StatusExpr, StatusSpec,
};
use crate::arith::OpKind;

/// Constants of the unit, by index into `Design::constants`.
pub mod konst {
    /// CONSTANT_1: 1/9 (4.3.3.1).
    pub const INV9: u16 = 0;
    /// CONSTANT_2: d_THR squared (4.3.3.2).
    pub const DTHR2: u16 = 1;
    /// CONSTANT_5: delta (4.3.3.4).
    pub const DELTA: u16 = 2;
    /// CONSTANT_6: sigma (4.3.3.4).
    pub const SIGMA: u16 = 3;
    /// The first EV0 component, x (MUX_EV0_1's `D1`).
    pub const EV0_X: u16 = 4;
    /// The first EV0 component, y.
    pub const EV0_Y: u16 = 5;
    /// The first EV0 component, z.
    pub const EV0_Z: u16 = 6;
    /// The constant 0 (+0.0).
    pub const ZERO: u16 = 7;
    /// CONSTANT_7: 2.0, for the determinant's doubled term.
    pub const TWO: u16 = 8;
}

/// Configuration bits of the unit.
pub mod cfg_bit {
    /// The absolute stop rule: EV_CMP_THR compares with CONSTANT_5 instead of FINAL_THR.
    pub const ABSOLUTE_STOP: u8 = 0;
    /// The shift follows the data: sigma = CONSTANT_6 * trace(COV).
    pub const SIGMA_TRACE: u8 = 1;
    /// The start vector is the column of the inverse with the largest diagonal magnitude.
    pub const START_DATA: u8 = 2;
}

/// The error of a design table that does not hold together: every row or block that names
/// something no block declares, and every declared signal that nothing uses.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DesignError {
    /// The design (NE1, NORM_COMPUTATION).
    pub design: &'static str,
    /// One line per problem.
    pub problems: Vec<String>,
}

impl std::fmt::Display for DesignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the design table of {} does not hold together: {}",
            self.design,
            self.problems.join("; ")
        )
    }
}

impl std::error::Error for DesignError {}

/// Builds a [`Design`]. Blocks declare the control signals they read; a lookup of a name
/// nothing declares is recorded as a problem (and answered with index 0, so that building
/// goes on and every problem is found), and [`Self::finish`] reports them all.
struct Builder {
    d: Design,
    problems: Vec<String>,
    /// What the lookups are made for, at the head of their problems (e.g. "state S0").
    context: String,
}

impl Builder {
    fn new(name: &'static str, gated: bool) -> Self {
        Self {
            d: Design {
                name,
                signals: Vec::new(),
                regs: Vec::new(),
                cores: Vec::new(),
                counters: Vec::new(),
                statuses: Vec::new(),
                states: Vec::new(),
                muxes: Vec::new(),
                constants: Vec::new(),
                children: Vec::new(),
                done_state: 0,
                reset_state: 0,
                rom_ports: false,
                gated,
                cfg_names: Vec::new(),
            },
            problems: Vec::new(),
            context: String::new(),
        }
    }
    /// Declares a control signal (a block's input, or an output port of the design).
    fn sig(&mut self, name: &'static str) -> u16 {
        if let Some(i) = self.d.signal_id(name) {
            return i;
        }
        self.d.signals.push(name);
        (self.d.signals.len() - 1) as u16
    }
    /// Records that `name`, a `what` the current context reads, is declared by nothing.
    fn missing<'a>(&mut self, what: &str, name: &str, names: impl Iterator<Item = &'a str>) -> u16 {
        let hint = super::names::nearest_hint(names, name);
        let ctx = if self.context.is_empty() {
            String::new()
        } else {
            format!("{}: ", self.context)
        };
        self.problems
            .push(format!("{ctx}no {what} named {name} is declared{hint}"));
        0
    }
    /// The index of `name` among the names `names` lists (in index order), or a problem.
    fn lookup(
        &mut self,
        what: &str,
        name: &str,
        names: impl Fn(&Design) -> Vec<&'static str>,
    ) -> u16 {
        let names = names(&self.d);
        match names.iter().position(|&n| n == name) {
            Some(i) => i as u16,
            None => self.missing(what, name, names.into_iter()),
        }
    }
    /// A control signal a state asserts: one some block declared.
    fn asserted(&mut self, name: &str) -> u16 {
        self.lookup("control signal", name, |d| d.signals.clone())
    }
    fn reg_id(&mut self, name: &str) -> u16 {
        self.lookup("register", name, |d| {
            d.regs.iter().map(|r| r.name).collect()
        })
    }
    fn core_id(&mut self, name: &str) -> u16 {
        self.lookup("IP core", name, |d| {
            d.cores.iter().map(|c| c.name).collect()
        })
    }
    fn cnt_id(&mut self, name: &str) -> u16 {
        self.lookup("counter", name, |d| {
            d.counters.iter().map(|c| c.name).collect()
        })
    }
    /// A 32-bit register; its D input is set later with [`Self::wire`].
    fn reg(
        &mut self,
        group: &'static str,
        name: &'static str,
        load: &'static str,
        clear: &'static str,
    ) {
        self.reg_bits(group, name, 32, load, clear);
    }
    fn reg_bits(
        &mut self,
        group: &'static str,
        name: &'static str,
        bits: u32,
        load: &'static str,
        clear: &'static str,
    ) {
        if self.d.reg_id(name).is_some() {
            self.problems
                .push(format!("register {name} declared twice"));
        }
        let load = self.sig(load);
        let clear = self.sig(clear);
        self.d.regs.push(RegSpec {
            name,
            bits,
            group,
            load,
            clear,
            d: Src::Const(konst::ZERO),
        });
    }
    fn wire(&mut self, reg: &str, d: Src) {
        let r = self.reg_id(reg) as usize;
        self.d.regs[r].d = d;
    }
    fn core(
        &mut self,
        group: &'static str,
        name: &'static str,
        kind: OpKind,
        en: &'static str,
        a: Src,
        b: Src,
    ) {
        if self.d.core_id(name).is_some() {
            self.problems.push(format!("IP core {name} declared twice"));
        }
        let en = self.sig(en);
        self.d.cores.push(CoreSpec {
            name,
            kind,
            group,
            en,
            a,
            b,
        });
    }
    fn counter(
        &mut self,
        group: &'static str,
        name: &'static str,
        bits: u32,
        inc: &'static str,
        clear: &'static str,
    ) {
        let inc = self.sig(inc);
        let clear = self.sig(clear);
        self.d.counters.push(CounterSpec {
            name,
            bits,
            group,
            inc,
            clear,
        });
    }
    fn status(&mut self, name: &'static str, expr: StatusExpr) {
        self.d.statuses.push(StatusSpec { name, expr });
    }
    fn r(&mut self, name: &str) -> Src {
        Src::Reg(self.reg_id(name))
    }
    fn c(&mut self, name: &str) -> Src {
        Src::Core(self.core_id(name))
    }
    fn st_id(&mut self, name: &str) -> u16 {
        self.lookup("state", name, |d| d.states.iter().map(|s| s.name).collect())
    }
    fn status_id(&mut self, name: &str) -> u16 {
        self.lookup("status signal", name, |d| {
            d.statuses.iter().map(|s| s.name).collect()
        })
    }

    /// The design, or every problem found while building it and every declared control
    /// signal that no state asserts (a block input that never acts, or an output port
    /// that never rises).
    fn finish(mut self, done: &str) -> Result<Design, DesignError> {
        self.context.clear();
        self.d.done_state = self.st_id(done);
        for (i, name) in self.d.signals.iter().enumerate() {
            let asserted = self
                .d
                .states
                .iter()
                .any(|s| s.asserts.contains(&(i as u16)));
            if !asserted {
                self.problems.push(format!(
                    "control signal {name} is declared but no state asserts it"
                ));
            }
        }
        if self.problems.is_empty() {
            Ok(self.d)
        } else {
            Err(DesignError {
                design: self.d.name,
                problems: self.problems,
            })
        }
    }
}

/// A state row before its names are resolved.
pub(crate) struct Row {
    name: &'static str,
    phase: Phase,
    asserts: &'static [&'static str],
    next: RowNext,
    doc: &'static str,
}

/// A [`Row`]'s transition by state, counter and status names, resolved to a [`Next`] of
/// the table once every state exists.
enum RowNext {
    Go(&'static str),
    Wait(&'static str, &'static str),
    Cond(&'static [(&'static str, &'static str)], &'static str),
    WaitChild(u8, &'static str),
    Halt,
}

fn add_states(b: &mut Builder, rows: &[Row]) {
    for row in rows {
        b.context = format!("state {}", row.name);
        let asserts = row.asserts.iter().map(|s| b.asserted(s)).collect();
        b.d.states.push(StateSpec {
            name: row.name,
            phase: row.phase,
            asserts,
            next: Next::Halt,
            doc: row.doc,
        });
    }
    for (i, row) in rows.iter().enumerate() {
        b.context = format!("state {}", row.name);
        let next = match &row.next {
            RowNext::Go(s) => Next::Go(b.st_id(s)),
            RowNext::Wait(c, s) => Next::Wait {
                counter: b.cnt_id(c),
                then: b.st_id(s),
            },
            RowNext::Cond(list, d) => Next::Cond(
                list.iter()
                    .map(|(st, to)| (b.status_id(st), b.st_id(to)))
                    .collect(),
                b.st_id(d),
            ),
            RowNext::WaitChild(c, s) => Next::WaitChild {
                child: *c,
                then: b.st_id(s),
            },
            RowNext::Halt => Next::Halt,
        };
        b.d.states[i].next = next;
    }
}

/// NORM_COMPUTATION (4.3.3.5): `NORM = sqrt((X^2 + Y^2) + Z^2)` with its own controller;
/// held in S0 while START is low, DONE in state N_DONE.
///
/// # Panics
///
/// If its table does not hold together, which `Hardware::new` reports as an error first
/// (the unit's design holds two instances) and the crate's tests rule out.
pub fn norm_design() -> Arc<Design> {
    norm_table().unwrap_or_else(|e| panic!("{e}"))
}

fn norm_table() -> Result<Arc<Design>, DesignError> {
    static D: OnceLock<Result<Arc<Design>, DesignError>> = OnceLock::new();
    D.get_or_init(|| build_norm().map(Arc::new)).clone()
}

fn build_norm() -> Result<Design, DesignError> {
    use OpKind::*;
    use RowNext::*;
    let mut b = Builder::new("NORM_COMPUTATION", true);
    let g = "norm";
    for (r, l, c) in [
        ("X", "LOAD_X", "CLEAR_X"),
        ("Y", "LOAD_Y", "CLEAR_Y"),
        ("Z", "LOAD_Z", "CLEAR_Z"),
        ("X2", "LOAD_X2", "CLEAR_X2"),
        ("Y2", "LOAD_Y2", "CLEAR_Y2"),
        ("Z2", "LOAD_Z2", "CLEAR_Z2"),
        ("SUMxy", "LOAD_SUMxy", "CLEAR_SUMxy"),
        ("SUMxyz", "LOAD_SUMxyz", "CLEAR_SUMxyz"),
        ("NORM", "LOAD_NORM", "CLEAR_NORM"),
    ] {
        b.reg(g, r, l, c);
    }
    let (x, y, z) = (b.r("X"), b.r("Y"), b.r("Z"));
    b.core(g, "MULT1", Mul, "EN_MULT1", x, x);
    b.core(g, "MULT2", Mul, "EN_MULT1", y, y);
    b.core(g, "MULT3", Mul, "EN_MULT1", z, z);
    let (x2, y2, z2) = (b.r("X2"), b.r("Y2"), b.r("Z2"));
    b.core(g, "ADDER1", Add, "EN_ADDER1", x2, y2);
    let sxy = b.r("SUMxy");
    b.core(g, "ADDER2", Add, "EN_ADDER2", sxy, z2);
    let sxyz = b.r("SUMxyz");
    b.core(g, "SQR_ROOT1", Sqrt, "EN_SQR_ROOT1", sxyz, sxyz);
    b.wire("X", Src::Input(0));
    b.wire("Y", Src::Input(1));
    b.wire("Z", Src::Input(2));
    for (r, c) in [
        ("X2", "MULT1"),
        ("Y2", "MULT2"),
        ("Z2", "MULT3"),
        ("SUMxy", "ADDER1"),
        ("SUMxyz", "ADDER2"),
        ("NORM", "SQR_ROOT1"),
    ] {
        let s = b.c(c);
        b.wire(r, s);
    }
    b.counter(g, "OP1_CNT", 3, "INC_OP1", "CLEAR_OP1");
    b.counter(g, "OP2_CNT", 4, "INC_OP2", "CLEAR_OP2");
    let (op1, op2) = (b.cnt_id("OP1_CNT"), b.cnt_id("OP2_CNT"));
    b.status("OP1_EQS_7", StatusExpr::CounterEqLatency(op1, Add));
    b.status("OP2_EQS_9", StatusExpr::CounterEqLatency(op2, Mul));
    b.status("START", StatusExpr::Start);
    // NORM_COMPUTATION's DONE output port.
    b.sig("DONE");
    add_states(
        &mut b,
        &[
            Row {
                name: "S0",
                phase: Phase::Norm,
                asserts: &[
                    "CLEAR_X",
                    "CLEAR_Y",
                    "CLEAR_Z",
                    "CLEAR_X2",
                    "CLEAR_Y2",
                    "CLEAR_Z2",
                    "CLEAR_SUMxy",
                    "CLEAR_SUMxyz",
                    "CLEAR_NORM",
                    "CLEAR_OP1",
                    "CLEAR_OP2",
                ],
                next: Cond(&[("START", "N_LOAD")], "S0"),
                doc: "clear everything; wait for START",
            },
            Row {
                name: "N_LOAD",
                phase: Phase::Norm,
                asserts: &["LOAD_X", "LOAD_Y", "LOAD_Z"],
                next: Go("N_MUL"),
                doc: "register the three inputs",
            },
            Row {
                name: "N_MUL",
                phase: Phase::Norm,
                asserts: &["EN_MULT1", "INC_OP2"],
                next: Wait("OP2_CNT", "N_MUL_ST"),
                doc: "MULT1..3 square X, Y, Z",
            },
            Row {
                name: "N_MUL_ST",
                phase: Phase::Norm,
                asserts: &["LOAD_X2", "LOAD_Y2", "LOAD_Z2", "CLEAR_OP2"],
                next: Go("N_ADD1"),
                doc: "store X2, Y2, Z2",
            },
            Row {
                name: "N_ADD1",
                phase: Phase::Norm,
                asserts: &["EN_ADDER1", "INC_OP1"],
                next: Wait("OP1_CNT", "N_ADD1_ST"),
                doc: "ADDER1: X2 + Y2",
            },
            Row {
                name: "N_ADD1_ST",
                phase: Phase::Norm,
                asserts: &["LOAD_SUMxy", "CLEAR_OP1"],
                next: Go("N_ADD2"),
                doc: "store SUMxy",
            },
            Row {
                name: "N_ADD2",
                phase: Phase::Norm,
                asserts: &["EN_ADDER2", "INC_OP1"],
                next: Wait("OP1_CNT", "N_ADD2_ST"),
                doc: "ADDER2: SUMxy + Z2",
            },
            Row {
                name: "N_ADD2_ST",
                phase: Phase::Norm,
                asserts: &["LOAD_SUMxyz", "CLEAR_OP1"],
                next: Go("N_SQRT"),
                doc: "store SUMxyz",
            },
            Row {
                name: "N_SQRT",
                phase: Phase::Norm,
                asserts: &["EN_SQR_ROOT1", "INC_OP2"],
                next: Wait("OP2_CNT", "N_SQRT_ST"),
                doc: "SQR_ROOT1 (OP2_CNT counts its 9 cycles, as for the multipliers)",
            },
            Row {
                name: "N_SQRT_ST",
                phase: Phase::Norm,
                asserts: &["LOAD_NORM", "CLEAR_OP2"],
                next: Go("N_DONE"),
                doc: "store NORM",
            },
            Row {
                name: "N_DONE",
                phase: Phase::Norm,
                asserts: &["DONE"],
                next: Halt,
                doc: "DONE until START drops",
            },
        ],
    );
    b.finish("N_DONE")
}

/// The normal-estimation unit (4.3.3).
pub fn unit_design() -> Result<Arc<Design>, DesignError> {
    static D: OnceLock<Result<Arc<Design>, DesignError>> = OnceLock::new();
    D.get_or_init(|| build_unit(false, |_| {}).map(Arc::new))
        .clone()
}

/// The unit whose ROMs are memories written through ports (`--rom-ports`, beyond the
/// thesis): the same table, with ROMx, ROMy and ROMz written by `ROM_WE`, `ROM_ADDR`,
/// `ROM_X`, `ROM_Y`, `ROM_Z` on a rising edge, the status START (the input port), and a
/// state IDLE, entered on RESET, that waits for START. DONE, too, leaves for S0 on START,
/// so that a bench loads a neighbourhood, pulses START, waits for DONE and loads the
/// next. The edge that samples START plays the part of RESET's release: S0 runs on the
/// edge after it, and a run's cycles are the generics unit's, counted from there.
pub fn loadable_unit_design() -> Result<Arc<Design>, DesignError> {
    static D: OnceLock<Result<Arc<Design>, DesignError>> = OnceLock::new();
    D.get_or_init(|| build_unit(true, |_| {}).map(Arc::new))
        .clone()
}

/// The unit's design with its state rows changed by `edit` first (for the tests of the
/// table's checks).
#[cfg(test)]
pub(crate) fn unit_design_edited(
    edit: impl FnOnce(&mut Vec<Row>),
) -> Result<Arc<Design>, DesignError> {
    build_unit(false, edit).map(Arc::new)
}

fn build_unit(rom_ports: bool, edit: impl FnOnce(&mut Vec<Row>)) -> Result<Design, DesignError> {
    use OpKind::*;
    let mut b = Builder::new("NE1", false);
    // Indexed like `cfg_bit`.
    b.d.cfg_names = vec!["ABSOLUTE_STOP", "SIGMA_TRACE", "START_DATA"];
    b.d.constants = vec![
        "CONSTANT_1",
        "CONSTANT_2",
        "CONSTANT_5",
        "CONSTANT_6",
        "EV0_INIT_1",
        "EV0_INIT_2",
        "EV0_INIT_3",
        "ZERO",
        "CONSTANT_7",
    ];
    let k = |i: u16| Src::Const(i);

    // --- 4.3.3.1 centroid (Table 1). The OCR shifts the kind column: ADDx and ADDz print
    // as registers and MULTx..z as adders; the prose says ADDx, ADDy, ADDz are the adders and
    // the 1/9 product is a multiplication, so MULTx, MULTy, MULTz are the multipliers.
    let g = "centroid";
    for (r, l, c) in [
        ("XI", "LOAD_XI", "CLEAR_XI"),
        ("YI", "LOAD_YI", "CLEAR_YI"),
        ("ZI", "LOAD_ZI", "CLEAR_ZI"),
        ("XC1", "LOAD_XC1", "CLEAR_XC1"),
        ("YC1", "LOAD_YC1", "CLEAR_YC1"),
        ("ZC1", "LOAD_ZC1", "CLEAR_ZC1"),
        ("XC", "LOAD_XC", "CLEAR_XC"),
        ("YC", "LOAD_YC", "CLEAR_YC"),
        ("ZC", "LOAD_ZC", "CLEAR_ZC"),
    ] {
        b.reg(g, r, l, c);
    }
    b.counter(g, "OP1_CNT", 3, "INC_OP1", "CLEAR_OP1");
    b.counter(g, "OP2_CNT", 4, "INC_OP2", "CLEAR_OP2");
    b.counter("covariance", "OP3_CNT", 5, "INC_OP3", "CLEAR_OP3");
    b.counter(g, "I_CNT", 4, "INC_I", "CLEAR_I");
    b.counter("distance", "K_CNT", 4, "INC_K", "CLEAR_K");
    b.counter("eigenvector", "N_CNT", 8, "INC_N", "CLEAR_N");
    let i_cnt = b.cnt_id("I_CNT");
    b.wire("XI", Src::Rom(0, i_cnt));
    b.wire("YI", Src::Rom(1, i_cnt));
    b.wire("ZI", Src::Rom(2, i_cnt));
    for (core, xi, xc1) in [
        ("ADDx", "XI", "XC1"),
        ("ADDy", "YI", "YC1"),
        ("ADDz", "ZI", "ZC1"),
    ] {
        let (a, c) = (b.r(xi), b.r(xc1));
        b.core(g, core, Add, "EN_ADDER1", a, c);
        let q = b.c(core);
        b.wire(xc1, q);
    }
    for (core, xc1, xc) in [
        ("MULTx", "XC1", "XC"),
        ("MULTy", "YC1", "YC"),
        ("MULTz", "ZC1", "ZC"),
    ] {
        let a = b.r(xc1);
        b.core(g, core, Mul, "EN_MULT1", a, k(konst::INV9));
        let q = b.c(core);
        b.wire(xc, q);
    }

    // --- 4.3.3.2 distance (Table 3; its component and kind columns are shifted by one row,
    // read from the prose).
    let g = "distance";
    for (r, l, c) in [
        ("DIFFX1", "LOAD_DIFFX1", "CLEAR_DIFFX1"),
        ("DIFFY1", "LOAD_DIFFY1", "CLEAR_DIFFY1"),
        ("DIFFZ1", "LOAD_DIFFZ1", "CLEAR_DIFFZ1"),
        ("DIFFX2", "LOAD_DIFFX2", "CLEAR_DIFFX2"),
        ("DIFFY2", "LOAD_DIFFY2", "CLEAR_DIFFY2"),
        ("DIFFZ2", "LOAD_DIFFZ2", "CLEAR_DIFFZ2"),
        ("SQR_XY", "LOAD_SQR_XY", "CLEAR_SQR_XY"),
        ("SQR_XYZ", "LOAD_SQR_XYZ", "CLEAR_SQR_XYZ"),
    ] {
        b.reg(g, r, l, c);
    }
    b.reg_bits(g, "RESULT_1", 1, "LOAD_RESULT1", "CLEAR_RESULT1");
    for (core, xi, xc, d1) in [
        ("SUBx", "XI", "XC", "DIFFX1"),
        ("SUBy", "YI", "YC", "DIFFY1"),
        ("SUBz", "ZI", "ZC", "DIFFZ1"),
    ] {
        let (a, c) = (b.r(xi), b.r(xc));
        b.core(g, core, Sub, "EN_SUB1", a, c);
        let q = b.c(core);
        b.wire(d1, q);
    }
    for (core, d1, d2) in [
        ("MULTx_2", "DIFFX1", "DIFFX2"),
        ("MULTy_2", "DIFFY1", "DIFFY2"),
        ("MULTz_2", "DIFFZ1", "DIFFZ2"),
    ] {
        let a = b.r(d1);
        b.core(g, core, Mul, "EN_MULT2", a, a);
        let q = b.c(core);
        b.wire(d2, q);
    }
    let (dx2, dy2, dz2) = (b.r("DIFFX2"), b.r("DIFFY2"), b.r("DIFFZ2"));
    b.core(g, "ADDxy", Add, "EN_ADD2", dx2, dy2);
    let q = b.c("ADDxy");
    b.wire("SQR_XY", q);
    let sxy = b.r("SQR_XY");
    b.core(g, "ADDxyz", Add, "EN_ADD3", sxy, dz2);
    let q = b.c("ADDxyz");
    b.wire("SQR_XYZ", q);
    // "it returns '1' if SQR_XYZ is less than CONSTANT_2": a strict less-than.
    let sxyz = b.r("SQR_XYZ");
    b.core(g, "CMP_THR", Lt, "EN_CMP_THR", sxyz, k(konst::DTHR2));
    let q = b.c("CMP_THR");
    b.wire("RESULT_1", q);

    // --- 4.3.3.3 covariance (Table 5).
    let g = "covariance";
    for (r, l, c) in [
        ("XY", "LOAD_XY", "CLEAR_XY"),
        ("XZ", "LOAD_XZ", "CLEAR_XZ"),
        ("YZ", "LOAD_YZ", "CLEAR_YZ"),
        ("COV1", "LOAD_COV1", "CLEAR_COV1"),
        ("COV2", "LOAD_COV2", "CLEAR_COV2"),
        ("COV3", "LOAD_COV3", "CLEAR_COV3"),
        ("COV12", "LOAD_COV12", "CLEAR_COV12"),
        ("COV13", "LOAD_COV13", "CLEAR_COV13"),
        ("COV23", "LOAD_COV23", "CLEAR_COV23"),
        ("COVXX", "LOAD_COVXX", "CLEAR_COVXX"),
        ("COVYY", "LOAD_COVYY", "CLEAR_COVYY"),
        ("COVZZ", "LOAD_COVZZ", "CLEAR_COVZZ"),
        ("COVXY", "LOAD_COVXY", "CLEAR_COVXY"),
        ("COVXZ", "LOAD_COVXZ", "CLEAR_COVXZ"),
        ("COVYZ", "LOAD_COVYZ", "CLEAR_COVYZ"),
    ] {
        b.reg(g, r, l, c);
    }
    for (core, p, q, dst) in [
        ("MULTxy", "DIFFX1", "DIFFY1", "XY"),
        ("MULTxz", "DIFFX1", "DIFFZ1", "XZ"),
        ("MULTyz", "DIFFY1", "DIFFZ1", "YZ"),
    ] {
        let (a, c) = (b.r(p), b.r(q));
        b.core(g, core, Mul, "EN_MULT3", a, c);
        let s = b.c(core);
        b.wire(dst, s);
    }
    for (core, acc, term) in [
        ("SUMxx", "COV1", "DIFFX2"),
        ("SUMyy", "COV2", "DIFFY2"),
        ("SUMzz", "COV3", "DIFFZ2"),
        ("SUMxy", "COV12", "XY"),
        ("SUMxz", "COV13", "XZ"),
        ("SUMyz", "COV23", "YZ"),
    ] {
        let (a, c) = (b.r(acc), b.r(term));
        b.core(g, core, Add, "EN_ADDER4", a, c);
        let s = b.c(core);
        b.wire(acc, s);
    }
    let k_cnt = b.cnt_id("K_CNT");
    for (core, acc, dst) in [
        ("DIVxx", "COV1", "COVXX"),
        ("DIVyy", "COV2", "COVYY"),
        ("DIVzz", "COV3", "COVZZ"),
        ("DIVxy", "COV12", "COVXY"),
        ("DIVxz", "COV13", "COVXZ"),
        ("DIVyz", "COV23", "COVYZ"),
    ] {
        let a = b.r(acc);
        b.core(g, core, Div, "EN_DIVIDER1", a, Src::ChangeK(k_cnt));
        let s = b.c(core);
        b.wire(dst, s);
    }

    // --- 4.3.3.4 shift (Tables 7, 8). Table 8 and the prose name the enable EN_SUB3, the
    // same signal that Table 10 gives the inverse's subtractors: one enable drives both
    // groups, which is harmless because no register loads from the idle group.
    let g = "shift";
    // An option beyond the thesis: a shift that follows the data, sigma = CONSTANT_6 *
    // (COVXX + COVYY + COVZZ), for clouds whose covariance eigenvalues are far from the
    // thesis's fixed 0.001. Two adders and a multiplier (not in the thesis) compute it;
    // with the option off (the thesis's unit) the controller skips them and MUX_SIGMA
    // feeds CONSTANT_6 to the subtractors.
    b.reg(g, "TRACE_XY", "LOAD_TRACE_XY", "CLEAR_TRACE_XY");
    b.reg(g, "TRACE", "LOAD_TRACE", "CLEAR_TRACE");
    b.reg(g, "SIGMA", "LOAD_SIGMA", "CLEAR_SIGMA");
    let (cxx, cyy, czz) = (b.r("COVXX"), b.r("COVYY"), b.r("COVZZ"));
    b.core(g, "ADDtrace1", Add, "EN_ADDER_TRACE1", cxx, cyy);
    let s1 = b.c("ADDtrace1");
    b.wire("TRACE_XY", s1);
    let txy = b.r("TRACE_XY");
    b.core(g, "ADDtrace2", Add, "EN_ADDER_TRACE2", txy, czz);
    let s2 = b.c("ADDtrace2");
    b.wire("TRACE", s2);
    let tr = b.r("TRACE");
    b.core(g, "MULTsigma", Mul, "EN_MULT_SIGMA", tr, k(konst::SIGMA));
    let s3 = b.c("MULTsigma");
    b.wire("SIGMA", s3);
    let sigma_reg = b.reg_id("SIGMA");
    let shift_b = Src::CfgMux {
        bit: cfg_bit::SIGMA_TRACE,
        konst_when: false,
        konst: konst::SIGMA,
        reg: sigma_reg,
    };
    for (r, l, c, src, core) in [
        (
            "COVXXs",
            "LOAD_COVXXs",
            "CLEAR_COVXXs",
            "COVXX",
            "SUB_shiftXX",
        ),
        (
            "COVYYs",
            "LOAD_COVYYs",
            "CLEAR_COVYYs",
            "COVYY",
            "SUB_shiftYY",
        ),
        (
            "COVZZs",
            "LOAD_COVZZs",
            "CLEAR_COVZZs",
            "COVZZ",
            "SUB_shiftZZ",
        ),
    ] {
        b.reg(g, r, l, c);
        let a = b.r(src);
        b.core(g, core, Sub, "EN_SUB3", a, shift_b);
        let s = b.c(core);
        b.wire(r, s);
    }

    // --- Appendix A, inverse of the shifted matrix (Tables 9, 10). a11 = COVXXs,
    // a22 = COVYYs, a33 = COVZZs, a12 = COVXY, a13 = COVXZ, a23 = COVYZ. The thesis gives
    // the cofactors and the "simplified formula for the determinant"
    //   det = a11 a22 a33 + 2 a12 a23 a13 - a13^2 a22 - a23^2 a11 - a12^2 a33,
    // but not which instance computes which product. The model computes, in the order of
    // Table 10's enables:
    //   MULT6_1..12: the twelve cofactor products, MULT6_13: 2 * a13 (exact);
    //   MULT7_1..5:  the five determinant terms (a12 a23 times 2 a13 for the middle one);
    //   ADDER9_1, ADDER9_2, ADDER10: the positive and the negative terms;
    //   SUB3_1..7:   the six cofactors and det = positive - negative;
    //   DIV4_1..6:   the six entries of the inverse.
    // Table 9 lists five subtractors (SUB3_3 printed twice, like DIV4_5 for DIV4_4) but
    // the six cofactors and the determinant are seven differences in one parallel step, so
    // SUB3_6 and SUB3_7 (not named in the thesis) complete it; MULT7_6, MULT7_7 and
    // ADDER9_3 have no operation left in this factoring and are not instantiated.
    let g = "inverse";
    let (a11, a22, a33) = (b.r("COVXXs"), b.r("COVYYs"), b.r("COVZZs"));
    let (a12, a13, a23) = (b.r("COVXY"), b.r("COVXZ"), b.r("COVYZ"));
    let m6: [(&'static str, &'static str, Src, Src); 13] = [
        ("MULT6_1", "AUX1_MULT6", a22, a33),
        ("MULT6_2", "AUX2_MULT6", a23, a23),
        ("MULT6_3", "AUX3_MULT6", a11, a33),
        ("MULT6_4", "AUX4_MULT6", a13, a13),
        ("MULT6_5", "AUX5_MULT6", a11, a22),
        ("MULT6_6", "AUX6_MULT6", a12, a12),
        ("MULT6_7", "AUX7_MULT6", a13, a23),
        ("MULT6_8", "AUX8_MULT6", a12, a33),
        ("MULT6_9", "AUX9_MULT6", a12, a23),
        ("MULT6_10", "AUX10_MULT6", a13, a22),
        ("MULT6_11", "AUX11_MULT6", a13, a12),
        ("MULT6_12", "AUX12_MULT6", a11, a23),
        // CONSTANT_7 = 2.0 (not named in the thesis): 2 * a13 is exact.
        ("MULT6_13", "AUX13_MULT6", a13, k(konst::TWO)),
    ];
    for (core, reg, x, y) in m6 {
        b.reg(g, reg, "LOAD_AUX_MULT6", "CLEAR_AUX_MULT6");
        b.core(g, core, Mul, "EN_MULT6", x, y);
        let s = b.c(core);
        b.wire(reg, s);
    }
    let p = |b: &mut Builder, i: u32| b.r(&format!("AUX{i}_MULT6"));
    let m7 = [
        ("MULT7_1", "AUX1_MULT7", p(&mut b, 5), a33),
        ("MULT7_2", "AUX2_MULT7", p(&mut b, 9), p(&mut b, 13)),
        ("MULT7_3", "AUX3_MULT7", p(&mut b, 4), a22),
        ("MULT7_4", "AUX4_MULT7", p(&mut b, 2), a11),
        ("MULT7_5", "AUX5_MULT7", p(&mut b, 6), a33),
    ];
    for (core, reg, x, y) in m7 {
        b.reg(g, reg, "LOAD_AUX_MULT7", "CLEAR_AUX_MULT7");
        b.core(g, core, Mul, "EN_MULT7", x, y);
        let s = b.c(core);
        b.wire(reg, s);
    }
    let q = |b: &mut Builder, i: u32| b.r(&format!("AUX{i}_MULT7"));
    let a9 = [
        ("ADDER9_1", "AUX1_ADDER9", q(&mut b, 1), q(&mut b, 2)),
        ("ADDER9_2", "AUX2_ADDER9", q(&mut b, 3), q(&mut b, 4)),
    ];
    for (core, reg, x, y) in a9 {
        b.reg(g, reg, "LOAD_AUX_ADDER9", "CLEAR_AUX_ADDER9");
        b.core(g, core, Add, "EN_ADDER9", x, y);
        let s = b.c(core);
        b.wire(reg, s);
    }
    b.reg(g, "AUX_ADDER10", "LOAD_AUX_ADDER10", "CLEAR_AUX_ADDER10");
    let (r2, q5) = (b.r("AUX2_ADDER9"), q(&mut b, 5));
    b.core(g, "ADDER10", Add, "EN_ADDER10", r2, q5);
    let s = b.c("ADDER10");
    b.wire("AUX_ADDER10", s);
    let s3 = [
        ("SUB3_1", "AUX1_SUB3", p(&mut b, 1), p(&mut b, 2)), // A11 = a22 a33 - a23^2
        ("SUB3_2", "AUX2_SUB3", p(&mut b, 3), p(&mut b, 4)), // A22 = a11 a33 - a13^2
        ("SUB3_3", "AUX3_SUB3", p(&mut b, 5), p(&mut b, 6)), // A33 = a11 a22 - a12^2
        ("SUB3_4", "AUX4_SUB3", p(&mut b, 7), p(&mut b, 8)), // A12 = a13 a23 - a12 a33
        ("SUB3_5", "AUX5_SUB3", p(&mut b, 9), p(&mut b, 10)), // A13 = a12 a23 - a13 a22
        ("SUB3_6", "AUX6_SUB3", p(&mut b, 11), p(&mut b, 12)), // A23 = a13 a12 - a11 a23
        (
            "SUB3_7",
            "AUX7_SUB3",
            b.r("AUX1_ADDER9"),
            b.r("AUX_ADDER10"),
        ), // det
    ];
    for (core, reg, x, y) in s3 {
        b.reg(g, reg, "LOAD_AUX_SUB3", "CLEAR_AUX_SUB3");
        b.core(g, core, Sub, "EN_SUB3", x, y);
        let s = b.c(core);
        b.wire(reg, s);
    }
    let det = b.r("AUX7_SUB3");
    for (i, (core, reg)) in [
        ("DIV4_1", "INV_COVXX"),
        ("DIV4_2", "INV_COVYY"),
        ("DIV4_3", "INV_COVZZ"),
        ("DIV4_4", "INV_COVXY"),
        ("DIV4_5", "INV_COVXZ"),
        ("DIV4_6", "INV_COVYZ"),
    ]
    .into_iter()
    .enumerate()
    {
        b.reg(g, reg, "LOAD_INV_COV", "CLEAR_INV_COV");
        let cof = b.r(&format!("AUX{}_SUB3", i + 1));
        b.core(g, core, Div, "EN_DIV4", cof, det);
        let s = b.c(core);
        b.wire(reg, s);
    }

    // --- 4.3.3.4 inverse power iteration (Tables 11, 12).
    let g = "eigenvector";
    let sel = b.sig("SEL_EV0");
    for (r, l, c) in [
        ("EV0_1", "LOAD_EV0_1", "CLEAR_EV0_1"),
        ("EV0_2", "LOAD_EV0_2", "CLEAR_EV0_2"),
        ("EV0_3", "LOAD_EV0_3", "CLEAR_EV0_3"),
        ("NORM_EV0", "LOAD_NORM_EV0", "CLEAR_NORM_EV0"),
        ("EV_1", "LOAD_EV_1", "CLEAR_EV_1"),
        ("EV_2", "LOAD_EV_2", "CLEAR_EV_2"),
        ("EV_3", "LOAD_EV_3", "CLEAR_EV_3"),
        ("A", "LOAD_A", "CLEAR_A"),
        ("B", "LOAD_B", "CLEAR_B"),
        ("C", "LOAD_C", "CLEAR_C"),
        ("D", "LOAD_D", "CLEAR_D"),
        ("E", "LOAD_E", "CLEAR_E"),
        ("F", "LOAD_F", "CLEAR_F"),
        ("G", "LOAD_G", "CLEAR_G"),
        ("H", "LOAD_H", "CLEAR_H"),
        ("J", "LOAD_J", "CLEAR_J"),
        ("AB", "LOAD_AB", "CLEAR_AB"),
        ("DE", "LOAD_DE", "CLEAR_DE"),
        ("GH", "LOAD_GH", "CLEAR_GH"),
        ("NEW_EV0_1", "LOAD_NEW_EV0_1", "CLEAR_NEW_EV0_1"),
        ("NEW_EV0_2", "LOAD_NEW_EV0_2", "CLEAR_NEW_EV0_2"),
        ("NEW_EV0_3", "LOAD_NEW_EV0_3", "CLEAR_NEW_EV0_3"),
        ("THETA1", "LOAD_THETA1", "CLEAR_THETA1"),
        ("THETA2", "LOAD_THETA2", "CLEAR_THETA2"),
        ("THETA3", "LOAD_THETA3", "CLEAR_THETA3"),
        // Table 11 lists THETA_NF and THETA; Table 12 prints no load or clear for them.
        ("THETA_NF", "LOAD_THETA_NF", "CLEAR_THETA_NF"),
        ("THETA", "LOAD_THETA", "CLEAR_THETA"),
        (
            "PART_VEC_CHECK1",
            "LOAD_PART_VEC_CHECK1",
            "CLEAR_PART_VEC_CHECK1",
        ),
        (
            "PART_VEC_CHECK2",
            "LOAD_PART_VEC_CHECK2",
            "CLEAR_PART_VEC_CHECK2",
        ),
        (
            "PART_VEC_CHECK3",
            "LOAD_PART_VEC_CHECK3",
            "CLEAR_PART_VEC_CHECK3",
        ),
        ("VEC_CHECK1", "LOAD_VEC_CHECK1", "CLEAR_VEC_CHECK1"),
        ("VEC_CHECK2", "LOAD_VEC_CHECK2", "CLEAR_VEC_CHECK2"),
        ("VEC_CHECK3", "LOAD_VEC_CHECK3", "CLEAR_VEC_CHECK3"),
        (
            "NORM_VEC_CHECK",
            "LOAD_NORM_VEC_CHECK",
            "CLEAR_NORM_VEC_CHECK",
        ),
        ("ABS_THETA", "LOAD_ABS_THETA", "CLEAR_ABS_THETA"),
        // Table 11 names this register THETAxDELTA; its signals and the prose call it
        // FINAL_THR.
        ("FINAL_THR", "LOAD_FINAL_THR", "CLEAR_FINAL_THR"),
    ] {
        b.reg(g, r, l, c);
    }
    // MUX_EV0_x: SEL_EV0 = 0 gives EV0 = (1, 1, 1), 1 gives the last NEW_EV0.
    //
    // An option beyond the thesis, the data start vector: the column of the inverse whose
    // diagonal entry is largest in magnitude. The inverse is sum v_i v_i^T / mu_i over the
    // shifted eigenpairs, so that column is dominated by the wanted eigenvector (its
    // component along it is (v_3)_j / mu_3 and cannot vanish while mu_2 > 3 |mu_3|),
    // where a fixed (1, 1, 1) misses a normal perpendicular to it. ABSdiag1..3 and
    // CMPdiag12, CMPdiag13, CMPdiag23 (not in the thesis) rank the diagonal; the
    // controller branches on the comparators and selects the column with SEL_SV0 and
    // SEL_SV1 through MUX_SV_x (a MUX_4TO1, not in the thesis) in front of MUX_EV0_x's
    // D1: SEL_SV = 00 keeps the thesis's constant, 01, 10, 11 give the x, y, z column.
    let g_sv = "start";
    for (r, l, c) in [
        ("ABS_DIAG1", "LOAD_ABS_DIAG", "CLEAR_ABS_DIAG"),
        ("ABS_DIAG2", "LOAD_ABS_DIAG", "CLEAR_ABS_DIAG"),
        ("ABS_DIAG3", "LOAD_ABS_DIAG", "CLEAR_ABS_DIAG"),
    ] {
        b.reg(g_sv, r, l, c);
    }
    for (core, src, dst) in [
        ("ABSdiag1", "INV_COVXX", "ABS_DIAG1"),
        ("ABSdiag2", "INV_COVYY", "ABS_DIAG2"),
        ("ABSdiag3", "INV_COVZZ", "ABS_DIAG3"),
    ] {
        let a = b.r(src);
        b.core(g_sv, core, Abs, "EN_ABS_DIAG", a, a);
        let q = b.c(core);
        b.wire(dst, q);
    }
    for (core, x, y) in [
        ("CMPdiag12", "ABS_DIAG1", "ABS_DIAG2"),
        ("CMPdiag13", "ABS_DIAG1", "ABS_DIAG3"),
        ("CMPdiag23", "ABS_DIAG2", "ABS_DIAG3"),
    ] {
        let (x, y) = (b.r(x), b.r(y));
        b.core(g_sv, core, Lt, "EN_CMP_DIAG", x, y);
    }
    let (sv0, sv1) = (b.sig("SEL_SV0"), b.sig("SEL_SV1"));
    let inv = |b: &mut Builder, n: &str| MuxIn::Reg(b.reg_id(n));
    let columns = [
        ["INV_COVXX", "INV_COVXY", "INV_COVXZ"],
        ["INV_COVXY", "INV_COVYY", "INV_COVYZ"],
        ["INV_COVXZ", "INV_COVYZ", "INV_COVZZ"],
    ];
    for (i, (r, new, name)) in [
        ("EV0_1", "NEW_EV0_1", "MUX_EV0_1"),
        ("EV0_2", "NEW_EV0_2", "MUX_EV0_2"),
        ("EV0_3", "NEW_EV0_3", "MUX_EV0_3"),
    ]
    .into_iter()
    .enumerate()
    {
        let new = MuxIn::Reg(b.reg_id(new));
        let init = MuxIn::Const(konst::EV0_X + i as u16);
        // Select bits: SEL_EV0 (MUX_EV0_x), then SEL_SV0, SEL_SV1 (MUX_SV_x).
        let d = vec![
            init,
            new,
            inv(&mut b, columns[0][i]),
            new,
            inv(&mut b, columns[1][i]),
            new,
            inv(&mut b, columns[2][i]),
            new,
        ];
        b.d.muxes.push(MuxSpec {
            name,
            inner: Some(["MUX_SV_1", "MUX_SV_2", "MUX_SV_3"][i]),
            sel: vec![sel, sv0, sv1],
            d,
        });
        b.wire(r, Src::Mux((b.d.muxes.len() - 1) as u16));
    }
    // The normalisation EV = EV0 / NORM_EV0 and the final NX = NEW_EV0 / THETA are
    // divisions the prose describes without naming their dividers or enables.
    let norm_ev0 = b.r("NORM_EV0");
    for (core, src, dst) in [
        ("DIV_EV_1", "EV0_1", "EV_1"),
        ("DIV_EV_2", "EV0_2", "EV_2"),
        ("DIV_EV_3", "EV0_3", "EV_3"),
    ] {
        let a = b.r(src);
        b.core(g, core, Div, "EN_DIV_EV", a, norm_ev0);
        let s = b.c(core);
        b.wire(dst, s);
    }
    let ev = [b.r("EV_1"), b.r("EV_2"), b.r("EV_3")];
    let (ixx, iyy, izz) = (b.r("INV_COVXX"), b.r("INV_COVYY"), b.r("INV_COVZZ"));
    let (ixy, ixz, iyz) = (b.r("INV_COVXY"), b.r("INV_COVXZ"), b.r("INV_COVYZ"));
    for (core, reg, m, v) in [
        ("MULTa", "A", ixx, ev[0]),
        ("MULTb", "B", ixy, ev[1]),
        ("MULTc", "C", ixz, ev[2]),
        ("MULTd", "D", ixy, ev[0]),
        ("MULTe", "E", iyy, ev[1]),
        ("MULTf", "F", iyz, ev[2]),
        ("MULTg", "G", ixz, ev[0]),
        ("MULTh", "H", iyz, ev[1]),
        ("MULTj", "J", izz, ev[2]),
    ] {
        b.core(g, core, Mul, "EN_MULT4", m, v);
        let s = b.c(core);
        b.wire(reg, s);
    }
    for (core, reg, x, y) in [
        ("ADDab", "AB", "A", "B"),
        ("ADDde", "DE", "D", "E"),
        ("ADDgh", "GH", "G", "H"),
    ] {
        let (x, y) = (b.r(x), b.r(y));
        b.core(g, core, Add, "EN_ADDER5", x, y);
        let s = b.c(core);
        b.wire(reg, s);
    }
    // The second additions (AB + C, DE + F, GH + J) have their own enable EN_ADDER6 in
    // Table 12; their adders are not named in the thesis.
    for (core, reg, x, y) in [
        ("ADDabc", "NEW_EV0_1", "AB", "C"),
        ("ADDdef", "NEW_EV0_2", "DE", "F"),
        ("ADDghj", "NEW_EV0_3", "GH", "J"),
    ] {
        let (x, y) = (b.r(x), b.r(y));
        b.core(g, core, Add, "EN_ADDER6", x, y);
        let s = b.c(core);
        b.wire(reg, s);
    }
    let new = [b.r("NEW_EV0_1"), b.r("NEW_EV0_2"), b.r("NEW_EV0_3")];
    for (i, (core, reg)) in [
        ("MULTtheta1", "THETA1"),
        ("MULTtheta2", "THETA2"),
        ("MULTtheta3", "THETA3"),
    ]
    .into_iter()
    .enumerate()
    {
        b.core(g, core, Mul, "EN_MULT5", new[i], ev[i]);
        let s = b.c(core);
        b.wire(reg, s);
    }
    let (t1, t2, t3) = (b.r("THETA1"), b.r("THETA2"), b.r("THETA3"));
    b.core(g, "ADDtheta_nf", Add, "EN_ADDER7", t1, t2);
    let s = b.c("ADDtheta_nf");
    b.wire("THETA_NF", s);
    let tnf = b.r("THETA_NF");
    b.core(g, "ADDtheta", Add, "EN_ADDER8", tnf, t3);
    let s = b.c("ADDtheta");
    b.wire("THETA", s);
    let theta = b.r("THETA");
    // Table 11 prints MULTpartcheck three times; Table 12 gives their enable as EN_MULT6,
    // shared with the inverse's MULT6_x (harmless: nothing loads from the idle group).
    for (i, (core, reg)) in [
        ("MULTpartcheck1", "PART_VEC_CHECK1"),
        ("MULTpartcheck2", "PART_VEC_CHECK2"),
        ("MULTpartcheck3", "PART_VEC_CHECK3"),
    ]
    .into_iter()
    .enumerate()
    {
        b.core(g, core, Mul, "EN_MULT6", theta, ev[i]);
        let s = b.c(core);
        b.wire(reg, s);
    }
    for (i, (core, reg, part)) in [
        ("SUBcheck1", "VEC_CHECK1", "PART_VEC_CHECK1"),
        ("SUBcheck2", "VEC_CHECK2", "PART_VEC_CHECK2"),
        ("SUBcheck3", "VEC_CHECK3", "PART_VEC_CHECK3"),
    ]
    .into_iter()
    .enumerate()
    {
        let part = b.r(part);
        b.core(g, core, Sub, "EN_SUB4", new[i], part);
        let s = b.c(core);
        b.wire(reg, s);
    }
    b.core(g, "ABStheta", Abs, "EN_ABS1", theta, theta);
    let s = b.c("ABStheta");
    b.wire("ABS_THETA", s);
    // Table 12's EN_MULT7 enables MULTfinal_thr (shared with MULT7_x, harmless as above).
    let abs_theta = b.r("ABS_THETA");
    b.core(
        g,
        "MULTfinal_thr",
        Mul,
        "EN_MULT7",
        abs_theta,
        k(konst::DELTA),
    );
    let s = b.c("MULTfinal_thr");
    b.wire("FINAL_THR", s);
    // EV_CMP_THR: ||VEC_CHECK|| <= |THETA| * delta (3.3 step 5.6). Under the absolute stop
    // rule a multiplexer gives it CONSTANT_5 instead of FINAL_THR.
    let nvc = b.r("NORM_VEC_CHECK");
    let final_thr = b.reg_id("FINAL_THR");
    b.core(
        g,
        "EV_CMP_THR",
        Le,
        "EN_CMP2",
        nvc,
        Src::CfgMux {
            bit: cfg_bit::ABSOLUTE_STOP,
            konst_when: true,
            konst: konst::DELTA,
            reg: final_thr,
        },
    );

    // --- Output: NX, NY, NZ (not named in Table 11; the prose names them).
    let g = "output";
    for (core, reg, i) in [
        ("DIV_N_1", "NX", 0),
        ("DIV_N_2", "NY", 1),
        ("DIV_N_3", "NZ", 2),
    ] {
        b.reg(g, reg, "LOAD_NXYZ", "CLEAR_NXYZ");
        b.core(g, core, Div, "EN_DIV_N", new[i], theta);
        let s = b.c(core);
        b.wire(reg, s);
    }

    // --- NORM_COMPUTATION instances: one normalises EV0, the other measures VEC_CHECK.
    let nd = norm_table()?;
    let (e1, e2, e3) = (b.r("EV0_1"), b.r("EV0_2"), b.r("EV0_3"));
    let start0 = b.sig("START_NORM_EV0");
    b.d.children.push(ChildSpec {
        name: "NORM_COMPUTATION_EV0",
        design: nd.clone(),
        start: start0,
        inputs: vec![e1, e2, e3],
    });
    let (v1, v2, v3) = (b.r("VEC_CHECK1"), b.r("VEC_CHECK2"), b.r("VEC_CHECK3"));
    let start1 = b.sig("START_NORM_VEC_CHECK");
    b.d.children.push(ChildSpec {
        name: "NORM_COMPUTATION_VEC_CHECK",
        design: nd.clone(),
        start: start1,
        inputs: vec![v1, v2, v3],
    });
    let nrm = nd.reg_id("NORM").expect("NORM_COMPUTATION has NORM");
    b.wire("NORM_EV0", Src::Child(0, nrm));
    b.wire("NORM_VEC_CHECK", Src::Child(1, nrm));

    // --- Status signals.
    let (op1, op2, op3) = (
        b.cnt_id("OP1_CNT"),
        b.cnt_id("OP2_CNT"),
        b.cnt_id("OP3_CNT"),
    );
    let n_cnt = b.cnt_id("N_CNT");
    b.status("I_EQS_9", StatusExpr::CounterEq(i_cnt, 9));
    b.status("K_GT_6", StatusExpr::CounterGt6(k_cnt));
    b.status("OP1_EQS_7", StatusExpr::CounterEqLatency(op1, Add));
    b.status("OP1_EQS_2", StatusExpr::CounterEqLatency(op1, Lt));
    b.status("OP1_EQS_1", StatusExpr::CounterEqLatency(op1, Abs));
    b.status("OP2_EQS_9", StatusExpr::CounterEqLatency(op2, Mul));
    b.status("OP2_EQS_10", StatusExpr::CounterEqLatency(op2, Sub));
    b.status("OP3_EQS_16", StatusExpr::CounterEqLatency(op3, Div));
    b.status("N_EQS_255", StatusExpr::CounterEqNLast(n_cnt));
    let r1 = b.reg_id("RESULT_1");
    b.status("RESULT1_EQS_1", StatusExpr::RegIsOne(r1));
    let cmp = b.core_id("EV_CMP_THR");
    b.status("NORM_VEC_CHECK_LT_THR", StatusExpr::CoreBit(cmp));
    b.status("DONE_NORM_EV0", StatusExpr::ChildDone(0));
    b.status("DONE_NORM_VEC_CHECK", StatusExpr::ChildDone(1));
    b.status("SIGMA_TRACE", StatusExpr::CfgBit(cfg_bit::SIGMA_TRACE));
    b.status("START_DATA", StatusExpr::CfgBit(cfg_bit::START_DATA));
    for (st, core) in [
        ("DIAG1_LT_DIAG2", "CMPdiag12"),
        ("DIAG1_LT_DIAG3", "CMPdiag13"),
        ("DIAG2_LT_DIAG3", "CMPdiag23"),
    ] {
        let c = b.core_id(core);
        b.status(st, StatusExpr::CoreBit(c));
    }

    // The unit's DONE output port (4.3.3.4).
    b.sig("DONE");
    let mut rows = unit_rows(&mut b);
    if rom_ports {
        // Not in the thesis: the START input port of the loadable unit.
        b.status("START", StatusExpr::Start);
        b.d.rom_ports = true;
        let done = rows.iter_mut().find(|r| r.name == "DONE");
        if let Some(done) = done {
            done.next = RowNext::Cond(&[("START", "S0")], "DONE");
            done.doc = "normal available; START begins the next run";
        }
        // Appended, so that every other state keeps its number.
        rows.push(Row {
            name: "IDLE",
            phase: Phase::Output,
            asserts: &[],
            next: RowNext::Cond(&[("START", "S0")], "IDLE"),
            doc: "after RESET: wait for START (not in the thesis)",
        });
    }
    edit(&mut rows);
    add_states(&mut b, &rows);
    if rom_ports {
        b.d.reset_state = b.st_id("IDLE");
    }
    b.finish("DONE")
}

fn unit_rows(b: &mut Builder) -> Vec<Row> {
    use Phase::*;
    use RowNext::*;
    // S0 asserts every clear signal of the unit (4.3.3.1: "the clear signals of all
    // registers and counters equal to '1'").
    let mut clears: Vec<&'static str> =
        b.d.signals
            .iter()
            .copied()
            .filter(|s| s.starts_with("CLEAR_"))
            .collect();
    clears.sort_unstable();
    clears.dedup();
    let s0: &'static [&'static str] = Box::leak(clears.into_boxed_slice());
    vec![
        Row {
            name: "S0",
            phase: Centroid,
            asserts: s0,
            next: Go("C_FETCH"),
            doc: "clear every register and counter",
        },
        // 4.3.3.1
        Row {
            name: "C_FETCH",
            phase: Centroid,
            asserts: &["LOAD_XI", "LOAD_YI", "LOAD_ZI", "CLEAR_OP1"],
            next: Cond(&[("I_EQS_9", "C_MUL_SETUP")], "C_ADD"),
            doc: "XI, YI, ZI <= ROM[I_CNT]; leave the loop when I_EQS_9",
        },
        Row {
            name: "C_ADD",
            phase: Centroid,
            asserts: &["EN_ADDER1", "INC_OP1"],
            next: Wait("OP1_CNT", "C_ACC"),
            doc: "ADDx..z: XC1 + XI until OP1_EQS_7",
        },
        Row {
            name: "C_ACC",
            phase: Centroid,
            asserts: &["LOAD_XC1", "LOAD_YC1", "LOAD_ZC1", "INC_I"],
            next: Go("C_FETCH"),
            doc: "XC1.. <= sums; next point",
        },
        Row {
            name: "C_MUL_SETUP",
            phase: Centroid,
            asserts: &["CLEAR_I", "CLEAR_OP2"],
            next: Go("C_MUL"),
            doc: "I_CNT back to 0 for the distance loop",
        },
        Row {
            name: "C_MUL",
            phase: Centroid,
            asserts: &["EN_MULT1", "INC_OP2"],
            next: Wait("OP2_CNT", "C_STORE"),
            doc: "MULTx..z: XC1 * CONSTANT_1 until OP2_EQS_9",
        },
        Row {
            name: "C_STORE",
            phase: Centroid,
            asserts: &["LOAD_XC", "LOAD_YC", "LOAD_ZC"],
            next: Go("D_FETCH"),
            doc: "XC, YC, ZC <= centroid (the 104th clock edge)",
        },
        // 4.3.3.2
        Row {
            name: "D_FETCH",
            phase: Distance,
            asserts: &["LOAD_XI", "LOAD_YI", "LOAD_ZI", "CLEAR_OP2"],
            next: Cond(&[("I_EQS_9", "K_CHECK")], "D_SUB"),
            doc: "XI.. <= ROM[I_CNT]; leave the loop when I_EQS_9",
        },
        Row {
            name: "D_SUB",
            phase: Distance,
            asserts: &["EN_SUB1", "INC_OP2"],
            next: Wait("OP2_CNT", "D_SUB_ST"),
            doc: "SUBx..z: XI - XC until OP2_EQS_10",
        },
        Row {
            name: "D_SUB_ST",
            phase: Distance,
            asserts: &["LOAD_DIFFX1", "LOAD_DIFFY1", "LOAD_DIFFZ1", "CLEAR_OP2"],
            next: Go("D_SQ"),
            doc: "DIFFX1.. <= differences",
        },
        Row {
            name: "D_SQ",
            phase: Distance,
            asserts: &["EN_MULT2", "INC_OP2"],
            next: Wait("OP2_CNT", "D_SQ_ST"),
            doc: "MULTx_2..: squares until OP2_EQS_9",
        },
        Row {
            name: "D_SQ_ST",
            phase: Distance,
            asserts: &["LOAD_DIFFX2", "LOAD_DIFFY2", "LOAD_DIFFZ2", "CLEAR_OP1"],
            next: Go("D_XY"),
            doc: "DIFFX2.. <= squares",
        },
        Row {
            name: "D_XY",
            phase: Distance,
            asserts: &["EN_ADD2", "INC_OP1"],
            next: Wait("OP1_CNT", "D_XY_ST"),
            doc: "ADDxy until OP1_EQS_7",
        },
        Row {
            name: "D_XY_ST",
            phase: Distance,
            asserts: &["LOAD_SQR_XY", "CLEAR_OP1"],
            next: Go("D_XYZ"),
            doc: "SQR_XY <= DIFFX2 + DIFFY2",
        },
        Row {
            name: "D_XYZ",
            phase: Distance,
            asserts: &["EN_ADD3", "INC_OP1"],
            next: Wait("OP1_CNT", "D_XYZ_ST"),
            doc: "ADDxyz until OP1_EQS_7",
        },
        Row {
            name: "D_XYZ_ST",
            phase: Distance,
            asserts: &["LOAD_SQR_XYZ", "CLEAR_OP1"],
            next: Go("D_CMP"),
            doc: "SQR_XYZ <= squared distance",
        },
        Row {
            name: "D_CMP",
            phase: Distance,
            asserts: &["EN_CMP_THR", "INC_OP1"],
            next: Wait("OP1_CNT", "D_CMP_ST"),
            doc: "CMP_THR: SQR_XYZ < CONSTANT_2 until OP1_EQS_2",
        },
        Row {
            name: "D_CMP_ST",
            phase: Distance,
            asserts: &["LOAD_RESULT1", "CLEAR_OP2"],
            next: Go("D_DECIDE"),
            doc: "RESULT_1 <= comparison",
        },
        Row {
            name: "D_DECIDE",
            phase: Distance,
            asserts: &[],
            next: Cond(&[("RESULT1_EQS_1", "V_MUL")], "D_SKIP"),
            doc: "inside the threshold? (RESULT1_EQS_1)",
        },
        Row {
            name: "D_SKIP",
            phase: Distance,
            asserts: &["INC_I"],
            next: Go("D_FETCH"),
            doc: "point discarded; next point",
        },
        // 4.3.3.3
        Row {
            name: "V_MUL",
            phase: Covariance,
            asserts: &["EN_MULT3", "INC_OP2"],
            next: Wait("OP2_CNT", "V_MUL_ST"),
            doc: "MULTxy, MULTxz, MULTyz until OP2_EQS_9",
        },
        Row {
            name: "V_MUL_ST",
            phase: Covariance,
            asserts: &["LOAD_XY", "LOAD_XZ", "LOAD_YZ", "CLEAR_OP1"],
            next: Go("V_SUM"),
            doc: "XY, XZ, YZ <= products",
        },
        Row {
            name: "V_SUM",
            phase: Covariance,
            asserts: &["EN_ADDER4", "INC_OP1"],
            next: Wait("OP1_CNT", "V_SUM_ST"),
            doc: "SUMxx..SUMyz until OP1_EQS_7",
        },
        Row {
            name: "V_SUM_ST",
            phase: Covariance,
            asserts: &[
                "LOAD_COV1",
                "LOAD_COV2",
                "LOAD_COV3",
                "LOAD_COV12",
                "LOAD_COV13",
                "LOAD_COV23",
                "INC_K",
                "INC_I",
            ],
            next: Go("D_FETCH"),
            doc: "COV1.. <= sums; K_CNT + 1; next point",
        },
        Row {
            name: "K_CHECK",
            phase: Covariance,
            asserts: &["CLEAR_OP3"],
            next: Cond(&[("K_GT_6", "V_DIV")], "Z_OUT"),
            doc: "more than six points inside? (K_GT_6)",
        },
        Row {
            name: "V_DIV",
            phase: Covariance,
            asserts: &["EN_DIVIDER1", "INC_OP3"],
            next: Wait("OP3_CNT", "V_DIV_ST"),
            doc: "DIVxx..DIVyz: COV / CHANGE_K(K_CNT) until OP3_EQS_16",
        },
        Row {
            name: "V_DIV_ST",
            phase: Covariance,
            asserts: &[
                "LOAD_COVXX",
                "LOAD_COVYY",
                "LOAD_COVZZ",
                "LOAD_COVXY",
                "LOAD_COVXZ",
                "LOAD_COVYZ",
                "CLEAR_OP1",
                "CLEAR_OP2",
            ],
            next: Cond(&[("SIGMA_TRACE", "TR_ADD1")], "S_SUB"),
            doc: "COVXX.. <= covariance; the trace-following shift option computes sigma first",
        },
        Row {
            name: "TR_ADD1",
            phase: Shift,
            asserts: &["EN_ADDER_TRACE1", "INC_OP1"],
            next: Wait("OP1_CNT", "TR_ADD1_ST"),
            doc: "option: ADDtrace1: COVXX + COVYY until OP1_EQS_7",
        },
        Row {
            name: "TR_ADD1_ST",
            phase: Shift,
            asserts: &["LOAD_TRACE_XY", "CLEAR_OP1"],
            next: Go("TR_ADD2"),
            doc: "option: TRACE_XY <= COVXX + COVYY",
        },
        Row {
            name: "TR_ADD2",
            phase: Shift,
            asserts: &["EN_ADDER_TRACE2", "INC_OP1"],
            next: Wait("OP1_CNT", "TR_ADD2_ST"),
            doc: "option: ADDtrace2: TRACE_XY + COVZZ until OP1_EQS_7",
        },
        Row {
            name: "TR_ADD2_ST",
            phase: Shift,
            asserts: &["LOAD_TRACE", "CLEAR_OP2"],
            next: Go("TR_MUL"),
            doc: "option: TRACE <= trace of the covariance",
        },
        Row {
            name: "TR_MUL",
            phase: Shift,
            asserts: &["EN_MULT_SIGMA", "INC_OP2"],
            next: Wait("OP2_CNT", "TR_MUL_ST"),
            doc: "option: MULTsigma: TRACE * CONSTANT_6 until OP2_EQS_9",
        },
        Row {
            name: "TR_MUL_ST",
            phase: Shift,
            asserts: &["LOAD_SIGMA", "CLEAR_OP2"],
            next: Go("S_SUB"),
            doc: "option: SIGMA <= ratio * trace",
        },
        // 4.3.3.4: shift
        Row {
            name: "S_SUB",
            phase: Shift,
            asserts: &["EN_SUB3", "INC_OP2"],
            next: Wait("OP2_CNT", "S_SUB_ST"),
            doc: "SUB_shiftXX..: COVXX - CONSTANT_6 until OP2_EQS_10",
        },
        Row {
            name: "S_SUB_ST",
            phase: Shift,
            asserts: &["LOAD_COVXXs", "LOAD_COVYYs", "LOAD_COVZZs", "CLEAR_OP2"],
            next: Go("INV_M6"),
            doc: "COVXXs.. <= shifted diagonal",
        },
        // Appendix A: inverse
        Row {
            name: "INV_M6",
            phase: Inverse,
            asserts: &["EN_MULT6", "INC_OP2"],
            next: Wait("OP2_CNT", "INV_M6_ST"),
            doc: "MULT6_1..13 until OP2_EQS_9",
        },
        Row {
            name: "INV_M6_ST",
            phase: Inverse,
            asserts: &["LOAD_AUX_MULT6", "CLEAR_OP2"],
            next: Go("INV_M7"),
            doc: "AUX1..13_MULT6 <= products",
        },
        Row {
            name: "INV_M7",
            phase: Inverse,
            asserts: &["EN_MULT7", "INC_OP2"],
            next: Wait("OP2_CNT", "INV_M7_ST"),
            doc: "MULT7_1..5 until OP2_EQS_9",
        },
        Row {
            name: "INV_M7_ST",
            phase: Inverse,
            asserts: &["LOAD_AUX_MULT7", "CLEAR_OP1"],
            next: Go("INV_A9"),
            doc: "AUX1..5_MULT7 <= determinant terms",
        },
        Row {
            name: "INV_A9",
            phase: Inverse,
            asserts: &["EN_ADDER9", "INC_OP1"],
            next: Wait("OP1_CNT", "INV_A9_ST"),
            doc: "ADDER9_1, ADDER9_2 until OP1_EQS_7",
        },
        Row {
            name: "INV_A9_ST",
            phase: Inverse,
            asserts: &["LOAD_AUX_ADDER9", "CLEAR_OP1"],
            next: Go("INV_A10"),
            doc: "AUX1..2_ADDER9 <= sums",
        },
        Row {
            name: "INV_A10",
            phase: Inverse,
            asserts: &["EN_ADDER10", "INC_OP1"],
            next: Wait("OP1_CNT", "INV_A10_ST"),
            doc: "ADDER10 until OP1_EQS_7",
        },
        Row {
            name: "INV_A10_ST",
            phase: Inverse,
            asserts: &["LOAD_AUX_ADDER10", "CLEAR_OP2"],
            next: Go("INV_S3"),
            doc: "AUX_ADDER10 <= negative terms",
        },
        Row {
            name: "INV_S3",
            phase: Inverse,
            asserts: &["EN_SUB3", "INC_OP2"],
            next: Wait("OP2_CNT", "INV_S3_ST"),
            doc: "SUB3_1..7 until OP2_EQS_10",
        },
        Row {
            name: "INV_S3_ST",
            phase: Inverse,
            asserts: &["LOAD_AUX_SUB3", "CLEAR_OP3"],
            next: Go("INV_D4"),
            doc: "AUX1..6_SUB3 <= cofactors, AUX7_SUB3 <= det",
        },
        Row {
            name: "INV_D4",
            phase: Inverse,
            asserts: &["EN_DIV4", "INC_OP3"],
            next: Wait("OP3_CNT", "INV_D4_ST"),
            doc: "DIV4_1..6: cofactor / det until OP3_EQS_16",
        },
        Row {
            name: "INV_D4_ST",
            phase: Inverse,
            asserts: &["LOAD_INV_COV"],
            next: Cond(&[("START_DATA", "SV_CLR")], "E_START"),
            doc: "INV_COVXX.. <= inverse; the data start vector option ranks its diagonal first",
        },
        Row {
            name: "SV_CLR",
            phase: Eigenvector,
            asserts: &["CLEAR_OP1"],
            next: Go("SV_ABS"),
            doc: "option: OP1_CNT to 0 for the start vector's waits",
        },
        Row {
            name: "SV_ABS",
            phase: Eigenvector,
            asserts: &["EN_ABS_DIAG", "INC_OP1"],
            next: Wait("OP1_CNT", "SV_ABS_ST"),
            doc: "option: ABSdiag1..3: |INV_COVXX|, |INV_COVYY|, |INV_COVZZ| until OP1_EQS_1",
        },
        Row {
            name: "SV_ABS_ST",
            phase: Eigenvector,
            asserts: &["LOAD_ABS_DIAG", "CLEAR_OP1"],
            next: Go("SV_CMP"),
            doc: "option: ABS_DIAG1..3 <= magnitudes of the inverse's diagonal",
        },
        Row {
            name: "SV_CMP",
            phase: Eigenvector,
            asserts: &["EN_CMP_DIAG", "INC_OP1"],
            next: Wait("OP1_CNT", "SV_DECIDE"),
            doc: "option: CMPdiag12, CMPdiag13, CMPdiag23 until OP1_EQS_2",
        },
        Row {
            name: "SV_DECIDE",
            phase: Eigenvector,
            asserts: &[],
            next: Cond(&[("DIAG1_LT_DIAG2", "SV_DECIDE2")], "SV_DECIDE1"),
            doc: "option: is the y entry larger than the x entry? (DIAG1_LT_DIAG2)",
        },
        Row {
            name: "SV_DECIDE1",
            phase: Eigenvector,
            asserts: &[],
            next: Cond(&[("DIAG1_LT_DIAG3", "E_START_Z")], "E_START_X"),
            doc: "option: x or z? (DIAG1_LT_DIAG3; a tie keeps the first)",
        },
        Row {
            name: "SV_DECIDE2",
            phase: Eigenvector,
            asserts: &[],
            next: Cond(&[("DIAG2_LT_DIAG3", "E_START_Z")], "E_START_Y"),
            doc: "option: y or z? (DIAG2_LT_DIAG3)",
        },
        Row {
            name: "E_START_X",
            phase: Eigenvector,
            asserts: &["LOAD_EV0_1", "LOAD_EV0_2", "LOAD_EV0_3", "SEL_SV0"],
            next: Go("E_NORM"),
            doc: "option: EV0 <= the inverse's x column (SEL_SV = 01)",
        },
        Row {
            name: "E_START_Y",
            phase: Eigenvector,
            asserts: &["LOAD_EV0_1", "LOAD_EV0_2", "LOAD_EV0_3", "SEL_SV1"],
            next: Go("E_NORM"),
            doc: "option: EV0 <= the inverse's y column (SEL_SV = 10)",
        },
        Row {
            name: "E_START_Z",
            phase: Eigenvector,
            asserts: &[
                "LOAD_EV0_1",
                "LOAD_EV0_2",
                "LOAD_EV0_3",
                "SEL_SV0",
                "SEL_SV1",
            ],
            next: Go("E_NORM"),
            doc: "option: EV0 <= the inverse's z column (SEL_SV = 11)",
        },
        // 4.3.3.4: inverse power iteration
        Row {
            name: "E_START",
            phase: Eigenvector,
            asserts: &["LOAD_EV0_1", "LOAD_EV0_2", "LOAD_EV0_3"],
            next: Go("E_NORM"),
            doc: "EV0 <= (1, 1, 1) (SEL_EV0 = 0)",
        },
        Row {
            name: "E_NEXT",
            phase: Eigenvector,
            asserts: &["LOAD_EV0_1", "LOAD_EV0_2", "LOAD_EV0_3", "SEL_EV0", "INC_N"],
            next: Go("E_NORM"),
            doc: "EV0 <= NEW_EV0 (SEL_EV0 = 1); N_CNT + 1",
        },
        Row {
            name: "E_NORM",
            phase: Norm,
            asserts: &["START_NORM_EV0"],
            next: WaitChild(0, "E_NORM_ST"),
            doc: "NORM_COMPUTATION of EV0 until its DONE",
        },
        Row {
            name: "E_NORM_ST",
            phase: Eigenvector,
            asserts: &["LOAD_NORM_EV0", "CLEAR_OP3"],
            next: Go("E_DIV"),
            doc: "NORM_EV0 <= ||EV0||",
        },
        Row {
            name: "E_DIV",
            phase: Eigenvector,
            asserts: &["EN_DIV_EV", "INC_OP3"],
            next: Wait("OP3_CNT", "E_DIV_ST"),
            doc: "EV0 / NORM_EV0 until OP3_EQS_16",
        },
        Row {
            name: "E_DIV_ST",
            phase: Eigenvector,
            asserts: &["LOAD_EV_1", "LOAD_EV_2", "LOAD_EV_3", "CLEAR_OP2"],
            next: Go("E_MUL"),
            doc: "EV <= EV0 / ||EV0||",
        },
        Row {
            name: "E_MUL",
            phase: Eigenvector,
            asserts: &["EN_MULT4", "INC_OP2"],
            next: Wait("OP2_CNT", "E_MUL_ST"),
            doc: "MULTa..MULTj until OP2_EQS_9",
        },
        Row {
            name: "E_MUL_ST",
            phase: Eigenvector,
            asserts: &[
                "LOAD_A",
                "LOAD_B",
                "LOAD_C",
                "LOAD_D",
                "LOAD_E",
                "LOAD_F",
                "LOAD_G",
                "LOAD_H",
                "LOAD_J",
                "CLEAR_OP1",
            ],
            next: Go("E_ADD1"),
            doc: "A..J <= products",
        },
        Row {
            name: "E_ADD1",
            phase: Eigenvector,
            asserts: &["EN_ADDER5", "INC_OP1"],
            next: Wait("OP1_CNT", "E_ADD1_ST"),
            doc: "ADDab, ADDde, ADDgh until OP1_EQS_7",
        },
        Row {
            name: "E_ADD1_ST",
            phase: Eigenvector,
            asserts: &["LOAD_AB", "LOAD_DE", "LOAD_GH", "CLEAR_OP1"],
            next: Go("E_ADD2"),
            doc: "AB, DE, GH <= sums",
        },
        Row {
            name: "E_ADD2",
            phase: Eigenvector,
            asserts: &["EN_ADDER6", "INC_OP1"],
            next: Wait("OP1_CNT", "E_ADD2_ST"),
            doc: "AB + C, DE + F, GH + J until OP1_EQS_7",
        },
        Row {
            name: "E_ADD2_ST",
            phase: Eigenvector,
            asserts: &[
                "LOAD_NEW_EV0_1",
                "LOAD_NEW_EV0_2",
                "LOAD_NEW_EV0_3",
                "CLEAR_OP2",
            ],
            next: Go("T_MUL"),
            doc: "NEW_EV0 <= INV * EV",
        },
        Row {
            name: "T_MUL",
            phase: Eigenvector,
            asserts: &["EN_MULT5", "INC_OP2"],
            next: Wait("OP2_CNT", "T_MUL_ST"),
            doc: "MULTtheta1..3 until OP2_EQS_9",
        },
        Row {
            name: "T_MUL_ST",
            phase: Eigenvector,
            asserts: &["LOAD_THETA1", "LOAD_THETA2", "LOAD_THETA3", "CLEAR_OP1"],
            next: Go("T_ADD1"),
            doc: "THETA1..3 <= NEW_EV0 .* EV",
        },
        Row {
            name: "T_ADD1",
            phase: Eigenvector,
            asserts: &["EN_ADDER7", "INC_OP1"],
            next: Wait("OP1_CNT", "T_ADD1_ST"),
            doc: "ADDtheta_nf until OP1_EQS_7",
        },
        Row {
            name: "T_ADD1_ST",
            phase: Eigenvector,
            asserts: &["LOAD_THETA_NF", "CLEAR_OP1"],
            next: Go("T_ADD2"),
            doc: "THETA_NF <= THETA1 + THETA2",
        },
        Row {
            name: "T_ADD2",
            phase: Eigenvector,
            asserts: &["EN_ADDER8", "INC_OP1"],
            next: Wait("OP1_CNT", "T_ADD2_ST"),
            doc: "ADDtheta until OP1_EQS_7",
        },
        Row {
            name: "T_ADD2_ST",
            phase: Eigenvector,
            asserts: &["LOAD_THETA", "CLEAR_OP2"],
            next: Go("P_MUL"),
            doc: "THETA <= THETA_NF + THETA3",
        },
        Row {
            name: "P_MUL",
            phase: Eigenvector,
            asserts: &["EN_MULT6", "INC_OP2"],
            next: Wait("OP2_CNT", "P_MUL_ST"),
            doc: "MULTpartcheck1..3: THETA * EV until OP2_EQS_9",
        },
        Row {
            name: "P_MUL_ST",
            phase: Eigenvector,
            asserts: &[
                "LOAD_PART_VEC_CHECK1",
                "LOAD_PART_VEC_CHECK2",
                "LOAD_PART_VEC_CHECK3",
                "CLEAR_OP2",
            ],
            next: Go("P_SUB"),
            doc: "PART_VEC_CHECK <= THETA * EV",
        },
        Row {
            name: "P_SUB",
            phase: Eigenvector,
            asserts: &["EN_SUB4", "INC_OP2"],
            next: Wait("OP2_CNT", "P_SUB_ST"),
            doc: "SUBcheck1..3 until OP2_EQS_10",
        },
        Row {
            name: "P_SUB_ST",
            phase: Eigenvector,
            asserts: &["LOAD_VEC_CHECK1", "LOAD_VEC_CHECK2", "LOAD_VEC_CHECK3"],
            next: Go("P_NORM"),
            doc: "VEC_CHECK <= NEW_EV0 - THETA * EV",
        },
        Row {
            name: "P_NORM",
            phase: Norm,
            asserts: &["START_NORM_VEC_CHECK"],
            next: WaitChild(1, "P_NORM_ST"),
            doc: "NORM_COMPUTATION of VEC_CHECK until its DONE",
        },
        Row {
            name: "P_NORM_ST",
            phase: Eigenvector,
            asserts: &["LOAD_NORM_VEC_CHECK", "CLEAR_OP1"],
            next: Go("P_ABS"),
            doc: "NORM_VEC_CHECK <= ||VEC_CHECK||",
        },
        Row {
            name: "P_ABS",
            phase: Eigenvector,
            asserts: &["EN_ABS1", "INC_OP1"],
            next: Wait("OP1_CNT", "P_ABS_ST"),
            doc: "ABStheta until OP1_EQS_1",
        },
        Row {
            name: "P_ABS_ST",
            phase: Eigenvector,
            asserts: &["LOAD_ABS_THETA", "CLEAR_OP2"],
            next: Go("P_THR"),
            doc: "ABS_THETA <= |THETA|",
        },
        Row {
            name: "P_THR",
            phase: Eigenvector,
            asserts: &["EN_MULT7", "INC_OP2"],
            next: Wait("OP2_CNT", "P_THR_ST"),
            doc: "MULTfinal_thr: ABS_THETA * CONSTANT_5 until OP2_EQS_9",
        },
        Row {
            name: "P_THR_ST",
            phase: Eigenvector,
            asserts: &["LOAD_FINAL_THR", "CLEAR_OP1"],
            next: Go("P_CMP"),
            doc: "FINAL_THR <= |THETA| * delta",
        },
        Row {
            name: "P_CMP",
            phase: Eigenvector,
            asserts: &["EN_CMP2", "INC_OP1"],
            next: Wait("OP1_CNT", "P_DECIDE"),
            doc: "EV_CMP_THR until OP1_EQS_2",
        },
        Row {
            name: "P_DECIDE",
            phase: Eigenvector,
            asserts: &["CLEAR_OP3"],
            next: Cond(
                &[("NORM_VEC_CHECK_LT_THR", "O_DIV"), ("N_EQS_255", "O_DIV")],
                "E_NEXT",
            ),
            doc: "stop when NORM_VEC_CHECK_LT_THR or N_EQS_255, else iterate",
        },
        // Output
        Row {
            name: "O_DIV",
            phase: Output,
            asserts: &["EN_DIV_N", "INC_OP3"],
            next: Wait("OP3_CNT", "O_DIV_ST"),
            doc: "NEW_EV0 / THETA until OP3_EQS_16",
        },
        Row {
            name: "O_DIV_ST",
            phase: Output,
            asserts: &["LOAD_NXYZ"],
            next: Go("DONE"),
            doc: "NX, NY, NZ <= NEW_EV0 / THETA",
        },
        Row {
            name: "Z_OUT",
            phase: Output,
            asserts: &["CLEAR_NXYZ"],
            next: Go("DONE"),
            doc: "six or fewer points: N = (0, 0, 0)",
        },
        Row {
            name: "DONE",
            phase: Output,
            asserts: &["DONE"],
            next: Halt,
            doc: "normal available; wait for RESET",
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unit::{Config, Hardware};

    /// `Hardware::new`'s error for the unit's table with `edit` applied to its rows.
    fn error_with(edit: impl FnOnce(&mut Vec<Row>)) -> String {
        match Hardware::with_design(&Config::default(), unit_design_edited(edit)) {
            Ok(_) => panic!("the edited table was accepted"),
            Err(e) => e.to_string(),
        }
    }

    fn row<'a>(rows: &'a mut [Row], name: &str) -> &'a mut Row {
        rows.iter_mut().find(|r| r.name == name).unwrap()
    }

    #[test]
    fn the_thesis_tables_hold_together() {
        assert!(unit_design().is_ok());
        assert!(norm_table().is_ok());
        // Every control signal is asserted somewhere: none is declared for nothing.
        let d = unit_design().unwrap();
        assert!(d.signals.contains(&"DONE"));
        assert_eq!(unit_design_edited(|_| {}).unwrap().signals, d.signals);
    }

    #[test]
    fn a_misspelt_signal_in_a_row_names_the_row_and_the_nearest_signals() {
        let e =
            error_with(|rows| row(rows, "C_STORE").asserts = &["LOAD_XCC", "LOAD_YC", "LOAD_ZC"]);
        assert!(e.contains("NE1"), "{e}");
        assert!(
            e.contains(
                "state C_STORE: no control signal named LOAD_XCC is declared (nearest: LOAD_XC"
            ),
            "{e}"
        );
        // LOAD_XC is now asserted by no state: reported too.
        assert!(
            e.contains("control signal LOAD_XC is declared but no state asserts it"),
            "{e}"
        );
    }

    #[test]
    fn an_unknown_status_or_state_in_a_transition_is_an_error() {
        let e = error_with(|rows| {
            row(rows, "S0").next = RowNext::Cond(&[("I_EQS_99", "C_FETCH")], "S0");
        });
        assert!(
            e.contains("state S0: no status signal named I_EQS_99 is declared (nearest: I_EQS_9)"),
            "{e}"
        );
        let e = error_with(|rows| row(rows, "S0").next = RowNext::Go("C_LAOD"));
        assert!(
            e.contains("state S0: no state named C_LAOD is declared"),
            "{e}"
        );
        let e = error_with(|rows| row(rows, "S0").next = RowNext::Wait("OP1_CT", "S0"));
        assert!(
            e.contains("state S0: no counter named OP1_CT is declared (nearest: OP1_CNT"),
            "{e}"
        );
    }

    #[test]
    fn a_declared_signal_no_state_asserts_is_an_error() {
        let e = error_with(|rows| {
            let r = row(rows, "C_STORE");
            let kept: Vec<&'static str> = r
                .asserts
                .iter()
                .copied()
                .filter(|&s| s != "LOAD_ZC")
                .collect();
            r.asserts = Box::leak(kept.into_boxed_slice());
        });
        assert_eq!(
            e,
            "the design table of NE1 does not hold together: \
             control signal LOAD_ZC is declared but no state asserts it"
        );
    }
}
