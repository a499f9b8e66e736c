//! Host cost of one step per bead: the swirl plate at
//! constant coverage (`R / d = 23 sqrt(N / 375)`, the paper's Fig. 1 plate
//! for N = 375) for N = 185, 375 and 1000 background beads, in `f32`, `f64`
//! and (with `--features fixed`) each fixed-point format, the beads given
//! random velocities of up to the plate speed and stepped 2000 times first
//! (a plate full of collisions). Measured in CPU time of the benchmark thread (not wall
//! time), so that other jobs on a shared machine distort it less. Criterion
//! reports the throughput in bead-steps per second; ns per bead-step is its
//! inverse.
//!
//! `cargo bench -p swirl-kernel --features fixed --bench step`

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use rand_core::Rng;
use std::hint::black_box;
use std::time::Duration;
use swirl_kernel::golden::SplitMix64;
use swirl_kernel::{Bead, Params, Scalar, World, scenes};

/// The plate for `n` beads, physical units (cm): the Fig. 1 plate
/// ([`scenes::SWIRL375`]) grown at its coverage.
fn params(n: usize) -> Params {
    let fig1 = scenes::SWIRL375;
    Params {
        plate_radius: fig1.params.plate_radius * (n as f64 / fig1.beads as f64).sqrt(),
        ..fig1.params
    }
}

/// CPU time consumed by the calling thread, in ns.
struct ThreadCpu;

fn thread_cpu_ns() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid, writable timespec; the clock id is a constant.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    assert_eq!(rc, 0, "clock_gettime");
    t.tv_sec as f64 * 1e9 + t.tv_nsec as f64
}

impl Measurement for ThreadCpu {
    type Intermediate = f64;
    type Value = f64;
    fn start(&self) -> f64 {
        thread_cpu_ns()
    }
    fn end(&self, start: f64) -> f64 {
        thread_cpu_ns() - start
    }
    fn add(&self, a: &f64, b: &f64) -> f64 {
        a + b
    }
    fn zero(&self) -> f64 {
        0.0
    }
    fn to_f64(&self, v: &f64) -> f64 {
        *v
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &CpuFormatter
    }
}

/// Shows CPU times in µs and throughputs in millions of elements (bead-steps)
/// per CPU second.
struct CpuFormatter;

impl ValueFormatter for CpuFormatter {
    fn scale_values(&self, _typical: f64, values: &mut [f64]) -> &'static str {
        for v in values.iter_mut() {
            *v /= 1e3;
        }
        "µs (cpu)"
    }
    fn scale_throughputs(&self, _typical: f64, t: &Throughput, values: &mut [f64]) -> &'static str {
        let n = match *t {
            Throughput::Elements(n) | Throughput::Bytes(n) | Throughput::BytesDecimal(n) => n,
            _ => 1,
        };
        for v in values.iter_mut() {
            *v = n as f64 * 1e3 / *v;
        }
        "Melem/s (cpu)"
    }
    fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
        "ns (cpu)"
    }
}

/// `N` beads on the lattice of `World::place`, each given a random velocity
/// of up to the plate speed `A w` per component, so that the plate is full
/// of collisions (like the golden scene), then 2000 steps.
fn busy_world<S: Scalar, const N: usize>() -> World<S, N> {
    let p = params(N);
    let mut rng = SplitMix64::new(N as u64);
    let placed = World::<f64, N>::place(&p, N, &[], &mut rng).expect("placement");
    let speed = p.amplitude * p.omega;
    let mut world = World::<S, N>::new(&p).expect("params");
    for b in (0..placed.len()).filter_map(|i| placed.bead(i)) {
        let mut r = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
        let (vx, vy) = (r() * speed, r() * speed);
        world
            .add_bead(Bead::background(b.position[0], b.position[1]).moving(vx, vy))
            .expect("bead");
    }
    world.run(2000).expect("settling");
    world
}

fn bench_scalar<S: Scalar, const N: usize>(c: &mut Criterion<ThreadCpu>) {
    let mut world = busy_world::<S, N>();
    let mut group = c.benchmark_group(format!("step/{}", S::NAME));
    group
        .throughput(Throughput::Elements(N as u64))
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    group.bench_function(BenchmarkId::from_parameter(N), |b| {
        b.iter(|| black_box(&mut world).step().expect("step"))
    });
    group.finish();
}

fn step(c: &mut Criterion<ThreadCpu>) {
    bench_scalar::<f32, 185>(c);
    bench_scalar::<f32, 375>(c);
    bench_scalar::<f32, 1000>(c);
    bench_scalar::<f64, 185>(c);
    bench_scalar::<f64, 375>(c);
    bench_scalar::<f64, 1000>(c);
    #[cfg(feature = "fixed")]
    {
        use swirl_kernel::{Q16_48, Q32_32};
        bench_scalar::<Q16_48, 185>(c);
        bench_scalar::<Q16_48, 375>(c);
        bench_scalar::<Q16_48, 1000>(c);
        bench_scalar::<Q32_32, 185>(c);
        bench_scalar::<Q32_32, 375>(c);
        bench_scalar::<Q32_32, 1000>(c);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(ThreadCpu);
    targets = step
}
criterion_main!(benches);
