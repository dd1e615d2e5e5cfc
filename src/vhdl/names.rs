//! VHDL identifiers: the thesis names are used as they are, so each one is checked to be
//! a basic identifier that is no reserved word and that no other name of the same
//! declarative region equals (VHDL is case-insensitive, so `SUMxy` and `SUMXY` collide).

use std::collections::HashMap;

use super::VhdlError;

/// The reserved words of VHDL-2008 (IEEE 1076-2008, 15.10).
const RESERVED: [&str; 115] = [
    "abs",
    "access",
    "after",
    "alias",
    "all",
    "and",
    "architecture",
    "array",
    "assert",
    "assume",
    "assume_guarantee",
    "attribute",
    "begin",
    "block",
    "body",
    "buffer",
    "bus",
    "case",
    "component",
    "configuration",
    "constant",
    "context",
    "cover",
    "default",
    "disconnect",
    "downto",
    "else",
    "elsif",
    "end",
    "entity",
    "exit",
    "fairness",
    "file",
    "for",
    "force",
    "function",
    "generate",
    "generic",
    "group",
    "guarded",
    "if",
    "impure",
    "in",
    "inertial",
    "inout",
    "is",
    "label",
    "library",
    "linkage",
    "literal",
    "loop",
    "map",
    "mod",
    "nand",
    "new",
    "next",
    "nor",
    "not",
    "null",
    "of",
    "on",
    "open",
    "or",
    "others",
    "out",
    "package",
    "parameter",
    "port",
    "postponed",
    "procedure",
    "process",
    "property",
    "protected",
    "pure",
    "range",
    "record",
    "register",
    "reject",
    "release",
    "rem",
    "report",
    "restrict",
    "restrict_guarantee",
    "return",
    "rol",
    "ror",
    "select",
    "sequence",
    "severity",
    "shared",
    "signal",
    "sla",
    "sll",
    "sra",
    "srl",
    "strong",
    "subtype",
    "then",
    "to",
    "transport",
    "type",
    "unaffected",
    "units",
    "until",
    "use",
    "variable",
    "vmode",
    "vprop",
    "vunit",
    "wait",
    "when",
    "while",
    "with",
    "xnor",
    "xor",
];

/// Whether `s` is a VHDL basic identifier: a letter, then letters, digits and single
/// underscores, not ending in one.
pub fn is_basic_identifier(s: &str) -> bool {
    let b = s.as_bytes();
    !b.is_empty()
        && b[0].is_ascii_alphabetic()
        && b.iter().all(|c| c.is_ascii_alphanumeric() || *c == b'_')
        && !s.contains("__")
        && !s.ends_with('_')
}

/// The names declared in one declarative region (an entity with its architecture).
#[derive(Debug)]
pub struct Region {
    what: String,
    seen: HashMap<String, String>,
}

impl Region {
    /// An empty region; `what` names it in error messages.
    pub fn new(what: impl Into<String>) -> Self {
        Self {
            what: what.into(),
            seen: HashMap::new(),
        }
    }

    /// Declares `name` in this region, or says why it cannot be.
    pub fn declare(&mut self, name: &str) -> Result<(), VhdlError> {
        if !is_basic_identifier(name) {
            return Err(VhdlError(format!(
                "{}: {name:?} is not a VHDL identifier",
                self.what
            )));
        }
        let key = name.to_ascii_lowercase();
        if RESERVED.contains(&key.as_str()) {
            return Err(VhdlError(format!(
                "{}: {name} is a VHDL reserved word",
                self.what
            )));
        }
        if let Some(other) = self.seen.insert(key, name.to_string()) {
            return Err(VhdlError(format!(
                "{}: {name} and {other} are the same VHDL identifier",
                self.what
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers_reserved_words_and_case() {
        assert!(is_basic_identifier("OP1_EQS_7"));
        assert!(!is_basic_identifier("1X"));
        assert!(!is_basic_identifier("A__B"));
        assert!(!is_basic_identifier("A_"));
        let mut r = Region::new("test");
        r.declare("SUMxy").unwrap();
        let e = r.declare("SUMXY").unwrap_err();
        assert!(e.0.contains("same VHDL identifier"), "{e}");
        assert!(r.declare("Register").unwrap_err().0.contains("reserved"));
    }
}
