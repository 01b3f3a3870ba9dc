//! The independent checker accepts the certificates of the four built-in derivations and rejects
//! each kind of corrupted fact at that fact: an antiderivative off by a constant factor, a
//! Jacobian's sign, a bound's image, a dropped side condition, a changed coefficient.

use brdfnorm::certificate::format::{Certificate, Node, Proof};
use brdfnorm::certificate::{CertificateError, check};
use brdfnorm::derivation::{builtin, check as chain};
use brdfnorm::lobe::Lobe;

fn certificate(lobe: Lobe) -> Certificate {
    let d = builtin::derivation(lobe).unwrap();
    let r = chain::check(&d, &chain::CheckConfig::symbolic_only(), None);
    chain::certificate(&d, &r)
}

/// The step, fact and reason of a rejection.
fn rejected(c: &Certificate) -> (usize, String, String) {
    match check(c) {
        Err(CertificateError::Rejected { step, fact, reason }) => (step, fact, reason),
        other => panic!("expected a rejection, got {other:?}"),
    }
}

/// The first integral of the step's sides whose proof satisfies `pick`, mutated by `change`.
fn mutate_proof(
    c: &mut Certificate,
    pick: &dyn Fn(&Proof) -> bool,
    change: &dyn Fn(&mut Proof),
) -> usize {
    fn walk(n: &mut Node, pick: &dyn Fn(&Proof) -> bool, change: &dyn Fn(&mut Proof)) -> bool {
        match n {
            Node::Integral { proof, .. }
            | Node::Hemisphere { proof, .. }
            | Node::Double { proof, .. } => {
                if pick(proof) {
                    change(proof);
                    return true;
                }
                false
            }
            Node::Sum { terms: v } | Node::Product { factors: v } => {
                v.iter_mut().any(|x| walk(x, pick, change))
            }
            Node::Quotient { num, den } => walk(num, pick, change) || walk(den, pick, change),
            Node::Negation { of } => walk(of, pick, change),
            Node::Named { value, .. } => walk(value, pick, change),
            Node::Constant { .. } | Node::Bracket { .. } => false,
        }
    }
    for s in &mut c.steps {
        if walk(&mut s.rhs, pick, change) || walk(&mut s.lhs, pick, change) {
            return s.step;
        }
    }
    panic!("no integral with such a proof");
}

/// The innermost antiderivative of a proof.
fn antiderivative(p: &mut Proof) -> &mut Vec<brdfnorm::certificate::format::Monomial> {
    match p {
        Proof::Antiderivative { antiderivative } => antiderivative,
        Proof::CosSubstitution { then, .. } => antiderivative(then),
    }
}

#[test]
fn the_four_builtin_derivations_are_certified_and_accepted() {
    for lobe in Lobe::ALL {
        let c = certificate(lobe);
        let ok = check(&c).unwrap_or_else(|e| panic!("{lobe}: {e}"));
        // Every step but the definition is proved for all n, and every one is carried.
        let steps = builtin::derivation(lobe).unwrap().steps.len();
        assert_eq!((ok.steps, ok.uncertified), (steps - 1, 0), "{lobe}");
        assert!(ok.facts >= ok.steps, "{lobe}: {ok:?}");
        // The JSON reads back to the same certificate.
        let json = serde_json::to_string_pretty(&c).unwrap();
        let back: Certificate = serde_json::from_str(&json).unwrap();
        assert_eq!(back, c);
    }
}

#[test]
fn an_antiderivative_off_by_a_constant_factor_is_rejected_at_its_integral() {
    let mut c = certificate(Lobe::Phong);
    let step = mutate_proof(&mut c, &|_| true, &|p| {
        // Each coefficient written twice is the antiderivative times 2.
        for m in antiderivative(p) {
            let c = m.c.clone();
            m.c.extend(c);
        }
    });
    let (at, fact, reason) = rejected(&c);
    assert_eq!(at, step);
    assert!(fact.starts_with('∫'), "{fact}");
    assert!(reason.contains("derivative"), "{reason}");
}

#[test]
fn a_jacobian_with_the_wrong_sign_is_rejected_at_the_substitution() {
    let mut c = certificate(Lobe::BlinnPhongBrdf);
    let step = mutate_proof(
        &mut c,
        &|p| matches!(p, Proof::CosSubstitution { .. }),
        &|p| {
            if let Proof::CosSubstitution { g, .. } = p {
                for m in g {
                    for t in &mut m.c {
                        for x in &mut t.num {
                            *x = match x.strip_prefix('-') {
                                Some(r) => r.to_string(),
                                None => format!("-{x}"),
                            };
                        }
                    }
                }
            }
        },
    );
    let (at, fact, reason) = rejected(&c);
    assert_eq!(at, step);
    assert!(fact.contains("dθ"), "{fact}");
    assert!(reason.contains("g(cos θ)"), "{reason}");
}

#[test]
fn a_wrong_image_of_a_bound_is_rejected() {
    let mut c = certificate(Lobe::BlinnPhong);
    let step = mutate_proof(
        &mut c,
        &|p| matches!(p, Proof::CosSubstitution { .. }),
        &|p| {
            if let Proof::CosSubstitution { t_lo, .. } = p {
                *t_lo = "0".into();
            }
        },
    );
    let (at, _, reason) = rejected(&c);
    assert_eq!(at, step);
    assert!(reason.contains("cos maps the bounds"), "{reason}");
}

#[test]
fn a_dropped_side_condition_is_rejected() {
    // The factor of Blinn–Phong's BRDF lobe has the denominator 8π(n + 2^(−n/2)), zero at −2
    // and −4: dropping −4 from the last step's exclusions leaves a zero unaccounted for.
    let mut c = certificate(Lobe::BlinnPhongBrdf);
    let last = c.steps.last_mut().unwrap();
    assert_eq!(last.domain.excluded, ["-2", "-4"]);
    last.domain.excluded.retain(|x| x != "-4");
    let step = last.step;
    let (at, fact, reason) = rejected(&c);
    assert_eq!((at, fact.as_str()), (step, "a denominator"));
    assert!(reason.contains("may vanish"), "{reason}");
    // Phong's integrals converge for n > −1 only: a claim for all n is rejected.
    let mut c = certificate(Lobe::Phong);
    let s = c
        .steps
        .iter_mut()
        .find(|s| s.domain.lower_bound.is_some())
        .unwrap();
    s.domain.lower_bound = None;
    let step = s.step;
    let (at, fact, reason) = rejected(&c);
    assert_eq!((at, fact.as_str()), (step, "a convergence condition"));
    assert!(reason.contains("n > -1"), "{reason}");
}

#[test]
fn a_canonical_form_with_one_coefficient_changed_is_rejected() {
    let mut c = certificate(Lobe::PhongBrdf);
    // The last step's right side is F(n) = (n + 2)/(2π): change its constant term.
    let last = c.steps.last_mut().unwrap();
    let step = last.step;
    fn first_constant(n: &mut Node) -> Option<&mut Vec<String>> {
        match n {
            Node::Constant { value } => value.first_mut().map(|t| &mut t.num),
            Node::Sum { terms: v } | Node::Product { factors: v } => {
                v.iter_mut().find_map(first_constant)
            }
            Node::Quotient { num, den } => first_constant(num).or_else(|| first_constant(den)),
            Node::Negation { of } => first_constant(of),
            Node::Named { value, .. } => first_constant(value),
            _ => None,
        }
    }
    let num = first_constant(&mut last.rhs).unwrap();
    num[0] = format!("{}1", num[0]);
    let (at, fact, reason) = rejected(&c);
    assert_eq!((at, fact.as_str()), (step, "the two sides"));
    assert!(reason.contains("differ"), "{reason}");
}

/// The Lean export states one theorem per certified step with the claimed domain as hypotheses,
/// its brackets balance, and its `sorry` count is the one its header states.
#[test]
fn the_lean_export_states_every_certified_step() {
    use brdfnorm::report::lean::file;
    let certs: Vec<Certificate> = Lobe::ALL.into_iter().map(certificate).collect();
    let (lean, sorries) = file(&certs);
    let total: usize = certs.iter().map(|c| c.steps.len()).sum();
    assert_eq!(lean.matches("\ntheorem ").count(), total);
    assert!(lean.contains(&format!("-- {total} theorems, {sorries} left as sorry")));
    assert_eq!(lean.matches("\n  sorry").count(), sorries);
    assert!(sorries <= total);
    for c in &certs {
        for s in &c.steps {
            let name = format!(
                "theorem {}_step_{} (n : ℝ)",
                c.derivation.replace('-', "_"),
                s.step
            );
            let at = lean.find(&name).unwrap_or_else(|| panic!("{name}"));
            let head = &lean[at..at + lean[at..].find(":=").unwrap()];
            if let Some(l) = &s.domain.lower_bound {
                assert!(head.contains(&format!("(h_lb : ({l} : ℝ) < n)")), "{head}");
            }
            for x in &s.domain.excluded {
                assert!(head.contains(&format!("n ≠ ({x} : ℝ)")), "{head}");
            }
        }
    }
    for (open, close) in [('(', ')'), ('[', ']'), ('{', '}')] {
        assert_eq!(
            lean.matches(open).count(),
            lean.matches(close).count(),
            "{open}{close}"
        );
    }
    assert!(!lean.contains('«'), "an atom without a Lean name");
    assert!(lean.contains("∫ t in (0 : ℝ)..(1 : ℝ)") && lean.contains("Real.pi / 2"));
}
