//! A normal for every point of a cloud (thesis 5.4, future work): each point's
//! neighbourhood goes through the unit, cycle-accurate or untimed, on all cores.
//!
//! # Neighbourhoods
//!
//! - Organized clouds (sensor images, the thesis surface): the point and its 8 grid
//!   neighbours in ROM order, index `3 * (di + 1) + (dj + 1)` for row offset `di` and
//!   column offset `dj` in -1, 0, 1 (thesis 4.3.1.5), as [`crate::thesis::neighbourhood`].
//!   Points on the border of the grid have no such neighbourhood (status `border`); a
//!   point that is NaN or infinite is `invalid_point`; a point with such a neighbour is
//!   `invalid_neighbourhood`. None of these is fed to the unit.
//! - Unorganized clouds: the point at the centre (index 4) and its 8 nearest other finite
//!   points (a k-d tree, kiddo), nearest first in indices 0, 1, 2, 3, 5, 6, 7, 8; ties in
//!   distance are broken by the lower point index. A cloud with fewer than 9 finite points
//!   gives `too_few_neighbours`.
//!
//! # What is written per point
//!
//! The unit's normal for `ok` and `not_converged` (the last estimate, as the hardware
//! outputs it), NaN for every other status: `too_few_points` (the unit outputs (0, 0, 0),
//! which is no normal), `non_finite`, and the cloud-level statuses above. With
//! orientation on, a normal with `N . (vp - p) < 0` is negated (thesis 5.4); the hardware
//! itself does not orient (thesis 5.2.5).
//!
//! The unit computes no eigenvalues, so `curvature` is not the unit's: it is the f64
//! reference's surface variation `lambda3 / (lambda1 + lambda2 + lambda3)` of the same
//! neighbourhood after the same distance test ([`crate::reference::reference_normal`] with
//! the configuration's d_THR), the quantity PCL stores as `curvature`, written wherever the
//! unit gave a normal and NaN elsewhere.
//!
//! # Cycles
//!
//! Each processed point records the cycles the unit spent on it (the same for both
//! models); [`Summary`] gives their minimum, median, maximum and total and the time the
//! total takes at 200 MHz (5 ns a cycle).

use std::num::NonZeroUsize;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::io::cloud::Cloud;
pub use crate::point::{PointNormal, PointStatus};
use crate::reference::{angle_deg, is_well_posed, reference_normal};
use crate::unit::{Hardware, Timeout, Unit, UntimedModel};

/// Which model runs the unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Model {
    /// Clock by clock ([`Unit`]).
    Cycle,
    /// State by state ([`UntimedModel`]): the same bits and cycle counts, faster.
    #[default]
    Untimed,
}

/// Options of [`estimate_normals`].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct CloudOptions {
    /// Which model runs the unit.
    pub model: Model,
    /// Orient normals towards this viewpoint (`N . (vp - p) > 0`); `None` leaves them as
    /// the unit gives them.
    pub orient: Option<[f64; 3]>,
    /// Skip the f64 reference: curvature, reference angle and eigenvalue ratio stay NaN,
    /// and only the unit's work is done.
    pub no_reference: bool,
}

/// Nearest-neighbour search over the finite points of a cloud.
pub struct Knn {
    tree: ImmutableKdTree<f32, 3>,
    /// Cloud index of each tree item.
    ids: Vec<usize>,
    points: Vec<[f32; 3]>,
}

impl std::fmt::Debug for Knn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Knn")
            .field("points", &self.ids.len())
            .finish()
    }
}

fn finite(p: &[f32; 3]) -> bool {
    // kiddo reserves f32::MAX as a sentinel; such a point is no measurement either.
    p.iter().all(|v| v.is_finite() && v.abs() < f32::MAX)
}

impl Knn {
    /// A search structure over the finite points of `points`.
    pub fn new(points: &[[f32; 3]]) -> Self {
        let ids: Vec<usize> = (0..points.len()).filter(|&i| finite(&points[i])).collect();
        let pts: Vec<[f32; 3]> = ids.iter().map(|&i| points[i]).collect();
        let tree = ImmutableKdTree::new_from_slice(&pts).expect("fewer than 2^32 points");
        Self {
            tree,
            ids,
            points: pts,
        }
    }

    /// Number of finite points.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// Whether there are no finite points.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// The cloud indices of the `k` finite points nearest to `q`, nearest first; ties
    /// are broken by the lower index.
    pub fn nearest(&self, q: [f32; 3], k: usize) -> Vec<usize> {
        let Some(k) = NonZeroUsize::new(k.min(self.ids.len())) else {
            return Vec::new();
        };
        let mut r: Vec<(f32, usize)> = self
            .tree
            .query(&q)
            .nearest_n::<SquaredEuclidean<f32>>(k)
            .execute()
            .into_iter()
            .map(|it| (it.distance, it.item as usize))
            .collect();
        // Recompute the distances so that ties are exact and broken the same way
        // whatever order the tree visited them in.
        for (d, i) in &mut r {
            let p = self.points[*i];
            *d = (0..3).map(|t| (p[t] - q[t]) * (p[t] - q[t])).sum();
        }
        r.sort_by(|a, b| a.0.total_cmp(&b.0).then(self.ids[a.1].cmp(&self.ids[b.1])));
        r.into_iter().map(|(_, i)| self.ids[i]).collect()
    }

    /// The point `i` of the cloud and its `k - 1` nearest other finite points, as cloud
    /// indices: `i` first, then nearest first (`None` when `i` is not finite or fewer
    /// than `k` points are).
    pub fn neighbourhood(&self, cloud: &[[f32; 3]], i: usize, k: usize) -> Option<Vec<usize>> {
        if k == 0 || !finite(&cloud[i]) || self.ids.len() < k {
            return None;
        }
        let mut near = self.nearest(cloud[i], k);
        match near.iter().position(|&j| j == i) {
            Some(p) => {
                near.remove(p);
            }
            // Duplicates of the point fill all k places: keep the first k - 1.
            None => {
                near.pop();
            }
        }
        near.insert(0, i);
        Some(near)
    }
}

/// The neighbourhoods of a cloud, in ROM order, as the unit takes them.
#[derive(Debug)]
pub struct Neighbourhoods<'a> {
    cloud: &'a Cloud,
    knn: Option<Knn>,
}

/// ROM slots of the 8 neighbours of an unorganized cloud, nearest first.
const RING: [usize; 8] = [0, 1, 2, 3, 5, 6, 7, 8];

impl<'a> Neighbourhoods<'a> {
    /// Prepares the neighbourhoods (builds a k-d tree for an unorganized cloud).
    pub fn new(cloud: &'a Cloud) -> Self {
        let knn = (!cloud.organized).then(|| Knn::new(&cloud.points));
        Self { cloud, knn }
    }

    /// The nine points of point `i` in ROM order, or why there are none.
    pub fn get(&self, i: usize) -> Result<[[f32; 3]; 9], PointStatus> {
        let pts = &self.cloud.points;
        if !finite(&pts[i]) {
            return Err(PointStatus::InvalidPoint);
        }
        match &self.knn {
            None => {
                let (w, h) = (self.cloud.width, self.cloud.height);
                let (r, c) = (i / w, i % w);
                if r == 0 || c == 0 || r + 1 >= h || c + 1 >= w {
                    return Err(PointStatus::Border);
                }
                let hood: [[f32; 3]; 9] =
                    std::array::from_fn(|n| pts[(r + n / 3 - 1) * w + (c + n % 3 - 1)]);
                if hood.iter().all(finite) {
                    Ok(hood)
                } else {
                    Err(PointStatus::InvalidNeighbourhood)
                }
            }
            Some(knn) => {
                let near = knn
                    .neighbourhood(pts, i, 9)
                    .ok_or(PointStatus::TooFewNeighbours)?;
                let mut hood = [pts[i]; 9];
                for (slot, &j) in RING.iter().zip(&near[1..]) {
                    hood[*slot] = pts[j];
                }
                Ok(hood)
            }
        }
    }
}

/// One model instance, reused for every point a worker takes.
enum Engine {
    Cycle { unit: Box<Unit>, bound: u64 },
    Untimed(Box<UntimedModel>),
}

impl Engine {
    fn new(hw: &Hardware, model: Model) -> Self {
        match model {
            Model::Cycle => {
                let n_max = hw.config().params.n_max;
                Engine::Cycle {
                    unit: Box::new(hw.unit()),
                    // Twice the longest run the latency formula allows: a run past it is
                    // a fault of the model, not a slow neighbourhood.
                    bound: 2 * hw.latency().cycles(9, n_max) + 1000,
                }
            }
            Model::Untimed => Engine::Untimed(Box::new(hw.untimed_model())),
        }
    }

    fn run(&mut self, hood: &[[f32; 3]; 9]) -> Result<crate::unit::Output, Timeout> {
        match self {
            Engine::Cycle { unit, bound } => {
                unit.load_points(hood);
                unit.run(*bound)
            }
            Engine::Untimed(m) => Ok(m.run(hood)),
        }
    }
}

/// A run over a cloud that could not finish.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CloudError(pub String);

impl std::fmt::Display for CloudError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CloudError {}

/// Points handed to a worker at a time (and between progress reports).
const CHUNK: usize = 1024;

/// Orients `n` towards `vp` from `p`: negated when `n . (vp - p) < 0`.
pub fn orient_towards(n: [f32; 3], p: [f32; 3], vp: [f64; 3]) -> [f32; 3] {
    let d: f64 = (0..3).map(|t| n[t] as f64 * (vp[t] - p[t] as f64)).sum();
    if d < 0.0 { n.map(|v| -v) } else { n }
}

/// One point: neighbourhood, unit, orientation, curvature.
fn point(
    hoods: &Neighbourhoods<'_>,
    engine: &mut Engine,
    d_thr: f64,
    opts: &CloudOptions,
    i: usize,
) -> Result<PointNormal, CloudError> {
    let hood = match hoods.get(i) {
        Ok(h) => h,
        Err(s) => return Ok(PointNormal::skipped(s)),
    };
    let out = engine
        .run(&hood)
        .map_err(|e| CloudError(format!("point {i}: {e}")))?;
    Ok(finish(&out, &hood, d_thr, opts))
}

/// A point's result from the unit's output for its neighbourhood: orientation, and the
/// f64 reference's curvature and angle.
fn finish(
    out: &crate::unit::Output,
    hood: &[[f32; 3]; 9],
    d_thr: f64,
    opts: &CloudOptions,
) -> PointNormal {
    let status = PointStatus::Unit(out.status);
    let mut r = PointNormal {
        status,
        k: out.k.min(255) as u8,
        iterations: out.iterations.min(u16::MAX as u32) as u16,
        cycles: out.cycles.total.min(u32::MAX as u64) as u32,
        ..PointNormal::skipped(status)
    };
    if status.has_normal() {
        let mut n = out.normal();
        if let Some(vp) = opts.orient {
            n = orient_towards(n, hood[4], vp);
        }
        r.normal = n;
        if opts.no_reference {
            return r;
        }
        let pts: [[f64; 3]; 9] = hood.map(|p| p.map(f64::from));
        if let Some(re) = reference_normal(&pts, Some(d_thr)) {
            r.curvature = re.curvature as f32;
            r.reference_angle = angle_deg(n.map(f64::from), re.normal) as f32;
            r.eigen_ratio = re.eigen_ratio() as f32;
        }
    }
    r
}

/// One chunk of points through the untimed model, all its neighbourhoods in one batch
/// (several in flight at once, see [`UntimedModel::run_batch`]).
fn untimed_chunk(
    hoods: &Neighbourhoods<'_>,
    m: &mut UntimedModel,
    d_thr: f64,
    opts: &CloudOptions,
    first: usize,
    chunk: &mut [PointNormal],
) {
    let mut at = Vec::with_capacity(chunk.len());
    let mut batch = Vec::with_capacity(chunk.len());
    for (j, r) in chunk.iter_mut().enumerate() {
        match hoods.get(first + j) {
            Ok(h) => {
                at.push(j);
                batch.push(h);
            }
            Err(s) => *r = PointNormal::skipped(s),
        }
    }
    let outs = m.run_batch(&batch);
    for ((&j, h), o) in at.iter().zip(&batch).zip(&outs) {
        chunk[j] = finish(o, h, d_thr, opts);
    }
}

/// Runs the unit over every point of a cloud on the current rayon pool (see
/// [`rayon::ThreadPool::install`] to choose the number of threads), one model instance
/// per worker. `progress` is called with the number of points just finished.
pub fn estimate_normals(
    hw: &Hardware,
    cloud: &Cloud,
    opts: &CloudOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<PointNormal>, CloudError> {
    if cloud.organized && cloud.width.checked_mul(cloud.height) != Some(cloud.points.len()) {
        return Err(CloudError(format!(
            "an organized cloud of {} x {} cannot hold {} points",
            cloud.width,
            cloud.height,
            cloud.points.len()
        )));
    }
    let hoods = Neighbourhoods::new(cloud);
    let d_thr = hw.config().params.d_thr;
    let mut results = vec![PointNormal::skipped(PointStatus::Border); cloud.points.len()];
    results
        .par_chunks_mut(CHUNK)
        .enumerate()
        .try_for_each_init(
            || Engine::new(hw, opts.model),
            |engine, (c, chunk)| {
                if let Engine::Untimed(m) = engine {
                    untimed_chunk(&hoods, m, d_thr, opts, c * CHUNK, chunk);
                } else {
                    for (j, r) in chunk.iter_mut().enumerate() {
                        *r = point(&hoods, engine, d_thr, opts, c * CHUNK + j)?;
                    }
                }
                progress(chunk.len());
                Ok(())
            },
        )?;
    Ok(results)
}

/// The points of a cloud that have a neighbourhood the unit can take (not on the border,
/// no NaN point in it), in point order.
pub fn runnable(cloud: &Cloud) -> Vec<usize> {
    let hoods = Neighbourhoods::new(cloud);
    (0..cloud.points.len())
        .filter(|&i| hoods.get(i).is_ok())
        .collect()
}

/// Runs the unit over given neighbourhoods on the current rayon pool, as
/// [`estimate_normals`] runs a cloud's (orientation, when asked, from the centre point,
/// ROM index 4): the result of each, in order. `progress` is called with the number of
/// neighbourhoods just finished.
pub fn run_neighbourhoods(
    hw: &Hardware,
    hoods: &[[[f32; 3]; 9]],
    opts: &CloudOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<PointNormal>, CloudError> {
    let d_thr = hw.config().params.d_thr;
    let mut results = vec![PointNormal::skipped(PointStatus::Border); hoods.len()];
    // Smaller chunks than a cloud's: an exploration's rows run side by side and each
    // reports progress.
    const HOOD_CHUNK: usize = 256;
    results
        .par_chunks_mut(HOOD_CHUNK)
        .zip(hoods.par_chunks(HOOD_CHUNK))
        .try_for_each_init(
            || Engine::new(hw, opts.model),
            |engine, (out, hs)| {
                match engine {
                    Engine::Untimed(m) => {
                        for ((r, h), o) in out.iter_mut().zip(hs).zip(m.run_batch(hs)) {
                            *r = finish(&o, h, d_thr, opts);
                        }
                    }
                    Engine::Cycle { .. } => {
                        for (r, h) in out.iter_mut().zip(hs) {
                            let o = engine.run(h).map_err(|e| CloudError(e.to_string()))?;
                            *r = finish(&o, h, d_thr, opts);
                        }
                    }
                }
                progress(hs.len());
                Ok(())
            },
        )?;
    Ok(results)
}

/// Cycle statistics over the points the unit ran on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleStats {
    /// Fewest cycles of one point.
    pub min: u64,
    /// Median (the lower one for an even count).
    pub median: u64,
    /// Most cycles of one point.
    pub max: u64,
    /// All points one after another.
    pub total: u64,
}

/// The clock period at 200 MHz, in seconds.
pub const PERIOD_200MHZ: f64 = 5e-9;

impl CycleStats {
    /// The total at 200 MHz (5 ns a cycle), in seconds.
    pub fn seconds_at_200mhz(&self) -> f64 {
        self.total as f64 * PERIOD_200MHZ
    }
}

pub use crate::reference::WELL_POSED_RATIO;

/// How the unit's normals compare with the f64 reference's, over the points that have
/// both.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceStats {
    /// Points with both normals.
    pub compared: usize,
    /// Of those, within 1 degree.
    pub within_1deg: usize,
    /// Median angle in degrees (the lower one for an even count).
    pub median_deg: f64,
    /// Points whose neighbourhood is well posed (lambda2 / lambda3 > [`WELL_POSED_RATIO`],
    /// [`crate::reference::is_well_posed`]).
    pub well_posed: usize,
    /// Of those, within 1 degree.
    pub well_posed_within_1deg: usize,
    /// Their median angle in degrees (NaN when there are none).
    pub well_posed_median_deg: f64,
}

fn lower_median(v: &mut [f32]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mid = (v.len() - 1) / 2;
    let (_, m, _) = v.select_nth_unstable_by(mid, f32::total_cmp);
    *m as f64
}

impl ReferenceStats {
    /// The comparison over a run's results (`None` when no point has both normals).
    pub fn of(results: &[PointNormal]) -> Option<Self> {
        let mut all: Vec<f32> = Vec::new();
        let mut posed: Vec<f32> = Vec::new();
        for r in results {
            if r.reference_angle.is_nan() {
                continue;
            }
            all.push(r.reference_angle);
            if is_well_posed(r.eigen_ratio as f64) {
                posed.push(r.reference_angle);
            }
        }
        if all.is_empty() {
            return None;
        }
        let within = |v: &[f32]| v.iter().filter(|&&a| a < 1.0).count();
        Some(Self {
            compared: all.len(),
            within_1deg: within(&all),
            well_posed: posed.len(),
            well_posed_within_1deg: within(&posed),
            median_deg: lower_median(&mut all),
            well_posed_median_deg: lower_median(&mut posed),
        })
    }
}

/// Counts per status and the unit's cycles over a cloud.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// Points.
    pub points: usize,
    /// Points per status, in [`PointStatus::all`] order, every status listed.
    pub counts: Vec<(PointStatus, usize)>,
    /// Points the unit ran on.
    pub processed: usize,
    /// Their cycles (`None` when there are none).
    pub cycles: Option<CycleStats>,
    /// The unit against the f64 reference (`None` when no point has both normals).
    pub reference: Option<ReferenceStats>,
}

impl Summary {
    /// The summary of a run's results.
    pub fn of(results: &[PointNormal]) -> Self {
        let mut counts: Vec<(PointStatus, usize)> = PointStatus::all().map(|s| (s, 0)).collect();
        let mut cycles: Vec<u32> = Vec::new();
        for r in results {
            match counts.iter_mut().find(|(s, _)| *s == r.status) {
                Some(c) => c.1 += 1,
                None => counts.push((r.status, 1)),
            }
            if r.status.ran_unit() {
                cycles.push(r.cycles);
            }
        }
        let processed = cycles.len();
        let stats = (!cycles.is_empty()).then(|| {
            let total = cycles.iter().map(|&c| c as u64).sum();
            let min = cycles.iter().copied().min().unwrap_or(0) as u64;
            let max = cycles.iter().copied().max().unwrap_or(0) as u64;
            let mid = (cycles.len() - 1) / 2;
            let (_, median, _) = cycles.select_nth_unstable(mid);
            CycleStats {
                min,
                median: *median as u64,
                max,
                total,
            }
        });
        Self {
            points: results.len(),
            counts,
            processed,
            cycles: stats,
            reference: ReferenceStats::of(results),
        }
    }

    /// The count of one status.
    pub fn count(&self, s: PointStatus) -> usize {
        self.counts.iter().find(|(x, _)| *x == s).map_or(0, |c| c.1)
    }

    /// `{"points", "processed", "status": {word: count}, "cycles": {"min", "median",
    /// "max", "total", "seconds_at_200mhz"}}` (`cycles` null when nothing ran).
    pub fn to_json(&self) -> Value {
        let mut status = serde_json::Map::new();
        for (s, c) in &self.counts {
            status.insert(s.name().into(), json!(c));
        }
        json!({
            "points": self.points,
            "processed": self.processed,
            "status": status,
            "cycles": self.cycles.map(|c| json!({
                "min": c.min,
                "median": c.median,
                "max": c.max,
                "total": c.total,
                "seconds_at_200mhz": c.seconds_at_200mhz(),
            })),
            "reference": self.reference.map(|r| json!({
                "compared": r.compared,
                "within_1deg": r.within_1deg,
                "median_deg": r.median_deg,
                "well_posed": r.well_posed,
                "well_posed_within_1deg": r.well_posed_within_1deg,
                "well_posed_median_deg": finite_or_null(r.well_posed_median_deg),
            })),
        })
    }
}

impl std::fmt::Display for Summary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "{} points, {} through the unit",
            self.points, self.processed
        )?;
        for (s, c) in &self.counts {
            if *c > 0 {
                writeln!(f, "  {:<22} {c:>9}", s.name())?;
            }
        }
        match self.cycles {
            Some(c) => write!(
                f,
                "cycles per point: min {}, median {}, max {}; total {} = {:.6} s at 200 MHz",
                c.min,
                c.median,
                c.max,
                c.total,
                c.seconds_at_200mhz()
            )?,
            None => write!(f, "the unit ran on no point")?,
        }
        if let Some(r) = self.reference {
            let pc = |a: usize, b: usize| 100.0 * a as f64 / b.max(1) as f64;
            write!(
                f,
                "\nagainst the f64 reference: {} normals, {:.2}% within 1°, median {:.4}°; \
                 well posed (lambda2 / lambda3 > {WELL_POSED_RATIO}): {} ({:.2}%)",
                r.compared,
                pc(r.within_1deg, r.compared),
                r.median_deg,
                r.well_posed,
                pc(r.well_posed, r.compared),
            )?;
            if r.well_posed > 0 {
                write!(
                    f,
                    ", {:.2}% of them within 1°, median {:.4}°",
                    pc(r.well_posed_within_1deg, r.well_posed),
                    r.well_posed_median_deg
                )?;
            }
        }
        Ok(())
    }
}

fn finite_or_null(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::unit::Status;

    #[test]
    fn status_words_round_trip() {
        for s in PointStatus::all() {
            assert_eq!(PointStatus::from_name(s.name()), Some(s));
        }
        for s in Status::ALL {
            assert_eq!(PointStatus::Unit(s).name(), s.name());
        }
    }

    #[test]
    fn organized_neighbourhoods_follow_the_thesis_order() {
        let cloud = Cloud::thesis_surface();
        let surface = crate::thesis::surface();
        let hoods = Neighbourhoods::new(&cloud);
        for (i, j) in [(1, 1), (20, 12), (18, 1), (23, 23)] {
            assert_eq!(
                hoods.get(i * 25 + j).unwrap(),
                crate::thesis::neighbourhood(&surface, 25, i, j)
            );
        }
        assert_eq!(hoods.get(0), Err(PointStatus::Border));
        assert_eq!(hoods.get(24 * 25 + 3), Err(PointStatus::Border));
        let mut c = cloud.clone();
        c.points[2 * 25 + 2] = [f32::NAN; 3];
        let hoods = Neighbourhoods::new(&c);
        assert_eq!(hoods.get(2 * 25 + 2), Err(PointStatus::InvalidPoint));
        assert_eq!(
            hoods.get(3 * 25 + 3),
            Err(PointStatus::InvalidNeighbourhood)
        );
        assert!(hoods.get(4 * 25 + 4).is_ok());
    }

    #[test]
    fn unorganized_neighbourhood_is_centre_then_nearest() {
        // Points on a line at 0, 1, 2, ... 10 (x); the query at 5 has 4 and 6 nearest.
        let pts: Vec<[f32; 3]> = (0..11).map(|i| [i as f32, 0.0, 0.0]).collect();
        let cloud = Cloud::unorganized(pts);
        let h = Neighbourhoods::new(&cloud).get(5).unwrap();
        assert_eq!(h[4], [5.0, 0.0, 0.0]);
        let ring: Vec<f32> = RING.iter().map(|&s| h[s][0]).collect();
        assert_eq!(ring, [4.0, 6.0, 3.0, 7.0, 2.0, 8.0, 1.0, 9.0]);
        let few = Cloud::unorganized(vec![[0.0; 3]; 8]);
        assert_eq!(
            Neighbourhoods::new(&few).get(0),
            Err(PointStatus::TooFewNeighbours)
        );
    }

    #[test]
    fn orientation_faces_the_viewpoint() {
        let n = orient_towards([0.0, 0.0, 1.0], [0.0, 0.0, 2.0], [0.0; 3]);
        assert_eq!(n, [-0.0, -0.0, -1.0]);
        let n = orient_towards([0.0, 0.0, -1.0], [0.0, 0.0, 2.0], [0.0; 3]);
        assert_eq!(n, [0.0, 0.0, -1.0]);
    }

    #[test]
    fn summary_counts_and_cycles() {
        let mut r = vec![PointNormal::skipped(PointStatus::Border); 3];
        for (k, c) in [(0, 10u32), (1, 30)] {
            r[k].status = PointStatus::Unit(Status::Ok);
            r[k].cycles = c;
        }
        r.push(PointNormal {
            cycles: 20,
            ..PointNormal::skipped(PointStatus::Unit(Status::TooFewPoints))
        });
        let s = Summary::of(&r);
        assert_eq!(s.count(PointStatus::Unit(Status::Ok)), 2);
        assert_eq!(s.count(PointStatus::Border), 1);
        assert_eq!(s.processed, 3);
        let c = s.cycles.unwrap();
        assert_eq!((c.min, c.median, c.max, c.total), (10, 20, 30, 60));
        assert!((c.seconds_at_200mhz() - 300e-9).abs() < 1e-15);
    }

    #[test]
    fn empty_and_duplicate_clouds() {
        let none = Cloud::unorganized(vec![[f32::NAN; 3]; 3]);
        let h = Neighbourhoods::new(&none);
        assert_eq!(h.get(0), Err(PointStatus::InvalidPoint));
        let same = Cloud::unorganized(vec![[1.0, 2.0, 3.0]; 40]);
        let h = Neighbourhoods::new(&same);
        assert_eq!(h.get(7).unwrap(), [[1.0, 2.0, 3.0]; 9]);
        let knn = Knn::new(&same.points);
        let n = knn.neighbourhood(&same.points, 7, 9).unwrap();
        assert_eq!(n[0], 7);
        assert_eq!(n.len(), 9);
    }
}
