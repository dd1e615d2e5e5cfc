//! The compiler of the untimed program: walks a [`Static`]'s state table from S0 (a
//! child's from every state), propagating what the tables fix, and emits each chain of
//! states without a data-dependent decision as one [`Block`] of slot operations.

use super::machine::{PlanStatus, Static, counter_mask};
use super::program::{
    Block, BlockExit, Inst, Layout, Num, Op, Origin, Program, SLOTS, Slot, SlotTest, subnormal,
};
use super::table::{Next, Operand, Src, StatusExpr};
use crate::arith::Binary32Intel;
use crate::blocks::{CHANGE_K, CMP_EQ, CMP_GT_6, CounterN, Rom9};

/// Sort key grouping independent operations by kind.
fn op_rank(o: &Op) -> u8 {
    match o {
        Op::Copy(..) => 0,
        Op::Arith(kind, ..) => 1 + crate::ip::kind_index(*kind) as u8,
        _ => 9,
    }
}

/// Lowers a block's operations to instructions over `args` and `sets`.
fn lower(ops: &[Op], args: &mut Vec<[Slot; 3]>, sets: &mut Vec<(Slot, u32)>) -> Vec<Inst> {
    let mut out: Vec<Inst> = Vec::new();
    for &o in ops {
        let bin = match o {
            Op::Arith(kind, d, a, b) => Some((kind, [d, a, b])),
            _ => None,
        };
        let end = args.len() as u32;
        match (bin, o, out.last_mut()) {
            (Some((k, t)), _, Some(Inst::Bin(lk, _, e))) if *lk == k && *e == end => {
                args.push(t);
                *e += 1;
            }
            (Some((k, t)), _, _) => {
                args.push(t);
                out.push(Inst::Bin(k, end, end + 1));
            }
            (None, Op::Copy(d, a), Some(Inst::Copy(_, e))) if *e == end => {
                args.push([d, a, a]);
                *e += 1;
            }
            (None, Op::Copy(d, a), _) => {
                args.push([d, a, a]);
                out.push(Inst::Copy(end, end + 1));
            }
            (None, Op::Set(d, k, _), last) => {
                let se = sets.len() as u32;
                sets.push((d, k));
                match last {
                    Some(Inst::Set(_, e)) if *e == se => *e += 1,
                    _ => out.push(Inst::Set(se, se + 1)),
                }
            }
            (None, o, _) => out.push(Inst::One(o)),
        }
    }
    out
}

/// Most states a block unrolls before it jumps to a fresh one.
const MAX_BLOCK_STATES: usize = 2048;

struct Compiler<'a> {
    st: &'a Static,
    /// The compiled children (what a child run reads and writes).
    children: &'a [Program],
    lay: &'a Layout,
    /// Whether START is held high (a child run by its parent).
    started: bool,
    /// The value of each slot where compile-time knowledge fixes it, and whether the
    /// slot still has to be written.
    known: Vec<Option<(u32, bool)>>,
    /// What each known value is (see [`Num`]), where `known` holds one.
    nums: Vec<Num>,
    /// The counters of wait states, whose widths grow with the latencies.
    wait_counters: Vec<bool>,
    /// Slot lists reused from state to state (what an operation reads and writes).
    scratch: (Vec<Slot>, Vec<Slot>),
    dirty: Vec<Slot>,
    temp_base: usize,
    temp_next: usize,
    temp_max: usize,
    blocks: Vec<Block>,
    state_block: Vec<u32>,
    work: Vec<(u16, u32)>,
    probes: &'a [(u16, u16, Slot)],
    cycles: [u64; 8],
}

/// A compiled source: a slot and, if known, its value.
#[derive(Clone, Copy)]
struct SlotVal {
    slot: Slot,
    known: Option<u32>,
}

impl<'a> Compiler<'a> {
    fn fresh_knowledge(&mut self) {
        for k in self.known.iter_mut() {
            *k = None;
        }
        self.dirty.clear();
        self.mark_consts(self.lay.clone(), self.st);
    }

    fn mark_consts(&mut self, lay: Layout, st: &Static) {
        for (i, &c) in st.cfg.constants.iter().enumerate() {
            let slot = lay.consts + i as Slot;
            self.known[slot as usize] = Some((c, false));
            self.nums[slot as usize] = Num::Word {
                subnormal: subnormal(st.arith.config().format, c),
                of: Some(slot),
            };
        }
        for (cl, cs) in lay.children.iter().zip(&st.children) {
            self.mark_consts(cl.clone(), cs);
        }
    }

    fn block_for(&mut self, state: u16) -> u32 {
        let b = self.state_block[state as usize];
        if b != u32::MAX {
            return b;
        }
        let id = self.blocks.len() as u32;
        self.blocks.push(Block {
            ops: vec![],
            split: 0,
            exit: BlockExit::Done,
            pre: vec![],
            post: vec![],
        });
        self.state_block[state as usize] = id;
        self.work.push((state, id));
        id
    }

    fn temp(&mut self) -> Slot {
        let s = self.temp_base + self.temp_next;
        self.temp_next += 1;
        self.temp_max = self.temp_max.max(self.temp_next);
        assert!(s < SLOTS, "design too large for the compiled untimed model");
        s as Slot
    }

    fn format(&self) -> crate::arith::Format {
        self.st.arith.config().format
    }

    fn num(&self, s: Slot) -> Num {
        self.nums[s as usize]
    }

    fn value(&self, s: Slot) -> Option<u32> {
        self.known[s as usize].map(|(v, _)| v)
    }

    fn val(&self, s: Slot) -> SlotVal {
        SlotVal {
            slot: s,
            known: self.value(s),
        }
    }

    /// Records that `dst` holds `v` from here on, written at the block's end.
    fn set_known(&mut self, dst: Slot, v: u32, num: Num) {
        if self.known[dst as usize] == Some((v, false)) {
            return;
        }
        self.nums[dst as usize] = num;
        if !matches!(self.known[dst as usize], Some((_, true))) {
            self.dirty.push(dst);
        }
        self.known[dst as usize] = Some((v, true));
    }

    /// A slot an operation reads from memory: a pending write of it goes first.
    fn need(&mut self, ops: &mut Vec<Op>, s: Slot) -> Slot {
        if let Some((v, true)) = self.known[s as usize] {
            ops.push(Op::Set(s, v, self.nums[s as usize]));
            self.known[s as usize] = Some((v, false));
        }
        s
    }

    /// The annotation of the width mask of the counter in `slot`.
    fn width(&self, slot: Slot) -> Num {
        if self.wait_counters[slot as usize] {
            Num::Count(Some(Origin::Width(slot)))
        } else {
            Num::Design
        }
    }

    fn forget(&mut self, dst: Slot) {
        self.known[dst as usize] = None;
    }

    fn flush(&mut self, ops: &mut Vec<Op>) {
        for s in std::mem::take(&mut self.dirty) {
            if let Some((v, true)) = self.known[s as usize] {
                ops.push(Op::Set(s, v, self.nums[s as usize]));
                self.known[s as usize] = Some((v, false));
            }
        }
    }

    /// A source evaluated as the untimed model does, into `dst` (a fresh temporary when
    /// `None`), in the state `state`.
    fn src(&mut self, ops: &mut Vec<Op>, state: u16, s: Src, dst: Option<Slot>) -> SlotVal {
        let lay = self.lay;
        let st = self.st;
        let op = s.operand(&st.design, &st.cfg.cfg_bits, |sel| st.asserts(state, sel));
        // Sources that are plain slots.
        let plain = match op {
            Operand::Reg(r) => Some(lay.regs + r),
            Operand::Const(k) => Some(lay.consts + k),
            Operand::Input(k) => Some(lay.inputs + k as Slot),
            Operand::Child(ch, r) => Some(lay.children[ch as usize].regs + r),
            Operand::Rom(..) | Operand::ChangeK(_) | Operand::Core(_) => None,
        };
        if let Some(p) = plain {
            return match dst {
                None => self.val(p),
                Some(d) => self.src_copy(ops, d, p),
            };
        }
        let d = match dst {
            Some(d) => d,
            None => self.temp(),
        };
        match op {
            Operand::Rom(axis, cnt) => {
                let c = lay.counters + cnt;
                let base = lay.roms + 9 * axis as Slot;
                match self.value(c) {
                    Some(a) => match Rom9::index(a) {
                        Some(a) => return self.src_copy(ops, d, base + a as Slot),
                        None => self.set_known(d, 0, Num::Design),
                    },
                    None => {
                        ops.push(Op::Rom(d, base, c));
                        self.forget(d);
                    }
                }
            }
            Operand::ChangeK(cnt) => {
                let c = lay.counters + cnt;
                match self.value(c) {
                    Some(k) => {
                        let w = CHANGE_K::q(st.arith.config().format, k);
                        let num = self.num(c).with(Num::Design, self.format(), w);
                        self.set_known(d, w, num);
                    }
                    None => {
                        ops.push(Op::ChangeK(d, c));
                        self.forget(d);
                    }
                }
            }
            Operand::Core(c) => {
                let spec = &st.design.cores[c as usize];
                let a = self.src(ops, state, spec.a, None);
                let b = self.src(ops, state, spec.b, None);
                if let (Some(x), Some(y)) = (a.known, b.known) {
                    let w = st.arith.op(spec.kind, x, y);
                    let num = self.num(a.slot).with(self.num(b.slot), self.format(), w);
                    self.set_known(d, w, num);
                } else {
                    let (a, b) = (self.need(ops, a.slot), self.need(ops, b.slot));
                    ops.push(Op::arith(spec.kind, d, a, b));
                    self.forget(d);
                }
            }
            _ => unreachable!("plain sources are handled above"),
        }
        self.val(d)
    }

    fn src_copy(&mut self, ops: &mut Vec<Op>, d: Slot, p: Slot) -> SlotVal {
        match self.value(p) {
            Some(v) => self.set_known(d, v, self.num(p)),
            None => {
                ops.push(Op::Copy(d, p));
                self.forget(d);
            }
        }
        self.val(d)
    }

    /// The slots a source reads in state `state` (through cores), for the same-state
    /// hazard check.
    fn reads(&self, state: u16, s: Src, out: &mut Vec<Slot>) {
        let lay = self.lay;
        let st = self.st;
        match s.operand(&st.design, &st.cfg.cfg_bits, |sel| st.asserts(state, sel)) {
            Operand::Reg(r) => out.push(lay.regs + r),
            Operand::Core(c) => {
                let spec = &st.design.cores[c as usize];
                self.reads(state, spec.a, out);
                self.reads(state, spec.b, out);
            }
            Operand::Rom(axis, cnt) => {
                out.push(lay.counters + cnt);
                out.extend((0..9).map(|i| lay.roms + 9 * axis as Slot + i));
            }
            Operand::ChangeK(cnt) => out.push(lay.counters + cnt),
            Operand::Input(k) => out.push(lay.inputs + k as Slot),
            Operand::Child(ch, r) => out.push(lay.children[ch as usize].regs + r),
            Operand::Const(_) => {}
        }
    }

    /// A status as a test, or its value when compile-time knowledge fixes it.
    fn test(&mut self, ops: &mut Vec<Op>, state: u16, i: u16) -> Result<SlotTest, bool> {
        let st = self.st;
        let lay = self.lay;
        let known = |this: &Self, s: Slot, t: SlotTest, holds: fn(u32, u32) -> bool, k: u32| {
            this.value(s).map_or(Ok(t), |v| Err(holds(v, k)))
        };
        let expr = st.design.statuses[i as usize].expr;
        // Whether the comparator's constant is the design's or the configuration's.
        let num = match expr {
            StatusExpr::CounterEqNLast(_) => Num::Count(Some(Origin::NLast)),
            StatusExpr::CounterEqLatency(_, kind) => {
                Num::Count(Some(Origin::Latency(crate::ip::kind_index(kind) as u8)))
            }
            _ => Num::Design,
        };
        match expr.resolve(&st.cfg) {
            PlanStatus::CounterEq(c, k) => {
                let s = lay.counters + c;
                known(self, s, SlotTest::Eq(s, k, num), CMP_EQ::eqs, k)
            }
            PlanStatus::CounterGt6(c) => {
                let s = lay.counters + c;
                known(self, s, SlotTest::Gt6(s), |v, _| CMP_GT_6::gt(v), 0)
            }
            PlanStatus::RegIsOne(r) => {
                let s = lay.regs + r;
                known(self, s, SlotTest::Bit0(s), |v, _| CMP_EQ::eqs(v & 1, 1), 0)
            }
            PlanStatus::CoreBit(c) => {
                let spec = &st.design.cores[c as usize];
                let a = self.src(ops, state, spec.a, None);
                let b = self.src(ops, state, spec.b, None);
                match (a.known, b.known) {
                    (Some(x), Some(y)) => Err(st.arith.op(spec.kind, x, y) & 1 == 1),
                    _ => {
                        let (a, b) = (self.need(ops, a.slot), self.need(ops, b.slot));
                        Ok(SlotTest::Core(spec.kind, a, b))
                    }
                }
            }
            PlanStatus::ChildDone(ch) => {
                let s = lay.children[ch as usize].state;
                let done = st.children[ch as usize].design.done_state as u32;
                known(
                    self,
                    s,
                    SlotTest::Eq(s, done, Num::Design),
                    CMP_EQ::eqs,
                    done,
                )
            }
            PlanStatus::Start => Err(self.started),
            PlanStatus::Fixed(b) => Err(b),
        }
    }

    /// The operations of state `s` after its transition is decided (`step_untimed`'s
    /// loads, clears, counter updates and child resets).
    fn state_ops(&mut self, ops: &mut Vec<Op>, s: u16, is_wait: bool) {
        let st = self.st;
        let lay = self.lay;
        let plan = &st.plans[s as usize];
        // Every load reads the values before the edge: when one load writes what another
        // reads, all go through temporaries.
        let dsts: Vec<Slot> = plan.loads.iter().map(|&(r, _)| lay.regs + r).collect();
        let mut hazard = false;
        let (mut r, mut w) = std::mem::take(&mut self.scratch);
        for (j, &(_, src)) in plan.loads.iter().enumerate() {
            r.clear();
            self.reads(s, src, &mut r);
            if dsts
                .iter()
                .enumerate()
                .any(|(i, d)| i != j && r.contains(d))
            {
                hazard = true;
            }
        }
        let mut staged = Vec::new();
        let mark = ops.len();
        for &(r, src) in &plan.loads {
            let dst = lay.regs + r;
            let into = if hazard { self.temp() } else { dst };
            let v = self.src(ops, s, src, Some(into));
            staged.push((dst, v));
        }
        if !hazard {
            // The loads are independent: operations of one kind go together, so that the
            // lowered block runs them as one batch. What writes a temporary or a pending
            // value (read by the loads) goes first.
            let temp_base = self.temp_base as Slot;
            let mut tail = ops.split_off(mark);
            let children = self.children;
            let is_prep = |o: &Op| {
                r.clear();
                w.clear();
                o.slots(children, &mut r, &mut w);
                matches!(o, Op::Set(..)) || w.iter().any(|&d| d >= temp_base)
            };
            let (mut prep, mut fin): (Vec<Op>, Vec<Op>) = tail.drain(..).partition(is_prep);
            fin.sort_by_key(op_rank);
            ops.append(&mut prep);
            ops.append(&mut fin);
        }
        self.scratch = (r, w);
        for (i, &(dst, v)) in staged.iter().enumerate() {
            let r = plan.loads[i].0 as usize;
            let mask = st.design.regs[r].bits;
            let mask = if mask == 32 {
                u32::MAX
            } else {
                (1 << mask) - 1
            };
            match v.known {
                Some(x) => {
                    let num = match self.num(v.slot) {
                        n if x & mask == x => n,
                        n => n.with(Num::Design, self.format(), x & mask),
                    };
                    self.set_known(dst, x & mask, num)
                }
                None => {
                    if v.slot != dst {
                        ops.push(Op::Copy(dst, v.slot));
                    }
                    if mask != u32::MAX {
                        ops.push(Op::Mask(dst, mask));
                    }
                    self.forget(dst);
                }
            }
        }
        for &r in &plan.clears {
            self.set_known(lay.regs + r, 0, Num::Design);
        }
        for &c in &plan.counter_clears {
            self.set_known(lay.counters + c, 0, Num::Design);
        }
        if !is_wait {
            for &c in &plan.incs {
                let slot = lay.counters + c;
                let mask = counter_mask(st.counter_bits[c as usize]);
                match self.value(slot) {
                    Some(v) => {
                        let w = CounterN::next(v, mask);
                        let num = self.num(slot).with(self.width(slot), self.format(), w);
                        self.set_known(slot, w, num);
                    }
                    None => ops.push(Op::Inc(slot, mask, self.width(slot))),
                }
            }
        }
        for (i, cl) in lay.children.iter().enumerate() {
            if !plan.starts.contains(&(i as u8)) {
                self.set_known(cl.state, 0, Num::Design);
            }
        }
        self.temp_next = 0;
    }

    fn build(&mut self, start: u16, id: u32) {
        self.fresh_knowledge();
        self.cycles = [0; 8];
        let st = self.st;
        let lay = self.lay;
        let mut ops = Vec::new();
        let mut cur = start;
        let mut count = 0;
        let (split, exit) = loop {
            if cur == st.design.done_state {
                self.set_known(lay.state, cur as u32, Num::Design);
                break (usize::MAX, BlockExit::Done);
            }
            if count == MAX_BLOCK_STATES {
                let b = self.block_for(cur);
                break (usize::MAX, BlockExit::Goto(b));
            }
            count += 1;
            let spec = &st.design.states[cur as usize];
            let phase = spec.phase as usize;
            for &(ps, status, slot) in self.probes {
                if ps == cur {
                    match self.test(&mut ops, cur, status) {
                        Ok(t) => {
                            ops.push(Op::Probe(slot, t));
                            self.forget(slot);
                        }
                        // The compiler's own decision: structure.
                        Err(v) => self.set_known(slot, v as u32, Num::Design),
                    }
                }
            }
            match &spec.next {
                Next::Go(n) => {
                    self.cycles[phase] += 1;
                    self.state_ops(&mut ops, cur, false);
                    cur = *n;
                }
                Next::Wait { counter, then } => {
                    let slot = lay.counters + counter;
                    let target = st.plans[cur as usize].wait_target;
                    let forced = target & counter_mask(st.counter_bits[*counter as usize]);
                    let forced_num = Num::Count(Some(Origin::Forced(lay.state, cur)));
                    match self.value(slot) {
                        Some(v) => self.cycles[phase] += target.wrapping_sub(v) as u64 + 1,
                        None => {
                            ops.push(Op::Wait(slot, target, forced, phase as u8, cur));
                            self.known[slot as usize] = Some((forced, false));
                            self.nums[slot as usize] = forced_num;
                        }
                    }
                    self.set_known(slot, forced, forced_num);
                    self.state_ops(&mut ops, cur, true);
                    cur = *then;
                }
                Next::WaitChild { child, then } => {
                    let ch = *child as usize;
                    let cl = &lay.children[ch];
                    for (k, &src) in st.design.children[ch].inputs.iter().enumerate() {
                        self.src(&mut ops, cur, src, Some(cl.inputs + k as Slot));
                    }
                    self.temp_next = 0;
                    self.flush(&mut ops);
                    ops.push(Op::RunChild(*child, phase as u8));
                    for s in cl.regs as usize..=cl.state as usize {
                        self.known[s] = None;
                    }
                    self.mark_consts(cl.clone(), &st.children[ch]);
                    let done = st.children[ch].design.done_state as u32;
                    self.known[cl.state as usize] = Some((done, false));
                    self.nums[cl.state as usize] = Num::Design;
                    self.state_ops(&mut ops, cur, false);
                    cur = *then;
                }
                Next::Cond(list, default) => {
                    let mut tests = Vec::new();
                    let mut fallback = *default;
                    for &(status, to) in list {
                        match self.test(&mut ops, cur, status) {
                            Ok(t) => tests.push((t, to)),
                            Err(false) => {}
                            Err(true) => {
                                fallback = to;
                                break;
                            }
                        }
                    }
                    self.temp_next = 0;
                    self.cycles[phase] += 1;
                    if tests.is_empty() {
                        self.state_ops(&mut ops, cur, false);
                        cur = fallback;
                        continue;
                    }
                    // Pending writes go before the decision, which reads memory.
                    self.flush(&mut ops);
                    let split = ops.len();
                    self.state_ops(&mut ops, cur, false);
                    let tests = tests
                        .into_iter()
                        .map(|(t, to)| (t, self.block_for(to)))
                        .collect();
                    let d = self.block_for(fallback);
                    break (split, BlockExit::Cond(tests, d));
                }
                Next::Halt => {
                    self.cycles[phase] += 1;
                    self.state_ops(&mut ops, cur, false);
                    let b = self.block_for(cur);
                    break (usize::MAX, BlockExit::Goto(b));
                }
            }
        };
        self.flush(&mut ops);
        for (p, &c) in self.cycles.iter().enumerate() {
            if c > 0 {
                ops.push(Op::Cycles(p as u8, c as u32));
            }
        }
        let split = split.min(ops.len());
        self.blocks[id as usize] = Block {
            ops,
            split,
            exit,
            pre: vec![],
            post: vec![],
        };
    }
}

impl Program {
    /// Compiles a machine's design under its configuration. `probes` are (state, status)
    /// pairs: each time the model enters the state, the status's value (as 0 or 1) is
    /// recorded, readable with [`Program::probe`].
    pub fn new(st: &Static, probes: &[(u16, u16)]) -> Self {
        let mut next = 0;
        let layout = Layout::of(st, 0, &mut next);
        let probe_slots: Vec<Slot> = probes
            .iter()
            .map(|_| {
                next += 1;
                (next - 1) as Slot
            })
            .collect();
        let mut temp_base = next;
        let prog = Self::compile(st, &layout, false, probes, &probe_slots, &mut temp_base);
        let mut init = Vec::new();
        fn consts(st: &Static, lay: &Layout, init: &mut Vec<(Slot, u32)>) {
            for (i, &c) in st.cfg.constants.iter().enumerate() {
                init.push((lay.consts + i as Slot, c));
            }
            for (cs, cl) in st.children.iter().zip(&lay.children) {
                consts(cs, cl, init);
            }
        }
        consts(st, &layout, &mut init);
        let mut prog = Self { init, ..prog };
        // One key chooses both generated kernels: the structure's hash and the lifted
        // numbers (`kernel_gen::shape`).
        if let Some(sh) = crate::unit::kernel_gen::shape(&prog) {
            prog.key = Some(sh.hash);
            let words = prog.init.iter().map(|w| w.1);
            prog.lifted = Some(words.chain(sh.params.iter().copied()).collect());
            prog.kernel = crate::unit::kernel_gen::kernel_of(&prog, &sh)
                .map(|i| (i, sh.params.into_boxed_slice()));
        }
        prog
    }

    fn compile(
        st: &Static,
        lay: &Layout,
        started: bool,
        probes: &[(u16, u16)],
        probe_slots: &[Slot],
        temp_base: &mut usize,
    ) -> Self {
        let children: Vec<Program> = st
            .children
            .iter()
            .zip(&lay.children)
            .map(|(cs, cl)| Self::compile(cs, cl, true, &[], &[], temp_base))
            .collect();
        let probes: Vec<(u16, u16, Slot)> = probes
            .iter()
            .zip(probe_slots)
            .map(|(&(s, t), &slot)| (s, t, slot))
            .collect();
        let n = st.design.states.len();
        let mut wait_counters = vec![false; SLOTS];
        for spec in &st.design.states {
            if let Next::Wait { counter, .. } = spec.next {
                wait_counters[(lay.counters + counter) as usize] = true;
            }
        }
        let mut c = Compiler {
            st,
            children: &children,
            lay,
            started,
            known: vec![None; SLOTS],
            nums: vec![Num::Design; SLOTS],
            wait_counters,
            scratch: (Vec::new(), Vec::new()),
            dirty: Vec::new(),
            temp_base: *temp_base,
            temp_next: 0,
            temp_max: 0,
            blocks: Vec::new(),
            state_block: vec![u32::MAX; n],
            work: Vec::new(),
            probes: &probes,
            cycles: [0; 8],
        };
        // A parent enters its children in whatever state they are in: every state of a
        // child starts a block; a top-level machine starts in S0.
        if started {
            for s in 0..n as u16 {
                c.block_for(s);
            }
        } else {
            c.block_for(0);
        }
        while let Some((s, id)) = c.work.pop() {
            c.build(s, id);
        }
        *temp_base += c.temp_max;
        let (mut args, mut sets) = (Vec::new(), Vec::new());
        let mut blocks = c.blocks;
        for b in &mut blocks {
            b.pre = lower(&b.ops[..b.split], &mut args, &mut sets);
            b.post = lower(&b.ops[b.split..], &mut args, &mut sets);
        }
        Self {
            arith: st.arith,
            fast: Binary32Intel::of(&st.arith),
            args,
            sets,
            blocks,
            state_block: c.state_block,
            children,
            layout: lay.clone(),
            init: Vec::new(),
            probes: probe_slots.to_vec(),
            kernel: None,
            key: None,
            lifted: None,
        }
    }
}
