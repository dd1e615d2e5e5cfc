//! The names a [`Unit`](super::Unit) answers to: every register, counter, IP core, control
//! and status signal and named component, with its kind and width, and the error a lookup
//! gives for a name it does not know (a misspelling, with the nearest names; a name of
//! another kind; or a thesis name the model does not instantiate).

use std::fmt;

use super::engine::Design;

/// What a name denotes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NameKind {
    /// A register (RegN): [`Unit::reg`](super::Unit::reg).
    Register,
    /// A counter (Counter3/4/5/8): [`Unit::counter`](super::Unit::counter).
    Counter,
    /// An IP core instance, read at its `q`: [`Unit::core_q`](super::Unit::core_q).
    Core,
    /// A control signal the controller asserts: [`Unit::signal`](super::Unit::signal).
    Control,
    /// A status signal (a comparator's output, a child's DONE): [`Unit::signal`](super::Unit::signal).
    Status,
    /// Another named block: a ROM, a multiplexer, CHANGE_K or a comparator under its
    /// thesis component name: [`Unit::component`](super::Unit::component).
    Component,
}

impl NameKind {
    /// "register", "counter", ...
    pub fn noun(self) -> &'static str {
        match self {
            NameKind::Register => "register",
            NameKind::Counter => "counter",
            NameKind::Core => "IP core",
            NameKind::Control => "control signal",
            NameKind::Status => "status signal",
            NameKind::Component => "component",
        }
    }
}

/// One name of the unit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Name {
    /// The name as the lookups take it; inside a NORM_COMPUTATION instance it is scoped,
    /// e.g. `NORM_COMPUTATION_EV0.NORM`.
    pub name: String,
    /// What it denotes.
    pub kind: NameKind,
    /// Its width in bits (1 for a signal or a comparator).
    pub width: u32,
}

/// A name lookup that failed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NameError {
    /// No block of any kind has this name; `nearest` lists the closest names of the kind
    /// that was asked for (empty when nothing is close: the name is missing rather than
    /// misspelt).
    Unknown {
        /// The name asked for.
        name: String,
        /// The kind asked for.
        asked: NameKind,
        /// The nearest existing names, closest first.
        nearest: Vec<String>,
    },
    /// The name exists but denotes another kind of block (e.g. a register asked for as a
    /// counter).
    OtherKind {
        /// The name asked for.
        name: String,
        /// The kind asked for.
        asked: NameKind,
        /// What the name is.
        is: NameKind,
    },
    /// A name the thesis prints but the model does not instantiate, and why.
    NotInstantiated {
        /// The name asked for.
        name: String,
        /// Why the model has no such block.
        why: &'static str,
    },
}

impl fmt::Display for NameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NameError::Unknown {
                name,
                asked,
                nearest,
            } => {
                write!(f, "no {} named {name}", asked.noun())?;
                if !nearest.is_empty() {
                    write!(f, "; did you mean {}?", nearest.join(", "))?;
                }
                Ok(())
            }
            NameError::OtherKind { name, asked, is } => {
                write!(f, "{name} is a {}, not a {}", is.noun(), asked.noun())
            }
            NameError::NotInstantiated { name, why } => {
                write!(
                    f,
                    "{name} is a thesis name the model does not instantiate: {why}"
                )
            }
        }
    }
}

impl std::error::Error for NameError {}

/// Thesis component names with no block in the model (README, "Names").
pub(crate) const NOT_INSTANTIATED: [(&str, &str); 7] = [
    (
        "ADDER9_3",
        "the determinant's factoring leaves the third ADDER9 no operation",
    ),
    (
        "AUX3_ADDER9",
        "the register of ADDER9_3, which is not instantiated",
    ),
    (
        "MULT7_6",
        "the determinant's factoring leaves MULT7_6 no operation",
    ),
    (
        "MULT7_7",
        "the determinant's factoring leaves MULT7_7 no operation",
    ),
    (
        "AUX6_MULT7",
        "the register of MULT7_6, which is not instantiated",
    ),
    (
        "AUX7_MULT7",
        "the register of MULT7_7, which is not instantiated",
    ),
    ("of", "OCR debris in the thesis's component table"),
];

/// The names of `d`, each prefixed with `prefix`.
pub(crate) fn design_names(d: &Design, prefix: &str, out: &mut Vec<Name>) {
    let n = |s: &str| format!("{prefix}{s}");
    for r in &d.regs {
        out.push(Name {
            name: n(r.name),
            kind: NameKind::Register,
            width: r.bits,
        });
    }
    for c in &d.counters {
        out.push(Name {
            name: n(c.name),
            kind: NameKind::Counter,
            width: c.bits,
        });
    }
    for c in &d.cores {
        out.push(Name {
            name: n(c.name),
            kind: NameKind::Core,
            width: 32,
        });
    }
    for s in &d.signals {
        out.push(Name {
            name: n(s),
            kind: NameKind::Control,
            width: 1,
        });
    }
    for s in &d.statuses {
        out.push(Name {
            name: n(s.name),
            kind: NameKind::Status,
            width: 1,
        });
    }
}

/// Up to three names of `kind` (any kind for [`NameKind::Component`], which reads every
/// block) closest to `name`: same letters up to case, or a small edit distance.
pub(crate) fn nearest(names: &[Name], name: &str, kind: NameKind) -> Vec<String> {
    nearest_of(
        names
            .iter()
            .filter(|c| {
                kind == NameKind::Component
                    || c.kind == kind
                    || (kind == NameKind::Control && c.kind == NameKind::Status)
            })
            .map(|c| c.name.as_str()),
        name,
    )
}

/// Up to three of `candidates` closest to `name`: same letters up to case, or an edit
/// distance of at most a third of its length (1 to 3).
pub(crate) fn nearest_of<'a>(candidates: impl Iterator<Item = &'a str>, name: &str) -> Vec<String> {
    let upper = name.to_ascii_uppercase();
    let limit = (name.len() / 3).clamp(1, 3);
    let mut scored: Vec<(usize, &str)> = candidates
        .map(|c| {
            let d = if c.to_ascii_uppercase() == upper {
                0
            } else {
                strsim::levenshtein(&c.to_ascii_uppercase(), &upper)
            };
            (d, c)
        })
        .filter(|(d, _)| *d <= limit)
        .collect();
    scored.sort();
    scored.dedup_by(|a, b| a.1 == b.1);
    scored
        .into_iter()
        .take(3)
        .map(|(_, s)| s.to_string())
        .collect()
}

/// `" (nearest: A, B)"` for the names [`nearest_of`] finds, or nothing.
pub(crate) fn nearest_hint<'a>(candidates: impl Iterator<Item = &'a str>, name: &str) -> String {
    let near = nearest_of(candidates, name);
    if near.is_empty() {
        String::new()
    } else {
        format!(" (nearest: {})", near.join(", "))
    }
}

/// The error for `name`, which a lookup of `asked` did not find among `names`.
pub(crate) fn error(names: &[Name], name: &str, asked: NameKind) -> NameError {
    if let Some((_, why)) = NOT_INSTANTIATED.iter().find(|(n, _)| *n == name) {
        return NameError::NotInstantiated {
            name: name.to_string(),
            why,
        };
    }
    // An unscoped name also matches inside a NORM_COMPUTATION instance.
    let is = names
        .iter()
        .find(|c| c.name == name || c.name.rsplit_once('.').is_some_and(|(_, n)| n == name));
    match is {
        Some(c) => NameError::OtherKind {
            name: name.to_string(),
            asked,
            is: c.kind,
        },
        None => NameError::Unknown {
            name: name.to_string(),
            asked,
            nearest: nearest(names, name, asked),
        },
    }
}
