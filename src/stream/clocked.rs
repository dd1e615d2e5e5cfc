//! The streaming unit's clocked model: [`StreamUnit`], one rising edge per
//! [`StreamUnit::tick`]. Every operation of the schedule is issued on its core on its
//! edge and its result written back `latency` edges later; the controller's data
//! decisions read those results. Its blocks answer to their names ([`StreamUnit::names`]).

use std::collections::VecDeque;
use std::sync::Arc;

use super::derive::{Dataflow, Graph, Node, NodeId, READOUT, Region};
use super::flow::{Class, Flow, Oracle};
use super::schedule::{RegionSchedule, Schedule, core_names};
use super::{Drive, PixelResult, Report, Stream, StreamRun, StreamStatus};
use crate::arith::{Arith, Format};
use crate::unit::{Name, NameError, NameKind};

/// The words of one neighbourhood in a region: each node's word, valid when its stamp is
/// the context's generation.
#[derive(Clone, Debug)]
struct Ctx {
    vals: Vec<u32>,
    stamp: Vec<u32>,
    generation: u32,
    /// The edge the neighbourhood entered, while it is in the region.
    t0: Option<u64>,
}

impl Ctx {
    fn new(n: usize) -> Self {
        Self {
            vals: vec![0; n],
            stamp: vec![0; n],
            generation: 0,
            t0: None,
        }
    }

    fn enter(&mut self, t0: u64) {
        self.generation = self.generation.wrapping_add(1);
        self.t0 = Some(t0);
    }

    fn set(&mut self, n: NodeId, v: u32) {
        self.vals[n as usize] = v;
        self.stamp[n as usize] = self.generation;
    }

    /// A node's word: a core's result must have been written back; logic is evaluated
    /// from its inputs (combinational, as the multiplexers and comparators are).
    fn value(&mut self, g: &Graph, ar: &Arith, f: Format, n: NodeId) -> u32 {
        let i = n as usize;
        if self.stamp[i] == self.generation {
            return self.vals[i];
        }
        let node = g.nodes[i];
        match node {
            Node::Const(k) => return k,
            Node::Core(..) | Node::Rom(_) | Node::In(_) => {
                panic!("node {n} ({node:?}) is read before the schedule makes it ready")
            }
            _ => {}
        }
        for j in node.inputs() {
            self.value(g, ar, f, j);
        }
        let v = node.eval(ar, f, |j| match g.nodes[j as usize] {
            Node::Const(k) => k,
            _ => self.vals[j as usize],
        });
        self.set(n, v);
        v
    }
}

/// One pipelined core of the pool: the crate's IP core, its enable held high (a fully
/// pipelined core takes operands on every edge), and whether an operation of the schedule
/// issued on it on the last edge. What its result port holds on an edge, and where that
/// goes, the schedule says: the operation issued `latency` edges earlier.
#[derive(Clone, Debug)]
struct Pipe {
    core: crate::ip::IpCore,
    latency: u64,
    /// `EN_x`: an operation of the schedule issued on the last edge.
    en: bool,
    /// The operation each residue of the front's interval issues on it: (trip, index into
    /// the region's `ops`).
    table: Vec<Option<(bool, u32)>>,
}

#[derive(Clone, Debug)]
struct Data {
    df: Arc<Dataflow>,
    sched: Arc<Schedule>,
    stream: Stream,
    arith: Arith,
    format: Format,
    /// The line buffers: the last 2 W + 3 pixels, by pixel index modulo their size.
    line: Vec<[f32; 3]>,
    jobs: VecDeque<[[u32; 9]; 3]>,
    front: Vec<Ctx>,
    queue: VecDeque<Vec<u32>>,
    slots: Vec<Ctx>,
    /// Results by pixel index modulo the reorder buffer's size.
    results: Vec<PixelResult>,
    pipes: Vec<Pipe>,
    issued: [u64; 8],
    front_roms: Vec<(NodeId, u8)>,
    trip_ins: Vec<(NodeId, usize)>,
}

impl Data {
    fn front_ctx(&mut self, t0: u64) -> &mut Ctx {
        let ii = u64::from(self.sched.front.ii);
        let n = self.front.len() as u64;
        &mut self.front[((t0 / ii) % n) as usize]
    }
}

/// Evaluates a region's outputs in a context.
fn outputs(g: &Graph, ar: &Arith, f: Format, ctx: &mut Ctx, r: &Region) -> (bool, [u32; READOUT]) {
    let done = ctx.value(g, ar, f, r.done) & 1 == 1;
    let mut w = [0u32; READOUT];
    if done {
        for (x, &n) in w.iter_mut().zip(&r.readout) {
            *x = ctx.value(g, ar, f, n);
        }
    }
    (done, w)
}

impl Oracle for Data {
    fn class(&mut self, q: usize) -> Class {
        let w = self.stream.params.width;
        let hood: [[f32; 3]; 9] = {
            let idx = super::hood_index(w, q);
            let n = self.line.len();
            std::array::from_fn(|i| self.line[idx[i] % n])
        };
        let roms = self.stream.roms(&hood);
        if self.stream.skip(&roms) {
            let n = self.results.len();
            self.results[q % n] = PixelResult::empty(StreamStatus::NonFinite);
            return Class::NonFinite;
        }
        self.jobs.push_back(roms);
        Class::Compute
    }

    fn front_start(&mut self, _q: usize, t: u64) {
        let roms = self.jobs.pop_front().expect("a job for the front");
        let fr = self.front_roms.clone();
        let ctx = self.front_ctx(t);
        ctx.enter(t);
        for (n, i) in fr {
            ctx.set(n, roms[i as usize / 9][i as usize % 9]);
        }
    }

    fn front_done(&mut self, q: usize, t0: u64) -> bool {
        let df = self.df.clone();
        let (ar, f) = (self.arith, self.format);
        let mut ctx = std::mem::replace(self.front_ctx(t0), Ctx::new(0));
        let (done, w) = outputs(&df.front.graph, &ar, f, &mut ctx, &df.front);
        if done {
            let n = self.results.len();
            self.results[q % n] = self.stream.result_of(w);
        } else {
            let g = &df.front.graph;
            let state = df
                .front
                .state
                .iter()
                .map(|&s| ctx.value(g, &ar, f, s))
                .collect();
            self.queue.push_back(state);
        }
        ctx.t0 = None;
        *self.front_ctx(t0) = ctx;
        done
    }

    fn trip_start(&mut self, slot: u32, _q: usize, first: bool, t: u64) {
        let j = slot as usize;
        let state = if first {
            self.queue
                .pop_front()
                .expect("a neighbourhood in the queue")
        } else {
            let df = self.df.clone();
            let trip = df.trip.as_ref().expect("a trip");
            let (ar, f) = (self.arith, self.format);
            let ctx = &mut self.slots[j];
            trip.state
                .iter()
                .map(|&s| ctx.value(&trip.graph, &ar, f, s))
                .collect()
        };
        let ctx = &mut self.slots[j];
        ctx.enter(t);
        for &(n, pos) in &self.trip_ins {
            ctx.set(n, state[pos]);
        }
    }

    fn trip_done(&mut self, slot: u32, q: usize, _t0: u64) -> bool {
        let df = self.df.clone();
        let trip = df.trip.as_ref().expect("a trip");
        let (ar, f) = (self.arith, self.format);
        let (done, w) = outputs(&trip.graph, &ar, f, &mut self.slots[slot as usize], trip);
        if done {
            let n = self.results.len();
            self.results[q % n] = self.stream.result_of(w);
            self.slots[slot as usize].t0 = None;
        }
        done
    }
}

/// The streaming unit, clocked: drive its ports, [`tick`](Self::tick), read any block by
/// name.
///
/// ```
/// use normal_rtl::stream::{Stream, StreamParams, StreamUnit};
/// use normal_rtl::unit::{Config, Hardware};
/// let hw = Hardware::new(&Config::default()).unwrap();
/// let s = Stream::new(&hw, &StreamParams::for_frame(4, 3)).unwrap();
/// let mut u = StreamUnit::new(&s);
/// assert!(u.signal("S_TREADY").unwrap());
/// u.s_tvalid = true;
/// u.s_tdata = [1.0f32, 2.0, 3.0].map(f32::to_bits);
/// u.tick();
/// assert_eq!(u.value("IN_CNT").unwrap(), 1);
/// assert!(u.value("IN_CNNT").unwrap_err().to_string().contains("IN_CNT"));
/// ```
#[derive(Clone, Debug)]
pub struct StreamUnit {
    flow: Flow,
    d: Data,
    core_names: Vec<String>,
    t: u64,
    /// `S_TVALID`: the source offers `s_tdata` on the next edge.
    pub s_tvalid: bool,
    /// `S_TDATA`: x, y, z as binary32 words.
    pub s_tdata: [u32; 3],
    /// `S_TUSER`: the first pixel of a frame (the unit counts the raster itself).
    pub s_tuser: bool,
    /// `S_TLAST`: the last pixel of a line.
    pub s_tlast: bool,
    /// `M_TREADY`: the sink takes the result on the next edge.
    pub m_tready: bool,
    /// What the last edge handed over.
    last_edge: super::flow::Edge,
}

fn region_inputs(r: &Region) -> Vec<(NodeId, u8)> {
    r.graph
        .nodes
        .iter()
        .enumerate()
        .filter_map(|(i, n)| match n {
            Node::Rom(k) => Some((i as NodeId, *k)),
            _ => None,
        })
        .collect()
}

impl StreamUnit {
    /// The unit just after reset, its buffers empty.
    pub fn new(s: &Stream) -> Self {
        let df = s.dataflow.clone();
        let sched = s.schedule.clone();
        let shape = s.shape();
        let arith = *s.hw.arith();
        let ring = sched.front.latency.div_ceil(sched.front.ii) as usize + 2;
        let trip_n = df.trip.as_ref().map_or(0, |t| t.graph.nodes.len());
        let trip_ins = df.trip.as_ref().map_or(Vec::new(), |t| {
            t.graph
                .nodes
                .iter()
                .enumerate()
                .filter_map(|(i, n)| match n {
                    Node::In(slot) => df
                        .live
                        .iter()
                        .position(|l| l == slot)
                        .map(|p| (i as NodeId, p)),
                    _ => None,
                })
                .collect()
        });
        let ii_f = sched.front.ii as usize;
        let mut pipes: Vec<Pipe> = sched
            .cores
            .iter()
            .map(|&k| {
                let latency = sched.latency[crate::ip::kind_index(k)];
                Pipe {
                    core: crate::ip::IpCore::new(k, latency.max(1)),
                    latency: u64::from(latency.max(1)),
                    en: false,
                    table: vec![None; ii_f],
                }
            })
            .collect();
        if let Some(t) = &sched.trip {
            for (i, o) in t.ops.iter().enumerate() {
                for r in ((o.at % t.ii) as usize..ii_f).step_by(t.ii as usize) {
                    pipes[o.core as usize].table[r] = Some((true, i as u32));
                }
            }
        }
        for (i, o) in sched.front.ops.iter().enumerate() {
            pipes[o.core as usize].table[(o.at % sched.front.ii) as usize] =
                Some((false, i as u32));
        }
        let d = Data {
            front_roms: region_inputs(&df.front),
            trip_ins,
            front: vec![Ctx::new(df.front.graph.nodes.len()); ring],
            slots: vec![Ctx::new(trip_n); sched.slots as usize],
            queue: VecDeque::new(),
            jobs: VecDeque::new(),
            line: vec![[0.0; 3]; 2 * s.params.width + 3],
            results: vec![PixelResult::empty(StreamStatus::Border); s.params.rob],
            pipes,
            issued: [0; 8],
            arith,
            format: arith.config().format,
            df,
            sched: sched.clone(),
            stream: s.clone(),
        };
        Self {
            flow: Flow::new(shape),
            d,
            core_names: core_names(&sched.cores),
            t: 0,
            s_tvalid: false,
            s_tdata: [0; 3],
            s_tuser: false,
            s_tlast: false,
            m_tready: true,
            last_edge: Default::default(),
        }
    }

    /// `RESET` (asynchronous): every buffer and pipeline empty, the edge count back to 0.
    pub fn reset(&mut self) {
        let s = self.d.stream.clone();
        let ports = (
            self.s_tvalid,
            self.s_tdata,
            self.s_tuser,
            self.s_tlast,
            self.m_tready,
        );
        *self = StreamUnit::new(&s);
        (
            self.s_tvalid,
            self.s_tdata,
            self.s_tuser,
            self.s_tlast,
            self.m_tready,
        ) = ports;
    }

    /// Rising edges so far.
    pub fn cycle(&self) -> u64 {
        self.t
    }

    /// `S_TREADY` now.
    pub fn s_tready(&self) -> bool {
        self.flow.s_tready()
    }

    /// `M_TVALID` now.
    pub fn m_tvalid(&self) -> bool {
        self.flow.m_tvalid()
    }

    /// The result `M_TDATA` offers now (when `M_TVALID`), with `M_TUSER` and `M_TLAST`.
    pub fn m_result(&self) -> Option<PixelResult> {
        if !self.m_tvalid() {
            return None;
        }
        let q = self.flow.out_cnt;
        let mut r = if self.flow.border(q) {
            PixelResult::empty(StreamStatus::Border)
        } else {
            self.d.results[q % self.d.results.len()]
        };
        (r.user, r.last) = self.d.stream.flags(q);
        Some(r)
    }

    /// Whether every result of the frame has been handed over.
    pub fn finished(&self) -> bool {
        self.flow.finished()
    }

    /// One rising edge: the handshakes of the ports as set, the controller's moves, the
    /// cores' write-backs and issues. Returns the result handed over, if any.
    pub fn tick(&mut self) -> Option<PixelResult> {
        self.t += 1;
        let t = self.t;
        let out = if self.m_tready { self.m_result() } else { None };
        // Write-backs: each core's result port holds the operation issued `latency` edges
        // ago, which the schedule names; written before the controller reads it.
        let ii_f = u64::from(self.d.sched.front.ii);
        let nf = self.d.front.len() as u64;
        let sched = self.d.sched.clone();
        for p in &mut self.d.pipes {
            p.en = false;
            let Some(ti) = t.checked_sub(p.latency) else {
                continue;
            };
            let Some((trip, k)) = p.table[(ti % ii_f) as usize] else {
                continue;
            };
            let (ctx, op) = if trip {
                let rs = sched.trip.as_ref().expect("a trip");
                let op = rs.ops[k as usize];
                let Some(t0) = ti.checked_sub(u64::from(op.at)) else {
                    continue;
                };
                let j = (t0 / u64::from(rs.ii)) % u64::from(sched.slots);
                (&mut self.d.slots[j as usize], (op, t0))
            } else {
                let op = sched.front.ops[k as usize];
                let Some(t0) = ti.checked_sub(u64::from(op.at)) else {
                    continue;
                };
                (&mut self.d.front[((t0 / ii_f) % nf) as usize], (op, t0))
            };
            if ctx.t0 == Some(op.1) {
                ctx.set(op.0.node, p.core.q());
            }
        }
        if self.s_tvalid && self.flow.s_tready() {
            let n = self.d.line.len();
            self.d.line[self.flow.in_cnt % n] = self.s_tdata.map(f32::from_bits);
        }
        self.last_edge = self.flow.tick(t, self.s_tvalid, self.m_tready, &mut self.d);
        self.issue(t);
        out.map(|mut r| {
            r.cycle = t;
            r
        })
    }

    fn issue(&mut self, t: u64) {
        let d = &mut self.d;
        let sched = d.sched.clone();
        let df = d.df.clone();
        let (ar, f) = (d.arith, d.format);
        let go = |rs: &RegionSchedule, g: &Graph, trip: bool, d: &mut Data| {
            let r = (t % u64::from(rs.ii)) as usize;
            for &k in &rs.by_residue[r] {
                let p = rs.ops[k as usize];
                let Some(t0) = t.checked_sub(u64::from(p.at)) else {
                    continue;
                };
                let ctx = if trip {
                    let j = ((t0 / u64::from(rs.ii)) % u64::from(sched.slots)) as u32;
                    &mut d.slots[j as usize]
                } else {
                    let nf = d.front.len() as u64;
                    &mut d.front[((t0 / u64::from(rs.ii)) % nf) as usize]
                };
                if ctx.t0 != Some(t0) {
                    continue;
                }
                let Node::Core(kind, a, b) = g.nodes[p.node as usize] else {
                    unreachable!("only core operations are placed")
                };
                let (va, vb) = (ctx.value(g, &ar, f, a), ctx.value(g, &ar, f, b));
                let pipe = &mut d.pipes[p.core as usize];
                debug_assert!(
                    pipe.core.kind() == kind && !pipe.en,
                    "one operation a core an edge"
                );
                pipe.core.clock_enabled(&ar, va, vb);
                pipe.en = true;
                d.issued[crate::ip::kind_index(kind)] += 1;
            }
        };
        if let (Some(rs), Some(tr)) = (&sched.trip, &df.trip) {
            go(rs, &tr.graph, true, d);
        }
        go(&sched.front, &df.front.graph, false, d);
        // The enable is held high: a core with no operation this edge still advances (its
        // stage carries no result anyone writes back).
        for p in &mut d.pipes {
            if !p.en {
                p.core.push(0);
            }
        }
    }

    /// Every name the unit answers to, with its kind and width.
    pub fn names(&self) -> Vec<Name> {
        let mut v = Vec::new();
        let mut add = |name: &str, kind, width| {
            v.push(Name {
                name: name.to_string(),
                kind,
                width,
            })
        };
        for (n, w) in [
            ("S_TVALID", 1),
            ("S_TREADY", 1),
            ("S_TUSER", 1),
            ("S_TLAST", 1),
            ("S_TDATA", 96),
            ("M_TVALID", 1),
            ("M_TREADY", 1),
            ("M_TUSER", 1),
            ("M_TLAST", 1),
            ("M_TDATA", 128),
        ] {
            add(n, NameKind::Control, w);
        }
        for n in ["IN_CNT", "ALLOC_CNT", "OUT_CNT"] {
            add(n, NameKind::Counter, 32);
        }
        for n in [
            "JOB_LEVEL",
            "QUEUE_LEVEL",
            "FRONT_LEVEL",
            "SLOTS_BUSY",
            "ROB_LEVEL",
        ] {
            add(n, NameKind::Register, 16);
        }
        for (i, c) in self.core_names.iter().enumerate() {
            let k = self.d.sched.cores[i];
            let w = if matches!(k, crate::arith::OpKind::Lt | crate::arith::OpKind::Le) {
                1
            } else {
                32
            };
            add(&format!("EN_{c}"), NameKind::Control, 1);
            add(&format!("{c}_q"), NameKind::Core, w);
        }
        v
    }

    /// A name's value now (up to 128 bits).
    pub fn value(&self, name: &str) -> Result<u128, NameError> {
        let f = &self.flow;
        let b = |x: bool| u128::from(x);
        let cur = self.m_result();
        let v = match name {
            "S_TVALID" => b(self.s_tvalid),
            "S_TREADY" => b(f.s_tready()),
            "S_TUSER" => b(self.s_tuser),
            "S_TLAST" => b(self.s_tlast),
            "S_TDATA" => {
                let [x, y, z] = self.s_tdata.map(u128::from);
                x | y << 32 | z << 64
            }
            "M_TVALID" => b(f.m_tvalid()),
            "M_TREADY" => b(self.m_tready),
            "M_TUSER" => b(cur.is_some_and(|r| r.user)),
            "M_TLAST" => b(cur.is_some_and(|r| r.last)),
            "M_TDATA" => cur.map_or(0, |r| {
                r.tdata()
                    .iter()
                    .enumerate()
                    .map(|(i, &w)| u128::from(w) << (32 * i))
                    .sum()
            }),
            "IN_CNT" => f.in_cnt as u128,
            "ALLOC_CNT" => f.alloc_cnt as u128,
            "OUT_CNT" => f.out_cnt as u128,
            "JOB_LEVEL" => f.jobs.len() as u128,
            "QUEUE_LEVEL" => f.queue.len() as u128,
            "FRONT_LEVEL" => f.front.len() as u128,
            "SLOTS_BUSY" => f.slots.iter().filter(|s| s.is_some()).count() as u128,
            "ROB_LEVEL" => (f.alloc_cnt - f.out_cnt) as u128,
            _ => {
                let core = |n: &str| self.core_names.iter().position(|c| c == n);
                if let Some(i) = name.strip_prefix("EN_").and_then(core) {
                    b(self.d.pipes[i].en)
                } else if let Some(i) = name.strip_suffix("_q").and_then(core) {
                    u128::from(self.d.pipes[i].core.q())
                } else {
                    let names = self.names();
                    return Err(NameError::Unknown {
                        name: name.to_string(),
                        asked: NameKind::Component,
                        nearest: crate::unit::names::nearest_of(
                            names.iter().map(|n| n.name.as_str()),
                            name,
                        ),
                    });
                }
            }
        };
        Ok(v)
    }

    /// A one-bit name's value now.
    pub fn signal(&self, name: &str) -> Result<bool, NameError> {
        self.value(name).map(|v| v & 1 == 1)
    }

    /// Runs a whole frame, driven by `drive`: the results and the report.
    pub fn run_frame(s: &Stream, frame: &super::Frame, drive: &mut Drive) -> StreamRun {
        Self::run_traced(s, frame, drive, &mut |_| Ok(()))
            .expect("an untraced run cannot fail to write")
    }

    /// [`Self::run_frame`], calling `sample` after every edge (a [`Tracer`]).
    pub fn run_traced(
        s: &Stream,
        frame: &super::Frame,
        drive: &mut Drive,
        sample: &mut dyn FnMut(&StreamUnit) -> std::io::Result<()>,
    ) -> std::io::Result<StreamRun> {
        let mut u = StreamUnit::new(s);
        let n = frame.points.len();
        let mut results = vec![PixelResult::empty(StreamStatus::Border); n];
        let mut accepted = vec![0u64; n];
        while !u.finished() {
            let (valid, ready) = drive.edge(u.t + 1);
            let p = u.flow.in_cnt;
            u.s_tvalid = valid && p < n;
            if p < n {
                u.s_tdata = frame.points[p].map(f32::to_bits);
                u.s_tuser = p == 0;
                u.s_tlast = p % frame.width == frame.width - 1;
            }
            u.m_tready = ready;
            let q = u.flow.out_cnt;
            if let Some(r) = u.tick() {
                results[q] = r;
            }
            if let Some(i) = u.last_edge.input {
                accepted[i] = u.t;
            }
            sample(&u)?;
        }
        let report = s.report(&u.flow.stats, u.d.issued);
        Ok(StreamRun {
            results,
            accepted,
            report,
        })
    }

    /// The report so far.
    pub fn report(&self) -> Report {
        self.d.stream.report(&self.flow.stats, self.d.issued)
    }
}

/// A VCD waveform of a [`StreamUnit`]: every name of [`StreamUnit::names`] in scope
/// `STREAM`, on the thesis unit's clock convention (`crate::trace`: a 5 ns clock on a
/// 100 ps timescale, the values at `5 * c` ns the state after `c` edges), for at most
/// `limit` edges.
pub struct Tracer<W: std::io::Write> {
    w: vcd::Writer<W>,
    clock: vcd::IdCode,
    vars: Vec<(vcd::IdCode, String, u32, u128)>,
    cycle: u64,
    limit: u64,
}

impl<W: std::io::Write> Tracer<W> {
    /// Declares the unit's names and writes the state after reset.
    pub fn new(out: W, unit: &StreamUnit, limit: u64) -> std::io::Result<Self> {
        let mut w = vcd::Writer::new(out);
        w.timescale(100, vcd::TimescaleUnit::PS)?;
        w.add_module("STREAM")?;
        let clock = w.add_wire(1, "CLOCK")?;
        let mut vars = Vec::new();
        for n in unit.names() {
            let ty = if n.kind == NameKind::Control {
                vcd::VarType::Wire
            } else {
                vcd::VarType::Reg
            };
            let id = w.add_var(ty, n.width, &n.name, None)?;
            vars.push((id, n.name, n.width, u128::MAX));
        }
        w.upscope()?;
        w.enddefinitions()?;
        w.timestamp(0)?;
        w.change_scalar(clock, vcd::Value::V0)?;
        let mut t = Self {
            w,
            clock,
            vars,
            cycle: 0,
            limit,
        };
        t.values(unit)?;
        Ok(t)
    }

    fn values(&mut self, unit: &StreamUnit) -> std::io::Result<()> {
        for (id, name, width, last) in &mut self.vars {
            let v = unit.value(name).unwrap_or(0);
            if v == *last {
                continue;
            }
            *last = v;
            if *width == 1 {
                let b = if v & 1 == 1 {
                    vcd::Value::V1
                } else {
                    vcd::Value::V0
                };
                self.w.change_scalar(*id, b)?;
            } else {
                let bits: Vec<vcd::Value> = (0..*width)
                    .rev()
                    .map(|i| {
                        if v >> i & 1 == 1 {
                            vcd::Value::V1
                        } else {
                            vcd::Value::V0
                        }
                    })
                    .collect();
                self.w.change_vector(*id, bits)?;
            }
        }
        Ok(())
    }

    /// Records the state after the edge just ticked (nothing past the limit).
    pub fn sample(&mut self, unit: &StreamUnit) -> std::io::Result<()> {
        if self.cycle >= self.limit {
            return Ok(());
        }
        let steps = crate::trace::CLOCK_PERIOD_STEPS;
        self.w.timestamp(self.cycle * steps + steps / 2)?;
        self.w.change_scalar(self.clock, vcd::Value::V0)?;
        self.cycle += 1;
        self.w.timestamp(self.cycle * steps)?;
        self.w.change_scalar(self.clock, vcd::Value::V1)?;
        self.values(unit)
    }

    /// Flushes the dump and returns the writer.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.w.flush()
    }
}
