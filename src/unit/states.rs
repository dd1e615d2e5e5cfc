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

/// Phases as the thesis's sections name them, for the diagram's clusters.
fn phase_title(p: Phase) -> &'static str {
    match p {
        Phase::Centroid => "centroid (4.3.3.1)",
        Phase::Distance => "distance test (4.3.3.2)",
        Phase::Covariance => "covariance (4.3.3.3)",
        Phase::Shift => "shift (4.3.3.4)",
        Phase::Inverse => "inverse (4.3.3.4, Appendix A)",
        Phase::Eigenvector => "inverse power iteration (4.3.3.4)",
        Phase::Norm => "norm (4.3.3.5)",
        Phase::Output => "output (4.3.3.4)",
    }
}

/// The transitions of state `i` as the configuration leaves them: (target, label), a
/// transition on a configuration bit (a build option) decided, the ones it rules out
/// dropped.
fn transitions(st: &Static, i: u16) -> Vec<(u16, String)> {
    let d = &st.design;
    let row = &d.states[i as usize];
    match &row.next {
        Next::Go(t) => vec![(*t, String::new())],
        Next::Wait { counter, then } => {
            let c = d.counters[*counter as usize].name;
            let t = st.wait_target(i);
            vec![(i, format!("{c} /= {t}")), (*then, format!("{c} = {t}"))]
        }
        Next::Cond(list, default) => {
            let mut out = Vec::new();
            for (c, to) in list {
                let spec = &d.statuses[*c as usize];
                if let engine::StatusExpr::CfgBit(b) = spec.expr {
                    if st.cfg.cfg_bits[usize::from(b)] {
                        out.push((*to, format!("{} (built in)", spec.name)));
                        return out;
                    }
                    continue;
                }
                out.push((*to, spec.name.to_string()));
            }
            out.push((*default, "else".to_string()));
            out
        }
        Next::WaitChild { child, then } => {
            let c = d.children[*child as usize].name;
            vec![(i, "else".to_string()), (*then, format!("{c} DONE"))]
        }
        Next::Halt => vec![(i, String::new())],
    }
}

/// The states reachable from S0 under the configuration (a build option's states only
/// where it is on), in table order.
fn reachable(st: &Static) -> Vec<bool> {
    let mut seen = vec![false; st.design.states.len()];
    let mut todo = vec![0u16];
    while let Some(i) = todo.pop() {
        if std::mem::replace(&mut seen[i as usize], true) {
            continue;
        }
        todo.extend(transitions(st, i).into_iter().map(|(t, _)| t));
    }
    seen
}

/// One block's controller as a Graphviz digraph: a node per reachable state with its
/// thesis name and the signals it asserts (abridged past four), an edge per transition
/// labelled with the status or count that takes it, the phases as clusters.
fn block_dot(st: &Static) -> String {
    use std::fmt::Write;
    let d = &st.design;
    let live = reachable(st);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "// The controller of {}, from the design table (src/unit/design.rs).\n\
         // Render with Graphviz: dot -Tsvg FILE.dot -o FILE.svg",
        d.name
    );
    let _ = writeln!(s, "digraph {} {{", d.name);
    let _ = writeln!(
        s,
        "    graph [rankdir=TB, fontname=\"Helvetica\", labeljust=l];"
    );
    let _ = writeln!(
        s,
        "    node [shape=box, style=rounded, fontname=\"Helvetica\", fontsize=10];"
    );
    let _ = writeln!(s, "    edge [fontname=\"Helvetica\", fontsize=9];");
    let mut phases: Vec<Phase> = Vec::new();
    for (i, row) in d.states.iter().enumerate() {
        if live[i] && !phases.contains(&row.phase) {
            phases.push(row.phase);
        }
    }
    for (n, p) in phases.iter().enumerate() {
        let _ = writeln!(s, "    subgraph cluster_{n} {{");
        let _ = writeln!(s, "        label=\"{}\";", phase_title(*p));
        for (i, row) in d.states.iter().enumerate() {
            if !live[i] || row.phase != *p {
                continue;
            }
            let mut names: Vec<&str> = row.asserts.iter().map(|&a| d.signals[a as usize]).collect();
            let asserts = if names.len() > 4 && names.iter().all(|n| n.starts_with("CLEAR_")) {
                format!("every CLEAR_* ({})", names.len())
            } else if names.len() > 4 {
                let more = names.len() - 3;
                names.truncate(3);
                format!("{}, ... (+{more})", names.join(", "))
            } else {
                names.join(", ")
            };
            let label = if asserts.is_empty() {
                row.name.to_string()
            } else {
                format!("{}\\n{asserts}", row.name)
            };
            let _ = writeln!(s, "        {} [label=\"{label}\"];", row.name);
        }
        let _ = writeln!(s, "    }}");
    }
    for (i, row) in d.states.iter().enumerate() {
        if !live[i] {
            continue;
        }
        for (t, label) in transitions(st, i as u16) {
            let to = d.states[t as usize].name;
            if label.is_empty() {
                let _ = writeln!(s, "    {} -> {to};", row.name);
            } else {
                let _ = writeln!(s, "    {} -> {to} [label=\"{label}\"];", row.name);
            }
        }
    }
    s.push_str("}\n");
    s
}

/// The controllers' state diagrams as Graphviz DOT, one digraph each: NE1, then
/// NORM_COMPUTATION (both instances share one design). Each state carries its thesis
/// name and the signals it asserts, each transition the status that takes it; a
/// transition on a build option is decided by the configuration, so an option's states
/// appear only when it is on.
pub fn state_diagrams_dot(hw: &Hardware) -> Vec<(&'static str, String)> {
    let st = hw.statics();
    let norm = st.child(0);
    vec![
        (st.design.name, block_dot(st)),
        (norm.design.name, block_dot(norm)),
    ]
}
