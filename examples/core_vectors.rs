//! Writes the vectors with which `hdl/tb/tb_fp_cores.vhd` checks the behavioural models of
//! the Intel floating-point cores (`hdl/cores/`) against the crate's arithmetic.
//!
//! ```text
//! cargo run --release --example core_vectors -- DIR [COUNT]
//! ```
//!
//! For every operation of [`OpKind::ALL`] it writes two files into `DIR`:
//!
//! - `fp_<op>.txt`: `COUNT` lines (default 100,000) `a b expected` in hex, the expected
//!   word computed by [`Arith::op`] in the thesis's configuration ([`Arith::default`]:
//!   binary32, round to nearest even, Intel conditioning). A comparator's expected word
//!   is 0 or 1; `b` is 0 for the one-operand cores. The first lines are directed: every
//!   pair of a table of special values of both signs and the pairs that pin down the
//!   choices of `docs/arithmetic.md`; the rest are drawn edge-biased, the way Berkeley
//!   TestFloat and FloPoCo's test benches draw them (and as `tests/arith_crosscheck.rs`
//!   does): ties, cancellation, exponent differences 0 and 1, results around 2^-126 and
//!   the overflow threshold, subnormals, zeros, infinities and NaNs, plus uniform bits.
//! - `fp_<op>.cycles.txt`: `CYCLES` lines `rst en a b q`, one per clock cycle, for a core
//!   with the thesis's latency: `rst` 1 pulses `areset` before the cycle's rising edge, 2
//!   holds it across the edge, 0 leaves it low; `q` is [`IpCore::q`] after the edge.
//!
//! The operands come from [`normal_rtl::generate::operands`] with a fixed seed, so the
//! files are the same on every run. A summary of what the drawn vectors cover is printed
//! on standard error.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use normal_rtl::arith::{Arith, ArithConfig, Conditioning, OpKind};
use normal_rtl::generate::SplitMix64;
use normal_rtl::generate::operands::{
    SPECIALS, cmp_pair, exact_sum, is_midpoint, is_near_midpoint, normal, pair,
};
use normal_rtl::ip::{IpCore, thesis_latency};
use normal_rtl::vhdl::core_entity;

/// Operand pairs per operation unless the command line says otherwise.
const DEFAULT_COUNT: usize = 100_000;
/// Cycles of the cycle-level check per core.
const CYCLES: usize = 400;
/// The seed of every stream the vectors are drawn from.
const SEED: u64 = 0x00C0_FFEE_0013;

const SIGN: u32 = 0x8000_0000;
const MIN_NORMAL: u32 = 0x0080_0000;

fn unary(kind: OpKind) -> bool {
    matches!(kind, OpKind::Sqrt | OpKind::Abs)
}

// ---------------------------------------------------------------------------------------
// Directed operands.

/// Pairs that pin down each choice of `docs/arithmetic.md` (also asserted, with their
/// expected results, by `tests/arith_choices.rs`).
fn choices(kind: OpKind) -> Vec<(u32, u32)> {
    let mut v = vec![
        // Zeros of both signs, each against each.
        (0x0000_0000, 0x0000_0000),
        (0x0000_0000, 0x8000_0000),
        (0x8000_0000, 0x0000_0000),
        (0x8000_0000, 0x8000_0000),
        // Subnormal operands read as zeros of their sign.
        (0x8000_0001, 0x0000_0000),
        (0x807F_FFFF, 0x8000_0000),
        (0x0000_0001, 0x0000_0002),
        (0x8000_0001, 0x0000_0001),
        (0x3F80_0000, 0x007F_FFFF),
        (0x007F_FFFF, 0x3F80_0000),
        // Infinity against a subnormal (a zero once flushed) and against zeros.
        (0x7F80_0000, 0x0000_0001),
        (0xFF80_0000, 0x8040_0000),
        (0x0000_0001, 0x7F80_0000),
        (0x7F80_0000, 0x8000_0000),
        (0x7F80_0000, 0xFF80_0000),
        (0x7F80_0000, 0x7F80_0000),
        // NaN operands of several payloads and both signs, and 1.
        (0x7FC0_0000, 0x3F80_0000),
        (0xFFC0_0001, 0x3F80_0000),
        (0x3F80_0000, 0x7F80_0001),
        (0xFF80_0001, 0xFFFF_FFFF),
        (0x7FBF_FFFF, 0x7F80_0000),
    ];
    v.extend(match kind {
        OpKind::Add | OpKind::Sub => {
            let s = if kind == OpKind::Sub { SIGN } else { 0 };
            vec![
                // Exact zero sums: +0, however the operands are signed.
                (0x3F80_0000, 0xBF80_0000 ^ s),
                (0xBF80_0000, 0x3F80_0000 ^ s),
                // Subnormal sums flush to a zero of the sum's sign.
                (0x0080_0001, 0x8080_0000 ^ s),
                (0x8080_0001, 0x0080_0000 ^ s),
                // Smallest normal sums are kept.
                (0x0100_0000, 0x8080_0000 ^ s),
                (0x0040_0000, 0x0080_0000 ^ s),
                // Overflow: a tie above the largest normal, and less than half an ulp.
                (0x7F7F_FFFF, 0x7300_0000 ^ s),
                (0x7F7F_FFFF, 0x72FF_FFFF ^ s),
                (0xFF7F_FFFF, 0xFF7F_FFFF ^ s),
            ]
        }
        OpKind::Mul => vec![
            // (1 - 2^-24) * 2^-126: the tie 2^-126 - 2^-150 rounds to the even 2^-126.
            (0x3F7F_FFFF, 0x0080_0000),
            (0xBF7F_FFFF, 0x0080_0000),
            // Just below 2^-126, by less than 2^-150 (so rounding to 2^-126) but more
            // than 2^-151; and by 2^-172.
            (0x3F7F_F448, 0x0080_05DC),
            (0x3F7F_FFFE, 0x0080_0001),
            // (1 - 2^-23) * 2^-126 = 2^-126 - 2^-149: a subnormal, flushed.
            (0x3F7F_FFFE, 0x0080_0000),
            (0x3F7F_FFFE, 0x8080_0000),
            // (1 - 3 * 2^-24) * 2^-126: a tie between subnormals, flushed.
            (0x3F7F_FFFD, 0x0080_0000),
            // 2^-126 * 0.5: a subnormal of either sign.
            (0x0080_0000, 0x3F00_0000),
            (0x8080_0000, 0x3F00_0000),
            // Overflow to infinity.
            (0x7F7F_FFFF, 0x4000_0000),
            (0xFF7F_FFFF, 0x3F80_0001),
            // Far below the smallest subnormal.
            (0x0080_0000, 0x0080_0000),
            (0x8080_0000, 0x0080_0000),
        ],
        OpKind::Div => vec![
            // (2^-125 - 2^-149) / 2 = 2^-126 - 2^-150: rounds to the even 2^-126.
            (0x00FF_FFFF, 0x4000_0000),
            (0x80FF_FFFF, 0x4000_0000),
            // 2^-126 / (1 + 2^-23): just below 2^-126 - 2^-149 + 2^-150, flushed.
            (0x0080_0000, 0x3F80_0001),
            (0x0080_0000, 0xBF80_0001),
            // 2^-126 / 2: a subnormal, flushed, of either sign.
            (0x0080_0000, 0x4000_0000),
            (0x0080_0000, 0xC000_0000),
            // Zero and subnormal divisors.
            (0x3F80_0000, 0x0000_0001),
            (0xBF80_0000, 0x0000_0000),
            (0x0000_0000, 0x0000_0000),
            (0x0000_0001, 0x8000_0001),
            // Overflow to infinity.
            (0x7F7F_FFFF, 0x3F00_0000),
            (0x7F00_0000, 0x0080_0000),
        ],
        OpKind::Sqrt => vec![
            (0x8000_0000, 0),
            (0x8000_0001, 0),
            (0x0000_0001, 0),
            (0xBF80_0000, 0),
            (0x8080_0000, 0),
            (0xFF80_0000, 0),
            (0x7F80_0000, 0),
            (0x4080_0000, 0),
            (0x0080_0000, 0),
            (0x7F7F_FFFF, 0),
        ],
        OpKind::Abs => vec![
            (0xFFC0_0001, 0),
            (0xFF80_0001, 0),
            (0xFFFF_FFFF, 0),
            (0x7FA0_0000, 0),
            (0x7F80_0001, 0),
            (0xFF80_0000, 0),
            (0x8000_0001, 0),
            (0x807F_FFFF, 0),
            (0x8080_0000, 0),
        ],
        OpKind::Lt | OpKind::Le => vec![
            (0x3F80_0000, 0x3F80_0000),
            (0x3F80_0000, 0x3F80_0001),
            (0x3F80_0001, 0x3F80_0000),
            (0xBF80_0000, 0x3F80_0000),
            (0x3F80_0000, 0xBF80_0000),
            (0x0080_0000, 0x007F_FFFF),
            (0x807F_FFFF, 0x0080_0000),
            (0xFF80_0000, 0x7F80_0000),
            (0x7F80_0000, 0x7F80_0000),
            (0x7FC0_0000, 0x7FC0_0000),
        ],
    });
    if unary(kind) {
        for p in &mut v {
            p.1 = 0;
        }
        v.sort_unstable();
        v.dedup();
    }
    v
}

/// The directed pairs: the choices, then every pair of special values.
fn directed(kind: OpKind) -> Vec<(u32, u32)> {
    let mut v = choices(kind);
    let signed: Vec<u32> = SPECIALS.iter().flat_map(|&m| [m, m | SIGN]).collect();
    if unary(kind) {
        v.extend(signed.iter().map(|&a| (a, 0)));
    } else {
        for &a in &signed {
            v.extend(signed.iter().map(|&b| (a, b)));
        }
    }
    v
}

// ---------------------------------------------------------------------------------------
// Coverage.

/// What the vectors of one operation exercise, counted from the IEEE result (no flushing)
/// and the Intel one.
#[derive(Default)]
struct Coverage {
    ties: u64,
    near_ties: u64,
    flushed: u64,
    up_to_min_normal: u64,
    overflows: u64,
    nans: u64,
    subnormal_operands: u64,
}

impl Coverage {
    fn note(&mut self, kind: OpKind, ieee: &Arith, a: u32, b: u32, r: u32) {
        let sub = |v: u32| v & 0x7F80_0000 == 0 && v & 0x7F_FFFF != 0;
        self.subnormal_operands += u64::from(sub(a) || (!unary(kind) && sub(b)));
        if matches!(kind, OpKind::Abs | OpKind::Lt | OpKind::Le) {
            return;
        }
        // The IEEE operation on the flushed operands.
        let flush = |v: u32| if sub(v) { v & SIGN } else { v };
        let (fa, fb) = (flush(a), flush(b));
        let raw = ieee.op(kind, fa, fb);
        self.flushed += u64::from(sub(raw));
        self.nans += u64::from(r & 0x7FFF_FFFF > 0x7F80_0000);
        // Finite operands, an infinite result, and no division by zero.
        let finite = |v: u32| v & 0x7F80_0000 != 0x7F80_0000;
        let by_zero = kind == OpKind::Div && fb & !SIGN == 0;
        self.overflows +=
            u64::from(finite(fa) && finite(fb) && !by_zero && r & !SIGN == 0x7F80_0000);
        let (x, y) = (f64::from(f32::from_bits(fa)), f64::from(f32::from_bits(fb)));
        let exact = match kind {
            OpKind::Add => exact_sum(x, y),
            OpKind::Sub => exact_sum(x, -y),
            OpKind::Mul => Some(x * y),
            _ => None,
        };
        if let Some(e) = exact {
            self.ties += u64::from(is_midpoint(e));
            self.up_to_min_normal +=
                u64::from(r & !SIGN == MIN_NORMAL && e.abs() < 2f64.powi(-126));
        }
        match kind {
            OpKind::Div => self.near_ties += u64::from(is_near_midpoint(x / y)),
            OpKind::Sqrt => self.near_ties += u64::from(is_near_midpoint(x.sqrt())),
            _ => {}
        }
        if kind == OpKind::Div && r & !SIGN == MIN_NORMAL {
            // The binary64 quotient is within 2^-53 relative of the exact one, far less
            // than the distance from 2^-126 of any quotient that is not 2^-126 itself.
            self.up_to_min_normal += u64::from((x / y).abs() < 2f64.powi(-126));
        }
    }
}

// ---------------------------------------------------------------------------------------
// Output.

fn write_vectors(dir: &Path, kind: OpKind, count: usize, arith: &Arith) -> std::io::Result<()> {
    let ieee = Arith::new(ArithConfig {
        conditioning: Conditioning::IEEE,
        ..ArithConfig::default()
    })
    .expect("the IEEE conditioning is valid");
    let mut rng = SplitMix64::with_stream(SEED, kind as u64);
    let mut pairs = directed(kind);
    pairs.truncate(count);
    while pairs.len() < count {
        let (a, b) = pair(kind, &mut rng);
        pairs.push((a, if unary(kind) { 0 } else { b }));
    }
    let path = dir.join(format!("{}.txt", core_entity(kind)));
    let mut w = BufWriter::new(File::create(&path)?);
    let mut cov = Coverage::default();
    for &(a, b) in &pairs {
        let r = arith.op(kind, a, b);
        cov.note(kind, &ieee, a, b, r);
        writeln!(w, "{a:08x} {b:08x} {r:08x}")?;
    }
    w.flush()?;
    eprintln!(
        "core_vectors: {} {} pairs: {} ties, {} near ties, {} subnormal operands, \
         {} results flushed, {} rounded up to 2^-126, {} overflows, {} NaN results",
        core_entity(kind),
        pairs.len(),
        cov.ties,
        cov.near_ties,
        cov.subnormal_operands,
        cov.flushed,
        cov.up_to_min_normal,
        cov.overflows,
        cov.nans
    );
    Ok(())
}

/// A cycle sequence: the pipeline filled from reset with fewer than `latency` enabled
/// edges, then random enables and resets, with operands whose results differ.
fn write_cycles(dir: &Path, kind: OpKind, arith: &Arith) -> std::io::Result<()> {
    let latency = thesis_latency(kind);
    let mut core = IpCore::new(kind, latency);
    let mut rng = SplitMix64::with_stream(SEED, 0x100 + kind as u64);
    let path = dir.join(format!("{}.cycles.txt", core_entity(kind)));
    let mut w = BufWriter::new(File::create(&path)?);
    for cycle in 0..CYCLES {
        let (rst, en) = match cycle {
            // Power-up reset, then a run of enabled edges longer than the latency.
            0 => (1, true),
            1..=20 => (0, true),
            // A reset while the pipeline is full, then edges with the enable off.
            21 => (1, true),
            22..=24 => (0, false),
            _ => {
                let rst = match rng.below(32) {
                    0 => 1,
                    1 => 2,
                    _ => 0,
                };
                (rst, rng.below(4) != 0)
            }
        };
        let (a, b) = match kind {
            OpKind::Lt | OpKind::Le => cmp_pair(&mut rng),
            _ => (normal(&mut rng, 100, 150), normal(&mut rng, 100, 150)),
        };
        let b = if unary(kind) { 0 } else { b };
        match rst {
            1 => {
                core.areset();
                core.clock(arith, en, a, b);
            }
            // areset high across the edge: the stages stay cleared whatever `en` is.
            2 => core.areset(),
            _ => core.clock(arith, en, a, b),
        }
        writeln!(w, "{rst} {} {a:08x} {b:08x} {:08x}", u8::from(en), core.q())?;
    }
    w.flush()
}

fn main() -> std::io::Result<()> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| {
        eprintln!("usage: core_vectors DIR [COUNT]");
        std::process::exit(2)
    }));
    let count = match args.next() {
        Some(s) => s.parse().unwrap_or_else(|_| {
            eprintln!("core_vectors: COUNT must be a number, not {s:?}");
            std::process::exit(2)
        }),
        None => DEFAULT_COUNT,
    };
    std::fs::create_dir_all(&dir)?;
    let arith = Arith::default();
    for kind in OpKind::ALL {
        write_vectors(&dir, kind, count, &arith)?;
        write_cycles(&dir, kind, &arith)?;
    }
    Ok(())
}
