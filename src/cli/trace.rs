//! `normal-rtl trace`: a VCD waveform of one neighbourhood's run on the cycle-accurate unit.

use std::path::PathBuf;

use clap::ValueEnum;

use super::CliError;
use super::options::UnitArgs;
use normal_rtl::thesis;
use normal_rtl::unit::Hardware;

/// A test neighbourhood of thesis 5.2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RegionArg {
    /// Region 1, clear blue (5.2.1).
    #[value(name = "1")]
    R1,
    /// Region 2, dark green, with z = 0.5 as its table prints (5.2.2).
    #[value(name = "2")]
    R2,
    /// Region 2, dark green, with z = 0 as its text says (5.2.2).
    #[value(name = "2t")]
    R2t,
    /// Region 3, clear green (5.2.3).
    #[value(name = "3")]
    R3,
    /// Region 4, purple (5.2.4).
    #[value(name = "4")]
    R4,
}

impl RegionArg {
    /// Index into [`thesis::regions`].
    fn index(self) -> usize {
        match self {
            RegionArg::R1 => 0,
            RegionArg::R2 => 1,
            RegionArg::R2t => 2,
            RegionArg::R3 => 3,
            RegionArg::R4 => 4,
        }
    }
}

/// Options of `trace`.
#[derive(clap::Args, Debug)]
#[command(group(clap::ArgGroup::new("source").required(true).args(["region", "input"])))]
pub struct Args {
    /// A thesis test neighbourhood (5.2): 1, 2 (z as printed), 2t (z = 0 as the text
    /// says), 3 or 4.
    #[arg(long, value_enum)]
    pub region: Option<RegionArg>,
    /// A neighbourhood text file (nine "x y z" lines per neighbourhood, ROM order:
    /// 3 x row + column, centre at 4).
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// Which neighbourhood of the file, from 0.
    #[arg(long, default_value_t = 0, requires = "input")]
    pub index: usize,
    /// The VCD file to write.
    #[arg(long)]
    pub vcd: PathBuf,
    /// Print the result as one JSON object (with the f64 reference and the angle).
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub unit: UnitArgs,
}

pub fn run(a: Args) -> Result<(), CliError> {
    let (label, points) = match (&a.region, &a.input) {
        (Some(r), _) => {
            let reg = thesis::regions()[r.index()];
            (format!("region {} ({})", reg.id, reg.section), reg.points)
        }
        (None, Some(path)) => {
            let hoods = normal_rtl::io::text::read_neighbourhoods(path)?;
            let h = hoods.get(a.index).ok_or_else(|| {
                CliError::input(format!(
                    "{}: no neighbourhood {} (the file has {}, numbered from 0)",
                    path.display(),
                    a.index,
                    hoods.len()
                ))
            })?;
            (
                format!("neighbourhood {} of {}", a.index, path.display()),
                *h,
            )
        }
        (None, None) => return Err(CliError::input("give --region or --input")),
    };
    let hw = Hardware::new(&a.unit.config(None))?;
    // The waveform is built in memory and renamed into place, so a failed run leaves no
    // partial VCD behind.
    let (out, vcd) = normal_rtl::trace::trace_neighbourhood(&hw, &points, Vec::new())
        .map_err(|e| CliError::run(format!("{}: {e}", a.vcd.display())))?;
    normal_rtl::io::cloud::write_atomically(&a.vcd, &vcd)
        .map_err(|e| CliError::run(e.to_string()))?;
    let bytes = vcd.len();
    let c = normal_rtl::check::check(&hw, &points, &out);
    if a.json {
        let mut m = normal_rtl::report::output_json(&out);
        m.extend(normal_rtl::report::check_json(&c));
        m.insert("source".into(), serde_json::json!(label));
        m.insert("vcd".into(), serde_json::json!(a.vcd.display().to_string()));
        m.insert("vcd_bytes".into(), serde_json::json!(bytes));
        super::print_json(&m);
    } else {
        let n = out.normal();
        println!("{}", super::configuration_line(hw.config()));
        println!(
            "{label}: {} cycles ({} ns), k = {}, N = {}, status {}, normal ({:e}, {:e}, {:e})",
            out.cycles.total,
            out.cycles.total * normal_rtl::trace::CLOCK_PERIOD_NS,
            out.k,
            out.iterations,
            out.status.name(),
            n[0],
            n[1],
            n[2]
        );
        match (&c.reference, c.reference_normal) {
            (Some(r), Some(rn)) => println!(
                "f64 reference: normal ({:.6}, {:.6}, {:.6}), k = {}, lambda2 / lambda3 = {:.3e} \
                 ({}), {}",
                rn[0],
                rn[1],
                rn[2],
                r.k,
                r.eigen_ratio(),
                if c.well_posed {
                    "well posed"
                } else {
                    "not well posed"
                },
                if c.angle_deg.is_nan() {
                    "no angle (the unit gave no normal)".to_string()
                } else {
                    format!("{:.4} degrees from the unit's normal", c.angle_deg)
                }
            ),
            _ => println!("f64 reference: none (six or fewer points inside d_THR)"),
        }
        println!("wrote {} ({bytes} bytes)", a.vcd.display());
    }
    if let Some(w) = &c.warning {
        eprintln!("normal-rtl: warning: {label}: {w}");
    }
    Ok(())
}
