//! Exact verification throughput, and the rational backend that carries it.
//!
//! - `verify/full`: `brdfnorm verify` (both exact routes, binomial route for small even n, E and F
//!   digits at 100 digits) over 0..=N for all four lobes, parallel over cores with rayon.
//! - `routes/{rug,num}`: only the two exact routes over 0..=N, all four lobes, with GMP's rationals
//!   against num-rational's — the measurement behind the choice of GMP for the exact routes.

use brdfnorm::exact::Rat;
use brdfnorm::lobe::{Lobe, closed, direct};
use brdfnorm::verify::{self, Config};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use num_rational::BigRational;
use rayon::prelude::*;
use rug::Rational;

fn routes<R: Rat>(end: i64) -> usize {
    Lobe::ALL
        .iter()
        .map(|&lobe| {
            (0..=end)
                .into_par_iter()
                .filter(|&n| {
                    closed::energy::<R>(lobe, n).unwrap() == direct::energy::<R>(lobe, n).unwrap()
                })
                .count()
        })
        .sum()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("verify");
    g.sample_size(10);
    for end in [1000i64, 10_000] {
        let cfg = Config::new(Lobe::ALL.to_vec(), 0, end, 100).unwrap();
        g.bench_with_input(BenchmarkId::new("full", end), &cfg, |b, cfg| {
            b.iter(|| assert!(verify::run(cfg, &|| {}).passed()))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("routes");
    g.sample_size(10);
    for end in [1000i64, 10_000] {
        g.bench_with_input(BenchmarkId::new("rug", end), &end, |b, &end| {
            b.iter(|| assert_eq!(routes::<Rational>(end), 4 * (end as usize + 1)))
        });
        g.bench_with_input(BenchmarkId::new("num", end), &end, |b, &end| {
            b.iter(|| assert_eq!(routes::<BigRational>(end), 4 * (end as usize + 1)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
