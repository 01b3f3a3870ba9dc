//! Random derivation steps from the documented grammar, for the checker's self-tests and its
//! fuzz target: integrals of every kind in the class (x = cos θ, u = (1+t)/2, h = θ/2,
//! c = cos h, sin-substitution, reversed bounds), brackets, powers with affine exponents,
//! decimals, plain and ASCII spellings, and a few expressions outside the class.
//!
//! Every piece is positive and strictly decreasing in n on n > −1, and so is every combination
//! made here (sums, products, positive constant factors and divisors). So for an expression A,
//! the steps A = A + 1, A = A·(1 + 10⁻¹⁰) and A = A(n+1) are known to be false — without asking
//! the checker — while A = A·(n+7)/(n+7), 2A − A, A + 0 and 3A/3 are true.
//!
//! ```
//! use brdfnorm::derivation::random::{Chain, chain};
//! let c: Chain = chain(7);
//! assert!(c.text.starts_with("n: real > -1\n"));
//! assert_eq!(c.must_hold, [true, true, true, true, false, false, false]);
//! ```

use rand::{Rng, SeedableRng};

/// A positive, strictly decreasing function of n (n > −1), with `§` standing for n.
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

/// A combination of pieces that stays positive and strictly decreasing in n.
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

/// A `.deriv` file of seven two-line claims `Cᵢ = A`, `= Bᵢ`, and which of them are true.
#[derive(Clone, Debug)]
pub struct Chain {
    /// The file.
    pub text: String,
    /// For each claim, whether its step is true (the rewrites) or false (the perturbations).
    pub must_hold: [bool; 7],
}

/// The chain for a seed.
pub fn chain(seed: u64) -> Chain {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let t = expr(&mut rng, 2);
    let a = t.replace('§', "n");
    let variants = [
        format!("({a})*(n+7)/(n+7)"),
        format!("2*({a}) - ({a})"),
        format!("{a} + 0"),
        format!("3*({a})/3"),
        format!("{a} + 1"),
        format!("({a})*(1 + 10^(-10))"),
        t.replace('§', "(n+1)"),
    ];
    let mut text = String::from("n: real > -1\n");
    for (i, b) in variants.iter().enumerate() {
        text.push_str(&format!("C{i} = {a}\n  = {b}\n"));
    }
    Chain {
        text,
        must_hold: [true, true, true, true, false, false, false],
    }
}
