//! The neighbourhood text format: one point `x y z` per line (separated by spaces, tabs or
//! commas; `#` starts a comment; blank lines are ignored). Each consecutive nine points form
//! one neighbourhood in ROM order (index 3 * row + column, centre at 4). `nan` and `inf`
//! are read as written; a finite number beyond binary32's range is an error.

use std::path::Path;

use super::{InputError, Location, NumberError, OUT_OF_RANGE, parse_f32};

/// Nine points in ROM order.
pub type Neighbourhood = [[f32; 3]; 9];

/// Parses neighbourhoods from text; `path` only names the source in errors.
pub fn parse_neighbourhoods(path: &Path, text: &str) -> Result<Vec<Neighbourhood>, InputError> {
    let mut points: Vec<([f32; 3], usize)> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let body = raw.split('#').next().unwrap_or("");
        let fields: Vec<&str> = body
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .collect();
        if fields.is_empty() {
            continue;
        }
        if fields.len() != 3 {
            return Err(InputError::new(
                path,
                Location::Line(line),
                format!(
                    "expected 3 coordinates \"x y z\", found {} fields",
                    fields.len()
                ),
            ));
        }
        let mut p = [0f32; 3];
        for (k, f) in fields.iter().enumerate() {
            p[k] = parse_f32(f).map_err(|e| {
                let why = match e {
                    NumberError::NotANumber => "is not a number",
                    NumberError::OutOfRange => OUT_OF_RANGE,
                };
                InputError::new(
                    path,
                    Location::Line(line),
                    format!("{} coordinate {f:?} {why}", ["x", "y", "z"][k]),
                )
            })?;
        }
        points.push((p, line));
    }
    if points.is_empty() {
        return Err(InputError::new(
            path,
            Location::File,
            "no points (the file is empty or all comments)",
        ));
    }
    if !points.len().is_multiple_of(9) {
        let last = points.last().map(|p| p.1).unwrap_or(0);
        return Err(InputError::new(
            path,
            Location::Line(last),
            format!(
                "{} points is not a multiple of 9: the last neighbourhood has only {}",
                points.len(),
                points.len() % 9
            ),
        ));
    }
    Ok(points
        .chunks_exact(9)
        .map(|c| std::array::from_fn(|i| c[i].0))
        .collect())
}

/// Reads neighbourhoods from a file.
pub fn read_neighbourhoods(path: &Path) -> Result<Vec<Neighbourhood>, InputError> {
    let bytes = std::fs::read(path)
        .map_err(|e| InputError::new(path, Location::File, format!("cannot read: {e}")))?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let off = e.valid_up_to();
        let line = bytes[..off].iter().filter(|&&b| b == b'\n').count() + 1;
        InputError::new(path, Location::Line(line), "not UTF-8 text (binary data?)")
    })?;
    parse_neighbourhoods(path, text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Vec<Neighbourhood>, String> {
        parse_neighbourhoods(Path::new("n.txt"), s).map_err(|e| e.to_string())
    }

    #[test]
    fn separators_comments_and_blank_lines() {
        let mut s = String::from("# header\n\n");
        for i in 0..9 {
            s += &format!("{i}\t{}, {} # point {i}\n", i + 1, i + 2);
        }
        let n = parse(&s).unwrap();
        assert_eq!(n.len(), 1);
        assert_eq!(n[0][4], [4.0, 5.0, 6.0]);
    }

    #[test]
    fn errors_name_file_and_line() {
        for (text, err) in [
            (
                "1 2\n",
                "n.txt:1: expected 3 coordinates \"x y z\", found 2 fields",
            ),
            (
                "1 2 3\n1 x 3\n",
                "n.txt:2: y coordinate \"x\" is not a number",
            ),
            (
                "1 2 3\n\n4 5 6\n",
                "n.txt:3: 2 points is not a multiple of 9: the last neighbourhood has only 2",
            ),
            (
                "# nothing\n",
                "n.txt: no points (the file is empty or all comments)",
            ),
        ] {
            assert_eq!(parse(text).unwrap_err(), err, "{text:?}");
        }
    }
}
