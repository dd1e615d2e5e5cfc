//! What the cloud readers and writers share: the [`Cloud`] they read into, the PCD
//! [`Viewpoint`], the encodings they write, and the record of one output point. Apart from
//! the dispatch by extension ([`super::cloud`]), so that a reader does not import the
//! module that imports it.

use crate::point::{PointNormal, PointStatus};

/// A PCD viewpoint: the sensor's position and orientation (PCD `VIEWPOINT tx ty tz qw qx qy
/// qz`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewpoint {
    /// Position (tx, ty, tz) in the cloud's frame.
    pub translation: [f64; 3],
    /// Orientation as a quaternion (qw, qx, qy, qz).
    pub rotation: [f64; 4],
}

impl Default for Viewpoint {
    fn default() -> Self {
        Self {
            translation: [0.0; 3],
            rotation: [1.0, 0.0, 0.0, 0.0],
        }
    }
}

/// A point cloud as read from a file.
///
/// Points are row-major for organized clouds: point `(row, column)` is at
/// `row * width + column`. Points where a sensor saw nothing are NaN.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Cloud {
    /// The points.
    pub points: Vec<[f32; 3]>,
    /// Columns of an organized cloud; the number of points otherwise.
    pub width: usize,
    /// Rows of an organized cloud; 1 otherwise.
    pub height: usize,
    /// Whether the points form a grid (a sensor image): `height > 1`, or a width given by
    /// the user for a format without one.
    pub organized: bool,
    /// The viewpoint the file declares (PCD `VIEWPOINT`), if any.
    pub viewpoint: Option<Viewpoint>,
    /// Normals stored in the file (`normal_x normal_y normal_z`), if any.
    pub normals: Option<Vec<[f32; 3]>>,
    /// Curvatures stored in the file (`curvature`), if any.
    pub curvature: Option<Vec<f32>>,
    /// Statuses stored in the file (the `status` column of this crate's CSV), if any.
    pub status: Option<Vec<PointStatus>>,
}

impl Cloud {
    /// The window of an organized cloud `height` rows by `width` columns whose top-left
    /// point is (`row`, `col`), with what the file stored for those points; an error that
    /// says why when the cloud is not organized or the window leaves it.
    ///
    /// ```
    /// use normal_rtl::io::cloud::Cloud;
    /// let c = Cloud::thesis_surface().crop(2, 3, 4, 5).unwrap();
    /// assert_eq!((c.width, c.height), (5, 4));
    /// assert_eq!(c.points[0], Cloud::thesis_surface().points[2 * 25 + 3]);
    /// assert!(Cloud::thesis_surface().crop(20, 0, 6, 1).is_err());
    /// ```
    pub fn crop(
        &self,
        row: usize,
        col: usize,
        height: usize,
        width: usize,
    ) -> Result<Self, String> {
        if !self.organized {
            return Err("only an organized cloud has rows and columns to crop".into());
        }
        let inside = |a: usize, n: usize, of: usize| a.checked_add(n).is_some_and(|e| e <= of);
        if height == 0
            || width == 0
            || !inside(row, height, self.height)
            || !inside(col, width, self.width)
        {
            return Err(format!(
                "rows {row}..{} and columns {col}..{} do not lie within its {} x {}",
                row.saturating_add(height),
                col.saturating_add(width),
                self.width,
                self.height
            ));
        }
        let pick = |i: usize| (row + i / width) * self.width + col + i % width;
        fn take<T: Copy>(
            v: &Option<Vec<T>>,
            n: usize,
            pick: impl Fn(usize) -> usize,
        ) -> Option<Vec<T>> {
            v.as_ref().map(|v| (0..n).map(|i| v[pick(i)]).collect())
        }
        let n = width * height;
        Ok(Self {
            points: (0..n).map(|i| self.points[pick(i)]).collect(),
            width,
            height,
            organized: true,
            viewpoint: self.viewpoint,
            normals: take(&self.normals, n, pick),
            curvature: take(&self.curvature, n, pick),
            status: take(&self.status, n, pick),
        })
    }

    /// An unorganized cloud of points.
    pub fn unorganized(points: Vec<[f32; 3]>) -> Self {
        Self {
            width: points.len(),
            height: 1,
            points,
            ..Self::default()
        }
    }

    /// An organized cloud, `width` columns by `points.len() / width` rows.
    ///
    /// Returns `None` unless `width` divides the number of points.
    pub fn organized(points: Vec<[f32; 3]>, width: usize) -> Option<Self> {
        if width == 0 || !points.len().is_multiple_of(width) {
            return None;
        }
        Some(Self {
            height: points.len() / width,
            width,
            points,
            organized: true,
            ..Self::default()
        })
    }

    /// The thesis's reconstructed 25 x 25 surface (thesis 3.4), organized.
    pub fn thesis_surface() -> Self {
        Self::organized(crate::thesis::surface(), crate::thesis::SIZE)
            .expect("the surface is 25 x 25")
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }
}

/// PCD data encodings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PcdData {
    /// `DATA ascii`.
    Ascii,
    /// `DATA binary` (little endian).
    #[default]
    Binary,
    /// `DATA binary_compressed` (LZF, one column after another).
    BinaryCompressed,
}

/// PLY encodings this crate writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PlyEncoding {
    /// `format ascii 1.0`.
    Ascii,
    /// `format binary_little_endian 1.0`.
    #[default]
    BinaryLittleEndian,
}

/// normal_x, normal_y, normal_z and curvature of one output point.
pub(crate) fn record(n: &PointNormal) -> [f32; 4] {
    [n.normal[0], n.normal[1], n.normal[2], n.curvature]
}
