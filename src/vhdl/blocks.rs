//! The basic blocks of thesis 4.3.1 as fixed VHDL: the entities of every
//! [`BlockKind`](crate::blocks::BlockKind), written by hand in `src/vhdl/blocks/` and
//! copied into every emitted set, since they do not depend on the configuration.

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

#[cfg(test)]
mod tests {
    use super::FILES;
    use crate::blocks::BlockKind;

    /// The library holds exactly the entities of the block kinds, each in its kind's file.
    #[test]
    fn the_library_is_the_block_kinds() {
        let mut in_files = Vec::new();
        for (file, text) in FILES {
            for line in text.lines() {
                if let Some(e) = line
                    .strip_prefix("entity ")
                    .and_then(|l| l.strip_suffix(" is"))
                {
                    in_files.push((file.to_string(), e.to_string()));
                }
            }
        }
        let mut listed: Vec<(String, String)> = BlockKind::ALL
            .iter()
            .flat_map(|k| {
                k.entities()
                    .into_iter()
                    .map(|e| (k.vhdl_file().to_string(), e))
            })
            .collect();
        in_files.sort();
        listed.sort();
        assert_eq!(in_files, listed);
    }
}
