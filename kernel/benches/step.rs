//! Host cost of one step per bead (issue 4, point 6): the swirl plate at
//! constant coverage (`R / d = 23 sqrt(N / 375)`, the paper's Fig. 1 plate
//! for N = 375) for N = 185, 375 and 1000 background beads, in `f32`, `f64`
//! and (with `--features fixed`) each fixed-point format, after 2000 steps
//! of settling. Criterion reports the throughput in bead-steps per second;
//! ns per bead-step is its inverse.
//!
//! `cargo bench -p swirl-kernel --features fixed --bench step`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use swirl_kernel::golden::SplitMix64;
use swirl_kernel::{Params, Scalar, World};

/// The plate for `n` beads, physical units (cm).
fn params(n: usize) -> Params {
    let p = Params::default();
    Params {
        plate_radius: 23.0 * p.bead_radius * (n as f64 / 375.0).sqrt(),
        ..p
    }
}

fn bench_scalar<S: Scalar, const N: usize>(c: &mut Criterion) {
    let mut world = World::<S, N>::place(&params(N), N, &[], &mut SplitMix64::new(N as u64))
        .expect("placement");
    world.run(2000).expect("settling");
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

fn step(c: &mut Criterion) {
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

criterion_group!(benches, step);
criterion_main!(benches);
