//! The unit's options by the names the command line gives them (`--format binary16`,
//! `--latency add=3,DIV4_1=20`, `--rom-ports`), as text: the configuration of the C ABI
//! and of the Python package, which take the same names as the CLI. The binary's parser
//! is checked against [`OPTION_NAMES`] and this one (src/cli/options.rs).

use super::*;
use crate::arith::{Backend, Conditioning, Format, Rounding};

/// Every option's long name, as the command line spells it (`explore`'s grid has the same).
pub const OPTION_NAMES: [&str; 17] = [
    "stop-rule",
    "d-thr",
    "sigma",
    "sigma-mode",
    "delta",
    "n-max",
    "constant-1",
    "ev0",
    "latency",
    "backend",
    "format",
    "rounding",
    "conditioning",
    "rom-coordinates",
    "rom-scale",
    "start-vector",
    "rom-ports",
];

/// Parses `NAME=CYCLES[,NAME=CYCLES...]` (`--latency`): kind or instance names with
/// their cycles, in order. A name given twice is refused.
pub fn parse_latency(s: &str) -> Result<Vec<(String, u32)>, String> {
    let mut set: Vec<(String, u32)> = Vec::new();
    for part in s.split(',') {
        let part = part.trim();
        let Some((name, cycles)) = part.split_once('=') else {
            return Err(format!(
                "{part:?} is not NAME=CYCLES (a kind, {}, or an IP core instance such as \
                 DIV4_1)",
                crate::ip::LATENCY_NAMES.join(", ")
            ));
        };
        let name = name.trim();
        if name.is_empty() {
            return Err(format!("{part:?} names no kind or instance"));
        }
        let cycles: u32 = cycles
            .trim()
            .parse()
            .map_err(|_| format!("{part:?}: {:?} is not a whole number of cycles", cycles))?;
        if let Some((_, first)) = set.iter().find(|(n, _)| n == name) {
            return Err(format!(
                "{s:?} names {name} twice ({name}={first} and {name}={cycles}): one --latency \
                 set is one configuration; for a grid of explore, repeat the flag: \
                 --latency {name}={first} --latency {name}={cycles}"
            ));
        }
        set.push((name.to_string(), cycles));
    }
    Ok(set)
}

/// Applies a latency set: a kind name sets that kind's latency, any other name is an IP
/// core instance's override (checked by [`Hardware::new`]).
pub fn apply_latency(set: &[(String, u32)], c: &mut Config) {
    let l = &mut c.latencies;
    for (name, v) in set {
        let v = *v;
        match name.as_str() {
            "add" => l.add = v,
            "sub" => l.sub = v,
            "mul" => l.mul = v,
            "div" => l.div = v,
            "cmp" => l.cmp = v,
            "sqrt" => l.sqrt = v,
            "abs" => l.abs = v,
            _ => l.overrides.push((name.clone(), v)),
        }
    }
}

/// Parses `X,Y,Z` (`--ev0`).
pub fn parse_vec3(s: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("{s:?} is not three numbers X,Y,Z"))?;
    match v[..] {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok([x, y, z]),
        _ => Err(format!("{s:?} is not three finite numbers X,Y,Z")),
    }
}

/// The value of `name` among `choices`, by the name each gives itself.
fn choice<T: Copy>(
    option: &str,
    value: &str,
    choices: &[T],
    name: impl Fn(T) -> &'static str,
) -> Result<T, String> {
    choices
        .iter()
        .copied()
        .find(|&c| name(c) == value)
        .ok_or_else(|| {
            let all: Vec<&str> = choices.iter().map(|&c| name(c)).collect();
            format!("--{option}: {value:?} is not one of {}", all.join(", "))
        })
}

fn number<T: std::str::FromStr>(option: &str, value: &str, what: &str) -> Result<T, String> {
    value
        .trim()
        .parse()
        .map_err(|_| format!("--{option}: {value:?} is not {what}"))
}

/// The configuration that options given by name and value describe, the default for
/// every option not given. Names are the command line's long names ([`OPTION_NAMES`]),
/// with `_` accepted for `-` (Python's keyword arguments); `latency` may be given more
/// than once, later values winning; `rom-ports` takes `true` or `false`. An unknown name
/// is refused with the nearest ones, a bad value with what the option takes.
///
/// ```
/// use normal_rtl::unit::{config_from_options, Format};
/// let c = config_from_options([("format", "binary16"), ("n_max", "64"), ("latency", "add=3")]).unwrap();
/// assert_eq!((c.arith.format, c.params.n_max, c.latencies.add), (Format::Binary16, 64, 3));
/// let e = config_from_options([("n-maks", "64")]).unwrap_err();
/// assert_eq!(e.to_string(), "no option named n-maks (nearest: n-max)");
/// ```
pub fn config_from_options<'a>(
    options: impl IntoIterator<Item = (&'a str, &'a str)>,
) -> Result<Config, ConfigError> {
    let mut c = Config::default();
    for (name, value) in options {
        let option = name.replace('_', "-");
        set_option(&mut c, &option, value).map_err(ConfigError)?;
    }
    Ok(c)
}

fn set_option(c: &mut Config, option: &str, value: &str) -> Result<(), String> {
    let p = &mut c.params;
    let f = |what| number::<f64>(option, value, what);
    match option {
        "stop-rule" => {
            p.stop_rule = choice(
                option,
                value,
                &[StopRule::Relative, StopRule::Absolute],
                StopRule::name,
            )?
        }
        "d-thr" => p.d_thr = f("a distance in metres")?,
        "sigma" => p.sigma = f("a number")?,
        "sigma-mode" => {
            p.sigma_mode = choice(
                option,
                value,
                &[SigmaMode::Fixed, SigmaMode::Trace],
                SigmaMode::name,
            )?
        }
        "delta" => p.delta = f("a number")?,
        "n-max" => p.n_max = number(option, value, "a whole number 1..=256")?,
        "constant-1" | "inv9" => p.inv9 = f("a number")?,
        "ev0" => p.ev0 = parse_vec3(value).map_err(|e| format!("--ev0: {e}"))?,
        "latency" => {
            let set = parse_latency(value).map_err(|e| format!("--latency: {e}"))?;
            apply_latency(&set, c);
        }
        "backend" => {
            c.arith.backend = choice(
                option,
                value,
                &[Backend::Native, Backend::SoftFloat],
                Backend::name,
            )?
        }
        "format" => {
            c.arith.format = choice(
                option,
                value,
                &[Format::Binary32, Format::Binary16, Format::Bfloat16],
                Format::name,
            )?
        }
        "rounding" => c.arith.rounding = choice(option, value, &Rounding::ALL, Rounding::name)?,
        "conditioning" => {
            c.arith.conditioning = match value {
                "intel" => Conditioning::INTEL,
                "ieee" => Conditioning::IEEE,
                _ => {
                    return Err(format!(
                        "--conditioning: {value:?} is not one of intel, ieee"
                    ));
                }
            }
        }
        "rom-coordinates" => {
            p.rom_coordinates = choice(
                option,
                value,
                &[RomCoordinates::Absolute, RomCoordinates::Relative],
                RomCoordinates::name,
            )?
        }
        "rom-scale" => p.rom_scale_log2 = Some(number(option, value, "a whole number")?),
        "start-vector" => {
            p.start_vector = choice(
                option,
                value,
                &[StartVector::Fixed, StartVector::Data],
                StartVector::name,
            )?
        }
        "rom-ports" => {
            p.rom_ports = match value.to_ascii_lowercase().as_str() {
                "true" | "1" | "yes" => true,
                "false" | "0" | "no" => false,
                _ => return Err(format!("--rom-ports: {value:?} is not true or false")),
            }
        }
        _ => {
            let hint = names::nearest_hint(OPTION_NAMES.iter().copied(), option);
            return Err(format!("no option named {option}{hint}"));
        }
    }
    Ok(())
}
