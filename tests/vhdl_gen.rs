//! The emitted VHDL follows the design tables and the configuration. (That the committed
//! hdl/gen/ is current is `regen::every_generated_file_is_current`'s to check; its
//! behaviour is checked by GHDL: hdl/cosim.sh.)

use std::collections::BTreeMap;
use std::process::Command;

use normal_rtl::arith::Format;
use normal_rtl::unit::{Config, Hardware, NameKind, SigmaMode, StopRule, state_table_markdown};
use normal_rtl::vhdl::emit;

fn emitted(c: &Config) -> BTreeMap<String, String> {
    emit(&Hardware::new(c).unwrap())
        .unwrap()
        .into_iter()
        .map(|f| (f.path, f.contents))
        .collect()
}

/// The core models of hdl/cores/ are one per kind of core the design uses, beside the two
/// hand-written files; `regen::every_generated_file_is_current` checks that the committed
/// ones are current and that no model of a dropped kind is left.
#[test]
fn one_core_model_per_kind() {
    let files = normal_rtl::vhdl::cores::model_files();
    let mut listed: Vec<&str> = files
        .iter()
        .map(|f| f.path.as_str())
        .filter(|p| p.starts_with("cores/fp_"))
        .collect();
    listed.sort();
    // Thesis 4.3.2: adder, subtractor, multiplier, divider, square root, absolute value,
    // and the comparator as LT and LE.
    assert_eq!(
        listed,
        [
            "cores/fp_abs.vhd",
            "cores/fp_add.vhd",
            "cores/fp_div.vhd",
            "cores/fp_le.vhd",
            "cores/fp_lt.vhd",
            "cores/fp_mul.vhd",
            "cores/fp_sqrt.vhd",
            "cores/fp_sub.vhd"
        ]
    );
    assert!(files.iter().any(|f| f.path == "tb/tb_fp_cores.vhd"));
}

/// Every register, core and counter of both blocks (as the model names them) is an
/// instance under its own name, every state of the unit a row of its controller's case
/// statements, every control signal an output of a controller.
#[test]
fn every_table_entry_is_in_the_vhdl() {
    let f = emitted(&Config::default());
    let hw = Hardware::new(&Config::default()).unwrap();
    let mut seen = 0;
    for n in hw.unit().names() {
        // NORM_COMPUTATION's names are scoped by the first instance.
        let (dp, ctl, name) = match n.name.strip_prefix("NORM_COMPUTATION_EV0.") {
            Some(inner) => (
                &f["norm_computation_datapath.vhd"],
                &f["norm_computation_controller.vhd"],
                inner.to_string(),
            ),
            None if n.name.contains('.') => continue,
            None => (
                &f["ne1_datapath.vhd"],
                &f["ne1_controller.vhd"],
                n.name.clone(),
            ),
        };
        let want = match n.kind {
            NameKind::Register => format!(
                "  {name} : entity work.RegN generic map (N => {})\n    port map (Clk => CLOCK, Rst => CLEAR_",
                n.width
            ),
            NameKind::Core => format!("  {name} : fp_"),
            NameKind::Counter => format!("  {name} : entity work.Counter"),
            NameKind::Control => {
                assert!(ctl.contains(&format!("    {name} <= '0';")), "{name}");
                seen += 1;
                continue;
            }
            _ => continue,
        };
        assert!(dp.contains(&want), "{}: {want}", n.name);
        seen += 1;
    }
    assert!(seen > 400, "{seen} names");
    let table = state_table_markdown(&hw);
    let ctl = &f["ne1_controller.vhd"];
    let mut states = 0;
    for row in table.lines().skip(2) {
        let name = row.split('|').nth(1).unwrap().trim().trim_matches('`');
        assert_eq!(
            ctl.matches(&format!("      when ST_{name} =>")).count(),
            2,
            "state {name} in the next-state and the output case"
        );
        states += 1;
    }
    assert_eq!(ctl.matches("      when ST_").count(), 2 * states);
    // The thesis's comparators by their names, with the thesis's constants.
    let dp = &f["ne1_datapath.vhd"];
    for (label, block) in [
        ("I_CMP_9", "CMP_9"),
        ("OP1_CMP_7", "CMP_7"),
        ("OP2_CMP_10", "CMP_10"),
        ("OP3_CMP_16", "CMP_16"),
        ("N_CMP_255", "CMP_255"),
        ("K_CMP_6", "CMP_GT_6"),
        ("RESULT1_CMP_1", "CMP_1"),
    ] {
        assert!(
            dp.contains(&format!("  {label} : entity work.{block}")),
            "{label}"
        );
    }
    for m in [
        "MUX_EV0_1",
        "MUX_EV0_2",
        "MUX_EV0_3",
        "ROMx",
        "ROMy",
        "ROMz",
        "CHANGE_K",
    ] {
        assert!(dp.contains(&format!("  {m} : entity work.")), "{m}");
    }
    // Two NORM_COMPUTATION instances of one entity.
    assert_eq!(dp.matches(": entity work.NORM_COMPUTATION\n").count(), 2);
    let ctl = &f["ne1_controller.vhd"];
    // C_ADD waits for OP1_EQS_7 (7 = the adders' latency).
    assert!(ctl.contains(
        "      when ST_C_ADD => -- ADDx..z: XC1 + XI until OP1_EQS_7\n        if OP1_EQS_7 = '1' then\n          NEXT_STATE <= ST_C_ACC;"
    ));
    let norm = &f["norm_computation_controller.vhd"];
    assert!(norm.contains("    if START = '0' then\n      NEXT_STATE <= ST_S0;"));
}

/// The configuration reaches the VHDL: latencies, N_MAX, the build options, constants.
#[test]
fn the_configuration_is_in_the_vhdl() {
    let mut c = Config::default();
    c.params.n_max = 4;
    c.params.stop_rule = StopRule::Absolute;
    c.params.sigma_mode = SigmaMode::Trace;
    c.params.d_thr = 0.5;
    c.latencies.add = 5;
    c.latencies.overrides.push(("DIV4_1".into(), 20));
    let f = emitted(&c);
    let dp = &f["ne1_datapath.vhd"];
    assert!(dp.contains("  N_CMP_255 : entity work.CMP_EQ generic map (N => 8, K => 3)"));
    assert!(dp.contains("  OP1_CMP_7 : entity work.CMP_EQ generic map (N => 3, K => 5)"));
    assert!(dp.contains("  ADDx : fp_add generic map (LATENCY => 5)"));
    assert!(dp.contains("  DIV4_1 : fp_div generic map (LATENCY => 20)"));
    assert!(dp.contains("  DIV4_2 : fp_div generic map (LATENCY => 16)"));
    // INV_D4 waits for DIV4_1, 20 edges: a comparator of its own, OP3_CNT 5 bits still.
    assert!(dp.contains("  OP3_CMP_20 : entity work.CMP_EQ generic map (N => 5, K => 20)"));
    assert!(
        f["ne1_controller.vhd"]
            .contains("        if OP3_EQS_20 = '1' then\n          NEXT_STATE <= ST_INV_D4_ST;")
    );
    assert!(dp.contains("  constant CFG_ABSOLUTE_STOP : std_logic := '1';"));
    assert!(dp.contains("  constant CFG_SIGMA_TRACE : std_logic := '1';"));
    let d2 = (0.5f64 * 0.5) as f32;
    assert!(dp.contains(&format!(
        "  constant CONSTANT_2 : std_logic_vector(31 downto 0) := x\"{:08X}\";",
        d2.to_bits()
    )));
    assert!(
        f["norm_computation_datapath.vhd"].contains("ADDER1 : fp_add generic map (LATENCY => 5)")
    );
    // A divider of 40 cycles does not fit OP3_CNT's 5 bits: a 6-bit CounterN.
    let mut c = Config::default();
    c.latencies.div = 40;
    let dp = &emitted(&c)["ne1_datapath.vhd"];
    assert!(dp.contains("  OP3_CNT : entity work.CounterN generic map (N => 6)"));
    assert!(dp.contains("  OP3_CMP_16 : entity work.CMP_EQ generic map (N => 6, K => 40)"));
}

#[test]
fn formats_other_than_binary32_are_refused() {
    let mut c = Config::default();
    c.arith.format = Format::Binary16;
    let e = emit(&Hardware::new(&c).unwrap()).unwrap_err();
    assert!(e.0.contains("binary32"), "{e}");
    let out = Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args(["vhdl", "--out", "/nonexistent/x", "--format", "bfloat16"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("binary32"));
}
