//! `normal-rtl thesis`: the four test regions of thesis 5.2 (region 2 two ways: five
//! neighbourhoods), the model under both stop rules, and the f64 reference, side by side.

use serde_json::{Value, json};

use super::options::UnitArgs;
use super::{CliError, options::StopRuleArg};
use normal_rtl::reference::{angle_deg, reference_normal};
use normal_rtl::thesis::{self, Region};
use normal_rtl::unit::{Hardware, Output, Status, StopRule};

/// Options of `thesis`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Print one JSON array (one object per region) under this rule (default relative).
    #[arg(long)]
    pub json: bool,
    /// Also run the 529 inner points of the reconstructed 25 x 25 surface and draw which
    /// neighbourhoods give a normal.
    #[arg(long)]
    pub surface: bool,
    /// Print the controller's state table and exit: `--states` or `--states markdown` the
    /// Markdown table with each state's cost, `--states dot` the state diagrams of NE1 and
    /// NORM_COMPUTATION as Graphviz DOT (render with `dot -Tsvg`), as this configuration
    /// builds them.
    #[arg(long, value_enum, num_args = 0..=1, default_missing_value = "markdown", value_name = "FORM")]
    pub states: Option<StatesFormat>,
    #[command(flatten)]
    pub unit: UnitArgs,
}

/// The forms `--states` prints.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatesFormat {
    /// The state table as Markdown (docs/states.md).
    Markdown,
    /// Graphviz DOT: one digraph for NE1, one for NORM_COMPUTATION.
    Dot,
}

fn to64(p: &[[f32; 3]; 9]) -> Vec<[f64; 3]> {
    p.iter().map(|q| q.map(|v| v as f64)).collect()
}

pub fn run(a: Args) -> Result<(), CliError> {
    if let Some(form) = a.states {
        let hw = Hardware::new(&a.unit.config(None))?;
        match form {
            StatesFormat::Markdown => print!("{}", normal_rtl::unit::state_table_markdown(&hw)),
            StatesFormat::Dot => {
                for (_, dot) in normal_rtl::unit::state_diagrams_dot(&hw) {
                    print!("{dot}");
                }
            }
        }
        return Ok(());
    }
    let regions = thesis::regions();
    let rules: Vec<StopRule> = match a.unit.stop_rule {
        Some(StopRuleArg::Relative) => vec![StopRule::Relative],
        Some(StopRuleArg::Absolute) => vec![StopRule::Absolute],
        None if a.json => vec![StopRule::Relative],
        None => vec![StopRule::Relative, StopRule::Absolute],
    };
    let hws: Vec<Hardware> = rules
        .iter()
        .map(|&r| Hardware::new(&a.unit.config(Some(r))))
        .collect::<Result<_, _>>()?;
    let d_thr = hws[0].config().params.d_thr;
    let results: Vec<Vec<Output>> = regions
        .iter()
        .map(|r| hws.iter().map(|hw| hw.untimed(&r.points)).collect())
        .collect();
    if a.json {
        let arr: Vec<Value> = regions
            .iter()
            .zip(&results)
            .map(|(r, o)| {
                let mut m = normal_rtl::report::output_json(&o[0]);
                m.insert("region".into(), json!(r.id));
                m.insert("section".into(), json!(r.section));
                m.insert("published".into(), json!(r.published));
                m.insert("stop_rule".into(), json!(rules[0].name()));
                Value::Object(m)
            })
            .collect();
        super::print_json(&arr);
        return Ok(());
    }
    println!(
        "Thesis 5.2 test neighbourhoods ({} unit, d_THR = {d_thr}, sigma = {}, delta = {})",
        hws[0].config().arith.format.name(),
        hws[0].config().params.sigma,
        hws[0].config().params.delta
    );
    // Both stop rules run unless one is given: the line names the options besides.
    println!("{}", super::configuration_line(&a.unit.config(None)));
    println!();
    for (r, outs) in regions.iter().zip(&results) {
        print_region(r, &rules, outs, d_thr);
    }
    let l = hws[0].latency();
    println!(
        "Latency (state table, k = 9): L(N) = {} + {} N cycles; centroid registered after {} cycles (thesis 5.3: 104; total \"more than 925\").",
        l.l0(9),
        l.iteration,
        l.centroid
    );
    if a.surface {
        println!();
        print_surface(&hws[0]);
    }
    Ok(())
}

fn fmt3(v: [f64; 3]) -> String {
    format!("({:>11.4e}, {:>11.4e}, {:>8.5})", v[0], v[1], v[2])
}

fn print_region(r: &Region, rules: &[StopRule], outs: &[Output], d_thr: f64) {
    println!("Region {} (thesis {})", r.id, r.section);
    println!("  {:<22} {}", "published", fmt3(r.published));
    for (rule, o) in rules.iter().zip(outs) {
        let n = o.normal().map(|v| v as f64);
        println!(
            "  {:<22} {}  k={} N={} {} {} cycles",
            format!("model, {} rule", rule.name()),
            fmt3(n),
            o.k,
            o.iterations,
            o.status.name(),
            o.cycles.total
        );
    }
    match reference_normal(&to64(&r.points), Some(d_thr)) {
        Some(rf) => {
            let m = outs[0].normal().map(|v| v as f64);
            println!(
                "  {:<22} {}  k={}  (model {:.2e} deg from it)",
                "f64 reference",
                fmt3(rf.normal),
                rf.k,
                angle_deg(m, rf.normal)
            );
        }
        None => println!(
            "  {:<22} none (six or fewer points inside d_THR)",
            "f64 reference"
        ),
    }
    println!();
}

fn print_surface(hw: &Hardware) {
    let s = thesis::surface();
    let n = thesis::SIZE;
    let mut model = hw.untimed_model();
    let mut counts = [0usize; Status::ALL.len()];
    println!(
        "25 x 25 surface (thesis 3.4, reconstructed): inner points, '+' normal, '.' six or fewer points inside d_THR"
    );
    for i in 1..n - 1 {
        let mut line = String::from("  ");
        for j in 1..n - 1 {
            let o = model.run(&thesis::neighbourhood(&s, n, i, j));
            counts[Status::ALL.iter().position(|&x| x == o.status).unwrap_or(0)] += 1;
            line.push(match o.status {
                Status::Ok => '+',
                Status::TooFewPoints => '.',
                Status::NotConverged => '?',
                Status::NonFinite => '!',
                Status::Singular => 's',
            });
        }
        println!("{line}");
    }
    let total: usize = counts.iter().sum();
    print!("  {total} inner points:");
    for (s, c) in Status::ALL.iter().zip(counts) {
        print!(" {} {c}", s.name());
    }
    println!();
}
