//! F(n) to D correctly rounded digits next to MPFR's π alone at the same precision. MPFR caches π
//! per thread and brdfnorm caches its Chudnovsky π per precision, so every iteration of both
//! frees both caches first: F is timed with its π.
//!
//! F is blinn-phong-brdf at n = 1001 (odd, so √2 is needed too), through the whole public path:
//! exact value, Ziv loop, decimal digits.

use brdfnorm::lobe::{Exponent, Lobe};
use brdfnorm::numeric::precision::initial_precision;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rug::Float;
use rug::float::{Constant, FreeCache, free_cache};

fn bench(c: &mut Criterion) {
    let n = Exponent::from_integer(1001);
    for digits in [1_000u64, 10_000, 100_000, 1_000_000] {
        let mut g = c.benchmark_group(format!("digits-{digits}"));
        if digits >= 100_000 {
            g.sample_size(10);
        }
        let prec = initial_precision(digits, 0);
        g.bench_function(BenchmarkId::new("mpfr-pi", digits), |b| {
            b.iter(|| {
                free_cache(FreeCache::All);
                Float::with_val(prec, Constant::Pi)
            })
        });
        g.bench_function(BenchmarkId::new("factor", digits), |b| {
            b.iter(|| {
                free_cache(FreeCache::All);
                brdfnorm::numeric::over_pi::clear_cache();
                brdfnorm::factor_digits(Lobe::BlinnPhongBrdf, &n, digits).unwrap()
            })
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
