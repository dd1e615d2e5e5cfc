//! 16-bit depth images (PNG, one grey channel) as organized clouds, through the png crate.
//!
//! Pixel `(u, v)` (column, row) with depth sample `d` becomes the point
//! `z = d * depth_scale`, `x = (u - cx) z / fx`, `y = (v - cy) z / fy` of a pinhole camera
//! (x right, y down, z forward); `d = 0` means no measurement and becomes a NaN point.
//! The cloud is organized, one point per pixel in row-major order.
//!
//! The chunks are walked before decoding, so that a truncated chunk, a CRC mismatch or a
//! first chunk other than IHDR is reported at its byte; an image of more than
//! [`MAX_PIXELS`] pixels, or of more samples than its compressed data can expand to, is
//! refused before its buffer is allocated.

use std::io::Cursor;
use std::path::Path;

use png::{BitDepth, ColorType, Decoder, Transformations};

use super::types::Cloud;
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

/// The most pixels a depth image may have (8192 x 8192): its points take 12 bytes each.
pub const MAX_PIXELS: u64 = 1 << 26;

/// Deflate turns at most 1032 bytes into one compressed byte; an image whose pixels
/// would need more than that ratio of its IDAT bytes cannot be honest.
const DEFLATE_MAX_RATIO: u64 = 1032;

const PNG_SIGNATURE: &[u8; 8] = b"\x89PNG\r\n\x1a\n";

/// CRC-32 (ISO 3309, as PNG uses it) of `data`.
fn crc32(data: &[u8]) -> u32 {
    const TABLE: [u32; 256] = {
        let mut t = [0u32; 256];
        let mut i = 0;
        while i < 256 {
            let mut c = i as u32;
            let mut k = 0;
            while k < 8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
                k += 1;
            }
            t[i] = c;
            i += 1;
        }
        t
    };
    !data.iter().fold(!0u32, |c, &b| {
        TABLE[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8)
    })
}

/// What the chunk walk learns: the declared size and the IDAT bytes.
struct Chunks {
    width: u32,
    height: u32,
    idat_bytes: u64,
}

/// Walks the chunks before decoding, so that damage is reported at its byte: a chunk that
/// runs past the end of the file, a CRC mismatch, a first chunk that is not IHDR, an
/// empty image.
fn walk_chunks(path: &Path, bytes: &[u8]) -> Result<Chunks, InputError> {
    let len = bytes.len();
    let mut pos = PNG_SIGNATURE.len();
    let mut chunks = Chunks {
        width: 0,
        height: 0,
        idat_bytes: 0,
    };
    while pos < len {
        if len - pos < 12 {
            return Err(InputError::new(
                path,
                Location::Byte(len as u64),
                format!("truncated PNG: the file ends inside the chunk at byte {pos}"),
            ));
        }
        let n = u32::from_be_bytes([bytes[pos], bytes[pos + 1], bytes[pos + 2], bytes[pos + 3]]);
        let kind = &bytes[pos + 4..pos + 8];
        let name = String::from_utf8_lossy(kind);
        if n > i32::MAX as u32 {
            return Err(InputError::new(
                path,
                Location::Byte(pos as u64),
                format!("chunk {name:?} declares {n} bytes, more than PNG allows"),
            ));
        }
        let n = n as usize;
        if len - pos - 12 < n {
            return Err(InputError::new(
                path,
                Location::Byte(len as u64),
                format!(
                    "truncated PNG: chunk {name:?} at byte {pos} declares {n} bytes, the file \
                     has {} after its header",
                    len - pos - 8
                ),
            ));
        }
        if pos == PNG_SIGNATURE.len() && kind != b"IHDR" {
            return Err(InputError::new(
                path,
                Location::Byte(pos as u64),
                format!("the first chunk is {name:?}, not IHDR"),
            ));
        }
        let body = &bytes[pos + 4..pos + 8 + n];
        let crc = &bytes[pos + 8 + n..pos + 12 + n];
        if crc32(body).to_be_bytes() != crc {
            return Err(InputError::new(
                path,
                Location::Byte(pos as u64),
                format!("chunk {name:?}: CRC mismatch (the file is damaged)"),
            ));
        }
        let data = &body[4..];
        match kind {
            b"IHDR" if pos == PNG_SIGNATURE.len() => {
                if n != 13 {
                    return Err(InputError::new(
                        path,
                        Location::Byte(pos as u64),
                        format!("IHDR has {n} bytes, not 13"),
                    ));
                }
                chunks.width = u32::from_be_bytes([data[0], data[1], data[2], data[3]]);
                chunks.height = u32::from_be_bytes([data[4], data[5], data[6], data[7]]);
                if chunks.width == 0 || chunks.height == 0 {
                    return Err(InputError::new(
                        path,
                        Location::Byte(pos as u64 + 8),
                        format!(
                            "the image declares {} x {} pixels: an image needs at least one",
                            chunks.width, chunks.height
                        ),
                    ));
                }
            }
            b"IDAT" => chunks.idat_bytes += n as u64,
            b"IEND" => break,
            _ => {}
        }
        pos += 12 + n;
    }
    Ok(chunks)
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
    if bytes.is_empty() {
        return Err(InputError::new(path, Location::File, "the file is empty"));
    }
    if !bytes.starts_with(PNG_SIGNATURE) {
        return Err(InputError::new(
            path,
            Location::Byte(0),
            "not a PNG file (no PNG signature)",
        ));
    }
    let chunks = walk_chunks(path, bytes)?;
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
    // The size is checked against the file before the image buffer is allocated.
    let (w, h) = (chunks.width as u64, chunks.height as u64);
    let pixels = w * h;
    let raw = h * (1 + 2 * w);
    let size_error = |why: String| {
        InputError::new(
            path,
            Location::Byte(PNG_SIGNATURE.len() as u64 + 8),
            format!("the image declares {w} x {h} pixels: {why}"),
        )
    };
    if pixels > MAX_PIXELS {
        return Err(size_error(format!(
            "more than the {MAX_PIXELS} this reader takes"
        )));
    }
    if raw > chunks.idat_bytes.saturating_mul(DEFLATE_MAX_RATIO) + 1024 {
        return Err(size_error(format!(
            "{raw} bytes of samples cannot come from {} bytes of image data",
            chunks.idat_bytes
        )));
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
