//! The thesis design's untimed model as straight-line Rust, for the native
//! Intel-conditioned arithmetics (binary32, binary16, bfloat16; see `kernel_gen.rs`).
//!
//! Generated from the design tables: do not edit. Regenerate with `cargo xtask regen`.
#![cfg_attr(rustfmt, rustfmt::skip)]
#![allow(clippy::all)]

use crate::arith::OpKind;
use crate::blocks::{CHANGE_K, CMP_EQ, CMP_GT_6, CounterN, Rom9};
use super::engine::{Alu, SLOTS};
use super::periodic::Periodic;

/// The structure of each kernel.
pub(crate) const SHAPES: [u64; 8] = [k0::SHAPE, k1::SHAPE, k2::SHAPE, k3::SHAPE, k4::SHAPE, k5::SHAPE, k6::SHAPE, k7::SHAPE];

/// Runs kernel `kernel` from S0 to DONE, adding its cycles per phase to `c`; false
/// (and nothing run) when `p` is not that kernel's parameter table.
#[inline(never)]
pub(crate) fn run<K: Alu>(kernel: usize, k: K, p: &[u32], v: &mut [u32; SLOTS], c: &mut [u64; 8]) -> bool {
    match kernel {
        0 => match p.try_into() {
            Ok(p) => { k0::m(k, p, v, c); true }
            Err(_) => false,
        },
        1 => match p.try_into() {
            Ok(p) => { k1::m(k, p, v, c); true }
            Err(_) => false,
        },
        2 => match p.try_into() {
            Ok(p) => { k2::m(k, p, v, c); true }
            Err(_) => false,
        },
        3 => match p.try_into() {
            Ok(p) => { k3::m(k, p, v, c); true }
            Err(_) => false,
        },
        4 => match p.try_into() {
            Ok(p) => { k4::m(k, p, v, c); true }
            Err(_) => false,
        },
        5 => match p.try_into() {
            Ok(p) => { k5::m(k, p, v, c); true }
            Err(_) => false,
        },
        6 => match p.try_into() {
            Ok(p) => { k6::m(k, p, v, c); true }
            Err(_) => false,
        },
        7 => match p.try_into() {
            Ok(p) => { k7::m(k, p, v, c); true }
            Err(_) => false,
        },
        _ => false,
    }
}

/// Kernel 0.
pub(crate) mod k0 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0x8a17e9a0b3c31d81;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 320;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 7, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R8: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r8 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[36] = k.op(OpKind::Sub, v[27], v[124]);
                    v[37] = k.op(OpKind::Sub, v[28], v[124]);
                    v[38] = k.op(OpKind::Sub, v[29], v[124]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    v[73] = p[277];
                    v[74] = p[278];
                    v[75] = p[279];
                    v[196] = p[280];
                    v[197] = p[281];
                    v[198] = p[282];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[283];
                    v[199] = p[284];
                    v[116] = p[285];
                    v[115] = p[286];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[287];
                    v[241] = p[288];
                    v[116] = p[289];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[290]) { 7 } else { 8 };
                    v[117] = p[291];
                }
                6 => {
                    c[7] += u64::from(p[292]);
                    v[112] = p[293];
                    v[113] = p[294];
                    v[114] = p[295];
                    v[199] = p[296];
                    v[241] = p[297];
                    v[157] = p[298];
                    return;
                }
                7 => {
                    c[7] += u64::from(p[299]);
                    c[7] += u64::from(p[300].wrapping_sub(v[117])) + 1; v[117] = p[301];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[302];
                    v[241] = p[303];
                    v[157] = p[304];
                    return;
                }
                8 => {
                    r8.visit(v, c, &R8, 120, p[305], p[306]);
                    c[5] += u64::from(p[307]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[308]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[309];
                    v[241] = p[310];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[311];
                    v[199] = p[312];
                    v[116] = p[313];
                    v[115] = p[314];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[315];
                    v[241] = p[316];
                    v[116] = p[317];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[318]) { 7 } else { 8 };
                    v[117] = p[319];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}

/// Kernel 1.
pub(crate) mod k1 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0x2926d2b0f5a3d851;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 320;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 7, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R8: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r8 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[36] = k.op(OpKind::Sub, v[27], v[124]);
                    v[37] = k.op(OpKind::Sub, v[28], v[124]);
                    v[38] = k.op(OpKind::Sub, v[29], v[124]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    v[73] = p[277];
                    v[74] = p[278];
                    v[75] = p[279];
                    v[196] = p[280];
                    v[197] = p[281];
                    v[198] = p[282];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[283];
                    v[199] = p[284];
                    v[116] = p[285];
                    v[115] = p[286];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[287];
                    v[241] = p[288];
                    v[116] = p[289];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[290]) { 7 } else { 8 };
                    v[117] = p[291];
                }
                6 => {
                    c[7] += u64::from(p[292]);
                    v[112] = p[293];
                    v[113] = p[294];
                    v[114] = p[295];
                    v[199] = p[296];
                    v[241] = p[297];
                    v[157] = p[298];
                    return;
                }
                7 => {
                    c[7] += u64::from(p[299]);
                    c[7] += u64::from(p[300].wrapping_sub(v[117])) + 1; v[117] = p[301];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[302];
                    v[241] = p[303];
                    v[157] = p[304];
                    return;
                }
                8 => {
                    r8.visit(v, c, &R8, 120, p[305], p[306]);
                    c[5] += u64::from(p[307]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[308]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[309];
                    v[241] = p[310];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[311];
                    v[199] = p[312];
                    v[116] = p[313];
                    v[115] = p[314];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[315];
                    v[241] = p[316];
                    v[116] = p[317];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[318]) { 7 } else { 8 };
                    v[117] = p[319];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}

/// Kernel 2.
pub(crate) mod k2 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0x4f96657044af47cf;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 320;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 7, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R8: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r8 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[33] = k.op(OpKind::Add, v[27], v[28]);
                    v[34] = k.op(OpKind::Add, v[33], v[29]);
                    v[35] = k.op(OpKind::Mul, v[34], v[124]);
                    v[36] = k.op(OpKind::Sub, v[27], v[35]);
                    v[37] = k.op(OpKind::Sub, v[28], v[35]);
                    v[38] = k.op(OpKind::Sub, v[29], v[35]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    v[73] = p[277];
                    v[74] = p[278];
                    v[75] = p[279];
                    v[196] = p[280];
                    v[197] = p[281];
                    v[198] = p[282];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[283];
                    v[199] = p[284];
                    v[116] = p[285];
                    v[115] = p[286];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[287];
                    v[241] = p[288];
                    v[116] = p[289];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[290]) { 7 } else { 8 };
                    v[117] = p[291];
                }
                6 => {
                    c[7] += u64::from(p[292]);
                    v[112] = p[293];
                    v[113] = p[294];
                    v[114] = p[295];
                    v[199] = p[296];
                    v[241] = p[297];
                    v[157] = p[298];
                    return;
                }
                7 => {
                    c[7] += u64::from(p[299]);
                    c[7] += u64::from(p[300].wrapping_sub(v[117])) + 1; v[117] = p[301];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[302];
                    v[241] = p[303];
                    v[157] = p[304];
                    return;
                }
                8 => {
                    r8.visit(v, c, &R8, 120, p[305], p[306]);
                    c[5] += u64::from(p[307]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[308]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[309];
                    v[241] = p[310];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[311];
                    v[199] = p[312];
                    v[116] = p[313];
                    v[115] = p[314];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[315];
                    v[241] = p[316];
                    v[116] = p[317];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[318]) { 7 } else { 8 };
                    v[117] = p[319];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}

/// Kernel 3.
pub(crate) mod k3 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0x644c3419be405e7f;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 320;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 7, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R8: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r8 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[33] = k.op(OpKind::Add, v[27], v[28]);
                    v[34] = k.op(OpKind::Add, v[33], v[29]);
                    v[35] = k.op(OpKind::Mul, v[34], v[124]);
                    v[36] = k.op(OpKind::Sub, v[27], v[35]);
                    v[37] = k.op(OpKind::Sub, v[28], v[35]);
                    v[38] = k.op(OpKind::Sub, v[29], v[35]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    v[73] = p[277];
                    v[74] = p[278];
                    v[75] = p[279];
                    v[196] = p[280];
                    v[197] = p[281];
                    v[198] = p[282];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[283];
                    v[199] = p[284];
                    v[116] = p[285];
                    v[115] = p[286];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[287];
                    v[241] = p[288];
                    v[116] = p[289];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[290]) { 7 } else { 8 };
                    v[117] = p[291];
                }
                6 => {
                    c[7] += u64::from(p[292]);
                    v[112] = p[293];
                    v[113] = p[294];
                    v[114] = p[295];
                    v[199] = p[296];
                    v[241] = p[297];
                    v[157] = p[298];
                    return;
                }
                7 => {
                    c[7] += u64::from(p[299]);
                    c[7] += u64::from(p[300].wrapping_sub(v[117])) + 1; v[117] = p[301];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[302];
                    v[241] = p[303];
                    v[157] = p[304];
                    return;
                }
                8 => {
                    r8.visit(v, c, &R8, 120, p[305], p[306]);
                    c[5] += u64::from(p[307]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[308]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[309];
                    v[241] = p[310];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[311];
                    v[199] = p[312];
                    v[116] = p[313];
                    v[115] = p[314];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[315];
                    v[241] = p[316];
                    v[116] = p[317];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 7 } else if CMP_EQ::eqs(v[120], p[318]) { 7 } else { 8 };
                    v[117] = p[319];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}

/// Kernel 4.
pub(crate) mod k4 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0xe408b8a4a7c170ac;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 347;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 7, 10, 13, 9, 4294967295, 12, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 11, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R12: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r12 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[36] = k.op(OpKind::Sub, v[27], v[124]);
                    v[37] = k.op(OpKind::Sub, v[28], v[124]);
                    v[38] = k.op(OpKind::Sub, v[29], v[124]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[109] = k.op(OpKind::Abs, v[67], v[67]);
                    v[110] = k.op(OpKind::Abs, v[68], v[68]);
                    v[111] = k.op(OpKind::Abs, v[69], v[69]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    b = if k.op(OpKind::Lt, v[109], v[110]) & 1 == 1 { 7 } else { 8 };
                }
                6 => {
                    c[7] += u64::from(p[277]);
                    v[112] = p[278];
                    v[113] = p[279];
                    v[114] = p[280];
                    v[199] = p[281];
                    v[241] = p[282];
                    v[157] = p[283];
                    return;
                }
                7 => {
                    c[5] += u64::from(p[284]);
                    b = if k.op(OpKind::Lt, v[110], v[111]) & 1 == 1 { 9 } else { 13 };
                    v[199] = p[285];
                    v[241] = p[286];
                }
                8 => {
                    c[5] += u64::from(p[287]);
                    b = if k.op(OpKind::Lt, v[109], v[111]) & 1 == 1 { 9 } else { 10 };
                    v[199] = p[288];
                    v[241] = p[289];
                }
                9 => {
                    c[5] += u64::from(p[290]);
                    v[73] = v[71];
                    v[74] = v[72];
                    v[75] = v[69];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[291];
                    v[241] = p[292];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[293];
                    v[199] = p[294];
                    v[116] = p[295];
                    v[115] = p[296];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[297];
                    v[241] = p[298];
                    v[116] = p[299];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[300]) { 11 } else { 12 };
                    v[117] = p[301];
                }
                10 => {
                    c[5] += u64::from(p[302]);
                    v[73] = v[67];
                    v[74] = v[70];
                    v[75] = v[71];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[303];
                    v[241] = p[304];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[305];
                    v[199] = p[306];
                    v[116] = p[307];
                    v[115] = p[308];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[309];
                    v[241] = p[310];
                    v[116] = p[311];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[312]) { 11 } else { 12 };
                    v[117] = p[313];
                }
                11 => {
                    c[7] += u64::from(p[314]);
                    c[7] += u64::from(p[315].wrapping_sub(v[117])) + 1; v[117] = p[316];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[317];
                    v[241] = p[318];
                    v[157] = p[319];
                    return;
                }
                12 => {
                    r12.visit(v, c, &R12, 120, p[320], p[321]);
                    c[5] += u64::from(p[322]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[323]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[324];
                    v[241] = p[325];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[326];
                    v[199] = p[327];
                    v[116] = p[328];
                    v[115] = p[329];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[330];
                    v[241] = p[331];
                    v[116] = p[332];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[333]) { 11 } else { 12 };
                    v[117] = p[334];
                }
                13 => {
                    c[5] += u64::from(p[335]);
                    v[73] = v[70];
                    v[74] = v[68];
                    v[75] = v[72];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[336];
                    v[241] = p[337];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[338];
                    v[199] = p[339];
                    v[116] = p[340];
                    v[115] = p[341];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[342];
                    v[241] = p[343];
                    v[116] = p[344];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[345]) { 11 } else { 12 };
                    v[117] = p[346];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}

/// Kernel 5.
pub(crate) mod k5 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0xc7837e50c8b6625c;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 347;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 7, 10, 13, 9, 4294967295, 12, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 11, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R12: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r12 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[36] = k.op(OpKind::Sub, v[27], v[124]);
                    v[37] = k.op(OpKind::Sub, v[28], v[124]);
                    v[38] = k.op(OpKind::Sub, v[29], v[124]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[109] = k.op(OpKind::Abs, v[67], v[67]);
                    v[110] = k.op(OpKind::Abs, v[68], v[68]);
                    v[111] = k.op(OpKind::Abs, v[69], v[69]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    b = if k.op(OpKind::Lt, v[109], v[110]) & 1 == 1 { 7 } else { 8 };
                }
                6 => {
                    c[7] += u64::from(p[277]);
                    v[112] = p[278];
                    v[113] = p[279];
                    v[114] = p[280];
                    v[199] = p[281];
                    v[241] = p[282];
                    v[157] = p[283];
                    return;
                }
                7 => {
                    c[5] += u64::from(p[284]);
                    b = if k.op(OpKind::Lt, v[110], v[111]) & 1 == 1 { 9 } else { 13 };
                    v[199] = p[285];
                    v[241] = p[286];
                }
                8 => {
                    c[5] += u64::from(p[287]);
                    b = if k.op(OpKind::Lt, v[109], v[111]) & 1 == 1 { 9 } else { 10 };
                    v[199] = p[288];
                    v[241] = p[289];
                }
                9 => {
                    c[5] += u64::from(p[290]);
                    v[73] = v[71];
                    v[74] = v[72];
                    v[75] = v[69];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[291];
                    v[241] = p[292];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[293];
                    v[199] = p[294];
                    v[116] = p[295];
                    v[115] = p[296];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[297];
                    v[241] = p[298];
                    v[116] = p[299];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[300]) { 11 } else { 12 };
                    v[117] = p[301];
                }
                10 => {
                    c[5] += u64::from(p[302]);
                    v[73] = v[67];
                    v[74] = v[70];
                    v[75] = v[71];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[303];
                    v[241] = p[304];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[305];
                    v[199] = p[306];
                    v[116] = p[307];
                    v[115] = p[308];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[309];
                    v[241] = p[310];
                    v[116] = p[311];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[312]) { 11 } else { 12 };
                    v[117] = p[313];
                }
                11 => {
                    c[7] += u64::from(p[314]);
                    c[7] += u64::from(p[315].wrapping_sub(v[117])) + 1; v[117] = p[316];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[317];
                    v[241] = p[318];
                    v[157] = p[319];
                    return;
                }
                12 => {
                    r12.visit(v, c, &R12, 120, p[320], p[321]);
                    c[5] += u64::from(p[322]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[323]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[324];
                    v[241] = p[325];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[326];
                    v[199] = p[327];
                    v[116] = p[328];
                    v[115] = p[329];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[330];
                    v[241] = p[331];
                    v[116] = p[332];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[333]) { 11 } else { 12 };
                    v[117] = p[334];
                }
                13 => {
                    c[5] += u64::from(p[335]);
                    v[73] = v[70];
                    v[74] = v[68];
                    v[75] = v[72];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[336];
                    v[241] = p[337];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[338];
                    v[199] = p[339];
                    v[116] = p[340];
                    v[115] = p[341];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[342];
                    v[241] = p[343];
                    v[116] = p[344];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[345]) { 11 } else { 12 };
                    v[117] = p[346];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}

/// Kernel 6.
pub(crate) mod k6 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0xa8f3c75d66bab76c;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 347;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 7, 10, 13, 9, 4294967295, 12, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 11, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R12: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r12 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[33] = k.op(OpKind::Add, v[27], v[28]);
                    v[34] = k.op(OpKind::Add, v[33], v[29]);
                    v[35] = k.op(OpKind::Mul, v[34], v[124]);
                    v[36] = k.op(OpKind::Sub, v[27], v[35]);
                    v[37] = k.op(OpKind::Sub, v[28], v[35]);
                    v[38] = k.op(OpKind::Sub, v[29], v[35]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[109] = k.op(OpKind::Abs, v[67], v[67]);
                    v[110] = k.op(OpKind::Abs, v[68], v[68]);
                    v[111] = k.op(OpKind::Abs, v[69], v[69]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    b = if k.op(OpKind::Lt, v[109], v[110]) & 1 == 1 { 7 } else { 8 };
                }
                6 => {
                    c[7] += u64::from(p[277]);
                    v[112] = p[278];
                    v[113] = p[279];
                    v[114] = p[280];
                    v[199] = p[281];
                    v[241] = p[282];
                    v[157] = p[283];
                    return;
                }
                7 => {
                    c[5] += u64::from(p[284]);
                    b = if k.op(OpKind::Lt, v[110], v[111]) & 1 == 1 { 9 } else { 13 };
                    v[199] = p[285];
                    v[241] = p[286];
                }
                8 => {
                    c[5] += u64::from(p[287]);
                    b = if k.op(OpKind::Lt, v[109], v[111]) & 1 == 1 { 9 } else { 10 };
                    v[199] = p[288];
                    v[241] = p[289];
                }
                9 => {
                    c[5] += u64::from(p[290]);
                    v[73] = v[71];
                    v[74] = v[72];
                    v[75] = v[69];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[291];
                    v[241] = p[292];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[293];
                    v[199] = p[294];
                    v[116] = p[295];
                    v[115] = p[296];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[297];
                    v[241] = p[298];
                    v[116] = p[299];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[300]) { 11 } else { 12 };
                    v[117] = p[301];
                }
                10 => {
                    c[5] += u64::from(p[302]);
                    v[73] = v[67];
                    v[74] = v[70];
                    v[75] = v[71];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[303];
                    v[241] = p[304];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[305];
                    v[199] = p[306];
                    v[116] = p[307];
                    v[115] = p[308];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[309];
                    v[241] = p[310];
                    v[116] = p[311];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[312]) { 11 } else { 12 };
                    v[117] = p[313];
                }
                11 => {
                    c[7] += u64::from(p[314]);
                    c[7] += u64::from(p[315].wrapping_sub(v[117])) + 1; v[117] = p[316];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[317];
                    v[241] = p[318];
                    v[157] = p[319];
                    return;
                }
                12 => {
                    r12.visit(v, c, &R12, 120, p[320], p[321]);
                    c[5] += u64::from(p[322]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[323]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[324];
                    v[241] = p[325];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[326];
                    v[199] = p[327];
                    v[116] = p[328];
                    v[115] = p[329];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[330];
                    v[241] = p[331];
                    v[116] = p[332];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[333]) { 11 } else { 12 };
                    v[117] = p[334];
                }
                13 => {
                    c[5] += u64::from(p[335]);
                    v[73] = v[70];
                    v[74] = v[68];
                    v[75] = v[72];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[336];
                    v[241] = p[337];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[338];
                    v[199] = p[339];
                    v[116] = p[340];
                    v[115] = p[341];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[108]) & 1 == 1);
                    v[115] = p[342];
                    v[241] = p[343];
                    v[116] = p[344];
                    b = if k.op(OpKind::Le, v[106], v[108]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[345]) { 11 } else { 12 };
                    v[117] = p[346];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}

/// Kernel 7.
pub(crate) mod k7 {
    use super::*;

    /// The hash of this kernel's structure (see `kernel_gen::shape`).
    pub(crate) const SHAPE: u64 = 0x8832b31a79f5c51c;

    /// Parameter words the kernel reads.
    pub(crate) const PARAMS: usize = 347;

    const M_0_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_0<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_0_ENTRY[v[199] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[0]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[1];
                    v[168] = p[2];
                    v[199] = p[3];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[4]);
                    v[158] = v[196];
                    v[159] = v[197];
                    v[160] = v[198];
                    c[6] += u64::from(p[5].wrapping_sub(v[168])) + 1; v[168] = p[6];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[7].wrapping_sub(v[167])) + 1; v[167] = p[8];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[9];
                    v[167] = p[10];
                    v[199] = p[11];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[12]);
                    c[6] += u64::from(p[13].wrapping_sub(v[168])) + 1; v[168] = p[14];
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[15].wrapping_sub(v[167])) + 1; v[167] = p[16];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[17];
                    v[167] = p[18];
                    v[199] = p[19];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[20]);
                    v[161] = k.op(OpKind::Mul, v[158], v[158]);
                    v[162] = k.op(OpKind::Mul, v[159], v[159]);
                    v[163] = k.op(OpKind::Mul, v[160], v[160]);
                    c[6] += u64::from(p[21].wrapping_sub(v[167])) + 1; v[167] = p[22];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[23];
                    v[167] = p[24];
                    v[199] = p[25];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[26]);
                    c[6] += u64::from(p[27].wrapping_sub(v[167])) + 1; v[167] = p[28];
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[29].wrapping_sub(v[168])) + 1; v[168] = p[30];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[31];
                    v[168] = p[32];
                    v[199] = p[33];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[34]);
                    v[164] = k.op(OpKind::Add, v[161], v[162]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[35].wrapping_sub(v[168])) + 1; v[168] = p[36];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[37];
                    v[168] = p[38];
                    v[199] = p[39];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[40]);
                    c[6] += u64::from(p[41].wrapping_sub(v[167])) + 1; v[167] = p[42];
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[43].wrapping_sub(v[168])) + 1; v[168] = p[44];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[45];
                    v[168] = p[46];
                    v[199] = p[47];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[48]);
                    v[165] = k.op(OpKind::Add, v[164], v[163]);
                    c[6] += u64::from(p[49].wrapping_sub(v[168])) + 1; v[168] = p[50];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[167] = p[51];
                    v[168] = p[52];
                    v[199] = p[53];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[54]);
                    c[6] += u64::from(p[55].wrapping_sub(v[168])) + 1; v[168] = p[56];
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[57];
                    v[199] = p[58];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[59]);
                    v[166] = k.op(OpKind::Sqrt, v[165], v[165]);
                    v[168] = p[60];
                    v[199] = p[61];
                    return cycles.iter().sum();
                }
                10 => {
                    v[199] = p[62];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_1_ENTRY: [u32; 11] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

    fn m_1<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS]) -> u64 {
        let mut cycles = [0u64; 8];
        let c = &mut cycles;
        let b = M_1_ENTRY[v[241] as usize];
        loop {
            match b {
                0 => {
                    c[6] += u64::from(p[63]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[64];
                    v[210] = p[65];
                    v[241] = p[66];
                    return cycles.iter().sum();
                }
                1 => {
                    c[6] += u64::from(p[67]);
                    v[200] = v[238];
                    v[201] = v[239];
                    v[202] = v[240];
                    c[6] += u64::from(p[68].wrapping_sub(v[210])) + 1; v[210] = p[69];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[70].wrapping_sub(v[209])) + 1; v[209] = p[71];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[72];
                    v[209] = p[73];
                    v[241] = p[74];
                    return cycles.iter().sum();
                }
                2 => {
                    c[6] += u64::from(p[75]);
                    c[6] += u64::from(p[76].wrapping_sub(v[210])) + 1; v[210] = p[77];
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[78].wrapping_sub(v[209])) + 1; v[209] = p[79];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[80];
                    v[209] = p[81];
                    v[241] = p[82];
                    return cycles.iter().sum();
                }
                3 => {
                    c[6] += u64::from(p[83]);
                    v[203] = k.op(OpKind::Mul, v[200], v[200]);
                    v[204] = k.op(OpKind::Mul, v[201], v[201]);
                    v[205] = k.op(OpKind::Mul, v[202], v[202]);
                    c[6] += u64::from(p[84].wrapping_sub(v[209])) + 1; v[209] = p[85];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[86];
                    v[209] = p[87];
                    v[241] = p[88];
                    return cycles.iter().sum();
                }
                4 => {
                    c[6] += u64::from(p[89]);
                    c[6] += u64::from(p[90].wrapping_sub(v[209])) + 1; v[209] = p[91];
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[92].wrapping_sub(v[210])) + 1; v[210] = p[93];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[94];
                    v[210] = p[95];
                    v[241] = p[96];
                    return cycles.iter().sum();
                }
                5 => {
                    c[6] += u64::from(p[97]);
                    v[206] = k.op(OpKind::Add, v[203], v[204]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[98].wrapping_sub(v[210])) + 1; v[210] = p[99];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[100];
                    v[210] = p[101];
                    v[241] = p[102];
                    return cycles.iter().sum();
                }
                6 => {
                    c[6] += u64::from(p[103]);
                    c[6] += u64::from(p[104].wrapping_sub(v[209])) + 1; v[209] = p[105];
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[106].wrapping_sub(v[210])) + 1; v[210] = p[107];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[108];
                    v[210] = p[109];
                    v[241] = p[110];
                    return cycles.iter().sum();
                }
                7 => {
                    c[6] += u64::from(p[111]);
                    v[207] = k.op(OpKind::Add, v[206], v[205]);
                    c[6] += u64::from(p[112].wrapping_sub(v[210])) + 1; v[210] = p[113];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[209] = p[114];
                    v[210] = p[115];
                    v[241] = p[116];
                    return cycles.iter().sum();
                }
                8 => {
                    c[6] += u64::from(p[117]);
                    c[6] += u64::from(p[118].wrapping_sub(v[210])) + 1; v[210] = p[119];
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[120];
                    v[241] = p[121];
                    return cycles.iter().sum();
                }
                9 => {
                    c[6] += u64::from(p[122]);
                    v[208] = k.op(OpKind::Sqrt, v[207], v[207]);
                    v[210] = p[123];
                    v[241] = p[124];
                    return cycles.iter().sum();
                }
                10 => {
                    v[241] = p[125];
                    return cycles.iter().sum();
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }

    const M_ENTRY: [u32; 91] = [0, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 2, 1, 4294967295, 4294967295, 4294967295, 3, 5, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 8, 7, 10, 13, 9, 4294967295, 12, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 4294967295, 11, 4294967295, 6, 4294967295];

    pub(super) fn m<K: Alu>(k: K, p: &[u32; PARAMS], v: &mut [u32; SLOTS], c: &mut [u64; 8]) {
        let mut b = M_ENTRY[0];
        const R12: [usize; 25] = [92, 93, 94, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 200, 201, 202, 203, 204, 205, 206, 207, 208, 209, 210];
        let mut r12 = Periodic::new();
        loop {
            match b {
                0 => {
                    c[0] += u64::from(p[126]);
                    c[1] += u64::from(p[127]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[3] = p[128];
                    v[4] = p[129];
                    v[5] = p[130];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[131];
                    v[1] = v[140];
                    v[2] = v[149];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[132];
                    v[1] = v[141];
                    v[2] = v[150];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[133];
                    v[1] = v[142];
                    v[2] = v[151];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[134];
                    v[1] = v[143];
                    v[2] = v[152];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[135];
                    v[1] = v[144];
                    v[2] = v[153];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[136];
                    v[1] = v[145];
                    v[2] = v[154];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[137];
                    v[1] = v[146];
                    v[2] = v[155];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[0] = v[138];
                    v[1] = v[147];
                    v[2] = v[156];
                    v[3] = k.op(OpKind::Add, v[0], v[3]);
                    v[4] = k.op(OpKind::Add, v[1], v[4]);
                    v[5] = k.op(OpKind::Add, v[2], v[5]);
                    v[6] = k.op(OpKind::Mul, v[3], v[121]);
                    v[7] = k.op(OpKind::Mul, v[4], v[121]);
                    v[8] = k.op(OpKind::Mul, v[5], v[121]);
                    v[0] = v[130];
                    v[1] = v[139];
                    v[2] = v[148];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[131];
                    v[18] = p[132];
                    v[19] = p[133];
                    v[20] = p[134];
                    v[21] = p[135];
                    v[22] = p[136];
                    v[23] = p[137];
                    v[24] = p[138];
                    v[25] = p[139];
                    v[26] = p[140];
                    v[27] = p[141];
                    v[28] = p[142];
                    v[29] = p[143];
                    v[30] = p[144];
                    v[31] = p[145];
                    v[32] = p[146];
                    v[33] = p[147];
                    v[34] = p[148];
                    v[35] = p[149];
                    v[36] = p[150];
                    v[37] = p[151];
                    v[38] = p[152];
                    v[39] = p[153];
                    v[40] = p[154];
                    v[41] = p[155];
                    v[42] = p[156];
                    v[43] = p[157];
                    v[44] = p[158];
                    v[45] = p[159];
                    v[46] = p[160];
                    v[47] = p[161];
                    v[48] = p[162];
                    v[49] = p[163];
                    v[50] = p[164];
                    v[51] = p[165];
                    v[52] = p[166];
                    v[53] = p[167];
                    v[54] = p[168];
                    v[55] = p[169];
                    v[56] = p[170];
                    v[57] = p[171];
                    v[58] = p[172];
                    v[59] = p[173];
                    v[60] = p[174];
                    v[61] = p[175];
                    v[62] = p[176];
                    v[63] = p[177];
                    v[64] = p[178];
                    v[65] = p[179];
                    v[66] = p[180];
                    v[67] = p[181];
                    v[68] = p[182];
                    v[69] = p[183];
                    v[70] = p[184];
                    v[71] = p[185];
                    v[72] = p[186];
                    v[73] = p[187];
                    v[74] = p[188];
                    v[75] = p[189];
                    v[76] = p[190];
                    v[77] = p[191];
                    v[78] = p[192];
                    v[79] = p[193];
                    v[80] = p[194];
                    v[81] = p[195];
                    v[82] = p[196];
                    v[83] = p[197];
                    v[84] = p[198];
                    v[85] = p[199];
                    v[86] = p[200];
                    v[87] = p[201];
                    v[88] = p[202];
                    v[89] = p[203];
                    v[90] = p[204];
                    v[91] = p[205];
                    v[92] = p[206];
                    v[93] = p[207];
                    v[94] = p[208];
                    v[95] = p[209];
                    v[96] = p[210];
                    v[97] = p[211];
                    v[98] = p[212];
                    v[99] = p[213];
                    v[100] = p[214];
                    v[101] = p[215];
                    v[102] = p[216];
                    v[103] = p[217];
                    v[104] = p[218];
                    v[105] = p[219];
                    v[106] = p[220];
                    v[107] = p[221];
                    v[108] = p[222];
                    v[109] = p[223];
                    v[110] = p[224];
                    v[111] = p[225];
                    v[112] = p[226];
                    v[113] = p[227];
                    v[114] = p[228];
                    v[115] = p[229];
                    v[116] = p[230];
                    v[117] = p[231];
                    v[118] = p[232];
                    v[119] = p[233];
                    v[120] = p[234];
                    v[199] = p[235];
                    v[241] = p[236];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                1 => {
                    c[1] += u64::from(p[237]);
                    c[2] += u64::from(p[238]);
                    c[2] += u64::from(p[239].wrapping_sub(v[116])) + 1; v[116] = p[240];
                    v[18] = k.op(OpKind::Mul, v[9], v[10]);
                    v[19] = k.op(OpKind::Mul, v[9], v[11]);
                    v[20] = k.op(OpKind::Mul, v[10], v[11]);
                    v[21] = k.op(OpKind::Add, v[21], v[12]);
                    v[22] = k.op(OpKind::Add, v[22], v[13]);
                    v[23] = k.op(OpKind::Add, v[23], v[14]);
                    v[24] = k.op(OpKind::Add, v[24], v[18]);
                    v[25] = k.op(OpKind::Add, v[25], v[19]);
                    v[26] = k.op(OpKind::Add, v[26], v[20]);
                    v[118] = CounterN::next(v[118], p[241]);
                    v[119] = CounterN::next(v[119], p[242]);
                    v[199] = p[243];
                    v[241] = p[244];
                    v[115] = p[245];
                    b = if CMP_EQ::eqs(v[118], p[246]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[247];
                }
                2 => {
                    c[1] += u64::from(p[248]);
                    v[118] = CounterN::next(v[118], p[249]);
                    v[199] = p[250];
                    v[241] = p[251];
                    b = if CMP_EQ::eqs(v[118], p[252]) { 3 } else { 4 };
                    v[0] = Rom9::read(&v[130..], v[118]);
                    v[1] = Rom9::read(&v[139..], v[118]);
                    v[2] = Rom9::read(&v[148..], v[118]);
                    v[116] = p[253];
                }
                3 => {
                    c[2] += u64::from(p[254]);
                    b = if CMP_GT_6::gt(v[119]) { 5 } else { 6 };
                    v[117] = p[255];
                    v[199] = p[256];
                    v[241] = p[257];
                }
                4 => {
                    c[1] += u64::from(p[258]);
                    c[1] += u64::from(p[259].wrapping_sub(v[116])) + 1; v[116] = p[260];
                    v[9] = k.op(OpKind::Sub, v[0], v[6]);
                    v[10] = k.op(OpKind::Sub, v[1], v[7]);
                    v[11] = k.op(OpKind::Sub, v[2], v[8]);
                    v[12] = k.op(OpKind::Mul, v[9], v[9]);
                    v[13] = k.op(OpKind::Mul, v[10], v[10]);
                    v[14] = k.op(OpKind::Mul, v[11], v[11]);
                    v[15] = k.op(OpKind::Add, v[12], v[13]);
                    v[16] = k.op(OpKind::Add, v[15], v[14]);
                    v[17] = k.op(OpKind::Lt, v[16], v[122]);
                    v[17] &= p[261];
                    v[199] = p[262];
                    v[241] = p[263];
                    v[116] = p[264];
                    v[115] = p[265];
                    b = if CMP_EQ::eqs(v[17] & 1, 1) { 1 } else { 2 };
                }
                5 => {
                    c[2] += u64::from(p[266]);
                    c[3] += u64::from(p[267]);
                    c[4] += u64::from(p[268]);
                    c[5] += u64::from(p[269]);
                    c[2] += u64::from(p[270].wrapping_sub(v[117])) + 1; v[117] = p[271];
                    v[243] = CHANGE_K::q(k.format(), v[119]);
                    v[244] = CHANGE_K::q(k.format(), v[119]);
                    v[245] = CHANGE_K::q(k.format(), v[119]);
                    v[246] = CHANGE_K::q(k.format(), v[119]);
                    v[247] = CHANGE_K::q(k.format(), v[119]);
                    v[248] = CHANGE_K::q(k.format(), v[119]);
                    v[27] = k.op(OpKind::Div, v[21], v[243]);
                    v[28] = k.op(OpKind::Div, v[22], v[244]);
                    v[29] = k.op(OpKind::Div, v[23], v[245]);
                    v[30] = k.op(OpKind::Div, v[24], v[246]);
                    v[31] = k.op(OpKind::Div, v[25], v[247]);
                    v[32] = k.op(OpKind::Div, v[26], v[248]);
                    v[33] = k.op(OpKind::Add, v[27], v[28]);
                    v[34] = k.op(OpKind::Add, v[33], v[29]);
                    v[35] = k.op(OpKind::Mul, v[34], v[124]);
                    v[36] = k.op(OpKind::Sub, v[27], v[35]);
                    v[37] = k.op(OpKind::Sub, v[28], v[35]);
                    v[38] = k.op(OpKind::Sub, v[29], v[35]);
                    v[39] = k.op(OpKind::Mul, v[37], v[38]);
                    v[40] = k.op(OpKind::Mul, v[32], v[32]);
                    v[41] = k.op(OpKind::Mul, v[36], v[38]);
                    v[42] = k.op(OpKind::Mul, v[31], v[31]);
                    v[43] = k.op(OpKind::Mul, v[36], v[37]);
                    v[44] = k.op(OpKind::Mul, v[30], v[30]);
                    v[45] = k.op(OpKind::Mul, v[31], v[32]);
                    v[46] = k.op(OpKind::Mul, v[30], v[38]);
                    v[47] = k.op(OpKind::Mul, v[30], v[32]);
                    v[48] = k.op(OpKind::Mul, v[31], v[37]);
                    v[49] = k.op(OpKind::Mul, v[31], v[30]);
                    v[50] = k.op(OpKind::Mul, v[36], v[32]);
                    v[51] = k.op(OpKind::Mul, v[31], v[129]);
                    v[52] = k.op(OpKind::Mul, v[43], v[38]);
                    v[53] = k.op(OpKind::Mul, v[47], v[51]);
                    v[54] = k.op(OpKind::Mul, v[42], v[37]);
                    v[55] = k.op(OpKind::Mul, v[40], v[36]);
                    v[56] = k.op(OpKind::Mul, v[44], v[38]);
                    v[57] = k.op(OpKind::Add, v[52], v[53]);
                    v[58] = k.op(OpKind::Add, v[54], v[55]);
                    v[59] = k.op(OpKind::Add, v[58], v[56]);
                    v[60] = k.op(OpKind::Sub, v[39], v[40]);
                    v[61] = k.op(OpKind::Sub, v[41], v[42]);
                    v[62] = k.op(OpKind::Sub, v[43], v[44]);
                    v[63] = k.op(OpKind::Sub, v[45], v[46]);
                    v[64] = k.op(OpKind::Sub, v[47], v[48]);
                    v[65] = k.op(OpKind::Sub, v[49], v[50]);
                    v[66] = k.op(OpKind::Sub, v[57], v[59]);
                    v[67] = k.op(OpKind::Div, v[60], v[66]);
                    v[68] = k.op(OpKind::Div, v[61], v[66]);
                    v[69] = k.op(OpKind::Div, v[62], v[66]);
                    v[70] = k.op(OpKind::Div, v[63], v[66]);
                    v[71] = k.op(OpKind::Div, v[64], v[66]);
                    v[72] = k.op(OpKind::Div, v[65], v[66]);
                    v[109] = k.op(OpKind::Abs, v[67], v[67]);
                    v[110] = k.op(OpKind::Abs, v[68], v[68]);
                    v[111] = k.op(OpKind::Abs, v[69], v[69]);
                    v[199] = p[272];
                    v[241] = p[273];
                    v[115] = p[274];
                    v[116] = p[275];
                    v[117] = p[276];
                    b = if k.op(OpKind::Lt, v[109], v[110]) & 1 == 1 { 7 } else { 8 };
                }
                6 => {
                    c[7] += u64::from(p[277]);
                    v[112] = p[278];
                    v[113] = p[279];
                    v[114] = p[280];
                    v[199] = p[281];
                    v[241] = p[282];
                    v[157] = p[283];
                    return;
                }
                7 => {
                    c[5] += u64::from(p[284]);
                    b = if k.op(OpKind::Lt, v[110], v[111]) & 1 == 1 { 9 } else { 13 };
                    v[199] = p[285];
                    v[241] = p[286];
                }
                8 => {
                    c[5] += u64::from(p[287]);
                    b = if k.op(OpKind::Lt, v[109], v[111]) & 1 == 1 { 9 } else { 10 };
                    v[199] = p[288];
                    v[241] = p[289];
                }
                9 => {
                    c[5] += u64::from(p[290]);
                    v[73] = v[71];
                    v[74] = v[72];
                    v[75] = v[69];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[291];
                    v[241] = p[292];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[293];
                    v[199] = p[294];
                    v[116] = p[295];
                    v[115] = p[296];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[297];
                    v[241] = p[298];
                    v[116] = p[299];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[300]) { 11 } else { 12 };
                    v[117] = p[301];
                }
                10 => {
                    c[5] += u64::from(p[302]);
                    v[73] = v[67];
                    v[74] = v[70];
                    v[75] = v[71];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[303];
                    v[241] = p[304];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[305];
                    v[199] = p[306];
                    v[116] = p[307];
                    v[115] = p[308];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[309];
                    v[241] = p[310];
                    v[116] = p[311];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[312]) { 11 } else { 12 };
                    v[117] = p[313];
                }
                11 => {
                    c[7] += u64::from(p[314]);
                    c[7] += u64::from(p[315].wrapping_sub(v[117])) + 1; v[117] = p[316];
                    v[112] = k.op(OpKind::Div, v[92], v[99]);
                    v[113] = k.op(OpKind::Div, v[93], v[99]);
                    v[114] = k.op(OpKind::Div, v[94], v[99]);
                    v[199] = p[317];
                    v[241] = p[318];
                    v[157] = p[319];
                    return;
                }
                12 => {
                    r12.visit(v, c, &R12, 120, p[320], p[321]);
                    c[5] += u64::from(p[322]);
                    v[73] = v[92];
                    v[74] = v[93];
                    v[75] = v[94];
                    v[120] = CounterN::next(v[120], p[323]);
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[324];
                    v[241] = p[325];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[326];
                    v[199] = p[327];
                    v[116] = p[328];
                    v[115] = p[329];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[330];
                    v[241] = p[331];
                    v[116] = p[332];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[333]) { 11 } else { 12 };
                    v[117] = p[334];
                }
                13 => {
                    c[5] += u64::from(p[335]);
                    v[73] = v[70];
                    v[74] = v[68];
                    v[75] = v[72];
                    v[196] = v[73];
                    v[197] = v[74];
                    v[198] = v[75];
                    v[199] = p[336];
                    v[241] = p[337];
                    c[6] += m_0(k, p, v) + 1;
                    v[76] = v[166];
                    v[77] = k.op(OpKind::Div, v[73], v[76]);
                    v[78] = k.op(OpKind::Div, v[74], v[76]);
                    v[79] = k.op(OpKind::Div, v[75], v[76]);
                    v[80] = k.op(OpKind::Mul, v[67], v[77]);
                    v[81] = k.op(OpKind::Mul, v[70], v[78]);
                    v[82] = k.op(OpKind::Mul, v[71], v[79]);
                    v[83] = k.op(OpKind::Mul, v[70], v[77]);
                    v[84] = k.op(OpKind::Mul, v[68], v[78]);
                    v[85] = k.op(OpKind::Mul, v[72], v[79]);
                    v[86] = k.op(OpKind::Mul, v[71], v[77]);
                    v[87] = k.op(OpKind::Mul, v[72], v[78]);
                    v[88] = k.op(OpKind::Mul, v[69], v[79]);
                    v[89] = k.op(OpKind::Add, v[80], v[81]);
                    v[90] = k.op(OpKind::Add, v[83], v[84]);
                    v[91] = k.op(OpKind::Add, v[86], v[87]);
                    v[92] = k.op(OpKind::Add, v[89], v[82]);
                    v[93] = k.op(OpKind::Add, v[90], v[85]);
                    v[94] = k.op(OpKind::Add, v[91], v[88]);
                    v[95] = k.op(OpKind::Mul, v[92], v[77]);
                    v[96] = k.op(OpKind::Mul, v[93], v[78]);
                    v[97] = k.op(OpKind::Mul, v[94], v[79]);
                    v[98] = k.op(OpKind::Add, v[95], v[96]);
                    v[99] = k.op(OpKind::Add, v[98], v[97]);
                    v[100] = k.op(OpKind::Mul, v[99], v[77]);
                    v[101] = k.op(OpKind::Mul, v[99], v[78]);
                    v[102] = k.op(OpKind::Mul, v[99], v[79]);
                    v[103] = k.op(OpKind::Sub, v[92], v[100]);
                    v[104] = k.op(OpKind::Sub, v[93], v[101]);
                    v[105] = k.op(OpKind::Sub, v[94], v[102]);
                    v[238] = v[103];
                    v[239] = v[104];
                    v[240] = v[105];
                    v[117] = p[338];
                    v[199] = p[339];
                    v[116] = p[340];
                    v[115] = p[341];
                    c[6] += m_1(k, p, v) + 1;
                    v[106] = v[208];
                    v[107] = k.op(OpKind::Abs, v[99], v[99]);
                    v[108] = k.op(OpKind::Mul, v[107], v[123]);
                    v[242] = u32::from(k.op(OpKind::Le, v[106], v[123]) & 1 == 1);
                    v[115] = p[342];
                    v[241] = p[343];
                    v[116] = p[344];
                    b = if k.op(OpKind::Le, v[106], v[123]) & 1 == 1 { 11 } else if CMP_EQ::eqs(v[120], p[345]) { 11 } else { 12 };
                    v[117] = p[346];
                }
                _ => unreachable!("no block {b}"),
            }
        }
    }
}
