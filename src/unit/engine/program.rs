//! The compiled untimed program: its slot array ([`Layout`]), its blocks of slot
//! operations ([`Op`], lowered to [`Inst`]s) with their exits, the arithmetic it calls
//! ([`Alu`]) and the interpreter that runs it ([`Program::run`]). `compile.rs` builds it.
//!
//! The untimed model could interpret the design tables state by state, resolving every
//! `Src` on every visit, as the test-only reference `Machine::step_untimed` does (the tests
//! compare the two). `Program` resolves them once: every register, counter, constant,
//! ROM word, input port and controller state of the machine and of its children gets a
//! slot in one flat word array, and each chain of states that the controller walks without
//! a data-dependent decision becomes one block of slot operations. Values the tables fix
//! (constants, multiplexer selects that a state asserts, counters a state clears, the
//! START a parent holds high) are propagated while compiling, so a wait state whose
//! counter is known on entry costs a constant number of cycles and no operation, and a
//! comparator on a known counter picks the next state at compile time. The operations
//! and their order are those of `step_untimed`; only the bookkeeping is done once.

use super::machine::Static;
use crate::arith::{Arith, Binary32Intel, Format, Narrow16Intel, OpKind};
use crate::blocks::{CHANGE_K, CMP_EQ, CMP_GT_6, CounterN, Rom9};
use crate::ip::kind_index;

/// Number of word slots of a compiled program (registers, counters, constants, ROMs,
/// ports and temporaries of the machine and its children). A power of two, so that a
/// masked index needs no bounds check.
pub(crate) const SLOTS: usize = 1024;

/// A slot index.
pub(crate) type Slot = u16;

#[inline(always)]
pub(super) fn ix(s: Slot) -> usize {
    s as usize & (SLOTS - 1)
}

/// Where one machine's elements live in the slot array.
#[derive(Clone, Debug, Hash)]
pub(crate) struct Layout {
    pub(crate) regs: Slot,
    pub(crate) counters: Slot,
    pub(crate) consts: Slot,
    pub(crate) roms: Slot,
    pub(crate) inputs: Slot,
    pub(crate) state: Slot,
    pub(crate) children: Vec<Layout>,
}

impl Layout {
    pub(super) fn of(st: &Static, m_inputs: usize, next: &mut usize) -> Self {
        let d = &st.design;
        let mut take = |n: usize| {
            let s = *next as Slot;
            *next += n;
            s
        };
        let regs = take(d.regs.len());
        let counters = take(d.counters.len());
        let consts = take(d.constants.len());
        let roms = take(27);
        let inputs = take(m_inputs);
        let state = take(1);
        let children = st
            .children
            .iter()
            .zip(&d.children)
            .map(|(c, spec)| Layout::of(c, spec.inputs.len(), next))
            .collect();
        Self {
            regs,
            counters,
            consts,
            roms,
            inputs,
            state,
            children,
        }
    }
}

/// What the compiled program knows of one of its numbers: an annotation the compiler writes
/// beside each stored word, counter mask and comparator constant. It is part of the
/// program's structure (`kernel_gen::shape` hashes it), so that a kernel chosen by the
/// structure may depend on it: on a design number's value, on a configured word's class,
/// and on two configured numbers being one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Num {
    /// Fixed by the design whatever the configuration (a clear, a counter's count from a
    /// clear, a register's width, a comparator's own constant): its value is structure.
    Design,
    /// A word the configuration chooses (an algorithm constant, or a word computed from
    /// one): whether it is a binary32 subnormal, and the constant's slot when it is a copy
    /// of one.
    Word { subnormal: bool, of: Option<Slot> },
    /// A count the configuration chooses (from the latencies or N_MAX), and what it is when
    /// every number with that origin is the same.
    Count(Option<Origin>),
}

/// What a configured count is (see [`Num::Count`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Origin {
    /// N_MAX - 1, the iteration counter's comparator constant.
    NLast,
    /// A kind's latency as a comparator constant (indexed like `OpKind::ALL`).
    Latency(u8),
    /// What a wait state (of the machine whose state slot is given) leaves in its
    /// counter.
    Forced(Slot, u16),
    /// The width mask of a wait counter (its slot), which grows with the latencies.
    Width(Slot),
}

impl Num {
    /// The annotation of a number computed from numbers annotated `self` and `o` (a word
    /// `w` of `format`): fixed by the design when both are.
    pub(crate) fn with(self, o: Num, format: Format, w: u32) -> Self {
        match (self, o) {
            (Num::Design, Num::Design) => Num::Design,
            (Num::Count(_), _) | (_, Num::Count(_)) => Num::Count(None),
            _ => Num::Word {
                subnormal: subnormal(format, w),
                of: None,
            },
        }
    }
}

/// Whether the word `w` of `format` is subnormal.
pub(crate) fn subnormal(format: Format, w: u32) -> bool {
    crate::arith::flush(format, w) != w
}

/// A status as a compiled block tests it: on slots of the word array.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum SlotTest {
    /// `v[slot] == k`.
    Eq(Slot, u32, Num),
    /// CMP_GT_6 of `v[slot]`.
    Gt6(Slot),
    /// Bit 0 of `v[slot]`.
    Bit0(Slot),
    /// Bit 0 of a comparator core's result on two slots.
    Core(OpKind, Slot, Slot),
}

/// One slot operation of a compiled block. Each block's meaning is defined once, in
/// `crate::blocks` and the [`Alu`]: the interpreter calls those definitions and the
/// emitters print calls to them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Op {
    /// An IP core's operation: `v[d] = kind(v[a], v[b])` (the one-operand kinds, Sqrt and
    /// Abs, read `a` only and carry it as `b` too).
    Arith(OpKind, Slot, Slot, Slot),
    Copy(Slot, Slot),
    Set(Slot, u32, Num),
    /// A register's width: `v &= mask` (fixed by the design).
    Mask(Slot, u32),
    /// A counter of unknown value increments ([`CounterN::next`]) under its width's mask.
    Inc(Slot, u32, Num),
    /// ROM word at the address a counter holds ([`Rom9::read`]): (dst, first ROM slot,
    /// counter).
    Rom(Slot, Slot, Slot),
    /// CHANGE_K of a counter.
    ChangeK(Slot, Slot),
    /// A wait state entered with its counter unknown: (counter, the count it waits for,
    /// the word it leaves in the counter, phase, the state). Its cycles are target -
    /// counter + 1; two waits of one state wait alike in every configuration.
    Wait(Slot, u32, u32, u8, u16),
    /// Cycles known at compile time.
    Cycles(u8, u32),
    /// Runs a child from its current state to DONE (START held high); its cycles and one
    /// more go to `phase`.
    RunChild(u8, u8),
    /// Records a status (as 0 or 1) in a slot.
    Probe(Slot, SlotTest),
}

impl Op {
    /// An IP core's operation on `a` and `b` (`b` unread by the one-operand kinds).
    pub(crate) fn arith(kind: OpKind, d: Slot, a: Slot, b: Slot) -> Self {
        let b = if crate::ip::operands(kind) == 1 { a } else { b };
        Op::Arith(kind, d, a, b)
    }

    /// The slots the operation reads and those it writes, in the program whose children
    /// are `children` (a child run: every slot the child's program may read or write).
    /// The one account of an operation's slots that the compiler, the periodic-tail
    /// analysis and the lane emitter read.
    pub(crate) fn slots(self, children: &[Program], r: &mut Vec<Slot>, w: &mut Vec<Slot>) {
        match self {
            Op::Arith(kind, d, a, b) => {
                r.push(a);
                if crate::ip::operands(kind) == 2 {
                    r.push(b);
                }
                w.push(d);
            }
            Op::Copy(d, a) | Op::ChangeK(d, a) => {
                r.push(a);
                w.push(d);
            }
            Op::Set(d, ..) => w.push(d),
            Op::Mask(d, _) | Op::Inc(d, ..) => {
                r.push(d);
                w.push(d);
            }
            Op::Rom(d, base, c) => {
                r.push(c);
                r.extend((0..9).map(|i| base + i));
                w.push(d);
            }
            Op::Wait(counter, ..) => {
                r.push(counter);
                w.push(counter);
            }
            Op::Cycles(..) => {}
            Op::RunChild(ch, _) => children[ch as usize].slots(r, w),
            Op::Probe(d, t) => {
                t.reads(r);
                w.push(d);
            }
        }
    }
}

impl SlotTest {
    /// The slots the test reads.
    pub(crate) fn reads(self, r: &mut Vec<Slot>) {
        match self {
            SlotTest::Eq(s, ..) | SlotTest::Gt6(s) | SlotTest::Bit0(s) => r.push(s),
            SlotTest::Core(_, a, b) => r.extend([a, b]),
        }
    }
}

/// A lowered operation: runs of one arithmetic kind, of copies or of stores become one
/// instruction over a range of operand triples.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Inst {
    /// `v[d] = op(v[a], v[b])` for each triple of the range.
    Bin(OpKind, u32, u32),
    /// `v[d] = v[a]` for each triple of the range.
    Copy(u32, u32),
    /// `v[d] = k` for each pair of the range.
    Set(u32, u32),
    /// Anything else.
    One(Op),
}

/// The IP arithmetic as the compiled model calls it: [`Arith::op`] itself, or, for the
/// native backend with Intel conditioning (binary32: [`Binary32Intel`]; binary16 and
/// bfloat16: [`Narrow16Intel`]), the same operation with the configuration fixed at
/// compile time so that it inlines into the model's loop (the unit tests check them
/// against [`Arith::op`] bit for bit).
pub(crate) trait Alu: Copy {
    /// One IP operation on raw bits.
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32;
    /// The number format (for CHANGE_K).
    fn format(&self) -> Format;
}

impl Alu for Arith {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        Arith::op(self, kind, a, b)
    }
    fn format(&self) -> Format {
        self.config().format
    }
}

impl Alu for Binary32Intel {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        Binary32Intel::op(self, kind, a, b)
    }
    #[inline(always)]
    fn format(&self) -> Format {
        Format::Binary32
    }
}

impl Alu for Narrow16Intel {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        Narrow16Intel::op(*self, kind, a, b)
    }
    #[inline(always)]
    fn format(&self) -> Format {
        Narrow16Intel::format(*self)
    }
}

/// An [`Alu`] that counts the operations it performs by kind (one per IP-core operation:
/// every arithmetic result, absolute value and comparison the controller asks for).
#[derive(Clone, Copy)]
struct Counting<'a, A> {
    alu: A,
    ops: &'a std::cell::Cell<[u64; 8]>,
}

impl<A: Alu> Alu for Counting<'_, A> {
    #[inline(always)]
    fn op(&self, kind: OpKind, a: u32, b: u32) -> u32 {
        let mut n = self.ops.get();
        n[kind_index(kind)] += 1;
        self.ops.set(n);
        self.alu.op(kind, a, b)
    }
    fn format(&self) -> Format {
        self.alu.format()
    }
}

/// How a compiled block ends: the compiled program's transition.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) enum BlockExit {
    Goto(u32),
    /// The first true test wins, else the default; evaluated before the last state's
    /// operations, as the controller decides on the values before the edge.
    Cond(Vec<(SlotTest, u32)>, u32),
    /// The DONE state is reached.
    Done,
}

/// A compiled block: the operations of a chain of states and how it ends.
#[derive(Clone, Debug)]
pub(crate) struct Block {
    pub(crate) ops: Vec<Op>,
    /// Index into `ops` where `BlockExit::Cond` is evaluated.
    pub(crate) split: usize,
    pub(crate) exit: BlockExit,
    /// `ops[..split]` and `ops[split..]` lowered.
    pub(super) pre: Vec<Inst>,
    pub(super) post: Vec<Inst>,
}

/// The untimed model of a design compiled to blocks of slot operations (see the module
/// source for how): the same results, the same counters and the same cycle counts as the
/// state table walked from S0 to DONE one state at a time (the tests' reference stepper,
/// `Machine::step_untimed`), with the bookkeeping done once.
#[derive(Debug)]
pub struct Program {
    pub(crate) arith: Arith,
    pub(crate) fast: Option<Binary32Intel>,
    /// Operand triples and stores of the lowered blocks.
    pub(super) args: Vec<[Slot; 3]>,
    pub(super) sets: Vec<(Slot, u32)>,
    pub(crate) blocks: Vec<Block>,
    /// The block that starts at each state (`u32::MAX`: none).
    pub(crate) state_block: Vec<u32>,
    pub(crate) children: Vec<Program>,
    pub(crate) layout: Layout,
    /// Slot values of a fresh machine (its and its children's constants).
    pub(super) init: Vec<(Slot, u32)>,
    pub(super) probes: Vec<Slot>,
    /// The generated kernel's parameters, when this program has its structure.
    pub(crate) kernel: Option<(usize, Box<[u32]>)>,
    /// The hash of the program's structure, annotations included (`kernel_gen::shape`):
    /// the key of both generated kernels.
    pub(crate) key: Option<u64>,
    /// The numbers the key leaves out, as the lane kernels read them: the stored words,
    /// then the straight-line kernel's parameters (when it has one).
    pub(crate) lifted: Option<Box<[u32]>>,
}

/// The words of one compiled untimed machine (see [`Program`]).
#[derive(Clone, Debug)]
pub struct UntimedState {
    pub(super) v: Box<[u32; SLOTS]>,
}

impl UntimedState {
    /// Every slot word, to compare two runs whole.
    #[cfg(test)]
    pub(crate) fn words(&self) -> &[u32; SLOTS] {
        &self.v
    }

    /// Every slot word, to run a kernel on directly.
    #[cfg(test)]
    pub(crate) fn words_mut(&mut self) -> &mut [u32; SLOTS] {
        &mut self.v
    }
}

impl Program {
    /// A machine just after power-up: every register and counter 0, in S0.
    pub fn new_state(&self) -> UntimedState {
        let mut v = Box::new([0u32; SLOTS]);
        for &(s, c) in &self.init {
            v[ix(s)] = c;
        }
        UntimedState { v }
    }

    /// Loads ROMx, ROMy and ROMz.
    pub fn set_roms(&self, s: &mut UntimedState, roms: &[[u32; 9]; 3]) {
        for (a, rom) in roms.iter().enumerate() {
            for (i, &w) in rom.iter().enumerate() {
                s.v[ix(self.layout.roms + (9 * a + i) as Slot)] = w;
            }
        }
    }

    /// A register's word.
    pub fn reg(&self, s: &UntimedState, r: u16) -> u32 {
        s.v[ix(self.layout.regs + r)]
    }

    /// A counter's value.
    pub fn counter(&self, s: &UntimedState, c: u16) -> u32 {
        s.v[ix(self.layout.counters + c)]
    }

    /// The value probe `i` recorded last.
    pub fn probe(&self, s: &UntimedState, i: usize) -> bool {
        s.v[ix(self.probes[i])] & 1 == 1
    }

    /// The slot of register `r` (for the lane emitter).
    pub(crate) fn reg_slot(&self, r: u16) -> Slot {
        self.layout.regs + r
    }

    /// The slot of counter `c`.
    pub(crate) fn counter_slot(&self, c: u16) -> Slot {
        self.layout.counters + c
    }

    /// The slot of probe `i`.
    pub(crate) fn probe_slot(&self, i: usize) -> Slot {
        self.probes[i]
    }

    /// The first of the 27 ROM slots (ROMx, ROMy, ROMz, nine words each).
    #[cfg(any(test, feature = "regen"))]
    pub(crate) fn rom_slot(&self) -> Slot {
        self.layout.roms
    }

    /// Every slot any block of the program (and of its children) may read, and every one
    /// it may write.
    pub(crate) fn slots(&self, r: &mut Vec<Slot>, w: &mut Vec<Slot>) {
        w.push(self.layout.state);
        r.push(self.layout.state);
        for b in &self.blocks {
            for &o in &b.ops {
                o.slots(&self.children, r, w);
            }
            if let BlockExit::Cond(tests, _) = &b.exit {
                for &(t, _) in tests {
                    t.reads(r);
                }
            }
        }
    }

    /// The slot values of a fresh machine (its and its children's constants).
    pub(crate) fn init_words(&self) -> &[(Slot, u32)] {
        &self.init
    }

    /// Runs from S0 to DONE; returns the cycles the cycle-accurate model spends, per
    /// phase (indexed like [`Phase::ALL`](super::Phase::ALL)). Uses the generated
    /// straight-line kernel when it applies (the program has its structure and a native
    /// Intel-conditioned arithmetic: binary32, binary16 or bfloat16), the interpreter
    /// otherwise.
    pub fn run(&self, s: &mut UntimedState) -> [u64; 8] {
        let mut cycles = [0u64; 8];
        if self.run_kernel(&mut s.v, &mut cycles) {
            return cycles;
        }
        self.run_interpreted(s)
    }

    /// The generated kernel on `v`, adding its cycles to `cycles`; false (and nothing
    /// run) when none applies.
    pub(crate) fn run_kernel(&self, v: &mut [u32; SLOTS], cycles: &mut [u64; 8]) -> bool {
        let Some((i, p)) = &self.kernel else {
            return false;
        };
        match (self.fast, self.arith.intel16()) {
            (Some(f), _) => crate::unit::generated::run(*i, f, p, v, cycles),
            (None, Some(f)) => crate::unit::generated::run(*i, f, p, v, cycles),
            (None, None) => false,
        }
    }

    /// Whether [`Program::run`] uses the generated straight-line kernel (the program has
    /// its structure and a native Intel-conditioned arithmetic).
    #[cfg(test)]
    pub fn uses_generated_kernel(&self) -> bool {
        self.kernel.is_some()
    }

    /// [`Program::run`] on the interpreter, whether or not the generated kernel applies.
    pub fn run_interpreted(&self, s: &mut UntimedState) -> [u64; 8] {
        match (self.fast, self.arith.intel16()) {
            (Some(f), _) => self.run_from_s0(f, s),
            // The 16-bit formats' Intel arithmetic inlined into the interpreter.
            (None, Some(f)) => self.run_from_s0(f, s),
            (None, None) => self.run_from_s0(self.arith, s),
        }
    }

    /// [`Program::run_interpreted`], counting the IP-core operations it performs by kind
    /// (indexed like [`OpKind::ALL`]).
    pub fn run_counting(&self, s: &mut UntimedState) -> ([u64; 8], [u64; 8]) {
        let ops = std::cell::Cell::new([0; 8]);
        let alu = Counting {
            alu: self.arith,
            ops: &ops,
        };
        let cycles = self.run_from_s0(alu, s);
        (cycles, ops.get())
    }

    /// The generated kernel on `s` (which must apply), counting the IP-core operations
    /// it performs by kind: fewer than [`Program::run_counting`]'s where it skips a
    /// periodic tail (`periodic.rs`).
    #[cfg(test)]
    pub(crate) fn run_kernel_counting(&self, s: &mut UntimedState) -> ([u64; 8], [u64; 8]) {
        let (i, p) = self.kernel.as_ref().expect("a generated kernel applies");
        let ops = std::cell::Cell::new([0; 8]);
        let mut cycles = [0u64; 8];
        let ran = match (self.fast, self.arith.intel16()) {
            (Some(f), _) => {
                let alu = Counting { alu: f, ops: &ops };
                crate::unit::generated::run(*i, alu, p, &mut s.v, &mut cycles)
            }
            (None, Some(f)) => {
                let alu = Counting { alu: f, ops: &ops };
                crate::unit::generated::run(*i, alu, p, &mut s.v, &mut cycles)
            }
            (None, None) => false,
        };
        assert!(ran, "the kernel's parameter table fits");
        (cycles, ops.get())
    }

    /// The interpreter from S0 to DONE with `alu`; the cycles per phase.
    fn run_from_s0<A: Alu>(&self, alu: A, s: &mut UntimedState) -> [u64; 8] {
        let mut cycles = [0u64; 8];
        self.exec(alu, &mut s.v, self.state_block[0], &mut cycles);
        cycles
    }

    fn exec<A: Alu>(&self, alu: A, v: &mut [u32; SLOTS], mut b: u32, cycles: &mut [u64; 8]) {
        loop {
            let blk = &self.blocks[b as usize];
            self.insts(alu, v, &blk.pre, cycles);
            let next = match &blk.exit {
                BlockExit::Goto(n) => *n,
                BlockExit::Cond(tests, d) => tests
                    .iter()
                    .find(|(t, _)| eval_test(alu, v, *t))
                    .map_or(*d, |&(_, n)| n),
                BlockExit::Done => {
                    self.insts(alu, v, &blk.post, cycles);
                    return;
                }
            };
            self.insts(alu, v, &blk.post, cycles);
            b = next;
        }
    }

    #[inline(always)]
    fn insts<A: Alu>(&self, alu: A, v: &mut [u32; SLOTS], insts: &[Inst], cycles: &mut [u64; 8]) {
        macro_rules! run {
            ($k:expr, $s:expr, $e:expr) => {
                for &[d, a, b] in &self.args[$s as usize..$e as usize] {
                    v[ix(d)] = alu.op($k, v[ix(a)], v[ix(b)]);
                }
            };
        }
        for inst in insts {
            match *inst {
                Inst::Bin(k, s, e) => match k {
                    OpKind::Add => run!(OpKind::Add, s, e),
                    OpKind::Sub => run!(OpKind::Sub, s, e),
                    OpKind::Mul => run!(OpKind::Mul, s, e),
                    OpKind::Div => run!(OpKind::Div, s, e),
                    OpKind::Sqrt => run!(OpKind::Sqrt, s, e),
                    OpKind::Abs => run!(OpKind::Abs, s, e),
                    OpKind::Lt => run!(OpKind::Lt, s, e),
                    OpKind::Le => run!(OpKind::Le, s, e),
                },
                Inst::Copy(s, e) => {
                    for &[d, a, _] in &self.args[s as usize..e as usize] {
                        v[ix(d)] = v[ix(a)];
                    }
                }
                Inst::Set(s, e) => {
                    for &(d, k) in &self.sets[s as usize..e as usize] {
                        v[ix(d)] = k;
                    }
                }
                Inst::One(op) => self.one(alu, v, op, cycles),
            }
        }
    }

    fn one<A: Alu>(&self, alu: A, v: &mut [u32; SLOTS], op: Op, cycles: &mut [u64; 8]) {
        let ar = &self.arith;
        match op {
            Op::Arith(kind, d, a, b) => v[ix(d)] = alu.op(kind, v[ix(a)], v[ix(b)]),
            Op::Copy(d, a) => v[ix(d)] = v[ix(a)],
            Op::Set(d, k, _) => v[ix(d)] = k,
            Op::Mask(d, m) => v[ix(d)] &= m,
            Op::Inc(d, m, _) => v[ix(d)] = CounterN::next(v[ix(d)], m),
            Op::Rom(d, base, c) => v[ix(d)] = Rom9::read(&v[ix(base)..], v[ix(c)]),
            Op::ChangeK(d, c) => v[ix(d)] = CHANGE_K::q(ar.config().format, v[ix(c)]),
            Op::Wait(counter, target, forced, phase, _) => {
                cycles[phase as usize & 7] += target.wrapping_sub(v[ix(counter)]) as u64 + 1;
                v[ix(counter)] = forced;
            }
            Op::Cycles(p, n) => cycles[p as usize & 7] += n as u64,
            Op::RunChild(ch, phase) => {
                let child = &self.children[ch as usize];
                let mut c = [0u64; 8];
                let at = v[ix(child.layout.state)] as usize;
                child.exec(alu, v, child.state_block[at], &mut c);
                cycles[phase as usize & 7] += c.iter().sum::<u64>() + 1;
            }
            Op::Probe(d, t) => v[ix(d)] = eval_test(alu, v, t) as u32,
        }
    }
}

#[inline(always)]
fn eval_test<A: Alu>(alu: A, v: &[u32; SLOTS], t: SlotTest) -> bool {
    match t {
        SlotTest::Eq(s, k, _) => CMP_EQ::eqs(v[ix(s)], k),
        SlotTest::Gt6(s) => CMP_GT_6::gt(v[ix(s)]),
        SlotTest::Bit0(s) => CMP_EQ::eqs(v[ix(s)] & 1, 1),
        SlotTest::Core(kind, a, b) => alu.op(kind, v[ix(a)], v[ix(b)]) & 1 == 1,
    }
}
