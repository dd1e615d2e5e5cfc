//! docs/states.md is the controller's state table as the code builds it.

#[test]
fn state_table_document_is_current() {
    let hw = normal_rtl::unit::Hardware::new(&normal_rtl::unit::Config::default()).unwrap();
    let now = normal_rtl::unit::state_table_markdown(&hw);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/states.md");
    let doc = std::fs::read_to_string(path).unwrap();
    assert!(
        doc == now,
        "docs/states.md is stale: regenerate with `cargo run --release -- thesis --states > docs/states.md`"
    );
    // Every wait state costs its latency + 1: the adder's wait is 8 cycles (thesis 4.3.2: 7).
    assert!(now.contains("| C_ADD | centroid | EN_ADDER1, INC_OP1 | C_ACC when OP1_CNT = 7 | 8 |"));
}
