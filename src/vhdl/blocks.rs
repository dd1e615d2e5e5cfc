//! The basic blocks of thesis 4.3.1 as fixed VHDL: the entities of every
//! [`BlockKind`](crate::blocks::BlockKind), copied into every emitted set, since they do
//! not depend on the configuration. The generic bodies are written by hand in
//! `src/vhdl/blocks/`; the thesis-named entities that only fix a generic of one (Counter3
//! ... Counter8 around CounterN, X_ROM, Y_ROM, Z_ROM around ROM9) are written here, from
//! the lists the model names them by, after the body in the same file.

use std::fmt::Write as _;

use crate::blocks::CounterN;
use crate::vectors::ROMS;

/// File name and hand-written text of each basic-block file, the package first (the ROMs
/// use it).
const FILES: [(&str, &str); 7] = [
    ("normal_rtl_types.vhd", include_str!("blocks/types.vhd")),
    ("regn.vhd", include_str!("blocks/regn.vhd")),
    ("counters.vhd", include_str!("blocks/counters.vhd")),
    ("comparators.vhd", include_str!("blocks/comparators.vhd")),
    ("multiplexers.vhd", include_str!("blocks/multiplexers.vhd")),
    ("roms.vhd", include_str!("blocks/roms.vhd")),
    ("change_k.vhd", include_str!("blocks/change_k.vhd")),
];

/// File name and emitted text of each basic-block file, in analysis order: the
/// hand-written text followed by the file's thesis-named wrappers.
pub fn files() -> Vec<(&'static str, String)> {
    FILES
        .iter()
        .map(|&(name, text)| (name, format!("{text}{}", wrappers(name))))
        .collect()
}

/// The thesis-named entities of `file` around its generic body (none for most files).
fn wrappers(file: &str) -> String {
    let mut s = String::new();
    match file {
        "counters.vhd" => {
            for bits in CounterN::THESIS_WIDTHS {
                let ports = format!(
                    "    Clk : in  std_logic;\n    Rst : in  std_logic;\n    Ld  : in  std_logic;\n\
                     \x20   I   : out std_logic_vector({} downto 0) := (others => '0'));\n",
                    bits - 1
                );
                let body = format!(
                    "  COUNT : entity work.CounterN generic map (N => {bits}) port map (Clk, Rst, Ld, I);\n"
                );
                s += &wrapper("", &CounterN::entity(bits), None, &ports, &body);
            }
        }
        "roms.vhd" => {
            for (generic, entity, _) in ROMS {
                let ports = "    Address : in  std_logic_vector(3 downto 0);\n    Q       : out ROM_WORD := (others => '0'));\n";
                let body = format!(
                    "  ROM : entity work.ROM9 generic map (WORDS => {generic}) port map (Address, Q);\n"
                );
                let decl = format!("{generic} : ROM_ARRAY");
                s += &wrapper(
                    "use work.normal_rtl_types.all;\n",
                    entity,
                    Some(&decl),
                    ports,
                    &body,
                );
            }
        }
        _ => {}
    }
    s
}

/// An entity with `generic` (if any) and `ports` whose architecture is `body`, after a
/// blank line; `uses` are the clauses beyond `std_logic_1164`.
fn wrapper(uses: &str, entity: &str, generic: Option<&str>, ports: &str, body: &str) -> String {
    let mut s =
        format!("\nlibrary ieee;\nuse ieee.std_logic_1164.all;\n{uses}\nentity {entity} is\n");
    if let Some(g) = generic {
        let _ = writeln!(s, "  generic ({g});");
    }
    let _ = write!(
        s,
        "  port (\n{ports}end entity {entity};\n\narchitecture rtl of {entity} is\nbegin\n{body}end architecture rtl;\n"
    );
    s
}

#[cfg(test)]
mod tests {
    use super::files;
    use crate::blocks::BlockKind;

    /// The entities declared in `text`.
    fn entities(text: &str) -> Vec<String> {
        text.lines()
            .filter_map(|l| l.strip_prefix("entity ")?.strip_suffix(" is"))
            .map(str::to_string)
            .collect()
    }

    /// The emitted library holds exactly the entities of the block kinds, each once and in
    /// its kind's file (so no wrapper repeats a hand-written entity).
    #[test]
    fn the_library_is_the_block_kinds() {
        let mut in_files: Vec<(String, String)> = files()
            .iter()
            .flat_map(|(f, t)| entities(t).into_iter().map(|e| (f.to_string(), e)))
            .collect();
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
