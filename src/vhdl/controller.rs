//! A block's controller entity: one state machine whose states are the rows of the design
//! table, in the table's order.
//!
//! The state register is reset asynchronously to S0 (IDLE in the loadable unit) by RESET and otherwise takes the next
//! state on the rising edge of CLOCK. The next state follows each row's transition (a
//! wait stays until the comparator on its counter reads '1', a child wait until the
//! child's DONE); a gated block (a child) goes to S0 whenever its START is low. The
//! control signals are functions of the state alone, '1' exactly in the rows that assert
//! them. `STATE`, the state's row number, shows the state in waveform viewers and VCD
//! files, which cannot show an enumeration.

use std::fmt::Write as _;

use super::names::Region;
use super::{Block, VhdlError, controller_statuses, port_list, start_name, state_bits};
use crate::unit::engine::Next;

/// The enumeration literal of a state: the table's name after `ST_`, so that a state
/// called DONE and the DONE signal can both exist.
fn literal(name: &str) -> String {
    format!("ST_{name}")
}

/// The controller entity of block `b`.
pub(crate) fn emit(b: &Block, header: &str) -> Result<String, VhdlError> {
    let d = b.design();
    let name = format!("{}_CONTROLLER", b.prefix);
    let mut region = Region::new(format!("entity {name}"));
    let mut ports: Vec<(String, &str, String)> = vec![
        ("CLOCK".into(), "in", "std_logic".into()),
        ("RESET".into(), "in", "std_logic".into()),
    ];
    let start = start_name(d);
    if b.has_start() {
        ports.push((start.into(), "in", "std_logic".into()));
    }
    let statuses = controller_statuses(b);
    for s in &statuses {
        ports.push((s.clone(), "in", "std_logic".into()));
    }
    for s in &d.signals {
        ports.push((s.to_string(), "out", "std_logic".into()));
    }
    for p in &ports {
        region.declare(&p.0)?;
    }
    for n in ["STATE_TYPE", "CURRENT_STATE", "NEXT_STATE", "STATE"] {
        region.declare(n)?;
    }
    for s in &d.states {
        region.declare(&literal(s.name))?;
    }
    let bits = state_bits(d.states.len());
    let lits: Vec<String> = d.states.iter().map(|s| literal(s.name)).collect();

    let mut s = String::new();
    let _ = writeln!(
        s,
        "-- {name}: the controller of {}, one state machine, its states the rows of the\n\
         -- design table in order (STATE is the row number).",
        d.name
    );
    s.push_str(header);
    s.push_str("\nlibrary ieee;\nuse ieee.std_logic_1164.all;\nuse ieee.numeric_std.all;\n\n");
    let _ = write!(
        s,
        "entity {name} is\n  port (\n{}\n  );\nend entity {name};\n\narchitecture fsm of {name} is\n",
        port_list(&ports)
    );
    let _ = writeln!(
        s,
        "  type STATE_TYPE is (\n    {});",
        lits.chunks(6)
            .map(|c| c.join(", "))
            .collect::<Vec<_>>()
            .join(",\n    ")
    );
    let _ = writeln!(
        s,
        "  signal CURRENT_STATE : STATE_TYPE := {};\n  signal NEXT_STATE : STATE_TYPE;\n  \
         -- The row number of CURRENT_STATE, for VCD files and waveform viewers.\n  \
         signal STATE : {};\nbegin\n",
        lits[d.reset_state as usize],
        super::slv(bits)
    );
    let _ = writeln!(
        s,
        "  STATE <= std_logic_vector(to_unsigned(STATE_TYPE'pos(CURRENT_STATE), {bits}));\n"
    );
    let _ = writeln!(
        s,
        "  STATE_REGISTER : process (CLOCK, RESET)\n  begin\n    if RESET = '1' then\n      \
         CURRENT_STATE <= {};\n    elsif rising_edge(CLOCK) then\n      CURRENT_STATE <= NEXT_STATE;\n    \
         end if;\n  end process STATE_REGISTER;\n",
        lits[d.reset_state as usize]
    );
    // Next state.
    let mut sens = vec!["CURRENT_STATE".to_string()];
    if b.has_start() {
        sens.push(start.to_string());
    }
    sens.extend(statuses.iter().cloned());
    let _ = writeln!(
        s,
        "  NEXT_STATE_LOGIC : process ({})\n  begin\n    case CURRENT_STATE is",
        sens.join(", ")
    );
    for (i, st) in d.states.iter().enumerate() {
        let me = &lits[i];
        let _ = writeln!(s, "      when {me} => -- {}", st.doc);
        match &st.next {
            Next::Go(t) => {
                let _ = writeln!(s, "        NEXT_STATE <= {};", lits[*t as usize]);
            }
            Next::Wait { then, .. } | Next::WaitChild { then, .. } => {
                let w = b.wait_status[i].as_ref().expect("a waiting state's status");
                let _ = writeln!(
                    s,
                    "        if {w} = '1' then\n          NEXT_STATE <= {};\n        else\n          NEXT_STATE <= {me};\n        end if;",
                    lits[*then as usize]
                );
            }
            Next::Cond(list, default) => {
                for (k, (stat, to)) in list.iter().enumerate() {
                    let kw = if k == 0 { "if" } else { "elsif" };
                    let _ = writeln!(
                        s,
                        "        {kw} {} = '1' then\n          NEXT_STATE <= {};",
                        d.statuses[*stat as usize].name, lits[*to as usize]
                    );
                }
                let _ = writeln!(
                    s,
                    "        else\n          NEXT_STATE <= {};\n        end if;",
                    lits[*default as usize]
                );
            }
            Next::Halt => {
                let _ = writeln!(s, "        NEXT_STATE <= {me};");
            }
        }
    }
    s.push_str("    end case;\n");
    if d.gated {
        let _ = writeln!(
            s,
            "    -- Held in {} while {start} is low.\n    if {start} = '0' then\n      NEXT_STATE <= {};\n    end if;",
            d.states[0].name, lits[0]
        );
    }
    s.push_str("  end process NEXT_STATE_LOGIC;\n\n");
    // Outputs.
    s.push_str("  OUTPUT_LOGIC : process (CURRENT_STATE)\n  begin\n");
    for sig in &d.signals {
        let _ = writeln!(s, "    {sig} <= '0';");
    }
    s.push_str("    case CURRENT_STATE is\n");
    for (i, st) in d.states.iter().enumerate() {
        let _ = writeln!(s, "      when {} =>", lits[i]);
        if st.asserts.is_empty() {
            s.push_str("        null;\n");
        }
        for &a in &st.asserts {
            let _ = writeln!(s, "        {} <= '1';", d.signals[a as usize]);
        }
    }
    s.push_str("    end case;\n  end process OUTPUT_LOGIC;\n\nend architecture fsm;\n");
    Ok(s)
}
