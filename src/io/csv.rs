//! Text clouds: CSV and XYZ files, one point per line.
//!
//! Fields are separated by commas or, on lines without a comma, by spaces or tabs; `#`
//! starts a comment; blank lines are ignored. The first line may be a header naming the
//! columns: then `x`, `y` and `z` are found by name, as are `normal_x normal_y normal_z`
//! (or `nx ny nz`), `curvature` and `status` (this crate's CSV output). Without a header
//! the first three columns are x, y and z and further columns are ignored. Every line
//! must have as many fields as the first. A finite number beyond binary32's range is an
//! error, not infinity. The cloud is unorganized unless the user gives a width.
//!
//! The CSV writer writes `x,y,z,normal_x,normal_y,normal_z,curvature,status`, one row
//! per point in input order, each float in the shortest form that reads back to the same
//! bits (`NaN` where there is no value) and the status as a word.

use std::fmt::Write as _;
use std::path::Path;

use super::types::Cloud;
use super::{InputError, Location, NumberError, OUT_OF_RANGE, parse_f32};
use crate::point::{PointNormal, PointStatus};

fn fields(line: &str) -> Vec<&str> {
    if line.contains(',') {
        line.split(',').map(str::trim).collect()
    } else {
        line.split_ascii_whitespace().collect()
    }
}

/// Column positions of the values this reader keeps.
struct Columns {
    xyz: [usize; 3],
    normal: Option<[usize; 3]>,
    curvature: Option<usize>,
    status: Option<usize>,
    width: usize,
}

fn header_columns(path: &Path, line: usize, names: &[&str]) -> Result<Columns, InputError> {
    let lower: Vec<String> = names.iter().map(|n| n.to_ascii_lowercase()).collect();
    let find = |alts: &[&str]| lower.iter().position(|n| alts.contains(&n.as_str()));
    let at = Location::Line(line);
    let mut xyz = [0; 3];
    for (i, axis) in ["x", "y", "z"].iter().enumerate() {
        xyz[i] = find(&[axis]).ok_or_else(|| {
            InputError::new(
                path,
                at,
                format!("the header names no column {axis:?} (it needs x, y and z)"),
            )
        })?;
    }
    let normal = match (
        find(&["normal_x", "nx"]),
        find(&["normal_y", "ny"]),
        find(&["normal_z", "nz"]),
    ) {
        (Some(a), Some(b), Some(c)) => Some([a, b, c]),
        _ => None,
    };
    Ok(Columns {
        xyz,
        normal,
        curvature: find(&["curvature"]),
        status: find(&["status"]),
        width: names.len(),
    })
}

/// Parses a text cloud held in memory; `path` only names it in errors.
pub fn parse_text(path: &Path, bytes: &[u8]) -> Result<Cloud, InputError> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1;
        InputError::new(path, Location::Line(line), "not UTF-8 text (binary data?)")
    })?;
    let mut cols: Option<Columns> = None;
    let mut points = Vec::new();
    let mut normals = Vec::new();
    let mut curvature = Vec::new();
    let mut status = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let at = Location::Line(line);
        let body = raw.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let f = fields(body);
        let c = match &cols {
            Some(c) => c,
            None => {
                let is_header = f.iter().any(|t| t.parse::<f32>().is_err());
                let c = if is_header {
                    header_columns(path, line, &f)?
                } else {
                    if f.len() < 3 {
                        return Err(InputError::new(
                            path,
                            at,
                            format!("expected at least 3 fields \"x y z\", found {}", f.len()),
                        ));
                    }
                    Columns {
                        xyz: [0, 1, 2],
                        normal: None,
                        curvature: None,
                        status: None,
                        width: f.len(),
                    }
                };
                cols = Some(c);
                if is_header {
                    continue;
                }
                cols.as_ref().expect("just set")
            }
        };
        if f.len() != c.width {
            return Err(InputError::new(
                path,
                at,
                format!(
                    "expected {} fields like the first line, found {}",
                    c.width,
                    f.len()
                ),
            ));
        }
        let num = |k: usize, what: &str| -> Result<f32, InputError> {
            parse_f32(f[k]).map_err(|e| {
                let why = match e {
                    NumberError::NotANumber => "is not a number",
                    NumberError::OutOfRange => OUT_OF_RANGE,
                };
                InputError::new(path, at, format!("{what} value {:?} {why}", f[k]))
            })
        };
        points.push([
            num(c.xyz[0], "x")?,
            num(c.xyz[1], "y")?,
            num(c.xyz[2], "z")?,
        ]);
        if let Some(n) = c.normal {
            normals.push([
                num(n[0], "normal_x")?,
                num(n[1], "normal_y")?,
                num(n[2], "normal_z")?,
            ]);
        }
        if let Some(k) = c.curvature {
            curvature.push(num(k, "curvature")?);
        }
        if let Some(k) = c.status {
            status.push(
                PointStatus::from_name(f[k]).ok_or_else(|| {
                    InputError::new(path, at, format!("unknown status {:?}", f[k]))
                })?,
            );
        }
    }
    if points.is_empty() {
        return Err(InputError::new(
            path,
            Location::File,
            "no points (the file is empty, all comments or only a header)",
        ));
    }
    let c = cols.expect("points were read");
    let mut cloud = Cloud::unorganized(points);
    cloud.normals = c.normal.map(|_| normals);
    cloud.curvature = c.curvature.map(|_| curvature);
    cloud.status = c.status.map(|_| status);
    Ok(cloud)
}

/// The CSV file of a cloud with normals.
pub fn encode_csv(cloud: &Cloud, normals: &[PointNormal]) -> Vec<u8> {
    let mut s = String::with_capacity(64 * cloud.points.len() + 64);
    s.push_str("x,y,z,normal_x,normal_y,normal_z,curvature,status\n");
    for (p, n) in cloud.points.iter().zip(normals) {
        let r = super::types::record(n);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{}",
            p[0],
            p[1],
            p[2],
            r[0],
            r[1],
            r[2],
            r[3],
            n.status.name()
        );
    }
    s.into_bytes()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Cloud, String> {
        parse_text(Path::new("c.csv"), s.as_bytes()).map_err(|e| e.to_string())
    }

    #[test]
    fn with_and_without_header() {
        let c = parse("# a cloud\n1 2 3\n\n4\t5\t6 # tab separated\n").unwrap();
        assert_eq!(c.points, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        let c = parse("z,y,x,intensity\n3,2,1,9\n").unwrap();
        assert_eq!(c.points, vec![[1.0, 2.0, 3.0]]);
        assert!(!c.organized);
    }

    #[test]
    fn errors_name_the_line() {
        for (text, err) in [
            (
                "1 2 3\n1 2\n",
                "c.csv:2: expected 3 fields like the first line, found 2",
            ),
            (
                "x,y,z\n1,2,3\n1,,3\n",
                "c.csv:3: y value \"\" is not a number",
            ),
            (
                "a,b,c\n1,2,3\n",
                "c.csv:1: the header names no column \"x\" (it needs x, y and z)",
            ),
            (
                "x y z\n",
                "c.csv: no points (the file is empty, all comments or only a header)",
            ),
        ] {
            assert_eq!(parse(text).unwrap_err(), err, "{text:?}");
        }
    }
}
