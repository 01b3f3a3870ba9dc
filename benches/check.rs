//! `brdfnorm check` on a 20-step derivation (both derivations of the source note in one file),
//! with the exact check over n in 0..=1000: parsing, lowering, and all three strengths.

use brdfnorm::derivation::file::parse_file;
use brdfnorm::derivation::user::check_file;
use criterion::{Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    let src = include_bytes!("data/twenty-steps.deriv");
    let mut g = c.benchmark_group("check");
    g.sample_size(10);
    g.bench_function("twenty-steps/n-0..=1000", |b| {
        b.iter(|| {
            let f = parse_file(src).unwrap();
            let r = check_file("twenty-steps.deriv", &f, (0, 1000), 30);
            assert!(r.holds);
            assert_eq!(
                r.lines
                    .iter()
                    .filter(|l| l.report.exact_checked == 1001)
                    .count(),
                20
            );
        })
    });
    g.bench_function("parse-only", |b| b.iter(|| parse_file(src).unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
