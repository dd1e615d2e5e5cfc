//! The basic blocks of thesis 4.3.1, edge by edge and input by input.

use normal_rtl::arith::Format;
use normal_rtl::blocks::{
    CHANGE_K, CMP_EQ, CMP_GT_6, CounterN, MUX_2TO1, MUX_4TO1, RegN, Rom9, X_ROM, Y_ROM, Z_ROM,
};

// --- RegN (4.3.1.1) ---

#[test]
fn regn_loads_holds_and_resets_synchronously() {
    let mut r = RegN::new(32);
    assert_eq!(r.bits(), 32);
    assert_eq!(r.q(), 0, "a new register is cleared");
    r.clock(false, true, 0xDEAD_BEEF);
    assert_eq!(r.q(), 0xDEAD_BEEF);
    // Ld low: D is ignored, Q holds.
    for d in [0, 1, u32::MAX, 0x1234_5678] {
        r.clock(false, false, d);
        assert_eq!(r.q(), 0xDEAD_BEEF);
    }
    // Rst and Ld in the same edge: the reset wins.
    r.clock(true, true, 0x1111_1111);
    assert_eq!(r.q(), 0);
    r.clock(false, true, 0x8000_0001);
    assert_eq!(r.q(), 0x8000_0001);
    // Rst alone clears.
    r.clock(true, false, 0x2222_2222);
    assert_eq!(r.q(), 0);
}

#[test]
fn regn_truncates_to_its_width() {
    for (bits, d, want) in [
        (1, 0b11, 0b1),
        (1, 0b10, 0b0),
        (4, 0xAB, 0xB),
        (8, 0x1FF, 0xFF),
        (8, 0x100, 0x00),
        (16, 0xDEAD_BEEF, 0xBEEF),
        (31, u32::MAX, 0x7FFF_FFFF),
        (32, u32::MAX, u32::MAX),
    ] {
        let mut r = RegN::new(bits);
        assert_eq!(r.bits(), bits);
        r.clock(false, true, d);
        assert_eq!(r.q(), want, "RegN({bits}) loading {d:#x}");
    }
}

#[test]
#[should_panic(expected = "out of 1..=32")]
fn regn_of_zero_bits_is_refused() {
    let _ = RegN::new(0);
}

#[test]
#[should_panic(expected = "out of 1..=32")]
fn regn_of_33_bits_is_refused() {
    let _ = RegN::new(33);
}

// --- Counter3, Counter4, Counter5, Counter8: CounterN (4.3.1.2) ---

/// Counts `2^bits + 3` times from reset: 0, 1, ..., 2^bits - 1, 0, 1, 2, 3.
fn check_counter<const B: u32>(top: u32) {
    let mut c = CounterN::new(B);
    assert_eq!(c.q(), 0);
    let mut want = 0u32;
    for step in 1..=(top + 4) {
        c.clock(false, true);
        want = if want == top { 0 } else { want + 1 };
        assert_eq!(c.q(), want, "Counter{B} after {step} increments");
    }
    // After top + 4 increments the counter has wrapped once and reads 3.
    assert_eq!(c.q(), 3);
    // Ld low holds.
    for _ in 0..5 {
        c.clock(false, false);
        assert_eq!(c.q(), 3);
    }
    // Rst wins over Ld.
    c.clock(true, true);
    assert_eq!(c.q(), 0, "Counter{B}: reset has priority");
    c.clock(false, true);
    assert_eq!(c.q(), 1);
    c.clock(true, false);
    assert_eq!(c.q(), 0);
    // Counting up to the top and one more wraps to 0 exactly.
    for _ in 0..top {
        c.clock(false, true);
    }
    assert_eq!(c.q(), top);
    c.clock(false, true);
    assert_eq!(c.q(), 0, "Counter{B} wraps at 2^{B}");
}

#[test]
fn counters_count_to_their_top_and_wrap() {
    // 4.3.1.2: "they can respectively count up to 7, 15, 31 and 255".
    check_counter::<3>(7);
    check_counter::<4>(15);
    check_counter::<5>(31);
    check_counter::<8>(255);
    // The thesis's four widths are its four entities.
    for (bits, name) in [
        (3, "Counter3"),
        (4, "Counter4"),
        (5, "Counter5"),
        (8, "Counter8"),
    ] {
        assert_eq!(CounterN::entity(bits), name);
    }
    assert_eq!(CounterN::entity(6), "CounterN");
    let mut c8 = CounterN::new(8);
    for _ in 0..256 {
        c8.clock(false, true);
    }
    assert_eq!(c8.q(), 0);
}

#[test]
fn counter_n_behaves_like_the_fixed_counters() {
    for bits in [3u32, 4, 5, 8, 12] {
        let top = (1 << bits) - 1;
        let mut c = CounterN::new(bits);
        assert_eq!(c.bits(), bits);
        for _ in 0..top {
            c.clock(false, true);
        }
        assert_eq!(c.q(), top);
        c.clock(false, false);
        assert_eq!(c.q(), top, "hold");
        c.clock(false, true);
        assert_eq!(c.q(), 0, "CounterN({bits}) wraps");
        c.clock(false, true);
        c.clock(true, true);
        assert_eq!(c.q(), 0, "reset priority");
        // `force` truncates like the register would.
        c.force(top + 2);
        assert_eq!(c.q(), 1);
    }
}

// --- Comparators (4.3.1.3) ---

#[test]
fn equality_comparators_at_and_around_their_constant() {
    assert_eq!(CMP_EQ::THESIS, [0, 1, 2, 7, 8, 9, 10, 16, 255]);
    for k in CMP_EQ::THESIS {
        assert_eq!(CMP_EQ::entity(k), format!("CMP_{k}"));
    }
    assert_eq!(CMP_EQ::entity(3), "CMP_EQ");
    for k in CMP_EQ::THESIS {
        let eqs = |d: u32| CMP_EQ::eqs(d, k);
        assert!(eqs(k), "CMP_{k}({k})");
        assert!(!eqs(k + 1), "CMP_{k}({})", k + 1);
        if k > 0 {
            assert!(!eqs(k - 1), "CMP_{k}({})", k - 1);
        }
        for d in 0..=300 {
            assert_eq!(eqs(d), d == k, "CMP_{k}({d})");
        }
    }
}

#[test]
fn cmp_gt_6_on_four_bits() {
    // 4.3.1.3: D is 4 bits; D_GT_6 when D > 6.
    for d in 0..=6 {
        assert!(!CMP_GT_6::gt(d), "{d}");
    }
    for d in 7..=15 {
        assert!(CMP_GT_6::gt(d), "{d}");
    }
    // 16 is 0 on four wires; 0x17 is 7.
    assert!(!CMP_GT_6::gt(16));
    assert!(!CMP_GT_6::gt(0x16));
    assert!(CMP_GT_6::gt(0x17));
    assert!(!CMP_GT_6::gt(0xF0));
}

// --- Multiplexers (4.3.1.4) ---

#[test]
fn mux_2to1_selects_d1_on_0_and_d2_on_1() {
    assert_eq!(MUX_2TO1::q(false, 0xAAAA_AAAA, 0x5555_5555), 0xAAAA_AAAA);
    assert_eq!(MUX_2TO1::q(true, 0xAAAA_AAAA, 0x5555_5555), 0x5555_5555);
    assert_eq!(MUX_2TO1::q(false, 0, u32::MAX), 0);
    assert_eq!(MUX_2TO1::q(true, 0, u32::MAX), u32::MAX);
}

#[test]
fn mux_4to1_every_select_and_only_two_select_bits() {
    let d = [0x1111_1111, 0x2222_2222, 0x3333_3333, 0x4444_4444];
    assert_eq!(MUX_4TO1::q(0b00, d), 0x1111_1111);
    assert_eq!(MUX_4TO1::q(0b01, d), 0x2222_2222);
    assert_eq!(MUX_4TO1::q(0b10, d), 0x3333_3333);
    assert_eq!(MUX_4TO1::q(0b11, d), 0x4444_4444);
    // SEL is two bits wide: higher bits are not wired.
    assert_eq!(MUX_4TO1::q(0b100, d), 0x1111_1111);
    assert_eq!(MUX_4TO1::q(0b110, d), 0x3333_3333);
    assert_eq!(MUX_4TO1::q(0xFFFF_FFFD, d), 0x2222_2222);
    assert_eq!(MUX_4TO1::q(u32::MAX, d), 0x4444_4444);
}

// --- X_ROM, Y_ROM, Z_ROM (4.3.1.5) ---

#[test]
fn roms_hold_nine_words_and_read_zero_beyond() {
    let words: [u32; 9] = std::array::from_fn(|i| 0x3F80_0000 + i as u32 * 0x0101);
    for rom in [X_ROM::new(words), Y_ROM::new(words), Z_ROM::new(words)] {
        assert_eq!(rom.words(), words);
        for a in 0..9u32 {
            assert_eq!(rom.q(a), 0x3F80_0000 + a * 0x0101, "word {a}");
            // The address is 4 bits: bit 4 and up are ignored.
            assert_eq!(rom.q(a | 0x10), rom.q(a), "address {:#x}", a | 0x10);
            assert_eq!(rom.q(a | 0xFFF0), rom.q(a));
        }
        // Addresses 9..=15 are outside the 9-word array: 0, as documented in blocks.rs.
        for a in 9..16u32 {
            assert_eq!(rom.q(a), 0, "address {a}");
            assert_eq!(rom.q(a | 0x20), 0);
        }
    }
    assert_eq!(Rom9::default().q(4), 0);
}

// --- CHANGE_K (4.3.1.6) ---

#[test]
fn change_k_encodes_7_8_9_in_each_format() {
    // binary32: 7 = 1.75 * 2^2 -> exponent 129, fraction 0x600000; 8 = 2^3; 9 = 1.125 * 2^3.
    // binary16: exponent bias 15, 10 fraction bits; bfloat16: the top half of binary32.
    let table = [
        (Format::Binary32, [0x40E0_0000, 0x4100_0000, 0x4110_0000]),
        (Format::Binary16, [0x4700, 0x4800, 0x4880]),
        (Format::Bfloat16, [0x40E0, 0x4100, 0x4110]),
    ];
    // The hand-written binary32 patterns are the values 7, 8 and 9.
    assert_eq!(f32::from_bits(0x40E0_0000), 7.0);
    assert_eq!(f32::from_bits(0x4100_0000), 8.0);
    assert_eq!(f32::from_bits(0x4110_0000), 9.0);
    for (format, bits) in table {
        for (k, want) in [7u32, 8, 9].into_iter().zip(bits) {
            assert_eq!(
                CHANGE_K::q(format, k),
                want,
                "{format:?} {k}: got {:#x}",
                CHANGE_K::q(format, k)
            );
            // D_4 is four bits.
            assert_eq!(CHANGE_K::q(format, k | 0x10), want);
        }
        for d in (0..16).filter(|d| !(7..=9).contains(d)) {
            assert_eq!(CHANGE_K::q(format, d), 0, "{format:?} {d} is not decoded");
        }
    }
}
