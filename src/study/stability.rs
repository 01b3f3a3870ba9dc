//! The stability map: every evaluation form of F(n) in f32 and f64, and the f64 quadrature rules
//! and Monte Carlo, against the correctly rounded reference over real n from −6 to 10⁷ — dense
//! near the 0/0 exponents, log-spaced above 10 — with a summary of where each fails and why.

use rayon::prelude::*;
use rug::{Float, Rational};
use serde::Serialize;

use crate::lobe::Lobe;
use crate::lobe::float::factor_approx;
use crate::lobe::forms::Form;
use crate::numeric::binary::Binary;
use crate::study::speed_accuracy::{Method, f64_integrand_real, run_f64};

/// What the figures of the map are, and how far they hold.
pub const FIGURES: &str = "errors measured in ulps of each format against F(n) enclosed at 160 \
    bits (its radius below 2^(−130)·F at every n of the sweep), so each figure is the sampled \
    result's error to within 10⁻²⁰ ulp: measurements at the sampled n, not bounds between them \
    (a method may do worse between two samples).";

/// What produced a value: an evaluation form in a binary format, or an f64 numeric method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Source {
    /// A form of [`Form`], evaluated in `f32` or `f64`.
    Form(Form, Binary),
    /// A quadrature rule or Monte Carlo (f64) at a fixed rung, F = 1/(2π·J).
    Method(Method),
}

impl Source {
    /// The label in outputs, e.g. `closed/f32`, `gauss-kronrod`.
    pub fn label(self) -> String {
        match self {
            Source::Form(f, b) => format!("{}/{}", f.name(), b.name()),
            Source::Method(m) => m.name().to_string(),
        }
    }
    fn binary(self) -> Binary {
        match self {
            Source::Form(_, b) => b,
            Source::Method(_) => Binary::F64,
        }
    }
}

/// One point of the map.
#[derive(Clone, Debug, Serialize)]
pub struct Sample {
    /// The lobe.
    pub lobe: Lobe,
    /// What computed the value.
    pub source: Source,
    /// The exponent (as the format holds it).
    pub n: f64,
    /// |computed − F(n)| in ulps of the format at F(n); infinite for NaN or ±∞.
    pub ulps: f64,
}

/// The numeric methods on the map and the rung each runs at.
pub const METHODS: [(Method, u64); 5] = [
    (Method::GaussKronrod, 14),
    (Method::GaussLegendre, 64),
    (Method::TanhSinhF64, 14),
    (Method::Simpson, 4096),
    (Method::MonteCarloCosine, 5),
];

/// The exponents of the sweep for a lobe, in its domain: r ± 10^(−k/2) about each 0/0 exponent
/// r (k = 2…30) and r itself, a step of 1/32 on [−6, 10], 400 log-spaced points on [10, 10⁷],
/// and the approach to a domain's edge.
pub fn exponents(lobe: Lobe) -> Vec<f64> {
    let mut v: Vec<f64> = (0..=512).map(|i| -6.0 + f64::from(i) / 32.0).collect();
    v.extend((0..=400).map(|i| 10f64.powf(1.0 + 6.0 * f64::from(i) / 400.0)));
    for &r in roots(lobe) {
        v.push(r);
        for k in 2..=30 {
            let d = 10f64.powf(-f64::from(k) / 2.0);
            v.push(r - d);
            v.push(r + d);
        }
    }
    if let Some(edge) = edge(lobe) {
        v.extend((2..=30).map(|k| edge + 10f64.powf(-f64::from(k) / 2.0)));
    }
    v.retain(|&n| in_domain(lobe, n));
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// The 0/0 exponents of the closed form.
pub fn roots(lobe: Lobe) -> &'static [f64] {
    match lobe {
        Lobe::BlinnPhongBrdf => &[-4.0, -2.0],
        Lobe::BlinnPhong => &[-2.0],
        _ => &[],
    }
}

fn edge(lobe: Lobe) -> Option<f64> {
    match lobe {
        Lobe::Phong => Some(-1.0),
        Lobe::PhongBrdf => Some(-2.0),
        _ => None,
    }
}

fn in_domain(lobe: Lobe, n: f64) -> bool {
    edge(lobe).is_none_or(|e| n > e)
}

/// F(n) at 160 bits (n exact as the f64 holds it).
fn reference(lobe: Lobe, n: f64) -> Option<Float> {
    let q = Rational::from_f64(n)?;
    factor_approx(lobe, &q, 160).ok().map(|a| a.mid())
}

/// The whole map for the lobes; `progress` is called once per lobe and exponent.
pub fn run(lobes: &[Lobe], progress: &(dyn Fn() + Sync)) -> Vec<Sample> {
    let mut out = Vec::new();
    for &lobe in lobes {
        let ns = exponents(lobe);
        let rows: Vec<Vec<Sample>> = ns
            .par_iter()
            .map(|&n| {
                let mut rows = Vec::new();
                let n32 = f64::from(n as f32);
                let r64 = reference(lobe, n);
                let r32 = if n32 == n {
                    r64.clone()
                } else {
                    reference(lobe, n32)
                };
                for form in Form::ALL.into_iter().filter(|f| f.applies(lobe)) {
                    if let Some(r) = &r64 {
                        let y = form.eval(lobe, n);
                        rows.push(Sample {
                            lobe,
                            source: Source::Form(form, Binary::F64),
                            n,
                            ulps: Binary::F64.ulps_from(y, r),
                        });
                    }
                    if let Some(r) = &r32 {
                        let y = f64::from(form.eval(lobe, n as f32));
                        rows.push(Sample {
                            lobe,
                            source: Source::Form(form, Binary::F32),
                            n: n32,
                            ulps: Binary::F32.ulps_from(y, r),
                        });
                    }
                }
                progress();
                rows
            })
            .collect();
        out.extend(rows.into_iter().flatten());
        out.extend(method_samples(lobe));
    }
    out
}

/// The numeric methods at n ∈ {0, ½, 1, 2, 5, 10, 20, 50, …, 10⁵}, F = 1/(2π·J).
fn method_samples(lobe: Lobe) -> Vec<Sample> {
    let mut ns = vec![0.0, 0.5];
    for e in 0..5 {
        for m in [1.0, 2.0, 5.0] {
            ns.push(m * 10f64.powi(e));
        }
    }
    ns.push(1e5);
    ns.par_iter()
        .flat_map_iter(|&n| {
            let r = reference(lobe, n);
            let f = f64_integrand_real(lobe, n);
            METHODS
                .iter()
                .filter_map(|&(m, param)| {
                    let r = r.as_ref()?;
                    let j = run_f64(m, param, &f).value;
                    let y = 1.0 / (2.0 * std::f64::consts::PI * j);
                    Some(Sample {
                        lobe,
                        source: Source::Method(m),
                        n,
                        ulps: Binary::F64.ulps_from(y, r),
                    })
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The ranges of n the summary reports separately.
pub const RANGES: [(&str, f64, f64); 8] = [
    ("n < −4.5", f64::NEG_INFINITY, -4.5),
    ("about −4", -4.5, -3.5),
    ("−3.5 … −2.5", -3.5, -2.5),
    ("about −2", -2.5, -1.5),
    ("−1.5 … 0", -1.5, 0.0),
    ("0 … 10", 0.0, 10.0),
    ("10 … 10³", 10.0, 1e3),
    ("10³ … 10⁷", 1e3, f64::INFINITY),
];

fn range_of(n: f64) -> usize {
    RANGES
        .iter()
        .position(|&(_, lo, hi)| n >= lo && n < hi)
        .unwrap_or(RANGES.len() - 1)
}

/// A run of exponents where a source loses more than half its digits.
#[derive(Clone, Debug, Serialize)]
pub struct Failure {
    /// First exponent of the run.
    pub from: f64,
    /// Last exponent of the run.
    pub to: f64,
    /// The worst exponent in the run.
    pub worst_n: f64,
    /// The error there, ulps (infinite for NaN).
    pub worst_ulps: f64,
    /// Why.
    pub reason: String,
}

/// One line of the summary: a source on a lobe.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The lobe.
    pub lobe: Lobe,
    /// The source's label.
    pub source: String,
    /// The formula (forms) or the rung (methods).
    pub what: What,
    /// Maximum error in ulps per range of [`RANGES`] (None where no sample falls).
    pub max_ulps: Vec<Option<f64>>,
    /// The largest error over the whole sweep and where.
    pub worst_ulps: f64,
    /// Where.
    pub worst_n: f64,
    /// Runs that lose more than half the format's digits.
    pub failures: Vec<Failure>,
    /// What these numbers are ([`FIGURES`]).
    pub figures: &'static str,
}

/// What a row computes: a form's formula, or the rung of a method.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum What {
    /// A form of F(n): its formula, or how it is evaluated.
    Formula(&'static str),
    /// Simpson's rule with this many intervals.
    Intervals(u64),
    /// Gauss–Legendre with this many nodes.
    Nodes(u64),
    /// Cosine-weighted Monte Carlo with 10^k samples.
    SamplesPowerOfTen(u64),
    /// An adaptive rule with tolerance 10^(−k).
    TolerancePowerOfTen(u64),
}

/// Half the digits of the format, in ulps: 2^(bits/2).
fn half_digits(b: Binary) -> f64 {
    2f64.powf(f64::from(b.bits()) / 2.0)
}

fn reason(lobe: Lobe, source: Source, from: f64, to: f64) -> String {
    let near_root = roots(lobe)
        .iter()
        .find(|&&r| from - 0.6 <= r && r <= to + 0.6);
    match source {
        Source::Method(Method::MonteCarloCosine | Method::MonteCarloUniform) => {
            "variance: Monte Carlo's standard error falls only as 1/√samples".into()
        }
        Source::Method(_) => {
            if from >= 100.0 {
                "peaked integrand: the lobe's width ≈ 1/n near t = 1 escapes the rule's nodes"
                    .into()
            } else {
                "rule error at this rung".into()
            }
        }
        Source::Form(Form::SeriesMinus2 | Form::SeriesMinus4, _) => {
            "truncation: a degree-5 Taylor polynomial is accurate only near its centre".into()
        }
        Source::Form(Form::Asymptotic, _) => {
            "truncation: the large-n form drops terms that matter at small n".into()
        }
        Source::Form(_, b) => {
            if let Some(r) = near_root {
                format!(
                    "cancellation: numerator and denominator both vanish at the 0/0 exponent \
                     n = {r}"
                )
            } else if (b == Binary::F32 && to.abs() > 250.0) || to.abs() > 2000.0 {
                "overflow or underflow of 2^(−n/2) in the format".into()
            } else {
                "rounding in the form as written".into()
            }
        }
    }
}

/// The summary rows, one per (lobe, source), in a stable order.
pub fn summarize(samples: &[Sample]) -> Vec<Row> {
    let mut keys: Vec<(Lobe, Source)> = Vec::new();
    for s in samples {
        if !keys.contains(&(s.lobe, s.source)) {
            keys.push((s.lobe, s.source));
        }
    }
    keys.into_iter()
        .map(|(lobe, source)| {
            let mut pts: Vec<&Sample> = samples
                .iter()
                .filter(|s| s.lobe == lobe && s.source == source)
                .collect();
            pts.sort_by(|a, b| a.n.total_cmp(&b.n));
            let mut max_ulps = vec![None; RANGES.len()];
            let (mut worst_ulps, mut worst_n) = (0.0f64, f64::NAN);
            for p in &pts {
                let slot: &mut Option<f64> = &mut max_ulps[range_of(p.n)];
                *slot = Some(slot.map_or(p.ulps, |m: f64| m.max(p.ulps)));
                if p.ulps > worst_ulps || worst_n.is_nan() {
                    worst_ulps = p.ulps;
                    worst_n = p.n;
                }
            }
            let limit = half_digits(source.binary());
            let mut failures: Vec<Failure> = Vec::new();
            let mut run: Option<Failure> = None;
            for p in &pts {
                if p.ulps > limit {
                    let f = run.get_or_insert(Failure {
                        from: p.n,
                        to: p.n,
                        worst_n: p.n,
                        worst_ulps: p.ulps,
                        reason: String::new(),
                    });
                    f.to = p.n;
                    if p.ulps > f.worst_ulps {
                        f.worst_ulps = p.ulps;
                        f.worst_n = p.n;
                    }
                } else if let Some(f) = run.take() {
                    failures.push(f);
                }
            }
            failures.extend(run);
            for f in &mut failures {
                f.reason = reason(lobe, source, f.from, f.to);
            }
            let what = match source {
                Source::Form(f, _) => What::Formula(f.formula(lobe)),
                Source::Method(m) => {
                    let rung = METHODS.iter().find(|x| x.0 == m).map_or(0, |x| x.1);
                    match m {
                        Method::Simpson => What::Intervals(rung),
                        Method::GaussLegendre => What::Nodes(rung),
                        Method::MonteCarloCosine => What::SamplesPowerOfTen(rung),
                        _ => What::TolerancePowerOfTen(rung),
                    }
                }
            };
            Row {
                lobe,
                source: source.label(),
                what,
                max_ulps,
                worst_ulps,
                worst_n,
                failures,
                figures: FIGURES,
            }
        })
        .collect()
}
