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
            Location::File => write!(f, "{p}: {}", self.message),
            Location::Line(l) => write!(f, "{p}:{l}: {}", self.message),
            Location::Byte(b) => write!(f, "{p}: byte {b}: {}", self.message),
        }
    }
}

impl std::error::Error for InputError {}
