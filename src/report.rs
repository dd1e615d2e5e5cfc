//! Machine-readable results: the JSON object of one neighbourhood's run.

use serde_json::{Map, Value, json};

use crate::unit::Output;
use crate::unit::engine::Phase;

/// `{"normal", "normal_bits", "k", "iterations", "status", "cycles": {"total", phases...}}`.
pub fn output_json(o: &Output) -> Map<String, Value> {
    let n = o.normal();
    let mut cycles = Map::new();
    cycles.insert("total".into(), json!(o.cycles.total));
    for p in Phase::ALL {
        cycles.insert(p.name().into(), json!(o.cycles.phase(p)));
    }
    let mut m = Map::new();
    m.insert(
        "normal".into(),
        json!([
            finite_or_null(n[0]),
            finite_or_null(n[1]),
            finite_or_null(n[2])
        ]),
    );
    m.insert(
        "normal_bits".into(),
        json!(
            o.normal_bits
                .iter()
                .map(|b| format!("0x{b:08x}"))
                .collect::<Vec<_>>()
        ),
    );
    m.insert("k".into(), json!(o.k));
    m.insert("iterations".into(), json!(o.iterations));
    m.insert("status".into(), json!(o.status.name()));
    m.insert("cycles".into(), Value::Object(cycles));
    m
}

/// JSON has no NaN or infinity; those components are `null` (their bits are in
/// `normal_bits`).
fn finite_or_null(v: f32) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}
