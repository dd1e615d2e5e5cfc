//! Machine-readable results: the JSON object of one neighbourhood's run.

use serde_json::{Map, Value, json};

use crate::check::Check;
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

/// lambda2 / lambda3 in JSON: a number, `"inf"` when unbounded (the text's spelling; a
/// null would read as "no value"), null for NaN.
fn ratio_json(v: f64) -> Value {
    if v == f64::INFINITY {
        json!("inf")
    } else if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

/// JSON has no NaN or infinity; those components are `null` (their bits are in
/// `normal_bits`).
fn finite_or_null(v: f32) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

/// `{"reference": {"normal", "eigenvalues", "k", "eigen_ratio", "well_posed"} or null,
/// "angle_deg": degrees or null, "warning": text or null}`: a [`Check`] for
/// [`output_json`]'s object. The reference's normal is on the unit's side (see
/// [`Check::reference_normal`]); eigenvalues ascend (lambda3, lambda2, lambda1);
/// `eigen_ratio` is lambda2 / lambda3, or the string `"inf"` when lambda3 is zero (an
/// exactly planar neighbourhood), as the text output prints it: JSON has no infinity.
pub fn check_json(c: &Check) -> Map<String, Value> {
    let num = |v: f64| if v.is_finite() { json!(v) } else { Value::Null };
    let mut m = Map::new();
    m.insert(
        "reference".into(),
        match (&c.reference, c.reference_normal) {
            (Some(r), Some(n)) => json!({
                "normal": n,
                "eigenvalues": r.eigenvalues,
                "k": r.k,
                "eigen_ratio": ratio_json(r.eigen_ratio()),
                "well_posed": c.well_posed,
            }),
            _ => Value::Null,
        },
    );
    m.insert("angle_deg".into(), num(c.angle_deg));
    m.insert("warning".into(), json!(c.warning));
    m
}
