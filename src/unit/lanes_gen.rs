//! Lane kernels derived from a compiled untimed [`Program`] (see `lanes.rs`).
//!
//! The emitter runs the program symbolically, once, at generation time: every slot holds
//! either a word the program fixes (a constant, a counter's value, a state slot) or a
//! lane variable of the emitted code. Operations on lane variables become lane
//! operations; control the program decides on fixed words (the counters of the point
//! loop, the states of NORM_COMPUTATION) is decided while emitting, so counter-driven
//! loops stay unrolled as the program has them; a branch on lane data (the distance test,
//! too few points, the start vector's choice) becomes a lane mask: both ways run on every
//! lane, and where the two ways reach the same block their words are merged by selects.
//!
//! The program is split at the iteration loop's head: the block that repeats itself
//! (`P ++ I`, the next estimate and then one iteration) and the blocks that enter it
//! (`S ++ I`, the setup ending in the first iteration) share their tail `I`. The setup
//! region runs from S0 to the start of `I` (or to DONE) four lanes at a time and leaves a
//! [`Records`](super::lanes::Records) per four neighbourhoods; the iteration region is `I`, the
//! stop test, and `P`, sixteen lanes at a time, emitted twice (plain IEEE arithmetic with
//! its guard, and with the cores' flush); the exit block that writes the normal is a
//! function of its own, run when a lane stops.
//!
//! Cycles come from the program's own accounting: each block's counted cycles and the
//! waits it does at run time. In the setup they are lane values (a branch's ways cost
//! differently); in the iteration every trip costs the same (the emitter checks that the
//! fixed words at the head are the same on every trip), so a lane's cycles are its
//! setup's, the first trip's, the later trips' and the exit's.
//!
//! As with `generated.rs`, only the structure is fixed in the emitted text, and a kernel
//! is chosen as the straight-line kernel is: by the key of the program's structure
//! (`kernel_gen::shape`), which hashes the compiler's annotations of its numbers (see
//! [`Num`]) and the values of the numbers the design fixes. The emitter decides only on
//! what that key holds: on a design number's value, on a configured word's class (not
//! subnormal), and on two configured numbers being one (copies of one constant, the counts
//! of one wait state); a test of a fixed word against a configured constant becomes a
//! mask. Every number the configuration chooses (stored words, counter masks, wait
//! targets, cycles) is read from a parameter table, which each kernel's `lift` function
//! computes at run time from the program's lifted numbers (`Program::lifted`), with its
//! iteration's cycles. The emitter runs only under the `regen` feature and in the tests.
//! Regenerate after changing the design tables, the compiler or this emitter:
//! `cargo xtask regen`.

use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt::Write;

use super::engine::{Block, BlockExit, Num, Op, Origin, Program, SLOTS, Slot, SlotTest, subnormal};
use super::kernel_gen::{PHASE_FIELD, Places};
use super::lanes::{MAX_CARRIED, READOUT, method};
use crate::arith::{Format, OpKind};

type R<T> = Result<T, String>;

/// One number the emitter computes from the program's lifted numbers (`Program::lifted`)
/// or from earlier terms (by their index): what the kernel's `lift` function computes at
/// run time. Words are 32 bits, cycles 64.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Term {
    /// The lifted number `i`.
    Leaf(u32),
    /// A number the emitter fixes.
    Const(u64),
    /// `a & b` (words).
    And(u32, u32),
    /// A counter's increment ([`CounterN::next`](crate::blocks::CounterN::next)) of `a`
    /// under the mask `m`.
    Inc(u32, u32),
    /// CHANGE_K's binary32 word of the count `a`.
    ChangeK(u32),
    /// `a + b` (cycles).
    Add(u32, u32),
    /// The cycles of a wait for target `t` from the counter word `v`: `(t - v) mod 2^32 + 1`.
    Wait(u32, u32),
    /// `(a + 1) mod 2^32`.
    Succ(u32),
}

impl Term {
    /// The same term reading `f(i)` for each earlier term `i` it reads.
    fn map(self, mut f: impl FnMut(u32) -> u32) -> Term {
        match self {
            t @ (Term::Leaf(_) | Term::Const(_)) => t,
            Term::ChangeK(a) => Term::ChangeK(f(a)),
            Term::Succ(a) => Term::Succ(f(a)),
            Term::And(a, b) => Term::And(f(a), f(b)),
            Term::Inc(a, b) => Term::Inc(f(a), f(b)),
            Term::Add(a, b) => Term::Add(f(a), f(b)),
            Term::Wait(a, b) => Term::Wait(f(a), f(b)),
        }
    }

    /// The earlier terms this one reads.
    fn operands(self) -> Vec<u32> {
        let mut v = Vec::new();
        self.map(|i| {
            v.push(i);
            i
        });
        v
    }

    /// The value, with the earlier terms' `vals` and the lifted numbers `leaves`.
    fn value(self, vals: &[u64], leaves: &[u64]) -> u64 {
        let v = |i: u32| vals[i as usize];
        let w = |i: u32| vals[i as usize] as u32;
        match self {
            Term::Leaf(i) => leaves[i as usize],
            Term::Const(k) => k,
            Term::And(a, b) => u64::from(w(a) & w(b)),
            Term::Inc(a, m) => u64::from(crate::blocks::CounterN::next(w(a), w(m))),
            Term::ChangeK(a) => u64::from(crate::blocks::CHANGE_K::q(Format::Binary32, w(a))),
            Term::Add(a, b) => v(a).wrapping_add(v(b)),
            Term::Wait(t, c) => u64::from(w(t).wrapping_sub(w(c))) + 1,
            Term::Succ(a) => u64::from(w(a).wrapping_add(1)),
        }
    }

    /// The value as Rust reading the lifted numbers `l` and the earlier terms `t{i}` (all
    /// `u64`): the text of the kernel's `lift`.
    fn text(self) -> String {
        let w = |i: u32| format!("t{i} as u32");
        match self {
            Term::Leaf(i) => format!("u64::from(l[{i}])"),
            Term::Const(k) => format!("{k}"),
            Term::And(a, b) => format!("t{a} & t{b}"),
            Term::Inc(a, m) => format!(
                "u64::from(crate::blocks::CounterN::next({}, {}))",
                w(a),
                w(m)
            ),
            Term::ChangeK(a) => format!(
                "u64::from(crate::blocks::CHANGE_K::q(crate::arith::Format::Binary32, {}))",
                w(a)
            ),
            Term::Add(a, b) => format!("t{a} + t{b}"),
            Term::Wait(t, c) => format!("u64::from(({}).wrapping_sub({})) + 1", w(t), w(c)),
            Term::Succ(a) => format!("u64::from(({}).wrapping_add(1))", w(a)),
        }
    }
}

/// A number fixed while emitting, and its term.
#[derive(Clone, Copy, Debug)]
struct Fx {
    v: u64,
    t: u32,
}

impl Fx {
    fn w(self) -> u32 {
        self.v as u32
    }
}

/// What a slot holds while emitting.
#[derive(Clone, Copy, Debug)]
enum Val {
    /// A word fixed by the program, and where it came from (so that one constant read
    /// twice is emitted once, whatever its value).
    Word(Fx, u32),
    /// A lane variable `v{n}`.
    Var(u32),
}

/// Configured numbers that are one in every configuration: the lifted number that stands
/// for all of them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Same {
    /// A copy of the constant in this slot.
    Const(Slot),
    /// A count of this origin (see [`Origin`]).
    Count(Origin),
    /// The count the wait state (of the machine with this state slot) waits for.
    Target(Slot, u16),
}

/// The terms while emitting: each number fixed while emitting is computed here from the
/// program's lifted numbers. The emitter decides only on numbers the design fixes (whose
/// terms read no configured number) and on the annotations of the configured ones.
struct Tape {
    leaves: Vec<u64>,
    /// Each lifted number's annotation (see [`Num`]).
    nums: Vec<Num>,
    places: Places,
    /// The lifted number that stands for each set of configured numbers that are one.
    same: HashMap<Same, u32>,
    terms: Vec<Term>,
    vals: Vec<u64>,
    /// The terms that read no configured number.
    design: Vec<bool>,
    memo: HashMap<Term, u32>,
    /// A decision the emitter took on a configured number (none may be).
    undecidable: Option<String>,
}

impl Tape {
    fn push(&mut self, t: Term) -> Fx {
        if let Some(&i) = self.memo.get(&t) {
            return Fx {
                v: self.vals[i as usize],
                t: i,
            };
        }
        let v = t.value(&self.vals, &self.leaves);
        let design = match t {
            Term::Leaf(i) => self.nums[i as usize] == Num::Design,
            t => t.operands().iter().all(|&a| self.design[a as usize]),
        };
        let i = self.terms.len() as u32;
        self.terms.push(t);
        self.vals.push(v);
        self.design.push(design);
        self.memo.insert(t, i);
        Fx { v, t: i }
    }

    /// The lifted number at `place`, or the one that stands for it (see [`Same`]);
    /// `same` tells which set it belongs to, for the numbers whose annotation does not.
    fn leaf(&mut self, place: (usize, u8), same: Option<Same>) -> Fx {
        let i = *self
            .places
            .get(&place)
            .expect("every number the emitter reads is a lifted number");
        let same = same.or(match self.nums[i as usize] {
            Num::Word { of: Some(s), .. } => Some(Same::Const(s)),
            Num::Count(Some(o)) => Some(Same::Count(o)),
            _ => None,
        });
        let i = match same {
            Some(k) => *self.same.entry(k).or_insert(i),
            None => i,
        };
        self.push(Term::Leaf(i))
    }
}

fn place_of<T>(x: &T, field: u8) -> (usize, u8) {
    (std::ptr::from_ref(x) as usize, field)
}

/// What the emitter knows of a lane variable's words.
#[derive(Clone, Copy, Debug, Default)]
struct Info {
    /// Not subnormal (flushed, or proved so).
    flushed: bool,
    /// Not negative (or a NaN).
    nonneg: bool,
    /// Zero, a multiple of 2^-125, or not a number (see `lanes::PLAIN_FLOOR`).
    m125: bool,
    /// 1 where the lane mask `v{n}` is set, 0 elsewhere (a comparator's or a probe's
    /// bit): a test of it is that mask.
    bit_of: Option<u32>,
    /// A carried word no trip changes (the inverse's entries): zero in many real
    /// neighbourhoods, so the guard lets a zero product of it pass.
    invariant: bool,
    /// A product or quotient of a plain step (which the guard bounds).
    product: bool,
}

/// How the guard checks a word.
#[derive(Clone, Copy)]
enum Check {
    /// Its magnitude must reach the floor.
    Magnitude,
    /// Zero, or its magnitude reaches the floor.
    Zeros,
    /// Not negative: the word itself must reach the floor.
    NotNegative,
}

/// Cycles of one phase along a path: a sum fixed while emitting (and a version, so that
/// two paths that did not touch it since they split keep it fixed), or a lane variable.
#[derive(Clone, Copy, Debug)]
enum Cyc {
    Known(Fx, u32),
    Var(u32),
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// The cores' flush, with the elisions the setup allows.
    Flush,
    /// Plain IEEE arithmetic with the guard's checks.
    Plain,
}

/// Where cycles go: the lane cycles of a setup path, or a fixed sum.
enum Sink<'a> {
    Path(&'a mut [Cyc; 8]),
    Fixed(&'a mut [Fx; 8]),
}

type State = Vec<Option<Val>>;

#[derive(Clone)]
struct Path {
    st: State,
    cyc: [Cyc; 8],
    /// The lanes on this path (`None`: all).
    mask: Option<u32>,
    /// The next block.
    at: u32,
}

/// A test's answer: decided while emitting, or a lane mask.
enum Tv {
    Fold(bool),
    Mask(u32),
}

/// One emitted function.
#[derive(Default)]
struct Func {
    out: String,
    info: Vec<Info>,
    cycles: u32,
    /// Constants already emitted, by origin and flush.
    consts: Vec<((u32, bool), u32)>,
    /// The guard's running least magnitude of the words it checks (plain steps).
    least: Option<u32>,
    /// The carried word holding the least non-zero magnitude of the invariant carried
    /// words, when there are any (plain steps).
    bound: Option<u32>,
    /// The guard's bound of products (see `Gen::factor`): the least magnitudes of their
    /// first factors and of their others, the variables already in each, and whether an
    /// invariant factor counts through `bound`.
    keys: Option<u32>,
    keyed: Vec<u32>,
    others: Option<u32>,
    othered: Vec<u32>,
    bounded: bool,
    /// Variables already flushed: (variable, its flush).
    flushes: Vec<(u32, u32)>,
    /// Every expression emitted, and its variable: each lane operation is pure, so one
    /// written twice is computed once.
    exprs: std::collections::HashMap<String, u32>,
}

/// The loop the iteration region is.
struct Loop {
    head: u32,
    exit: u32,
    entries: Vec<u32>,
    /// Length of the shared tail `I`, and of its part after the stop test.
    body: usize,
    tail: usize,
}

/// Which words of the loop's head a trip reads.
struct Track {
    /// Head variables and fixed words (by origin), with their slots.
    vars: Vec<(u32, Slot)>,
    words: Vec<(u32, Slot)>,
    used: Vec<bool>,
}

struct Gen<'a> {
    prog: &'a Program,
    /// The counters of wait states: their words depend on the latencies, so two ways
    /// merge them by where they came from, never by value, and the emitted structure does
    /// not depend on the latencies.
    wait_counter: Vec<bool>,
    track: Option<Track>,
    /// The most cycles any setup path can count (the sum of all it might).
    bound: Fx,
    /// The parameter words: their values and terms.
    params: Vec<Fx>,
    /// The masks a test split a path's mask into, and that mask (`None`: all lanes), so
    /// that the two ways merge back into the mask they came from.
    splits: Vec<(u32, u32, Option<u32>)>,
    f: Func,
    mode: Mode,
    version: u32,
    origin: u32,
    /// Where the setup's one all-lanes path stood, block by block (see `reroll.rs`).
    snaps: Vec<super::reroll::Snapshot>,
    tape: RefCell<Tape>,
}

/// What a fixed binary32 word's value proves.
fn word_info(w: u32) -> Info {
    Info {
        flushed: !subnormal(Format::Binary32, w),
        nonneg: !subnormal(Format::Binary32, w) && w >> 31 == 0,
        m125: false,
        bit_of: None,
        invariant: false,
        product: false,
    }
}

/// The same cycles on two paths: untouched since they split, or one variable.
fn same_cyc(x: Cyc, y: Cyc) -> bool {
    match (x, y) {
        (Cyc::Known(_, vx), Cyc::Known(_, vy)) => vx == vy,
        (Cyc::Var(p), Cyc::Var(q)) => p == q,
        _ => false,
    }
}

/// A block's operations but its cycles, as they stand in the program (where their
/// numbers are read from).
fn stripped(ops: &[Op]) -> Vec<&Op> {
    ops.iter()
        .filter(|o| !matches!(o, Op::Cycles(..)))
        .collect()
}

/// Slots `ops` may read (a child's whole program for a child run), and slots they write.
fn reads_writes(prog: &Program, ops: &[&Op], r: &mut Vec<Slot>, w: &mut Vec<Slot>) {
    for &&o in ops {
        o.slots(&prog.children, r, w);
    }
}

fn find_loop(prog: &Program) -> R<Loop> {
    let exit_of = |b: u32| match &prog.blocks[b as usize].exit {
        BlockExit::Cond(tests, d) => Some((tests, *d)),
        _ => None,
    };
    let heads: Vec<u32> = (0..prog.blocks.len() as u32)
        .filter(|&b| exit_of(b).is_some_and(|(_, d)| d == b))
        .collect();
    let [head] = heads[..] else {
        return Err(format!("{} blocks repeat themselves", heads.len()));
    };
    let (tests, _) = exit_of(head).expect("a head");
    let exit = tests.first().ok_or("the loop has no exit")?.1;
    if tests.iter().any(|&(_, t)| t != exit)
        || !matches!(prog.blocks[exit as usize].exit, BlockExit::Done)
    {
        return Err("the loop's exits differ".into());
    }
    let key = format!("{tests:?}");
    let entries: Vec<u32> = (0..prog.blocks.len() as u32)
        .filter(|&b| b != head)
        .filter(|&b| exit_of(b).is_some_and(|(t, d)| d == head && format!("{t:?}") == key))
        .collect();
    if entries.is_empty() {
        return Err("nothing enters the loop".into());
    }
    let ops = |b: u32| stripped(&prog.blocks[b as usize].ops);
    let split = |b: u32| prog.blocks[b as usize].split.min(ops(b).len());
    let h = ops(head);
    let tail = h.len() - split(head);
    let mut body = h.len();
    for &e in &entries {
        let eo = ops(e);
        let common = h
            .iter()
            .rev()
            .zip(eo.iter().rev())
            .take_while(|(a, b)| format!("{a:?}") == format!("{b:?}"))
            .count();
        body = body.min(common);
        if eo.len() - split(e) != tail {
            return Err("the loop's entries test elsewhere".into());
        }
    }
    if body < tail {
        return Err("the loop's entries share no iteration".into());
    }
    Ok(Loop {
        head,
        exit,
        entries,
        body,
        tail,
    })
}

impl<'a> Gen<'a> {
    fn param(&mut self, w: Fx) -> String {
        self.params.push(w);
        format!("p[{}]", self.params.len() - 1)
    }

    fn fx(&self, t: Term) -> Fx {
        self.tape.borrow_mut().push(t)
    }

    fn konst_fx(&self, k: u64) -> Fx {
        self.fx(Term::Const(k))
    }

    /// Whether `x` is fixed by the design (its value is the program's structure).
    fn design(&self, x: Fx) -> bool {
        self.tape.borrow().design[x.t as usize]
    }

    /// `x`'s value, which the emitter decides on: a number the design fixes.
    fn decide(&self, x: Fx, what: &str) -> u64 {
        if !self.design(x) {
            let mut tape = self.tape.borrow_mut();
            tape.undecidable
                .get_or_insert_with(|| format!("{what} on a configured number"));
        }
        x.v
    }

    fn leaf(&self, place: (usize, u8)) -> Fx {
        self.tape.borrow_mut().leaf(place, None)
    }

    /// Whether `x` is 1 in every configuration.
    fn is_one(&self, x: Fx) -> bool {
        self.design(x) && x.v == 1
    }

    /// Whether `x`'s bit 0 is set in every configuration.
    fn odd(&self, x: Fx) -> bool {
        self.design(x) && x.v & 1 == 1
    }

    fn add(&self, a: Fx, b: Fx) -> Fx {
        self.fx(Term::Add(a.t, b.t))
    }

    /// What a fixed word's class proves in every configuration: a design word's, by its
    /// value; a configured word's, by its annotation (not subnormal, or nothing).
    fn word_class(&self, w: Fx) -> Info {
        if self.design(w) {
            return word_info(w.w());
        }
        let tape = self.tape.borrow();
        let flushed = match tape.terms[w.t as usize] {
            Term::Leaf(i) => matches!(
                tape.nums[i as usize],
                Num::Word {
                    subnormal: false,
                    ..
                }
            ),
            _ => false,
        };
        Info {
            flushed,
            ..Info::default()
        }
    }

    /// The same value in every configuration (design words by value, configured ones
    /// when they are one number, variables by name).
    fn same(&self, a: Val, b: Val) -> bool {
        match (a, b) {
            (Val::Word(a, _), Val::Word(b, _)) if self.design(a) && self.design(b) => a.v == b.v,
            (Val::Word(a, _), Val::Word(b, _)) => a.t == b.t,
            (Val::Var(a), Val::Var(b)) => a == b,
            _ => false,
        }
    }

    fn same_opt(&self, a: Option<Val>, b: Option<Val>) -> bool {
        a.zip(b).is_some_and(|(a, b)| self.same(a, b))
    }

    /// Each phase's cycles block `blk` counts, as the program states them (a block counts
    /// a phase's cycles only where they are more than none).
    fn static_cycles(&self, blk: &Block) -> [Option<Fx>; 8] {
        let mut has = [false; 8];
        for o in &blk.ops {
            if let Op::Cycles(p, _) = *o {
                has[p as usize & 7] = true;
            }
        }
        std::array::from_fn(|p| has[p].then(|| self.leaf(place_of(blk, PHASE_FIELD + p as u8))))
    }

    fn zeros(&self) -> [Fx; 8] {
        [self.konst_fx(0); 8]
    }

    fn var(&mut self, expr: String, info: Info) -> u32 {
        if let Some(&n) = self.f.exprs.get(&expr) {
            return n;
        }
        let n = self.f.info.len() as u32;
        self.f.info.push(info);
        let _ = writeln!(self.f.out, "        let v{n} = {expr};");
        self.f.exprs.insert(expr, n);
        n
    }

    fn fresh_origin(&mut self) -> u32 {
        self.origin += 1;
        self.origin
    }

    fn word(&mut self, w: Fx) -> Val {
        Val::Word(w, self.fresh_origin())
    }

    /// A fixed word as a lane variable, flushed if a core reads it.
    fn konst(&mut self, w: Fx, origin: u32, flushed: bool) -> u32 {
        // A word that is not subnormal needs no flush (the emitted structure then depends
        // on the value: a configuration whose constant is subnormal gets another kernel).
        let info = self.word_class(w);
        let flushed = flushed && !info.flushed;
        if let Some(&(_, v)) = self.f.consts.iter().find(|(k, _)| *k == (origin, flushed)) {
            return v;
        }
        let p = self.param(w);
        let v = if flushed {
            self.var(
                format!("L::of({p}).fl()"),
                Info {
                    flushed: true,
                    ..Info::default()
                },
            )
        } else {
            self.var(format!("L::of({p})"), info)
        };
        self.f.consts.push(((origin, flushed), v));
        v
    }

    /// `v` as a core operand: not subnormal.
    fn fopnd(&mut self, v: Val) -> u32 {
        match v {
            Val::Word(w, o) => self.konst(w, o, true),
            Val::Var(x) if self.f.info[x as usize].flushed => x,
            Val::Var(x) => {
                if let Some(&(_, f)) = self.f.flushes.iter().find(|(y, _)| *y == x) {
                    return f;
                }
                let info = Info {
                    flushed: true,
                    ..Info::default()
                };
                let f = self.var(format!("v{x}.fl()"), info);
                self.f.flushes.push((x, f));
                f
            }
        }
    }

    /// `v` as it is.
    fn wopnd(&mut self, v: Val) -> u32 {
        match v {
            Val::Word(w, o) => self.konst(w, o, false),
            Val::Var(x) => x,
        }
    }

    fn info(&self, v: Val) -> Info {
        match v {
            Val::Word(w, _) => self.word_class(w),
            Val::Var(x) => self.f.info[x as usize],
        }
    }

    fn get(&mut self, st: &State, s: Slot) -> R<Val> {
        let v =
            st[s as usize & (SLOTS - 1)].ok_or_else(|| format!("slot {s} read before written"))?;
        if let Some(t) = &mut self.track {
            let slot = match v {
                Val::Var(x) => t.vars.iter().find(|&&(y, _)| y == x).map(|&(_, s)| s),
                Val::Word(_, o) => t.words.iter().find(|&&(y, _)| y == o).map(|&(_, s)| s),
            };
            if let Some(s) = slot {
                t.used[s as usize & (SLOTS - 1)] = true;
            }
        }
        Ok(v)
    }

    fn set(st: &mut State, s: Slot, v: Val) {
        st[s as usize & (SLOTS - 1)] = Some(v);
    }

    fn cyc_var(&mut self, expr: String) -> u32 {
        let n = self.f.cycles;
        self.f.cycles += 1;
        let _ = writeln!(self.f.out, "        let c{n} = {expr};");
        n
    }

    /// A cycle count as a lane variable (its parameter word must hold it: `lift` checks
    /// that every parameter fits its word).
    fn cyc_opnd(&mut self, c: Cyc) -> R<u32> {
        match c {
            Cyc::Var(x) => Ok(x),
            Cyc::Known(k, _) => {
                let p = self.param(k);
                Ok(self.cyc_var(format!("L::of({p})")))
            }
        }
    }

    fn add_cycles(&mut self, sink: &mut Sink, phase: usize, n: Fx) {
        match sink {
            Sink::Fixed(c) => c[phase] = self.add(c[phase], n),
            Sink::Path(c) => {
                self.bound = self.add(self.bound, n);
                self.version += 1;
                c[phase] = match c[phase] {
                    Cyc::Known(k, _) => Cyc::Known(self.add(k, n), self.version),
                    Cyc::Var(x) => {
                        let p = self.param(n);
                        Cyc::Var(self.cyc_var(format!("c{x}.addk({p})")))
                    }
                };
            }
        }
    }

    /// Test `t`, whose number (if any) stands at `place` in the program.
    fn test(&mut self, st: &State, t: SlotTest, place: (usize, u8)) -> R<Tv> {
        let mask = |g: &mut Self, e: String| Tv::Mask(g.var(e, Info::default()));
        Ok(match t {
            SlotTest::Eq(s, ..) => {
                let k = self.leaf(place);
                match self.get(st, s)? {
                    Val::Word(w, _) if self.design(w) && self.design(k) => Tv::Fold(w.v == k.v),
                    // A configured number: the same mask in every lane, from the words.
                    w @ Val::Word(..) => {
                        let (x, k) = (self.wopnd(w), self.param(k));
                        mask(self, format!("v{x}.eq_k({k})"))
                    }
                    Val::Var(x) if self.f.info[x as usize].bit_of.is_some() && self.is_one(k) => {
                        Tv::Mask(self.f.info[x as usize].bit_of.expect("a bit"))
                    }
                    Val::Var(x) => {
                        let k = self.param(k);
                        mask(self, format!("v{x}.eq_k({k})"))
                    }
                }
            }
            SlotTest::Gt6(s) => match self.get(st, s)? {
                Val::Word(w, _) if self.design(w) => Tv::Fold(crate::blocks::CMP_GT_6::gt(w.w())),
                w @ Val::Word(..) => {
                    let x = self.wopnd(w);
                    mask(self, format!("v{x}.gt6()"))
                }
                Val::Var(x) => mask(self, format!("v{x}.gt6()")),
            },
            SlotTest::Bit0(s) => match self.get(st, s)? {
                Val::Word(w, _) if self.design(w) => Tv::Fold(self.odd(w)),
                w @ Val::Word(..) => {
                    let x = self.wopnd(w);
                    mask(self, format!("v{x}.odd()"))
                }
                Val::Var(x) => match self.f.info[x as usize].bit_of {
                    Some(m) => Tv::Mask(m),
                    None => mask(self, format!("v{x}.odd()")),
                },
            },
            SlotTest::Core(kind @ (OpKind::Lt | OpKind::Le), a, b) => {
                let (a, b) = (self.get(st, a)?, self.get(st, b)?);
                let (a, b) = (self.fopnd(a), self.fopnd(b));
                mask(self, format!("v{a}.{}(v{b})", method(kind)))
            }
            SlotTest::Core(kind, ..) => return Err(format!("a {kind:?} core as a test")),
        })
    }

    fn arith(&mut self, st: &mut State, kind: OpKind, d: Slot, a: Slot, b: Slot) -> R<()> {
        let (va, vb) = (self.get(st, a)?, self.get(st, b)?);
        let r = match kind {
            OpKind::Lt | OpKind::Le => {
                let (x, y) = (self.fopnd(va), self.fopnd(vb));
                let m = self.var(format!("v{x}.{}(v{y})", method(kind)), Info::default());
                self.bit(m)
            }
            OpKind::Sqrt => {
                let x = self.fopnd(va);
                let info = Info {
                    flushed: true,
                    nonneg: true,
                    m125: true,
                    bit_of: None,
                    invariant: false,
                    product: false,
                };
                self.var(format!("v{x}.{}()", method(kind)), info)
            }
            OpKind::Abs => {
                let x = self.fopnd(va);
                let m125 = self.f.info[x as usize].m125;
                let info = Info {
                    flushed: true,
                    nonneg: true,
                    m125,
                    bit_of: None,
                    invariant: false,
                    product: false,
                };
                let r = self.var(format!("v{x}.{}()", method(kind)), info);
                if self.mode == Mode::Plain && !m125 {
                    self.check(r, Check::NotNegative);
                }
                r
            }
            OpKind::Add | OpKind::Sub | OpKind::Mul | OpKind::Div => {
                let (x, y) = (self.fopnd(va), self.fopnd(vb));
                let (ix, iy) = (self.f.info[x as usize], self.f.info[y as usize]);
                let e = format!("v{x}.{}(v{y})", method(kind));
                match self.mode {
                    Mode::Plain => {
                        let checked =
                            matches!(kind, OpKind::Mul | OpKind::Div) || !(ix.m125 && iy.m125);
                        let info = Info {
                            flushed: true,
                            nonneg: false,
                            m125: true,
                            bit_of: None,
                            invariant: false,
                            product: matches!(kind, OpKind::Mul | OpKind::Div),
                        };
                        let r = self.var(e, info);
                        let mul = kind == OpKind::Mul && x != y;
                        if checked && mul && ix.invariant != iy.invariant {
                            // A product of an invariant word (often exactly zero) and
                            // another: bounded through the invariant words' least
                            // non-zero magnitude (see `Gen::factor`).
                            self.factor(if ix.invariant { y } else { x }, None);
                        } else if checked && mul && !ix.invariant && (ix.product || iy.product) {
                            // A product with a factor that is itself a product or
                            // quotient: bounded with the others alike.
                            let (k, o) = if ix.product { (x, y) } else { (y, x) };
                            self.factor(k, Some(o));
                        } else if checked {
                            // A square is not negative; a product of invariant words is
                            // checked so that zeros pass; the others by their least
                            // magnitude.
                            let zeros = kind == OpKind::Mul && (ix.invariant || iy.invariant);
                            let square = kind == OpKind::Mul && x == y;
                            self.check(
                                r,
                                if square {
                                    Check::NotNegative
                                } else if zeros {
                                    Check::Zeros
                                } else {
                                    Check::Magnitude
                                },
                            );
                        }
                        r
                    }
                    Mode::Flush => {
                        // A sum of two words that are zero or normal and not negative is
                        // zero or at least the larger: nothing to flush.
                        let sum_nonneg = kind == OpKind::Add && ix.nonneg && iy.nonneg;
                        let info = Info {
                            flushed: true,
                            nonneg: sum_nonneg || (kind == OpKind::Mul && x == y),
                            m125: false,
                            bit_of: None,
                            invariant: false,
                            product: false,
                        };
                        if sum_nonneg {
                            self.var(e, info)
                        } else {
                            self.var(format!("{e}.fl()"), info)
                        }
                    }
                }
            }
        };
        Self::set(st, d, Val::Var(r));
        Ok(())
    }

    /// The bit of lane mask `m`, as a register holds it.
    fn bit(&mut self, m: u32) -> u32 {
        let info = Info {
            bit_of: Some(m),
            ..Info::default()
        };
        self.var(format!("v{m}.bit()"), info)
    }

    /// One more word for the guard to check: one that may be zero (`zeros`: a zero
    /// passes), or one whose least magnitude must reach the floor (cheaper, and a zero
    /// goes to the flushing step).
    fn check(&mut self, r: u32, how: Check) {
        let op = match how {
            Check::Magnitude => "min_abs",
            Check::Zeros => "min_nonzero",
            Check::NotNegative => "min_nonneg",
        };
        self.f.least = Some(self.least_with(self.f.least, op, r));
    }

    /// A running least (`W::unbounded()` when `chain` is none) with `v`, by `op`.
    fn least_with(&mut self, chain: Option<u32>, op: &str, v: u32) -> u32 {
        let c = match chain {
            Some(c) => c,
            None => self.var("L::unbounded()".into(), Info::default()),
        };
        self.var(format!("v{c}.{op}(v{v})"), Info::default())
    }

    /// One more product for the guard's bound of products: the product of `k` and `o`
    /// (`None`: an invariant word) is zero or at least the least magnitude of the `k`s
    /// times the least of the `o`s, where the invariant words count through the carried
    /// word of their least non-zero magnitude (`Shape::BOUND`). The step checks that one
    /// product instead of each.
    fn factor(&mut self, k: u32, o: Option<u32>) {
        if !self.f.keyed.contains(&k) {
            self.f.keyed.push(k);
            self.f.keys = Some(self.least_with(self.f.keys, "min_abs", k));
        }
        match o {
            Some(o) if !self.f.othered.contains(&o) => {
                self.f.othered.push(o);
                self.f.others = Some(self.least_with(self.f.others, "min_abs", o));
            }
            Some(_) => {}
            None => self.f.bounded = true,
        }
    }

    /// The guard's check of the products [`Self::factor`] collected, through their bound.
    fn check_factors(&mut self) {
        let Some(k) = self.f.keys else { return };
        let bound = if self.f.bounded { self.f.bound } else { None };
        let o = match (self.f.others, bound) {
            (Some(o), Some(b)) => self.var(format!("v{o}.min_nonneg(v{b})"), Info::default()),
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => return,
        };
        let t = self.var(format!("v{k}.fmul(v{o})"), Info::default());
        self.check(t, Check::NotNegative);
    }

    fn ops(&mut self, prog: &Program, st: &mut State, ops: &[&Op], sink: &mut Sink) -> R<()> {
        for &op in ops {
            let num = |g: &Self, j: u8| g.leaf(place_of(op, j));
            match *op {
                Op::Arith(kind, d, a, b) => self.arith(st, kind, d, a, b)?,
                Op::Copy(d, a) => {
                    let v = self.get(st, a)?;
                    Self::set(st, d, v);
                }
                Op::Set(d, ..) => {
                    let v = self.word(num(self, 0));
                    Self::set(st, d, v);
                }
                Op::Mask(d, _) => {
                    let m = num(self, 0);
                    let v = match self.get(st, d)? {
                        Val::Word(w, _) => {
                            let r = self.fx(Term::And(w.t, m.t));
                            self.word(r)
                        }
                        // A bit the mask keeps.
                        Val::Var(x) if self.f.info[x as usize].bit_of.is_some() && self.odd(m) => {
                            Val::Var(x)
                        }
                        Val::Var(x) => {
                            let m = self.param(m);
                            Val::Var(self.var(format!("v{x}.and_k({m})"), Info::default()))
                        }
                    };
                    Self::set(st, d, v);
                }
                Op::Inc(d, ..) => {
                    let m = num(self, 0);
                    let v = match self.get(st, d)? {
                        Val::Word(w, _) => {
                            let r = self.fx(Term::Inc(w.t, m.t));
                            self.word(r)
                        }
                        Val::Var(x) => {
                            let m = self.param(m);
                            Val::Var(self.var(format!("v{x}.inc({m})"), Info::default()))
                        }
                    };
                    Self::set(st, d, v);
                }
                Op::Rom(d, base, c) => {
                    let Val::Word(a, _) = self.get(st, c)? else {
                        return Err("a ROM address from lane data".into());
                    };
                    // The address as `Rom9::index` decodes it: its low four bits.
                    let m = self.konst_fx(0xF);
                    let a = self.fx(Term::And(a.t, m.t));
                    let a = self.decide(a, "a ROM address") as u32;
                    let v = match crate::blocks::Rom9::index(a) {
                        Some(a) => self.get(st, base + a as Slot)?,
                        None => {
                            let z = self.konst_fx(0);
                            self.word(z)
                        }
                    };
                    Self::set(st, d, v);
                }
                Op::ChangeK(d, c) => {
                    let v = match self.get(st, c)? {
                        Val::Word(w, _) => {
                            let r = self.fx(Term::ChangeK(w.t));
                            self.word(r)
                        }
                        Val::Var(x) => {
                            // What CHANGE_K can give, whatever the counter holds.
                            let info = (0..16)
                                .map(|d| word_info(crate::blocks::CHANGE_K::q(Format::Binary32, d)))
                                .fold(word_info(0), |a, b| Info {
                                    flushed: a.flushed && b.flushed,
                                    nonneg: a.nonneg && b.nonneg,
                                    m125: false,
                                    bit_of: None,
                                    invariant: false,
                                    product: false,
                                });
                            // CHANGE_K's table, as selects over the counts it converts.
                            let m = self.param(self.konst_fx(0xF));
                            let d4 = self.var(format!("v{x}.and_k({m})"), Info::default());
                            let mut r = self.var("L::zero()".into(), info);
                            for d in 0..16 {
                                let q = crate::blocks::CHANGE_K::q(Format::Binary32, d);
                                if q != 0 {
                                    let (d, q) =
                                        (self.konst_fx(u64::from(d)), self.konst_fx(u64::from(q)));
                                    let (pd, pq) = (self.param(d), self.param(q));
                                    let m = self.var(format!("v{d4}.eq_k({pd})"), Info::default());
                                    let w = self.var(format!("L::of({pq})"), info);
                                    r = self.var(format!("L::select(v{m}, v{w}, v{r})"), info);
                                }
                            }
                            Val::Var(r)
                        }
                    };
                    Self::set(st, d, v);
                }
                Op::Wait(counter, _, _, phase, state) => {
                    let phase = phase as usize & 7;
                    // Two waits of one state wait alike: one number each for all of them.
                    let m = prog.layout.state;
                    let mut tape = self.tape.borrow_mut();
                    let target = tape.leaf(place_of(op, 0), Some(Same::Target(m, state)));
                    let forced = Same::Count(Origin::Forced(m, state));
                    let forced = tape.leaf(place_of(op, 1), Some(forced));
                    drop(tape);
                    match self.get(st, counter)? {
                        Val::Word(v, _) => {
                            let n = self.fx(Term::Wait(target.t, v.t));
                            self.add_cycles(sink, phase, n)
                        }
                        Val::Var(x) => {
                            let Sink::Path(c) = sink else {
                                return Err("a wait on lane data in the iteration".into());
                            };
                            let from = self.cyc_opnd(c[phase])?;
                            // The parameter is the target and the cycle that sees it.
                            let t = self.param(self.fx(Term::Succ(target.t)));
                            c[phase] =
                                Cyc::Var(self.cyc_var(format!("c{from}.add_wait({t}, v{x})")));
                            let one = self.konst_fx(1);
                            let most = self.add(target, one);
                            self.bound = self.add(self.bound, most);
                        }
                    }
                    let v = self.word(forced);
                    Self::set(st, counter, v);
                }
                Op::Cycles(..) => {}
                Op::RunChild(ch, phase) => {
                    let cost = self.child(&prog.children[ch as usize], st)?;
                    let one = self.konst_fx(1);
                    let n = self.add(cost, one);
                    self.add_cycles(sink, phase as usize & 7, n);
                }
                Op::Probe(d, t) => {
                    let v = match self.test(st, t, place_of(op, 0))? {
                        Tv::Fold(b) => {
                            let b = self.konst_fx(u64::from(b));
                            self.word(b)
                        }
                        Tv::Mask(m) => Val::Var(self.bit(m)),
                    };
                    Self::set(st, d, v);
                }
            }
        }
        Ok(())
    }

    /// A child run from the state its state slot holds to DONE; its cycles.
    fn child(&mut self, child: &Program, st: &mut State) -> R<Fx> {
        let Val::Word(at, _) = self.get(st, child.layout.state)? else {
            return Err("a child entered in a lane-dependent state".into());
        };
        let at = self.decide(at, "a child's state");
        let mut b = *child
            .state_block
            .get(at as usize)
            .filter(|&&b| b != u32::MAX)
            .ok_or("a child entered in no block")?;
        let mut c = self.zeros();
        for _ in 0..1000 {
            let blk = &child.blocks[b as usize];
            let ops = stripped(&blk.ops);
            let split = blk.split.min(ops.len());
            self.ops(child, st, &ops[..split], &mut Sink::Fixed(&mut c))?;
            let next = match &blk.exit {
                BlockExit::Goto(n) => Some(*n),
                BlockExit::Done => None,
                BlockExit::Cond(tests, d) => {
                    let mut next = *d;
                    for tn in tests {
                        let (t, n) = *tn;
                        match self.test(st, t, place_of(tn, 0))? {
                            Tv::Fold(false) => {}
                            Tv::Fold(true) => {
                                next = n;
                                break;
                            }
                            Tv::Mask(_) => return Err("a child branches on lane data".into()),
                        }
                    }
                    Some(next)
                }
            };
            self.ops(child, st, &ops[split..], &mut Sink::Fixed(&mut c))?;
            for (s, k) in c.iter_mut().zip(self.static_cycles(blk)) {
                if let Some(k) = k {
                    *s = self.add(*s, k);
                }
            }
            match next {
                Some(n) => b = n,
                None => return Ok(c.into_iter().fold(self.konst_fx(0), |a, x| self.add(a, x))),
            }
        }
        Err("a child runs too long".into())
    }

    fn and_mask(&mut self, m: Option<u32>, t: u32) -> u32 {
        match m {
            None => t,
            Some(m) => self.var(format!("v{m}.and(v{t})"), Info::default()),
        }
    }

    fn andnot_mask(&mut self, m: Option<u32>, t: u32) -> u32 {
        match m {
            None => self.var(format!("L::splat(!0).andnot(v{t})"), Info::default()),
            Some(m) => self.var(format!("v{m}.andnot(v{t})"), Info::default()),
        }
    }

    /// One block of a setup path: the paths it continues as, or where it ends.
    fn step_path(
        &mut self,
        lp: &Loop,
        mut path: Path,
        next: &mut Vec<Path>,
        finished: &mut Vec<Path>,
        entered: &mut Vec<Path>,
    ) -> R<()> {
        let prog = self.prog;
        let blk = &prog.blocks[path.at as usize];
        let ops = stripped(&blk.ops);
        let stat = self.static_cycles(blk);
        let add_static = |g: &mut Self, path: &mut Path| {
            for (q, &k) in stat.iter().enumerate() {
                if let Some(k) = k {
                    g.add_cycles(&mut Sink::Path(&mut path.cyc), q, k);
                }
            }
        };
        if lp.entries.contains(&path.at) {
            let s = &ops[..ops.len() - lp.body];
            self.ops(prog, &mut path.st, s, &mut Sink::Path(&mut path.cyc))?;
            add_static(self, &mut path);
            entered.push(path);
            return Ok(());
        }
        if path.at == lp.head {
            return Err("the setup reaches the loop's head".into());
        }
        let split = blk.split.min(ops.len());
        self.ops(
            prog,
            &mut path.st,
            &ops[..split],
            &mut Sink::Path(&mut path.cyc),
        )?;
        let mut options = Vec::new();
        match &blk.exit {
            BlockExit::Goto(n) => options.push((path.mask, *n)),
            BlockExit::Done => {}
            BlockExit::Cond(tests, d) => {
                let mut rest = path.mask;
                let mut open = true;
                for tn in tests {
                    let (t, n) = *tn;
                    match self.test(&path.st, t, place_of(tn, 0))? {
                        Tv::Fold(false) => {}
                        Tv::Fold(true) => {
                            options.push((rest, n));
                            open = false;
                            break;
                        }
                        Tv::Mask(m) => {
                            let (a, b) = (self.and_mask(rest, m), self.andnot_mask(rest, m));
                            self.splits.push((a, b, rest));
                            options.push((Some(a), n));
                            rest = Some(b);
                        }
                    }
                }
                if open {
                    options.push((rest, *d));
                }
            }
        }
        self.ops(
            prog,
            &mut path.st,
            &ops[split..],
            &mut Sink::Path(&mut path.cyc),
        )?;
        add_static(self, &mut path);
        if matches!(blk.exit, BlockExit::Done) {
            finished.push(path);
            return Ok(());
        }
        let last = options.len() - 1;
        for (i, (mask, at)) in options.into_iter().enumerate() {
            let p = if i == last {
                Path {
                    mask,
                    at,
                    ..std::mem::replace(
                        &mut path,
                        Path {
                            st: Vec::new(),
                            cyc: [Cyc::Known(self.konst_fx(0), 0); 8],
                            mask: None,
                            at: 0,
                        },
                    )
                }
            } else {
                Path {
                    mask,
                    at,
                    ..path.clone()
                }
            };
            next.push(p);
        }
        Ok(())
    }

    /// Two paths as one: their lanes together, their words selected.
    fn merge(&mut self, a: Path, b: Path) -> R<Path> {
        let (Some(ma), Some(mb)) = (a.mask, b.mask) else {
            return Err("a path of every lane merges".into());
        };
        let parent = self
            .splits
            .iter()
            .find(|&&(x, y, _)| (x, y) == (ma, mb) || (x, y) == (mb, ma))
            .map(|&(_, _, p)| p);
        let mask = match parent {
            Some(p) => p,
            None => Some(self.var(format!("v{ma}.or(v{mb})"), Info::default())),
        };
        let mut st = vec![None; SLOTS];
        for (i, (s, (x, y))) in st.iter_mut().zip(a.st.iter().zip(&b.st)).enumerate() {
            let same = |x: Val, y: Val| match (x, y) {
                (Val::Word(_, o), Val::Word(_, p)) if self.wait_counter[i] => o == p,
                _ => self.same(x, y),
            };
            *s = match (*x, *y) {
                (Some(x), Some(y)) if same(x, y) => Some(x),
                (Some(x), Some(y)) => {
                    let (ix, iy) = (self.info(x), self.info(y));
                    let (x, y) = (self.wopnd(x), self.wopnd(y));
                    let info = Info {
                        flushed: ix.flushed && iy.flushed,
                        nonneg: ix.nonneg && iy.nonneg,
                        m125: false,
                        bit_of: None,
                        invariant: false,
                        product: false,
                    };
                    Some(Val::Var(
                        self.var(format!("L::select(v{ma}, v{x}, v{y})"), info),
                    ))
                }
                _ => None,
            };
        }
        let mut cyc = a.cyc;
        for (c, (x, y)) in cyc.iter_mut().zip(a.cyc.iter().zip(&b.cyc)) {
            *c = match (*x, *y) {
                (x, y) if same_cyc(x, y) => x,
                _ => {
                    let (x, y) = (self.cyc_opnd(*x)?, self.cyc_opnd(*y)?);
                    Cyc::Var(self.cyc_var(format!("L::select(v{ma}, c{x}, c{y})")))
                }
            };
        }
        Ok(Path {
            st,
            cyc,
            mask,
            at: a.at,
        })
    }

    fn merge_all(&mut self, paths: Vec<Path>) -> R<Option<Path>> {
        let mut it = paths.into_iter();
        let Some(mut m) = it.next() else {
            return Ok(None);
        };
        for p in it {
            m = self.merge(m, p)?;
        }
        Ok(Some(m))
    }

    /// The setup region: the paths that reach DONE, merged, and those that reach the
    /// loop's head, merged.
    fn setup(&mut self, lp: &Loop) -> R<(Option<Path>, Path)> {
        let prog = self.prog;
        let mut st: State = vec![None; SLOTS];
        for iw in prog.init_words() {
            let w = self.leaf(place_of(iw, 0));
            st[iw.0 as usize & (SLOTS - 1)] = Some(Val::Word(w, self.fresh_origin()));
        }
        for j in 0..27 {
            let info = Info {
                flushed: true,
                ..Info::default()
            };
            let v = self.var(format!("rom[{j}]"), info);
            st[(prog.rom_slot() as usize + j) & (SLOTS - 1)] = Some(Val::Var(v));
        }
        let mut live = vec![Path {
            st,
            cyc: [Cyc::Known(self.konst_fx(0), 0); 8],
            mask: None,
            at: prog.state_block[0],
        }];
        let (mut finished, mut entered) = (Vec::new(), Vec::new());
        for _ in 0..10_000 {
            if live.is_empty() {
                let fin = self.merge_all(finished)?;
                let ent = self.merge_all(entered)?.ok_or("no path enters the loop")?;
                return Ok((fin, ent));
            }
            let mut next = Vec::new();
            for p in std::mem::take(&mut live) {
                self.step_path(lp, p, &mut next, &mut finished, &mut entered)?;
            }
            next.sort_by_key(|p| p.at);
            let mut group: Vec<Path> = Vec::new();
            for p in next {
                if group.last().is_some_and(|g| g.at != p.at) {
                    let m = self.merge_all(std::mem::take(&mut group))?;
                    live.extend(m);
                }
                group.push(p);
            }
            live.extend(self.merge_all(group)?);
            if let [p] = &live[..]
                && p.mask.is_none()
            {
                let var = |v: &Option<Val>| match v {
                    Some(Val::Var(x)) => Some(*x),
                    _ => None,
                };
                self.snaps.push(super::reroll::Snapshot {
                    at: p.at,
                    text: self.f.out.len(),
                    vars: self.f.info.len() as u32,
                    cycles: self.f.cycles,
                    params: self.params.len(),
                    slots: p.st.iter().map(var).collect(),
                    cyc: p.cyc.map(|c| match c {
                        Cyc::Var(x) => Some(x),
                        Cyc::Known(..) => None,
                    }),
                });
            }
            if live.len() > 16 {
                return Err("too many paths in flight".into());
            }
        }
        Err("the setup does not end".into())
    }
}

/// The emitted body of a lane kernel, its parameters and its iteration's cycles.
pub(crate) struct Emitted {
    /// The kernel's text (empty unless asked for), its `lift` function included.
    pub(crate) body: String,
    /// The structure's key (`kernel_gen::shape`).
    pub(crate) shape: u64,
    // What the kernel's `lift` must give again (read by the tests that check it).
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) params: Vec<u32>,
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) first: [u64; 8],
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) trip: [u64; 8],
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) exit: [u64; 8],
}

/// The kernel's `lift` function: its parameter words and iteration cycles computed from
/// the lifted numbers `l` of a program of its structure, `None` when a parameter (or the
/// most cycles a setup path counts, `bound`) does not fit its 32-bit word.
fn lift_text(tape: &Tape, lifted: usize, params: &[Fx], cycles: [[Fx; 8]; 3], bound: Fx) -> String {
    let n = tape.terms.len();
    let mut keep = vec![false; n];
    let mut stack: Vec<u32> = params.iter().map(|x| x.t).collect();
    stack.extend(cycles.iter().flatten().map(|x| x.t));
    stack.push(bound.t);
    while let Some(i) = stack.pop() {
        if std::mem::replace(&mut keep[i as usize], true) {
            continue;
        }
        stack.extend(tape.terms[i as usize].operands());
    }
    let mut out = String::new();
    for i in (0..n).filter(|&i| keep[i]) {
        let _ = writeln!(out, "        let t{i}: u64 = {};", tape.terms[i].text());
    }
    let list = |xs: &mut dyn Iterator<Item = &Fx>| {
        xs.map(|x| format!("t{}", x.t))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = write!(
        out,
        "        if t{} >= u64::from(u32::MAX) {{\n            return None;\n        }}\n        \
         let params = [{}];\n        \
         Some(Lifted {{\n            \
         params: params.iter().map(|&w| u32::try_from(w).ok()).collect::<Option<_>>()?,\n            \
         first: [{}],\n            trip: [{}],\n            exit: [{}],\n        }})\n",
        bound.t,
        list(&mut params.iter()),
        list(&mut cycles[0].iter()),
        list(&mut cycles[1].iter()),
        list(&mut cycles[2].iter()),
    );
    format!(
        "    /// This kernel's parameter words and iteration cycles from the lifted numbers of a\n    \
         /// program of its structure (`None`: one does not fit its word).\n    \
         #[allow(clippy::identity_op)]\n    \
         pub(crate) fn lift(l: &[u32]) -> Option<Lifted> {{\n        \
         let l: &[u32; {lifted}] = l.try_into().ok()?;\n{out}    }}\n"
    )
}

/// What one trip through the iteration leaves.
struct Trip {
    /// The words after `I` (what the exit reads) and after `P` (the next head).
    after_i: State,
    after_p: State,
    /// `I`'s and `P`'s run-time cycles.
    i_dyn: [Fx; 8],
    p_dyn: [Fx; 8],
    done: u32,
}

impl Gen<'_> {
    /// One trip from the head state `head` (the carried words are `s[j]`).
    fn trip(&mut self, lp: &Loop, head: &State) -> R<Trip> {
        let prog = self.prog;
        let blk = &prog.blocks[lp.head as usize];
        let ops = stripped(&blk.ops);
        let n = ops.len();
        let (p_ops, i_ops) = ops.split_at(n - lp.body);
        let (i_pre, i_post) = i_ops.split_at(lp.body - lp.tail);
        let mut st = head.clone();
        let mut i_dyn = self.zeros();
        self.ops(prog, &mut st, i_pre, &mut Sink::Fixed(&mut i_dyn))?;
        let BlockExit::Cond(tests, _) = &blk.exit else {
            unreachable!("the head tests")
        };
        let mut done = None;
        for tn in tests {
            match self.test(&st, tn.0, place_of(tn, 0))? {
                Tv::Fold(false) => {}
                Tv::Fold(true) => {
                    done = Some(self.var("L::splat(!0)".into(), Info::default()));
                    break;
                }
                Tv::Mask(m) => {
                    done = Some(match done {
                        None => m,
                        Some(d) => self.var(format!("v{d}.or(v{m})"), Info::default()),
                    })
                }
            }
        }
        let done = match done {
            Some(d) => d,
            None => self.var("L::zero()".into(), Info::default()),
        };
        self.ops(prog, &mut st, i_post, &mut Sink::Fixed(&mut i_dyn))?;
        let after_i = st.clone();
        let mut p_dyn = self.zeros();
        self.ops(prog, &mut st, p_ops, &mut Sink::Fixed(&mut p_dyn))?;
        Ok(Trip {
            after_i,
            after_p: st,
            i_dyn,
            p_dyn,
            done,
        })
    }

    /// The head state: fixed words where every trip starts with the same, the carried
    /// words `s[j]` elsewhere (`flushed[j]`: known not subnormal).
    fn head(
        &mut self,
        ent: &State,
        carried: &[(Slot, bool)],
        aliases: &[(Slot, usize)],
        invariant: &[bool],
    ) -> State {
        let mut head: State = ent
            .iter()
            .map(|v| match v {
                Some(Val::Word(..)) => *v,
                _ => None,
            })
            .collect();
        for (j, &(s, flushed)) in carried.iter().enumerate() {
            let info = Info {
                flushed,
                invariant: invariant.get(j).copied().unwrap_or(false),
                ..Info::default()
            };
            let v = self.var(format!("s[{j}]"), info);
            head[s as usize & (SLOTS - 1)] = Some(Val::Var(v));
        }
        for &(s, j) in aliases {
            head[s as usize & (SLOTS - 1)] = head[carried[j].0 as usize & (SLOTS - 1)];
        }
        head
    }
}

/// The lane kernel of `prog`'s structure: `readout` are the slots of K_CNT, N_CNT, the
/// determinant, NX, NY, NZ and the stop decision's probe, `waits` the slots of the
/// counters wait states count on.
pub(crate) fn emit(
    prog: &Program,
    readout: [Slot; READOUT],
    waits: &[Slot],
    write: bool,
) -> R<Emitted> {
    let lp = find_loop(prog)?;
    let mut wait_counter = vec![false; SLOTS];
    for &w in waits {
        wait_counter[w as usize & (SLOTS - 1)] = true;
    }
    let (shape, places, nums) =
        super::kernel_gen::shape_and_places(prog).ok_or("a cycle count overflows")?;
    let lifted = prog.lifted.as_deref().ok_or("no lifted numbers")?;
    let mut tape = Tape {
        leaves: lifted.iter().map(|&w| u64::from(w)).collect(),
        nums,
        places,
        same: HashMap::new(),
        terms: Vec::new(),
        vals: Vec::new(),
        design: Vec::new(),
        memo: HashMap::new(),
        undecidable: None,
    };
    let zero = tape.push(Term::Const(0));
    let mut g = Gen {
        prog,
        wait_counter,
        track: None,
        bound: zero,
        params: Vec::new(),
        splits: Vec::new(),
        f: Func::default(),
        mode: Mode::Flush,
        version: 0,
        origin: 0,
        snaps: Vec::new(),
        tape: RefCell::new(tape),
    };
    let (fin, ent) = g.setup(&lp)?;
    let setup_info = std::mem::take(&mut g.f.info);
    let setup_f = Func {
        info: setup_info.clone(),
        ..std::mem::take(&mut g.f)
    };
    let ent_info = |v: Option<Val>| match v {
        Some(Val::Var(x)) => setup_info[x as usize],
        _ => Info::default(),
    };

    let ix = |s: Slot| s as usize & (SLOTS - 1);
    let exit_ops = stripped(&prog.blocks[lp.exit as usize].ops);
    let head_blk = &prog.blocks[lp.head as usize];
    let mut writes_d = Vec::new();
    reads_writes(prog, &exit_ops, &mut Vec::new(), &mut writes_d);
    let mut written_d = vec![false; SLOTS];
    for s in writes_d {
        written_d[ix(s)] = true;
    }

    // The carried words: the lane words a trip reads from the head, and the fixed words a
    // trip reads and changes; repeated until every trip starts from the same fixed words.
    let params_at = g.params.len();
    let mut promoted = vec![false; SLOTS];
    let mut unflushed = vec![false; SLOTS];
    // Promoted words a trip replaces by flushed results: the record holds them flushed.
    let mut float_word = vec![false; SLOTS];
    let mut used_before: Option<Vec<bool>> = None;
    let (carried, head, trip, from_loop) = loop {
        g.params.truncate(params_at);
        g.f = Func::default();
        let carried: Vec<(Slot, bool)> = (0..SLOTS)
            .filter(|&s| used_before.as_ref().is_none_or(|u| u[s]))
            .filter(|&s| match ent.st[s] {
                Some(Val::Var(_)) => true,
                Some(Val::Word(..)) => promoted[s],
                None => false,
            })
            .map(|s| {
                let flushed = match ent.st[s] {
                    Some(Val::Word(..)) => float_word[s],
                    v => ent_info(v).flushed,
                };
                (s as Slot, flushed && !unflushed[s])
            })
            .collect();
        let head = g.head(&ent.st, &carried, &[], &[]);
        g.track = Some(Track {
            vars: carried
                .iter()
                .map(|&(s, _)| match head[ix(s)] {
                    Some(Val::Var(x)) => (x, s),
                    _ => unreachable!("a carried word is a variable"),
                })
                .collect(),
            words: (0..SLOTS)
                .filter_map(|s| match head[s] {
                    Some(Val::Word(_, o)) => Some((o, s as Slot)),
                    _ => None,
                })
                .collect(),
            used: vec![false; SLOTS],
        });
        let t = g.trip(&lp, &head)?;
        let mut st = t.after_i.clone();
        g.ops(prog, &mut st, &exit_ops, &mut Sink::Fixed(&mut g.zeros()))?;
        // A status word comes from the loop when the exit writes it or a trip changes it.
        let from_loop: [bool; READOUT] = readout.map(|r| {
            let same = |v: Option<Val>| match (v, head[ix(r)]) {
                (Some(a), Some(b)) => g.same(a, b),
                (None, None) => true,
                _ => false,
            };
            written_d[ix(r)] || !same(t.after_i[ix(r)]) || !same(t.after_p[ix(r)])
        });
        for (j, &r) in readout.iter().enumerate() {
            if from_loop[j] {
                g.get(&st, r)?;
            }
        }
        let used = g.track.take().expect("tracking").used;
        let mut again = false;
        for s in 0..SLOTS {
            match (head[s], t.after_p[s]) {
                (Some(a @ Val::Word(..)), b)
                    if used[s] && g.wait_counter[s] && !b.is_some_and(|b| g.same(a, b)) =>
                {
                    return Err("a wait counter differs between trips".into());
                }
                (Some(a @ Val::Word(..)), b) if used[s] && !b.is_some_and(|b| g.same(a, b)) => {
                    promoted[s] = true;
                    float_word[s] =
                        b.is_some_and(|b| matches!(b, Val::Var(_)) && g.info(b).flushed);
                    again = true;
                }
                (Some(Val::Var(x)), b) if used[s] => {
                    let ok = b.is_some_and(|b| g.info(b).flushed);
                    if g.f.info[x as usize].flushed && !ok {
                        unflushed[s] = true;
                        again = true;
                    }
                }
                _ => {}
            }
        }
        let settled = used_before.as_ref().is_some_and(|u| {
            carried.iter().all(|&(s, _)| used[ix(s)]) && (0..SLOTS).all(|s| !used[s] || u[s])
        });
        if !again && settled {
            break (carried, head, t, from_loop);
        }
        used_before = Some(match used_before {
            Some(u) if !again => u.iter().zip(&used).map(|(a, b)| *a && *b).collect(),
            _ => used,
        });
    };
    // Carried words that start alike and that a trip replaces by the same result are one
    // word throughout (a register and the copy NORM_COMPUTATION reads).
    let mut aliases: Vec<(Slot, usize)> = Vec::new();
    let mut reps: Vec<(Slot, bool)> = Vec::new();
    for &(s, fl) in &carried {
        let rep = reps.iter().position(|&(r, rfl)| {
            // Only words a trip replaces by one lane variable.
            rfl == fl
                && matches!(trip.after_p[ix(s)], Some(Val::Var(_)))
                && g.same_opt(trip.after_p[ix(r)], trip.after_p[ix(s)])
                && g.same_opt(ent.st[ix(r)], ent.st[ix(s)])
        });
        match rep {
            Some(j) => aliases.push((s, j)),
            None => reps.push((s, fl)),
        }
    }
    let carried = reps;
    // One more for the guard's bound (see `Gen::factor`).
    if carried.len() + 1 > MAX_CARRIED {
        return Err(format!("{} carried words", carried.len()));
    }
    let none = |k: [Option<Fx>; 8]| k.map(|k| k.unwrap_or(zero));
    let head_stat = none(g.static_cycles(head_blk));
    let exit_stat = none(g.static_cycles(&prog.blocks[lp.exit as usize]));

    // The exit reads the words after `I`.
    let mut exit_in: Vec<Slot> = Vec::new();
    {
        let mut r = Vec::new();
        reads_writes(prog, &exit_ops, &mut r, &mut Vec::new());
        for (j, &s) in readout.iter().enumerate() {
            if from_loop[j] && !written_d[ix(s)] {
                r.push(s);
            }
        }
        for s in r {
            if matches!(trip.after_i[ix(s)], Some(Val::Var(_))) && !exit_in.contains(&s) {
                exit_in.push(s);
            }
        }
    }
    // The carried words a trip gives back unchanged.
    let invariant: Vec<bool> = carried
        .iter()
        .map(|&(s, _)| g.same_opt(head[ix(s)], trip.after_p[ix(s)]))
        .collect();

    // The two steps, emitted for good; with invariant carried words, one more carried word
    // holds their least non-zero magnitude (see `Gen::factor`).
    let bounded = invariant.contains(&true);
    g.params.truncate(params_at);
    let mut steps = String::new();
    let mut cycles = None;
    let mut changed_words: Option<Vec<usize>> = None;
    for (mode, name) in [(Mode::Plain, "step_plain"), (Mode::Flush, "step_flush")] {
        g.mode = mode;
        g.f = Func::default();
        let head = g.head(&ent.st, &carried, &aliases, &invariant);
        if bounded && mode == Mode::Plain {
            g.f.bound = Some(g.var(format!("s[{}]", carried.len()), Info::default()));
        }
        let t = g.trip(&lp, &head)?;
        g.check_factors();
        let ok = match (mode, g.f.least) {
            (Mode::Plain, Some(l)) => g.var(format!("v{l}.floor_ok()"), Info::default()),
            _ => g.var("L::splat(!0)".into(), Info::default()),
        };
        let mut s_out = Vec::new();
        let mut changed = Vec::new();
        for (j, &(s, _)) in carried.iter().enumerate() {
            let v = t.after_p[ix(s)].ok_or("a carried word is lost")?;
            if !head[ix(s)].is_some_and(|h| g.same(h, v)) {
                s_out.push(format!("v{}", g.wopnd(v)));
                changed.push(j);
            }
        }
        match &changed_words {
            None => changed_words = Some(changed),
            Some(c) if *c == changed => {}
            Some(_) => return Err("the two steps change different carried words".into()),
        }
        let mut e_out = Vec::new();
        for &s in &exit_in {
            let v = t.after_i[ix(s)].expect("a lane word");
            e_out.push(format!("v{}", g.wopnd(v)));
        }
        let _ = write!(
            steps,
            "    #[inline(always)]\n    \
             fn {name}(p: &[Param], s: &Self::S) -> Step<Self::N, Self::E> {{\n        \
             let p: &[Param; PARAMS] = p.try_into().expect(\"the kernel's parameters\");\n        \
             type L = Iter;\n{}        \
             Step {{\n            n: [{}],\n            done: v{},\n            ok: v{ok},\n            e: [{}],\n        }}\n    }}\n\n",
            g.f.out,
            s_out.join(", "),
            t.done,
            e_out.join(", "),
        );
        if mode == Mode::Flush {
            cycles = Some((t.i_dyn, t.p_dyn, t.after_i));
        }
    }
    let (i_dyn, p_dyn, after_i) = cycles.expect("the flushing step");
    let changed = changed_words.expect("the steps");

    // The exit.
    g.mode = Mode::Flush;
    g.f = Func::default();
    let mut st: State = after_i
        .iter()
        .map(|v| match v {
            Some(Val::Word(..)) => *v,
            _ => None,
        })
        .collect();
    for (j, &s) in exit_in.iter().enumerate() {
        let v = g.var(
            format!("e[{j}]"),
            Info {
                flushed: true,
                ..Info::default()
            },
        );
        st[ix(s)] = Some(Val::Var(v));
    }
    let mut d_dyn = g.zeros();
    g.ops(prog, &mut st, &exit_ops, &mut Sink::Fixed(&mut d_dyn))?;
    let mut outs = Vec::new();
    for (j, &r) in readout.iter().enumerate() {
        outs.push(match (from_loop[j], st[ix(r)]) {
            (true, Some(v)) => format!("v{}", g.wopnd(v)),
            _ => "L::zero()".into(),
        });
    }
    let finish = format!(
        "    fn finish(p: &[Param], e: &Self::E) -> [Iter; READOUT] {{\n        \
         let p: &[Param; PARAMS] = p.try_into().expect(\"the kernel's parameters\");\n        \
         type L = Iter;\n{}        [{}]\n    }}\n",
        g.f.out,
        outs.join(", ")
    );

    // The setup's records.
    g.f = setup_f;
    let mut cy_out = Vec::new();
    let mut ro_out = Vec::new();
    let fin_mask = match &fin {
        Some(f) => Some(f.mask.ok_or("every lane finishes in the setup")?),
        None => None,
    };
    for q in 0..8 {
        let c = match &fin {
            Some(f) if !same_cyc(f.cyc[q], ent.cyc[q]) => {
                let (a, b) = (g.cyc_opnd(f.cyc[q])?, g.cyc_opnd(ent.cyc[q])?);
                g.cyc_var(format!(
                    "L::select(v{}, c{a}, c{b})",
                    fin_mask.expect("a mask")
                ))
            }
            _ => g.cyc_opnd(ent.cyc[q])?,
        };
        cy_out.push(format!("c{c}"));
    }
    for &r in &readout {
        let zero = |g: &mut Gen| {
            let z = g.konst_fx(0);
            g.word(z)
        };
        let e = ent.st[ix(r)].unwrap_or_else(|| zero(&mut g));
        let v = match &fin {
            Some(f) if !g.same_opt(f.st[ix(r)], Some(e)) => {
                let fv = f.st[ix(r)].unwrap_or_else(|| zero(&mut g));
                let (a, b) = (g.wopnd(fv), g.wopnd(e));
                g.var(
                    format!("L::select(v{}, v{a}, v{b})", fin_mask.expect("a mask")),
                    Info::default(),
                )
            }
            _ => g.wopnd(e),
        };
        ro_out.push(format!("v{v}"));
    }
    let mut ca_out = Vec::new();
    let mut bound = None;
    for (j, &(s, flushed)) in carried.iter().enumerate() {
        let v = ent.st[ix(s)].expect("a carried word");
        let v = if flushed { g.fopnd(v) } else { g.wopnd(v) };
        ca_out.push(format!("v{v}"));
        if invariant[j] {
            bound = Some(g.least_with(bound, "min_nonzero", v));
        }
    }
    if let Some(b) = bound {
        ca_out.push(format!("v{b}"));
    }
    let finished = match fin_mask {
        Some(m) => format!("v{m}"),
        None => "L::zero()".into(),
    };
    let mut stores = format!("        r.finished = {finished};\n");
    for (name, words) in [
        ("cycles", &cy_out),
        ("carried", &ca_out),
        ("readout", &ro_out),
    ] {
        for (j, w) in words.iter().enumerate() {
            let _ = writeln!(stores, "        r.{name}[{j}] = {w};");
        }
    }
    // The point loop written back as a loop where its copies are alike (the setup's first
    // 27 variables are the ROM words: `v{j}` is `rom[j]`).
    let unrolled = format!("{}{stores}", g.f.out);
    let setup = |text: &str| {
        format!(
            "    #[inline(never)]\n    \
             fn setup(p: &[Param], rom: &[Setup; 27], r: &mut Records) {{\n        \
             let p: &[Param; PARAMS] = p.try_into().expect(\"the kernel's parameters\");\n        \
             type L = Setup;\n{text}    }}\n\n",
        )
    };

    let bound_of = if bounded {
        let inv: Vec<usize> = (0..carried.len()).filter(|&j| invariant[j]).collect();
        format!("Some(({}, &{inv:?}))", carried.len())
    } else {
        "None".to_string()
    };
    let add = |a: [Fx; 8], b: [Fx; 8]| std::array::from_fn(|q| g.add(a[q], b[q]));
    let cycles = [
        i_dyn,
        add(add(head_stat, p_dyn), i_dyn),
        add(exit_stat, d_dyn),
    ];
    if let Some(why) = g.tape.borrow_mut().undecidable.take() {
        return Err(why);
    }
    let lift = lift_text(&g.tape.borrow(), lifted.len(), &g.params, cycles, g.bound);
    let body = |setup: String| {
        format!(
            "/// Parameter words the kernel reads.\npub(crate) const PARAMS: usize = {};\n\n\
             {lift}\n\
             /// The kernel.\npub(crate) struct K;\n\n\
             impl Shape for K {{\n    \
             const FROM_LOOP: [bool; READOUT] = {from_loop:?};\n    \
             type S = [Iter; {}];\n    \
             type N = [Iter; {}];\n    \
             const CHANGED: &'static [usize] = &{changed:?};\n    \
             const BOUND: Option<(usize, &'static [usize])> = {bound_of};\n    \
             type E = [Iter; {}];\n\n{setup}{steps}{finish}}}\n",
            g.params.len(),
            carried.len() + usize::from(bounded),
            changed.len(),
            exit_in.len(),
        )
    };
    let body = if write {
        let rolled = super::reroll::reroll(&unrolled, &g.snaps, 27).unwrap_or(unrolled);
        body(setup(&rolled))
    } else {
        String::new()
    };
    // The setup counts cycles in 32-bit lanes: `lift` declines the kernel when they do not
    // fit, as emitting it would.
    if g.bound.v >= u64::from(u32::MAX) || g.params.iter().any(|x| x.v > u64::from(u32::MAX)) {
        return Err("a cycle count overflows".into());
    }
    let v = |c: [Fx; 8]| c.map(|x| x.v);
    Ok(Emitted {
        body,
        shape: shape.hash,
        params: g.params.iter().map(|x| x.w()).collect(),
        first: v(cycles[0]),
        trip: v(cycles[1]),
        exit: v(cycles[2]),
    })
}

/// The whole text of `src/unit/generated_lanes.rs`: one lane kernel per program.
pub(crate) fn file_text(progs: &[(&Program, [Slot; READOUT], Vec<Slot>)]) -> R<String> {
    let mut mods = String::new();
    let mut shapes = Vec::new();
    let (mut arms, mut step_arms, mut lift_arms) = (String::new(), String::new(), String::new());
    for (i, (prog, readout, waits)) in progs.iter().enumerate() {
        let e = emit(prog, *readout, waits, true)?;
        shapes.push(format!("{:#018x}", e.shape));
        let _ = writeln!(lift_arms, "        {i} => lk{i}::lift(l),");
        let _ = writeln!(
            arms,
            "        {i} => drive::<lk{i}::K>(lk, hoods, out, recs),"
        );
        let _ = writeln!(
            step_arms,
            "        {i} => (super::lanes::step_words::<lk{i}::K>, <lk{i}::K as Shape>::BOUND),"
        );
        let body = e.body.replace('\n', "\n    ").replace("    \n", "\n");
        let _ = write!(
            mods,
            "/// Lane kernel {i}.\n\
             pub(crate) mod lk{i} {{\n    \
             use super::*;\n\n    \
             {}\n}}\n\n",
            body.trim_end()
        );
    }
    Ok(format!(
        "//! The thesis design's untimed model, several neighbourhoods at a time, for the\n\
         //! binary32 Intel-conditioned arithmetic (see `lanes.rs` and `lanes_gen.rs`).\n\
         //!\n\
         //! Generated from the design tables: do not edit. Regenerate with `cargo xtask regen`.\n\
         #![cfg_attr(rustfmt, rustfmt::skip)]\n\
         #![allow(clippy::all)]\n\
         // Merged words a later block overwrites before reading are left to the compiler.\n\
         #![allow(unused_variables)]\n\n\
         use super::lanes::{{drive, Iter, LaneKernel, Param, Records, Setup, Shape, Step, READOUT}};\n\
         use super::lanes::Lifted;\n\
         use super::Output;\n\n\
         /// The key of each lane kernel's structure (`kernel_gen::shape`).\n\
         pub(crate) const SHAPES: [u64; {n}] = [{shapes}];\n\n\
         /// Lane kernel `kernel`'s parameter words and iteration cycles from the lifted numbers\n\
         /// of a program of its structure (`Program::lifted`).\n\
         pub(crate) fn lift(kernel: usize, l: &[u32]) -> Option<Lifted> {{\n    \
         match kernel {{\n{lift_arms}        _ => None,\n    }}\n\
         }}\n\n\
         /// Runs `lk`'s kernel on every neighbourhood of `hoods`.\n\
         pub(crate) fn run(lk: &LaneKernel, hoods: &[[[f32; 3]; 9]], out: &mut [Output], recs: &mut Vec<Records>) {{\n    \
         match lk.kernel {{\n{arms}        k => unreachable!(\"no lane kernel {{k}}\"),\n    }}\n\
         }}\n\n\
         /// A kernel's step, flushing or plain, and its bound word (`Shape::BOUND`).\n\
         #[cfg(test)]\n\
         pub(crate) fn steps(kernel: usize) -> (fn(bool, &[Param], &[Iter]) -> super::lanes::StepWords, Option<(usize, &'static [usize])>) {{\n    \
         match kernel {{\n{step_arms}        k => unreachable!(\"no lane kernel {{k}}\"),\n    }}\n\
         }}\n\n{mods}",
        n = progs.len(),
        shapes = shapes.join(", "),
    )
    .trim_end()
    .to_string()
        + "\n")
}

/// The whole text of `src/unit/generated_lanes.rs`: one lane kernel per structure of
/// `kernel_gen::variants`.
pub(crate) fn generated_text() -> String {
    let hws: Vec<crate::unit::Hardware> = super::kernel_gen::variants()
        .iter()
        .map(|c| crate::unit::Hardware::new(c).expect("the variants are valid"))
        .collect();
    let progs: Vec<(&Program, [Slot; READOUT], Vec<Slot>)> = hws
        .iter()
        .map(|h| (&*h.prog, h.readout_slots(), h.wait_slots()))
        .collect();
    file_text(&progs).expect("the thesis programs have lane kernels")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unit::{Config, Hardware};

    /// The structures with a lane kernel: those with a generated kernel.
    fn variants() -> Vec<Config> {
        crate::unit::kernel_gen::variants()
    }

    /// The setup's point loop (4.3.3.2, 4.3.3.3: the same states for each of the nine
    /// points) comes out as a loop, not as copies, for every structure.
    #[test]
    fn the_point_loop_is_written_as_a_loop() {
        for c in variants() {
            let hw = Hardware::new(&c).unwrap();
            let e = emit(&hw.prog, hw.readout_slots(), &hw.wait_slots(), true).unwrap();
            let setup =
                &e.body[e.body.find("fn setup").unwrap()..e.body.find("fn step_plain").unwrap()];
            assert_eq!(setup.matches("for i in 0..").count(), 1, "{c:?}");
            // The loop reads each point's ROM words by its index.
            assert!(setup.contains("rom[") && setup.contains(" * i]"), "{c:?}");
        }
    }

    /// The key of a program's structure (`kernel_gen::shape`) chooses a lane kernel only
    /// where emitting the program gives that kernel's text, and the kernel's `lift` gives
    /// the emitter's parameters and cycles; and it chooses one wherever emitting gives a
    /// kernel's text: on every structure with other latencies (each kind, one instance,
    /// the largest a wait counter holds), stop thresholds, shifts of either sign, start
    /// vectors with zero and negative components, iteration limits (N_MAX = 1 among them)
    /// and distance thresholds.
    #[test]
    fn the_key_gives_what_emitting_gives() {
        use crate::generate::SplitMix64;
        use crate::unit::Latencies;
        let texts: Vec<String> = variants()
            .iter()
            .map(|c| {
                let hw = Hardware::new(c).unwrap();
                emit(&hw.prog, hw.readout_slots(), &hw.wait_slots(), true)
                    .unwrap()
                    .body
            })
            .collect();
        let mut rng = SplitMix64(15);
        let (mut chosen, mut lost) = (0, Vec::new());
        for t in 0..96 {
            let mut c = variants()[t % 8].clone();
            let mut lat = |n: u64| 1 + (rng.next_u64() % n) as u32;
            c.latencies = Latencies {
                add: lat(16),
                sub: lat(16),
                mul: lat(16),
                div: lat(32),
                cmp: lat(4),
                sqrt: lat(16),
                abs: lat(3),
                overrides: if t % 5 == 0 {
                    vec![("DIV4_1".into(), 40)]
                } else {
                    Vec::new()
                },
            };
            if t % 7 == 3 {
                c.latencies.div = 255;
            }
            c.params.n_max = 1 + (rng.next_u64() % 40) as u32;
            if t % 6 == 1 {
                c.params.n_max = 1;
            }
            c.params.d_thr = rng.range(0.0, 2.0);
            c.params.delta = rng.range(-0.1, 0.1);
            c.params.sigma = rng.range(-0.05, 0.05);
            c.params.ev0 = [0.0, rng.range(-1.0, 1.0), 1.0];
            let hw = Hardware::new(&c).unwrap();
            let e = emit(&hw.prog, hw.readout_slots(), &hw.wait_slots(), true);
            let same_text = e
                .as_ref()
                .ok()
                .and_then(|e| texts.iter().position(|t| *t == e.body));
            match &hw.lanes {
                Some(k) => {
                    chosen += 1;
                    let e = e.as_ref().expect("a chosen kernel is emitted");
                    assert_eq!(same_text, Some(k.kernel), "{c:?}");
                    assert_eq!(Some(e.shape), hw.prog.key, "{c:?}");
                    let params: Vec<_> = e
                        .params
                        .iter()
                        .map(|&w| crate::unit::lanes::param(w))
                        .collect();
                    assert_eq!(*k.params, params[..], "{c:?}");
                    assert_eq!(
                        (k.first, k.trip, k.exit),
                        (e.first, e.trip, e.exit),
                        "{c:?}"
                    );
                }
                None => {
                    if same_text.is_some() {
                        lost.push(c.clone());
                    }
                }
            }
        }
        assert!(lost.is_empty(), "kernels lost: {lost:?}");
        assert!(chosen >= 90, "{chosen} of 96 have a kernel");
    }
}
