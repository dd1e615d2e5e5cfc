//! The untimed model: [`UntimedModel`] runs a whole controller state at a time on the
//! compiled program (through the generated straight-line kernel or the interpreter), or
//! many neighbourhoods at once on the lanes, with the same bits and cycles as the clocked
//! machine; [`Executor`] says which of them runs a configuration.

use super::*;

/// Which of the untimed model's executors runs a configuration. All give the same bits
/// and cycles; they differ only in speed (docs/speed.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Executor {
    /// The compiled program's interpreter, one neighbourhood at a time.
    Interpreter,
    /// A generated straight-line kernel (`src/unit/generated.rs`), one neighbourhood at a
    /// time.
    Kernel,
    /// The generated lane kernels (`src/unit/generated_lanes.rs`), many neighbourhoods at
    /// a time.
    Lanes,
}

/// The untimed model: the same state table and arithmetic, one state at a time.
///
/// ```
/// use normal_rtl::unit::{Config, Hardware};
/// let hw = Hardware::new(&Config::default()).unwrap();
/// let mut model = hw.untimed_model();
/// let pts = [[0.0f32, 0.0, 0.0]; 9];
/// let out = model.run(&pts);
/// assert_eq!(out.k, 9); // all nine points coincide with the centroid
/// ```
#[derive(Clone, Debug)]
pub struct UntimedModel {
    pub(super) prog: Arc<engine::Program>,
    pub(super) s: engine::UntimedState,
    pub(super) lanes: Option<lanes::LaneKernel>,
    pub(super) prepared: Vec<lanes::Records>,
    pub(super) arith: Arith,
    pub(super) format: crate::arith::Format,
    pub(super) ids: Ids,
    pub(super) rel_scale: Option<i32>,
}

impl UntimedModel {
    /// One neighbourhood (nine points in ROM order).
    pub fn run(&mut self, points: &[[f32; 3]; 9]) -> Output {
        self.run_roms(self.roms_of(points))
    }

    /// The ROM words of nine points.
    fn roms_of(&self, points: &[[f32; 3]; 9]) -> [[u32; 9]; 3] {
        rom_words_of(&self.arith, self.rel_scale, points)
    }

    /// The IP-core operations (arithmetic, absolute values, comparisons) the unit performs
    /// on one neighbourhood, by kind (indexed like [`OpKind::ALL`]): what any software
    /// model must compute per normal, whatever its arithmetic costs.
    ///
    /// [`OpKind::ALL`]: crate::arith::OpKind::ALL
    pub fn operations(&mut self, points: &[[f32; 3]; 9]) -> [u64; 8] {
        let w = self.roms_of(points);
        self.prog.set_roms(&mut self.s, &w);
        self.prog.run_counting(&mut self.s).1
    }

    /// Many neighbourhoods, `out[i]` for `hoods[i]`: the same outputs as [`Self::run`] on
    /// each, faster (several neighbourhoods in flight at once) where the configuration
    /// is the thesis's arithmetic (binary32, native, Intel conditioning).
    ///
    /// ```
    /// use normal_rtl::unit::{Config, Hardware};
    /// let hw = Hardware::new(&Config::default()).unwrap();
    /// let mut model = hw.untimed_model();
    /// let plane: [[f32; 3]; 9] = std::array::from_fn(|i| {
    ///     [0.1 * (i % 3) as f32, 0.1 * (i / 3) as f32, 0.5]
    /// });
    /// let hoods = vec![plane; 20];
    /// let outs = model.run_batch(&hoods);
    /// assert!(outs.iter().all(|o| *o == model.run(&plane)));
    /// ```
    pub fn run_batch(&mut self, hoods: &[[[f32; 3]; 9]]) -> Vec<Output> {
        let mut out = vec![self.zero_output(); hoods.len()];
        self.run_batch_into(hoods, &mut out);
        out
    }

    /// [`Self::run_batch`] into `out` (as long as `hoods`).
    ///
    /// # Panics
    /// When `out` is not as long as `hoods`.
    pub fn run_batch_into(&mut self, hoods: &[[[f32; 3]; 9]], out: &mut [Output]) {
        assert_eq!(hoods.len(), out.len(), "one output per neighbourhood");
        match &self.lanes {
            Some(k) => match self.rel_scale {
                None => k.run(hoods, out, &mut self.prepared),
                Some(s) => {
                    let rel: Vec<[[f32; 3]; 9]> = hoods
                        .iter()
                        .map(|h| crate::blocks::REL_COORD::points(h, s))
                        .collect();
                    k.run(&rel, out, &mut self.prepared)
                }
            },
            None => {
                for (h, o) in hoods.iter().zip(out) {
                    *o = self.run(h);
                }
            }
        }
    }

    /// What runs [`Self::run`]: the generated straight-line kernel where one has this
    /// configuration's structure and arithmetic, otherwise the program's interpreter.
    pub fn executor(&self) -> Executor {
        if self.prog.kernel.is_some() {
            Executor::Kernel
        } else {
            Executor::Interpreter
        }
    }

    /// What runs [`Self::run_batch`]: the lanes where a lane kernel has this
    /// configuration's structure (binary32, native, Intel conditioning), otherwise
    /// [`Self::run`] on each neighbourhood ([`Self::executor`]).
    pub fn batch_executor(&self) -> Executor {
        if self.lanes.is_some() {
            Executor::Lanes
        } else {
            self.executor()
        }
    }

    /// Neighbourhoods [`Self::run_batch`] has in flight at once: 16 in
    /// the iteration when the lanes run this configuration ([`Self::batch_executor`]), 1
    /// otherwise.
    pub fn lanes(&self) -> usize {
        if self.lanes.is_some() {
            lanes::LANES
        } else {
            1
        }
    }

    fn zero_output(&self) -> Output {
        Output {
            normal_bits: [0; 3],
            k: 0,
            iterations: 0,
            status: Status::TooFewPoints,
            cycles: Cycles::default(),
            format: self.format,
        }
    }

    /// One neighbourhood given as ROM words (ROMx, ROMy, ROMz).
    pub fn run_roms(&mut self, roms: [[u32; 9]; 3]) -> Output {
        let (prog, ids) = (&self.prog, &self.ids);
        prog.set_roms(&mut self.s, &roms);
        let phases = prog.run(&mut self.s);
        let cycles = Cycles {
            total: phases.iter().sum(),
            phases,
        };
        let reg = |r: usize| prog.reg(&self.s, r as u16);
        let readout = Readout {
            k: prog.counter(&self.s, ids.k_cnt as u16),
            n: prog.counter(&self.s, ids.n_cnt as u16),
            det: reg(ids.det),
            normal_bits: ids.nxyz.map(reg),
            roms,
        };
        let (status, k, iterations) = status_of(&readout, self.format, prog.probe(&self.s, 0));
        Output {
            normal_bits: readout.normal_bits,
            k,
            iterations,
            status,
            cycles,
            format: self.format,
        }
    }
}
