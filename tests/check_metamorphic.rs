//! The checker tests itself: random expressions from the documented grammar — integrals of every
//! kind in the class, brackets, powers with affine exponents, decimals, plain and LaTeX
//! spellings, and some outside the class — each checked against rewrites that must hold (A·(n+7)/(n+7),
//! 2A − A, A + 0, 3A/3) and perturbations that must be rejected (A + 1, A·(1 + 10⁻¹⁰), A at n + 1).
//!
//! Every piece is positive and strictly decreasing in n on n > −1, and so is every combination
//! the generator makes (sums and products with positive constants); hence A ≠ A + 1,
//! A ≠ A·(1 + 10⁻¹⁰) and A(n+1) ≠ A(n) are known to be false steps without asking the checker.
//! The seed is `BRDFNORM_META_SEED` or a fixed default, printed on failure; the number of cases is
//! `BRDFNORM_META_CASES` (default 2 000).

use brdfnorm::derivation::file::parse_file;
use brdfnorm::derivation::user::{Options, Verdict, check_file_with};
use rand::{Rng, SeedableRng};
use rayon::prelude::*;

/// A positive, strictly decreasing function of n (n > −1), with `§` standing for n, in one of
/// several spellings.
fn piece(rng: &mut rand_pcg::Pcg64) -> String {
    let k = rng.random_range(0..3);
    let var = ["x", "u", "s", "μ", "v"][rng.random_range(0..5)];
    let dvar = if var == "μ" && rng.random_bool(0.5) {
        "dmu".to_string()
    } else {
        format!("d{var}")
    };
    match rng.random_range(0..16) {
        0 => format!("∫_0^1 {var}^(§+{k}) {dvar}"),
        1 => format!("int_0^1 {var}^{{§+{k}}} {dvar}"),
        2 => format!("∫_0^{{π/2}} cos^(§+{k}) θ sin θ dθ"),
        3 => format!("∫_0^(pi/2) (cos(theta))^(§+{k}) sin(theta) dtheta"),
        4 => format!("1/(§+{})", k + 1),
        5 => "2^(-§)".to_string(),
        6 => "0.5^§".to_string(),
        7 => format!("[{var}^(§+{})/(§+{})]_0^1", k + 1, k + 1),
        8 => format!("∫_{{1/2}}^1 {var}^(§/2)(2{var} − 1) {dvar}"),
        9 => "4π ∫_0^{π/4} cos^§ h cos(2h) sin(2h) dh".to_string(),
        10 => format!("∫_0^{{π/2}} sin^(§+{k}) θ cos θ dθ"),
        11 => "∫_{1/√2}^1 c^(§+1)(2c² − 1) dc".to_string(),
        12 => "∫_0^1 ((1+t)/2)^(§/2) t dt".to_string(),
        13 => format!("∫_1^0 {var}^(§+{k}) {dvar} * (-1)"),
        // Outside the class: the numeric fallback (and exact per integer where it applies).
        14 => "exp(-§)".to_string(),
        _ => format!("∫_0^1 {var}^§ exp({var}) {dvar}"),
    }
}

fn constant(rng: &mut rand_pcg::Pcg64) -> &'static str {
    ["3", "0.75", "(7/3)", "2π", "pi", "√2", "(1/√2)"][rng.random_range(0..7)]
}

/// A combination of pieces that stays positive and strictly decreasing.
fn expr(rng: &mut rand_pcg::Pcg64, depth: u32) -> String {
    if depth == 0 || rng.random_bool(0.35) {
        return piece(rng);
    }
    match rng.random_range(0..4) {
        0 => format!("{} + {}", expr(rng, depth - 1), expr(rng, depth - 1)),
        1 => format!("({})({})", expr(rng, depth - 1), expr(rng, depth - 1)),
        2 => format!("{}·({})", constant(rng), expr(rng, depth - 1)),
        _ => format!("({})/{}", expr(rng, depth - 1), constant(rng)),
    }
}

fn at(template: &str, n: &str) -> String {
    template.replace('§', n)
}

#[test]
fn rewrites_hold_and_perturbations_are_rejected() {
    let seed: u64 = std::env::var("BRDFNORM_META_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_261_215);
    let cases: usize = std::env::var("BRDFNORM_META_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2000);
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    // The cases first (one random stream, so a seed names them all), then checked in parallel.
    let texts: Vec<String> = (0..cases)
        .map(|_| {
            let t = expr(&mut rng, 2);
            let a = at(&t, "n");
            let variants = [
                format!("({a})*(n+7)/(n+7)"),
                format!("2*({a}) - ({a})"),
                format!("{a} + 0"),
                format!("3*({a})/3"),
                format!("{a} + 1"),
                format!("({a})*(1 + 10^(-10))"),
                at(&t, "(n+1)"),
            ];
            let mut text = String::from("n: real > -1\n");
            for (i, b) in variants.iter().enumerate() {
                text.push_str(&format!("C{i} = {a}\n  = {b}\n"));
            }
            text
        })
        .collect();
    let verdicts: Vec<Result<Vec<Verdict>, String>> = texts
        .par_iter()
        .enumerate()
        .map(|(case, text)| {
            let f = parse_file(text.as_bytes()).map_err(|e| format!("does not parse: {e}"))?;
            let opt = Options {
                range: (0, 6),
                digits: 20,
                seed: seed ^ case as u64,
                require: brdfnorm::derivation::check::Strength::Numeric,
            };
            let r = check_file_with("meta.deriv", &f, &opt);
            Ok(r.lines
                .into_iter()
                .map(|l| l.verdict)
                .filter(|v| *v != Verdict::Definition)
                .collect())
        })
        .collect();
    let mut problems = Vec::new();
    let (mut holds, mut undecided, mut rejected) = (0u32, 0u32, 0u32);
    for (case, (text, v)) in texts.iter().zip(verdicts).enumerate() {
        let steps = match v {
            Ok(s) => s,
            Err(e) => {
                problems.push(format!("case {case}: {e}\n{text}"));
                continue;
            }
        };
        assert_eq!(steps.len(), 7);
        for (i, v) in steps.iter().enumerate() {
            let must_hold = i < 4;
            match v {
                Verdict::Holds { detail, .. } => {
                    holds += 1;
                    if !must_hold {
                        problems.push(format!(
                            "case {case}: ✓ ({detail}) for a false step:\n{text}"
                        ));
                    }
                }
                Verdict::Undecided { reason, .. } => {
                    undecided += 1;
                    if reason.is_empty() {
                        problems.push(format!("case {case}: undecided without a reason"));
                    }
                    if !must_hold {
                        problems.push(format!(
                            "case {case}: a false step only undecided ({reason}):\n{text}"
                        ));
                    }
                }
                Verdict::False { witness, .. } => {
                    rejected += 1;
                    if must_hold {
                        problems.push(format!(
                            "case {case}: ✗ for a true step (witness {witness:?}):\n{text}"
                        ));
                    }
                }
                Verdict::Definition => unreachable!(),
            }
        }
    }
    assert!(
        problems.is_empty(),
        "seed {seed}: {} problems (holds {holds}, undecided {undecided}, rejected {rejected})\n{}",
        problems.len(),
        problems.join("\n")
    );
    eprintln!(
        "seed {seed}, {cases} cases: {holds} held, {undecided} undecided, {rejected} rejected"
    );
}
