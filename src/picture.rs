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

/// The embedded font's family name, registered with plotters on first use: Liberation Sans
/// (`assets/fonts/`, SIL Open Font License 1.1), so that text is drawn the same on every
/// machine and no system font is looked up.
pub(crate) fn font_family() -> &'static str {
    static REGISTERED: std::sync::Once = std::sync::Once::new();
    REGISTERED.call_once(|| {
        plotters::style::register_font(
            "sans-serif",
            plotters::style::FontStyle::Normal,
            include_bytes!("../assets/fonts/LiberationSans-Regular.ttf"),
        )
        .unwrap_or_else(|_| panic!("the embedded font is a valid TrueType font"));
    });
    "sans-serif"
}

/// Layout of [`render`], in pixels.
const MARGIN: usize = 12;
const TITLE_H: usize = 28;
const LEGEND_H: usize = 112;
/// Diameter of the normal map's colour wheels.
const WHEEL: usize = 64;
const BAR_H: usize = 14;

/// Where [`render`] puts the two maps and the colour wheels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MapLayout {
    /// The normal map's left edge.
    pub normal_x: usize,
    /// The slope map's left edge.
    pub slope_x: usize,
    /// The maps' top edge.
    pub top: usize,
    /// Width and height of each map (the cloud's, scaled up by a whole factor).
    pub size: (usize, usize),
    /// The centres of the two colour wheels under the normal map: normals with `nz > 0`,
    /// then `nz < 0`.
    pub wheel_centres: [(usize, usize); 2],
}

impl MapLayout {
    /// The layout for a cloud of `width` x `height` points.
    pub fn of(width: usize, height: usize) -> Self {
        let scale = MIN_MAP_WIDTH.div_ceil(width.max(1)).max(1);
        let size = (width * scale, height * scale);
        let top = MARGIN + TITLE_H;
        let (r, y) = (WHEEL / 2, top + size.1 + MARGIN + WHEEL / 2);
        Self {
            normal_x: MARGIN,
            slope_x: 2 * MARGIN + size.0,
            top,
            size,
            wheel_centres: [(MARGIN + r, y), (2 * MARGIN + WHEEL + r, y)],
        }
    }

    fn image_size(&self) -> (usize, usize) {
        (
            self.slope_x + self.size.0 + MARGIN,
            self.top + self.size.1 + LEGEND_H,
        )
    }
}

/// The picture of an organized cloud's normals (`normals[row * width + column]`, NaN
/// where there is none), with slopes measured from `up`: the two maps side by side
/// ([`MapLayout`]), titled; under the normal map its colour wheels (the colour of every
/// normal, `nx` to the right and `ny` up, for `nz > 0` and for `nz < 0`) and the no-normal
/// grey; under the slope map its scale in degrees.
pub fn render(width: usize, height: usize, normals: &[[f32; 3]], up: [f64; 3]) -> Image {
    assert_eq!(normals.len(), width * height, "one normal per pixel");
    let l = MapLayout::of(width, height);
    let scale = l.size.0 / width.max(1);
    let (img_w, img_h) = l.image_size();
    let mut img = Image::new(img_w, img_h, BACKGROUND);
    // The maps are images: their pixels are written directly.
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
            let (x, y) = (c * scale, l.top + r * scale);
            img.fill(l.normal_x + x, y, scale, scale, nc);
            img.fill(l.slope_x + x, y, scale, scale, sc);
        }
    }
    // The colour wheels: the normal (u, v, +-sqrt(1 - u^2 - v^2)) at offset (u, -v) R.
    let rad = (WHEEL / 2) as f64;
    for (&(cx, cy), sign) in l.wheel_centres.iter().zip([1.0, -1.0]) {
        for dy in 0..WHEEL {
            for dx in 0..WHEEL {
                let u = (dx as f64 + 0.5 - rad) / rad;
                let v = (rad - dy as f64 - 0.5) / rad;
                let rr = u * u + v * v;
                if rr <= 1.0 {
                    let n = [u as f32, v as f32, (sign * (1.0 - rr).sqrt()) as f32];
                    img.set(cx + dx - WHEEL / 2, cy + dy - WHEEL / 2, normal_colour(n));
                }
            }
        }
    }
    // The slope scale, 0 to 90 degrees left to right.
    let bar_y = l.top + l.size.1 + MARGIN + 20;
    let (bx, bw) = (l.slope_x, l.size.0);
    for x in 0..bw {
        let deg = 90.0 * x as f64 / (bw.max(2) - 1) as f64;
        img.fill(bx + x, bar_y, 1, BAR_H, slope_colour(deg));
    }
    // The no-normal swatch beside the wheels.
    let (wx, wy) = l.wheel_centres[1];
    let lx = wx + WHEEL / 2 + MARGIN;
    let sw_y = wy + 4;
    img.fill(lx, sw_y, BAR_H, BAR_H, NO_NORMAL);
    let text = |img: &mut Image| -> Result<(), String> {
        use plotters::prelude::*;
        let (w, h) = (img.width as u32, img.height as u32);
        let root = BitMapBackend::with_buffer(&mut img.rgb, (w, h)).into_drawing_area();
        let e = |e: DrawingAreaErrorKind<_>| e.to_string();
        let font = font_family();
        let title = TextStyle::from((font, 16).into_font()).color(&BLACK);
        let small = TextStyle::from((font, 13).into_font()).color(&BLACK);
        let at = |x: usize, y: usize| (x as i32, y as i32);
        let centred = |s: &str, x: usize, y: usize| -> Result<(), String> {
            let tw = root.estimate_text_size(s, &small).map_err(e)?.0 as usize;
            root.draw_text(s, &small, at(x.saturating_sub(tw / 2), y))
                .map_err(e)
        };
        root.draw_text(
            "Normals: (n + 1) / 2 as RGB",
            &title,
            at(l.normal_x, MARGIN),
        )
        .map_err(e)?;
        root.draw_text("Slope from the up axis", &title, at(l.slope_x, MARGIN))
            .map_err(e)?;
        for (&(cx, cy), label) in l.wheel_centres.iter().zip(["nz > 0", "nz < 0"]) {
            centred(label, cx, cy + WHEEL / 2 + 4)?;
        }
        root.draw_text("nx to the right, ny up", &small, at(lx, wy - 22))
            .map_err(e)?;
        root.draw_text("no normal", &small, at(lx + BAR_H + 6, sw_y))
            .map_err(e)?;
        root.draw_text(
            "slope in degrees (0: facing up, 90: vertical)",
            &small,
            at(bx, bar_y - 18),
        )
        .map_err(e)?;
        for deg in [0, 30, 60, 90] {
            let x = bx + ((bw.saturating_sub(1)) as f64 * f64::from(deg) / 90.0).round() as usize;
            root.draw(&Rectangle::new(
                [at(x, bar_y + BAR_H), at(x + 1, bar_y + BAR_H + 4)],
                BLACK.filled(),
            ))
            .map_err(e)?;
            let label = format!("{deg}°");
            let tw = root.estimate_text_size(&label, &small).map_err(e)?.0 as usize;
            let tx = x.saturating_sub(tw / 2).clamp(bx, bx + bw - tw.min(bw));
            root.draw_text(&label, &small, at(tx, bar_y + BAR_H + 6))
                .map_err(e)?;
        }
        root.present().map_err(e)
    };
    text(&mut img).unwrap_or_else(|e| panic!("drawing into a bitmap of its own size: {e}"));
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
        let l = MapLayout::of(2, 1);
        assert_eq!(l.size, (256, 128));
        let y = l.top + 10;
        assert_eq!(img.pixel(l.normal_x + 10, y), [128, 128, 255]);
        assert_eq!(img.pixel(l.normal_x + 200, y), NO_NORMAL);
        assert_eq!(img.pixel(l.slope_x + 10, y), slope_colour(0.0));
        assert_eq!(img.pixel(l.slope_x + 200, y), NO_NORMAL);
        assert_eq!(l.slope_x, l.normal_x + 256 + MARGIN);
        assert_eq!(img.width, l.slope_x + 256 + MARGIN);
        assert!(img.encode_png().unwrap().starts_with(b"\x89PNG"));
    }

    #[test]
    fn the_wheels_show_the_normal_colours_and_the_titles_are_drawn() {
        let img = render(4, 4, &[[0.0, 0.0, 1.0]; 16], [0.0, 0.0, 1.0]);
        let l = MapLayout::of(4, 4);
        // (0, 0, 1) and (0, 0, -1) at the centres; a normal tilted to +x (more red) right
        // of them, to +y (more green) above them.
        for (&(cx, cy), blue) in l.wheel_centres.iter().zip([255u8, 0]) {
            let c = img.pixel(cx, cy);
            assert!(c[0].abs_diff(128) <= 3 && c[1].abs_diff(128) <= 3, "{c:?}");
            assert!(c[2].abs_diff(blue) <= 3, "{c:?}");
            assert!(img.pixel(cx + 28, cy)[0] > 225);
            assert!(img.pixel(cx, cy - 28)[1] > 225);
            // Outside the wheel, the background.
            assert_eq!(
                img.pixel(cx + WHEEL / 2 - 2, cy - WHEEL / 2 + 2),
                BACKGROUND
            );
        }
        // The titles are text: dark pixels in the title band above both maps.
        let dark = |x0: usize, x1: usize| {
            (MARGIN..MARGIN + 20)
                .any(|y| (x0..x1).any(|x| img.pixel(x, y).iter().all(|&v| v < 100)))
        };
        assert!(dark(l.normal_x, l.normal_x + 200));
        assert!(dark(l.slope_x, l.slope_x + 200));
        // Nothing is drawn over the maps.
        for y in l.top..l.top + l.size.1 {
            assert_eq!(img.pixel(l.normal_x + l.size.0 / 2, y), [128, 128, 255]);
        }
    }
}
