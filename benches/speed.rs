//! Wall-clock speed of the models on the same inputs: the cycle-accurate model (simulated
//! cycles per second), the untimed model on each arithmetic backend and the nalgebra f64
//! reference (normals per second), on the 25 x 25 surface (thesis 3.4) and on the
//! 640 x 480 frame `capture0001.pcd`, and the whole frame on one and two threads.

use std::path::Path;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use normal_rtl::arith::Backend;
use normal_rtl::cloud::{CloudOptions, Model, Neighbourhoods, estimate_normals};
use normal_rtl::io::cloud::{Cloud, ReadOptions, read_cloud};
use normal_rtl::reference::reference_normal;
use normal_rtl::unit::{Config, Hardware};

const FRAME: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/capture0001.pcd");

fn hardware(backend: Backend) -> Hardware {
    let mut c = Config::default();
    c.arith.backend = backend;
    Hardware::new(&c).unwrap()
}

fn surface() -> Vec<[[f32; 3]; 9]> {
    let s = normal_rtl::thesis::surface();
    (1..24)
        .flat_map(|i| (1..24).map(move |j| (i, j)))
        .map(|(i, j)| normal_rtl::thesis::neighbourhood(&s, 25, i, j))
        .collect()
}

fn frame() -> Option<Cloud> {
    let p = Path::new(FRAME);
    if !p.exists() {
        eprintln!("{FRAME} not found: frame benchmarks skipped");
        return None;
    }
    Some(read_cloud(p, &ReadOptions::default()).expect("the frame reads"))
}

/// Every `step`-th neighbourhood of the frame that the unit runs on.
fn frame_hoods(cloud: &Cloud, step: usize) -> Vec<[[f32; 3]; 9]> {
    let n = Neighbourhoods::new(cloud);
    (0..cloud.points.len())
        .step_by(step)
        .filter_map(|i| n.get(i).ok())
        .collect()
}

fn models(c: &mut Criterion, name: &str, hoods: &[[[f32; 3]; 9]]) {
    let native = hardware(Backend::Native);
    let soft = hardware(Backend::SoftFloat);
    let cycles: u64 = {
        let mut m = native.untimed_model();
        hoods.iter().map(|h| m.run(h).cycles.total).sum()
    };
    let bound = 2 * native.latency().cycles(9, 256);
    let mut g = c.benchmark_group(format!("speed/{name}"));
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    g.throughput(Throughput::Elements(cycles));
    for (bname, hw) in [
        ("cycle model native", &native),
        ("cycle model softfloat", &soft),
    ] {
        let mut u = hw.unit();
        g.bench_function(BenchmarkId::new(bname, "cycles"), |b| {
            b.iter(|| {
                for h in hoods {
                    u.load_points(h);
                    std::hint::black_box(u.run(bound).unwrap());
                }
            })
        });
    }
    g.throughput(Throughput::Elements(hoods.len() as u64));
    for (bname, hw) in [("untimed native", &native), ("untimed softfloat", &soft)] {
        let mut m = hw.untimed_model();
        let mut out = m.run_batch(hoods);
        g.bench_function(BenchmarkId::new(bname, "normals"), |b| {
            b.iter(|| {
                m.run_batch_into(hoods, &mut out);
                std::hint::black_box(&out);
            })
        });
    }
    // The same model one neighbourhood at a time (`run`), for the lanes' share.
    let mut m = native.untimed_model();
    g.bench_function(
        BenchmarkId::new("untimed native one at a time", "normals"),
        |b| {
            b.iter(|| {
                for h in hoods {
                    std::hint::black_box(m.run(h));
                }
            })
        },
    );
    let d_thr = native.config().params.d_thr;
    g.bench_function(BenchmarkId::new("nalgebra f64 reference", "normals"), |b| {
        b.iter(|| {
            for h in hoods {
                let p: [[f64; 3]; 9] = h.map(|q| q.map(f64::from));
                std::hint::black_box(reference_normal(&p, Some(d_thr)));
            }
        })
    });
    g.finish();
}

fn speed(c: &mut Criterion) {
    models(c, "surface 529", &surface());
    let Some(cloud) = frame() else { return };
    // Every 100th point, spread over the whole image (its neighbourhoods iterate about
    // six times longer than the surface's, so the cycle model takes a second a pass).
    models(c, "frame every 100th", &frame_hoods(&cloud, 100));
    let hw = hardware(Backend::Native);
    let mut g = c.benchmark_group("speed/frame whole, untimed native");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(8));
    g.throughput(Throughput::Elements(cloud.points.len() as u64));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        for no_reference in [false, true] {
            let opts = CloudOptions {
                model: Model::Untimed,
                orient: None,
                no_reference,
            };
            let what = if no_reference {
                "unit alone"
            } else {
                "with f64 reference"
            };
            g.bench_function(BenchmarkId::new(what, format!("{threads} threads")), |b| {
                b.iter(|| pool.install(|| estimate_normals(&hw, &cloud, &opts, &|_| {}).unwrap()))
            });
        }
    }
    g.finish();
    stream(c, &cloud);
}

/// The streaming unit on the whole real frame (`--sigma-mode trace --sigma -0.017
/// --d-thr 0.05`), its fast and clocked models beside the untimed model's
/// `cloud --model untimed --no-reference`, on 2 threads (the target: the fast model within
/// twice the untimed model's time, the clocked model within 10 s).
fn stream(c: &mut Criterion, cloud: &normal_rtl::io::cloud::Cloud) {
    use normal_rtl::stream::{Drive, Frame, Stream, StreamParams, StreamUnit, run_fast};
    let mut config = normal_rtl::unit::Config::default();
    config.params.sigma_mode = normal_rtl::unit::SigmaMode::Trace;
    config.params.sigma = -0.017;
    config.params.d_thr = 0.05;
    let hw = normal_rtl::unit::Hardware::new(&config).unwrap();
    let s = Stream::new(&hw, &StreamParams::for_frame(cloud.width, cloud.height)).unwrap();
    let frame = Frame {
        width: cloud.width,
        height: cloud.height,
        points: cloud.points.clone(),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let mut g = c.benchmark_group("speed/stream frame, 2 threads");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(8));
    g.throughput(Throughput::Elements(cloud.points.len() as u64));
    let opts = CloudOptions {
        model: Model::Untimed,
        orient: None,
        no_reference: true,
    };
    g.bench_function("untimed model (cloud --no-reference)", |b| {
        b.iter(|| pool.install(|| estimate_normals(&hw, cloud, &opts, &|_| {}).unwrap()))
    });
    g.bench_function("stream, fast model", |b| {
        b.iter(|| pool.install(|| run_fast(&s, &frame, &mut Drive::full())))
    });
    g.measurement_time(Duration::from_secs(30));
    g.bench_function("stream, clocked model", |b| {
        b.iter(|| StreamUnit::run_frame(&s, &frame, &mut Drive::full()))
    });
    g.finish();
}

criterion_group!(benches, speed);
criterion_main!(benches);
