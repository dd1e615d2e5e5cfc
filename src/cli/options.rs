//! Options shared by the subcommands that run the unit.

use clap::{Args, ValueEnum};

use normal_rtl::arith::{Backend, Format};
use normal_rtl::unit::{Config, SigmaMode, StopRule};

/// Which model runs the unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum, Default)]
pub enum ModelKind {
    /// Clock by clock.
    Cycle,
    /// State by state, bit-identical and with the same cycle count.
    #[default]
    Untimed,
}

/// The stop rule on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StopRuleArg {
    /// ||VEC_CHECK|| <= |THETA| * delta (chapter 4).
    Relative,
    /// ||VEC_CHECK|| <= delta (what the published numbers imply).
    Absolute,
}

/// How sigma is chosen, on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SigmaModeArg {
    /// sigma is the shift itself (the thesis: CONSTANT_6 = 0.001).
    Fixed,
    /// The shift is sigma times the covariance's trace, computed in hardware.
    Trace,
}

/// The arithmetic backend on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BackendArg {
    /// Rust's f32.
    Native,
    /// Berkeley SoftFloat.
    Softfloat,
}

/// The number format on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// IEEE binary32 (the thesis).
    Binary32,
    /// IEEE binary16.
    Binary16,
    /// bfloat16.
    Bfloat16,
}

/// The unit's configuration options.
#[derive(Args, Debug, Clone)]
pub struct UnitArgs {
    /// Stop rule of the inverse power iteration.
    #[arg(long, value_enum)]
    pub stop_rule: Option<StopRuleArg>,
    /// Distance threshold d_THR in metres (thesis 3.4: 0.3).
    #[arg(long)]
    pub d_thr: Option<f64>,
    /// The shift sigma (thesis 3.4: 0.001).
    #[arg(long, allow_negative_numbers = true)]
    pub sigma: Option<f64>,
    /// Whether --sigma is the shift (fixed, the thesis) or its ratio to the covariance's
    /// trace (trace, an option of the hardware; e.g. --sigma -0.017 for real sensor data).
    #[arg(long, value_enum, default_value = "fixed")]
    pub sigma_mode: SigmaModeArg,
    /// The stop threshold delta (thesis 3.4: 0.005).
    #[arg(long)]
    pub delta: Option<f64>,
    /// Maximum iterations N_MAX, 1..=256 (thesis 3.4: 256).
    #[arg(long)]
    pub n_max: Option<u32>,
    /// Arithmetic backend.
    #[arg(long, value_enum, default_value = "native")]
    pub backend: BackendArg,
    /// Number format of the datapath.
    #[arg(long, value_enum, default_value = "binary32")]
    pub format: FormatArg,
}

impl UnitArgs {
    /// The configuration these options describe, `rule` overriding the stop rule.
    pub fn config(&self, rule: Option<StopRule>) -> Config {
        let mut c = Config::default();
        if let Some(r) = rule.or(self.stop_rule.map(|r| match r {
            StopRuleArg::Relative => StopRule::Relative,
            StopRuleArg::Absolute => StopRule::Absolute,
        })) {
            c.params.stop_rule = r;
        }
        if let Some(v) = self.d_thr {
            c.params.d_thr = v;
        }
        if let Some(v) = self.sigma {
            c.params.sigma = v;
        }
        c.params.sigma_mode = match self.sigma_mode {
            SigmaModeArg::Fixed => SigmaMode::Fixed,
            SigmaModeArg::Trace => SigmaMode::Trace,
        };
        if let Some(v) = self.delta {
            c.params.delta = v;
        }
        if let Some(v) = self.n_max {
            c.params.n_max = v;
        }
        c.arith.backend = match self.backend {
            BackendArg::Native => Backend::Native,
            BackendArg::Softfloat => Backend::SoftFloat,
        };
        c.arith.format = match self.format {
            FormatArg::Binary32 => Format::Binary32,
            FormatArg::Binary16 => Format::Binary16,
            FormatArg::Bfloat16 => Format::Bfloat16,
        };
        c
    }
}
