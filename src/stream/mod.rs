//! The streaming normal-estimation unit: a second design, derived from the thesis unit,
//! that computes the normal of every pixel of an organized cloud as it streams in, with
//! many neighbourhoods in flight through fully pipelined cores (docs/stream.md).
//!
//! | submodule | holds |
//! |---|---|
//! | `derive` | the dataflow: every IP operation of a neighbourhood, derived from the thesis unit's compiled program, in a front region (ROM words to the first trip) and a trip region (one pass of the inverse power iteration) |
//! | `schedule` | the modulo schedule of both regions on one pool of cores, as data |
//! | `flow` | the controller both models run: line buffers, job FIFO, front, iteration queue, trip slots, reorder buffer |
//! | `clocked` | [`StreamUnit`], the clocked model: steppable, read by name, traced to VCD |
//! | `fast` | [`run_fast`], whole frames: the same results and handshake edges |
//! | `picture` | the architecture diagram and the cores' reservation table, from the schedule |
//!
//! Interface (AXI4-Stream video, Xilinx UG934): one pixel per input transfer in raster
//! order (`S_TDATA`: x in 31..0, y in 63..32, z in 95..64, binary32; `S_TUSER` on the first
//! pixel, `S_TLAST` on the last of a line) and one result per pixel in the same order
//! (`M_TDATA`, [`PixelResult::tdata`]), with the same `TUSER` and `TLAST`.
//!
//! ```
//! use normal_rtl::stream::{Frame, Stream, StreamParams, run_fast};
//! use normal_rtl::unit::{Config, Hardware};
//! let hw = Hardware::new(&Config::default()).unwrap();
//! // A 6 x 5 tilted plane on the thesis's grid.
//! let frame = Frame::from_fn(6, 5, |r, c| [c as f32 * 0.2, r as f32 * 0.2, 0.1 * c as f32]);
//! let s = Stream::new(&hw, &StreamParams::for_frame(6, 5)).unwrap();
//! let run = run_fast(&s, &frame, &mut normal_rtl::stream::Drive::full());
//! let mid = &run.results[2 * 6 + 2];
//! assert_eq!(mid.normal_bits, hw.untimed(&frame.neighbourhood(2, 2)).normal_bits);
//! ```

mod clocked;
pub mod derive;
mod fast;
pub mod flow;
pub mod picture;
pub mod schedule;

pub use clocked::{StreamUnit, Tracer};
pub use fast::run_fast;

use crate::unit::{Hardware, Output, Status};

use derive::Dataflow;
use schedule::Schedule;

/// The kinds' names, as `--latency` and the reports write them (indexed like
/// `OpKind::ALL`).
pub const KIND_NAMES: [&str; 8] = ["add", "sub", "mul", "div", "sqrt", "abs", "lt", "le"];

/// The streaming unit's parameters (the thesis unit's come from its [`Hardware`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StreamParams {
    /// Pixels per line (a generic of the VHDL).
    pub width: usize,
    /// Lines per frame.
    pub height: usize,
    /// Cycles between two neighbourhoods entering the front.
    pub front_ii: u32,
    /// Cycles between two trips entering the iteration engine; divides `front_ii`.
    pub trip_ii: u32,
    /// Cores per kind (indexed like `OpKind::ALL`); `None`: the fewest the intervals
    /// allow.
    pub cores: Option<[u32; 8]>,
    /// Neighbourhoods formed and waiting for the front.
    pub job_fifo: usize,
    /// Neighbourhoods between the front and the trip slots (the front counts against it).
    pub queue: usize,
    /// Results waiting to leave in raster order.
    pub rob: usize,
}

impl StreamParams {
    /// The defaults for a frame of `width` x `height`: a neighbourhood every 12 cycles, a
    /// trip every 2 (docs/stream.md explains the choice), the fewest cores for them.
    pub fn for_frame(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            front_ii: 12,
            trip_ii: 2,
            cores: None,
            job_fifo: 4,
            queue: 64,
            rob: 2048,
        }
    }
}

/// A parameter set the unit cannot be built with.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StreamError(pub String);

impl std::fmt::Display for StreamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for StreamError {}

/// The largest interval, line, buffer and core count a unit is built with (a bound on
/// what a model allocates, far above any design's).
const MAX_II: u64 = 1 << 12;
const MAX_SIDE: u64 = 1 << 16;
const MAX_PLACES: u64 = 1 << 20;
const MAX_CORES: u64 = 1 << 12;

/// The status code of a result (`M_TDATA` bits 111..109).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum StreamStatus {
    /// Converged within N_MAX iterations.
    Ok = 0,
    /// On the frame's border: no neighbourhood, zeros.
    Border = 1,
    /// Six or fewer points passed the distance test: (0, 0, 0).
    TooFewPoints = 2,
    /// N_MAX iterations without meeting the stop rule.
    NotConverged = 3,
    /// A coordinate of the neighbourhood is a NaN or an infinity (not computed, zeros),
    /// or a component of the normal is.
    NonFinite = 4,
    /// The shifted covariance matrix is singular.
    Singular = 5,
}

impl StreamStatus {
    /// Every code.
    pub const ALL: [StreamStatus; 6] = [
        StreamStatus::Ok,
        StreamStatus::Border,
        StreamStatus::TooFewPoints,
        StreamStatus::NotConverged,
        StreamStatus::NonFinite,
        StreamStatus::Singular,
    ];

    /// The word CSV and JSON write.
    pub fn name(self) -> &'static str {
        match self {
            StreamStatus::Ok => "ok",
            StreamStatus::Border => "border",
            StreamStatus::TooFewPoints => "too_few_points",
            StreamStatus::NotConverged => "not_converged",
            StreamStatus::NonFinite => "non_finite",
            StreamStatus::Singular => "singular",
        }
    }

    /// The code of a thesis-unit status.
    pub fn of(s: Status) -> Self {
        match s {
            Status::Ok => StreamStatus::Ok,
            Status::TooFewPoints => StreamStatus::TooFewPoints,
            Status::NonFinite => StreamStatus::NonFinite,
            Status::NotConverged => StreamStatus::NotConverged,
            Status::Singular => StreamStatus::Singular,
        }
    }
}

/// One pixel's result as it leaves the unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelResult {
    /// NX, NY, NZ as raw bits of the configured format.
    pub normal_bits: [u32; 3],
    /// K_CNT: the points inside the distance threshold.
    pub k: u32,
    /// N_ITER: iterations of the inverse power method (0 when it did not run).
    pub n_iter: u32,
    /// What happened.
    pub status: StreamStatus,
    /// The edge on which it was handed over (`M_TVALID` and `M_TREADY` high).
    pub cycle: u64,
    /// `M_TUSER`: the first pixel of the frame.
    pub user: bool,
    /// `M_TLAST`: the last pixel of a line.
    pub last: bool,
}

impl PixelResult {
    fn of(o: &Output) -> Self {
        Self {
            normal_bits: o.normal_bits,
            k: o.k,
            n_iter: o.iterations,
            status: StreamStatus::of(o.status),
            cycle: 0,
            user: false,
            last: false,
        }
    }

    fn empty(status: StreamStatus) -> Self {
        Self {
            normal_bits: [0; 3],
            k: 0,
            n_iter: 0,
            status,
            cycle: 0,
            user: false,
            last: false,
        }
    }

    /// `M_TDATA`, 128 bits as four words, least significant first: NX in 31..0, NY in
    /// 63..32, NZ in 95..64, K in 99..96, N_ITER in 108..100, the status in 111..109.
    pub fn tdata(&self) -> [u32; 4] {
        let top = (self.k & 0xF) | (self.n_iter & 0x1FF) << 4 | (self.status as u32 & 7) << 13;
        [
            self.normal_bits[0],
            self.normal_bits[1],
            self.normal_bits[2],
            top,
        ]
    }
}

/// An organized frame in raster order.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Pixels per line.
    pub width: usize,
    /// Lines.
    pub height: usize,
    /// The points, line after line (NaN where the sensor saw nothing).
    pub points: Vec<[f32; 3]>,
}

impl Frame {
    /// The frame whose pixel (row, column) is `f(row, column)`.
    pub fn from_fn(width: usize, height: usize, f: impl Fn(usize, usize) -> [f32; 3]) -> Self {
        let points = (0..width * height)
            .map(|i| f(i / width, i % width))
            .collect();
        Self {
            width,
            height,
            points,
        }
    }

    /// The neighbourhood of an interior pixel in ROM order (3 x row + column, centre 4).
    pub fn neighbourhood(&self, r: usize, c: usize) -> [[f32; 3]; 9] {
        hood_index(self.width, r * self.width + c).map(|i| self.points[i])
    }
}

/// How a bench drives the ports: whether the source offers a pixel and the sink is ready
/// on each edge.
pub struct Drive {
    source: Box<dyn FnMut(u64) -> bool>,
    sink: Box<dyn FnMut(u64) -> bool>,
    full: bool,
}

impl Drive {
    /// Pixels offered back to back from edge 1, the output always ready.
    pub fn full() -> Self {
        Self {
            source: Box::new(|_| true),
            sink: Box::new(|_| true),
            full: true,
        }
    }

    /// Random gaps at the input (`S_TVALID` low with probability `gap`) and random
    /// backpressure at the output (`M_TREADY` low with probability `stall`), from `seed`.
    pub fn random(seed: u64, gap: f64, stall: f64) -> Self {
        let mut a = crate::generate::SplitMix64(seed);
        let mut b = crate::generate::SplitMix64(seed ^ 0x9E37_79B9_7F4A_7C15);
        Self {
            source: Box::new(move |_| unit(&mut a) >= gap),
            sink: Box::new(move |_| unit(&mut b) >= stall),
            full: false,
        }
    }

    /// `S_TVALID` and `M_TREADY` for edge `t`.
    #[inline]
    fn edge(&mut self, t: u64) -> (bool, bool) {
        if self.full {
            return (true, true);
        }
        ((self.source)(t), (self.sink)(t))
    }
}

/// A uniform draw in [0, 1).
fn unit(r: &mut crate::generate::SplitMix64) -> f64 {
    (r.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// A run over one frame.
#[derive(Clone, Debug)]
pub struct StreamRun {
    /// One result per pixel, in raster order.
    pub results: Vec<PixelResult>,
    /// The edge on which each pixel was accepted.
    pub accepted: Vec<u64>,
    /// What the run measured.
    pub report: Report,
}

/// What a run measured (docs/stream.md).
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The edge of the last result's handshake.
    pub frame_cycles: u64,
    /// Pixels of the frame.
    pub pixels: usize,
    /// From the first pixel's acceptance to the first result's handshake.
    pub latency_cycles: u64,
    /// Cores per kind (indexed like `OpKind::ALL`), and the thesis unit's.
    pub fp_cores: [u32; 8],
    /// The thesis unit's cores per kind.
    pub thesis_fp_cores: [u32; 8],
    /// Operations issued per kind.
    pub issued: [u64; 8],
    /// The storage.
    pub buffer: BufferBits,
    /// Edges with S_TVALID high and S_TREADY low.
    pub in_stall: u64,
    /// Edges with M_TVALID high and M_TREADY low.
    pub out_stall: u64,
    /// Neighbourhoods computed.
    pub front_jobs: u64,
    /// Trips of the iteration engine.
    pub trips: u64,
    /// Cycles between two front entries.
    pub front_ii: u32,
    /// Cycles between two trip entries.
    pub trip_ii: u32,
    /// Cycles from a front entry to its results.
    pub front_latency: u32,
    /// Cycles between a slot's turns.
    pub trip_period: u32,
    /// Trip slots.
    pub slots: u32,
}

impl Report {
    /// Cycles per pixel.
    pub fn cycles_per_pixel(&self) -> f64 {
        self.frame_cycles as f64 / self.pixels.max(1) as f64
    }

    /// Frames per second at `mhz`.
    pub fn fps(&self, mhz: f64) -> f64 {
        mhz * 1e6 / self.frame_cycles.max(1) as f64
    }

    /// Each kind's utilisation: operations issued over the cores' issue slots.
    pub fn utilisation(&self) -> [f64; 8] {
        std::array::from_fn(|k| {
            let slots = self.fp_cores[k] as f64 * self.frame_cycles as f64;
            if slots == 0.0 {
                0.0
            } else {
                self.issued[k] as f64 / slots
            }
        })
    }

    /// The report as JSON (the keys of `normal-rtl stream --json`).
    pub fn to_json(&self, mhz: f64) -> serde_json::Value {
        let per = |v: [u32; 8]| -> serde_json::Map<String, serde_json::Value> {
            KIND_NAMES
                .iter()
                .zip(v)
                .map(|(n, c)| (n.to_string(), c.into()))
                .collect()
        };
        let util: serde_json::Map<String, serde_json::Value> = KIND_NAMES
            .iter()
            .zip(self.utilisation())
            .map(|(n, u)| (n.to_string(), u.into()))
            .collect();
        serde_json::json!({
            "frame_cycles": self.frame_cycles,
            "pixels": self.pixels,
            "cycles_per_pixel": self.cycles_per_pixel(),
            "fps": self.fps(mhz),
            "clock_mhz": mhz,
            "latency_cycles": self.latency_cycles,
            "fp_cores": per(self.fp_cores),
            "thesis_fp_cores": per(self.thesis_fp_cores),
            "utilisation": util,
            "buffer_bits": self.buffer.total(),
            "buffer": self.buffer.to_json(),
            "stall_cycles": { "input": self.in_stall, "output": self.out_stall },
            "front_jobs": self.front_jobs,
            "trips": self.trips,
            "front_ii": self.front_ii,
            "trip_ii": self.trip_ii,
            "front_latency": self.front_latency,
            "trip_period": self.trip_period,
            "slots": self.slots,
        })
    }
}

/// The unit's storage, in bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BufferBits {
    /// Two lines and three pixels of 96 bits.
    pub line: u64,
    /// The job FIFO: 27 words a neighbourhood.
    pub jobs: u64,
    /// The iteration queue and the trip slots: the live words of a neighbourhood each.
    pub queue: u64,
    /// The trip slots' registers.
    pub slots: u64,
    /// The reorder buffer: 112 bits (NX, NY, NZ, K, N_ITER, status) a result.
    pub rob: u64,
    /// The words the two regions' pipelines hold between their producer and their last
    /// reader.
    pub pipeline: u64,
}

impl BufferBits {
    /// Every bit.
    pub fn total(&self) -> u64 {
        self.line + self.jobs + self.queue + self.slots + self.rob + self.pipeline
    }

    fn to_json(self) -> serde_json::Value {
        serde_json::json!({
            "line_buffers": self.line, "job_fifo": self.jobs, "iteration_queue": self.queue,
            "trip_slots": self.slots, "reorder_buffer": self.rob, "pipelines": self.pipeline,
        })
    }
}

/// The streaming unit of one configuration: the thesis unit's [`Hardware`], the dataflow
/// derived from it and the schedule.
#[derive(Clone, Debug)]
pub struct Stream {
    /// The thesis unit's configuration.
    pub hw: Hardware,
    /// The streaming parameters.
    pub params: StreamParams,
    /// The dataflow derived from the configuration's program.
    pub dataflow: std::sync::Arc<Dataflow>,
    /// Its schedule.
    pub schedule: std::sync::Arc<Schedule>,
}

impl Stream {
    /// Derives and schedules the streaming unit of `hw` with `params`.
    pub fn new(hw: &Hardware, params: &StreamParams) -> Result<Self, StreamError> {
        let p = params;
        if p.width < 1 || p.height < 1 {
            return Err(StreamError(format!(
                "a frame of {} x {} has no pixel",
                p.width, p.height
            )));
        }
        if p.job_fifo < 1 || p.queue < 1 || p.rob < 1 {
            return Err(StreamError(
                "the job FIFO, the iteration queue and the reorder buffer need a place each".into(),
            ));
        }
        if hw.config().params.n_max > 511 {
            return Err(StreamError(format!(
                "N_ITER has 9 bits: N_MAX {} does not fit",
                hw.config().params.n_max
            )));
        }
        let big = |what: &str, v: u64, max: u64| {
            (v > max).then(|| StreamError(format!("{what} {v}: at most {max}")))
        };
        let checks = [
            big("--front-ii", u64::from(p.front_ii), MAX_II),
            big("--line-width", p.width as u64, MAX_SIDE),
            big("the frame's height", p.height as u64, MAX_SIDE),
            big("--job-fifo", p.job_fifo as u64, MAX_PLACES),
            big("--queue", p.queue as u64, MAX_PLACES),
            big("--rob", p.rob as u64, MAX_PLACES),
        ];
        if let Some(e) = checks.into_iter().flatten().next() {
            return Err(e);
        }
        if let Some(c) = p.cores
            && let Some(&n) = c.iter().find(|&&n| u64::from(n) > MAX_CORES)
        {
            return Err(StreamError(format!(
                "{n} cores of a kind: at most {MAX_CORES}"
            )));
        }
        if p.front_ii == 0 || p.trip_ii == 0 || !p.front_ii.is_multiple_of(p.trip_ii) {
            return Err(StreamError(format!(
                "--trip-ii {} must be at least 1 and divide --front-ii {}",
                p.trip_ii, p.front_ii
            )));
        }
        let df = derive::derive(&hw.prog, *hw.arith(), hw.readout_slots())
            .map_err(|e| StreamError(e.to_string()))?;
        let cores = p
            .cores
            .unwrap_or_else(|| schedule::fewest_cores(&df, p.front_ii, p.trip_ii));
        let s = schedule::schedule(&df, p.front_ii, p.trip_ii, cores, &hw.config().latencies)
            .map_err(|e| StreamError(e.to_string()))?;
        Ok(Self {
            hw: hw.clone(),
            params: p.clone(),
            dataflow: std::sync::Arc::new(df),
            schedule: std::sync::Arc::new(s),
        })
    }

    fn shape(&self) -> flow::FlowShape {
        let s = &self.schedule;
        flow::FlowShape {
            width: self.params.width,
            height: self.params.height,
            front_ii: u64::from(s.front.ii),
            front_latency: u64::from(s.front.latency),
            trip_ii: u64::from(s.trip.as_ref().map_or(1, |t| t.ii)),
            trip_period: u64::from(s.trip_period),
            slots: s.slots as usize,
            job_fifo: self.params.job_fifo,
            queue: self.params.queue,
            rob: self.params.rob,
        }
    }

    /// The thesis unit's cores per kind (NE1 and its two NORM_COMPUTATION instances).
    pub fn thesis_cores(&self) -> [u32; 8] {
        let st = self.hw.statics();
        let mut n = [0u32; 8];
        let designs = std::iter::once(&st.design).chain(st.children().iter().map(|c| &c.design));
        for d in designs {
            for c in &d.cores {
                n[crate::ip::kind_index(c.kind)] += 1;
            }
        }
        n
    }

    /// The storage of this unit.
    pub fn buffer_bits(&self) -> BufferBits {
        let s = &self.schedule;
        let p = &self.params;
        let live = self.dataflow.live.len() as u64 * 32;
        BufferBits {
            line: (2 * p.width as u64 + 3) * 96,
            jobs: p.job_fifo as u64 * 27 * 32,
            queue: p.queue as u64 * live,
            slots: u64::from(s.slots) * live,
            rob: p.rob as u64 * 112,
            pipeline: s.front.reg_bits + s.trip.as_ref().map_or(0, |t| t.reg_bits),
        }
    }

    /// The operations of one front pass and one trip, per kind.
    pub fn ops(&self) -> ([u32; 8], [u32; 8]) {
        let df = &self.dataflow;
        (
            df.front.ops(),
            df.trip.as_ref().map_or([0; 8], derive::Region::ops),
        )
    }

    fn report(&self, st: &flow::FlowStats, issued: [u64; 8]) -> Report {
        let s = &self.schedule;
        Report {
            frame_cycles: st.last_out.unwrap_or(0),
            pixels: self.params.width * self.params.height,
            latency_cycles: match (st.first_in, st.first_out) {
                (Some(a), Some(b)) => b - a,
                _ => 0,
            },
            fp_cores: s.cores_per_kind(),
            thesis_fp_cores: self.thesis_cores(),
            issued,
            buffer: self.buffer_bits(),
            in_stall: st.in_stall,
            out_stall: st.out_stall,
            front_jobs: st.front_jobs,
            trips: st.trips,
            front_ii: s.front.ii,
            trip_ii: s.trip.as_ref().map_or(0, |t| t.ii),
            front_latency: s.front.latency,
            trip_period: s.trip_period,
            slots: s.slots,
        }
    }

    /// The result of a pixel the front and trips computed, from the readout words (its
    /// ROM words are finite: the others are not computed).
    fn result_of(&self, words: [u32; derive::READOUT]) -> PixelResult {
        PixelResult::of(&self.hw.output_of_readout(words, false))
    }

    /// Whether a neighbourhood's ROM words hold a NaN or an infinity in the configured
    /// format: such a neighbourhood is reported `non_finite` and not computed (a
    /// coordinate finite in binary32 may overflow binary16).
    fn skip(&self, roms: &[[u32; 9]; 3]) -> bool {
        self.hw.roms_non_finite(roms)
    }

    /// One neighbourhood (ROM words) through the derived dataflow, evaluated: the output
    /// the thesis unit gives (its cycle counts aside), and the trips it takes. The
    /// derivation's check against [`Hardware::untimed`].
    pub fn evaluate(&self, roms: &[[u32; 9]; 3]) -> (Output, u32) {
        let (w, trips) = self.dataflow.run(roms, 1 << 20);
        (self.hw.output_of_readout(w, self.skip(roms)), trips)
    }

    /// The ROM words of a neighbourhood (as the thesis unit's ROMs hold them).
    fn roms(&self, hood: &[[f32; 3]; 9]) -> [[u32; 9]; 3] {
        self.hw.rom_words(hood)
    }

    /// `M_TUSER` and `M_TLAST` of pixel `q`'s result.
    fn flags(&self, q: usize) -> (bool, bool) {
        (q == 0, q % self.params.width == self.params.width - 1)
    }
}

/// The ROM-order pixel indices of the neighbourhood of interior pixel `q`.
fn hood_index(w: usize, q: usize) -> [usize; 9] {
    let (r, c) = (q / w, q % w);
    std::array::from_fn(|n| (r + n / 3 - 1) * w + (c + n % 3 - 1))
}
