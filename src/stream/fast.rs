//! The streaming unit's fast model: the controller of the clocked model ([`Flow`]) with
//! its data decisions read off the untimed model's outputs, so a whole frame costs the
//! untimed model's time and the controller's. The tests check it against
//! [`StreamUnit`](super::StreamUnit) result for result and edge for edge.

use super::flow::{Class, Flow, Oracle};
use super::{Drive, Frame, PixelResult, Stream, StreamRun, StreamStatus};
use crate::unit::Output;

struct Decided {
    class: Vec<Class>,
    /// Trips still to run, per pixel.
    trips: Vec<u32>,
}

impl Oracle for Decided {
    fn class(&mut self, q: usize) -> Class {
        self.class[q]
    }
    fn front_start(&mut self, _q: usize, _t: u64) {}
    fn front_done(&mut self, q: usize, _t0: u64) -> bool {
        self.trips[q] == 0
    }
    fn trip_start(&mut self, _slot: u32, _q: usize, _first: bool, _t: u64) {}
    fn trip_done(&mut self, _slot: u32, q: usize, _t0: u64) -> bool {
        self.trips[q] -= 1;
        self.trips[q] == 0
    }
}

/// The untimed outputs of the neighbourhoods, in order (on the rayon pool with the
/// `cloud` feature).
fn outputs(s: &Stream, hoods: &[[[f32; 3]; 9]]) -> Vec<Output> {
    #[cfg(feature = "cloud")]
    {
        use rayon::prelude::*;
        hoods
            .par_chunks(2048)
            .map_init(|| s.hw.untimed_model(), |m, c| m.run_batch(c))
            .flatten_iter()
            .collect()
    }
    #[cfg(not(feature = "cloud"))]
    {
        s.hw.untimed_model().run_batch(hoods)
    }
}

/// Runs a whole frame, driven by `drive`: the same results and handshake edges as
/// [`StreamUnit::run_frame`](super::StreamUnit::run_frame).
pub fn run_fast(s: &Stream, frame: &Frame, drive: &mut Drive) -> StreamRun {
    let n = frame.points.len();
    let w = s.params.width;
    let mut flow = Flow::new(s.shape());
    let mut class = vec![Class::Border; n];
    let mut at = Vec::new();
    let mut hoods = Vec::new();
    for (q, c) in class.iter_mut().enumerate() {
        if flow.border(q) {
            continue;
        }
        let hood = frame.neighbourhood(q / w, q % w);
        if s.skip(&s.roms(&hood)) {
            *c = Class::NonFinite;
        } else {
            *c = Class::Compute;
            at.push(q);
            hoods.push(hood);
        }
    }
    let outs = outputs(s, &hoods);
    let n0 = s.dataflow.n_at_first_trip;
    let mut results = vec![PixelResult::empty(StreamStatus::Border); n];
    let mut trips = vec![0u32; n];
    for (&q, o) in at.iter().zip(&outs) {
        results[q] = PixelResult::of(o);
        trips[q] = o.iterations.saturating_sub(1 + n0);
    }
    for (q, c) in class.iter().enumerate() {
        if *c == Class::NonFinite {
            results[q] = PixelResult::empty(StreamStatus::NonFinite);
        }
    }
    let mut d = Decided { class, trips };
    let mut accepted = vec![0u64; n];
    let mut t = 0u64;
    while !flow.finished() {
        t += 1;
        let (valid, ready) = drive.edge(t);
        let e = flow.tick(t, valid && flow.in_cnt < n, ready, &mut d);
        if let Some(p) = e.input {
            accepted[p] = t;
        }
        if let Some(q) = e.output {
            results[q].cycle = t;
        }
    }
    for (q, r) in results.iter_mut().enumerate() {
        (r.user, r.last) = s.flags(q);
    }
    let (f_ops, t_ops) = s.ops();
    let st = flow.stats;
    let issued = std::array::from_fn(|k| {
        st.front_jobs * u64::from(f_ops[k]) + st.trips * u64::from(t_ops[k])
    });
    StreamRun {
        results,
        accepted,
        report: s.report(&st, issued),
    }
}
