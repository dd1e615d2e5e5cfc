//! Deterministic generators for tests, benchmarks and test vectors, from a seeded
//! SplitMix64: neighbourhoods (planes at any tilt and offset, noise, outliers and step
//! edges) here, edge-biased floating-point operands in [`operands`].

pub mod operands;

use crate::unit::Latencies;

/// Latencies unlike the thesis's in every kind (a subtractor faster than the adder,
/// one-cycle comparators, a divider past OP3_CNT's five bits) and one divider instance
/// slower than its kind: what tests run to show that nothing depends on the thesis's
/// numbers.
pub fn other_latencies() -> Latencies {
    Latencies {
        add: 3,
        sub: 1,
        mul: 5,
        div: 20,
        cmp: 1,
        sqrt: 12,
        abs: 2,
        overrides: vec![("DIV4_3".into(), 31)],
    }
}

/// SplitMix64: a tiny, well-mixed, seedable generator (Steele, Lea and Flood, 2014), so
/// that every figure built from random neighbourhoods can be reproduced from its seed.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// Stream `stream` of seed `seed`: the streams of one seed start far apart, so that
    /// each test of a suite draws its own numbers and one seed still reproduces them all.
    pub fn with_stream(seed: u64, stream: u64) -> Self {
        SplitMix64(seed ^ stream.wrapping_mul(0xA076_1D64_78BD_642F))
    }
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// The high 32 of the next 64 random bits.
    pub fn next_u32(&mut self) -> u32 {
        (self.next_u64() >> 32) as u32
    }
    /// Uniform in `0..n` (`n >= 1`), by multiplying rather than by a remainder.
    pub fn below(&mut self, n: u32) -> u32 {
        ((u64::from(self.next_u32()) * u64::from(n)) >> 32) as u32
    }
    /// Uniform in `0..n` for an index into `n` things (`n >= 1`).
    pub fn index(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    /// One of `v` (not empty), uniformly.
    pub fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.index(v.len())]
    }
    /// A fair coin: the top bit of the next 64.
    pub fn bit(&mut self) -> bool {
        self.next_u64() >> 63 != 0
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// A random unit vector (uniform on the sphere).
    pub fn direction(&mut self) -> [f64; 3] {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 && n <= 1.0 {
                return v.map(|c| c / n);
            }
        }
    }
}

/// The kinds of generated neighbourhoods.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// A 3 x 3 grid on a plane of random orientation, spacing 0.14..0.2 m (so all nine
    /// points pass d_THR = 0.3), centre within 10 m of the origin.
    Plane,
    /// [`Kind::Plane`] with Gaussian-like noise of 1..5 mm along every axis.
    NoisyPlane,
    /// A plane with one or two points pushed 0.5..2 m off it.
    Outlier,
    /// A grid whose rows on one side sit 0.3..1 m higher (a step edge).
    StepEdge,
}

impl Kind {
    /// Every kind.
    pub const ALL: [Kind; 4] = [Kind::Plane, Kind::NoisyPlane, Kind::Outlier, Kind::StepEdge];
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Plane => "plane",
            Kind::NoisyPlane => "noisy_plane",
            Kind::Outlier => "outlier",
            Kind::StepEdge => "step_edge",
        }
    }
}

/// A generated neighbourhood and the normal of the plane it was built on.
#[derive(Clone, Copy, Debug)]
pub struct Generated {
    /// Nine points in ROM order.
    pub points: [[f32; 3]; 9],
    /// The unit normal of the underlying plane.
    pub plane_normal: [f64; 3],
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / n)
}

/// One neighbourhood of `kind`.
pub fn neighbourhood(kind: Kind, rng: &mut SplitMix64) -> Generated {
    let n = rng.direction();
    let helper = if n[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = normalize(cross(n, helper));
    let v = cross(n, u);
    let s = rng.range(0.14, 0.2);
    let c = [
        rng.range(-10.0, 10.0),
        rng.range(-10.0, 10.0),
        rng.range(-10.0, 10.0),
    ];
    let noise = match kind {
        Kind::NoisyPlane => rng.range(0.001, 0.005),
        _ => 0.0,
    };
    let mut pts = [[0f64; 3]; 9];
    for (i, p) in pts.iter_mut().enumerate() {
        let (r, col) = ((i / 3) as f64 - 1.0, (i % 3) as f64 - 1.0);
        for a in 0..3 {
            // The sum of three uniforms approximates a Gaussian well enough here.
            let e = noise * (rng.range(-1.0, 1.0) + rng.range(-1.0, 1.0) + rng.range(-1.0, 1.0));
            p[a] = c[a] + s * (r * u[a] + col * v[a]) + e;
        }
    }
    match kind {
        Kind::Outlier => {
            let count = 1 + (rng.next_u64() % 2) as usize;
            for _ in 0..count {
                let i = (rng.next_u64() % 9) as usize;
                let d = rng.range(0.5, 2.0)
                    * if rng.next_u64().is_multiple_of(2) {
                        1.0
                    } else {
                        -1.0
                    };
                for a in 0..3 {
                    pts[i][a] += d * n[a];
                }
            }
        }
        Kind::StepEdge => {
            let h = rng.range(0.3, 1.0);
            let rows = 1 + (rng.next_u64() % 2) as usize;
            for p in pts.iter_mut().take(3 * rows) {
                for a in 0..3 {
                    p[a] += h * n[a];
                }
            }
        }
        _ => {}
    }
    Generated {
        points: pts.map(|p| p.map(|x| x as f32)),
        plane_normal: n,
    }
}

/// The neighbourhoods `normal-rtl bench` runs through every model: the 529 inner points of the thesis's 25 x 25
/// surface (3.4), then 250 generated neighbourhoods of each kind (seed 1).
pub fn bench_workload() -> Vec<[[f32; 3]; 9]> {
    let s = crate::thesis::surface();
    let mut hoods = Vec::new();
    for i in 1..24 {
        for j in 1..24 {
            hoods.push(crate::thesis::neighbourhood(&s, 25, i, j));
        }
    }
    let mut rng = SplitMix64(1);
    for n in 0..1000 {
        hoods.push(neighbourhood(Kind::ALL[n % 4], &mut rng).points);
    }
    hoods
}
