//! The controller's state table (docs/states.md is it, as `cargo xtask regen` writes it;
//! `regen::every_generated_file_is_current` checks that the committed copy is current).

#[test]
fn every_wait_state_costs_its_latency_plus_one() {
    let hw = normal_rtl::unit::Hardware::new(&normal_rtl::unit::Config::default()).unwrap();
    let table = normal_rtl::unit::state_table_markdown(&hw);
    // Every wait state costs its latency + 1: the adder's wait is 8 cycles (thesis 4.3.2: 7).
    assert!(
        table.contains("| C_ADD | centroid | EN_ADDER1, INC_OP1 | C_ACC when OP1_CNT = 7 | 8 |")
    );
    // The divider's wait is 17 (thesis 4.3.2: 16).
    assert!(table.contains("OP3_CNT = 16 | 17 |"), "{table}");
}
