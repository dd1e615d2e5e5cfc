//! Options shared by the subcommands that run the unit: every parameter of the model.
//!
//! [`UnitArgs`] gives one configuration (`neighbourhood`, `trace`, `vectors`, `cloud`,
//! `thesis`); [`GridArgs`] has the same options with several values each, for `explore`.
//! A test checks that the two keep the same long names.

use clap::{Args, ValueEnum};

use normal_rtl::arith::{Backend, Conditioning, Format, Rounding};
use normal_rtl::unit::{Config, RomCoordinates, SigmaMode, StartVector, StopRule};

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
    /// Berkeley SoftFloat (the `softfloat` cargo feature).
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

/// The rounding direction on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RoundingArg {
    /// Ties to even (the only one the Intel cores offer, and the native backend's).
    NearestEven,
    /// Ties away from zero (SoftFloat).
    NearestAway,
    /// Toward zero (SoftFloat).
    TowardZero,
    /// Toward +infinity (SoftFloat).
    TowardPositive,
    /// Toward -infinity (SoftFloat).
    TowardNegative,
}

/// What the cores do around the IEEE operation, on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ConditioningArg {
    /// Subnormals flushed both ways, one canonical NaN (Intel's documented behaviour).
    Intel,
    /// Plain IEEE 754.
    Ieee,
}

/// What the ROMs hold, on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RomCoordinatesArg {
    /// The sensor's coordinates (the thesis).
    Absolute,
    /// Coordinates relative to the centre point, formed upstream.
    Relative,
}

/// Where the iteration starts, on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StartVectorArg {
    /// EV0 = --ev0, (1, 1, 1) in the thesis.
    Fixed,
    /// Chosen from the data.
    Data,
}

/// One `--latency` value: kind or instance names with their cycles, in order.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct LatencySet(pub Vec<(String, u32)>);

impl LatencySet {
    /// Applies the set to a configuration: a kind name sets that kind's latency, any other
    /// name is an IP core instance's override (checked by `Hardware::new`).
    pub fn apply(&self, c: &mut Config) {
        normal_rtl::unit::apply_latency(&self.0, c);
    }
}

impl std::fmt::Display for LatencySet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let parts: Vec<String> = self.0.iter().map(|(n, v)| format!("{n}={v}")).collect();
        f.write_str(&parts.join(","))
    }
}

/// Parses `NAME=CYCLES[,NAME=CYCLES...]`. A name given twice is refused: the set is one
/// configuration, and the second value would silently win (a grid repeats the flag).
pub fn parse_latency(s: &str) -> Result<LatencySet, String> {
    normal_rtl::unit::parse_latency(s).map(LatencySet)
}

/// Parses `X,Y,Z`.
pub fn parse_vec3(s: &str) -> Result<[f64; 3], String> {
    normal_rtl::unit::parse_vec3(s)
}

/// The unit's configuration options: one value each. Hyphenated values are accepted, so
/// negative numbers parse with or without `=`.
#[derive(Args, Debug, Clone, Default)]
pub struct UnitArgs {
    /// Stop rule of the inverse power iteration [default: relative].
    #[arg(long, value_enum)]
    pub stop_rule: Option<StopRuleArg>,
    /// Distance threshold d_THR in metres, > 0 (thesis 3.4: 0.3).
    #[arg(long, allow_hyphen_values = true)]
    pub d_thr: Option<f64>,
    /// The shift sigma, CONSTANT_6 (thesis 3.4: 0.001).
    #[arg(long, allow_hyphen_values = true)]
    pub sigma: Option<f64>,
    /// Whether --sigma is the shift (fixed, the thesis) or its ratio to the covariance's
    /// trace (trace, an option of the hardware; e.g. --sigma -0.017 for real sensor data)
    /// [default: fixed].
    #[arg(long, value_enum)]
    pub sigma_mode: Option<SigmaModeArg>,
    /// The stop threshold delta, CONSTANT_5 (thesis 3.4: 0.005).
    #[arg(long, allow_hyphen_values = true)]
    pub delta: Option<f64>,
    /// Maximum iterations N_MAX, 1..=256 (thesis 3.4: 256).
    #[arg(long)]
    pub n_max: Option<u32>,
    /// CONSTANT_1, the centroid's factor (thesis 4.3.3.1: 1/9; try 0.11).
    #[arg(long = "constant-1", alias = "inv9", allow_hyphen_values = true)]
    pub constant_1: Option<f64>,
    /// The start vector EV0 (thesis: 1,1,1).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub ev0: Option<[f64; 3]>,
    /// IP core latencies in cycles: kinds (add=7,sub=10,mul=9,div=16,cmp=2,sqrt=9,abs=1,
    /// any subset) and instances (DIV4_1=20); repeated, later values win.
    #[arg(long, value_name = "NAME=CYCLES,...", value_parser = parse_latency)]
    pub latency: Vec<LatencySet>,
    /// Arithmetic backend [default: native].
    #[arg(long, value_enum)]
    pub backend: Option<BackendArg>,
    /// Number format of the datapath [default: binary32].
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,
    /// Rounding direction (other than nearest-even needs --backend softfloat)
    /// [default: nearest-even].
    #[arg(long, value_enum)]
    pub rounding: Option<RoundingArg>,
    /// The cores' handling of subnormals and NaNs [default: intel].
    #[arg(long, value_enum)]
    pub conditioning: Option<ConditioningArg>,
    /// What the ROMs hold [default: absolute, the thesis].
    #[arg(long, value_enum)]
    pub rom_coordinates: Option<RomCoordinatesArg>,
    /// With relative ROM coordinates, the power of two s they are scaled by (2^s)
    /// [default: chosen so that d_THR * 2^s lies in [8, 16)].
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub rom_scale: Option<i32>,
    /// Where the inverse power iteration starts [default: fixed, EV0].
    #[arg(long, value_enum)]
    pub start_vector: Option<StartVectorArg>,
    /// ROMx, ROMy, ROMz as memories written through ports (ROM_WE, ROM_ADDR, ROM_X,
    /// ROM_Y, ROM_Z) and each run begun by START: the loadable unit (same results and
    /// cycles, counted from START).
    #[arg(long)]
    pub rom_ports: bool,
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
        let p = &mut c.params;
        if let Some(v) = self.d_thr {
            p.d_thr = v;
        }
        if let Some(v) = self.sigma {
            p.sigma = v;
        }
        if let Some(m) = self.sigma_mode {
            p.sigma_mode = match m {
                SigmaModeArg::Fixed => SigmaMode::Fixed,
                SigmaModeArg::Trace => SigmaMode::Trace,
            };
        }
        if let Some(v) = self.delta {
            p.delta = v;
        }
        if let Some(v) = self.n_max {
            p.n_max = v;
        }
        if let Some(v) = self.constant_1 {
            p.inv9 = v;
        }
        if let Some(v) = self.ev0 {
            p.ev0 = v;
        }
        if let Some(v) = self.rom_coordinates {
            p.rom_coordinates = match v {
                RomCoordinatesArg::Absolute => RomCoordinates::Absolute,
                RomCoordinatesArg::Relative => RomCoordinates::Relative,
            };
        }
        if let Some(v) = self.rom_scale {
            p.rom_scale_log2 = Some(v);
        }
        if let Some(v) = self.start_vector {
            p.start_vector = match v {
                StartVectorArg::Fixed => StartVector::Fixed,
                StartVectorArg::Data => StartVector::Data,
            };
        }
        p.rom_ports |= self.rom_ports;
        if let Some(b) = self.backend {
            c.arith.backend = match b {
                BackendArg::Native => Backend::Native,
                BackendArg::Softfloat => Backend::SoftFloat,
            };
        }
        if let Some(f) = self.format {
            c.arith.format = match f {
                FormatArg::Binary32 => Format::Binary32,
                FormatArg::Binary16 => Format::Binary16,
                FormatArg::Bfloat16 => Format::Bfloat16,
            };
        }
        if let Some(r) = self.rounding {
            c.arith.rounding = match r {
                RoundingArg::NearestEven => Rounding::NearestEven,
                RoundingArg::NearestAway => Rounding::NearestAway,
                RoundingArg::TowardZero => Rounding::TowardZero,
                RoundingArg::TowardPositive => Rounding::TowardPositive,
                RoundingArg::TowardNegative => Rounding::TowardNegative,
            };
        }
        if let Some(k) = self.conditioning {
            c.arith.conditioning = match k {
                ConditioningArg::Intel => Conditioning::INTEL,
                ConditioningArg::Ieee => Conditioning::IEEE,
            };
        }
        for set in &self.latency {
            set.apply(&mut c);
        }
        c
    }
}

/// The same options as [`UnitArgs`], several values each: comma-separated (or repeated)
/// for a single-valued option, repeated for a multi-valued one (`--latency`, `--ev0`).
/// `explore` runs every combination.
#[derive(Args, Debug, Clone, Default)]
pub struct GridArgs {
    /// Stop rules, e.g. relative,absolute.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub stop_rule: Vec<StopRuleArg>,
    /// Distance thresholds d_THR in metres, e.g. 0.05,0.3.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub d_thr: Vec<f64>,
    /// Shifts sigma (or ratios with --sigma-mode trace), e.g. -0.017,0.001.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub sigma: Vec<f64>,
    /// Shift modes, e.g. fixed,trace.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub sigma_mode: Vec<SigmaModeArg>,
    /// Stop thresholds delta.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub delta: Vec<f64>,
    /// Maximum iterations N_MAX.
    #[arg(long, value_delimiter = ',')]
    pub n_max: Vec<u32>,
    /// CONSTANT_1 values.
    #[arg(
        long = "constant-1",
        alias = "inv9",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub constant_1: Vec<f64>,
    /// Start vectors EV0, one per occurrence: --ev0 1,1,1 --ev0 1,0,0.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vec3, allow_hyphen_values = true)]
    pub ev0: Vec<[f64; 3]>,
    /// Latency sets, one per occurrence: --latency mul=5 --latency mul=9,div=20.
    #[arg(long, value_name = "NAME=CYCLES,...", value_parser = parse_latency)]
    pub latency: Vec<LatencySet>,
    /// Backends, e.g. native,softfloat.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub backend: Vec<BackendArg>,
    /// Number formats, e.g. binary32,bfloat16,binary16.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub format: Vec<FormatArg>,
    /// Rounding directions.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub rounding: Vec<RoundingArg>,
    /// Conditionings, e.g. intel,ieee.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub conditioning: Vec<ConditioningArg>,
    /// ROM coordinates, e.g. absolute,relative.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub rom_coordinates: Vec<RomCoordinatesArg>,
    /// Scales of relative ROM coordinates (powers of two), e.g. 6,8,10.
    #[arg(
        long,
        value_name = "S,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub rom_scale: Vec<i32>,
    /// Start vector options, e.g. fixed,data.
    #[arg(long, value_enum, value_delimiter = ',')]
    pub start_vector: Vec<StartVectorArg>,
    /// The loadable unit in every row (the same results and cycles).
    #[arg(long)]
    pub rom_ports: bool,
}

/// One configuration of a grid: its options and a label naming the values that vary.
#[derive(Clone, Debug)]
pub struct GridPoint {
    /// The options.
    pub args: UnitArgs,
    /// `name=value` for each option given more than one value, space-separated (the
    /// single values given otherwise; `default` when none was given).
    pub label: String,
}

fn enum_name<T: ValueEnum>(v: &T) -> String {
    v.to_possible_value()
        .map(|p| p.get_name().to_string())
        .unwrap_or_default()
}

/// One option of the grid: its name, its values as text, and how each sets a `UnitArgs`.
type Axis = (&'static str, Vec<(String, Box<dyn Fn(&mut UnitArgs)>)>);

fn axis<T: Clone + 'static>(
    name: &'static str,
    values: &[T],
    show: impl Fn(&T) -> String,
    set: impl Fn(&mut UnitArgs, T) + Clone + 'static,
) -> Axis {
    let vals = values
        .iter()
        .map(|v| {
            let text = show(v);
            let (v, set) = (v.clone(), set.clone());
            let f: Box<dyn Fn(&mut UnitArgs)> = Box::new(move |a| set(a, v.clone()));
            (text, f)
        })
        .collect();
    (name, vals)
}

fn num(v: &f64) -> String {
    format!("{v}")
}

impl GridArgs {
    /// Every combination of the values given, the first option varying slowest; an option
    /// given no value keeps its default. The number of points is the product of the
    /// numbers of values. A value given twice to one option is an error naming it: it
    /// would run the same rows twice.
    pub fn points(&self) -> Result<Vec<GridPoint>, String> {
        let axes: Vec<Axis> = vec![
            axis("format", &self.format, enum_name, |a, v| a.format = Some(v)),
            axis("rounding", &self.rounding, enum_name, |a, v| {
                a.rounding = Some(v)
            }),
            axis("backend", &self.backend, enum_name, |a, v| {
                a.backend = Some(v)
            }),
            axis("conditioning", &self.conditioning, enum_name, |a, v| {
                a.conditioning = Some(v)
            }),
            axis(
                "rom-coordinates",
                &self.rom_coordinates,
                enum_name,
                |a, v| a.rom_coordinates = Some(v),
            ),
            axis(
                "rom-scale",
                &self.rom_scale,
                |v| v.to_string(),
                |a, v| a.rom_scale = Some(v),
            ),
            axis("start-vector", &self.start_vector, enum_name, |a, v| {
                a.start_vector = Some(v)
            }),
            axis("stop-rule", &self.stop_rule, enum_name, |a, v| {
                a.stop_rule = Some(v)
            }),
            axis("sigma-mode", &self.sigma_mode, enum_name, |a, v| {
                a.sigma_mode = Some(v)
            }),
            axis("sigma", &self.sigma, num, |a, v| a.sigma = Some(v)),
            axis("d-thr", &self.d_thr, num, |a, v| a.d_thr = Some(v)),
            axis("delta", &self.delta, num, |a, v| a.delta = Some(v)),
            axis(
                "n-max",
                &self.n_max,
                |v| v.to_string(),
                |a, v| a.n_max = Some(v),
            ),
            axis("constant-1", &self.constant_1, num, |a, v| {
                a.constant_1 = Some(v)
            }),
            axis(
                "ev0",
                &self.ev0,
                |v| format!("{},{},{}", v[0], v[1], v[2]),
                |a, v| a.ev0 = Some(v),
            ),
            axis(
                "latency",
                &self.latency,
                |v| v.to_string(),
                |a, v| a.latency = vec![v],
            ),
        ];
        for (name, values) in &axes {
            for (i, (text, _)) in values.iter().enumerate() {
                if values[..i].iter().any(|(t, _)| t == text) {
                    let how = if matches!(*name, "ev0" | "latency") {
                        "each --{name} is one row of the grid"
                    } else {
                        "each comma-separated value is one row of the grid"
                    };
                    return Err(format!(
                        "--{name} is given {text} twice: {}",
                        how.replace("{name}", name)
                    ));
                }
            }
        }
        let first = UnitArgs {
            rom_ports: self.rom_ports,
            ..UnitArgs::default()
        };
        let mut points = vec![(first, Vec::<String>::new())];
        for (name, values) in &axes {
            if values.is_empty() {
                continue;
            }
            let mut next = Vec::with_capacity(points.len() * values.len());
            for (args, label) in &points {
                for (text, set) in values {
                    let mut a = args.clone();
                    set(&mut a);
                    let mut l = label.clone();
                    // A single value is part of every row: it labels only when nothing varies.
                    l.push(if values.len() > 1 {
                        format!("{name}={text}")
                    } else {
                        format!("={name}={text}")
                    });
                    next.push((a, l));
                }
            }
            points = next;
        }
        Ok(points
            .into_iter()
            .map(|(args, parts)| {
                let varying: Vec<&str> = parts
                    .iter()
                    .filter(|p| !p.starts_with('='))
                    .map(String::as_str)
                    .collect();
                let label = if !varying.is_empty() {
                    varying.join(" ")
                } else if !parts.is_empty() {
                    parts
                        .iter()
                        .map(|p| p.trim_start_matches('='))
                        .collect::<Vec<_>>()
                        .join(" ")
                } else {
                    "default".to_string()
                };
                GridPoint { args, label }
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::{Command, Parser};

    #[derive(Parser, Debug)]
    struct One {
        #[command(flatten)]
        unit: UnitArgs,
    }

    #[derive(Parser, Debug)]
    struct Grid {
        #[command(flatten)]
        grid: GridArgs,
    }

    fn longs(c: Command) -> Vec<String> {
        let mut v: Vec<String> = c
            .get_arguments()
            .filter_map(|a| a.get_long().map(str::to_string))
            .collect();
        v.sort();
        v
    }

    #[test]
    fn explore_takes_every_option_of_the_other_commands() {
        assert_eq!(
            longs(UnitArgs::augment_args(Command::new("one"))),
            longs(GridArgs::augment_args(Command::new("grid")))
        );
    }

    #[test]
    fn negative_numbers_parse_with_or_without_equals() {
        let a = One::try_parse_from(["x", "--d-thr", "-1", "--sigma", "-0.017"]).unwrap();
        assert_eq!(a.unit.d_thr, Some(-1.0));
        assert_eq!(a.unit.sigma, Some(-0.017));
        let b = One::try_parse_from(["x", "--d-thr=-1", "--ev0", "-1,0,1"]).unwrap();
        assert_eq!(b.unit.d_thr, Some(-1.0));
        assert_eq!(b.unit.ev0, Some([-1.0, 0.0, 1.0]));
        let g = Grid::try_parse_from(["x", "--sigma", "-0.017,0.001", "--sigma=-2"]).unwrap();
        assert_eq!(g.grid.sigma, [-0.017, 0.001, -2.0]);
    }

    #[test]
    fn every_option_reaches_the_config() {
        let a = One::try_parse_from([
            "x",
            "--stop-rule",
            "absolute",
            "--d-thr",
            "0.05",
            "--sigma",
            "-0.017",
            "--sigma-mode",
            "trace",
            "--delta",
            "0.01",
            "--n-max",
            "40",
            "--constant-1",
            "0.11",
            "--ev0",
            "1,0,0",
            "--latency",
            "add=3,DIV4_1=20",
            "--latency",
            "add=4,abs=2",
            "--backend",
            "softfloat",
            "--format",
            "bfloat16",
            "--rounding",
            "toward-zero",
            "--conditioning",
            "ieee",
            "--rom-coordinates",
            "relative",
            "--start-vector",
            "data",
        ])
        .unwrap();
        let c = a.unit.config(None);
        let p = c.params;
        assert_eq!(p.stop_rule, StopRule::Absolute);
        assert_eq!(
            (p.d_thr, p.sigma, p.delta, p.inv9),
            (0.05, -0.017, 0.01, 0.11)
        );
        assert_eq!(p.sigma_mode, SigmaMode::Trace);
        assert_eq!(p.n_max, 40);
        assert_eq!(p.ev0, [1.0, 0.0, 0.0]);
        assert_eq!(p.rom_coordinates, RomCoordinates::Relative);
        assert_eq!(p.start_vector, StartVector::Data);
        assert_eq!(c.arith.backend, Backend::SoftFloat);
        assert_eq!(c.arith.format, Format::Bfloat16);
        assert_eq!(c.arith.rounding, Rounding::TowardZero);
        assert_eq!(c.arith.conditioning, Conditioning::IEEE);
        // Later sets win; kinds not named keep the thesis's values.
        assert_eq!(
            (c.latencies.add, c.latencies.abs, c.latencies.mul),
            (4, 2, 9)
        );
        assert_eq!(c.latencies.overrides, [("DIV4_1".to_string(), 20)]);
        // Nothing given: the thesis.
        assert_eq!(UnitArgs::default().config(None), Config::default());
    }

    /// The library's parser of options by name (the C ABI's and the Python package's)
    /// knows the same names as the command line and reads them to the same
    /// configuration.
    #[test]
    fn the_library_takes_the_same_options_as_the_command_line() {
        let mut lib: Vec<String> = normal_rtl::unit::OPTION_NAMES
            .iter()
            .map(|s| s.to_string())
            .collect();
        lib.sort();
        assert_eq!(longs(UnitArgs::augment_args(Command::new("one"))), lib);
        let pairs = [
            ("stop-rule", "absolute"),
            ("d-thr", "0.05"),
            ("sigma", "-0.017"),
            ("sigma-mode", "trace"),
            ("delta", "0.01"),
            ("n-max", "40"),
            ("constant-1", "0.11"),
            ("ev0", "1,0,0"),
            ("latency", "add=3,DIV4_1=20"),
            ("latency", "add=4,abs=2"),
            ("backend", "softfloat"),
            ("format", "bfloat16"),
            ("rounding", "toward-zero"),
            ("conditioning", "ieee"),
            ("rom-coordinates", "relative"),
            ("rom-scale", "5"),
            ("start-vector", "data"),
        ];
        let mut argv = vec!["x".to_string()];
        for (n, v) in pairs {
            argv.push(format!("--{n}"));
            argv.push(v.to_string());
        }
        argv.push("--rom-ports".into());
        let cli = One::try_parse_from(&argv).unwrap().unit.config(None);
        let lib =
            normal_rtl::unit::config_from_options(pairs.into_iter().chain([("rom_ports", "true")]))
                .unwrap();
        assert_eq!(lib, cli);
        assert!(cli.params.rom_ports && cli.params.rom_scale_log2 == Some(5));
    }

    #[test]
    fn latency_errors_name_the_bad_value() {
        let e = parse_latency("mul=9,div").unwrap_err();
        assert!(e.contains("\"div\"") && e.contains("NAME=CYCLES"), "{e}");
        let e = parse_latency("mul=x9").unwrap_err();
        assert!(e.contains("\"x9\""), "{e}");
        let e = parse_latency("mul=-1").unwrap_err();
        assert!(e.contains("\"-1\""), "{e}");
        assert!(parse_latency("=4").is_err());
        let e = One::try_parse_from(["x", "--latency", "sqrt=nine"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("nine") && e.contains("--latency"), "{e}");
    }

    #[test]
    fn grid_is_the_product_of_the_values() {
        let g = Grid::try_parse_from([
            "x",
            "--format",
            "binary32,bfloat16,binary16",
            "--latency",
            "mul=5",
            "--latency",
            "mul=9",
            "--sigma",
            "0.001",
        ])
        .unwrap();
        let pts = g.grid.points().unwrap();
        assert_eq!(pts.len(), 6);
        let mut seen: Vec<(Format, u32)> = pts
            .iter()
            .map(|p| {
                let c = p.args.config(None);
                assert_eq!(c.params.sigma, 0.001);
                (c.arith.format, c.latencies.mul)
            })
            .collect();
        seen.sort_by_key(|s| (s.0 as u8, s.1));
        seen.dedup();
        assert_eq!(seen.len(), 6);
        assert_eq!(pts[0].label, "format=binary32 latency=mul=5");
        assert_eq!(pts[5].label, "format=binary16 latency=mul=9");
        // No option: one point, the thesis.
        let none = Grid::try_parse_from(["x"]).unwrap().grid.points().unwrap();
        assert_eq!(none.len(), 1);
        assert_eq!(none[0].label, "default");
        assert_eq!(none[0].args.config(None), Config::default());
        let one = Grid::try_parse_from(["x", "--format", "bfloat16"]).unwrap();
        assert_eq!(one.grid.points().unwrap()[0].label, "format=bfloat16");
    }

    #[test]
    fn a_name_or_value_given_twice_is_refused() {
        // One set naming a kind or an instance twice would run only the last value.
        for set in ["div=16,div=20", "DIV4_1=3,mul=5,DIV4_1=4"] {
            let e = parse_latency(set).unwrap_err();
            assert!(e.contains("twice") && e.contains("repeat the flag"), "{e}");
            let e = One::try_parse_from(["x", "--latency", set])
                .unwrap_err()
                .to_string();
            assert!(e.contains("--latency"), "{e}");
        }
        let e = parse_latency("div=16,div=20").unwrap_err();
        assert!(e.contains("--latency div=16 --latency div=20"), "{e}");
        // A grid value given twice would run the same rows twice.
        for args in [
            &["x", "--format", "binary32,binary32"][..],
            &["x", "--sigma", "0.001", "--sigma", "0.001"],
            &["x", "--ev0", "1,1,1", "--ev0", "1,1,1"],
            &["x", "--latency", "mul=5", "--latency", "mul=5"],
        ] {
            let g = Grid::try_parse_from(args).unwrap();
            let e = g.grid.points().unwrap_err();
            assert!(e.contains(args[1]) && e.contains("twice"), "{args:?}: {e}");
        }
        // Different values are a grid.
        let g = Grid::try_parse_from(["x", "--latency", "div=16", "--latency", "div=20"]);
        assert_eq!(g.unwrap().grid.points().unwrap().len(), 2);
    }
}
