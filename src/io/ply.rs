//! PLY files (ascii, binary little and big endian), through ply-rs-bw.
//!
//! The element `vertex` must have scalar `float` or `double` properties `x y z`;
//! `normal_x normal_y normal_z` (or `nx ny nz`) and `curvature` are read when present;
//! other properties and elements are skipped. PLY has no grid: the cloud is unorganized
//! unless the header carries this crate's `obj_info width W` and `obj_info height H`
//! lines (which [`encode_ply`] writes) or the user gives a width.
//!
//! Errors name the header line, the data line (ascii) or the byte offset where reading
//! stopped (binary). Ascii data must end with the last element the header declares; a
//! finite `double` beyond binary32's range is refused rather than read as infinity.

use std::io::Cursor;
use std::path::Path;

use ply_rs_bw::parser::{self, Parser};
use ply_rs_bw::ply::{
    Addable, ElementDef, Encoding, Header, PropertyAccess, PropertyAccessResult, PropertyDef,
    PropertyType, ScalarType,
};
use ply_rs_bw::writer::Writer;

use super::types::{Cloud, PlyEncoding};
use super::{InputError, Location, OUT_OF_RANGE, narrow_f64};
use crate::point::PointNormal;

/// Property slots: x y z, normal x y z, curvature.
const NAMES: [&[&str]; 7] = [
    &["x"],
    &["y"],
    &["z"],
    &["normal_x", "nx"],
    &["normal_y", "ny"],
    &["normal_z", "nz"],
    &["curvature"],
];

/// One vertex as read: the seven slots, and the first double beyond binary32's range
/// (its slot and value), which the reader refuses rather than store as infinity.
#[derive(Clone, Copy, Debug, Default)]
struct Vertex {
    v: [f32; 7],
    overflow: Option<(usize, f64)>,
}

fn slot(name: &str) -> Option<usize> {
    NAMES.iter().position(|n| n.contains(&name))
}

impl PropertyAccess for Vertex {
    fn new() -> Self {
        Self::default()
    }
    fn set_float(&mut self, name: &str, value: f32) -> PropertyAccessResult {
        match slot(name) {
            Some(i) => {
                self.v[i] = value;
                PropertyAccessResult::Set
            }
            None => PropertyAccessResult::Ignored,
        }
    }
    fn set_double(&mut self, name: &str, value: f64) -> PropertyAccessResult {
        if narrow_f64(value).is_none()
            && self.overflow.is_none()
            && let Some(i) = slot(name)
        {
            self.overflow = Some((i, value));
        }
        self.set_float(name, value as f32)
    }
    fn get_float(&self, name: &str) -> Option<f32> {
        slot(name).map(|i| self.v[i])
    }
}

/// An element this reader does not need.
#[derive(Clone, Copy, Debug)]
struct Skip;

impl PropertyAccess for Skip {
    fn new() -> Self {
        Skip
    }
}

fn scalar_size(t: &ScalarType) -> usize {
    match t {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

/// The message of a ply-rs-bw error without its "Line N: " prefix.
fn message(e: &parser::ParseError) -> String {
    let s = e.to_string();
    let s = match e.line() {
        Some(l) => s
            .strip_prefix(&format!("Line {l}: "))
            .map(str::to_string)
            .unwrap_or(s),
        None => s,
    };
    // Keep the first line: the rest repeats the input.
    s.lines().next().unwrap_or("").trim().to_string()
}

/// The 1-based header line that reads `prefix` (whitespace normalised), if any.
fn header_line(bytes: &[u8], prefix: &str) -> Option<usize> {
    for (i, l) in bytes.split(|&b| b == b'\n').enumerate() {
        let t = String::from_utf8_lossy(l);
        let norm = t.split_ascii_whitespace().collect::<Vec<_>>().join(" ");
        if norm == prefix || norm.starts_with(&format!("{prefix} ")) {
            return Some(i + 1);
        }
        if norm == "end_header" {
            break;
        }
    }
    None
}

/// Parses a PLY file held in memory; `path` only names it in errors.
pub fn parse_ply(path: &Path, bytes: &[u8]) -> Result<Cloud, InputError> {
    if bytes.is_empty() {
        return Err(InputError::new(path, Location::File, "the file is empty"));
    }
    if !bytes.starts_with(b"ply") {
        return Err(InputError::new(
            path,
            Location::Line(1),
            "not a PLY file: it must start with \"ply\"",
        ));
    }
    let mut reader = parser::Reader::new(Cursor::new(bytes));
    let vp = Parser::<Vertex>::new();
    let header = vp.read_header(&mut reader).map_err(|e| {
        let mut m = message(&e);
        // ply-rs-bw's "Couldn't parse line." is followed by the line on its next line.
        if let (true, Some(l)) = (m.starts_with("Couldn't parse line"), e.line()) {
            let text = bytes.split(|&b| b == b'\n').nth(l.saturating_sub(1));
            let text = String::from_utf8_lossy(text.unwrap_or_default());
            let text: String = text.trim().chars().take(80).collect();
            m = format!("cannot parse {text:?}");
        }
        InputError::new(
            path,
            e.line().map_or(Location::File, Location::Line),
            format!("bad PLY header: {m}"),
        )
    })?;
    let header_end = reader.get_ref().position();
    let vertex_line = header_line(bytes, "element vertex").map_or(Location::File, Location::Line);
    let vertex = header.elements.get("vertex").ok_or_else(|| {
        InputError::new(path, Location::File, "no element \"vertex\" in the header")
    })?;
    let mut present = [false; 7];
    for (name, p) in &vertex.properties {
        if let Some(i) = slot(name) {
            match &p.data_type {
                PropertyType::Scalar(ScalarType::Float | ScalarType::Double) => present[i] = true,
                t => {
                    if i < 3 {
                        return Err(InputError::new(
                            path,
                            header_line(bytes, &format!("property {} {name}", type_word(t)))
                                .map_or(vertex_line, Location::Line),
                            format!("vertex property {name:?} must be float or double"),
                        ));
                    }
                }
            }
        }
    }
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        if !present[i] {
            return Err(InputError::new(
                path,
                vertex_line,
                format!("element vertex has no float property {axis:?}"),
            ));
        }
    }
    if header.encoding != Encoding::Ascii {
        check_binary_size(path, bytes, header_end, &header)?;
    }
    let vertices = if header.encoding == Encoding::Ascii {
        read_ascii(path, bytes, header_end as usize, &header)?
    } else {
        let v = read_binary(path, &mut reader, &vp, &header)?;
        if let Some((i, (k, value))) = v
            .iter()
            .enumerate()
            .find_map(|(i, v)| v.overflow.map(|o| (i, o)))
        {
            return Err(InputError::new(
                path,
                vertex_offset(&header, header_end, i).map_or(Location::File, Location::Byte),
                format!(
                    "vertex {i}: property {:?} value {value:e} {OUT_OF_RANGE}",
                    NAMES[k][0]
                ),
            ));
        }
        v
    };
    let n = vertices.len();
    let points: Vec<[f32; 3]> = vertices.iter().map(|v| [v.v[0], v.v[1], v.v[2]]).collect();
    let normals = (present[3] && present[4] && present[5])
        .then(|| vertices.iter().map(|v| [v.v[3], v.v[4], v.v[5]]).collect());
    let curvature = present[6].then(|| vertices.iter().map(|v| v.v[6]).collect());
    let info = |key: &str| {
        header.obj_infos.iter().find_map(|o| {
            let mut w = o.split_ascii_whitespace();
            (w.next() == Some(key))
                .then(|| w.next()?.parse::<usize>().ok())
                .flatten()
        })
    };
    let (width, height) = match (info("width"), info("height")) {
        (Some(w), Some(h)) if w.checked_mul(h) == Some(n) => (w, h),
        _ => (n, 1),
    };
    Ok(Cloud {
        points,
        width,
        height,
        organized: height > 1,
        viewpoint: None,
        normals,
        curvature,
        status: None,
    })
}

/// Binary data, through ply-rs-bw; errors at the byte where reading stopped.
fn read_binary(
    path: &Path,
    reader: &mut parser::Reader<Cursor<&[u8]>>,
    vp: &Parser<Vertex>,
    header: &Header,
) -> Result<Vec<Vertex>, InputError> {
    let skip = Parser::<Skip>::new();
    for (name, def) in &header.elements {
        let r = if name == "vertex" {
            vp.read_payload_for_element(reader, def, header).map(Some)
        } else if def.properties.is_empty() {
            // No properties, no bytes: nothing to read however large the count.
            Ok(None)
        } else {
            skip.read_payload_for_element(reader, def, header)
                .map(|_| None)
        };
        match r {
            Ok(Some(v)) => return Ok(v),
            Ok(None) => {}
            Err(e) => {
                return Err(InputError::new(
                    path,
                    Location::Byte(reader.get_ref().position()),
                    format!("element {name:?}: {}", message(&e)),
                ));
            }
        }
    }
    unreachable!("the header has a vertex element")
}

/// Ascii data, one element a line. Read here rather than by ply-rs-bw, whose grammar
/// has no NaN: points without a measurement are NaN.
fn read_ascii(
    path: &Path,
    bytes: &[u8],
    header_end: usize,
    header: &Header,
) -> Result<Vec<Vertex>, InputError> {
    let first = 1 + bytes[..header_end].iter().filter(|&&b| b == b'\n').count();
    let data = &bytes[header_end..];
    let text = std::str::from_utf8(data).map_err(|e| {
        let l = data[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        InputError::new(path, Location::Line(first + l), "not UTF-8 text")
    })?;
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (first + i, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let mut last_line = first;
    let mut vertices = None;
    for (name, def) in &header.elements {
        let is_vertex = name == "vertex";
        if def.properties.is_empty() {
            continue;
        }
        // A dishonest count cannot make this allocate more than the file could hold.
        let mut out = Vec::with_capacity(if is_vertex {
            def.count.min(data.len() / 2 + 1)
        } else {
            0
        });
        for n in 0..def.count {
            let Some((line, l)) = lines.next() else {
                return Err(InputError::new(
                    path,
                    Location::Line(last_line),
                    format!("the file ends after {n} of {} {name:?} elements", def.count),
                ));
            };
            last_line = line;
            if !is_vertex {
                continue;
            }
            let at = Location::Line(line);
            let mut tokens = l.split_ascii_whitespace();
            let mut v = Vertex::default();
            for (pname, p) in &def.properties {
                let mut next = || {
                    tokens.next().ok_or_else(|| {
                        InputError::new(path, at, format!("no value for property {pname:?}"))
                    })
                };
                match &p.data_type {
                    PropertyType::Scalar(t) => {
                        let tok = next()?;
                        let ok = match t {
                            ScalarType::Float | ScalarType::Double => match tok.parse::<f64>() {
                                Ok(x) => {
                                    let Some(n) = narrow_f64(x) else {
                                        return Err(InputError::new(
                                            path,
                                            at,
                                            format!(
                                                "property {pname:?} value {tok:?} {OUT_OF_RANGE}"
                                            ),
                                        ));
                                    };
                                    if let Some(i) = slot(pname) {
                                        v.v[i] = n;
                                    }
                                    true
                                }
                                Err(_) => false,
                            },
                            _ => tok.parse::<i64>().is_ok(),
                        };
                        if !ok {
                            return Err(InputError::new(
                                path,
                                at,
                                format!(
                                    "property {pname:?} value {tok:?} is not a {}",
                                    type_word(&p.data_type)
                                ),
                            ));
                        }
                    }
                    PropertyType::List(..) => {
                        let tok = next()?;
                        let len: usize = tok.parse().map_err(|_| {
                            InputError::new(
                                path,
                                at,
                                format!("list {pname:?} length {tok:?} is not a count"),
                            )
                        })?;
                        for _ in 0..len {
                            next()?;
                        }
                    }
                }
            }
            if let Some(extra) = tokens.next() {
                return Err(InputError::new(
                    path,
                    at,
                    format!("more values than properties (from {extra:?})"),
                ));
            }
            out.push(v);
        }
        if is_vertex {
            vertices = Some(out);
        }
    }
    if let Some((line, _)) = lines.next() {
        return Err(InputError::new(
            path,
            Location::Line(line),
            format!("more data than the header declares: its elements end on line {last_line}"),
        ));
    }
    Ok(vertices.expect("the header has a vertex element"))
}

/// Byte offset of vertex `i` when every element up to `vertex` has a fixed size.
fn vertex_offset(header: &Header, header_end: u64, i: usize) -> Option<u64> {
    let mut at = header_end;
    for (name, def) in &header.elements {
        let mut rec = 0u64;
        for (_, p) in &def.properties {
            match &p.data_type {
                PropertyType::Scalar(t) => rec += scalar_size(t) as u64,
                PropertyType::List(..) => return None,
            }
        }
        if name == "vertex" {
            return at.checked_add(rec.checked_mul(i as u64)?);
        }
        at = at.checked_add(rec.checked_mul(def.count as u64)?)?;
    }
    None
}

fn type_word(t: &PropertyType) -> String {
    let s = |t: &ScalarType| {
        match t {
            ScalarType::Char => "char",
            ScalarType::UChar => "uchar",
            ScalarType::Short => "short",
            ScalarType::UShort => "ushort",
            ScalarType::Int => "int",
            ScalarType::UInt => "uint",
            ScalarType::Float => "float",
            ScalarType::Double => "double",
        }
        .to_string()
    };
    match t {
        PropertyType::Scalar(a) => s(a),
        PropertyType::List(a, b) => format!("list {} {}", s(a), s(b)),
    }
}

/// For binary files whose elements up to `vertex` have only scalars: whether the data
/// fits in the file, before anything is read.
fn check_binary_size(
    path: &Path,
    bytes: &[u8],
    header_end: u64,
    header: &Header,
) -> Result<(), InputError> {
    let mut need: u64 = 0;
    for (name, def) in &header.elements {
        let mut rec = 0u64;
        for (_, p) in &def.properties {
            match &p.data_type {
                PropertyType::Scalar(t) => rec += scalar_size(t) as u64,
                // A list's size is only known by reading it.
                PropertyType::List(..) => return Ok(()),
            }
        }
        need = need.saturating_add(rec.saturating_mul(def.count as u64));
        if name == "vertex" {
            break;
        }
    }
    let have = bytes.len() as u64 - header_end;
    if have < need {
        return Err(InputError::new(
            path,
            Location::Byte(bytes.len() as u64),
            format!(
                "truncated: the elements up to vertex need {need} bytes of data, the file has {have}"
            ),
        ));
    }
    Ok(())
}

/// The PLY file of a cloud with normals: element `vertex` with float properties `x y z
/// normal_x normal_y normal_z curvature`.
pub fn encode_ply(
    cloud: &Cloud,
    normals: &[PointNormal],
    encoding: PlyEncoding,
) -> Result<Vec<u8>, String> {
    let mut header = Header::new();
    header.encoding = match encoding {
        PlyEncoding::Ascii => Encoding::Ascii,
        PlyEncoding::BinaryLittleEndian => Encoding::BinaryLittleEndian,
    };
    header
        .comments
        .push("normals estimated by normal-rtl".to_string());
    if cloud.organized {
        header.obj_infos.push(format!("width {}", cloud.width));
        header.obj_infos.push(format!("height {}", cloud.height));
    }
    let mut el = ElementDef::new("vertex".to_string());
    el.count = cloud.points.len();
    for n in NAMES {
        el.properties.add(PropertyDef::new(
            n[0].to_string(),
            PropertyType::Scalar(ScalarType::Float),
        ));
    }
    header.elements.add(el.clone());
    let w = Writer::<Vertex>::new();
    let mut out = Vec::new();
    w.write_header(&mut out, &header)
        .map_err(|e| e.to_string())?;
    for (p, n) in cloud.points.iter().zip(normals) {
        let r = super::types::record(n);
        let v = Vertex {
            v: [p[0], p[1], p[2], r[0], r[1], r[2], r[3]],
            overflow: None,
        };
        match encoding {
            PlyEncoding::Ascii => w.write_ascii_element(&mut out, &v, &el),
            PlyEncoding::BinaryLittleEndian => w.write_little_endian_element(&mut out, &v, &el),
        }
        .map_err(|e| e.to_string())?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &[u8]) -> Result<Cloud, String> {
        parse_ply(Path::new("c.ply"), s).map_err(|e| e.to_string())
    }

    #[test]
    fn ascii_vertices_skip_other_properties() {
        let f = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty uchar red\n\
                 property double y\nproperty float z\nelement face 0\n\
                 property list uchar int vertex_indices\nend_header\n1 7 2 3\n4 8 5 nan\n";
        let c = parse(f.as_bytes()).unwrap();
        assert_eq!(c.points[0], [1.0, 2.0, 3.0]);
        assert_eq!(&c.points[1][..2], &[4.0, 5.0]);
        assert!(c.points[1][2].is_nan());
        assert!(c.normals.is_none());
    }

    #[test]
    fn errors_name_line_or_byte() {
        let f = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n\
                 end_header\n1 2\n";
        assert_eq!(
            parse(f.as_bytes()).unwrap_err(),
            "c.ply:3: element vertex has no float property \"z\""
        );
        let f = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n\
                 property float z\nend_header\n1 2 3\n1 2 x\n";
        assert_eq!(
            parse(f.as_bytes()).unwrap_err(),
            "c.ply:9: property \"z\" value \"x\" is not a float"
        );
        let mut f = b"ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n\
                 property float y\nproperty float z\nend_header\n"
            .to_vec();
        let len = f.len() + 13;
        f.extend_from_slice(&[0; 13]);
        assert_eq!(
            parse(&f).unwrap_err(),
            format!(
                "c.ply: byte {len}: truncated: the elements up to vertex need 24 bytes of \
                 data, the file has 13"
            )
        );
        assert_eq!(
            parse(b"PK\x03\x04").unwrap_err(),
            "c.ply:1: not a PLY file: it must start with \"ply\""
        );
    }
}
