//! `normal_rtl`, the Python module: the unit configured by the command line's option
//! names (`Hardware(format="binary16", n_max=64, rom_ports=True)`), its untimed model and
//! f64 reference as calls, and the cycle-accurate `Unit` to step. Bad arguments raise
//! `normal_rtl.Error` (a `ValueError`) with the Rust error's message.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyList, PyTuple};

use model::unit::{self, Output, config_from_options};

create_exception!(
    normal_rtl,
    Error,
    PyValueError,
    "A bad argument: an unknown option or name, a value out of range, a unit that is not \
     done; the message is the model's."
);

fn err(e: impl std::fmt::Display) -> PyErr {
    Error::new_err(e.to_string())
}

/// A Python value of an option as the command line writes it.
fn option_text(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Vec<String>> {
    if let Ok(b) = v.cast::<PyBool>() {
        return Ok(vec![b.is_true().to_string()]);
    }
    if let Ok(d) = v.cast::<PyDict>() {
        // latency={"add": 3, "DIV4_1": 20}
        let mut parts = Vec::new();
        for (k, val) in d.iter() {
            parts.push(format!("{}={}", k.str()?, val.str()?));
        }
        return Ok(vec![parts.join(",")]);
    }
    if v.cast::<PyList>().is_ok() || v.cast::<PyTuple>().is_ok() {
        let items: Vec<Bound<'_, PyAny>> = v.try_iter()?.collect::<PyResult<_>>()?;
        // ev0=(1, 0, 0); latency=["add=3", "mul=5"] is one set after another.
        if name.replace('_', "-") == "latency" {
            return items.iter().map(|i| Ok(i.str()?.to_string())).collect();
        }
        let parts: Vec<String> = items
            .iter()
            .map(|i| Ok(i.str()?.to_string()))
            .collect::<PyResult<_>>()?;
        return Ok(vec![parts.join(",")]);
    }
    Ok(vec![v.str()?.to_string()])
}

/// A unit's names as Python sees them: (name, kind, width).
fn name_tuples(names: Vec<model::unit::Name>) -> Vec<(String, &'static str, u32)> {
    names
        .into_iter()
        .map(|n| (n.name, n.kind.noun(), n.width))
        .collect()
}

/// A point as Python sees it.
type Point = (f32, f32, f32);

/// Nine points from a Python sequence of nine (x, y, z).
fn points_of(points: &Bound<'_, PyAny>) -> PyResult<[[f32; 3]; 9]> {
    let rows: Vec<Bound<'_, PyAny>> = points
        .try_iter()
        .map_err(|_| err("points must be a sequence of nine (x, y, z)"))?
        .collect::<PyResult<_>>()?;
    if rows.len() != 9 {
        return Err(err(format!(
            "points must be nine (x, y, z) in ROM order (3 x row + column, centre at 4), not {}",
            rows.len()
        )));
    }
    let mut out = [[0f32; 3]; 9];
    for (i, r) in rows.iter().enumerate() {
        let xyz: Vec<f32> = r
            .extract()
            .map_err(|_| err(format!("point {i} is not three numbers (x, y, z)")))?;
        if xyz.len() != 3 {
            return Err(err(format!(
                "point {i} has {} coordinates, not three (x, y, z)",
                xyz.len()
            )));
        }
        out[i] = [xyz[0], xyz[1], xyz[2]];
    }
    Ok(out)
}

/// One run's result: NX, NY, NZ as binary32 bits, K, N, the status and the cycles.
#[pyclass(module = "normal_rtl", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct Result {
    /// NX as binary32 bits.
    #[pyo3(get)]
    nx: u32,
    /// NY as binary32 bits.
    #[pyo3(get)]
    ny: u32,
    /// NZ as binary32 bits.
    #[pyo3(get)]
    nz: u32,
    /// K: the points that passed the distance test.
    #[pyo3(get)]
    k: u32,
    /// N: the iterations run.
    #[pyo3(get)]
    n: u32,
    /// "ok", "too_few_points", "non_finite", "not_converged" or "singular".
    #[pyo3(get)]
    status: &'static str,
    /// Clock cycles from reset (or START) to DONE.
    #[pyo3(get)]
    cycles: u64,
    out: Output,
}

impl From<Output> for Result {
    fn from(o: Output) -> Self {
        Self {
            nx: o.normal_bits[0],
            ny: o.normal_bits[1],
            nz: o.normal_bits[2],
            k: o.k,
            n: o.iterations,
            status: o.status.name(),
            cycles: o.cycles.total,
            out: o,
        }
    }
}

#[pymethods]
impl Result {
    /// The normal as three floats.
    #[getter]
    fn normal(&self) -> (f32, f32, f32) {
        let n = self.out.normal();
        (n[0], n[1], n[2])
    }

    /// The cycles of each phase (centroid, distance, ...), by name.
    #[getter]
    fn phases(&self) -> Vec<(&'static str, u64)> {
        unit::Phase::ALL
            .iter()
            .map(|&p| (p.name(), self.out.cycles.phase(p)))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Result(nx=0x{:08X}, ny=0x{:08X}, nz=0x{:08X}, k={}, n={}, status={:?}, cycles={})",
            self.nx, self.ny, self.nz, self.k, self.n, self.status, self.cycles
        )
    }
}

/// The f64 reference of a neighbourhood (nalgebra's eigendecomposition).
#[pyclass(module = "normal_rtl", frozen)]
pub struct Reference {
    /// The unit normal, its largest-magnitude component positive.
    #[pyo3(get)]
    normal: (f64, f64, f64),
    /// The covariance's eigenvalues, ascending.
    #[pyo3(get)]
    eigenvalues: (f64, f64, f64),
    /// The points within d_THR of the centroid.
    #[pyo3(get)]
    k: usize,
    /// The centroid of all nine points.
    #[pyo3(get)]
    centroid: (f64, f64, f64),
    /// lambda_min / trace.
    #[pyo3(get)]
    curvature: f64,
}

#[pymethods]
impl Reference {
    fn __repr__(&self) -> String {
        format!(
            "Reference(normal={:?}, eigenvalues={:?}, k={})",
            self.normal, self.eigenvalues, self.k
        )
    }
}

fn t3(v: [f64; 3]) -> (f64, f64, f64) {
    (v[0], v[1], v[2])
}

/// One configuration of the unit, by the command line's option names.
#[pyclass(module = "normal_rtl", frozen)]
pub struct Hardware {
    hw: unit::Hardware,
}

#[pymethods]
impl Hardware {
    #[new]
    #[pyo3(signature = (**options))]
    fn new(options: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut pairs: Vec<(String, String)> = Vec::new();
        if let Some(d) = options {
            for (k, v) in d.iter() {
                let name: String = k.extract()?;
                for text in option_text(&name, &v)? {
                    pairs.push((name.clone(), text));
                }
            }
        }
        let config = config_from_options(pairs.iter().map(|(n, v)| (n.as_str(), v.as_str())))
            .map_err(err)?;
        let hw = unit::Hardware::new(&config).map_err(err)?;
        Ok(Self { hw })
    }

    /// The untimed model on nine points: the same bits and cycles as the clocked unit.
    fn untimed(&self, points: &Bound<'_, PyAny>) -> PyResult<Result> {
        Ok(self.hw.untimed(&points_of(points)?).into())
    }

    /// The f64 reference of nine points, or None when none of them is finite.
    fn reference(&self, points: &Bound<'_, PyAny>) -> PyResult<Option<Reference>> {
        Ok(self.hw.reference(&points_of(points)?).map(|r| Reference {
            normal: t3(r.normal),
            eigenvalues: t3(r.eigenvalues),
            k: r.k,
            centroid: t3(r.centroid),
            curvature: r.curvature,
        }))
    }

    /// A cycle-accurate unit just after reset.
    fn unit(&self) -> Unit {
        let mut u = self.hw.unit();
        u.reset();
        Unit { u }
    }

    /// The nine points as the ROM words this configuration writes (x, y, z words each).
    fn rom_words(&self, points: &Bound<'_, PyAny>) -> PyResult<Vec<(u32, u32, u32)>> {
        let w = self.hw.rom_words(&points_of(points)?);
        Ok((0..9).map(|i| (w[0][i], w[1][i], w[2][i])).collect())
    }

    /// The latency formula: cycles of a run that keeps k points and iterates n times.
    fn cycles(&self, k: u32, n: u32) -> u64 {
        self.hw.latency().cycles(k, n)
    }

    /// The streaming unit of this configuration for frames of width x height
    /// (docs/stream.md): a neighbourhood enters the front every front_ii cycles, a trip
    /// of the iteration every trip_ii.
    #[pyo3(signature = (width, height, front_ii = 12, trip_ii = 2, job_fifo = 4, queue = 64, rob = 2048))]
    #[allow(clippy::too_many_arguments)]
    fn stream(
        &self,
        width: usize,
        height: usize,
        front_ii: u32,
        trip_ii: u32,
        job_fifo: usize,
        queue: usize,
        rob: usize,
    ) -> PyResult<Stream> {
        let mut p = model::stream::StreamParams::for_frame(width, height);
        (p.front_ii, p.trip_ii, p.job_fifo, p.queue, p.rob) =
            (front_ii, trip_ii, job_fifo, queue, rob);
        let s = model::stream::Stream::new(&self.hw, &p).map_err(err)?;
        Ok(Stream { s })
    }
}

/// One pixel's result as the streaming unit hands it over (M_TDATA, M_TUSER, M_TLAST).
#[pyclass(module = "normal_rtl", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PixelResult {
    /// NX as raw bits of the configured format.
    #[pyo3(get)]
    nx: u32,
    /// NY.
    #[pyo3(get)]
    ny: u32,
    /// NZ.
    #[pyo3(get)]
    nz: u32,
    /// K_CNT.
    #[pyo3(get)]
    k: u32,
    /// N_ITER.
    #[pyo3(get)]
    n_iter: u32,
    /// "ok", "border", "too_few_points", "not_converged", "non_finite" or "singular".
    #[pyo3(get)]
    status: &'static str,
    /// The edge on which it was handed over.
    #[pyo3(get)]
    cycle: u64,
    /// M_TUSER: the frame's first pixel.
    #[pyo3(get)]
    user: bool,
    /// M_TLAST: a line's last pixel.
    #[pyo3(get)]
    last: bool,
    /// M_TDATA as one 128-bit integer.
    #[pyo3(get)]
    tdata: u128,
}

impl From<model::stream::PixelResult> for PixelResult {
    fn from(r: model::stream::PixelResult) -> Self {
        let tdata = r
            .tdata()
            .iter()
            .enumerate()
            .map(|(i, &w)| u128::from(w) << (32 * i))
            .sum();
        Self {
            nx: r.normal_bits[0],
            ny: r.normal_bits[1],
            nz: r.normal_bits[2],
            k: r.k,
            n_iter: r.n_iter,
            status: r.status.name(),
            cycle: r.cycle,
            user: r.user,
            last: r.last,
            tdata,
        }
    }
}

#[pymethods]
impl PixelResult {
    fn __repr__(&self) -> String {
        format!(
            "PixelResult(status={:?}, nx=0x{:08X}, ny=0x{:08X}, nz=0x{:08X}, k={}, n_iter={}, cycle={})",
            self.status, self.nx, self.ny, self.nz, self.k, self.n_iter, self.cycle
        )
    }
}

/// The streaming unit of one configuration and frame size.
#[pyclass(module = "normal_rtl", frozen)]
pub struct Stream {
    s: model::stream::Stream,
}

fn frame_of(
    s: &model::stream::Stream,
    points: &Bound<'_, PyAny>,
) -> PyResult<model::stream::Frame> {
    let (w, h) = (s.params.width, s.params.height);
    let pts: Vec<(f32, f32, f32)> = points
        .extract()
        .map_err(|_| err("points must be a sequence of (x, y, z), line after line"))?;
    if pts.len() != w * h {
        return Err(err(format!(
            "a {w} x {h} frame has {} points, not {}",
            w * h,
            pts.len()
        )));
    }
    Ok(model::stream::Frame {
        width: w,
        height: h,
        points: pts.into_iter().map(|(x, y, z)| [x, y, z]).collect(),
    })
}

#[pymethods]
impl Stream {
    /// Runs a frame (width x height (x, y, z) in raster order) on the fast or the clocked
    /// model, with random S_TVALID gaps and M_TREADY stalls of the given probabilities:
    /// the results in raster order, and the report as a dict (`stream --json`'s keys).
    #[pyo3(signature = (points, model = "fast", gaps = 0.0, backpressure = 0.0, seed = 1, clock_mhz = 200.0))]
    #[allow(clippy::too_many_arguments)]
    fn run<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        model: &str,
        gaps: f64,
        backpressure: f64,
        seed: u64,
        clock_mhz: f64,
    ) -> PyResult<(Vec<PixelResult>, Bound<'py, PyAny>)> {
        let frame = frame_of(&self.s, points)?;
        for (name, p) in [("gaps", gaps), ("backpressure", backpressure)] {
            if !(0.0..1.0).contains(&p) {
                return Err(err(format!("{name} {p}: a probability in [0, 1)")));
            }
        }
        let mut drive = model::stream::Drive::random(seed, gaps, backpressure);
        let run = match model {
            "fast" => model::stream::run_fast(&self.s, &frame, &mut drive),
            "clocked" => model::stream::StreamUnit::run_frame(&self.s, &frame, &mut drive),
            m => return Err(err(format!("model {m:?}: \"fast\" or \"clocked\""))),
        };
        let report = py
            .import("json")?
            .call_method1("loads", (run.report.to_json(clock_mhz).to_string(),))?;
        Ok((run.results.into_iter().map(Into::into).collect(), report))
    }

    /// The clocked model just after reset, to drive edge by edge.
    fn unit(&self) -> StreamUnit {
        StreamUnit {
            u: model::stream::StreamUnit::new(&self.s),
        }
    }
}

/// The streaming unit's clocked model, stepped one rising edge at a time.
#[pyclass(module = "normal_rtl")]
pub struct StreamUnit {
    u: model::stream::StreamUnit,
}

#[pymethods]
impl StreamUnit {
    /// One rising edge; the result handed over on it, if any.
    fn tick(&mut self) -> Option<PixelResult> {
        self.u.tick().map(Into::into)
    }

    /// RESET: every buffer empty, the edge count back to 0.
    fn reset(&mut self) {
        self.u.reset();
    }

    /// Drives the input side for the next edge: S_TVALID, S_TDATA's x, y, z, S_TUSER and
    /// S_TLAST.
    #[pyo3(signature = (valid, x = 0.0, y = 0.0, z = 0.0, user = false, last = false))]
    fn set_input(&mut self, valid: bool, x: f32, y: f32, z: f32, user: bool, last: bool) {
        self.u.s_tvalid = valid;
        self.u.s_tdata = [x, y, z].map(f32::to_bits);
        self.u.s_tuser = user;
        self.u.s_tlast = last;
    }

    /// M_TREADY for the next edge.
    #[setter]
    fn set_m_tready(&mut self, ready: bool) {
        self.u.m_tready = ready;
    }

    /// A name's value now (up to 128 bits: "S_TREADY", "M_TDATA", "ADD1_q", "SLOTS_BUSY").
    fn value(&self, name: &str) -> PyResult<u128> {
        self.u.value(name).map_err(err)
    }

    /// A one-bit name's value now.
    fn signal(&self, name: &str) -> PyResult<bool> {
        self.u.signal(name).map_err(err)
    }

    /// Every name the lookups take, as (name, kind, width).
    fn names(&self) -> Vec<(String, &'static str, u32)> {
        name_tuples(self.u.names())
    }

    /// Rising edges since reset.
    #[getter]
    fn cycle(&self) -> u64 {
        self.u.cycle()
    }

    /// Whether every result of the frame has been handed over.
    #[getter]
    fn finished(&self) -> bool {
        self.u.finished()
    }
}

/// The cycle-accurate unit, stepped one rising edge at a time.
#[pyclass(module = "normal_rtl")]
pub struct Unit {
    u: unit::Unit,
}

#[pymethods]
impl Unit {
    /// `edges` rising clock edges (1 by default).
    #[pyo3(signature = (edges = 1))]
    fn tick(&mut self, edges: u64) {
        for _ in 0..edges {
            self.u.tick();
        }
    }

    /// RESET: S0 (IDLE with rom_ports), the cycle count back to 0.
    fn reset(&mut self) {
        self.u.reset();
    }

    /// A register's word by thesis name ("XC", "NORM_COMPUTATION_EV0.NORM").
    fn reg(&self, name: &str) -> PyResult<u32> {
        self.u.reg(name).map_err(err)
    }

    /// A control or status signal by thesis name ("LOAD_XC", "I_EQS_9").
    fn signal(&self, name: &str) -> PyResult<bool> {
        self.u.signal(name).map_err(err)
    }

    /// A counter's value ("I_CNT").
    fn counter(&self, name: &str) -> PyResult<u32> {
        self.u.counter(name).map_err(err)
    }

    /// Any named block's output: a register, core, counter, comparator, ROM, multiplexer.
    fn component(&self, name: &str) -> PyResult<u32> {
        self.u.component(name).map_err(err)
    }

    /// Every name the lookups take, as (name, kind, width).
    fn names(&self) -> Vec<(String, &'static str, u32)> {
        name_tuples(self.u.names())
    }

    /// The controller state's name.
    #[getter]
    fn state(&self) -> &'static str {
        self.u.state_name()
    }

    /// Whether the controller is in DONE.
    #[getter]
    fn done(&self) -> bool {
        self.u.is_done()
    }

    /// Cycles since reset (or START), stopping at DONE.
    #[getter]
    fn cycles(&self) -> u64 {
        self.u.cycles().total
    }

    /// Loads the ROMs with nine points directly (the generics unit's ROM contents).
    fn load_points(&mut self, points: &Bound<'_, PyAny>) -> PyResult<()> {
        self.u.load_points(&points_of(points)?);
        Ok(())
    }

    /// Drives an input port of the loadable unit (rom_ports=True): START, ROM_WE,
    /// ROM_ADDR, ROM_X, ROM_Y, ROM_Z.
    fn set_port(&mut self, name: &str, value: u32) -> PyResult<()> {
        self.u.set_port(name, value).map_err(err)
    }

    /// Ticks until DONE, at most max_cycles edges; the result.
    #[pyo3(signature = (max_cycles = 1_000_000))]
    fn run_to_done(&mut self, max_cycles: u64) -> PyResult<Result> {
        self.u.run_to_done(max_cycles).map(Into::into).map_err(err)
    }

    /// The result as it stands (final once done).
    fn output(&self) -> Result {
        self.u.output().into()
    }
}

/// The test neighbourhoods of thesis 5.2 as (id, points): regions 1 to 4, region 2 both as
/// printed and as the text says.
#[pyfunction]
fn thesis_regions() -> Vec<(&'static str, Vec<Point>)> {
    model::thesis::regions()
        .iter()
        .map(|r| (r.id, r.points.iter().map(|p| (p[0], p[1], p[2])).collect()))
        .collect()
}

/// The golden model of the normal-estimation unit.
#[pymodule]
fn normal_rtl(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(thesis_regions, m)?)?;
    m.add_class::<Hardware>()?;
    m.add_class::<Unit>()?;
    m.add_class::<Stream>()?;
    m.add_class::<StreamUnit>()?;
    m.add_class::<PixelResult>()?;
    m.add_class::<Result>()?;
    m.add_class::<Reference>()?;
    m.add("Error", m.py().get_type::<Error>())?;
    m.add(
        "OPTION_NAMES",
        model::unit::OPTION_NAMES
            .map(|n| n.replace('-', "_"))
            .to_vec(),
    )?;
    Ok(())
}
