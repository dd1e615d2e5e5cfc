//! The controller's state table and state diagrams (docs/states.md and docs/states_*.dot
//! are them, as `cargo xtask regen` writes them; `regen::every_generated_file_is_current`
//! checks that the committed copies are current).

use std::collections::{BTreeMap, BTreeSet};

use normal_rtl::unit::{
    Config, Hardware, SigmaMode, StartVector, state_diagrams_dot, state_table_markdown,
};

#[test]
fn every_wait_state_costs_its_latency_plus_one() {
    let hw = Hardware::new(&Config::default()).unwrap();
    let table = state_table_markdown(&hw);
    // Every wait state costs its latency + 1: the adder's wait is 8 cycles (thesis 4.3.2: 7).
    assert!(
        table.contains("| C_ADD | centroid | EN_ADDER1, INC_OP1 | C_ACC when OP1_CNT = 7 | 8 |")
    );
    // The divider's wait is 17 (thesis 4.3.2: 16).
    assert!(table.contains("OP3_CNT = 16 | 17 |"), "{table}");
}

/// The configuration bits a transition may test, as the table names their statuses.
fn cfg_status(c: &Config, status: &str) -> Option<bool> {
    match status {
        "SIGMA_TRACE" => Some(c.params.sigma_mode == SigmaMode::Trace),
        "START_DATA" => Some(c.params.start_vector == StartVector::Data),
        _ => None,
    }
}

/// Each state of the Markdown table with the targets its "next" column names under `c`
/// (a wait or a halt also stays where it is; a test of a build option is decided).
fn table_edges(c: &Config, table: &str) -> BTreeMap<String, BTreeSet<String>> {
    let mut out = BTreeMap::new();
    for line in table.lines().skip(2) {
        let cols: Vec<&str> = line.split(" | ").collect();
        let state = cols[0].trim_start_matches("| ").to_string();
        let next = cols[3];
        let mut to = BTreeSet::new();
        if next == "stays" {
            to.insert(state.clone());
        } else if let Some((t, _)) = next.split_once(" when ") {
            to.insert(t.to_string());
            to.insert(state.clone());
        } else if next.contains(" if ") {
            for part in next.split(", ") {
                if let Some(d) = part.strip_prefix("else ") {
                    to.insert(d.to_string());
                    break;
                }
                let (t, status) = part.split_once(" if ").unwrap();
                match cfg_status(c, status) {
                    Some(true) => {
                        to.insert(t.to_string());
                        break;
                    }
                    Some(false) => {}
                    None => {
                        to.insert(t.to_string());
                    }
                }
            }
        } else {
            to.insert(next.to_string());
        }
        out.insert(state, to);
    }
    out
}

/// The nodes and edges of one DOT digraph.
fn dot_graph(dot: &str) -> (BTreeSet<String>, BTreeMap<String, BTreeSet<String>>) {
    let (mut nodes, mut edges) = (BTreeSet::new(), BTreeMap::<String, BTreeSet<String>>::new());
    for line in dot.lines().map(str::trim) {
        if let Some((a, rest)) = line.split_once(" -> ") {
            let b = rest.split([' ', ';']).next().unwrap();
            edges
                .entry(a.to_string())
                .or_default()
                .insert(b.to_string());
        } else if let Some((n, _)) = line.split_once(" [label=") {
            nodes.insert(n.to_string());
        }
    }
    (nodes, edges)
}

/// The state diagram of NE1 lists every state the configuration reaches from S0 and every
/// transition of the table from it, as the Markdown table (another rendering of the same
/// rows) gives them; an option's states appear only when it is on, and between the
/// thesis's configuration and the one with both options every state of the table appears.
#[test]
fn the_state_diagram_lists_every_state_and_transition_of_the_table() {
    let mut options = Config::default();
    options.params.sigma_mode = SigmaMode::Trace;
    options.params.start_vector = StartVector::Data;
    let mut seen = BTreeSet::new();
    let mut all = BTreeSet::new();
    for c in [Config::default(), options] {
        let hw = Hardware::new(&c).unwrap();
        let table = table_edges(&c, &state_table_markdown(&hw));
        all.extend(table.keys().cloned());
        let dots = state_diagrams_dot(&hw);
        assert_eq!(dots[0].0, "NE1");
        assert_eq!(dots[1].0, "NORM_COMPUTATION");
        let (nodes, edges) = dot_graph(&dots[0].1);
        // What the table reaches from S0 under this configuration.
        let mut reach = BTreeSet::new();
        let mut todo = vec!["S0".to_string()];
        while let Some(s) = todo.pop() {
            if reach.insert(s.clone()) {
                todo.extend(table[&s].iter().cloned());
            }
        }
        assert_eq!(nodes, reach, "{c:?}");
        for s in &nodes {
            assert_eq!(edges.get(s), Some(&table[s]), "transitions of {s}, {c:?}");
        }
        assert_eq!(edges.len(), nodes.len());
        seen.extend(nodes);
    }
    assert_eq!(seen, all);
    // The trace shift's and the data start's own states are drawn only with the options.
    let thesis = &state_diagrams_dot(&Hardware::new(&Config::default()).unwrap())[0].1;
    for s in ["SV_CLR", "E_START_X"] {
        assert!(all.contains(s), "{s}");
        assert!(
            !thesis.contains(&format!("    {s} [")),
            "{s} in the thesis's diagram"
        );
    }
}

/// NORM_COMPUTATION's diagram: its eleven states, waiting for START in S0.
#[test]
fn the_norm_computation_diagram_waits_for_start() {
    let dots = state_diagrams_dot(&Hardware::new(&Config::default()).unwrap());
    let (nodes, edges) = dot_graph(&dots[1].1);
    assert_eq!(nodes.len(), 11, "{nodes:?}");
    assert!(dots[1].1.contains("S0 -> N_LOAD [label=\"START\"]"));
    assert_eq!(
        edges["S0"],
        BTreeSet::from(["S0".to_string(), "N_LOAD".to_string()])
    );
}
