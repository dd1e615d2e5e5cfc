//! [`Hardware`]: one configuration of the unit resolved once (the design table under its
//! constants, latencies and arithmetic, the untimed program compiled from it, the kernels
//! that run it), from which the cycle-accurate [`Unit`] and the [`UntimedModel`] are made.

use super::*;

/// Indices of the elements the models read after a run, resolved once.
#[derive(Clone, Copy, Debug)]
pub(super) struct Ids {
    pub(super) k_cnt: usize,
    pub(super) n_cnt: usize,
    pub(super) nxyz: [usize; 3],
    pub(super) ev_cmp: usize,
    pub(super) det: usize,
    pub(super) p_decide: u16,
    pub(super) lt_thr: u16,
}

impl Ids {
    fn of(d: &engine::Design) -> Self {
        let reg = |n: &str| d.reg_id(n).unwrap_or_else(|| panic!("register {n}")) as usize;
        Self {
            k_cnt: d.counter_id("K_CNT").expect("K_CNT") as usize,
            n_cnt: d.counter_id("N_CNT").expect("N_CNT") as usize,
            nxyz: [reg("NX"), reg("NY"), reg("NZ")],
            ev_cmp: d.core_id("EV_CMP_THR").expect("EV_CMP_THR") as usize,
            det: reg("AUX7_SUB3"),
            p_decide: d.state_id("P_DECIDE").expect("P_DECIDE"),
            lt_thr: d.status_id("NORM_VEC_CHECK_LT_THR").expect("status"),
        }
    }
}

/// The configuration of a NORM_COMPUTATION whose cores take the per-kind latencies of
/// `latencies`: the block alone ([`crate::norm`]) and each of the unit's two children.
pub(crate) fn norm_config(latencies: &Latencies) -> MachineConfig {
    let design = design::norm_design();
    MachineConfig {
        constants: vec![0; design.constants.len()],
        cfg_bits: vec![],
        latencies: design.cores.iter().map(|c| latencies.of(c.kind)).collect(),
        per_kind: latencies.per_kind(),
        // The block has no N_CNT; the value is never compared.
        n_last: 255,
        children: vec![],
    }
}

/// One configuration of the unit, resolved: make [`Unit`]s and [`UntimedModel`]s from it.
#[derive(Clone, Debug)]
pub struct Hardware {
    pub(super) st: Arc<Static>,
    /// The clocked unit's design under the same configuration: `st`'s, or the loadable
    /// unit's under `--rom-ports` (the untimed model and the kernels run `st`'s, which
    /// computes the same run).
    pub(super) unit_st: Arc<Static>,
    /// The untimed model compiled from the same tables.
    pub(crate) prog: Arc<engine::Program>,
    /// The same, sixteen neighbourhoods at a time, where the generated kernel applies.
    pub(super) lanes: Option<lanes::LaneKernel>,
    pub(super) config: Config,
    pub(super) arith: Arith,
    pub(super) ids: Ids,
    /// The scale exponent of relative ROM coordinates (`None`: absolute).
    pub(super) rel_scale: Option<i32>,
}

/// The ROM contents for nine points: rounded to `arith`'s format, made relative by
/// REL_COORD first when `rel_scale` is set.
pub(super) fn rom_words_of(
    arith: &Arith,
    rel_scale: Option<i32>,
    points: &[[f32; 3]; 9],
) -> [[u32; 9]; 3] {
    let format = arith.config().format;
    match rel_scale {
        Some(s) => crate::blocks::REL_COORD::words(points, s, format),
        None => {
            std::array::from_fn(|a| std::array::from_fn(|i| arith.from_f64(points[i][a] as f64)))
        }
    }
}

impl Hardware {
    /// Resolves a configuration. Fails on an impossible arithmetic configuration, on a
    /// latency of 0, on an unknown instance in the overrides, on N_MAX outside 1..=256, or
    /// on a d_THR that is not a positive number.
    pub fn new(config: &Config) -> Result<Self, ConfigError> {
        Self::with_design(config, design::unit_design())
    }

    /// [`Self::new`] on a design table as its builder gave it (another one in the tests of
    /// the table's checks).
    pub(crate) fn with_design(
        config: &Config,
        design: Result<Arc<engine::Design>, design::DesignError>,
    ) -> Result<Self, ConfigError> {
        let design = design.map_err(|e| ConfigError(e.to_string()))?;
        let arith = Arith::new(config.arith)?;
        let p = &config.params;
        if !(1..=256).contains(&p.n_max) {
            return Err(ConfigError(format!(
                "N_MAX must be 1..=256 (N_CNT is a Counter8), not {}",
                p.n_max
            )));
        }
        // Only d_THR^2 reaches the hardware, so a negative d_THR would silently act as its
        // magnitude; zero and NaN keep no point at all.
        if p.d_thr.is_nan() || p.d_thr <= 0.0 {
            return Err(ConfigError(format!(
                "d_THR must be a positive distance in metres, not {}",
                p.d_thr
            )));
        }
        let rel_scale = match p.rom_coordinates {
            RomCoordinates::Absolute => None,
            RomCoordinates::Relative => {
                let s = p.rom_scale();
                if !(-100..=100).contains(&s) {
                    return Err(ConfigError(format!(
                        "the ROM scale exponent must be -100..=100, not {s} (d_THR {})",
                        p.d_thr
                    )));
                }
                Some(s)
            }
        };
        let lat = &config.latencies;
        for op in crate::ip::CORE_KINDS {
            if lat.of(op) == 0 || lat.of(op) > 1000 {
                return Err(ConfigError(format!(
                    "latency of {} must be 1..=1000, not {}",
                    crate::ip::latency_name(op),
                    lat.of(op)
                )));
            }
        }
        for (name, l) in &lat.overrides {
            if design.core_id(name).is_none() {
                let hint = names::nearest_hint(design.cores.iter().map(|c| c.name), name);
                return Err(ConfigError(format!(
                    "no IP core instance named {name}{hint}"
                )));
            }
            if *l == 0 || *l > 1000 {
                return Err(ConfigError(format!(
                    "latency of {name} must be 1..=1000, not {l}"
                )));
            }
        }
        let latency_of = |name: &str, kind: OpKind| {
            lat.overrides
                .iter()
                .rev()
                .find(|(n, _)| n == name)
                .map(|(_, l)| *l)
                .unwrap_or_else(|| lat.of(kind))
        };
        let f = |v: f64| arith.from_f64(v);
        // Relative coordinates scaled by 2^s scale squared distances and the covariance by
        // 4^s, its inverse (and so VEC_CHECK) by 4^-s; powers of two, so exact in f64.
        let area = 4f64.powi(rel_scale.unwrap_or(0));
        let sigma_scale = if p.sigma_mode == SigmaMode::Fixed {
            area
        } else {
            1.0
        };
        let delta_scale = if p.stop_rule == StopRule::Absolute {
            1.0 / area
        } else {
            1.0
        };
        let mut constants = vec![0u32; design.constants.len()];
        constants[design::konst::INV9 as usize] = f(p.inv9);
        constants[design::konst::DTHR2 as usize] = f(p.d_thr * p.d_thr * area);
        constants[design::konst::DELTA as usize] = f(p.delta * delta_scale);
        constants[design::konst::SIGMA as usize] = f(p.sigma * sigma_scale);
        constants[design::konst::EV0_X as usize] = f(p.ev0[0]);
        constants[design::konst::EV0_Y as usize] = f(p.ev0[1]);
        constants[design::konst::EV0_Z as usize] = f(p.ev0[2]);
        constants[design::konst::ZERO as usize] = 0;
        constants[design::konst::TWO as usize] = f(2.0);
        let norm_cfg = norm_config(lat);
        let cfg = MachineConfig {
            constants,
            cfg_bits: vec![
                p.stop_rule == StopRule::Absolute,
                p.sigma_mode == SigmaMode::Trace,
                p.start_vector == StartVector::Data,
            ],
            latencies: design
                .cores
                .iter()
                .map(|c| latency_of(c.name, c.kind))
                .collect(),
            per_kind: lat.per_kind(),
            n_last: p.n_max - 1,
            children: vec![norm_cfg.clone(), norm_cfg],
        };
        let ids = Ids::of(&design);
        let unit_st = if p.rom_ports {
            let loadable =
                design::loadable_unit_design().map_err(|e| ConfigError(e.to_string()))?;
            Some(Static::new(loadable, cfg.clone(), arith))
        } else {
            None
        };
        let st = Static::new(design, cfg, arith);
        let unit_st = unit_st.unwrap_or_else(|| st.clone());
        // The untimed model records NORM_VEC_CHECK_LT_THR as P_DECIDE reads it.
        let prog = Arc::new(engine::Program::new(&st, &[(ids.p_decide, ids.lt_thr)]));
        // The lanes, where the emitter finds the program's shape (binary32, native, Intel
        // conditioning); relative coordinates reach them as points already made relative.
        let nan = crate::arith::Binary32Intel::of(&arith).map_or(0, |k| k.nan());
        let lanes = lanes::lane_kernel(&prog, nan);
        Ok(Self {
            st,
            unit_st,
            prog,
            lanes,
            config: config.clone(),
            arith,
            ids,
            rel_scale,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The arithmetic.
    pub fn arith(&self) -> &Arith {
        &self.arith
    }

    /// The resolved design and configuration.
    pub(crate) fn statics(&self) -> &Arc<Static> {
        &self.st
    }

    /// The f64 reference (nalgebra's eigendecomposition) of the same neighbourhood with
    /// this configuration's distance threshold: the golden check of a run, with no
    /// conversion code.
    ///
    /// ```
    /// use normal_rtl::reference::angle_deg;
    /// use normal_rtl::unit::{Config, Hardware};
    /// let hw = Hardware::new(&Config::default()).unwrap();
    /// let pts = normal_rtl::thesis::regions()[2].points;
    /// let out = hw.untimed(&pts);
    /// let r = hw.reference(&pts).unwrap();
    /// assert_eq!(r.k as u32, out.k);
    /// assert!(angle_deg(out.normal().map(f64::from), r.normal) < 0.01);
    /// ```
    pub fn reference(&self, points: &[[f32; 3]; 9]) -> Option<crate::reference::Reference> {
        crate::reference::reference_of(points, self.config.params.d_thr)
    }

    /// The clocked unit's resolved design: [`Self::statics`]'s, or the loadable unit's
    /// under `--rom-ports`.
    pub(crate) fn unit_statics(&self) -> &Arc<Static> {
        &self.unit_st
    }

    /// A cycle-accurate unit just after reset, its ROMs holding zeros.
    pub fn unit(&self) -> Unit {
        Unit {
            ports: clocked::Ports::default(),
            m: Machine::new(self.unit_st.clone()),
            cycles: Cycles::default(),
            format: self.arith.config().format,
            ids: self.ids,
            rel_scale: self.rel_scale,
        }
    }

    /// An untimed model of this configuration.
    pub fn untimed_model(&self) -> UntimedModel {
        UntimedModel {
            s: self.prog.new_state(),
            prog: self.prog.clone(),
            lanes: self.lanes.clone(),
            prepared: Vec::new(),
            arith: self.arith,
            format: self.arith.config().format,
            ids: self.ids,
            rel_scale: self.rel_scale,
        }
    }

    /// One neighbourhood through the untimed model.
    pub fn untimed(&self, points: &[[f32; 3]; 9]) -> Output {
        self.untimed_model().run(points)
    }

    /// ROM words for nine points in this configuration's format (relative to the centre
    /// point and scaled, under relative ROM coordinates).
    pub fn rom_words(&self, points: &[[f32; 3]; 9]) -> [[u32; 9]; 3] {
        rom_words_of(&self.arith, self.rel_scale, points)
    }

    /// The slots the status is read from in the compiled program (for the lane emitter
    /// and the streaming unit's derivation).
    pub(crate) fn readout_slots(&self) -> [engine::Slot; lanes::READOUT] {
        readout_slots(&self.prog, &self.ids)
    }

    /// The slots of the counters the wait states count on (for the lane emitter).
    #[cfg(any(test, feature = "regen"))]
    pub(crate) fn wait_slots(&self) -> Vec<engine::Slot> {
        wait_slots(&self.st, &self.prog)
    }

    /// Whether a ROM word of a neighbourhood is a NaN or an infinity in this
    /// configuration's format (what the status calls a non-finite input).
    pub(crate) fn roms_non_finite(&self, roms: &[[u32; 9]; 3]) -> bool {
        let format = self.arith.config().format;
        roms.iter()
            .flatten()
            .any(|&w| output::non_finite(format, w))
    }

    /// The output a run ends with, from the words of its readout slots
    /// ([`Self::readout_slots`]'s order) and whether a ROM word was non-finite.
    pub(crate) fn output_of_readout(&self, w: [u32; lanes::READOUT], input_bad: bool) -> Output {
        let format = self.arith.config().format;
        let nxyz = [w[3], w[4], w[5]];
        let (status, k, iterations) =
            readout_status(format, input_bad, w[0], w[1], w[2], nxyz, w[6] & 1 == 1);
        Output {
            normal_bits: nxyz,
            k,
            iterations,
            status,
            cycles: Cycles::default(),
            format,
        }
    }

    /// The latency formula of this configuration, from the state table.
    pub fn latency(&self) -> LatencyFormula {
        LatencyFormula::of(self)
    }
}

/// The slots of the counters the wait states of `st` (and of its children) count on, in
/// the program compiled from it.
#[cfg(any(test, feature = "regen"))]
pub(super) fn wait_slots(st: &Static, prog: &engine::Program) -> Vec<engine::Slot> {
    let mut out: Vec<engine::Slot> = st
        .design
        .states
        .iter()
        .filter_map(|s| match s.next {
            Next::Wait { counter, .. } => Some(prog.counter_slot(counter)),
            _ => None,
        })
        .collect();
    for (cs, cp) in st.children().iter().zip(&prog.children) {
        out.extend(wait_slots(cs, cp));
    }
    out
}

/// The slots [`readout_status`] reads in a compiled program, in the lanes' order.
pub(super) fn readout_slots(prog: &engine::Program, ids: &Ids) -> [engine::Slot; lanes::READOUT] {
    [
        prog.counter_slot(ids.k_cnt as u16),
        prog.counter_slot(ids.n_cnt as u16),
        prog.reg_slot(ids.det as u16),
        prog.reg_slot(ids.nxyz[0] as u16),
        prog.reg_slot(ids.nxyz[1] as u16),
        prog.reg_slot(ids.nxyz[2] as u16),
        prog.probe_slot(0),
    ]
}

pub(super) fn normal_bits_of(m: &Machine, ids: &Ids) -> [u32; 3] {
    ids.nxyz.map(|r| m.regs[r].q())
}
