//! PCD files (the Point Cloud Library's format, version 0.7 and older).
//!
//! The header is parsed here, line by line, so that every error names its line and so
//! that sizes can be checked against the file before anything is allocated. `binary` and
//! `binary_compressed` data is then decoded straight from the bytes, giving what pcd-rs
//! gives; `ascii` data, and any binary data that path declines (it leaves every failure to
//! pcd-rs, for its error messages), is decoded by pcd-rs. Fields `x y z` of
//! type `F` (size 4 or 8, count 1) are required; `normal_x normal_y normal_z` and
//! `curvature` are read when present; other fields are skipped. `POINTS` must equal
//! `WIDTH * HEIGHT`; a cloud is organized when `HEIGHT > 1`. Ascii data must have no
//! line beyond the `POINTS` declared; binary data may be followed by padding. A finite
//! `F 8` value beyond binary32's range is refused rather than read as infinity.
//!
//! The writer writes `x y z normal_x normal_y normal_z curvature` as `F 4`, with the
//! cloud's width, height and viewpoint: binary output directly, byte for byte what
//! pcd-rs's writer makes (its header, its LZF), ascii output through pcd-rs. Its ascii
//! output prints each float in the shortest form that reads back to the same bits.

use std::path::Path;

use pcd_rs::{DataKind, DynReader, DynRecord, Field, ValueKind};

use super::types::{Cloud, PcdData, Viewpoint};
use super::{InputError, Location, NumberError, OUT_OF_RANGE, narrow_f64, parse_f32};
use crate::point::PointNormal;

/// LZF turns at most 3 input bytes into 264 output bytes; a declared expansion beyond
/// that cannot be honest and is refused before its buffer is allocated.
const LZF_MAX_RATIO: u64 = 89;

/// One field of a PCD header.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PcdField {
    /// Its name (`_` is padding).
    pub name: String,
    /// Bytes per value.
    pub size: u8,
    /// `I`, `U` or `F`.
    pub kind: u8,
    /// Values per point.
    pub count: usize,
}

/// A parsed and checked PCD header.
#[derive(Clone, Debug, PartialEq)]
pub struct PcdHeader {
    /// `VERSION` as written.
    pub version: String,
    /// The fields, in record order.
    pub fields: Vec<PcdField>,
    /// `WIDTH`.
    pub width: usize,
    /// `HEIGHT`.
    pub height: usize,
    /// `VIEWPOINT`, if the header has one.
    pub viewpoint: Option<Viewpoint>,
    /// `POINTS`.
    pub points: usize,
    /// `DATA`.
    pub data: PcdData,
    /// Byte offset of the first data byte.
    pub data_offset: usize,
    /// 1-based line of the first data line.
    pub data_line: usize,
    /// 1-based line of `FIELDS`.
    pub fields_line: usize,
}

impl PcdHeader {
    /// Bytes per point.
    pub fn record_size(&self) -> usize {
        self.fields.iter().map(|f| f.size as usize * f.count).sum()
    }

    /// The cloud this header describes, holding the values read from its data.
    fn cloud(
        &self,
        points: Vec<[f32; 3]>,
        normals: Option<Vec<[f32; 3]>>,
        curvature: Option<Vec<f32>>,
    ) -> Cloud {
        Cloud {
            points,
            width: self.width,
            height: self.height,
            organized: self.height > 1,
            viewpoint: self.viewpoint,
            normals,
            curvature,
            status: None,
        }
    }

    /// The index of a field among the non-padding fields (pcd-rs's record order).
    fn value_index(&self, name: &str) -> Option<usize> {
        self.fields
            .iter()
            .filter(|f| f.name != "_")
            .position(|f| f.name == name)
    }
}

fn err(path: &Path, at: Location, msg: impl Into<String>) -> InputError {
    InputError::new(path, at, msg)
}

/// Parses and checks the header of a PCD file.
pub fn parse_header(path: &Path, bytes: &[u8]) -> Result<PcdHeader, InputError> {
    if bytes.is_empty() {
        return Err(err(path, Location::File, "the file is empty"));
    }
    let mut version = None;
    let mut fields: Option<(Vec<String>, usize)> = None;
    let mut size: Option<(Vec<u8>, usize)> = None;
    let mut kind: Option<(Vec<u8>, usize)> = None;
    let mut count: Option<(Vec<usize>, usize)> = None;
    let mut width = None;
    let mut height = None;
    let mut viewpoint = None;
    let mut points = None;
    let mut seen: Vec<(String, usize)> = Vec::new();
    let mut offset = 0usize;
    let mut line_no = 0usize;
    let (data, data_line_no) = loop {
        if offset >= bytes.len() {
            if seen.is_empty() {
                return Err(err(
                    path,
                    Location::File,
                    "not a PCD file: no header line (VERSION, FIELDS, ..., DATA) in it",
                ));
            }
            return Err(err(
                path,
                Location::Line(line_no.max(1)),
                "the header ends without a DATA line",
            ));
        }
        let end = bytes[offset..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |p| offset + p + 1);
        line_no += 1;
        let at = Location::Line(line_no);
        let raw = &bytes[offset..end];
        offset = end;
        let text = std::str::from_utf8(raw).map_err(|_| {
            err(
                path,
                at,
                "not UTF-8 text in the header (binary data before DATA?)",
            )
        })?;
        let body = text.split('#').next().unwrap_or("");
        let tokens: Vec<&str> = body.split_ascii_whitespace().collect();
        let Some(first) = tokens.first() else {
            continue;
        };
        let key = first.to_ascii_uppercase();
        let key = if key == "COLUMNS" {
            "FIELDS".into()
        } else {
            key
        };
        let known = [
            "VERSION",
            "FIELDS",
            "SIZE",
            "TYPE",
            "COUNT",
            "WIDTH",
            "HEIGHT",
            "VIEWPOINT",
            "POINTS",
            "DATA",
        ];
        if !known.contains(&key.as_str()) {
            // PCL and pcd-rs skip entries they do not know.
            continue;
        }
        if let Some((_, l)) = seen.iter().find(|(k, _)| *k == key) {
            return Err(err(
                path,
                at,
                format!("a second {key} line (the first is line {l})"),
            ));
        }
        seen.push((key.clone(), line_no));
        let args = &tokens[1..];
        let one = |what: &str| -> Result<usize, InputError> {
            match args {
                [v] => v.parse::<usize>().map_err(|_| {
                    err(
                        path,
                        at,
                        format!("{what} {v:?} is not a non-negative integer"),
                    )
                }),
                _ => Err(err(
                    path,
                    at,
                    format!("{what} takes one number, found {}", args.len()),
                )),
            }
        };
        match key.as_str() {
            "VERSION" => {
                let v = match args {
                    [v] => *v,
                    _ => return Err(err(path, at, "VERSION takes one value")),
                };
                let v = match v {
                    "0.7" | ".7" => "0.7",
                    "0.6" | ".6" => "0.6",
                    "0.5" | ".5" => "0.5",
                    _ => {
                        return Err(err(
                            path,
                            at,
                            format!("unsupported PCD version {v:?} (0.5, 0.6 or 0.7)"),
                        ));
                    }
                };
                version = Some(v.to_string());
            }
            "FIELDS" => {
                if args.is_empty() {
                    return Err(err(path, at, "FIELDS names no field"));
                }
                for (i, a) in args.iter().enumerate() {
                    if *a != "_" && args[..i].contains(a) {
                        return Err(err(path, at, format!("field {a:?} is named twice")));
                    }
                }
                fields = Some((args.iter().map(|s| s.to_string()).collect(), line_no));
            }
            "SIZE" => {
                let v = args
                    .iter()
                    .map(|a| match *a {
                        "1" => Ok(1u8),
                        "2" => Ok(2),
                        "4" => Ok(4),
                        "8" => Ok(8),
                        _ => Err(err(
                            path,
                            at,
                            format!("SIZE {a:?} is not 1, 2, 4 or 8 bytes"),
                        )),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                size = Some((v, line_no));
            }
            "TYPE" => {
                let v = args
                    .iter()
                    .map(|a| match *a {
                        "I" | "U" | "F" => Ok(a.as_bytes()[0]),
                        _ => Err(err(path, at, format!("TYPE {a:?} is not I, U or F"))),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                kind = Some((v, line_no));
            }
            "COUNT" => {
                let v = args
                    .iter()
                    .map(|a| {
                        a.parse::<usize>()
                            // PCL reads COUNT 0 as 1.
                            .map(|c| c.max(1))
                            .map_err(|_| err(path, at, format!("COUNT {a:?} is not a number")))
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                count = Some((v, line_no));
            }
            "WIDTH" => width = Some(one("WIDTH")?),
            "HEIGHT" => height = Some(one("HEIGHT")?),
            "POINTS" => points = Some(one("POINTS")?),
            "VIEWPOINT" => {
                let v: Vec<f64> = args
                    .iter()
                    .map(|a| a.parse::<f64>().ok().filter(|v| v.is_finite()))
                    .collect::<Option<_>>()
                    .filter(|v: &Vec<f64>| v.len() == 7)
                    .ok_or_else(|| {
                        err(path, at, "VIEWPOINT takes 7 numbers: tx ty tz qw qx qy qz")
                    })?;
                viewpoint = Some(Viewpoint {
                    translation: [v[0], v[1], v[2]],
                    rotation: [v[3], v[4], v[5], v[6]],
                });
            }
            "DATA" => {
                let d = match args {
                    ["ascii"] => PcdData::Ascii,
                    ["binary"] => PcdData::Binary,
                    ["binary_compressed"] => PcdData::BinaryCompressed,
                    _ => {
                        return Err(err(
                            path,
                            at,
                            "DATA must be ascii, binary or binary_compressed",
                        ));
                    }
                };
                break (d, line_no);
            }
            _ => unreachable!("known keys only"),
        }
    };
    let data_at = Location::Line(data_line_no);
    let need = |what: &str| err(path, data_at, format!("the header has no {what} line"));
    let version = version.ok_or_else(|| need("VERSION"))?;
    let (names, fields_line) = fields.ok_or_else(|| need("FIELDS"))?;
    let (sizes, size_line) = size.ok_or_else(|| need("SIZE"))?;
    let (kinds, type_line) = kind.ok_or_else(|| need("TYPE"))?;
    let (counts, count_line) = count.unwrap_or((vec![1; names.len()], fields_line));
    let width = width.ok_or_else(|| need("WIDTH"))?;
    let height = height.ok_or_else(|| need("HEIGHT"))?;
    let points = points.ok_or_else(|| need("POINTS"))?;
    for (what, n, l) in [
        ("SIZE", sizes.len(), size_line),
        ("TYPE", kinds.len(), type_line),
        ("COUNT", counts.len(), count_line),
    ] {
        if n != names.len() {
            return Err(err(
                path,
                Location::Line(l),
                format!("{what} has {n} entries for {} fields", names.len()),
            ));
        }
    }
    let fields: Vec<PcdField> = names
        .into_iter()
        .zip(sizes)
        .zip(kinds)
        .zip(counts)
        .map(|(((name, size), kind), count)| PcdField {
            name,
            size,
            kind,
            count,
        })
        .collect();
    for f in &fields {
        if f.kind == b'F' && f.size != 4 && f.size != 8 {
            return Err(err(
                path,
                Location::Line(size_line),
                format!(
                    "field {:?} is F of size {}: floats are 4 or 8 bytes",
                    f.name, f.size
                ),
            ));
        }
    }
    let fl = Location::Line(fields_line);
    for axis in ["x", "y", "z"] {
        let f = fields.iter().find(|f| f.name == axis).ok_or_else(|| {
            err(
                path,
                fl,
                format!("no field {axis:?}: a cloud needs x, y and z"),
            )
        })?;
        if f.kind != b'F' || f.count != 1 {
            return Err(err(
                path,
                fl,
                format!(
                    "field {axis:?} is {} {} x{}: coordinates must be one F value",
                    f.kind as char, f.size, f.count
                ),
            ));
        }
    }
    if width.checked_mul(height) != Some(points) {
        let points_line = seen
            .iter()
            .find(|(k, _)| k == "POINTS")
            .map_or(data_line_no, |(_, l)| *l);
        return Err(err(
            path,
            Location::Line(points_line),
            format!("POINTS {points} is not WIDTH {width} x HEIGHT {height}"),
        ));
    }
    if data == PcdData::BinaryCompressed && version != "0.7" {
        return Err(err(
            path,
            data_at,
            format!("binary_compressed data needs VERSION 0.7, not {version}"),
        ));
    }
    let header = PcdHeader {
        version,
        fields,
        width,
        height,
        viewpoint,
        points,
        data,
        data_offset: offset,
        data_line: data_line_no + 1,
        fields_line,
    };
    header
        .fields
        .iter()
        .try_fold(0usize, |acc, f| {
            acc.checked_add((f.size as usize).checked_mul(f.count)?)
        })
        .and_then(|r| r.checked_mul(points))
        .ok_or_else(|| err(path, data_at, "the declared data size overflows"))?;
    Ok(header)
}

/// Checks that the data the header declares fits in the file.
fn check_data_size(path: &Path, bytes: &[u8], h: &PcdHeader) -> Result<(), InputError> {
    let have = (bytes.len() - h.data_offset) as u64;
    let need = (h.record_size() as u64) * h.points as u64;
    let end = Location::Byte(bytes.len() as u64);
    match h.data {
        PcdData::Ascii => Ok(()),
        PcdData::Binary => {
            if have < need {
                return Err(err(
                    path,
                    end,
                    format!(
                        "truncated: {} points of {} bytes need {need} bytes of data, the file \
                         has {have}",
                        h.points,
                        h.record_size()
                    ),
                ));
            }
            Ok(())
        }
        PcdData::BinaryCompressed => {
            if have < 8 {
                return Err(err(
                    path,
                    end,
                    "truncated: binary_compressed data starts with two 4-byte sizes",
                ));
            }
            let d = &bytes[h.data_offset..];
            let compressed = u32::from_le_bytes([d[0], d[1], d[2], d[3]]) as u64;
            let uncompressed = u32::from_le_bytes([d[4], d[5], d[6], d[7]]) as u64;
            if uncompressed != need {
                return Err(err(
                    path,
                    Location::Byte(h.data_offset as u64 + 4),
                    format!(
                        "the uncompressed size {uncompressed} is not {} points x {} bytes",
                        h.points,
                        h.record_size()
                    ),
                ));
            }
            if compressed > have - 8 {
                return Err(err(
                    path,
                    end,
                    format!(
                        "truncated: {compressed} compressed bytes declared, the file has {}",
                        have - 8
                    ),
                ));
            }
            if uncompressed > compressed.saturating_mul(LZF_MAX_RATIO) + 64 {
                return Err(err(
                    path,
                    Location::Byte(h.data_offset as u64),
                    format!("{compressed} LZF bytes cannot expand to {uncompressed} bytes"),
                ));
            }
            Ok(())
        }
    }
}

/// A single float value as binary32: `Err(v)` for a finite binary64 `v` beyond its range.
fn value(f: &Field) -> Option<Result<f32, f64>> {
    match f {
        Field::F32(v) if v.len() == 1 => Some(Ok(v[0])),
        Field::F64(v) if v.len() == 1 => Some(narrow_f64(v[0]).ok_or(v[0])),
        _ => None,
    }
}

/// Parses a PCD file held in memory; `path` only names it in errors.
pub fn parse_pcd(path: &Path, bytes: &[u8]) -> Result<Cloud, InputError> {
    let h = parse_header(path, bytes)?;
    check_data_size(path, bytes, &h)?;
    if let Some(cloud) = decode_binary(bytes, &h) {
        return Ok(cloud);
    }
    parse_with_pcd_rs(path, bytes, &h)
}

/// A float field the reader takes, count 1: record `i`'s value is the `size` bytes at
/// `base + i * stride` of the (decompressed) data.
#[derive(Clone, Copy)]
struct Column {
    size: usize,
    base: usize,
    stride: usize,
}

impl Column {
    /// Record `i`'s value as binary32; `None` for an `F 8` value beyond its range.
    fn get(self, buf: &[u8], i: usize) -> Option<f32> {
        let at = self.base + i * self.stride;
        match self.size {
            4 => Some(f32::from_le_bytes(buf.get(at..at + 4)?.try_into().ok()?)),
            _ => narrow_f64(f64::from_le_bytes(buf.get(at..at + 8)?.try_into().ok()?)),
        }
    }
}

/// Binary data decoded straight from its bytes, with none of pcd-rs's per-record work; the
/// same cloud as [`parse_with_pcd_rs`] gives. `None` wherever pcd-rs might see the file
/// otherwise or fail (ascii data, a non-ASCII header, bad LZF, a value out of range), so
/// that pcd-rs reads it and its error messages stay as they are.
fn decode_binary(bytes: &[u8], h: &PcdHeader) -> Option<Cloud> {
    // pcd-rs upper-cases header keys by Unicode rules ("ſize" is SIZE to it), this parser
    // by ASCII ones: the two read the same header only when it is ASCII.
    if !bytes[..h.data_offset].is_ascii() {
        return None;
    }
    let n = h.points;
    let record = h.record_size();
    let data = &bytes[h.data_offset..];
    let decompressed;
    let (buf, by_field) = match h.data {
        PcdData::Ascii => return None,
        PcdData::Binary => (data, false),
        PcdData::BinaryCompressed => {
            // check_data_size has checked both sizes against the header and the file.
            let word =
                |k: usize| u32::from_le_bytes([data[k], data[k + 1], data[k + 2], data[k + 3]]);
            let (compressed, uncompressed) = (word(0) as usize, word(4) as usize);
            decompressed = if compressed == 0 && uncompressed == 0 {
                Vec::new()
            } else {
                lzf_decompress(data.get(8..8 + compressed)?, uncompressed)?
            };
            (&decompressed[..], true)
        }
    };
    let column = |name: &str| -> Option<Column> {
        let mut offset = 0;
        for f in &h.fields {
            if f.name == name {
                if f.kind != b'F' || f.count != 1 {
                    return None;
                }
                let size = f.size as usize;
                // binary_compressed stores field after field, each for every point in turn.
                return Some(match by_field {
                    false => Column {
                        size,
                        base: offset,
                        stride: record,
                    },
                    true => Column {
                        size,
                        base: offset * n,
                        stride: size,
                    },
                });
            }
            offset += f.size as usize * f.count;
        }
        None
    };
    let (x, y, z) = (column("x")?, column("y")?, column("z")?);
    let mut points = Vec::with_capacity(n);
    for i in 0..n {
        points.push([x.get(buf, i)?, y.get(buf, i)?, z.get(buf, i)?]);
    }
    let normals = match (column("normal_x"), column("normal_y"), column("normal_z")) {
        (Some(a), Some(b), Some(c)) => Some(
            (0..n)
                .map(|i| Some([a.get(buf, i)?, b.get(buf, i)?, c.get(buf, i)?]))
                .collect::<Option<Vec<_>>>()?,
        ),
        _ => None,
    };
    let curvature = match column("curvature") {
        Some(c) => Some((0..n).map(|i| c.get(buf, i)).collect::<Option<Vec<_>>>()?),
        None => None,
    };
    Some(h.cloud(points, normals, curvature))
}

/// Reads the data through pcd-rs, record by record, naming the place of any error.
fn parse_with_pcd_rs(path: &Path, bytes: &[u8], h: &PcdHeader) -> Result<Cloud, InputError> {
    let reader = DynReader::from_bytes(bytes).map_err(|e| match h.data {
        PcdData::BinaryCompressed => err(
            path,
            Location::Byte(h.data_offset as u64 + 8),
            format!("bad compressed data: {}", pcd_rs_message(&e)),
        ),
        _ => err(
            path,
            Location::File,
            format!("not a readable PCD file: {}", pcd_rs_message(&e)),
        ),
    })?;
    let idx = |n: &str| h.value_index(n);
    let (ix, iy, iz) = (
        idx("x").expect("checked"),
        idx("y").expect("checked"),
        idx("z").expect("checked"),
    );
    let float1 = |n: &str| {
        h.fields
            .iter()
            .find(|f| f.name == n)
            .filter(|f| f.kind == b'F' && f.count == 1)
            .and_then(|_| idx(n))
    };
    let normal_idx = match (float1("normal_x"), float1("normal_y"), float1("normal_z")) {
        (Some(a), Some(b), Some(c)) => Some([a, b, c]),
        _ => None,
    };
    let curv_idx = float1("curvature");
    // A dishonest POINTS cannot make this allocate more than the file could hold.
    let cap = h.points.min(bytes.len() - h.data_offset + 1);
    let mut points = Vec::with_capacity(cap);
    let mut normals = normal_idx.map(|_| Vec::with_capacity(cap));
    let mut curvature = curv_idx.map(|_| Vec::with_capacity(cap));
    // Byte offsets of the ascii data lines, built only if a value needs its text.
    let line_starts = std::cell::OnceCell::<Vec<usize>>::new();
    for (i, rec) in reader.enumerate() {
        let rec: DynRecord =
            rec.map_err(|e| record_error(path, bytes, h, i, &pcd_rs_message(&e)))?;
        let name = |k: usize| {
            h.fields
                .iter()
                .filter(|f| f.name != "_")
                .nth(k)
                .map_or("?", |f| f.name.as_str())
        };
        let get = |k: usize| match rec.0.get(k).and_then(value) {
            // pcd-rs reads an ascii `F 4` "1e40" as infinity: look at what was written.
            Some(Ok(v)) if v.is_infinite() && h.data == PcdData::Ascii => {
                let starts = line_starts.get_or_init(|| {
                    let data = &bytes[h.data_offset..];
                    std::iter::once(0)
                        .chain(
                            data.iter()
                                .enumerate()
                                .filter(|b| *b.1 == b'\n')
                                .map(|b| b.0 + 1),
                        )
                        .collect()
                });
                match ascii_token(bytes, h, starts, i, k) {
                    Some(t) if parse_f32(&t) == Err(NumberError::OutOfRange) => Err(record_error(
                        path,
                        bytes,
                        h,
                        i,
                        &format!("field {:?} value {t:?} {OUT_OF_RANGE}", name(k)),
                    )),
                    _ => Ok(v),
                }
            }
            Some(Ok(v)) => Ok(v),
            Some(Err(v)) => {
                let name = name(k);
                Err(record_error(
                    path,
                    bytes,
                    h,
                    i,
                    &format!("field {name:?} value {v:e} {OUT_OF_RANGE}"),
                ))
            }
            None => Err(record_error(path, bytes, h, i, "a coordinate is missing")),
        };
        points.push([get(ix)?, get(iy)?, get(iz)?]);
        if let (Some(n), Some(v)) = (normal_idx, normals.as_mut()) {
            v.push([get(n[0])?, get(n[1])?, get(n[2])?]);
        }
        if let (Some(c), Some(v)) = (curv_idx, curvature.as_mut()) {
            v.push(get(c)?);
        }
    }
    if points.len() != h.points {
        return Err(err(
            path,
            Location::File,
            format!("POINTS {} but {} records were read", h.points, points.len()),
        ));
    }
    if h.data == PcdData::Ascii {
        check_no_more_lines(path, bytes, h)?;
    }
    Ok(h.cloud(points, normals, curvature))
}

/// The text of value `k` (among non-padding fields) on ascii data line `i`.
fn ascii_token(
    bytes: &[u8],
    h: &PcdHeader,
    starts: &[usize],
    i: usize,
    k: usize,
) -> Option<String> {
    let data = &bytes[h.data_offset..];
    let s = *starts.get(i)?;
    let e = starts.get(i + 1).map_or(data.len(), |e| e - 1);
    let line = std::str::from_utf8(&data[s..e]).ok()?;
    // Tokens before the field: the counts of every field before it, padding included.
    let mut seen = 0;
    let mut token = 0;
    for f in &h.fields {
        if f.name != "_" {
            if seen == k {
                break;
            }
            seen += 1;
        }
        token += f.count;
    }
    line.split_ascii_whitespace().nth(token).map(str::to_string)
}

/// A pcd-rs error without its "parsing error at line N: " prefix: pcd-rs counts lines of
/// the data section only, and the caller names the place itself.
fn pcd_rs_message(e: &pcd_rs::Error) -> String {
    let s = e.to_string();
    match s.strip_prefix("parsing error at line ") {
        Some(rest) => rest
            .split_once(": ")
            .map_or(s.clone(), |(_, m)| m.to_string()),
        None => s,
    }
}

/// Ascii data has one line per point: a non-blank line after the last declared point
/// means the header disagrees with the data.
fn check_no_more_lines(path: &Path, bytes: &[u8], h: &PcdHeader) -> Result<(), InputError> {
    let data = &bytes[h.data_offset..];
    let extra = data
        .split(|&b| b == b'\n')
        .enumerate()
        .skip(h.points)
        .find(|(_, l)| l.iter().any(|b| !b.is_ascii_whitespace()));
    match extra {
        None => Ok(()),
        Some((k, _)) => Err(err(
            path,
            Location::Line(h.data_line + k),
            format!(
                "more data than POINTS {} declares: this line would be point {}",
                h.points,
                k + 1
            ),
        )),
    }
}

/// An error in record `i`, at its line (ascii) or byte offset (binary).
fn record_error(path: &Path, bytes: &[u8], h: &PcdHeader, i: usize, what: &str) -> InputError {
    match h.data {
        PcdData::Ascii => {
            let data = &bytes[h.data_offset..];
            // Byte offset of line i of the data, if the data has one.
            let start = (0..i).try_fold(0usize, |at, _| {
                data[at..]
                    .iter()
                    .position(|&b| b == b'\n')
                    .map(|p| at + p + 1)
            });
            match start.filter(|&s| s < data.len()) {
                None => err(
                    path,
                    Location::Line(h.data_line + i),
                    format!("the file ends after {i} of {} points", h.points),
                ),
                Some(s) => {
                    let end = data[s..]
                        .iter()
                        .position(|&b| b == b'\n')
                        .map_or(data.len(), |p| s + p);
                    let text = String::from_utf8_lossy(&data[s..end]);
                    err(
                        path,
                        Location::Line(h.data_line + i),
                        ascii_detail(h, text.trim()).unwrap_or_else(|| what.to_string()),
                    )
                }
            }
        }
        PcdData::Binary => err(
            path,
            Location::Byte((h.data_offset + i * h.record_size()) as u64),
            format!("point {i}: {what}"),
        ),
        PcdData::BinaryCompressed => err(
            path,
            Location::Byte(h.data_offset as u64 + 8),
            format!("point {i} of the compressed data: {what}"),
        ),
    }
}

/// What is wrong with an ascii data line, named by field.
fn ascii_detail(h: &PcdHeader, line: &str) -> Option<String> {
    if line.is_empty() {
        return Some("a blank line where a point was expected".to_string());
    }
    let tokens: Vec<&str> = line.split_ascii_whitespace().collect();
    let want: usize = h.fields.iter().map(|f| f.count).sum();
    if tokens.len() != want {
        return Some(format!(
            "expected {want} values (fields {}), found {}",
            h.fields
                .iter()
                .map(|f| f.name.as_str())
                .collect::<Vec<_>>()
                .join(" "),
            tokens.len()
        ));
    }
    let mut t = 0;
    for f in &h.fields {
        for _ in 0..f.count {
            let s = tokens[t];
            let ok = match f.kind {
                b'F' => s.parse::<f64>().is_ok(),
                b'I' => s.parse::<i64>().is_ok(),
                _ => s.parse::<u64>().is_ok(),
            };
            if !ok {
                return Some(format!(
                    "field {:?} value {s:?} is not a {} number",
                    f.name,
                    match f.kind {
                        b'F' => "floating-point",
                        b'I' => "signed integer",
                        _ => "unsigned integer",
                    }
                ));
            }
            t += 1;
        }
    }
    None
}

/// The fields the writer writes, all `F 4`.
const OUT_FIELDS: [&str; 7] = [
    "x",
    "y",
    "z",
    "normal_x",
    "normal_y",
    "normal_z",
    "curvature",
];

/// The PCD file of a cloud with normals: fields `x y z normal_x normal_y normal_z
/// curvature`, all `F 4`.
pub fn encode_pcd(
    cloud: &Cloud,
    normals: &[PointNormal],
    data: PcdData,
) -> Result<Vec<u8>, String> {
    match data {
        PcdData::Ascii => encode_with_pcd_rs(cloud, normals, data),
        PcdData::Binary => Ok(encode_binary(cloud, normals, false)),
        PcdData::BinaryCompressed => Ok(encode_binary(cloud, normals, true)),
    }
}

/// Binary or binary_compressed output written straight into one buffer, byte for byte
/// what pcd-rs's writer makes of it (its header, its LZF).
fn encode_binary(cloud: &Cloud, normals: &[PointNormal], compressed: bool) -> Vec<u8> {
    // pcd-rs writes as many records as the two lists have in common.
    let n = cloud.points.len().min(normals.len());
    let vp = cloud.viewpoint.unwrap_or_default();
    let viewpoint = [vp.translation.as_slice(), vp.rotation.as_slice()]
        .concat()
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(" ");
    // pcd-rs pads POINTS to the digits of usize::MAX, the widest count it may patch in.
    let mut out = format!(
        "# .PCD v.7 - Point Cloud Data file format\nVERSION .7\nFIELDS {}\n\
         SIZE 4 4 4 4 4 4 4\nTYPE F F F F F F F\nCOUNT 1 1 1 1 1 1 1\nWIDTH {}\nHEIGHT {}\n\
         VIEWPOINT {viewpoint}\nPOINTS {n:<20}\nDATA {}\n",
        OUT_FIELDS.join(" "),
        cloud.width,
        cloud.height,
        if compressed {
            "binary_compressed"
        } else {
            "binary"
        },
    )
    .into_bytes();
    let records = cloud.points.iter().zip(normals).map(|(p, n)| {
        let r = super::types::record(n);
        [p[0], p[1], p[2], r[0], r[1], r[2], r[3]]
    });
    let record = 4 * OUT_FIELDS.len();
    if !compressed {
        out.reserve(n * record);
        for r in records {
            for v in r {
                out.extend_from_slice(&v.to_le_bytes());
            }
        }
    } else if n == 0 {
        // pcd-rs: no data, sizes 0 and 0.
        out.extend_from_slice(&[0; 8]);
    } else {
        // Field after field, each for every point in turn (PCL's layout), then LZF.
        let mut columns = vec![0u8; n * record];
        for (i, r) in records.enumerate() {
            for (f, v) in r.iter().enumerate() {
                let at = 4 * (f * n + i);
                columns[at..at + 4].copy_from_slice(&v.to_le_bytes());
            }
        }
        let lzf = lzf_compress(&columns);
        out.extend_from_slice(&(lzf.len() as u32).to_le_bytes());
        out.extend_from_slice(&(columns.len() as u32).to_le_bytes());
        out.extend_from_slice(&lzf);
    }
    out
}

/// LZF decompression as pcd-rs's (private) `lzf::decompress` does it, failing where it
/// fails: `input` must expand to exactly `len` bytes. This and [`lzf_compress`] follow
/// pcd-rs's `lzf` module (MIT licence).
fn lzf_decompress(input: &[u8], len: usize) -> Option<Vec<u8>> {
    let mut out = vec![0u8; len];
    let (mut i, mut o) = (0usize, 0usize);
    while i < input.len() {
        let ctrl = input[i] as usize;
        i += 1;
        if ctrl < 32 {
            // A literal run of ctrl + 1 bytes.
            let run = ctrl + 1;
            if i + run > input.len() || o + run > len {
                return None;
            }
            out[o..o + run].copy_from_slice(&input[i..i + run]);
            i += run;
            o += run;
        } else {
            // A back reference: length in the top 3 bits (7: one more byte), offset in
            // the low 5 and the next byte.
            let mut run = ctrl >> 5;
            if run == 7 {
                run += *input.get(i)? as usize;
                i += 1;
            }
            run += 2;
            let back = ((ctrl & 0x1f) << 8) + *input.get(i)? as usize + 1;
            i += 1;
            if back > o || o + run > len {
                return None;
            }
            let from = o - back;
            if back >= run {
                out.copy_within(from..from + run, o);
            } else {
                // Overlapping: each byte may be one this copy wrote.
                for k in 0..run {
                    out[o + k] = out[from + k];
                }
            }
            o += run;
        }
    }
    (o == len).then_some(out)
}

/// LZF compression exactly as pcd-rs's (private) `lzf::compress` does it, so that the
/// output stays byte for byte what pcd-rs wrote.
fn lzf_compress(input: &[u8]) -> Vec<u8> {
    const HLOG: usize = 14;
    const HSIZE: usize = 1 << HLOG;
    const MAX_LIT: usize = 32;
    const MAX_OFF: usize = 8192;
    const MAX_REF: usize = 264;
    let hash = |d: &[u8]| {
        let v = ((d[0] as usize) << 16) | ((d[1] as usize) << 8) | d[2] as usize;
        ((v >> (24 - HLOG)) ^ v) & (HSIZE - 1)
    };
    let mut out = Vec::with_capacity(input.len() + input.len() / 16 + 64);
    let mut htab = vec![0usize; HSIZE];
    let (mut pos, mut lit, mut lit_pos) = (0usize, 0usize, 0usize);
    while pos < input.len() {
        if pos + 4 <= input.len() {
            let hv = hash(&input[pos..pos + 3]);
            let r = htab[hv];
            htab[hv] = pos;
            // Position 0 is never a match: pcd-rs's table starts zeroed.
            if r != 0 && pos > r && pos - r <= MAX_OFF && input[r..r + 3] == input[pos..pos + 3] {
                let max_len = MAX_REF.min(input.len() - pos);
                let mut m = 3;
                while m < max_len && r + m < input.len() && input[r + m] == input[pos + m] {
                    m += 1;
                }
                if lit > 0 {
                    out[lit_pos] = (lit - 1) as u8;
                    lit = 0;
                }
                let off = pos - r - 1;
                let len = m - 2;
                if len < 7 {
                    out.push(((off >> 8) as u8) | ((len as u8) << 5));
                } else {
                    out.push(((off >> 8) as u8) | 0xe0);
                    out.push((len - 7) as u8);
                }
                out.push((off & 0xff) as u8);
                pos += m;
                continue;
            }
        }
        if lit == 0 {
            lit_pos = out.len();
            out.push(0);
        }
        out.push(input[pos]);
        lit += 1;
        pos += 1;
        if lit == MAX_LIT {
            out[lit_pos] = (MAX_LIT - 1) as u8;
            lit = 0;
        }
    }
    if lit > 0 {
        out[lit_pos] = (lit - 1) as u8;
    }
    out
}

/// Any output through pcd-rs's writer (the ascii output, and the reference the fast
/// binary writer is tested against).
fn encode_with_pcd_rs(
    cloud: &Cloud,
    normals: &[PointNormal],
    data: PcdData,
) -> Result<Vec<u8>, String> {
    let schema = pcd_rs::Schema::from_iter(OUT_FIELDS.map(|n| (n, ValueKind::F32, 1)));
    let vp = cloud.viewpoint.unwrap_or_default();
    let init = pcd_rs::WriterInit {
        width: cloud.width as u64,
        height: cloud.height as u64,
        viewpoint: pcd_rs::ViewPoint {
            tx: vp.translation[0],
            ty: vp.translation[1],
            tz: vp.translation[2],
            qw: vp.rotation[0],
            qx: vp.rotation[1],
            qy: vp.rotation[2],
            qz: vp.rotation[3],
        },
        data_kind: match data {
            PcdData::Ascii => DataKind::Ascii,
            PcdData::Binary => DataKind::Binary,
            PcdData::BinaryCompressed => DataKind::BinaryCompressed,
        },
        schema: Some(schema),
        version: None,
    };
    let mut buf = std::io::Cursor::new(Vec::new());
    let mut w: pcd_rs::DynWriter<_> = init
        .build_from_writer(&mut buf)
        .map_err(|e| e.to_string())?;
    let mut pushed = Ok(());
    for (p, n) in cloud.points.iter().zip(normals) {
        let r = super::types::record(n);
        let rec = DynRecord(
            [p[0], p[1], p[2], r[0], r[1], r[2], r[3]]
                .iter()
                .map(|&v| Field::F32(vec![v]))
                .collect(),
        );
        pushed = w.push(&rec);
        if pushed.is_err() {
            break;
        }
    }
    // The writer must be finished even after a failed push: it panics when dropped
    // unfinished.
    let finished = w.finish();
    pushed.map_err(|e| e.to_string())?;
    finished.map_err(|e| e.to_string())?;
    Ok(buf.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &[u8]) -> Result<Cloud, String> {
        parse_pcd(Path::new("c.pcd"), s).map_err(|e| e.to_string())
    }

    const HEAD: &str = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n\
                        COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS 2\n";

    #[test]
    fn ascii_points_and_viewpoint() {
        let c = parse(format!("{HEAD}DATA ascii\n1 2 3\nnan nan nan\n").as_bytes()).unwrap();
        assert_eq!(c.points[0], [1.0, 2.0, 3.0]);
        assert!(c.points[1][0].is_nan());
        assert_eq!(c.viewpoint.unwrap().translation, [1.0, 2.0, 3.0]);
        assert!(!c.organized);
    }

    #[test]
    fn header_and_data_errors_name_the_line() {
        assert_eq!(
            parse(format!("{HEAD}DATA ascii\n1 2 3\n1 q 3\n").as_bytes()).unwrap_err(),
            "c.pcd:13: field \"y\" value \"q\" is not a floating-point number"
        );
        assert_eq!(
            parse(format!("{HEAD}DATA ascii\n1 2 3\n1 3\n").as_bytes()).unwrap_err(),
            "c.pcd:13: expected 3 values (fields x y z), found 2"
        );
        let bad = HEAD.replace("TYPE F F F", "TYPE F F");
        assert_eq!(
            parse(format!("{bad}DATA ascii\n").as_bytes()).unwrap_err(),
            "c.pcd:5: TYPE has 2 entries for 3 fields"
        );
        let bad = HEAD.replace("POINTS 2", "POINTS 3");
        assert_eq!(
            parse(format!("{bad}DATA ascii\n").as_bytes()).unwrap_err(),
            "c.pcd:10: POINTS 3 is not WIDTH 2 x HEIGHT 1"
        );
        assert_eq!(
            parse(HEAD.as_bytes()).unwrap_err(),
            "c.pcd:10: the header ends without a DATA line"
        );
        let bad = HEAD.replace("FIELDS x y z", "FIELDS x y w");
        assert_eq!(
            parse(format!("{bad}DATA ascii\n").as_bytes()).unwrap_err(),
            "c.pcd:3: no field \"z\": a cloud needs x, y and z"
        );
    }

    #[test]
    fn short_ascii_data_names_the_last_line() {
        assert_eq!(
            parse(format!("{HEAD}DATA ascii\n1 2 3\n").as_bytes()).unwrap_err(),
            "c.pcd:13: the file ends after 1 of 2 points"
        );
    }

    #[test]
    fn truncated_binary_names_the_byte() {
        let mut f = format!("{HEAD}DATA binary\n").into_bytes();
        let start = f.len();
        f.extend_from_slice(&[0u8; 20]);
        let e = parse(&f).unwrap_err();
        assert_eq!(
            e,
            format!(
                "c.pcd: byte {}: truncated: 2 points of 12 bytes need 24 bytes of data, the \
                 file has 20",
                start + 20
            )
        );
    }

    // The tests' generator: the same files every run.
    use crate::generate::SplitMix64 as Rng;

    /// A cloud with its floats as bits, so that NaNs compare by payload.
    type Bits = (
        Vec<u32>,
        Option<Vec<u32>>,
        Option<Vec<u32>>,
        usize,
        usize,
        bool,
        Option<Viewpoint>,
    );

    fn bits(c: &Cloud) -> Bits {
        let b = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert!(c.status.is_none());
        (
            b(c.points.as_flattened()),
            c.normals.as_ref().map(|n| b(n.as_flattened())),
            c.curvature.as_ref().map(|c| b(c)),
            c.width,
            c.height,
            c.organized,
            c.viewpoint,
        )
    }

    /// Reads `bytes` by both paths and checks that they agree: the fast one, when it
    /// answers, with pcd-rs's cloud; parse_pcd with pcd-rs's cloud or error. Returns
    /// whether the fast path answered.
    fn agree(what: &str, bytes: &[u8]) -> bool {
        agree_or_refused(what, bytes).0
    }

    /// [`agree`], and whether the file was refused.
    fn agree_or_refused(what: &str, bytes: &[u8]) -> (bool, bool) {
        let path = Path::new("g.pcd");
        let Ok(h) = parse_header(path, bytes) else {
            return (false, true);
        };
        if check_data_size(path, bytes, &h).is_err() {
            return (false, true);
        }
        let slow = parse_with_pcd_rs(path, bytes, &h).map(|c| bits(&c));
        let slow = slow.map_err(|e| e.to_string());
        let fast = decode_binary(bytes, &h).map(|c| bits(&c));
        if let Some(f) = &fast {
            assert_eq!(Ok(f), slow.as_ref(), "{what}: the fast path differs");
        }
        let all = parse_pcd(path, bytes)
            .map(|c| bits(&c))
            .map_err(|e| e.to_string());
        assert_eq!(all, slow, "{what}: parse_pcd differs from pcd-rs");
        (fast.is_some(), slow.is_err())
    }

    /// Float values worth a look: NaNs with payloads, infinities, zeros, subnormals.
    const F4: [u32; 10] = [
        0x7fc0_0000,
        0xffc0_0001,
        0x7f80_0001,
        0x7f80_0000,
        0xff80_0000,
        0x8000_0000,
        0x0000_0001,
        0x3f80_0000,
        0x4049_0fdb,
        0xc2f6_e979,
    ];
    const F8: [u64; 8] = [
        0x7ff8_0000_0000_0000,
        0xfff8_0000_0000_0001,
        0x7ff0_0000_0000_0000,
        0x8000_0000_0000_0000,
        0x0000_0000_0000_0001,
        0x3ff0_0000_0000_0000,
        0x400921fb54442d18,
        0x47ef_ffff_e000_0000,
    ];
    /// A finite binary64 beyond binary32's range: pcd-rs's path refuses it.
    const F8_TOO_BIG: u64 = 0x47f0_0000_0000_0000;

    /// A field of a generated file: name, type, size, count.
    type Spec = (&'static str, u8, u8, usize);

    /// A generated binary or binary_compressed file: x y z (F 4 or 8) among fields the
    /// reader skips or takes (padding, integers, counts above 1, normals, curvature).
    fn generated(r: &mut Rng, compressed: bool) -> Vec<u8> {
        let mut fields: Vec<Spec> = ["x", "y", "z"]
            .iter()
            .map(|n| (*n, b'F', r.pick(&[4u8, 4, 8]), 1))
            .collect();
        let extras: [Spec; 8] = [
            ("_", b'U', 1, 3),
            ("_", b'I', 4, 1),
            ("rgb", b'F', 4, 1),
            ("intensity", b'U', 2, 1),
            ("label", b'I', 8, 2),
            ("curvature", r.pick(b"FFU"), 4, 1),
            (
                "normal_y",
                b'F',
                r.pick(&[4u8, 8]),
                r.pick(&[1usize, 1, 1, 2]),
            ),
            ("gap", b'U', 1, r.pick(&[1usize, 5])),
        ];
        for e in extras {
            if r.index(2) == 0 {
                let at = r.index(fields.len() + 1);
                fields.insert(at, e);
            }
        }
        if fields.iter().any(|f| f.0 == "normal_y") && r.index(4) != 0 {
            for n in ["normal_x", "normal_z"] {
                let at = r.index(fields.len() + 1);
                fields.insert(at, (n, b'F', r.pick(&[4u8, 8]), 1));
            }
        }
        let (width, height) = r.pick(&[(0, 1), (1, 1), (2, 1), (5, 1), (17, 1), (4, 3), (40, 25)]);
        let n = width * height;
        let list = |f: &dyn Fn(&Spec) -> String| fields.iter().map(f).collect::<Vec<_>>().join(" ");
        let mut out = format!(
            "# generated\nVERSION 0.7\nFIELDS {}\nSIZE {}\nTYPE {}\nCOUNT {}\nWIDTH {width}\n\
             HEIGHT {height}\nVIEWPOINT 0.5 0 -2 1 0 0 0\nPOINTS {n}\nDATA {}\n",
            list(&|f| f.0.to_string()),
            list(&|f| f.2.to_string()),
            list(&|f| (f.1 as char).to_string()),
            list(&|f| f.3.to_string()),
            if compressed {
                "binary_compressed"
            } else {
                "binary"
            }
        )
        .into_bytes();
        // Few distinct values, so that LZF finds matches.
        let too_big = r.index(8) == 0;
        let value = |r: &mut Rng, kind: u8, size: u8| -> Vec<u8> {
            match (kind, size) {
                (b'F', 4) => r.pick(&F4).to_le_bytes().to_vec(),
                (b'F', _) if too_big && r.index(50) == 0 => F8_TOO_BIG.to_le_bytes().to_vec(),
                (b'F', _) => r.pick(&F8).to_le_bytes().to_vec(),
                _ => (0..size).map(|_| r.pick(&[0u8, 1, 0xff])).collect(),
            }
        };
        let records: Vec<Vec<Vec<u8>>> = (0..n)
            .map(|_| {
                fields
                    .iter()
                    .map(|f| (0..f.3).flat_map(|_| value(r, f.1, f.2)).collect())
                    .collect()
            })
            .collect();
        if !compressed {
            for rec in &records {
                out.extend(rec.concat());
            }
            // Padding after the data is allowed.
            out.extend(vec![0xab; r.pick(&[0, 0, 3])]);
            return out;
        }
        let columns: Vec<u8> = (0..fields.len())
            .flat_map(|f| records.iter().flat_map(move |rec| rec[f].clone()))
            .collect();
        let mut lzf = lzf_compress(&columns);
        if !lzf.is_empty() && r.index(6) == 0 {
            // Damaged LZF: pcd-rs may refuse it or read other values.
            let at = r.index(lzf.len());
            lzf[at] ^= 1 << r.index(8);
        }
        out.extend((lzf.len() as u32).to_le_bytes());
        out.extend((columns.len() as u32).to_le_bytes());
        out.extend(lzf);
        out
    }

    #[test]
    fn fast_reader_agrees_with_pcd_rs_on_generated_files() {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        for compressed in [false, true] {
            let (mut fast, mut refused) = (0, 0);
            for k in 0..400 {
                let f = generated(&mut r, compressed);
                let what = format!("file {k} (compressed: {compressed})");
                let (a, b) = agree_or_refused(&what, &f);
                // With an ASCII header the fast path leaves to pcd-rs only what it refuses.
                assert!(a != b, "{what}: fast {a}, refused {b}");
                (fast, refused) = (fast + a as usize, refused + b as usize);
            }
            // Most files take the fast path; the rest check the fallback's errors.
            assert!((250..400).contains(&fast), "{fast} of 400 fast");
            assert!(refused >= 5, "{refused} of 400 refused");
        }
    }

    #[test]
    fn a_non_ascii_header_is_read_by_pcd_rs() {
        let mut f = format!("# caf\u{e9}\n{HEAD}DATA binary\n").into_bytes();
        f.extend(
            [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0]
                .iter()
                .flat_map(|v| v.to_le_bytes()),
        );
        assert!(!agree("non-ASCII comment", &f));
        assert_eq!(parse(&f).unwrap().points[1], [4.0, 5.0, 6.0]);
    }

    #[test]
    fn fast_reader_agrees_with_pcd_rs_on_every_stored_file() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut files = Vec::new();
        for (dir, prefix) in [
            ("tests/bad_input", "p_"),
            ("tests/fuzz_corpus", "pcd_"),
            ("data", ""),
        ] {
            let entries =
                std::fs::read_dir(root.join(dir)).unwrap_or_else(|e| panic!("{dir}: {e}"));
            for e in entries {
                let p = e.unwrap().path();
                let name = p.file_name().unwrap().to_string_lossy().to_string();
                if name.starts_with(prefix) && name.ends_with(".pcd") {
                    files.push(p);
                }
            }
        }
        assert!(files.len() > 40, "{} files", files.len());
        let mut fast = 0;
        for p in &files {
            fast += agree(&p.display().to_string(), &std::fs::read(p).unwrap()) as usize;
        }
        assert!(fast > 0);
    }

    /// A cloud and normals of `n` and `m` points, with awkward values and viewpoints.
    fn written(r: &mut Rng, n: usize, m: usize) -> (Cloud, Vec<PointNormal>) {
        let v = |r: &mut Rng| f32::from_bits(r.pick(&F4));
        let points = (0..n).map(|_| [v(r), v(r), v(r)]).collect();
        let mut cloud = Cloud::unorganized(points);
        if n > 6 && n.is_multiple_of(2) {
            (cloud.width, cloud.height, cloud.organized) = (n / 2, 2, true);
        }
        let vp = [0.0, -0.0, 0.1, 1e-7, 123456789.125, -2.5e300, 1.0];
        cloud.viewpoint = (r.index(4) != 0).then(|| Viewpoint {
            translation: [r.pick(&vp), r.pick(&vp), r.pick(&vp)],
            rotation: [r.pick(&vp), r.pick(&vp), r.pick(&vp), r.pick(&vp)],
        });
        let normals = (0..m)
            .map(|_| PointNormal {
                normal: [v(r), v(r), v(r)],
                curvature: v(r),
                ..PointNormal::skipped(crate::point::PointStatus::Border)
            })
            .collect();
        (cloud, normals)
    }

    #[test]
    fn fast_writer_writes_pcd_rs_bytes() {
        let mut r = Rng(0x2545_f491_4f6c_dd1d);
        let mut sizes = vec![(0, 0), (1, 1), (3, 2), (2, 3), (300, 300), (3000, 3000)];
        sizes.extend((0..40).map(|_| {
            let n = r.index(200);
            (n, n)
        }));
        for (n, m) in sizes {
            let (cloud, normals) = written(&mut r, n, m);
            for data in [PcdData::Binary, PcdData::BinaryCompressed] {
                let fast = encode_pcd(&cloud, &normals, data).unwrap();
                let slow = encode_with_pcd_rs(&cloud, &normals, data).unwrap();
                assert!(fast == slow, "{n} points, {m} normals, {data:?}");
                // Fewer normals than points: POINTS is not WIDTH x HEIGHT (pcd-rs did the same).
                let read = agree(&format!("written {n} {data:?}"), &fast);
                assert_eq!(read, m >= n, "{n} points, {m} normals, {data:?}");
            }
        }
    }

    #[test]
    fn lzf_round_trips_and_fails_like_pcd_rs() {
        let mut r = Rng(7);
        for len in [0, 1, 2, 3, 4, 31, 32, 33, 264, 265, 5000, 20000] {
            let data: Vec<u8> = (0..len).map(|_| r.pick(&[0u8, 0, 0, 1, 2, 0x7f])).collect();
            let z = lzf_compress(&data);
            assert_eq!(lzf_decompress(&z, len).as_deref(), Some(&data[..]), "{len}");
            assert_eq!(lzf_decompress(&z, len + 1), None);
            if len > 0 {
                assert_eq!(lzf_decompress(&z, len - 1), None);
                assert_eq!(lzf_decompress(&z[..z.len() - 1], len), None);
            }
        }
        // A back reference before the start; a literal run past the input's end.
        assert_eq!(lzf_decompress(&[0x80, 0x10], 10), None);
        assert_eq!(lzf_decompress(&[31, 1, 2], 32), None);
    }
}
