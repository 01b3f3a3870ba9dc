//! A certificate's statements as a Lean 4 (Mathlib) file: one theorem per step, over the reals,
//! with the claimed domain as hypotheses. A step whose two sides are rational functions of n and
//! π (no integral, bracket or power of two) is closed by `field_simp` and `ring`; every other
//! step is left as `sorry`, marked and counted, with the certificate's facts — antiderivatives,
//! substitutions — in comments, so that the file states the whole argument the checker accepted.
//! It is not compiled here (no Lean is installed); docs/certificate.md describes its syntax.

use std::fmt::Write as _;

use crate::certificate::format::{
    Base, Certificate, Constant, Factor, Integrand, Node, Proof, Term,
};

/// A rational string as a Lean real literal: `(3/2 : ℝ)`, `(-1 : ℝ)`.
fn real(q: &str) -> String {
    format!("({q} : ℝ)")
}

/// a·n + b, written plainly: `n`, `n + 1`, `(1/2 : ℝ) * n + 1`, `(3/2 : ℝ)`.
fn linear(a: &str, b: &str) -> String {
    let an = match a {
        "0" => None,
        "1" => Some("n".to_string()),
        "-1" => Some("-n".to_string()),
        _ => Some(format!("{} * n", real(a))),
    };
    match (an, b) {
        (None, b) => real(b),
        (Some(x), "0") => x,
        (Some(x), b) => format!("{x} + {}", real(b)),
    }
}

fn poly(c: &[String]) -> String {
    let terms: Vec<String> = c
        .iter()
        .enumerate()
        .filter(|(_, x)| x.as_str() != "0")
        .map(|(k, x)| match (k, x.as_str()) {
            (0, _) => real(x),
            (1, "1") => "n".into(),
            (1, _) => format!("{} * n", real(x)),
            (_, "1") => format!("n ^ {k}"),
            _ => format!("{} * n ^ {k}", real(x)),
        })
        .collect();
    match terms.len() {
        0 => "0".into(),
        1 => terms[0].clone(),
        _ => format!("({})", terms.join(" + ")),
    }
}

fn term(t: &Term) -> String {
    let mut factors = Vec::new();
    let num = poly(&t.num);
    if num != "(1 : ℝ)" {
        factors.push(num);
    }
    if t.pi != 0 {
        factors.push(if t.pi == 1 {
            "Real.pi".to_string()
        } else {
            format!("Real.pi ^ ({} : ℤ)", t.pi)
        });
    }
    if t.two.iter().any(|x| x != "0") {
        factors.push(format!("(2 : ℝ) ^ ({})", linear(&t.two[0], &t.two[1])));
    }
    let s = if factors.is_empty() {
        "(1 : ℝ)".to_string()
    } else {
        factors.join(" * ")
    };
    if t.den.is_empty() {
        s
    } else {
        format!("{s} / {}", poly(&t.den))
    }
}

fn constant(c: &Constant) -> String {
    match c.len() {
        0 => "0".into(),
        1 => term(&c[0]),
        _ => format!("({})", c.iter().map(term).collect::<Vec<_>>().join(" + ")),
    }
}

/// A power of an atom: omitted for exponent 0, bare for 1, a natural power for a natural
/// constant, Mathlib's real power (rpow) otherwise.
fn power(base: &str, e: &[String; 2]) -> Option<String> {
    let natural = e[0] == "0" && !e[1].contains('/') && !e[1].starts_with('-');
    Some(match (natural, e[1].as_str()) {
        (true, "0") => return None,
        (true, "1") => base.to_string(),
        (true, k) => format!("{base} ^ {k}"),
        _ => format!("{base} ^ ({})", linear(&e[0], &e[1])),
    })
}

/// A base a + b·w, w = v, cos(k·v) or sin(k·v), with the plain cases written plainly.
fn base(b: &Base, var: &str) -> String {
    let w = match b.of.as_str() {
        "v" => var.to_string(),
        trig => {
            let arg = if b.k == "1" {
                var.to_string()
            } else {
                format!("({} * {var})", real(&b.k))
            };
            format!("Real.{trig} {arg}")
        }
    };
    match (b.a.as_str(), b.b.as_str()) {
        ("0", "1") if b.of == "v" => w,
        ("0", "1") => format!("({w})"),
        ("0", bb) => format!("({} * {w})", real(bb)),
        (a, bb) => format!("({} + {} * {w})", real(a), real(bb)),
    }
}

/// A factor's base, written as [`base`] writes a map.
fn factor_base(x: &Factor, var: &str) -> String {
    let b = Base {
        of: x.of.clone(),
        a: x.a.clone(),
        b: x.b.clone(),
        k: x.k.clone(),
    };
    base(&b, var)
}

fn integrand(f: &Integrand, var: &str) -> String {
    if f.is_empty() {
        return "0".into();
    }
    f.iter()
        .map(|m| {
            let mut factors: Vec<String> = m
                .factors
                .iter()
                .filter_map(|x| power(&factor_base(x, var), &x.e))
                .collect();
            let c = constant(&m.c);
            if c != "(1 : ℝ)" || factors.is_empty() {
                factors.insert(0, c);
            }
            factors.join(" * ")
        })
        .collect::<Vec<_>>()
        .join(" + ")
}

/// A bound `a`, `a+b·√2` or `r·π` as a real.
fn bound(b: &str) -> String {
    if let Some(r) = b.strip_suffix("·π") {
        return format!("({} * Real.pi)", real(r));
    }
    match b.split_once('+') {
        Some((a, s)) => format!(
            "({} + {} * Real.sqrt 2)",
            real(a),
            real(s.trim_end_matches("·√2"))
        ),
        None => real(b),
    }
}

/// The variable's name, when Lean reads it as one (`θ`, `x`, `μ`), else `v`.
fn lean_var(v: &str) -> &str {
    let ok = v.chars().next().is_some_and(char::is_alphabetic)
        && v.chars().all(|c| c.is_alphanumeric() || c == '\'');
    if ok && v != "n" { v } else { "v" }
}

/// The nodes' terms joined by an operator, in parentheses.
fn joined(nodes: &[Node], op: &str, facts: &mut Vec<String>) -> String {
    let parts: Vec<String> = nodes.iter().map(|t| side(t, facts)).collect();
    format!("({})", parts.join(op))
}

/// The side as a Lean term; `facts` collects the certificate's proofs as comment lines.
fn side(n: &Node, facts: &mut Vec<String>) -> String {
    match n {
        Node::Constant { value } => constant(value),
        Node::Sum { terms } => joined(terms, " + ", facts),
        Node::Product { factors } => joined(factors, " * ", facts),
        Node::Quotient { num, den } => format!("({} / {})", side(num, facts), side(den, facts)),
        Node::Negation { of } => format!("(-{})", side(of, facts)),
        Node::Named { value, .. } => side(value, facts),
        Node::Integral {
            var,
            f,
            lo,
            hi,
            proof,
        } => {
            let v = lean_var(var);
            let s = format!(
                "(∫ {v} in {}..{}, {})",
                bound(lo),
                bound(hi),
                integrand(f, v)
            );
            proof_facts(&s, proof, facts);
            s
        }
        Node::Bracket { var, f, lo, hi } => {
            let v = lean_var(var);
            let at = |b: &str| format!("(fun {v} : ℝ => {}) {}", integrand(f, v), bound(b));
            format!("(({}) - ({}))", at(hi), at(lo))
        }
        Node::Hemisphere { lobe, proof } => {
            // ∫_Ω f dω = ∫₀^{2π} ∫₀^{π/2} f sin θ dθ dφ: the definition of dω, stated.
            let s = format!(
                "(2 * Real.pi * ∫ θ in (0 : ℝ)..((1/2 : ℝ) * Real.pi), ({}) * Real.sin θ)",
                integrand(lobe, "θ")
            );
            proof_facts(&s, proof, facts);
            s
        }
        Node::Double { f, proof } => {
            let s = format!(
                "(2 * Real.pi * ∫ θ in (0 : ℝ)..((1/2 : ℝ) * Real.pi), {})",
                integrand(f, "θ")
            );
            proof_facts(&s, proof, facts);
            s
        }
    }
}

fn proof_facts(integral: &str, p: &Proof, facts: &mut Vec<String>) {
    match p {
        Proof::Antiderivative { antiderivative } => facts.push(format!(
            "antiderivative of {integral}: F v = {}",
            integrand(antiderivative, "v")
        )),
        Proof::Substitution {
            map,
            var,
            g,
            z_lo,
            z_hi,
            then,
        } => {
            let z = lean_var(var);
            facts.push(format!(
                "{z} = {} in {integral}: integrand = g (u v) * u' v, g {z} = {}, bounds ↦ {z_lo}, {z_hi}",
                base(map, "v"),
                integrand(g, z)
            ));
            proof_facts("the integral of g", then, facts);
        }
    }
}

/// Whether a side is a rational function of n and π only (`field_simp; ring` closes the step,
/// π ≠ 0 given).
fn rational_only(n: &Node) -> bool {
    match n {
        Node::Constant { value } => value.iter().all(|t| t.two.iter().all(|x| x == "0")),
        Node::Sum { terms } | Node::Product { factors: terms } => terms.iter().all(rational_only),
        Node::Quotient { num, den } => rational_only(num) && rational_only(den),
        Node::Negation { of } | Node::Named { value: of, .. } => rational_only(of),
        _ => false,
    }
}

/// The Lean 4 file of the certificates' statements, and how many steps it leaves as `sorry`.
///
/// ```
/// use brdfnorm::derivation::{builtin, check};
/// use brdfnorm::lobe::Lobe;
/// let d = builtin::derivation(Lobe::Phong).unwrap();
/// let r = check::check(&d, &check::CheckConfig::symbolic_only(), None);
/// let (lean, sorries) = brdfnorm::report::lean::file(&[check::certificate(&d, &r)]);
/// assert!(lean.contains("theorem phong_step_7 (n : ℝ) (h_lb : (-1 : ℝ) < n)"));
/// assert!(lean.contains("theorem phong_step_8 (n : ℝ) (h_ne0 : n ≠ (-1 : ℝ))"));
/// assert_eq!(lean.matches("\n  sorry").count(), sorries);
/// assert!(lean.contains(&format!("{sorries} left as sorry")));
/// ```
pub fn file(certs: &[Certificate]) -> (String, usize) {
    let mut s = String::from(
        "/-\n  The statements of brdfnorm's certified derivations (docs/certificate.md), one theorem\n  per step over the reals. Steps between rational functions of n and π are closed by\n  `field_simp` and `ring`; the others are `sorry`, with the facts the independent checker verified as\n  comments. Generated by `brdfnorm derive LOBE --format lean`.\n-/\nimport Mathlib\n\nopen Real intervalIntegral\n\n",
    );
    let mut sorries = 0;
    let mut body = String::new();
    for c in certs {
        let name = c.derivation.replace('-', "_");
        let _ = writeln!(body, "namespace BrdfNorm.{}\n", name.replace('_', ""));
        for st in &c.steps {
            let mut facts = Vec::new();
            let lhs = side(&st.lhs, &mut facts);
            let rhs = side(&st.rhs, &mut facts);
            // An integral on both sides is one fact.
            let mut seen = std::collections::BTreeSet::new();
            facts.retain(|f| seen.insert(f.clone()));
            let mut hyps = String::new();
            if let Some(l) = &st.domain.lower_bound {
                let _ = write!(hyps, " (h_lb : {} < n)", real(l));
            }
            for (k, x) in st.domain.excluded.iter().enumerate() {
                let _ = write!(hyps, " (h_ne{k} : n ≠ {})", real(x));
            }
            let _ = writeln!(body, "/-- Step {} ({}). -/", st.step, st.subject);
            for f in &facts {
                let _ = writeln!(body, "-- {f}");
            }
            let _ = writeln!(
                body,
                "theorem {name}_step_{} (n : ℝ){hyps} :\n    {lhs} =\n    {rhs} := by",
                st.step
            );
            if rational_only(&st.lhs) && rational_only(&st.rhs) {
                let _ = writeln!(
                    body,
                    "  have hπ : Real.pi ≠ 0 := Real.pi_ne_zero\n  field_simp\n  ring\n"
                );
            } else {
                sorries += 1;
                let _ = writeln!(
                    body,
                    "  sorry -- the facts above, re-verified by `brdfnorm certify`\n"
                );
            }
        }
        let _ = writeln!(body, "end BrdfNorm.{}\n", name.replace('_', ""));
    }
    let _ = writeln!(
        s,
        "-- {} theorems, {sorries} left as sorry (an integral, a bracket or a power of two).\n",
        certs.iter().map(|c| c.steps.len()).sum::<usize>()
    );
    s.push_str(&body);
    (s, sorries)
}
