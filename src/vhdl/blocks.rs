//! The basic blocks of thesis 4.3.1 as fixed VHDL: one entity per block type, written by
//! hand in `src/vhdl/blocks/` and copied into every emitted set, since they do not depend
//! on the configuration.

/// File name and text of each basic-block file, the package first (the ROMs use it).
pub const FILES: [(&str, &str); 7] = [
    ("normal_rtl_types.vhd", include_str!("blocks/types.vhd")),
    ("regn.vhd", include_str!("blocks/regn.vhd")),
    ("counters.vhd", include_str!("blocks/counters.vhd")),
    ("comparators.vhd", include_str!("blocks/comparators.vhd")),
    ("multiplexers.vhd", include_str!("blocks/multiplexers.vhd")),
    ("roms.vhd", include_str!("blocks/roms.vhd")),
    ("change_k.vhd", include_str!("blocks/change_k.vhd")),
];

/// The equality comparators the thesis names (4.3.1.3), `CMP_<K>`; another constant
/// takes the generic `CMP_EQ`.
pub const THESIS_CMP: [u32; 9] = [0, 1, 2, 7, 8, 9, 10, 16, 255];

/// The thesis's counter widths (4.3.1.2), `Counter<N>`; another width takes the generic
/// `CounterN`.
pub const THESIS_COUNTERS: [u32; 4] = [3, 4, 5, 8];
