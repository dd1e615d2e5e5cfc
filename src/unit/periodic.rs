//! The periodic tail of a loop, skipped exactly: a fast path of the generated kernel.
//!
//! Inverse power iteration in a narrow format often reaches a fixed point (or a short
//! cycle) that the stop rule never accepts: the estimate no longer changes, its residual
//! stays above delta, and the unit runs on to N_MAX. With bfloat16 on a real frame, about
//! four fifths of all iterations are spent so. The unit's behaviour in a loop block is a
//! function of the slots the block reads before writing them; those it never writes are
//! the same in every pass. So when the slots it does write (its *carried* slots) repeat,
//! every later pass repeats, and only the iteration counter moves on. [`Periodic`] finds
//! the period (Brent's cycle detection, one comparison of the carried slots per pass) and
//! advances the counter and the cycle counts by whole periods, as long as at least one
//! pass is left before the counter's exit, which then runs as the unit runs it. The bits,
//! the counters and the cycles per phase are those of running every pass.
//!
//! [`carried`] decides from the compiled program whether a block qualifies: it loops to
//! itself, and its counter (the slot of its exit's equality test) is only incremented and
//! tested. The interpreter ([`Program::run_interpreted`](super::engine::Program::run_interpreted))
//! runs every pass; the tests of `kernel_gen` compare the two.

use super::engine::{Block, BlockExit, Op, Program, SLOTS, Slot, SlotTest};

/// A loop block's skip: the carried slots (without the counter), the counter, the
/// parameters of its exit test and increment.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct LoopShape {
    /// Slots read before written in a pass and written in the pass, the counter excepted.
    pub(crate) carried: Vec<usize>,
    /// The iteration counter's slot.
    pub(crate) counter: usize,
    /// The value at which the counter's test leaves the loop.
    pub(crate) target: u32,
    /// The counter's mask (its increment wraps there).
    pub(crate) mask: u32,
}

fn ix(s: Slot) -> usize {
    s as usize & (SLOTS - 1)
}

/// The slots `o` of `prog` reads and writes (a child's: all it may read and write), as
/// slot indices.
fn op_slots(o: Op, prog: &Program, r: &mut Vec<usize>, w: &mut Vec<usize>) {
    let (mut rs, mut ws) = (Vec::new(), Vec::new());
    o.slots(&prog.children, &mut rs, &mut ws);
    r.extend(rs.into_iter().map(ix));
    w.extend(ws.into_iter().map(ix));
}

/// The slots `t` reads, as slot indices.
fn test_reads(t: SlotTest, r: &mut Vec<usize>) {
    let mut rs = Vec::new();
    t.reads(&mut rs);
    r.extend(rs.into_iter().map(ix));
}

/// The skip of block `bi` of `prog`, or `None` when it does not loop to itself or its
/// counter does more than count.
pub(crate) fn carried(prog: &Program, bi: usize) -> Option<LoopShape> {
    let blk: &Block = prog.blocks.get(bi)?;
    let BlockExit::Cond(tests, default) = &blk.exit else {
        return None;
    };
    let me = u32::try_from(bi).ok()?;
    if *default != me && !tests.iter().any(|&(_, n)| n == me) {
        return None;
    }
    // The counter: the one equality test that leaves the loop.
    let mut counters = tests.iter().filter_map(|&(t, n)| match t {
        SlotTest::Eq(s, k, _) if n != me => Some((ix(s), k)),
        _ => None,
    });
    let (counter, target) = counters.next()?;
    if counters.next().is_some() {
        return None;
    }
    // Walk the pass in the order it runs: the operations before the exit, the tests,
    // the operations after. A slot read before any write in the pass is live in.
    let mut live_in = Vec::new();
    let mut written = vec![false; SLOTS];
    let mut may_write = Vec::new();
    let mut mask = None;
    let mut counter_uses = 0;
    let mut visit = |o: Option<Op>, t: Option<SlotTest>, written: &mut Vec<bool>| -> bool {
        let (mut r, mut w) = (Vec::new(), Vec::new());
        if let Some(o) = o {
            if let Op::Inc(d, m, _) = o
                && ix(d) == counter
            {
                if mask.replace(m).is_some() {
                    return false;
                }
                written[counter] = true;
                return true;
            }
            op_slots(o, prog, &mut r, &mut w);
        }
        if let Some(t) = t {
            if let SlotTest::Eq(s, ..) = t
                && ix(s) == counter
            {
                counter_uses += 1;
                return true;
            }
            test_reads(t, &mut r);
        }
        if r.contains(&counter) || w.contains(&counter) {
            return false;
        }
        live_in.extend(r.into_iter().filter(|&s| !written[s]));
        // A child's writes are only possible ones: they kill nothing.
        if !matches!(o, Some(Op::RunChild(..))) {
            for &s in &w {
                written[s] = true;
            }
        }
        may_write.extend(w);
        true
    };
    for &o in &blk.ops[..blk.split] {
        if !visit(Some(o), None, &mut written) {
            return None;
        }
    }
    for &(t, _) in tests {
        if !visit(None, Some(t), &mut written) {
            return None;
        }
    }
    for &o in &blk.ops[blk.split..] {
        if !visit(Some(o), None, &mut written) {
            return None;
        }
    }
    let mask = mask?;
    if counter_uses != 1 {
        return None;
    }
    let mut carried: Vec<usize> = live_in
        .into_iter()
        .filter(|s| may_write.contains(s))
        .collect();
    carried.sort_unstable();
    carried.dedup();
    Some(LoopShape {
        carried,
        counter,
        target,
        mask,
    })
}

/// Brent's cycle detection over a loop block's carried slots, visited at the start of
/// every pass.
pub(crate) struct Periodic<const N: usize> {
    /// The carried slots at the last save, and the cycles then.
    saved: [u32; N],
    saved_cycles: [u64; 8],
    /// Passes since the save, and the pass count at which the next save is due.
    since: u32,
    power: u32,
    started: bool,
    /// A period was found (and skipped): nothing more to do.
    done: bool,
}

impl<const N: usize> Periodic<N> {
    #[inline(always)]
    pub(crate) fn new() -> Self {
        Self {
            saved: [0; N],
            saved_cycles: [0; 8],
            since: 0,
            power: 1,
            started: false,
            done: false,
        }
    }

    /// At the start of a pass: once the carried slots repeat, advances `v[counter]`
    /// (incremented with `mask` each pass, leaving at `target`) and `c` by as many
    /// whole periods as leave at least one pass to run.
    #[inline(always)]
    pub(crate) fn visit(
        &mut self,
        v: &mut [u32; SLOTS],
        c: &mut [u64; 8],
        slots: &[usize; N],
        counter: usize,
        target: u32,
        mask: u32,
    ) {
        if self.done {
            return;
        }
        let at = |i: usize| v[slots[i] & (SLOTS - 1)];
        if self.started {
            self.since += 1;
            // Slot by slot, so that a pass that moves its first slot costs one compare.
            if (0..N).all(|i| at(i) == self.saved[i]) {
                self.done = true;
                let period = self.since;
                // Passes until the counter's test leaves: one less than that is safe
                // whether the test comes before or after the increment.
                let left = target.wrapping_sub(v[counter]) & mask;
                let periods = left.saturating_sub(1) / period;
                if periods > 0 {
                    let n = periods * period;
                    v[counter] = v[counter].wrapping_add(n) & mask;
                    for (c, s) in c.iter_mut().zip(self.saved_cycles) {
                        *c += u64::from(periods) * (*c - s);
                    }
                }
                return;
            }
            if self.since < self.power {
                return;
            }
            self.power *= 2;
        }
        self.started = true;
        self.saved = std::array::from_fn(at);
        self.saved_cycles = *c;
        self.since = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arith::Format;
    use crate::generate::SplitMix64;
    use crate::unit::{Config, Hardware, SigmaMode};

    /// Planes 2.5..3.5 m away with the time-of-flight camera's spacing (about 5 mm): in
    /// bfloat16 the ROM words lose the neighbourhood, and many iterations stall on a
    /// fixed point or a short cycle until N_MAX.
    fn far_planes(n: usize, rng: &mut SplitMix64) -> Vec<[[f32; 3]; 9]> {
        (0..n)
            .map(|_| {
                let c = [
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(2.5, 3.5),
                ];
                let (gx, gy) = (rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
                let s = rng.range(0.004, 0.006);
                std::array::from_fn(|i| {
                    let (r, col) = ((i / 3) as f64 - 1.0, (i % 3) as f64 - 1.0);
                    let (x, y) = (c[0] + s * col, c[1] + s * r);
                    [
                        x as f32,
                        y as f32,
                        (c[2] + gx * s * col + gy * s * r) as f32,
                    ]
                })
            })
            .collect()
    }

    /// The kernel skips whole periods of stalled iterations, and still ends with every
    /// slot, counter and per-phase cycle count of the interpreter, which runs every pass.
    #[test]
    fn skipped_periods_leave_the_interpreters_bits_and_cycles() {
        let mut cfg = Config::default();
        cfg.arith.format = Format::Bfloat16;
        cfg.params.sigma_mode = SigmaMode::Trace;
        cfg.params.sigma = -0.017;
        cfg.params.d_thr = 0.05;
        let hw = Hardware::new(&cfg).unwrap();
        let prog = &hw.prog;
        assert!(prog.uses_generated_kernel());
        let mut rng = SplitMix64(3);
        let (mut ops_kernel, mut ops_interp, mut stalled) = (0u64, 0u64, 0);
        for pts in far_planes(300, &mut rng) {
            let roms = hw.rom_words(&pts);
            let (mut g, mut i) = (prog.new_state(), prog.new_state());
            prog.set_roms(&mut g, &roms);
            prog.set_roms(&mut i, &roms);
            let (cg, og) = prog.run_kernel_counting(&mut g);
            let (ci, oi) = prog.run_counting(&mut i);
            assert_eq!(cg, ci, "cycles per phase on {pts:?}");
            assert!(g.words() == i.words(), "slots differ on {pts:?}");
            ops_kernel += og.iter().sum::<u64>();
            ops_interp += oi.iter().sum::<u64>();
            stalled += usize::from(og != oi);
        }
        // Most of these neighbourhoods stall; the skip must have saved most of the work.
        // About one in nine of these neighbourhoods stalls, and those take about half of
        // all operations; the skip must have saved most of their work.
        assert!(stalled >= 20, "only {stalled} of 300 runs skipped a period");
        assert!(
            ops_kernel * 3 < ops_interp * 2,
            "kernel {ops_kernel} operations, interpreter {ops_interp}"
        );
    }

    /// The thesis program's iteration block is its one loop that qualifies, with counter
    /// N_CNT, the iteration count, as its counter.
    #[test]
    fn the_iteration_block_counts_with_n() {
        let hw = Hardware::new(&Config::default()).unwrap();
        let prog = &hw.prog;
        let loops: Vec<LoopShape> = (0..prog.blocks.len())
            .filter_map(|b| carried(prog, b))
            .collect();
        assert_eq!(loops.len(), 1, "{loops:?}");
        let n = hw
            .statics()
            .design
            .counter_id("N_CNT")
            .expect("the unit has counter N_CNT");
        let mut s = prog.new_state();
        s.words_mut()[loops[0].counter] = 77;
        assert_eq!(prog.counter(&s, n), 77, "the loop's counter is N_CNT");
        // N_MAX = 256 on an 8-bit counter: the exit test's value wraps to 255 or 0.
        assert_eq!(loops[0].mask, 0xFF);
        assert!(!loops[0].carried.contains(&loops[0].counter));
    }

    /// Brent's detection on a sequence that enters a cycle of period 3 after 5 passes:
    /// the counter moves on by whole periods and leaves at least one pass.
    #[test]
    fn a_period_is_skipped_whole() {
        const SLOT: usize = 0;
        const COUNTER: usize = 1;
        let mut v = [0u32; SLOTS];
        let mut c = [0u64; 8];
        let mut p = Periodic::<1>::new();
        let seq = |n: u32| if n < 5 { 100 + n } else { (n - 5) % 3 };
        let mut passes = 0;
        while v[COUNTER] != 200 {
            v[SLOT] = seq(v[COUNTER]);
            let before = v[COUNTER];
            p.visit(&mut v, &mut c, &[SLOT], COUNTER, 200, 0xFF);
            if v[COUNTER] != before {
                // The skip lands on the same point of the cycle, one whole period on.
                assert_eq!((v[COUNTER] - before) % 3, 0);
                assert!(v[COUNTER] < 200);
            }
            c[0] += 7;
            v[COUNTER] = (v[COUNTER] + 1) & 0xFF;
            passes += 1;
        }
        assert!(passes < 30, "{passes} passes run");
        assert_eq!(c[0], 7 * 200, "every pass's cycles are counted");
    }
}
