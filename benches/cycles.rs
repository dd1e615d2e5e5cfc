//! Simulated clock cycles as a criterion measurement: the unit's latency for the thesis's
//! test regions (5.2), the 25 x 25 surface (3.4) and generated neighbourhoods, in total
//! and per phase.
//!
//! The counts come from the untimed model, which counts the cycle-accurate model's
//! cycles exactly (tests/unit_models.rs asserts it). Every sample of one benchmark is the
//! same number, so plots are off and the change detection only flags a change of the
//! count itself.

use std::time::Duration;

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{
    BenchmarkId, Criterion, SamplingMode, Throughput, criterion_group, criterion_main,
};
use normal_rtl::generate::{Kind, SplitMix64, neighbourhood};
use normal_rtl::unit::Phase;
use normal_rtl::unit::{Config, Hardware, Output};

/// Clock cycles of the unit, as a criterion value.
struct SimulatedCycles;

struct CyclesFormatter;

impl ValueFormatter for CyclesFormatter {
    fn scale_values(&self, _typical: f64, _values: &mut [f64]) -> &'static str {
        "cycles"
    }
    fn scale_throughputs(&self, _typical: f64, t: &Throughput, values: &mut [f64]) -> &'static str {
        // Cycles per neighbourhood.
        let n = match t {
            Throughput::Elements(n) | Throughput::ElementsAndBytes { elements: n, .. } => *n,
            Throughput::Bytes(n) | Throughput::BytesDecimal(n) | Throughput::Bits(n) => *n,
        };
        for v in values.iter_mut() {
            *v /= n.max(1) as f64;
        }
        "cycles/neighbourhood"
    }
    fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
        "cycles"
    }
}

impl Measurement for SimulatedCycles {
    type Intermediate = ();
    type Value = u64;
    fn start(&self) {}
    fn end(&self, _: ()) -> u64 {
        // Only `iter_custom` is used: its routine returns the cycles.
        0
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, v: &u64) -> f64 {
        *v as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &CyclesFormatter
    }
}

/// What one benchmark counts: all cycles, or one phase's.
fn count(o: &Output, phase: Option<Phase>) -> u64 {
    phase.map_or(o.cycles.total, |p| o.cycles.phase(p))
}

fn bench_set(
    c: &mut Criterion<SimulatedCycles>,
    group: &str,
    hw: &Hardware,
    sets: &[(String, Vec<[[f32; 3]; 9]>)],
) {
    let mut g = c.benchmark_group(group);
    g.sampling_mode(SamplingMode::Flat)
        .sample_size(10)
        .warm_up_time(Duration::from_millis(20))
        .measurement_time(Duration::from_millis(100));
    for (name, hoods) in sets {
        g.throughput(Throughput::Elements(hoods.len() as u64));
        for phase in std::iter::once(None).chain(Phase::ALL.map(Some)) {
            let pname = phase.map_or("total", |p| p.name());
            let mut m = hw.untimed_model();
            g.bench_with_input(BenchmarkId::new(name.as_str(), pname), hoods, |b, hoods| {
                b.iter_custom(|iters| {
                    let mut c = 0;
                    for _ in 0..iters {
                        for h in hoods {
                            c += count(&m.run(h), phase);
                        }
                    }
                    c
                })
            });
        }
    }
    g.finish();
}

fn cycles(c: &mut Criterion<SimulatedCycles>) {
    let hw = Hardware::new(&Config::default()).unwrap();
    let regions: Vec<(String, Vec<[[f32; 3]; 9]>)> = normal_rtl::thesis::regions()
        .into_iter()
        .map(|r| (format!("region {}", r.id), vec![r.points]))
        .collect();
    bench_set(c, "cycles/thesis regions", &hw, &regions);
    let s = normal_rtl::thesis::surface();
    let surface: Vec<[[f32; 3]; 9]> = (1..24)
        .flat_map(|i| (1..24).map(move |j| (i, j)))
        .map(|(i, j)| normal_rtl::thesis::neighbourhood(&s, 25, i, j))
        .collect();
    bench_set(
        c,
        "cycles/surface",
        &hw,
        &[("25x25 inner 529".into(), surface)],
    );
    let mut rng = SplitMix64(1);
    let kinds: Vec<(String, Vec<[[f32; 3]; 9]>)> = Kind::ALL
        .iter()
        .map(|&k| {
            let hoods = (0..200)
                .map(|_| neighbourhood(k, &mut rng).points)
                .collect();
            (k.name().to_string(), hoods)
        })
        .collect();
    bench_set(c, "cycles/generated", &hw, &kinds);
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .with_measurement(SimulatedCycles)
        .without_plots()
        // Identical samples: only a different count is a change.
        .noise_threshold(0.0)
        .significance_level(0.01);
    targets = cycles
}
criterion_main!(benches);
