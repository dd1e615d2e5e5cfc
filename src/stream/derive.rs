//! The streaming unit's dataflow, derived from the thesis unit's compiled untimed program
//! (`src/unit/engine/program.rs`): every IP operation a neighbourhood needs, with its
//! operands, as a graph, and the control decisions of the state table as select and
//! predicate logic.
//!
//! The compiled program is a graph of blocks of slot operations; a block ends in a test
//! on a counter (decided when the counter is known) or on data (a comparator, K_CNT). The
//! derivation runs the program symbolically: each slot holds a node of the graph instead
//! of a word. A test on a known counter is decided, so the point loop unrolls; a test on
//! data forks the run into two paths, each under its predicate, and paths that reach the
//! same block in the same step are merged again with a select per slot that differs
//! (if-conversion: the distance test of a point becomes the load enable of its sums). The
//! one data-dependent loop, the inverse power iteration (the block that may follow
//! itself), is cut: the front region runs from S0 to its first entry, the trip region is
//! one pass of it. What a run leaves in the readout slots (K_CNT, N_CNT, the determinant,
//! NX..NZ, the last stop decision) is what the status and the output are read from.
//!
//! The operations are those the program performs, on the same operands, so evaluating the
//! graph gives the program's words bit for bit (the tests check it on thousands of
//! neighbourhoods). Operations the configuration fixes are folded, and the same operation
//! on the same operands is one node (the program's stop test and its probe are one LE).

use std::collections::{BTreeMap, HashMap};

use crate::arith::{Arith, Format, OpKind};
use crate::blocks::{CHANGE_K, CMP_EQ, CMP_GT_6, CounterN, Rom9};
use crate::unit::engine::{BlockExit, Op, Program, SLOTS, Slot, SlotTest};

/// A node of a region's graph.
pub type NodeId = u32;

/// What a node computes. Boolean nodes hold 0 or 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A word the configuration fixes.
    Const(u32),
    /// A ROM word: ROMx 0..9, ROMy 9..18, ROMz 18..27.
    Rom(u8),
    /// A trip's input: the word of the slot at the trip's start.
    In(Slot),
    /// An IP core's operation (the one-operand kinds carry their operand twice).
    Core(OpKind, NodeId, NodeId),
    /// A counter's increment under its width's mask ([`CounterN::next`]).
    Inc(NodeId, u32),
    /// A register's width.
    Mask(NodeId, u32),
    /// CHANGE_K of a counter.
    ChangeK(NodeId),
    /// `CMP_EQ` of a word and a constant.
    Eq(NodeId, u32),
    /// `CMP_GT_6`.
    Gt6(NodeId),
    /// Bit 0 (a comparator core's result, a register bit).
    Bit0(NodeId),
    /// Logical not.
    Not(NodeId),
    /// Logical and.
    And(NodeId, NodeId),
    /// Logical or.
    Or(NodeId, NodeId),
    /// `p ? a : b`: a multiplexer, or a register's load enable.
    Select(NodeId, NodeId, NodeId),
}

impl Node {
    /// The nodes it reads.
    pub fn inputs(self) -> impl Iterator<Item = NodeId> {
        let (n, a, b, c) = match self {
            Node::Const(_) | Node::Rom(_) | Node::In(_) => (0, 0, 0, 0),
            Node::Core(k, a, b) => {
                if crate::ip::operands(k) == 1 {
                    (1, a, 0, 0)
                } else {
                    (2, a, b, 0)
                }
            }
            Node::Inc(a, _)
            | Node::Mask(a, _)
            | Node::ChangeK(a)
            | Node::Eq(a, _)
            | Node::Gt6(a)
            | Node::Bit0(a)
            | Node::Not(a) => (1, a, 0, 0),
            Node::And(a, b) | Node::Or(a, b) => (2, a, b, 0),
            Node::Select(p, a, b) => (3, p, a, b),
        };
        [a, b, c].into_iter().take(n)
    }

    /// Whether the node holds a single bit.
    pub fn is_bool(self) -> bool {
        matches!(
            self,
            Node::Eq(..)
                | Node::Gt6(_)
                | Node::Bit0(_)
                | Node::Not(_)
                | Node::And(..)
                | Node::Or(..)
        )
    }

    /// Its word from its inputs' words (`at` reads an input's word), on `arith` for
    /// the cores: the one definition the derivation folds with and both streaming models
    /// evaluate with.
    #[inline]
    pub fn eval(self, arith: &Arith, format: Format, at: impl Fn(NodeId) -> u32) -> u32 {
        match self {
            Node::Const(k) => k,
            Node::Rom(_) | Node::In(_) => unreachable!("an input has no inputs to compute from"),
            Node::Core(k, a, b) => arith.op(k, at(a), at(b)),
            Node::Inc(a, m) => CounterN::next(at(a), m),
            Node::Mask(a, m) => at(a) & m,
            Node::ChangeK(a) => CHANGE_K::q(format, at(a)),
            Node::Eq(a, k) => CMP_EQ::eqs(at(a), k) as u32,
            Node::Gt6(a) => CMP_GT_6::gt(at(a)) as u32,
            Node::Bit0(a) => at(a) & 1,
            Node::Not(a) => (at(a) & 1) ^ 1,
            Node::And(a, b) => at(a) & at(b) & 1,
            Node::Or(a, b) => (at(a) | at(b)) & 1,
            Node::Select(p, a, b) => {
                if at(p) & 1 == 1 {
                    at(a)
                } else {
                    at(b)
                }
            }
        }
    }
}

/// A region's nodes, in an order where every node follows its inputs.
#[derive(Clone, Debug)]
pub struct Graph {
    /// The nodes; a node's id is its index.
    pub nodes: Vec<Node>,
    memo: HashMap<Node, NodeId>,
    arith: Arith,
    format: Format,
}

const FALSE: NodeId = 0;
const TRUE: NodeId = 1;

impl Graph {
    fn new(arith: Arith) -> Self {
        let mut g = Self {
            nodes: Vec::new(),
            memo: HashMap::new(),
            format: arith.config().format,
            arith,
        };
        g.intern(Node::Const(0));
        g.intern(Node::Const(1));
        g
    }

    fn intern(&mut self, n: Node) -> NodeId {
        if let Some(&i) = self.memo.get(&n) {
            return i;
        }
        let i = self.nodes.len() as NodeId;
        self.nodes.push(n);
        self.memo.insert(n, i);
        i
    }

    fn konst(&self, i: NodeId) -> Option<u32> {
        match self.nodes[i as usize] {
            Node::Const(k) => Some(k),
            _ => None,
        }
    }

    /// Adds a node, folding it when its inputs are known and simplifying the logic.
    fn add(&mut self, n: Node) -> NodeId {
        if !matches!(n, Node::Const(_) | Node::Rom(_) | Node::In(_))
            && n.inputs().all(|i| self.konst(i).is_some())
        {
            let v = n.eval(&self.arith, self.format, |i| self.konst(i).unwrap_or(0));
            return self.intern(Node::Const(v));
        }
        let k = |g: &Self, i| g.konst(i).map(|v| v & 1);
        match n {
            Node::Select(_, a, b) if a == b => a,
            Node::Select(p, a, b) => match k(self, p) {
                Some(1) => a,
                Some(_) => b,
                None => self.intern(Node::Select(p, a, b)),
            },
            Node::And(a, b) => match (k(self, a), k(self, b)) {
                (Some(0), _) | (_, Some(0)) => FALSE,
                (Some(_), _) => b,
                (_, Some(_)) => a,
                _ => self.intern(n),
            },
            Node::Or(a, b) => match (k(self, a), k(self, b)) {
                (Some(1), _) | (_, Some(1)) => TRUE,
                (Some(_), _) => b,
                (_, Some(_)) => a,
                _ => self.intern(n),
            },
            Node::Not(a) => match self.nodes[a as usize] {
                Node::Not(x) => x,
                _ => self.intern(n),
            },
            _ => self.intern(n),
        }
    }

    /// The words of every node for one run: `inputs` gives ROM and trip inputs.
    pub fn eval_all(&self, inputs: impl Fn(Node) -> u32) -> Vec<u32> {
        let mut v = vec![0u32; self.nodes.len()];
        for (i, &n) in self.nodes.iter().enumerate() {
            v[i] = match n {
                Node::Rom(_) | Node::In(_) => inputs(n),
                _ => n.eval(&self.arith, self.format, |j| v[j as usize]),
            };
        }
        v
    }
}

/// What a region leaves when a neighbourhood passes through it.
#[derive(Clone, Debug)]
pub struct Region {
    /// The region's nodes.
    pub graph: Graph,
    /// True when the run reached DONE in this region (false: it goes on to a trip).
    pub done: NodeId,
    /// The readout slots' words when done (K_CNT, N_CNT, the determinant, NX, NY, NZ,
    /// the last stop decision).
    pub readout: [NodeId; READOUT],
    /// The words of the trip's live inputs (`Dataflow::live`) when not done.
    pub state: Vec<NodeId>,
}

/// The readout words a status is decided on.
pub const READOUT: usize = 7;

/// The derived dataflow of one configuration.
#[derive(Clone, Debug)]
pub struct Dataflow {
    /// From the ROM words to DONE or to the first trip of the iteration.
    pub front: Region,
    /// One pass of the inverse power iteration (none when the front always ends, as
    /// with N_MAX = 1).
    pub trip: Option<Region>,
    /// The slots a trip reads, in order: what a neighbourhood carries from trip to trip.
    pub live: Vec<Slot>,
    /// The words N_CNT holds when a run leaves the front for its first trip; every trip
    /// adds one (checked), so a run's trips are its N_CNT minus this.
    pub n_at_first_trip: u32,
}

/// Why a configuration's program could not be turned into a streaming dataflow.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DeriveError(pub String);

impl std::fmt::Display for DeriveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the streaming unit cannot be derived: {}", self.0)
    }
}
impl std::error::Error for DeriveError {}

fn err<T>(s: impl Into<String>) -> Result<T, DeriveError> {
    Err(DeriveError(s.into()))
}

#[derive(Clone)]
struct Path {
    block: u32,
    pred: NodeId,
    slots: Vec<NodeId>,
}

struct Terminal {
    done: bool,
    pred: NodeId,
    slots: Vec<NodeId>,
}

/// Most block steps of a region, and most paths in flight at once.
const MAX_STEPS: usize = 100_000;
const MAX_PATHS: usize = 64;

fn test_node(g: &mut Graph, s: &[NodeId], t: SlotTest) -> NodeId {
    let at = |x: Slot| s[x as usize & (SLOTS - 1)];
    match t {
        SlotTest::Eq(x, k, _) => g.add(Node::Eq(at(x), k)),
        SlotTest::Gt6(x) => g.add(Node::Gt6(at(x))),
        SlotTest::Bit0(x) => g.add(Node::Bit0(at(x))),
        SlotTest::Core(kind, a, b) => {
            let c = g.add(Node::Core(kind, at(a), at(b)));
            g.add(Node::Bit0(c))
        }
    }
}

/// Runs operations on a path's slots (a child run inlined).
fn exec(
    prog: &Program,
    g: &mut Graph,
    s: &mut [NodeId],
    ops: &[Op],
    depth: usize,
) -> Result<(), DeriveError> {
    let ix = |x: Slot| x as usize & (SLOTS - 1);
    for &op in ops {
        match op {
            Op::Arith(kind, d, a, b) => s[ix(d)] = g.add(Node::Core(kind, s[ix(a)], s[ix(b)])),
            Op::Copy(d, a) => s[ix(d)] = s[ix(a)],
            Op::Set(d, k, _) => s[ix(d)] = g.add(Node::Const(k)),
            Op::Mask(d, m) => s[ix(d)] = g.add(Node::Mask(s[ix(d)], m)),
            Op::Inc(d, m, _) => s[ix(d)] = g.add(Node::Inc(s[ix(d)], m)),
            Op::Rom(d, base, c) => {
                let Some(a) = g.konst(s[ix(c)]) else {
                    return err("a ROM is read at an address that depends on the data");
                };
                s[ix(d)] = match Rom9::index(a) {
                    Some(i) => s[ix(base + i as Slot)],
                    None => g.add(Node::Const(0)),
                };
            }
            Op::ChangeK(d, c) => s[ix(d)] = g.add(Node::ChangeK(s[ix(c)])),
            // The thesis unit's waits and cycle counts have no meaning in the stream; a
            // wait leaves its counter at a known word.
            Op::Wait(counter, _, forced, _, _) => s[ix(counter)] = g.add(Node::Const(forced)),
            Op::Cycles(..) => {}
            Op::RunChild(ch, _) => {
                let child = &prog.children[ch as usize];
                let Some(at) = g.konst(s[ix(child.layout.state)]) else {
                    return err("a NORM_COMPUTATION starts in a state that depends on the data");
                };
                if depth > 4 {
                    return err("children nested too deep");
                }
                let mut b = child.state_block[at as usize];
                for _ in 0..MAX_STEPS {
                    let blk = &child.blocks[b as usize];
                    exec(child, g, s, &blk.ops[..blk.split], depth + 1)?;
                    let next = match &blk.exit {
                        BlockExit::Goto(n) => Some(*n),
                        BlockExit::Done => None,
                        BlockExit::Cond(tests, d) => {
                            let mut next = *d;
                            for &(t, n) in tests {
                                let tn = test_node(g, s, t);
                                match g.konst(tn) {
                                    Some(1) => {
                                        next = n;
                                        break;
                                    }
                                    Some(_) => {}
                                    None => {
                                        return err(
                                            "a NORM_COMPUTATION decides on data; only NE1 may",
                                        );
                                    }
                                }
                            }
                            Some(next)
                        }
                    };
                    exec(child, g, s, &blk.ops[blk.split..], depth + 1)?;
                    match next {
                        Some(n) => b = n,
                        None => break,
                    }
                }
            }
            Op::Probe(d, t) => s[ix(d)] = test_node(g, s, t),
        }
    }
    Ok(())
}

fn merge(g: &mut Graph, a: Path, b: &Path) -> Path {
    let slots = a
        .slots
        .iter()
        .zip(&b.slots)
        .map(|(&x, &y)| g.add(Node::Select(a.pred, x, y)))
        .collect();
    let pred = g.add(Node::Or(a.pred, b.pred));
    Path {
        block: a.block,
        pred,
        slots,
    }
}

/// Runs from `start` until every path has reached DONE or the entry of `loop_block`
/// (after at least one block).
fn walk(
    prog: &Program,
    g: &mut Graph,
    start: u32,
    init: Vec<NodeId>,
    loop_block: Option<u32>,
) -> Result<Vec<Terminal>, DeriveError> {
    let mut active = vec![Path {
        block: start,
        pred: TRUE,
        slots: init,
    }];
    let mut out = Vec::new();
    for _ in 0..MAX_STEPS {
        if active.is_empty() {
            return Ok(out);
        }
        let mut next: BTreeMap<u32, Path> = BTreeMap::new();
        for mut p in active {
            let blk = &prog.blocks[p.block as usize];
            exec(prog, g, &mut p.slots, &blk.ops[..blk.split], 0)?;
            let mut succ: Vec<(NodeId, Option<u32>)> = Vec::new();
            match &blk.exit {
                BlockExit::Goto(n) => succ.push((p.pred, Some(*n))),
                BlockExit::Done => succ.push((p.pred, None)),
                BlockExit::Cond(tests, d) => {
                    let mut rest = p.pred;
                    for &(t, n) in tests {
                        let tn = test_node(g, &p.slots, t);
                        let taken = g.add(Node::And(rest, tn));
                        if taken != FALSE {
                            succ.push((taken, Some(n)));
                        }
                        let not = g.add(Node::Not(tn));
                        rest = g.add(Node::And(rest, not));
                        if rest == FALSE {
                            break;
                        }
                    }
                    if rest != FALSE {
                        succ.push((rest, Some(*d)));
                    }
                }
            }
            exec(prog, g, &mut p.slots, &blk.ops[blk.split..], 0)?;
            for (pred, s) in succ {
                match s {
                    None => out.push(Terminal {
                        done: true,
                        pred,
                        slots: p.slots.clone(),
                    }),
                    Some(n) if Some(n) == loop_block => out.push(Terminal {
                        done: false,
                        pred,
                        slots: p.slots.clone(),
                    }),
                    Some(n) => {
                        let q = Path {
                            block: n,
                            pred,
                            slots: p.slots.clone(),
                        };
                        let merged = match next.remove(&n) {
                            Some(o) => merge(g, q, &o),
                            None => q,
                        };
                        next.insert(n, merged);
                    }
                }
            }
        }
        if next.len() > MAX_PATHS {
            return err(format!("more than {MAX_PATHS} control paths at once"));
        }
        active = next.into_values().collect();
    }
    err("the program does not reach DONE within the step bound")
}

/// The terminals of one kind merged into one: the slots of whichever is taken.
fn join(g: &mut Graph, ts: &[&Terminal]) -> Option<(NodeId, Vec<NodeId>)> {
    let (last, rest) = ts.split_last()?;
    let mut slots = last.slots.clone();
    let mut pred = last.pred;
    for t in rest.iter().rev() {
        for (s, &x) in slots.iter_mut().zip(&t.slots) {
            *s = g.add(Node::Select(t.pred, x, *s));
        }
        pred = g.add(Node::Or(t.pred, pred));
    }
    Some((pred, slots))
}

/// The block the iteration returns to: the one block whose exit may lead to itself.
fn loop_block(prog: &Program) -> Result<Option<u32>, DeriveError> {
    let selfs: Vec<u32> = (0..prog.blocks.len() as u32)
        .filter(|&b| match &prog.blocks[b as usize].exit {
            BlockExit::Cond(tests, d) => *d == b || tests.iter().any(|&(_, n)| n == b),
            BlockExit::Goto(n) => *n == b,
            BlockExit::Done => false,
        })
        .collect();
    match selfs[..] {
        [] => Ok(None),
        [b] => Ok(Some(b)),
        _ => err("the program has more than one loop on data"),
    }
}

struct Outcome {
    done: NodeId,
    readout_done: Vec<NodeId>,
    next: Option<Vec<NodeId>>,
}

fn outcome(g: &mut Graph, terms: &[Terminal]) -> Result<Outcome, DeriveError> {
    let done: Vec<&Terminal> = terms.iter().filter(|t| t.done).collect();
    let looping: Vec<&Terminal> = terms.iter().filter(|t| !t.done).collect();
    let Some((dp, ds)) = join(g, &done) else {
        return err("no path reaches DONE");
    };
    let next = join(g, &looping).map(|(_, s)| s);
    let done_pred = if next.is_some() { dp } else { TRUE };
    Ok(Outcome {
        done: done_pred,
        readout_done: ds,
        next,
    })
}

/// Derives the streaming dataflow of a compiled program whose status is read from
/// `readout_slots`.
pub(crate) fn derive(
    prog: &Program,
    arith: Arith,
    readout_slots: [Slot; READOUT],
) -> Result<Dataflow, DeriveError> {
    let lb = loop_block(prog)?;
    let ix = |x: Slot| x as usize & (SLOTS - 1);
    // The front: a fresh machine, its ROMs the inputs.
    let mut fg = Graph::new(arith);
    let mut init = vec![FALSE; SLOTS];
    for &(s, k) in prog.init_words() {
        init[ix(s)] = fg.add(Node::Const(k));
    }
    for i in 0..27u8 {
        init[ix(prog.layout.roms + i as Slot)] = fg.intern(Node::Rom(i));
    }
    let front_terms = walk(prog, &mut fg, prog.state_block[0], init, lb)?;
    let front = outcome(&mut fg, &front_terms)?;
    let readout = |o: &Outcome| readout_slots.map(|s| o.readout_done[ix(s)]);
    let n_slot = readout_slots[1];
    let Some(entry) = front.next.clone() else {
        return Ok(Dataflow {
            front: Region {
                done: front.done,
                readout: readout(&front),
                state: Vec::new(),
                graph: fg,
            },
            trip: None,
            live: Vec::new(),
            n_at_first_trip: 0,
        });
    };
    let lb = lb.expect("a run that loops has a loop block");
    // A trip: the slots the front leaves at a known word stay known, provided every trip
    // leaves them at the same word; the others are the trip's inputs.
    let mut known: Vec<Option<u32>> = entry.iter().map(|&n| fg.konst(n)).collect();
    for _ in 0..16 {
        let mut tg = Graph::new(arith);
        let init: Vec<NodeId> = (0..SLOTS)
            .map(|s| match known[s] {
                Some(k) => tg.add(Node::Const(k)),
                None => tg.intern(Node::In(s as Slot)),
            })
            .collect();
        let terms = walk(prog, &mut tg, lb, init, Some(lb))?;
        let trip = outcome(&mut tg, &terms)?;
        let Some(again) = trip.next.clone() else {
            return err("a pass of the iteration never leads to the next");
        };
        let mut changed = false;
        for s in 0..SLOTS {
            if known[s].is_some() && tg.konst(again[s]) != known[s] {
                known[s] = None;
                changed = true;
            }
        }
        if changed {
            continue;
        }
        // The live inputs: those the trip's results depend on, through as many trips as
        // it takes to close the set.
        let mut live = vec![false; SLOTS];
        let mut roots: Vec<NodeId> = readout_slots
            .iter()
            .map(|&s| trip.readout_done[ix(s)])
            .chain([trip.done])
            .collect();
        loop {
            let reach = reachable(&tg, &roots);
            let mut grew = false;
            for (i, n) in tg.nodes.iter().enumerate() {
                if let (true, Node::In(s)) = (reach[i], *n)
                    && !live[ix(s)]
                {
                    live[ix(s)] = true;
                    roots.push(again[ix(s)]);
                    grew = true;
                }
            }
            if !grew {
                break;
            }
        }
        let live: Vec<Slot> = (0..SLOTS as Slot).filter(|&s| live[ix(s)]).collect();
        // N_CNT: known on entry, one more each trip.
        let n0 = fg.konst(entry[ix(n_slot)]);
        let n_in = tg.memo.get(&Node::In(n_slot)).copied();
        let steps = n_in.is_some_and(
            |i| matches!(tg.nodes[again[ix(n_slot)] as usize], Node::Inc(x, _) if x == i),
        ) && trip.readout_done[ix(n_slot)] == again[ix(n_slot)];
        let (Some(n0), true) = (n0, steps) else {
            return err("N_CNT does not count the trips of the iteration");
        };
        let front_region = Region {
            done: front.done,
            readout: readout(&front),
            state: live.iter().map(|&s| entry[ix(s)]).collect(),
            graph: fg,
        };
        let trip_region = Region {
            done: trip.done,
            readout: readout(&trip),
            state: live.iter().map(|&s| again[ix(s)]).collect(),
            graph: tg,
        };
        return Ok(Dataflow {
            front: front_region,
            trip: Some(trip_region),
            live,
            n_at_first_trip: n0,
        });
    }
    err("the iteration's known words do not settle")
}

/// Which nodes `roots` depend on.
pub fn reachable(g: &Graph, roots: &[NodeId]) -> Vec<bool> {
    let mut r = vec![false; g.nodes.len()];
    for &x in roots {
        r[x as usize] = true;
    }
    for i in (0..g.nodes.len()).rev() {
        if r[i] {
            for j in g.nodes[i].inputs() {
                r[j as usize] = true;
            }
        }
    }
    r
}

impl Region {
    /// Every node a result of the region depends on.
    pub fn needed(&self) -> Vec<bool> {
        let roots: Vec<NodeId> = self
            .readout
            .iter()
            .chain(&self.state)
            .copied()
            .chain([self.done])
            .collect();
        reachable(&self.graph, &roots)
    }

    /// IP operations per kind (indexed like `OpKind::ALL`) among the needed nodes.
    pub fn ops(&self) -> [u32; 8] {
        let need = self.needed();
        let mut n = [0; 8];
        for (i, node) in self.graph.nodes.iter().enumerate() {
            if let (true, Node::Core(k, ..)) = (need[i], node) {
                n[crate::ip::kind_index(*k)] += 1;
            }
        }
        n
    }
}

impl Dataflow {
    /// Evaluates one neighbourhood (ROM words) through the front and as many trips as it
    /// takes: the readout words and the trips. The reference the streaming models are
    /// checked against, and the check of the derivation against the program.
    pub fn run(&self, roms: &[[u32; 9]; 3], max_trips: u32) -> ([u32; READOUT], u32) {
        let fv = self.front.graph.eval_all(|n| match n {
            Node::Rom(i) => roms[i as usize / 9][i as usize % 9],
            _ => 0,
        });
        if fv[self.front.done as usize] & 1 == 1 {
            return (self.front.readout.map(|n| fv[n as usize]), 0);
        }
        let trip = self.trip.as_ref().expect("a run that goes on has a trip");
        let mut state: Vec<u32> = self.front.state.iter().map(|&n| fv[n as usize]).collect();
        let pos: HashMap<Slot, usize> =
            self.live.iter().enumerate().map(|(i, &s)| (s, i)).collect();
        for trips in 1..=max_trips {
            let tv = trip.graph.eval_all(|n| match n {
                Node::In(s) => pos.get(&s).map_or(0, |&p| state[p]),
                _ => 0,
            });
            if tv[trip.done as usize] & 1 == 1 {
                return (trip.readout.map(|n| tv[n as usize]), trips);
            }
            state = trip.state.iter().map(|&n| tv[n as usize]).collect();
        }
        panic!("no DONE within {max_trips} trips")
    }
}
