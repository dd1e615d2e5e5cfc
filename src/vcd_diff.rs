//! Compares a simulator's VCD of the unit with the model's, instant by instant.
//!
//! The model's dump (`normal-rtl trace`, [`crate::trace`]) names every register, counter
//! and controller state by its thesis name, in scopes per algorithm step. A simulator's
//! dump of the generated VHDL (GHDL's `--vcd`, ModelSim's `vcd`) names them after the
//! VHDL hierarchy, in lower case: the register XC1 is the signal `xc1_q` of the datapath
//! under the unit's instance `ne1`. [`compare_files`] matches them by name and compares every
//! value at every instant up to the model's last edge; the first difference is reported
//! with the signal and the clock cycle.
//!
//! Matching, case-insensitively: the simulator's unit is the one scope named like the
//! model's top scope (`NE1`), each child block (`NORM_COMPUTATION_EV0`) the one scope of
//! that name below it; a model variable `NAME` of a block matches a simulator variable
//! named `NAME` or `NAME_q` (a bit range such as `[31:0]` ignored) inside that block's
//! scope and outside its children's, the least deep one winning. By default the model's
//! `reg` variables are compared (registers, counters, `STATE`); `all` compares every
//! variable (control and status signals, core outputs, CLOCK, RESET too).
//!
//! The reader is this module's own, not the `vcd` crate's, because simulators write
//! nine-valued `std_logic` states (`U`, `W`, `-`, ...) that VCD's four values do not
//! include; any bit other than 0 and 1 makes the value undefined, which equals nothing.

use std::collections::HashMap;
use std::fmt;
use std::io::{self, BufRead};
use std::path::Path;

/// A variable declared in a dump.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VarDecl {
    /// The scopes it is in, outermost first.
    pub scope: Vec<String>,
    /// Its name, without a bit range.
    pub name: String,
    /// `reg`, `wire`, ...
    pub kind: String,
    /// Width in bits.
    pub width: u32,
    /// The identifier code its changes use.
    pub id: String,
}

impl VarDecl {
    /// `scope.scope.name`.
    pub fn path(&self) -> String {
        let mut s = self.scope.join(".");
        if !s.is_empty() {
            s.push('.');
        }
        s.push_str(&self.name);
        s
    }
}

/// The header of a dump: its time unit and variables.
#[derive(Clone, Debug, Default)]
pub struct Header {
    /// Femtoseconds per time step.
    pub timescale_fs: u64,
    /// Every variable, in declaration order.
    pub vars: Vec<VarDecl>,
}

/// A value: the bits of a vector (its low 64), or `None` when a bit is not 0 or 1.
pub type Bits = Option<u64>;

/// A dump read back: its header, the changes of the selected variables (time in
/// femtoseconds, the last value of each time step), and its last time.
#[derive(Clone, Debug, Default)]
pub struct Dump {
    /// The header.
    pub header: Header,
    /// Changes by identifier code.
    pub changes: HashMap<String, Vec<(u64, Bits)>>,
    /// The last timestamp, in femtoseconds.
    pub end_fs: u64,
}

/// A malformed dump or a failed comparison setup.
#[derive(Debug)]
pub struct DiffError(pub String);

impl fmt::Display for DiffError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for DiffError {}

fn unit_fs(u: &str) -> Option<u64> {
    Some(match u {
        "s" => 1_000_000_000_000_000,
        "ms" => 1_000_000_000_000,
        "us" => 1_000_000_000,
        "ns" => 1_000_000,
        "ps" => 1_000,
        "fs" => 1,
        _ => return None,
    })
}

/// The bits of a vector or scalar value token.
fn bits(v: &str) -> Bits {
    let mut b = 0u64;
    for c in v.bytes() {
        b = b << 1
            | match c {
                b'0' => 0,
                b'1' => 1,
                _ => return None,
            };
    }
    Some(b)
}

/// Reads a dump, keeping the changes of the variables `select` picks from the header.
pub fn read(
    r: impl BufRead,
    what: &str,
    select: impl FnOnce(&Header) -> Vec<String>,
) -> Result<Dump, DiffError> {
    let err = |m: String| DiffError(format!("{what}: {m}"));
    let mut lines = r.lines();
    let mut toks: std::collections::VecDeque<String> = Default::default();
    let mut next =
        |toks: &mut std::collections::VecDeque<String>| -> Result<Option<String>, DiffError> {
            loop {
                if let Some(t) = toks.pop_front() {
                    return Ok(Some(t));
                }
                match lines.next() {
                    None => return Ok(None),
                    Some(l) => {
                        let l = l.map_err(|e| err(e.to_string()))?;
                        toks.extend(l.split_whitespace().map(str::to_string));
                    }
                }
            }
        };
    let mut h = Header {
        timescale_fs: 1,
        vars: Vec::new(),
    };
    let mut scope: Vec<String> = Vec::new();
    // Header.
    loop {
        let t = next(&mut toks)?.ok_or_else(|| err("no $enddefinitions".into()))?;
        let mut body = Vec::new();
        if !t.starts_with('$') {
            return Err(err(format!("unexpected {t:?} in the header")));
        }
        loop {
            let x = next(&mut toks)?.ok_or_else(|| err(format!("{t} without $end")))?;
            if x == "$end" {
                break;
            }
            body.push(x);
        }
        match t.as_str() {
            "$scope" => scope.push(body.get(1).cloned().unwrap_or_default()),
            "$upscope" => {
                scope.pop();
            }
            "$var" => {
                if body.len() < 4 {
                    return Err(err(format!("$var {}", body.join(" "))));
                }
                let width = body[1]
                    .parse()
                    .map_err(|_| err(format!("$var width {:?}", body[1])))?;
                let name = body[3].split('[').next().unwrap_or("").to_string();
                h.vars.push(VarDecl {
                    scope: scope.clone(),
                    name,
                    kind: body[0].clone(),
                    width,
                    id: body[2].clone(),
                });
            }
            "$timescale" => {
                let s = body.concat();
                let i = s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
                let n: u64 = s[..i].parse().map_err(|_| err(format!("timescale {s}")))?;
                let u = unit_fs(&s[i..]).ok_or_else(|| err(format!("timescale {s}")))?;
                h.timescale_fs = n * u;
            }
            "$enddefinitions" => break,
            _ => {}
        }
    }
    let keep: std::collections::HashSet<String> = select(&h).into_iter().collect();
    let mut d = Dump {
        header: h,
        changes: HashMap::new(),
        end_fs: 0,
    };
    let ts = d.header.timescale_fs;
    let mut now = 0u64;
    let record = |d: &mut Dump, id: &str, v: Bits, now: u64| {
        if keep.contains(id) {
            let h = d.changes.entry(id.to_string()).or_default();
            match h.last_mut() {
                Some(last) if last.0 == now => last.1 = v,
                _ => h.push((now, v)),
            }
        }
    };
    while let Some(t) = next(&mut toks)? {
        let b = t.as_bytes()[0];
        match b {
            b'#' => {
                now = t[1..]
                    .parse::<u64>()
                    .map_err(|_| err(format!("timestamp {t}")))?
                    * ts;
                d.end_fs = now;
            }
            b'$' => {
                if t == "$comment" {
                    while let Some(x) = next(&mut toks)? {
                        if x == "$end" {
                            break;
                        }
                    }
                }
            }
            b'b' | b'B' | b'r' | b'R' | b's' | b'S' => {
                let id = next(&mut toks)?.ok_or_else(|| err(format!("{t} without a code")))?;
                let v = if matches!(b, b'b' | b'B') {
                    bits(&t[1..])
                } else {
                    None
                };
                record(&mut d, &id, v, now);
            }
            _ => {
                let v = bits(&t[..1]);
                record(&mut d, &t[1..], v, now);
            }
        }
    }
    Ok(d)
}

/// Reads a dump file.
pub fn read_file(
    path: &Path,
    select: impl FnOnce(&Header) -> Vec<String>,
) -> Result<Dump, DiffError> {
    let f = std::fs::File::open(path).map_err(|e| DiffError(format!("{}: {e}", path.display())))?;
    read(
        io::BufReader::with_capacity(1 << 20, f),
        &path.display().to_string(),
        select,
    )
}

/// What to compare.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Every model variable, not only the `reg` ones.
    pub all: bool,
    /// The clock period in femtoseconds, to name the cycle of a difference.
    pub period_fs: u64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            all: false,
            period_fs: crate::trace::CLOCK_PERIOD_NS * 1_000_000,
        }
    }
}

/// The first difference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mismatch {
    /// The model's variable (`NE1.centroid.XC1`).
    pub model_var: String,
    /// The simulator's.
    pub sim_var: String,
    /// When, in femtoseconds.
    pub time_fs: u64,
    /// The model's value then.
    pub model: Bits,
    /// The simulator's.
    pub sim: Bits,
}

/// The outcome of [`compare_files`].
#[derive(Clone, Debug)]
pub struct Report {
    /// Variable pairs compared.
    pub compared: usize,
    /// The model's variables without a simulator counterpart.
    pub missing: Vec<String>,
    /// The earliest difference (ties: in the model's declaration order).
    pub first: Option<Mismatch>,
    /// How many pairs differ somewhere.
    pub differing: usize,
    /// The model's last time, up to which everything was compared.
    pub end_fs: u64,
    /// The clock period used for cycle numbers.
    pub period_fs: u64,
}

impl Report {
    /// Whether every model variable was found and equal throughout.
    pub fn equal(&self) -> bool {
        self.missing.is_empty() && self.first.is_none()
    }
}

fn show(v: Bits) -> String {
    v.map_or("undefined".into(), |b| format!("0x{b:X}"))
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let cycles = self.end_fs / self.period_fs;
        if let Some(m) = &self.first {
            writeln!(
                f,
                "first difference at cycle {} ({} ps): {} is {} in the model, {} in the \
                 simulation ({}); {} of {} signals differ",
                m.time_fs / self.period_fs,
                m.time_fs / 1000,
                m.model_var,
                show(m.model),
                show(m.sim),
                m.sim_var,
                self.differing,
                self.compared
            )?;
        }
        for m in &self.missing {
            writeln!(f, "{m}: not in the simulation")?;
        }
        if self.equal() {
            writeln!(
                f,
                "{} signals equal at every instant of {cycles} cycles",
                self.compared
            )?;
        }
        Ok(())
    }
}

/// The value of a change list at time `t`.
fn at(h: &[(u64, Bits)], t: u64) -> Bits {
    match h.partition_point(|c| c.0 <= t) {
        0 => None,
        i => h[i - 1].1,
    }
}

/// The first time up to `end` at which two change lists differ.
fn first_difference(a: &[(u64, Bits)], b: &[(u64, Bits)], end: u64) -> Option<u64> {
    let mut times: Vec<u64> = a
        .iter()
        .chain(b)
        .map(|c| c.0)
        .filter(|&t| t <= end)
        .collect();
    times.push(0);
    times.sort_unstable();
    times.dedup();
    times.into_iter().find(|&t| at(a, t) != at(b, t))
}

/// Compares the model's dump `model` with a simulator's `sim` (see the module doc).
pub fn compare_files(model: &Path, sim: &Path, opts: Options) -> Result<Report, DiffError> {
    let m = read_file(model, |h| h.vars.iter().map(|v| v.id.clone()).collect())?;
    let wanted = wanted(&m.header, opts);
    let top = wanted
        .first()
        .map(|v| v.scope[0].clone())
        .ok_or_else(|| DiffError(format!("{}: no variables", model.display())))?;
    let machines = machine_scopes(&m.header);
    let mut pairs: Vec<(VarDecl, Option<VarDecl>)> = Vec::new();
    let s = read_file(sim, |h| {
        for v in &wanted {
            pairs.push((v.clone(), find(h, &top, &machines, v)));
        }
        pairs
            .iter()
            .filter_map(|p| p.1.as_ref().map(|s| s.id.clone()))
            .collect()
    })?;
    if pairs.iter().all(|p| p.1.is_none()) {
        return Err(DiffError(format!(
            "{}: no scope named {top} with the model's signals",
            sim.display()
        )));
    }
    let end = m.end_fs;
    let mut report = Report {
        compared: 0,
        missing: Vec::new(),
        first: None,
        differing: 0,
        end_fs: end,
        period_fs: opts.period_fs,
    };
    if s.end_fs < end {
        return Err(DiffError(format!(
            "{} ends at {} ps, before the model's {} ps",
            sim.display(),
            s.end_fs / 1000,
            end / 1000
        )));
    }
    let empty = Vec::new();
    for (mv, sv) in &pairs {
        let Some(sv) = sv else {
            report.missing.push(mv.path());
            continue;
        };
        report.compared += 1;
        let a = m.changes.get(&mv.id).unwrap_or(&empty);
        let b = s.changes.get(&sv.id).unwrap_or(&empty);
        if let Some(t) = first_difference(a, b, end) {
            report.differing += 1;
            if report.first.as_ref().is_none_or(|f| t < f.time_fs) {
                report.first = Some(Mismatch {
                    model_var: mv.path(),
                    sim_var: sv.path(),
                    time_fs: t,
                    model: at(a, t),
                    sim: at(b, t),
                });
            }
        }
    }
    Ok(report)
}

/// The model variables to compare.
fn wanted(h: &Header, opts: Options) -> Vec<VarDecl> {
    h.vars
        .iter()
        .filter(|v| !v.scope.is_empty() && (opts.all || v.kind == "reg"))
        .cloned()
        .collect()
}

/// The model's block scopes: the top scope and every scope that has a STATE of its own,
/// as paths.
fn machine_scopes(h: &Header) -> Vec<Vec<String>> {
    let mut v: Vec<Vec<String>> = h
        .vars
        .iter()
        .filter(|x| x.name == crate::trace::STATE_VAR && !x.scope.is_empty())
        .map(|x| x.scope.clone())
        .collect();
    v.sort();
    v.dedup();
    v
}

fn eq(a: &str, b: &str) -> bool {
    a.eq_ignore_ascii_case(b)
}

/// The simulator's counterpart of model variable `v`.
fn find(h: &Header, top: &str, machines: &[Vec<String>], v: &VarDecl) -> Option<VarDecl> {
    // The model variable's block: the longest block scope its scope starts with.
    let block = machines
        .iter()
        .filter(|m| v.scope.starts_with(m))
        .max_by_key(|m| m.len())?;
    let children: Vec<&String> = machines
        .iter()
        .filter(|m| m.len() > block.len() && m.starts_with(block))
        .map(|m| &m[block.len()])
        .collect();
    let names = [v.name.clone(), format!("{}_q", v.name)];
    let mut best: Option<(usize, &VarDecl)> = None;
    for s in &h.vars {
        if !names.iter().any(|n| eq(n, &s.name)) {
            continue;
        }
        // The unit's scope in the simulation, then each block name of the model's path.
        let Some(root) = s.scope.iter().position(|x| eq(x, top)) else {
            continue;
        };
        let mut pos = root;
        let mut ok = true;
        for name in &block[1..] {
            match s.scope[pos + 1..].iter().position(|x| eq(x, name)) {
                Some(i) => pos += 1 + i,
                None => {
                    ok = false;
                    break;
                }
            }
        }
        // Not inside a child block's scope.
        if !ok
            || s.scope[pos + 1..]
                .iter()
                .any(|x| children.iter().any(|c| eq(c, x)))
        {
            continue;
        }
        let depth = s.scope.len() - pos;
        if best.is_none_or(|(d, _)| depth < d) {
            best = Some((depth, s));
        }
    }
    best.map(|b| b.1.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODEL: &str = "$timescale 100 ps $end\n$scope module NE1 $end\n\
        $var reg 2 ! STATE $end\n$scope module centroid $end\n$var reg 4 \" XC1 $end\n\
        $upscope $end\n$scope module NORM_COMPUTATION_EV0 $end\n$var reg 1 # STATE $end\n\
        $var reg 4 $ X $end\n$upscope $end\n$upscope $end\n$enddefinitions $end\n\
        #0\n$dumpvars\nb0 !\nb0 \"\n0#\nb0 $\n$end\n#50\nb1 !\nb101 \"\n#100\nb11 $\n";

    fn sim(xc1_at_10ns: &str) -> String {
        format!(
            "$timescale 1 fs $end\n$scope module tb $end\n$scope module ne1 $end\n\
             $scope module controller $end\n$var reg 2 a state[1:0] $end\n$upscope $end\n\
             $scope module datapath $end\n$var reg 4 b xc1_q[3:0] $end\n\
             $var reg 4 e x_q[3:0] $end\n\
             $scope module norm_computation_ev0 $end\n$scope module controller $end\n\
             $var reg 1 c state $end\n$upscope $end\n$scope module datapath $end\n\
             $var reg 4 d x_q[3:0] $end\n$upscope $end\n$upscope $end\n$upscope $end\n\
             $upscope $end\n$upscope $end\n$enddefinitions $end\n#0\nb00 a\nbUUUU b\n\
             0c\nb0000 d\nb1111 e\n#0\nb0000 b\n#5000000\nb01 a\nb0101 b\n#10000000\n\
             {xc1_at_10ns}\nb0011 d\n#15000000\n"
        )
    }

    fn run(sim_text: &str) -> Report {
        let dir = std::env::temp_dir().join(format!("vcd_diff_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (m, s) = (dir.join("m.vcd"), dir.join(sim_text.len().to_string()));
        std::fs::write(&m, MODEL).unwrap();
        std::fs::write(&s, sim_text).unwrap();
        compare_files(&m, &s, Options::default()).unwrap()
    }

    #[test]
    fn equal_dumps_match_by_name_across_hierarchies() {
        // XC1 is undefined in the first delta of time 0 and 0 by its end: equal.
        let r = run(&sim("b0101 b"));
        assert!(r.equal(), "{r}");
        assert_eq!(r.compared, 4);
    }

    #[test]
    fn the_first_difference_names_signal_and_cycle() {
        let r = run(&sim("b0111 b"));
        let m = r.first.clone().unwrap();
        assert_eq!(m.model_var, "NE1.centroid.XC1");
        assert_eq!(m.sim_var, "tb.ne1.datapath.xc1_q");
        assert_eq!((m.time_fs, m.model, m.sim), (10_000_000, Some(5), Some(7)));
        assert!(
            r.to_string()
                .starts_with("first difference at cycle 2 (10000 ps)"),
            "{r}"
        );
        // The child's X is its own, not the unit's datapath's x_q.
        let r = run(&sim("b0101 b").replace("b0011 d", "b0010 d"));
        assert_eq!(
            r.first.unwrap().sim_var,
            "tb.ne1.datapath.norm_computation_ev0.datapath.x_q"
        );
    }
}
