//! The issue-5 targets, side by side in one run, nodes included (every iteration drops the node
//! caches): J(n) = ∫₀¹ ((1+t)/2)^(n/2)·t dt to 1000 digits at n = 1000 (exact-degree
//! Gauss–Legendre, 251 nodes, enclosed, on balls) and n = 10⁴ (Gauss–Laguerre after the peak map, 128 nodes), and 100
//! digits at n = 10⁴. Tanh–sinh takes seconds here with its nodes and is left to `brdfnorm bench`;
//! `benches/quadrature_vs_arb.py` times Arb and mpmath on the same integrals.

use brdfnorm::lobe::Lobe;
use brdfnorm::numeric::Ball;
use brdfnorm::numeric::quadrature::{clear_node_caches, gauss_legendre_poly_mp};
use brdfnorm::study::speed_accuracy::peak_laguerre;
use criterion::{Criterion, criterion_group, criterion_main};
use rug::Float;

const P1000: u32 = 3400; // 1000 digits and 20 guard digits
const P100: u32 = 400;

/// The integrand on balls: the exact-degree rule's sum is an enclosure.
fn j_t(n: u32) -> impl Fn(&Ball) -> Ball + Sync {
    move |t: &Ball| {
        let one = Ball::exact(Float::with_val(t.prec(), 1));
        t.add(&one).mul_pow2(-1).pow_u(n / 2).mul(t)
    }
}

fn peak(n: i64, k: usize, prec: u32, target: u32) -> Float {
    let q = peak_laguerre(Lobe::BlinnPhongBrdf, n, k, prec, target);
    assert!(q.converged, "n = {n}, k = {k}");
    q.value
}

fn bench(c: &mut Criterion) {
    let (zero, one) = (Float::with_val(P1000, 0), Float::with_val(P1000, 1));
    let mut g = c.benchmark_group("j1000-1000-digits");
    g.sample_size(10);
    let f = j_t(1000);
    g.bench_function("gauss-legendre-exact-251", |b| {
        b.iter(|| {
            clear_node_caches();
            let q = gauss_legendre_poly_mp(&f, &zero, &one, 501, P1000);
            assert!(q.converged);
            q.value
        })
    });
    g.finish();

    let mut g = c.benchmark_group("j10000-1000-digits");
    g.sample_size(10);
    g.bench_function("gauss-laguerre-peak-128", |b| {
        b.iter(|| {
            clear_node_caches();
            peak(10_000, 128, P1000, 3322)
        })
    });
    g.finish();

    let mut g = c.benchmark_group("j10000-100-digits");
    g.bench_function("gauss-laguerre-peak-32", |b| {
        b.iter(|| {
            clear_node_caches();
            peak(10_000, 32, P100, 333)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
