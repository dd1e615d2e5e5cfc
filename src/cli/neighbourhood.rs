//! `normal-rtl neighbourhood FILE`.

use std::path::PathBuf;

use super::CliError;
use super::options::{ModelKind, UnitArgs};
use normal_rtl::check::check;
use normal_rtl::unit::Hardware;

/// Options of `neighbourhood`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Text file: one "x y z" per line (spaces, tabs or commas; # comments); every nine
    /// points are one neighbourhood in ROM order (3 x row + column, centre at 4).
    pub file: PathBuf,
    /// Which model runs the unit.
    #[arg(long, value_enum, default_value = "untimed")]
    pub model: ModelKind,
    /// Print one JSON array.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub unit: UnitArgs,
}

pub fn run(a: Args) -> Result<(), CliError> {
    let hoods = normal_rtl::io::text::read_neighbourhoods(&a.file)?;
    let hw = Hardware::new(&a.unit.config(None))?;
    let bound = hw.latency().cycles(9, hw.config().params.n_max) + 1;
    let mut model = hw.untimed_model();
    let mut unit = hw.unit();
    let mut outs = Vec::with_capacity(hoods.len());
    for h in &hoods {
        let o = match a.model {
            ModelKind::Untimed => model.run(h),
            ModelKind::Cycle => {
                unit.load_points(h);
                unit.run(bound).map_err(|e| CliError::run(e.to_string()))?
            }
        };
        outs.push(o);
    }
    let checks: Vec<_> = hoods
        .iter()
        .zip(&outs)
        .map(|(h, o)| check(&hw, h, o))
        .collect();
    if a.json {
        let arr: Vec<_> = outs
            .iter()
            .zip(&checks)
            .map(|(o, c)| {
                let mut m = normal_rtl::report::output_json(o);
                m.extend(normal_rtl::report::check_json(c));
                serde_json::Value::Object(m)
            })
            .collect();
        super::print_json(&arr);
    } else {
        println!("{}", super::configuration_line(hw.config()));
        println!(
            "{:>4} {:>13} {:>13} {:>13} {:>2} {:>4} {:>15} {:>7}   {:>10} {:>10} {:>10} {:>9}",
            "#",
            "NX",
            "NY",
            "NZ",
            "k",
            "N",
            "status",
            "cycles",
            "ref NX",
            "ref NY",
            "ref NZ",
            "angle"
        );
        for (i, (o, c)) in outs.iter().zip(&checks).enumerate() {
            let n = o.normal();
            let r = match c.reference_normal {
                Some(r) => format!("{:>10.6} {:>10.6} {:>10.6}", r[0], r[1], r[2]),
                None => format!("{:>32}", "(no reference)"),
            };
            let angle = if c.angle_deg.is_nan() {
                String::new()
            } else {
                format!("{:.4}°", c.angle_deg)
            };
            println!(
                "{:>4} {:>13.6e} {:>13.6e} {:>13.6e} {:>2} {:>4} {:>15} {:>7}   {r} {angle:>9}",
                i,
                n[0],
                n[1],
                n[2],
                o.k,
                o.iterations,
                o.status.name(),
                o.cycles.total
            );
        }
    }
    for (i, c) in checks.iter().enumerate() {
        if let Some(w) = &c.warning {
            eprintln!("normal-rtl: warning: neighbourhood {i}: {w}");
        }
    }
    Ok(())
}
