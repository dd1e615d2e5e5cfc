//! Readers and writers for the files engineers already have.
//!
//! Every reader reports bad input as an [`InputError`] naming the file and the line or
//! byte offset; none panics and none allocates more than the file can hold.

pub mod cloud;
pub mod csv;
pub mod depth_png;
pub mod pcd;
pub mod ply;
pub mod text;
pub mod types;

use std::fmt;
use std::path::{Path, PathBuf};

/// Bad input: which file, where in it, and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    /// The file.
    pub path: PathBuf,
    /// Where: a 1-based line or a byte offset.
    pub at: Location,
    /// What is wrong.
    pub message: String,
}

/// A position in a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// The file as a whole (missing, unreadable, empty).
    File,
    /// A 1-based line.
    Line(usize),
    /// A byte offset.
    Byte(u64),
}

impl InputError {
    /// An error at a location.
    pub fn new(path: &Path, at: Location, message: impl Into<String>) -> Self {
        Self {
            path: path.to_path_buf(),
            at,
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = self.path.display();
        match self.at {
            Location::File => write!(f, "{p}: ")?,
            Location::Line(l) => write!(f, "{p}:{l}: ")?,
            Location::Byte(b) => write!(f, "{p}: byte {b}: ")?,
        }
        // Messages may quote the file; control characters are escaped so that an error
        // stays one line and cannot drive the terminal.
        for c in self.message.chars() {
            if c.is_control() {
                write!(f, "{}", c.escape_default())?;
            } else {
                write!(f, "{c}")?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for InputError {}

/// Why a text field is not a coordinate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum NumberError {
    /// Not a number at all.
    NotANumber,
    /// A finite number beyond binary32's range, which would silently become infinite.
    OutOfRange,
}

/// Parses a binary32 coordinate; `nan` and `inf` are accepted as written, but a finite
/// literal too large for binary32 is refused rather than read as infinity.
pub(crate) fn parse_f32(s: &str) -> Result<f32, NumberError> {
    let v = s.parse::<f32>().map_err(|_| NumberError::NotANumber)?;
    if v.is_infinite() {
        let word = s.trim_start_matches(['+', '-']).to_ascii_lowercase();
        if word != "inf" && word != "infinity" {
            return Err(NumberError::OutOfRange);
        }
    }
    Ok(v)
}

/// A binary64 value as binary32, or `None` when a finite value is beyond binary32's range.
pub(crate) fn narrow_f64(v: f64) -> Option<f32> {
    let n = v as f32;
    (n.is_finite() || !v.is_finite()).then_some(n)
}

/// The message for a value outside binary32's range.
pub(crate) const OUT_OF_RANGE: &str = "is outside the range of a 32-bit float";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinates_beyond_binary32_are_refused() {
        assert_eq!(parse_f32("3.4028235e38"), Ok(f32::MAX));
        assert_eq!(parse_f32("3.5e38"), Err(NumberError::OutOfRange));
        assert_eq!(parse_f32("-1e40"), Err(NumberError::OutOfRange));
        assert_eq!(parse_f32("-inf"), Ok(f32::NEG_INFINITY));
        assert_eq!(parse_f32("+Infinity"), Ok(f32::INFINITY));
        assert!(parse_f32("NaN").unwrap().is_nan());
        assert_eq!(parse_f32("1e-50"), Ok(0.0));
        assert_eq!(parse_f32("x"), Err(NumberError::NotANumber));
        assert_eq!(narrow_f64(1e300), None);
        assert_eq!(narrow_f64(f64::INFINITY), Some(f32::INFINITY));
        assert!(narrow_f64(f64::NAN).unwrap().is_nan());
        assert_eq!(narrow_f64(0.5), Some(0.5));
    }

    #[test]
    fn messages_stay_on_one_line() {
        let e = InputError::new(
            Path::new("f.ply"),
            Location::Line(3),
            "bad \"a\nb\u{1b}[2J\"",
        );
        assert_eq!(e.to_string(), "f.ply:3: bad \"a\\nb\\u{1b}[2J\"");
    }
}
