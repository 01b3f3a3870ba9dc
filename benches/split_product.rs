//! What a product split in two halves costs against GMP's one product, at the sizes of F to 10⁵
//! and 10⁶ digits: for equal lengths (the product after π's series) and for a long operand
//! twice the short one's length (the decimal conversion's): GMP's whole product, one of the two
//! half products alone (its time is the split's time when both cores are free; twice it is the
//! split's work), and the split product itself on two cores.

use brdfnorm::numeric::split_product::product;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use rug::Integer;

/// An integer of `bits` bits with no structure GMP could exploit (a power of 3, cut).
fn operand(bits: u32, tweak: u32) -> Integer {
    Integer::from(Integer::u_pow_u(3, bits * 100 / 158 + tweak)).keep_bits(bits)
}

fn bench(c: &mut Criterion) {
    for bits in [332_000u32, 3_320_000] {
        for (shape, long_bits, short_bits) in [("n-by-n", bits, bits), ("2n-by-n", bits, bits / 2)]
        {
            let a = operand(long_bits, 1);
            let b = operand(short_bits, 7);
            let half = Integer::from(&a >> (long_bits / 2));
            let mut g = c.benchmark_group(format!("{shape}-{bits}"));
            g.sample_size(if bits > 1_000_000 { 10 } else { 30 });
            g.bench_function(BenchmarkId::new("gmp-whole", bits), |t| {
                t.iter(|| Integer::from(&a * &b))
            });
            g.bench_function(BenchmarkId::new("gmp-one-half", bits), |t| {
                t.iter(|| Integer::from(&half * &b))
            });
            g.bench_function(BenchmarkId::new("split-two-cores", bits), |t| {
                t.iter(|| product(&a, &b))
            });
            g.finish();
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
