//! Whole point clouds by file: [`read_cloud`], which picks a reader by the file's
//! extension, and [`write_cloud`], which picks a writer. The [`Cloud`] type and the
//! encodings live in [`super::types`], which the readers and writers share; they are
//! re-exported here.
//!
//! | extension | reader | writer |
//! |---|---|---|
//! | `.pcd` | [`super::pcd`]: `DATA ascii`, `binary`, `binary_compressed` | fields `x y z normal_x normal_y normal_z curvature`, any of the three |
//! | `.ply` | [`super::ply`]: ascii, binary little and big endian | element `vertex` with the same properties, ascii or binary little endian |
//! | `.csv`, `.xyz`, `.txt` | [`super::csv`]: `x,y,z` per line | `x,y,z,normal_x,normal_y,normal_z,curvature,status` (`.csv` only) |
//! | `.png` | [`super::depth_png`]: 16-bit depth image and pinhole intrinsics | — |
//!
//! Writers build the whole file in memory, write it to a temporary file beside the target
//! and rename it into place, so a failed run never leaves a partial file behind.

use std::path::{Path, PathBuf};

pub use super::types::{Cloud, PcdData, PlyEncoding, Viewpoint};
use super::{InputError, Location};
use crate::point::PointNormal;

/// Options of the readers that a file cannot carry itself.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ReadOptions {
    /// Columns of an organized cloud, for CSV, XYZ and PLY files (which have no grid).
    pub width: Option<usize>,
    /// Pinhole intrinsics for depth PNGs.
    pub camera: super::depth_png::Intrinsics,
}

/// The formats [`read_cloud`] and [`write_cloud`] know, by extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CloudFormat {
    /// `.pcd`
    Pcd,
    /// `.ply`
    Ply,
    /// `.csv`, `.xyz`, `.txt`
    Text,
    /// `.png` (16-bit depth)
    DepthPng,
}

impl CloudFormat {
    /// The format a path's extension names (case-insensitive), if any.
    pub fn of(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "pcd" => Some(Self::Pcd),
            "ply" => Some(Self::Ply),
            "csv" | "xyz" | "txt" => Some(Self::Text),
            "png" => Some(Self::DepthPng),
            _ => None,
        }
    }
}

/// Reads a cloud, choosing the reader by the extension: `.pcd`, `.ply`, `.csv`/`.xyz`/
/// `.txt`, or `.png` (a 16-bit depth image).
pub fn read_cloud(path: &Path, opts: &ReadOptions) -> Result<Cloud, InputError> {
    let format = CloudFormat::of(path).ok_or_else(|| {
        InputError::new(
            path,
            Location::File,
            "unknown point cloud format: the name must end in .pcd, .ply, .csv, .xyz, .txt \
             or .png (16-bit depth)",
        )
    })?;
    let bytes = read_bytes(path)?;
    let mut cloud = match format {
        CloudFormat::Pcd => super::pcd::parse_pcd(path, &bytes)?,
        CloudFormat::Ply => super::ply::parse_ply(path, &bytes)?,
        CloudFormat::Text => super::csv::parse_text(path, &bytes)?,
        CloudFormat::DepthPng => super::depth_png::parse_depth_png(path, &bytes, &opts.camera)?,
    };
    if let Some(w) = opts.width {
        if matches!(format, CloudFormat::Pcd | CloudFormat::DepthPng) {
            if w != cloud.width {
                return Err(InputError::new(
                    path,
                    Location::File,
                    format!(
                        "the file declares a width of {}; --width {w} does not match",
                        cloud.width
                    ),
                ));
            }
        } else {
            cloud = organize(path, cloud, w)?;
        }
    }
    Ok(cloud)
}

/// Makes an unorganized cloud a grid of `width` columns.
fn organize(path: &Path, mut cloud: Cloud, width: usize) -> Result<Cloud, InputError> {
    if width == 0 || !cloud.points.len().is_multiple_of(width) {
        return Err(InputError::new(
            path,
            Location::File,
            format!(
                "{} points do not fill rows of --width {width}",
                cloud.points.len()
            ),
        ));
    }
    cloud.width = width;
    cloud.height = cloud.points.len() / width;
    cloud.organized = true;
    Ok(cloud)
}

/// The whole file, or an error naming it.
pub(crate) fn read_bytes(path: &Path) -> Result<Vec<u8>, InputError> {
    std::fs::read(path)
        .map_err(|e| InputError::new(path, Location::File, format!("cannot read: {e}")))
}

/// Options of [`write_cloud`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct WriteOptions {
    /// Encoding of `.pcd` output.
    pub pcd: PcdData,
    /// Encoding of `.ply` output.
    pub ply: PlyEncoding,
}

/// A file that could not be written.
#[derive(Debug)]
pub struct WriteError {
    /// The file.
    pub path: PathBuf,
    /// What went wrong.
    pub message: String,
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: cannot write: {}", self.path.display(), self.message)
    }
}

impl std::error::Error for WriteError {}

impl WriteError {
    pub(crate) fn new(path: &Path, message: impl Into<String>) -> Self {
        Self {
            path: path.to_path_buf(),
            message: message.into(),
        }
    }
}

/// Writes a cloud with one [`PointNormal`] per point, in the format the extension of
/// `path` names (`.pcd`, `.ply` or `.csv`).
pub fn write_cloud(
    path: &Path,
    cloud: &Cloud,
    normals: &[PointNormal],
    opts: &WriteOptions,
) -> Result<(), WriteError> {
    if normals.len() != cloud.points.len() {
        return Err(WriteError::new(
            path,
            format!(
                "{} normals for {} points",
                normals.len(),
                cloud.points.len()
            ),
        ));
    }
    let is_csv = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    let bytes = match CloudFormat::of(path) {
        Some(CloudFormat::Pcd) => super::pcd::encode_pcd(cloud, normals, opts.pcd)
            .map_err(|m| WriteError::new(path, m))?,
        Some(CloudFormat::Ply) => super::ply::encode_ply(cloud, normals, opts.ply)
            .map_err(|m| WriteError::new(path, m))?,
        Some(CloudFormat::Text) if is_csv => super::csv::encode_csv(cloud, normals),
        _ => {
            return Err(WriteError::new(
                path,
                "unknown output format: the name must end in .pcd, .ply or .csv",
            ));
        }
    };
    write_atomically(path, &bytes)
}

/// Writes `bytes` to a temporary file beside `path`, then renames it to `path`.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let name = path
        .file_name()
        .ok_or_else(|| WriteError::new(path, "not a file name"))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp{}", std::process::id()));
    let tmp = path.with_file_name(tmp_name);
    let r = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if let Err(e) = r {
        let _ = std::fs::remove_file(&tmp);
        return Err(WriteError::new(path, e.to_string()));
    }
    Ok(())
}
