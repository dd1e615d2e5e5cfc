//! [`LatencyFormula`]: the unit's cycles as a function of k and the iterations, read off the
//! clocked machine's runs on probe neighbourhoods (docs/cycles.md).

use super::*;

/// A run of the cycle model on one neighbourhood, a state per counted cycle.
pub(super) struct StateTrace {
    pub(super) states: Vec<u16>,
    pub(super) out: Output,
}

impl StateTrace {
    fn of(hw: &Hardware, points: &[[f32; 3]; 9]) -> Self {
        let mut u = hw.unit();
        u.load_points(points);
        u.reset();
        let mut states = Vec::new();
        // N_MAX bounds the iteration: a run longer than this is no run of the table.
        while !u.is_done() && states.len() < 1 << 22 {
            states.push(u.m.state);
            u.tick();
        }
        let out = u.output();
        Self { states, out }
    }

    /// The cycles at which the controller enters `s`.
    fn entries(&self, s: u16) -> Vec<usize> {
        (0..self.states.len())
            .filter(|&i| self.states[i] == s && (i == 0 || self.states[i - 1] != s))
            .collect()
    }

    /// The first state of `phase` the run visits.
    fn first_of(&self, hw: &Hardware, phase: Phase) -> Option<u16> {
        let d = &hw.st.design;
        self.states
            .iter()
            .copied()
            .find(|&s| d.states[s as usize].phase == phase)
    }
}

/// The probe neighbourhoods [`LatencyFormula::measured`] runs, in units of the distance
/// threshold `d`: nine points on a circle of radius 4 d (all beyond it: k = 0), and the
/// corners and centre of a box within it (k = 9). Around the origin, so that a word of any
/// format holds them. Which normal the box has does not matter: the probes' stop rule
/// never stops the iteration before N_MAX.
pub(super) fn latency_probes(d: f64) -> ([[f32; 3]; 9], [[f32; 3]; 9]) {
    let circle = std::array::from_fn(|j| {
        let a = j as f64 * std::f64::consts::TAU / 9.0;
        [(4.0 * d * a.cos()) as f32, (4.0 * d * a.sin()) as f32, 0.0]
    });
    let cube = std::array::from_fn(|j| {
        let side = |bit: usize, s: f64| {
            let v = if j == 8 {
                0.0
            } else if j >> bit & 1 == 1 {
                s
            } else {
                -s
            };
            (v * d) as f32
        };
        [side(0, 0.35), side(1, 0.30), side(2, 0.05)]
    });
    (circle, cube)
}

/// The unit's latency in clock cycles as a function of k (points inside the threshold) and
/// N (iterations), read off the cycle model's runs (see `LatencyFormula::of`):
/// `L(k, N) = fixed + 9 * point + k * inside + N * iteration` when k > 6, and
/// `fixed_few + 9 * point + k * inside` otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LatencyFormula {
    /// From reset to XC, YC, ZC registered (thesis 5.3: 104).
    pub centroid: u64,
    /// Distance test of one point, discarded or not.
    pub point: u64,
    /// Extra covariance accumulation of a point inside the threshold.
    pub inside: u64,
    /// Loop exit, k test, covariance division, shift, inverse and output, when k > 6.
    pub setup_and_output: u64,
    /// Loop exit, k test and the zero output, when k <= 6.
    pub too_few_tail: u64,
    /// One iteration of the inverse power method.
    pub iteration: u64,
    /// The trace-following shift option's extra cycles (0 when off), part of
    /// `setup_and_output`.
    pub sigma_trace: u64,
    /// The data start vector option's extra cycles (0 when off), part of
    /// `setup_and_output`.
    pub start_vector: u64,
    /// Cycles the controller waits for a NORM_COMPUTATION (its 42 cycles to DONE with the
    /// thesis's latencies, plus the cycle in which DONE is seen).
    pub norm_wait: u64,
}

impl LatencyFormula {
    /// The formula read off the cycle model's runs on [`latency_probes`], segmented by the
    /// states it visits: the point loop's head is the first state of the distance phase
    /// (entered once per point and once more to leave), the iteration's the first state
    /// of the norm phase (entered once per trip). An option's extra cycles are the
    /// difference to the same configuration without it.
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Hardware};
    /// let l = Hardware::new(&Config::default()).unwrap().latency();
    /// // Thesis 4.3.2 and 5.3: L(N) = 827 + 206 N for nine points inside.
    /// assert_eq!((l.l0(9), l.iteration), (827, 206));
    /// ```
    pub(super) fn of(hw: &Hardware) -> Self {
        let c = hw.config();
        let m = Self::measured(c);
        let without = |off: fn(&mut Config)| {
            let mut c = c.clone();
            off(&mut c);
            m.setup_and_output - Self::measured(&c).setup_and_output
        };
        Self {
            sigma_trace: match c.params.sigma_mode {
                SigmaMode::Fixed => 0,
                SigmaMode::Trace => without(|c| c.params.sigma_mode = SigmaMode::Fixed),
            },
            start_vector: match c.params.start_vector {
                StartVector::Fixed => 0,
                StartVector::Data => without(|c| c.params.start_vector = StartVector::Fixed),
            },
            ..m
        }
    }

    /// The terms of `c` but the options' (zero here).
    fn measured(c: &Config) -> Self {
        // The probes run on the configuration with the thesis's constants, which change
        // no state's cost, except for a negative stop threshold, which no residual's norm
        // meets, and N_MAX = 2: the iteration runs exactly twice.
        let mut probe = c.clone();
        let thesis = Params::default();
        probe.params = Params {
            delta: -1.0,
            n_max: 2,
            sigma: match c.params.sigma_mode {
                SigmaMode::Fixed => thesis.sigma,
                SigmaMode::Trace => -0.017,
            },
            stop_rule: c.params.stop_rule,
            sigma_mode: c.params.sigma_mode,
            rom_coordinates: c.params.rom_coordinates,
            start_vector: c.params.start_vector,
            ..thesis
        };
        let hw = &Hardware::new(&probe).expect("the configuration with the thesis's constants");
        let (circle, cube) = latency_probes(thesis.d_thr);
        let few = StateTrace::of(hw, &circle);
        let head = |t: &StateTrace| {
            let h = t.first_of(hw, Phase::Distance).expect("a distance phase");
            let e = t.entries(h);
            assert_eq!(e.len(), 10, "the point loop's head is entered 10 times");
            e
        };
        let fe = head(&few);
        assert_eq!(few.out.k, 0, "the circle's points are all beyond d_THR");
        let centroid = fe[0] as u64;
        let point = (fe[1] - fe[0]) as u64;
        let too_few_tail = (few.states.len() - fe[9]) as u64;
        let full = StateTrace::of(hw, &cube);
        assert_eq!(full.out.k, 9, "the box's points are all within d_THR");
        let norm = full.first_of(hw, Phase::Norm).expect("a norm phase");
        let trips = full.entries(norm);
        assert_eq!(trips.len(), 2, "N_MAX = 2 iterations");
        let ke = head(&full);
        let inside = (ke[1] - ke[0]) as u64 - point;
        let iteration = (trips[1] - trips[0]) as u64;
        let norm = full.states[trips[0]];
        let norm_wait = full.states[trips[0]..]
            .iter()
            .take_while(|&&s| s == norm)
            .count() as u64;
        let setup_and_output =
            (full.states.len() - ke[9]) as u64 - u64::from(full.out.iterations) * iteration;
        Self {
            centroid,
            point,
            inside,
            setup_and_output,
            too_few_tail,
            iteration,
            sigma_trace: 0,
            start_vector: 0,
            norm_wait,
        }
    }

    /// L(k, N).
    pub fn cycles(&self, k: u32, iterations: u32) -> u64 {
        let base = self.centroid + 9 * self.point + k as u64 * self.inside;
        if k > 6 {
            base + self.setup_and_output + iterations as u64 * self.iteration
        } else {
            base + self.too_few_tail
        }
    }

    /// L0 of `L(N) = L0 + N * L_iter` for a given k > 6.
    pub fn l0(&self, k: u32) -> u64 {
        self.cycles(k, 0)
    }
}
