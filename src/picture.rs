//! Pictures of an organized cloud's normals: a normal map and a slope map side by side in
//! one PNG, with a legend.
//!
//! - Normal map: each component mapped from -1..1 to 0..255, `(n + 1) / 2`, as red, green
//!   and blue (the usual convention of normal maps).
//! - Slope map: the angle between the normal's line and the `up` axis, 0 to 90 degrees
//!   (normals are lines: the unit does not orient them, thesis 5.2.5), coloured from dark
//!   blue (flat) through green to yellow (vertical), with a colour bar below labelled 0°,
//!   45° and 90°.
//!
//! Pixels without a normal are grey. Small clouds are scaled up by a whole factor so that
//! each map is at least [`MIN_MAP_WIDTH`] pixels wide.

use std::path::Path;

use crate::io::cloud::{WriteError, write_atomically};

/// Smallest width a map is scaled up to.
pub const MIN_MAP_WIDTH: usize = 256;

/// Colour of pixels without a normal.
pub const NO_NORMAL: [u8; 3] = [128, 128, 128];

const BACKGROUND: [u8; 3] = [255, 255, 255];
const INK: [u8; 3] = [0, 0, 0];
const GAP: usize = 8;
/// Font scale: each font pixel becomes a 2 x 2 block.
const TEXT_SCALE: usize = 2;

/// An RGB image, row-major, 3 bytes a pixel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `3 * width * height` bytes.
    pub rgb: Vec<u8>,
}

impl Image {
    pub(crate) fn new(width: usize, height: usize, fill: [u8; 3]) -> Self {
        Self {
            width,
            height,
            rgb: fill
                .iter()
                .copied()
                .cycle()
                .take(3 * width * height)
                .collect(),
        }
    }

    /// The pixel at column `x`, row `y`.
    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        let i = 3 * (y * self.width + x);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    pub(crate) fn set(&mut self, x: usize, y: usize, c: [u8; 3]) {
        if x < self.width && y < self.height {
            let i = 3 * (y * self.width + x);
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    pub(crate) fn fill(&mut self, x: usize, y: usize, w: usize, h: usize, c: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.set(xx, yy, c);
            }
        }
    }

    /// The PNG file of this image.
    pub fn encode_png(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, self.width as u32, self.height as u32);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut w = enc.write_header().map_err(|e| e.to_string())?;
            w.write_image_data(&self.rgb).map_err(|e| e.to_string())?;
            w.finish().map_err(|e| e.to_string())?;
        }
        Ok(out)
    }
}

/// The normal-map colour of a unit normal.
pub fn normal_colour(n: [f32; 3]) -> [u8; 3] {
    n.map(|v| (((v.clamp(-1.0, 1.0) + 1.0) / 2.0) * 255.0).round() as u8)
}

/// Angle in degrees, 0..=90, between the line of `n` and the `up` axis (NaN when either
/// is zero or not finite).
pub fn slope_deg(n: [f32; 3], up: [f64; 3]) -> f64 {
    crate::reference::angle_deg(n.map(f64::from), up)
}

/// Viridis at 0, 1/4, 1/2, 3/4 and 1.
const RAMP: [[f64; 3]; 5] = [
    [68.0, 1.0, 84.0],
    [59.0, 82.0, 139.0],
    [33.0, 145.0, 140.0],
    [94.0, 201.0, 98.0],
    [253.0, 231.0, 37.0],
];

/// The slope-map colour of an angle in degrees (0 to 90).
pub fn slope_colour(deg: f64) -> [u8; 3] {
    if !deg.is_finite() {
        return NO_NORMAL;
    }
    let t = (deg / 90.0).clamp(0.0, 1.0) * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    std::array::from_fn(|c| (RAMP[i][c] * (1.0 - f) + RAMP[i + 1][c] * f).round() as u8)
}

/// 5 x 7 glyphs, one row a byte (bit 4 the leftmost column).
fn glyph(c: char) -> [u8; 7] {
    match c {
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '°' => [0x0C, 0x12, 0x12, 0x0C, 0x00, 0x00, 0x00],
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        '_' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F],
        '%' => [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03],
        ':' => [0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00],
        '*' => [0x00, 0x04, 0x15, 0x0E, 0x15, 0x04, 0x00],
        '<' => [0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02],
        '>' => [0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        '+' => [0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00],
        '/' => [0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        ',' => [0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        _ => [0; 7],
    }
}

const GLYPH_W: usize = 6 * TEXT_SCALE;
const GLYPH_H: usize = 7 * TEXT_SCALE;

fn text_width(s: &str) -> usize {
    s.chars().count() * GLYPH_W
}

fn draw_text(img: &mut Image, x: usize, y: usize, s: &str) {
    draw_text_scaled(img, x, y, s, TEXT_SCALE, INK);
}

/// Draws `s` in the 5 x 7 font (upper case; characters it lacks are blank), each font
/// pixel a `scale` x `scale` block, from the top-left corner (x, y).
pub(crate) fn draw_text_scaled(
    img: &mut Image,
    x: usize,
    y: usize,
    s: &str,
    scale: usize,
    colour: [u8; 3],
) {
    for (k, c) in s.chars().enumerate() {
        let g = glyph(c.to_ascii_uppercase());
        for (row, bits) in g.iter().enumerate() {
            for col in 0..5 {
                if bits & (0x10 >> col) != 0 {
                    img.fill(
                        x + k * 6 * scale + col * scale,
                        y + row * scale,
                        scale,
                        scale,
                        colour,
                    );
                }
            }
        }
    }
}

/// Width in pixels of `s` drawn at `scale`.
pub(crate) fn text_width_scaled(s: &str, scale: usize) -> usize {
    s.chars().count() * 6 * scale
}

/// The picture of an organized cloud's normals (`normals[row * width + column]`, NaN
/// where there is none), with slopes measured from `up`.
pub fn render(width: usize, height: usize, normals: &[[f32; 3]], up: [f64; 3]) -> Image {
    assert_eq!(normals.len(), width * height, "one normal per pixel");
    let scale = MIN_MAP_WIDTH.div_ceil(width.max(1)).max(1);
    let (mw, mh) = (width * scale, height * scale);
    let title_h = GLYPH_H + GAP;
    let bar_h = 16;
    let legend_h = GAP + bar_h + 4 + GLYPH_H + GAP;
    let img_w = GAP + mw + GAP + mw + GAP;
    let img_h = GAP + title_h + mh + legend_h;
    let mut img = Image::new(img_w, img_h, BACKGROUND);
    let (x0, x1, y0) = (GAP, 2 * GAP + mw, GAP + title_h);
    draw_text(&mut img, x0, GAP, "NORMALS (N+1)/2 = RGB");
    draw_text(&mut img, x1, GAP, "SLOPE TO UP");
    for r in 0..height {
        for c in 0..width {
            let n = normals[r * width + c];
            let ok = n.iter().all(|v| v.is_finite()) && n.iter().any(|&v| v != 0.0);
            let nc = if ok { normal_colour(n) } else { NO_NORMAL };
            let sc = if ok {
                slope_colour(slope_deg(n, up))
            } else {
                NO_NORMAL
            };
            img.fill(x0 + c * scale, y0 + r * scale, scale, scale, nc);
            img.fill(x1 + c * scale, y0 + r * scale, scale, scale, sc);
        }
    }
    // Colour bar under the slope map, 0 to 90 degrees left to right.
    let by = y0 + mh + GAP;
    for x in 0..mw {
        let deg = 90.0 * x as f64 / (mw.max(2) - 1) as f64;
        img.fill(x1 + x, by, 1, bar_h, slope_colour(deg));
    }
    let ty = by + bar_h + 4;
    for (deg, label) in [(0.0, "0°"), (45.0, "45°"), (90.0, "90°")] {
        let cx = x1 + (mw.saturating_sub(1) as f64 * deg / 90.0).round() as usize;
        img.fill(cx, by + bar_h, 1, 3, INK);
        let w = text_width(label);
        let lx = cx.saturating_sub(w / 2).clamp(x1, x1 + mw - w.min(mw));
        draw_text(&mut img, lx, ty, label);
    }
    // Under the normal map: what grey means.
    img.fill(x0, by, bar_h, bar_h, NO_NORMAL);
    draw_text(&mut img, x0 + bar_h + 6, by + 1, "NO NORMAL");
    img
}

/// Renders and writes the picture (temporary file, then rename).
pub fn write_png(
    path: &Path,
    width: usize,
    height: usize,
    normals: &[[f32; 3]],
    up: [f64; 3],
) -> Result<(), WriteError> {
    let bytes = render(width, height, normals, up)
        .encode_png()
        .map_err(|e| WriteError::new(path, e))?;
    write_atomically(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours() {
        assert_eq!(normal_colour([0.0, 0.0, 1.0]), [128, 128, 255]);
        assert_eq!(normal_colour([-1.0, 1.0, 0.0]), [0, 255, 128]);
        assert_eq!(slope_colour(0.0), [68, 1, 84]);
        assert_eq!(slope_colour(90.0), [253, 231, 37]);
        assert_eq!(slope_colour(f64::NAN), NO_NORMAL);
        assert!((slope_deg([0.0, 1.0, 1.0], [0.0, 0.0, 1.0]) - 45.0).abs() < 1e-9);
        // A normal pointing down is as flat as one pointing up.
        assert!(slope_deg([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]).abs() < 1e-12);
    }

    #[test]
    fn maps_sit_side_by_side() {
        // 2 x 1 cloud: a flat normal and a missing one; scaled up to 256 px per map.
        let n = [[0.0, 0.0, 1.0], [f32::NAN; 3]];
        let img = render(2, 1, &n, [0.0, 0.0, 1.0]);
        let y = GAP + GLYPH_H + GAP + 10;
        assert_eq!(img.pixel(GAP + 10, y), [128, 128, 255]);
        assert_eq!(img.pixel(GAP + 200, y), NO_NORMAL);
        let x1 = 2 * GAP + 256;
        assert_eq!(img.pixel(x1 + 10, y), slope_colour(0.0));
        assert_eq!(img.pixel(x1 + 200, y), NO_NORMAL);
        assert_eq!(img.width, 3 * GAP + 512);
        assert!(img.encode_png().unwrap().starts_with(b"\x89PNG"));
    }
}
