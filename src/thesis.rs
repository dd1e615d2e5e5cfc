//! Test data of the thesis: the four printed neighbourhoods of 5.2 with their published
//! normals, and a reconstruction of the 25 x 25 surface of 3.4.
//!
//! # The surface (thesis 3.4)
//!
//! Figures 30 and 31, which show the surface, are not in the text. What the text fixes:
//! a 5 m x 5 m patch sampled 25 x 25, `x = i * 5/24` along rows `i` and `y = j * 5/24`
//! along columns `j`; a flat high plain at `z = 0.5` (clear blue), a flat low plain at
//! `z = 0` (dark green), a ramp from 0.5 down towards 0.25 as x grows (clear green) and a
//! ramp from 0 up towards 0.25 as x grows (purple); the four neighbourhoods of 5.2; and
//! borders between clear blue and dark green and between clear green and purple whose
//! points "should not be used". The printed neighbourhoods fit
//! `z = 0.5 - (i - 14) * 0.25/11` (clear green) and `z = (i - 11) * 0.25/11` (purple), so
//! the clear green ramp leaves the high plain at row 14 and the purple ramp leaves the
//! low plain at row 11, both without a step. Their centres sit at (i, j) = (1, 1)
//! clear blue, (20, 12) dark green, (18, 1) clear green and (18, 20) purple.
//!
//! The reconstruction (rows i downwards, columns j to the right; `B` clear blue, `D` dark
//! green, `C` clear green, `P` purple; digits mark the centres of the 5.2 neighbourhoods):
//!
//! ```text
//! i\j0         1         2
//!    0123456789012345678901234
//! 00 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 01 B1BBBBBBBBDDDDDDDDDDDDDDD
//! 02 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 03 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 04 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 05 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 06 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 07 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 08 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 09 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 10 BBBBBBBBBBDDDDDDDDDDDDDDD
//! 11 BBBBBBBBBBPPPPPPPPPPPPPPP
//! 12 BBBBBBBBBBPPPPPPPPPPPPPPP
//! 13 BBBBBBBBBBPPPPPPPPPPPPPPP
//! 14 CCCCCCCCCCPPPPPPPPPPPPPPP
//! 15 CCCCCCCCCCPPPPPPPPPPPPPPP
//! 16 CCCCCCCCCCPPPPPPPPPPPPPPP
//! 17 CCCCCCCCCCPPPPPPPPPPPPPPP
//! 18 C3CCCCCCCCPPPPPPPPPP4PPPP
//! 19 CCCCCCCCCCDDDDDPPPPPPPPPP
//! 20 CCCCCCCCCCDD2DDPPPPPPPPPP
//! 21 CCCCCCCCCCDDDDDPPPPPPPPPP
//! 22 CCCCCCCCCCDDDDDPPPPPPPPPP
//! 23 CCCCCCCCCCDDDDDPPPPPPPPPP
//! 24 CCCCCCCCCCDDDDDPPPPPPPPPP
//! ```
//!
//! - Columns 0-9 are the high side: clear blue down to row 13, then the clear green ramp
//!   (continuous at row 14, z = 0.5, down to 0.273 at row 24).
//! - Columns 10-24 are the low side: dark green down to row 10, then the purple ramp
//!   (continuous at row 11, z = 0, up to 0.295 at row 24).
//! - The column border 9 | 10 is a step everywhere: 0.5 between clear blue and dark
//!   green (rows 0-10), 0.5 to 0.45 between clear blue and purple (rows 11-13),
//!   0.43 to 0.25 between clear green and purple (rows 14-18), 0.39 to 0.27 between
//!   clear green and dark green (rows 19-24). Every 3 x 3 neighbourhood that straddles
//!   it keeps 4 or 5 points under the distance test, so it yields no normal.
//! - The dark green neighbourhood of 5.2.2 lies at row 20 among the ramps, so the low
//!   plain also fills a channel at rows 19-24, columns 10-14, which the purple ramp meets
//!   with a step (0.16 at row 18 | 19, which the distance test lets through, 0.18 to
//!   0.30 along column 14 | 15, which it rejects from row 20 on).
//!
//! Coordinates are computed in f64 from these formulas and rounded once to f32, the
//! unit's ROM format (4.3.1.5). The printed neighbourhoods of 5.2 match the
//! surface to their 4 printed decimals, except the z of region 2 as printed (0.5 where
//! the text and the surface say 0).

/// Number of rows and of columns of the surface (thesis 3.4: 25 x 25 = 625 points).
pub const SIZE: usize = 25;

/// Grid spacing in metres: 5 m divided into 24 intervals (thesis 3.4; printed as 0.2083
/// in 5.2).
pub const SPACING: f64 = 5.0 / 24.0;

/// Distance threshold d_THR of the thesis, in metres (thesis 3.4).
pub const D_THR: f64 = 0.3;

/// Layout of the reconstructed surface, row i = line i, column j = character j; the same
/// map as the module documentation. Digits mark the centres of the 5.2 neighbourhoods and
/// stand for the zone of their region.
const LAYOUT: [&str; SIZE] = [
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "B1BBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBDDDDDDDDDDDDDDD",
    "BBBBBBBBBBPPPPPPPPPPPPPPP",
    "BBBBBBBBBBPPPPPPPPPPPPPPP",
    "BBBBBBBBBBPPPPPPPPPPPPPPP",
    "CCCCCCCCCCPPPPPPPPPPPPPPP",
    "CCCCCCCCCCPPPPPPPPPPPPPPP",
    "CCCCCCCCCCPPPPPPPPPPPPPPP",
    "CCCCCCCCCCPPPPPPPPPPPPPPP",
    "C3CCCCCCCCPPPPPPPPPP4PPPP",
    "CCCCCCCCCCDDDDDPPPPPPPPPP",
    "CCCCCCCCCCDD2DDPPPPPPPPPP",
    "CCCCCCCCCCDDDDDPPPPPPPPPP",
    "CCCCCCCCCCDDDDDPPPPPPPPPP",
    "CCCCCCCCCCDDDDDPPPPPPPPPP",
    "CCCCCCCCCCDDDDDPPPPPPPPPP",
];

/// The four regions of the surface (thesis 3.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Zone {
    /// Flat high plain, z = z_HI = 0.5 m.
    ClearBlue,
    /// Flat low plain, z = z_LO = 0 m.
    DarkGreen,
    /// Ramp from z_HI down towards z_MID = 0.25 m as x grows: `z = 0.5 - (i - 14) * 0.25/11`.
    ClearGreen,
    /// Ramp from z_LO up towards z_MID as x grows: `z = (i - 11) * 0.25/11`.
    Purple,
}

impl Zone {
    /// Height in metres of the zone's formula at row `i` (thesis 3.4; the ramp formulas
    /// are those the printed neighbourhoods of 5.2.3 and 5.2.4 fit).
    pub fn z(self, i: usize) -> f64 {
        let i = i as f64;
        match self {
            Zone::ClearBlue => 0.5,
            Zone::DarkGreen => 0.0,
            Zone::ClearGreen => 0.5 - (i - 14.0) * 0.25 / 11.0,
            Zone::Purple => (i - 11.0) * 0.25 / 11.0,
        }
    }
}

/// Zone of the reconstructed surface at row `i`, column `j` (thesis 3.4; layout in the
/// module documentation). Panics when `i` or `j` is not below [`SIZE`].
pub fn zone(i: usize, j: usize) -> Zone {
    match LAYOUT[i].as_bytes()[j] {
        b'B' | b'1' => Zone::ClearBlue,
        b'D' | b'2' => Zone::DarkGreen,
        b'C' | b'3' => Zone::ClearGreen,
        b'P' | b'4' => Zone::Purple,
        other => unreachable!("bad layout character {other}"),
    }
}

/// The reconstructed 25 x 25 surface of thesis 3.4 (figures 30 and 31), 625 points row
/// after row: index `i * 25 + j` holds `(i * 5/24, j * 5/24, z)` with z from the zone of
/// (i, j), each coordinate computed in f64 and rounded to f32.
pub fn surface() -> Vec<[f32; 3]> {
    let mut s = Vec::with_capacity(SIZE * SIZE);
    for i in 0..SIZE {
        for j in 0..SIZE {
            s.push([
                (i as f64 * SPACING) as f32,
                (j as f64 * SPACING) as f32,
                zone(i, j).z(i) as f32,
            ]);
        }
    }
    s
}

/// The 3 x 3 neighbourhood of the point at row `i`, column `j` of a row-major grid of
/// `width` columns, in the unit's ROM order (thesis 4.3.1.5, 5.2): index
/// `3 * (di + 1) + (dj + 1)` for row offset `di` and column offset `dj` in -1, 0, 1, so
/// the centre point is index 4.
///
/// Panics unless the point has all 8 neighbours inside the grid (thesis 3.3: only points
/// surrounded by 8 points get a normal).
pub fn neighbourhood(surface: &[[f32; 3]], width: usize, i: usize, j: usize) -> [[f32; 3]; 9] {
    assert!(
        width >= 3 && surface.len().is_multiple_of(width),
        "not a grid"
    );
    let height = surface.len() / width;
    assert!(
        i >= 1 && j >= 1 && i + 1 < height && j + 1 < width,
        "({i}, {j}) lacks 8 neighbours in a {height} x {width} grid"
    );
    std::array::from_fn(|n| surface[(i + n / 3 - 1) * width + (j + n % 3 - 1)])
}

/// One of the test neighbourhoods of thesis 5.2 with its published simulation result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// Region number and colour as named in 5.2, e.g. "1 clear blue".
    pub id: &'static str,
    /// Thesis section that prints it, e.g. "5.2.1".
    pub section: &'static str,
    /// The 9 points as printed (4 decimals, e.g. 3.958 where the table prints 3.958), in
    /// ROM order: index `3 * row + column`, row = printed table row (x fixed within a
    /// row), column = y growing; the centre point is index 4.
    pub points: [[f32; 3]; 9],
    /// Normal (NX, NY, NZ) the thesis publishes for this neighbourhood.
    pub published: [f64; 3],
}

impl Region {
    /// Row and column of the centre point on the surface of 3.4, from its printed
    /// coordinates (`round(x / (5/24))`, `round(y / (5/24))`).
    pub fn grid_centre(&self) -> (usize, usize) {
        let c = self.points[4];
        let idx = |v: f32| (f64::from(v) / SPACING).round() as usize;
        (idx(c[0]), idx(c[1]))
    }
}

/// Builds a printed table: three x values (one per row), three y values (one per
/// column), one z per row.
fn table(xs: [f32; 3], ys: [f32; 3], zs: [f32; 3]) -> [[f32; 3]; 9] {
    std::array::from_fn(|n| [xs[n / 3], ys[n % 3], zs[n / 3]])
}

/// The test neighbourhoods of thesis 5.2 (tables of 5.2.1 to 5.2.4, 17, 18, 19), with the
/// printed coordinates and the published normals. Region 2 appears twice: with z = 0.5
/// as its table prints and with z = 0 as its text says (the dark green plain); the thesis
/// publishes one result for it, which both give.
pub fn regions() -> Vec<Region> {
    let low = [0.0, 0.2083, 0.4167];
    let r2x = [3.9583, 4.1667, 4.3750];
    let r2y = [2.2917, 2.5, 2.7083];
    let ramp_x = [3.5417, 3.75, 3.958];
    let flat = [-5.7253e-8, -5.7253e-8, 0.9994];
    let r2_published = [-5.7253e-8, -5.7336e-8, 0.9987];
    vec![
        Region {
            id: "1 clear blue",
            section: "5.2.1",
            points: table(low, low, [0.5; 3]),
            published: flat,
        },
        Region {
            id: "2 dark green (as printed)",
            section: "5.2.2",
            points: table(r2x, r2y, [0.5; 3]),
            published: r2_published,
        },
        Region {
            id: "2 dark green (as the text says, z = 0)",
            section: "5.2.2",
            points: table(r2x, r2y, [0.0; 3]),
            published: r2_published,
        },
        Region {
            id: "3 clear green",
            section: "5.2.3",
            points: table(ramp_x, low, [0.4318, 0.4091, 0.3864]),
            published: [-0.1084, 0.0, -0.9941],
        },
        Region {
            id: "4 purple",
            section: "5.2.4",
            points: table(ramp_x, [3.9583, 4.1667, 4.3750], [0.1364, 0.1591, 0.1818]),
            published: [-0.1084, 0.0, 0.9941],
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doc_map_is_the_layout() {
        // The module documentation draws the layout by hand; keep it equal to LAYOUT.
        let src = include_str!("thesis.rs");
        let doc: Vec<&str> = src
            .lines()
            .filter_map(|l| l.strip_prefix("//! "))
            .filter(|l| l.len() == 28 && l.as_bytes()[..2].iter().all(u8::is_ascii_digit))
            .map(|l| &l[3..])
            .collect();
        assert_eq!(doc, LAYOUT);
    }

    #[test]
    fn layout_digits_are_region_centres() {
        for r in regions() {
            let (i, j) = r.grid_centre();
            let digit = r.id.as_bytes()[0];
            assert_eq!(LAYOUT[i].as_bytes()[j], digit, "{}", r.id);
        }
        let digits = LAYOUT
            .iter()
            .flat_map(|l| l.bytes())
            .filter(u8::is_ascii_digit)
            .count();
        assert_eq!(digits, 4);
    }

    #[test]
    fn neighbourhood_rom_order() {
        let s = surface();
        let n = neighbourhood(&s, SIZE, 5, 7);
        for di in 0..3 {
            for dj in 0..3 {
                assert_eq!(n[3 * di + dj], s[(4 + di) * SIZE + 6 + dj]);
            }
        }
    }

    #[test]
    #[should_panic]
    fn neighbourhood_needs_eight_neighbours() {
        let _ = neighbourhood(&surface(), SIZE, 0, 5);
    }
}
