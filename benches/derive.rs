//! Deriving all four lobes with the symbolic kernel and checking every step symbolically (the
//! `derive` and `verify` symbolic work), and the full three-strength check of one chain.

use brdfnorm::derivation::builtin::derivation;
use brdfnorm::derivation::check::{CheckConfig, check};
use brdfnorm::lobe::Lobe;
use criterion::{Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    c.bench_function("derive/all-four-symbolic", |b| {
        b.iter(|| {
            for lobe in Lobe::ALL {
                let d = derivation(lobe).unwrap();
                assert!(check(&d, &CheckConfig::symbolic_only(), None).holds);
            }
        })
    });
    let mut g = c.benchmark_group("derive");
    g.sample_size(10);
    g.bench_function("blinn-phong-brdf/three-strengths", |b| {
        let d = derivation(Lobe::BlinnPhongBrdf).unwrap();
        b.iter(|| assert!(check(&d, &CheckConfig::default(), None).holds))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
