//! The behavioural models of the IP cores, `hdl/cores/fp_add.vhd` ... `fp_le.vhd`, and the
//! top entity of their bench, `hdl/tb/tb_fp_cores.vhd`, written from one list of the core
//! kinds, [`CORES`].
//!
//! Each model is a thin entity with the ports of Intel's ALTERA_FP_FUNCTIONS core of its
//! name around the pipeline `fp_pipe` and a function of `fp_pkg` (both written by hand, in
//! `hdl/cores/`): in Quartus, the generated Intel core of the same name and ports replaces
//! the file. The datapath instantiates the cores by [`super::core_entity`], which reads the
//! same list.

use std::fmt::Write as _;

use crate::arith::OpKind;
use crate::ip::thesis_latency;
use crate::vectors::GeneratedFile;

/// The command that rewrites the core models (see [`model_files`]), with every other
/// generated file.
pub const COMMAND: &str = "cargo xtask regen";

/// One kind of IP core as its VHDL model has it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CoreModel {
    /// The operation.
    pub kind: OpKind,
    /// The entity: Intel's name of the ALTERA_FP_FUNCTIONS function.
    pub entity: &'static str,
    /// What the core computes, as its file's first comment line says it.
    pub what: &'static str,
    /// The `fp_pkg` function that computes `q`.
    pub function: &'static str,
    /// Whether the core has a `b` operand (square root and absolute value do not).
    pub has_b: bool,
    /// The width of `q`: one bit for a comparator, a word otherwise.
    pub q_bits: u32,
}

const fn model(
    kind: OpKind,
    entity: &'static str,
    what: &'static str,
    function: &'static str,
    has_b: bool,
    q_bits: u32,
) -> CoreModel {
    CoreModel {
        kind,
        entity,
        what,
        function,
        has_b,
        q_bits,
    }
}

/// Every core kind, in the order of [`OpKind::ALL`] (so `kind as usize` indexes it).
#[rustfmt::skip]
pub const CORES: [CoreModel; 8] = [
    model(OpKind::Add, "fp_add", "adder (a + b)", "fp32_add", true, 32),
    model(OpKind::Sub, "fp_sub", "subtractor (a - b)", "fp32_sub", true, 32),
    model(OpKind::Mul, "fp_mul", "multiplier (a * b)", "fp32_mul", true, 32),
    model(OpKind::Div, "fp_div", "divider (a / b)", "fp32_div", true, 32),
    model(OpKind::Sqrt, "fp_sqrt", "square root (sqrt(a))", "fp32_sqrt", false, 32),
    model(OpKind::Abs, "fp_abs", "absolute value (|a|)", "fp32_abs", false, 32),
    model(OpKind::Lt, "fp_lt", "comparator, less-than output (a < b)", "fp32_lt", true, 1),
    model(OpKind::Le, "fp_le", "comparator, less-or-equal output (a <= b)", "fp32_le", true, 1),
];

/// The model of `kind`.
pub fn core_model(kind: OpKind) -> &'static CoreModel {
    &CORES[kind as usize]
}

/// The generated files, by path relative to `hdl/`: `cores/<entity>.vhd` for every core
/// of [`CORES`] and `tb/tb_fp_cores.vhd`. The staleness test of the generated files
/// fails when the committed ones differ; [`COMMAND`] rewrites them.
pub fn model_files() -> Vec<GeneratedFile> {
    let mut files: Vec<GeneratedFile> = CORES
        .iter()
        .map(|c| GeneratedFile {
            path: format!("cores/{}.vhd", c.entity),
            contents: model_text(c),
        })
        .collect();
    files.push(GeneratedFile {
        path: "tb/tb_fp_cores.vhd".into(),
        contents: bench_top(),
    });
    files
}

/// The comment line that marks a generated file.
fn generated_line() -> String {
    format!(
        "-- Generated from the core list of src/vhdl/cores.rs; do not edit. Rewritten by\n--   {COMMAND}\n"
    )
}

/// One core's model: its entity with Intel's ports and an architecture feeding its
/// function into `fp_pipe`.
fn model_text(c: &CoreModel) -> String {
    let e = c.entity;
    let mut s = format!("-- {e}: the ALTERA_FP_FUNCTIONS {}, binary32.\n", c.what);
    s.push_str(&generated_line());
    let _ = write!(
        s,
        "-- A behavioural model for simulation: in Quartus, the ALTERA_FP_FUNCTIONS core generated\n\
         -- under this entity name with the same ports (and the same latency) replaces this file.\n\
         --\n\
         -- The arithmetic is fp_pkg's ({f}, bit-exact with normal-rtl's Arith::op), the\n\
         -- timing fp_pipe's (normal-rtl's IpCore): the result enters a LATENCY-stage pipeline on\n\
         -- each rising edge of clk with en = '1'; areset clears it.\n\n\
         library ieee;\nuse ieee.std_logic_1164.all;\nuse work.fp_pkg.all;\n\n\
         entity {e} is\n    generic (LATENCY : positive);\n    port (\n\
         \x20       clk    : in  std_logic;\n\
         \x20       areset : in  std_logic;\n\
         \x20       en     : in  std_logic;\n\
         \x20       a      : in  std_logic_vector(31 downto 0);\n",
        f = c.function
    );
    if c.has_b {
        s.push_str("        b      : in  std_logic_vector(31 downto 0);\n");
    }
    let operands = if c.has_b { "a, b" } else { "a" };
    let w = c.q_bits;
    if w == 1 {
        // The function returns a std_logic; the port, as Intel's, is a one-bit vector.
        s.push_str("        -- Named as Intel's compare function names its one-bit result.\n");
    }
    let _ = writeln!(
        s,
        "        q      : out std_logic_vector({} downto 0) := (others => '0')\n    );\nend entity;\n",
        w - 1
    );
    let _ = writeln!(s, "architecture behavioural of {e} is");
    let d = if w == 1 {
        let _ = write!(
            s,
            "    signal d : std_logic_vector(0 downto 0);\nbegin\n    d(0) <= {}({operands});\n",
            c.function
        );
        "d".to_string()
    } else {
        s.push_str("begin\n");
        format!("{}({operands})", c.function)
    };
    let _ = write!(
        s,
        "    pipe : entity work.fp_pipe\n        generic map (LATENCY => LATENCY, WIDTH => {w})\n\
         \x20       port map (clk => clk, areset => areset, en => en, d => {d}, q => q);\n\
         end architecture;\n"
    );
    s
}

/// The bench's top entity: every core at the thesis's latency, each with an
/// `fp_core_check` (`hdl/tb/fp_core_check.vhd`) driving its inputs and reading its `q`,
/// all on one clock.
fn bench_top() -> String {
    let n = CORES.len();
    let mut s = String::from(
        "-- tb_fp_cores: every core model of hdl/cores/ at the thesis's latency (4.3.2,\n\
         -- normal_rtl::ip::thesis_latency), each driven and checked by an fp_core_check\n\
         -- (fp_core_check.vhd), all on one clock, which stops when every check is done.\n\
         -- hdl/run_cores.sh runs it.\n",
    );
    s.push_str(&generated_line());
    let _ = write!(
        s,
        "\n\
         library ieee;\nuse ieee.std_logic_1164.all;\n\n\
         entity tb_fp_cores is\n    generic (DIR : string := \".\");\nend entity;\n\n\
         architecture bench of tb_fp_cores is\n\
         \x20   subtype word is std_logic_vector(31 downto 0);\n\
         \x20   type word_array is array (1 to {n}) of word;\n\
         \x20   signal clk : std_logic := '0';\n\
         \x20   signal done : boolean_vector(1 to {n});\n\
         \x20   signal areset, en : std_logic_vector(1 to {n});\n\
         \x20   -- A comparator's one-bit q is q(i)(0), the rest of its word 0.\n\
         \x20   signal a, b, q : word_array;\nbegin\n"
    );
    for (i, c) in CORES.iter().enumerate() {
        let i = i + 1;
        let (e, l) = (c.entity, thesis_latency(c.kind));
        let b = if c.has_b {
            format!(" b => b({i}),")
        } else {
            String::new()
        };
        let q = if c.q_bits == 1 {
            format!("q({i})(0 downto 0)")
        } else {
            format!("q({i})")
        };
        let _ = write!(
            s,
            "    check_{e} : entity work.fp_core_check generic map (\"{e}\", {l}, DIR)\n\
             \x20       port map (clk, areset({i}), en({i}), a({i}), b({i}), q({i}), done({i}));\n\
             \x20   core_{e} : entity work.{e} generic map (LATENCY => {l})\n\
             \x20       port map (clk => clk, areset => areset({i}), en => en({i}), a => a({i}),{b}\n\
             \x20                 q => {q});\n"
        );
        if c.q_bits == 1 {
            let _ = writeln!(s, "    q({i})(31 downto 1) <= (others => '0');");
        }
    }
    s.push_str(
        "\n    process\n    begin\n        while done /= (done'range => true) loop\n\
         \x20           clk <= '0';\n            wait for 5 ns;\n            clk <= '1';\n\
         \x20           wait for 5 ns;\n        end loop;\n        report \"tb_fp_cores: done\";\n\
         \x20       wait;\n    end process;\nend architecture;\n",
    );
    s
}

#[cfg(test)]
mod tests {
    use super::{CORES, core_model};
    use crate::arith::OpKind;

    /// `core_model` indexes the list by `kind as usize`, which holds only in this order.
    #[test]
    fn the_list_is_in_the_order_of_the_kinds() {
        for k in OpKind::ALL {
            assert_eq!(core_model(k).kind, k);
        }
        assert_eq!(CORES.len(), OpKind::ALL.len());
    }
}
