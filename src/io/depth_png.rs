//! 16-bit depth images (PNG, one grey channel) as organized clouds, through the png crate.
//!
//! Pixel `(u, v)` (column, row) with depth sample `d` becomes the point
//! `z = d * depth_scale`, `x = (u - cx) z / fx`, `y = (v - cy) z / fy` of a pinhole camera
//! (x right, y down, z forward); `d = 0` means no measurement and becomes a NaN point.
//! The cloud is organized, one point per pixel in row-major order.

use std::io::Cursor;
use std::path::Path;

use png::{BitDepth, ColorType, Decoder, Transformations};

use super::cloud::Cloud;
use super::{InputError, Location};

/// Pinhole intrinsics; a `None` takes the default named on each field.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Intrinsics {
    /// Focal length in pixels along u (default 525, the Kinect's).
    pub fx: Option<f64>,
    /// Focal length in pixels along v (default 525).
    pub fy: Option<f64>,
    /// Principal point u (default `(width - 1) / 2`).
    pub cx: Option<f64>,
    /// Principal point v (default `(height - 1) / 2`).
    pub cy: Option<f64>,
    /// Metres per depth unit (default 0.001: millimetres).
    pub depth_scale: Option<f64>,
}

/// The Kinect's focal length in pixels, the default of [`Intrinsics`].
pub const DEFAULT_FOCAL: f64 = 525.0;
/// Millimetres, the default depth unit of [`Intrinsics`].
pub const DEFAULT_DEPTH_SCALE: f64 = 0.001;

impl Intrinsics {
    /// `[fx, fy, cx, cy, depth_scale]` for an image of this size.
    pub fn resolve(&self, width: usize, height: usize) -> [f64; 5] {
        [
            self.fx.unwrap_or(DEFAULT_FOCAL),
            self.fy.unwrap_or(DEFAULT_FOCAL),
            self.cx.unwrap_or((width as f64 - 1.0) / 2.0),
            self.cy.unwrap_or((height as f64 - 1.0) / 2.0),
            self.depth_scale.unwrap_or(DEFAULT_DEPTH_SCALE),
        ]
    }
}

/// The points of a depth image: row-major, `d = 0` as NaN.
pub fn depth_to_points(width: usize, depth: &[u16], k: [f64; 5]) -> Vec<[f32; 3]> {
    let [fx, fy, cx, cy, scale] = k;
    depth
        .iter()
        .enumerate()
        .map(|(i, &d)| {
            if d == 0 {
                return [f32::NAN; 3];
            }
            let (u, v) = ((i % width) as f64, (i / width) as f64);
            let z = d as f64 * scale;
            [
                ((u - cx) * z / fx) as f32,
                ((v - cy) * z / fy) as f32,
                z as f32,
            ]
        })
        .collect()
}

fn decode_error(path: &Path, bytes: &[u8], e: png::DecodingError) -> InputError {
    match e {
        png::DecodingError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            InputError::new(
                path,
                Location::Byte(bytes.len() as u64),
                "truncated PNG: the file ends inside the image",
            )
        }
        e => InputError::new(path, Location::File, format!("bad PNG: {e}")),
    }
}

/// Parses a 16-bit depth PNG held in memory; `path` only names it in errors.
pub fn parse_depth_png(
    path: &Path,
    bytes: &[u8],
    camera: &Intrinsics,
) -> Result<Cloud, InputError> {
    if !bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        return Err(InputError::new(
            path,
            Location::Byte(0),
            "not a PNG file (no PNG signature)",
        ));
    }
    let mut dec = Decoder::new(Cursor::new(bytes));
    dec.set_transformations(Transformations::IDENTITY);
    let mut reader = dec.read_info().map_err(|e| decode_error(path, bytes, e))?;
    let info = reader.info();
    let (color, depth) = (info.color_type, info.bit_depth);
    if color != ColorType::Grayscale || depth != BitDepth::Sixteen {
        return Err(InputError::new(
            path,
            Location::File,
            format!(
                "expected a 16-bit greyscale depth image, found {color:?} of {} bits",
                depth as u8
            ),
        ));
    }
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| InputError::new(path, Location::File, "the image is too large to decode"))?;
    let mut buf = vec![0u8; size];
    let out = reader
        .next_frame(&mut buf)
        .map_err(|e| decode_error(path, bytes, e))?;
    let (w, h) = (out.width as usize, out.height as usize);
    let depth: Vec<u16> = (0..h)
        .flat_map(|r| {
            let row = &buf[r * out.line_size..r * out.line_size + 2 * w];
            row.chunks_exact(2)
                .map(|c| u16::from_be_bytes([c[0], c[1]]))
        })
        .collect();
    let k = camera.resolve(w, h);
    if !(k[0].is_finite() && k[0] != 0.0 && k[1].is_finite() && k[1] != 0.0) {
        return Err(InputError::new(
            path,
            Location::File,
            "the focal lengths fx and fy must be finite and non-zero",
        ));
    }
    if !(k[2].is_finite() && k[3].is_finite() && k[4].is_finite() && k[4] > 0.0) {
        return Err(InputError::new(
            path,
            Location::File,
            "cx and cy must be finite and the depth scale finite and positive",
        ));
    }
    let mut cloud =
        Cloud::organized(depth_to_points(w, &depth, k), w).expect("w divides w * h points");
    cloud.organized = true;
    Ok(cloud)
}

/// A 16-bit greyscale PNG of a depth image, row-major (for tests and tools).
pub fn encode_depth_png(width: u32, height: u32, depth: &[u16]) -> Result<Vec<u8>, String> {
    if depth.len() as u64 != width as u64 * height as u64 {
        return Err(format!(
            "{} samples for a {width} x {height} image",
            depth.len()
        ));
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width, height);
        enc.set_color(ColorType::Grayscale);
        enc.set_depth(BitDepth::Sixteen);
        let mut w = enc.write_header().map_err(|e| e.to_string())?;
        let data: Vec<u8> = depth.iter().flat_map(|d| d.to_be_bytes()).collect();
        w.write_image_data(&data).map_err(|e| e.to_string())?;
        w.finish().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pinhole_back_projection() {
        let png = encode_depth_png(3, 2, &[1000, 0, 2000, 1500, 1500, 1500]).unwrap();
        let k = Intrinsics {
            fx: Some(100.0),
            fy: Some(200.0),
            cx: Some(1.0),
            cy: Some(0.0),
            depth_scale: Some(0.001),
        };
        let c = parse_depth_png(Path::new("d.png"), &png, &k).unwrap();
        assert_eq!((c.width, c.height, c.organized), (3, 2, true));
        // u = 0, v = 0, z = 1 m: x = (0 - 1) * 1 / 100.
        assert_eq!(c.points[0], [-0.01, 0.0, 1.0]);
        assert!(c.points[1].iter().all(|v| v.is_nan()));
        // u = 2, v = 1, z = 1.5 m: x = 1.5 / 100, y = 1.5 / 200.
        assert_eq!(c.points[5], [0.015, 0.0075, 1.5]);
    }

    #[test]
    fn errors() {
        let k = Intrinsics::default();
        let png = encode_depth_png(4, 4, &[7; 16]).unwrap();
        let e = parse_depth_png(Path::new("d.png"), &png[..png.len() - 20], &k).unwrap_err();
        assert_eq!(e.at, Location::Byte(png.len() as u64 - 20), "{e}");
        let e = parse_depth_png(Path::new("d.png"), b"GIF89a", &k).unwrap_err();
        assert_eq!(
            e.to_string(),
            "d.png: byte 0: not a PNG file (no PNG signature)"
        );
    }
}
