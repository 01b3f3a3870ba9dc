//! Shader tables of F(n), correctly rounded to f32 and f64: the time per entry must not grow
//! with n (the exact value of Blinn–Phong carries 2^(−n/2) with n/2 bits; past the first few
//! hundred n the real-n enclosure, whose cost is flat, rounds them). Blocks of 10⁴ entries
//! starting at n = 0, 10⁴, 10⁵ and 9·10⁵ should take the same time; a whole table to 10⁶ is
//! `brdfnorm factor blinn-phong-brdf --table 0..=1000000 --format hlsl` (time it as a process).

use brdfnorm::lobe::{Lobe, constants::table};
use criterion::{Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("table");
    g.sample_size(10);
    for lobe in [Lobe::BlinnPhongBrdf, Lobe::Phong] {
        for start in [0_i64, 10_000, 100_000, 900_000] {
            g.bench_function(format!("{lobe}/10000-from-{start}"), |b| {
                b.iter(|| table(lobe, start, start + 9_999).unwrap())
            });
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    // No plots: the machine has no fonts for them, and the figures are the numbers.
    config = Criterion::default().without_plots();
    targets = bench
}
criterion_main!(benches);
