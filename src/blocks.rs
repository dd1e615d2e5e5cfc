//! The basic blocks of thesis 4.3.1 that the unit is built from, one Rust type per block
//! kind, and [`BlockKind`], the one list of them: the design tables name its kinds
//! (`StatusExpr::block`), the machine evaluates
//! these types, and the VHDL emitter instantiates the entities each kind lists from the
//! library file it names.
//!
//! Clocking discipline (the same for every block and for the whole unit): a block's
//! outputs (`q`, comparator results, mux outputs) are functions of its current state and
//! inputs only; its `clock` method is the rising clock edge and is the only place its state
//! changes. A simulator first settles all combinational values from the current state,
//! then clocks every block once with those settled inputs, so no block ever sees another
//! block's next state within the same cycle.
#![allow(non_camel_case_types)]

use crate::arith::Format;

/// `RegN` (4.3.1.1): an N-bit register with synchronous reset `Rst` (priority) and load `Ld`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RegN {
    q: u32,
    mask: u32,
}

impl RegN {
    /// A cleared register of `bits` bits (1..=32).
    pub fn new(bits: u32) -> Self {
        assert!((1..=32).contains(&bits), "RegN width {bits} out of 1..=32");
        let mask = if bits == 32 {
            u32::MAX
        } else {
            (1 << bits) - 1
        };
        Self { q: 0, mask }
    }
    /// The stored word.
    #[inline]
    pub fn q(&self) -> u32 {
        self.q
    }
    /// The width in bits.
    pub fn bits(&self) -> u32 {
        self.mask.count_ones()
    }
    /// Rising edge: `Rst` clears, otherwise `Ld` stores `d` (truncated to N bits).
    #[inline]
    pub fn clock(&mut self, rst: bool, ld: bool, d: u32) {
        if rst {
            self.q = 0;
        } else if ld {
            self.q = d & self.mask;
        }
    }
}

/// `Counter3`, `Counter4`, `Counter5`, `Counter8` (4.3.1.2): an up counter with synchronous
/// reset `Rst` (priority) and increment `Ld`, wrapping at 2^bits. Its width is chosen when
/// the unit is built: the thesis's widths are the defaults, and a wait counter grows when a
/// configured IP latency does not fit in it (the VHDL `CounterN`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CounterN {
    /// The count: a register that loads its own `q + 1`.
    reg: RegN,
}

impl CounterN {
    /// The thesis's widths (4.3.1.2), each its own entity `Counter<bits>`.
    pub const THESIS_WIDTHS: [u32; 4] = [3, 4, 5, 8];

    /// The VHDL entity of a counter `bits` wide.
    pub fn entity(bits: u32) -> String {
        if Self::THESIS_WIDTHS.contains(&bits) {
            format!("Counter{bits}")
        } else {
            "CounterN".into()
        }
    }

    /// A cleared counter of `bits` bits (1..=31).
    pub fn new(bits: u32) -> Self {
        assert!(
            (1..=31).contains(&bits),
            "counter width {bits} out of 1..=31"
        );
        Self {
            reg: RegN::new(bits),
        }
    }
    /// The count.
    #[inline]
    pub fn q(&self) -> u32 {
        self.reg.q()
    }
    /// The width in bits.
    pub fn bits(&self) -> u32 {
        self.reg.bits()
    }
    /// Rising edge: `Rst` clears, otherwise `Ld` adds one modulo 2^bits.
    #[inline]
    pub fn clock(&mut self, rst: bool, ld: bool) {
        self.reg
            .clock(rst, ld, Self::next(self.reg.q(), self.reg.mask));
    }
    /// The count after one increment of a counter holding `q` whose width's mask is
    /// `mask`: the one definition every model and every emitted kernel uses.
    #[inline(always)]
    pub fn next(q: u32, mask: u32) -> u32 {
        q.wrapping_add(1) & mask
    }
    /// Sets the count directly (the untimed model skips the cycles of a wait).
    #[inline]
    pub fn force(&mut self, v: u32) {
        self.reg.clock(false, true, v);
    }
}

/// `CMP_0` ... `CMP_255` (4.3.1.3): an equality comparator of a counter (or of bit 0 of
/// a register, CMP_1 on RESULT_1) with a constant `K`; output `D_EQS_<K>`. The constant
/// is the configuration's (a latency, N_MAX - 1), so a comparator with another constant
/// is the VHDL `CMP_EQ`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CMP_EQ;

impl CMP_EQ {
    /// The constants the thesis names a comparator for, each its own entity `CMP_<K>`.
    pub const THESIS: [u32; 9] = [0, 1, 2, 7, 8, 9, 10, 16, 255];

    /// `D_EQS_K`: whether `d` equals `k`.
    #[inline]
    pub fn eqs(d: u32, k: u32) -> bool {
        d == k
    }

    /// The VHDL entity of a comparator with the constant `k`.
    pub fn entity(k: u32) -> String {
        if Self::THESIS.contains(&k) {
            format!("CMP_{k}")
        } else {
            "CMP_EQ".into()
        }
    }
}

/// The name of the comparator that drives status `status`: the thesis names `I_CMP_9`
/// for I_EQS_9 and `K_CMP_6` for K_GT_6.
pub fn comparator_name(status: &str) -> String {
    for pat in ["_EQS_", "_GT_", "_LT_"] {
        if let Some(i) = status.rfind(pat) {
            return format!("{}_CMP_{}", &status[..i], &status[i + pat.len()..]);
        }
    }
    format!("{status}_CMP")
}

/// `CMP_GT_6` (4.3.1.3): whether a 4-bit input is greater than six (K_CMP_6 -> K_GT_6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CMP_GT_6;

impl CMP_GT_6 {
    /// `D_GT_6` of the low 4 bits of `d`.
    #[inline]
    pub fn gt(d: u32) -> bool {
        d & 0xF > 6
    }
}

/// `MUX_2TO1` (4.3.1.4): N-bit two-way multiplexer, `SEL = 0` gives `D1`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MUX_2TO1;

impl MUX_2TO1 {
    /// `Q`.
    #[inline]
    pub fn q(sel: bool, d1: u32, d2: u32) -> u32 {
        if sel { d2 } else { d1 }
    }
}

/// `MUX_4TO1` (4.3.1.4): N-bit four-way multiplexer with a 2-bit select.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MUX_4TO1;

impl MUX_4TO1 {
    /// `Q`: `D1` for `SEL = 00` up to `D4` for `11` (bits above 2 are not wired).
    #[inline]
    pub fn q(sel: u32, d: [u32; 4]) -> u32 {
        d[(sel & 3) as usize]
    }
}

/// A 9-word, 32-bit ROM with a 4-bit address (4.3.1.5): X_ROM, Y_ROM and Z_ROM are this
/// block with the constants ROMx, ROMy, ROMz.
///
/// Addresses 9 to 15 lie outside the VHDL array; a synthesised ROM decodes them as the
/// `others` choice, modelled here as 0 (binary32 +0.0). The unit never reads them: I_CNT
/// stops at 9 and the state that sees I_EQS_9 does not use the ROM word.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Rom9 {
    words: [u32; 9],
}

/// `X_ROM` (instance ROMx).
pub type X_ROM = Rom9;
/// `Y_ROM` (instance ROMy).
pub type Y_ROM = Rom9;
/// `Z_ROM` (instance ROMz).
pub type Z_ROM = Rom9;

impl Rom9 {
    /// A ROM holding `words`.
    pub fn new(words: [u32; 9]) -> Self {
        Self { words }
    }
    /// The contents.
    pub fn words(&self) -> [u32; 9] {
        self.words
    }
    /// The word at `address` (low 4 bits); 0 for 9..=15.
    #[inline]
    pub fn q(&self, address: u32) -> u32 {
        Self::read(&self.words, address)
    }
    /// The word `address` selects: its index into the nine words, `None` for 9..=15
    /// (the one decoding of the address every model and every emitter uses).
    #[inline(always)]
    pub fn index(address: u32) -> Option<usize> {
        let a = (address & 0xF) as usize;
        (a < 9).then_some(a)
    }
    /// The write port of a ROM made a memory (`--rom-ports`): on a rising edge with
    /// `ROM_WE` high, the word at `address` becomes `word`; addresses 9 to 15 write
    /// nothing, as they read nothing.
    #[inline]
    pub fn write(&mut self, address: u32, word: u32) {
        if let Some(a) = Self::index(address) {
            self.words[a] = word;
        }
    }
    /// The word at `address` of the ROM whose nine words start `words` (0 for 9..=15).
    #[inline(always)]
    pub fn read(words: &[u32], address: u32) -> u32 {
        match Self::index(address) {
            Some(a) => words[a],
            None => 0,
        }
    }
}

/// The kinds of basic block the unit is built from (4.3.1), the one list the design
/// tables, the machine and the VHDL emitter share. The thesis's CMP_1_D8BIT and
/// MUX_2TO1_1BIT are not among them: no part of the unit uses them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlockKind {
    /// [`RegN`].
    RegN,
    /// [`CounterN`].
    Counter,
    /// [`CMP_EQ`].
    CmpEq,
    /// [`CMP_GT_6`].
    CmpGt6,
    /// [`MUX_2TO1`].
    Mux2To1,
    /// [`MUX_4TO1`].
    Mux4To1,
    /// [`Rom9`].
    Rom,
    /// [`CHANGE_K`].
    ChangeK,
}

impl BlockKind {
    /// Every kind.
    pub const ALL: [BlockKind; 8] = [
        BlockKind::RegN,
        BlockKind::Counter,
        BlockKind::CmpEq,
        BlockKind::CmpGt6,
        BlockKind::Mux2To1,
        BlockKind::Mux4To1,
        BlockKind::Rom,
        BlockKind::ChangeK,
    ];

    /// The VHDL entities of the kind, its generic one first.
    pub fn entities(self) -> Vec<String> {
        let named = |v: &[&str]| v.iter().map(|s| s.to_string()).collect();
        match self {
            BlockKind::RegN => named(&["RegN"]),
            BlockKind::Counter => std::iter::once("CounterN".to_string())
                .chain(CounterN::THESIS_WIDTHS.iter().map(|&b| CounterN::entity(b)))
                .collect(),
            BlockKind::CmpEq => std::iter::once("CMP_EQ".to_string())
                .chain(CMP_EQ::THESIS.iter().map(|&k| CMP_EQ::entity(k)))
                .collect(),
            BlockKind::CmpGt6 => named(&["CMP_GT_6"]),
            BlockKind::Mux2To1 => named(&["MUX_2TO1"]),
            BlockKind::Mux4To1 => named(&["MUX_4TO1"]),
            // ROM9_PORTS: the ROM made a memory of the loadable unit (--rom-ports).
            BlockKind::Rom => named(&["ROM9", "ROM9_PORTS", "X_ROM", "Y_ROM", "Z_ROM"]),
            BlockKind::ChangeK => named(&["CHANGE_K"]),
        }
    }

    /// The file of the VHDL library that holds the kind's entities.
    pub fn vhdl_file(self) -> &'static str {
        match self {
            BlockKind::RegN => "regn.vhd",
            BlockKind::Counter => "counters.vhd",
            BlockKind::CmpEq | BlockKind::CmpGt6 => "comparators.vhd",
            BlockKind::Mux2To1 | BlockKind::Mux4To1 => "multiplexers.vhd",
            BlockKind::Rom => "roms.vhd",
            BlockKind::ChangeK => "change_k.vhd",
        }
    }
}

/// `CHANGE_K` (4.3.1.6): a 4-bit point count of 7, 8 or 9 as a floating-point word.
///
/// The VHDL decodes only 7, 8 and 9 (the unit uses it only when K_GT_6); every other input
/// falls to the `others` choice, modelled as 0 (+0.0), so a misuse divides by zero and shows
/// as infinities rather than as a plausible number.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CHANGE_K;

impl CHANGE_K {
    /// `D_16`: `d4` (low 4 bits) in `format`.
    #[inline]
    pub fn q(format: Format, d4: u32) -> u32 {
        match d4 & 0xF {
            k @ 7..=9 => crate::arith::from_f64(format, k as f64),
            _ => 0,
        }
    }
}

/// `REL_COORD` (not in the thesis): the writer in front of X_ROM, Y_ROM and Z_ROM under
/// the relative ROM coordinates option. Per axis, a binary32 subtractor (SUBrel_x,
/// SUBrel_y, SUBrel_z) forms the point minus the centre point (ROM address 4), an exponent
/// adder multiplies by 2^`scale_log2` (exact unless the result leaves binary32's normal
/// range), and a converter rounds the result to nearest even in the datapath's format.
///
/// It works upstream, while the ROMs are written, before the RESET from which the unit's
/// cycles count: it adds no state and no cycle to the unit. Why it exists: at 2 m from the
/// sensor the spacing of binary16 (2 mm) and bfloat16 (16 mm) values is of the order of
/// the points' spacing, so a 16-bit ROM word of an absolute coordinate has lost the
/// neighbourhood; relative to the centre, the same bits resolve a few micrometres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct REL_COORD;

impl REL_COORD {
    /// The binary32 value written for `p` (one coordinate) with centre coordinate `c`.
    #[inline]
    pub fn relative(p: f32, c: f32, scale_log2: i32) -> f32 {
        // Two steps so that 2^scale_log2 itself never overflows or underflows binary32.
        let half = scale_log2 / 2;
        (p - c) * 2f32.powi(half) * 2f32.powi(scale_log2 - half)
    }

    /// The nine points' ROM contents (ROMx, ROMy, ROMz) in `format`.
    pub fn words(points: &[[f32; 3]; 9], scale_log2: i32, format: Format) -> [[u32; 9]; 3] {
        let rel = Self::points(points, scale_log2);
        std::array::from_fn(|a| {
            std::array::from_fn(|i| crate::arith::from_f64(format, rel[i][a] as f64))
        })
    }

    /// The nine points relative to the centre and scaled, in binary32 (the values
    /// [`REL_COORD::words`] rounds).
    pub fn points(points: &[[f32; 3]; 9], scale_log2: i32) -> [[f32; 3]; 9] {
        let c = points[4];
        let half = scale_log2 / 2;
        let (s1, s2) = (2f32.powi(half), 2f32.powi(scale_log2 - half));
        points.map(|p| std::array::from_fn(|a| (p[a] - c[a]) * s1 * s2))
    }
}
