//! The basic blocks of thesis 4.3.1, one Rust type per VHDL entity.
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

/// `Counter3`, `Counter4`, `Counter5`, `Counter8` (4.3.1.2): an n-bit up counter with
/// synchronous reset `Rst` (priority) and increment `Ld`, wrapping at 2^n.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counter<const BITS: u32> {
    q: u32,
}

/// 3-bit counter (counts 0..=7): OP1_CNT.
pub type Counter3 = Counter<3>;
/// 4-bit counter (0..=15): OP2_CNT, I_CNT, K_CNT.
pub type Counter4 = Counter<4>;
/// 5-bit counter (0..=31): OP3_CNT.
pub type Counter5 = Counter<5>;
/// 8-bit counter (0..=255): N_CNT.
pub type Counter8 = Counter<8>;

impl<const BITS: u32> Counter<BITS> {
    const MASK: u32 = if BITS >= 32 {
        u32::MAX
    } else {
        (1 << BITS) - 1
    };
    /// A cleared counter.
    pub fn new() -> Self {
        Self { q: 0 }
    }
    /// The count `I`.
    #[inline]
    pub fn q(&self) -> u32 {
        self.q
    }
    /// Rising edge: `Rst` clears, otherwise `Ld` adds one modulo 2^BITS.
    #[inline]
    pub fn clock(&mut self, rst: bool, ld: bool) {
        if rst {
            self.q = 0;
        } else if ld {
            self.q = (self.q + 1) & Self::MASK;
        }
    }
}

/// A counter whose width is chosen when the unit is built: the thesis's widths are the
/// defaults, and a wait counter grows when a configured IP latency does not fit in it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CounterN {
    q: u32,
    mask: u32,
}

impl CounterN {
    /// A cleared counter of `bits` bits (1..=31).
    pub fn new(bits: u32) -> Self {
        assert!(
            (1..=31).contains(&bits),
            "counter width {bits} out of 1..=31"
        );
        Self {
            q: 0,
            mask: (1 << bits) - 1,
        }
    }
    /// The count.
    #[inline]
    pub fn q(&self) -> u32 {
        self.q
    }
    /// The width in bits.
    pub fn bits(&self) -> u32 {
        self.mask.count_ones()
    }
    /// Rising edge: `Rst` clears, otherwise `Ld` adds one modulo 2^bits.
    #[inline]
    pub fn clock(&mut self, rst: bool, ld: bool) {
        if rst {
            self.q = 0;
        } else if ld {
            self.q = (self.q + 1) & self.mask;
        }
    }
    /// Sets the count directly (the untimed model skips the cycles of a wait).
    #[inline]
    pub fn force(&mut self, v: u32) {
        self.q = v & self.mask;
    }
}

/// `CMP_<K>` (4.3.1.3): an equality comparator with a constant; output `D_EQS_<K>`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CmpEq<const K: u32>;

impl<const K: u32> CmpEq<K> {
    /// `D_EQS_K`: whether `d` equals K.
    #[inline]
    pub fn eqs(d: u32) -> bool {
        d == K
    }
}

/// `CMP_0`.
pub type CMP_0 = CmpEq<0>;
/// `CMP_1`: RESULT1_CMP_1 turns RESULT_1 into RESULT1_EQS_1.
pub type CMP_1 = CmpEq<1>;
/// `CMP_2`: OP1_CMP_2, the comparator core's latency.
pub type CMP_2 = CmpEq<2>;
/// `CMP_7`: OP1_CMP_7, the adder's latency.
pub type CMP_7 = CmpEq<7>;
/// `CMP_8`.
pub type CMP_8 = CmpEq<8>;
/// `CMP_9`: OP2_CMP_9 (multiplier and square root latency) and I_CMP_9 (nine points).
pub type CMP_9 = CmpEq<9>;
/// `CMP_10`: OP2_CMP_10, the subtractor's latency.
pub type CMP_10 = CmpEq<10>;
/// `CMP_16`: OP3_CMP_16, the divider's latency.
pub type CMP_16 = CmpEq<16>;
/// `CMP_255`: N_CMP_255, the last of N_MAX = 256 iterations.
pub type CMP_255 = CmpEq<255>;

/// `CMP_1_D8BIT` (4.3.1.3): equality with 1 on an 8-bit input (bits above 8 are not wired).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CMP_1_D8BIT;

impl CMP_1_D8BIT {
    /// `D_EQS_1` of the low 8 bits of `d`.
    #[inline]
    pub fn eqs(d: u32) -> bool {
        d & 0xFF == 1
    }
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

/// `MUX_2TO1_1BIT` (4.3.1.4): one-bit two-way multiplexer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MUX_2TO1_1BIT;

impl MUX_2TO1_1BIT {
    /// `Q`.
    #[inline]
    pub fn q(sel: bool, d1: bool, d2: bool) -> bool {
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
        let a = (address & 0xF) as usize;
        if a < 9 { self.words[a] } else { 0 }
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
