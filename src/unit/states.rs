//! The controller's state table as Markdown (docs/states.md, written by `cargo xtask
//! regen`).

use super::*;

/// The controller's state table as Markdown: each state, its phase, the signals it asserts,
/// its next state and its cost in cycles under this configuration (docs/states.md).
pub fn state_table_markdown(hw: &Hardware) -> String {
    use std::fmt::Write;
    let st = hw.statics();
    let d = &st.design;
    let l = hw.latency();
    let mut s = String::new();
    let _ = writeln!(s, "| state | phase | asserts | next | cycles | what |");
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for (i, row) in d.states.iter().enumerate() {
        let i = i as u16;
        let asserts: Vec<&str> = if row.name == "S0" {
            vec!["every CLEAR_*"]
        } else {
            row.asserts.iter().map(|&a| d.signals[a as usize]).collect()
        };
        let name = |s: u16| d.states[s as usize].name;
        let (next, cost) = match &row.next {
            Next::Go(t) => (name(*t).to_string(), "1".to_string()),
            Next::Wait { counter, then } => (
                format!(
                    "{} when {} = {}",
                    name(*then),
                    d.counters[*counter as usize].name,
                    st.wait_target(i)
                ),
                format!("{}", st.wait_target(i) + 1),
            ),
            Next::Cond(list, default) => {
                let mut t: Vec<String> = list
                    .iter()
                    .map(|(c, to)| format!("{} if {}", name(*to), d.statuses[*c as usize].name))
                    .collect();
                t.push(format!("else {}", name(*default)));
                (t.join(", "), "1".to_string())
            }
            Next::WaitChild { child, then } => (
                format!(
                    "{} when {} is DONE",
                    name(*then),
                    d.children[*child as usize].name
                ),
                format!("{}", l.norm_wait),
            ),
            Next::Halt => ("stays".to_string(), "-".to_string()),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            row.name,
            row.phase.name(),
            asserts.join(", "),
            next,
            cost,
            row.doc
        );
    }
    s
}
