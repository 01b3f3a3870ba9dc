//! The independent checker accepts the certificates of the four built-in derivations and of every
//! step `check` proves for all n in the examples and the corpus, and rejects each kind of
//! corrupted fact at that fact: an antiderivative off by a constant factor or with a changed
//! power, a Jacobian's sign, a bound's image, a map that turns, a base that is not positive, a
//! dropped side condition, a changed coefficient, a wrong bracket.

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
        Proof::Substitution { then, .. } => antiderivative(then),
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
    let step = mutate_proof(&mut c, &|p| matches!(p, Proof::Substitution { .. }), &|p| {
        if let Proof::Substitution { g, .. } = p {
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
    });
    let (at, fact, reason) = rejected(&c);
    assert_eq!(at, step);
    assert!(fact.contains("dθ"), "{fact}");
    assert!(reason.contains("g(u)·u′"), "{reason}");
}

#[test]
fn a_wrong_image_of_a_bound_is_rejected() {
    let mut c = certificate(Lobe::BlinnPhong);
    let step = mutate_proof(&mut c, &|p| matches!(p, Proof::Substitution { .. }), &|p| {
        if let Proof::Substitution { z_lo, .. } = p {
            *z_lo = "0".into();
        }
    });
    let (at, _, reason) = rejected(&c);
    assert_eq!(at, step);
    assert!(
        reason.contains("maps the bound 0 elsewhere than 0"),
        "{reason}"
    );
}

#[test]
fn a_dropped_side_condition_is_rejected() {
    // Blinn–Phong's BRDF lobe integrates to power-rule values over n + 2 and n + 4: a step that
    // holds such a value and drops −4 from its exclusions leaves a zero unaccounted for.
    let mut c = certificate(Lobe::BlinnPhongBrdf);
    let s = c
        .steps
        .iter_mut()
        .find(|s| s.domain.excluded == ["-2", "-4"])
        .unwrap();
    s.domain.excluded.retain(|x| x != "-4");
    let step = s.step;
    let (at, fact, reason) = rejected(&c);
    assert_eq!((at, fact.as_str()), (step, "a denominator"));
    assert!(reason.contains("vanishes at n = -4"), "{reason}");
    // The last step's sides are undefined, as written, at −2 and −4 (0/0): where a side is
    // undefined the step claims nothing, so its exclusions there are not needed.
    let mut c = certificate(Lobe::BlinnPhongBrdf);
    c.steps.last_mut().unwrap().domain.excluded.clear();
    assert!(check(&c).is_ok());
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
    assert!(lean.contains("∫ t in (0 : ℝ)..(1 : ℝ)") && lean.contains("((1/2 : ℝ) * Real.pi)"));
}

fn user_certificate(path: &str) -> Certificate {
    use brdfnorm::derivation::{document, file, user};
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    let bytes = std::fs::read(&p).unwrap();
    let kind = document::Kind::of_path(path);
    let parsed = file::parse_document(&bytes, kind, None).unwrap();
    let mut opt = user::Options::new((0, 4), 15);
    opt.seed = 1;
    user::certificate(&user::check_file_with(path, &parsed, &opt))
}

/// Every step of the examples and of both corpora that `check` shows proved for all n carries a
/// certificate, and the checker accepts every one; the only steps not carried are lines
/// identical as written to the line before that the kernel cannot read (nothing to re-derive).
#[test]
fn every_symbolic_verdict_of_the_examples_and_the_corpus_is_certified_and_accepted() {
    use std::process::Command;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["examples/derivations", "tests/corpus", "tests/corpus/real"] {
        for e in std::fs::read_dir(root.join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.is_file() && p.file_name().is_some_and(|n| n != "SOURCES.md") {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(files.len() >= 90, "{} files", files.len());
    let dir = std::env::temp_dir().join(format!("brdfnorm-certs-{}", std::process::id()));
    let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .arg("check")
        .args(&files)
        .args([
            "--seed",
            "1",
            "--n",
            "0..=4",
            "--digits",
            "15",
            "--skip-unreadable",
            "--json",
        ])
        .arg("--certificate")
        .arg(&dir)
        .output()
        .unwrap();
    let reports: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let mut proved = 0;
    let mut out_of_class = std::collections::BTreeSet::new();
    for f in reports.as_array().unwrap() {
        for l in f["lines"].as_array().unwrap() {
            if l["verdict"]["verdict"] == "holds" && l["verdict"]["strength"] == "symbolic" {
                proved += 1;
                if l["in_class"] == false {
                    let name = std::path::Path::new(f["path"].as_str().unwrap());
                    out_of_class.insert((
                        name.file_name().unwrap().to_owned(),
                        l["line"].as_u64().unwrap(),
                    ));
                }
            }
        }
    }
    let (mut steps, mut uncertified) = (0, 0);
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        let c: Certificate = serde_json::from_slice(&std::fs::read(&p).unwrap()).unwrap();
        let ok = check(&c).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        steps += ok.steps;
        uncertified += ok.uncertified;
        for u in &c.uncertified {
            let name = p
                .file_name()
                .unwrap()
                .to_string_lossy()
                .replace(".cert.json", "");
            assert!(
                out_of_class.contains(&(name.clone().into(), u.step as u64)),
                "{name}: line {} is not carried: {}",
                u.step,
                u.reason
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(proved >= 300, "{proved} symbolic verdicts");
    assert_eq!(steps + uncertified, proved);
    assert!(uncertified <= out_of_class.len());
}

/// The first integral node of a certificate's steps, with the step's number.
fn first_integral(c: &mut Certificate) -> (usize, &mut Node) {
    fn find(n: &mut Node) -> Option<&mut Node> {
        match n {
            Node::Integral { .. } => Some(n),
            Node::Sum { terms: v } | Node::Product { factors: v } => v.iter_mut().find_map(find),
            Node::Quotient { num, den } => find(num).or_else(move || find(den)),
            Node::Negation { of } | Node::Named { value: of, .. } => find(of),
            _ => None,
        }
    }
    c.steps
        .iter_mut()
        .find_map(|s| {
            let step = s.step;
            find(&mut s.lhs)
                .or_else(|| find(&mut s.rhs))
                .map(|n| (step, n))
        })
        .expect("an integral")
}

#[test]
fn a_user_chains_wrong_antiderivative_is_rejected_at_its_line() {
    // A substitution u = (1 + cos θ)/2 route, integrals in u and in θ.
    let mut c = user_certificate("tests/corpus/ok-blinn-phong-nocos-u.tex");
    assert!(check(&c).is_ok());
    let (step, n) = first_integral(&mut c);
    let Node::Integral {
        proof: Proof::Antiderivative { antiderivative },
        ..
    } = n
    else {
        panic!("a user integral is proved by an antiderivative")
    };
    // One power's rate in n changed: F′ is no longer f.
    let e = &mut antiderivative[0].factors[0].e[0];
    *e = if e == "1" { "2".into() } else { "1".into() };
    let (at, fact, reason) = rejected(&c);
    assert_eq!(at, step);
    assert!(fact.starts_with('∫'), "{fact}");
    assert!(reason.contains("derivative"), "{reason}");
}

#[test]
fn a_user_chains_wrong_bracket_is_rejected_at_its_line() {
    let mut c = user_certificate("examples/derivations/phong.deriv");
    assert!(check(&c).is_ok());
    fn bracket(n: &mut Node) -> Option<&mut Vec<brdfnorm::certificate::format::Monomial>> {
        match n {
            Node::Bracket { f, .. } => Some(f),
            Node::Sum { terms: v } | Node::Product { factors: v } => v.iter_mut().find_map(bracket),
            Node::Quotient { num, den } => bracket(num).or_else(move || bracket(den)),
            Node::Negation { of } | Node::Named { value: of, .. } => bracket(of),
            _ => None,
        }
    }
    let (step, f) = c
        .steps
        .iter_mut()
        .find_map(|s| {
            let step = s.step;
            bracket(&mut s.rhs)
                .or_else(|| bracket(&mut s.lhs))
                .map(|f| (step, f))
        })
        .expect("a bracket");
    // [2·F] for [F].
    for m in f.iter_mut() {
        let c = m.c.clone();
        m.c.extend(c);
    }
    let (at, fact, reason) = rejected(&c);
    assert_eq!((at, fact.as_str()), (step, "the two sides"));
    assert!(reason.contains("differ"), "{reason}");
}

/// ∫₀¹ tⁿ dt = 1/(n + 1), n > −1, with the bounds and the map given as JSON.
fn power_rule(lo: &str, hi: &str) -> String {
    format!(
        r#"{{"format": "brdfnorm-certificate", "version": 2, "derivation": "t",
        "steps": [{{"step": 1, "subject": "I", "domain": {{"lower_bound": "-1", "excluded": []}},
        "lhs": {{"node": "integral", "var": "t", "lo": "{lo}", "hi": "{hi}",
          "f": [{{"c": [{{"num": ["1"]}}], "factors": [{{"of": "v", "a": "0", "b": "1", "e": ["1", "0"]}}]}}],
          "proof": {{"by": "antiderivative", "antiderivative":
            [{{"c": [{{"num": ["1"], "den": ["1", "1"]}}], "factors": [{{"of": "v", "a": "0", "b": "1", "e": ["1", "1"]}}]}}]}}}},
        "rhs": {{"node": "constant", "value": [{{"num": ["1"], "den": ["1", "1"]}}]}}}}]}}"#
    )
}

#[test]
fn a_power_of_a_base_that_is_not_positive_between_the_bounds_is_rejected() {
    let ok: Certificate = serde_json::from_str(&power_rule("0", "1")).unwrap();
    assert_eq!(check(&ok).unwrap().steps, 1);
    // From −1, tⁿ is not real for non-integer n: the claim is rejected at the integral.
    let wrong: Certificate = serde_json::from_str(&power_rule("-1", "1")).unwrap();
    let (at, fact, reason) = rejected(&wrong);
    assert_eq!(at, 1);
    assert!(fact.starts_with("∫_-1^1"), "{fact}");
    assert!(reason.contains("not shown > 0"), "{reason}");
}

#[test]
fn a_substitution_whose_map_turns_on_the_interval_is_rejected() {
    // t = cos 4θ over [0, π/2] turns at π/4: the substitution rule is not applied there.
    let mut c = certificate(Lobe::Phong);
    let step = mutate_proof(&mut c, &|p| matches!(p, Proof::Substitution { .. }), &|p| {
        if let Proof::Substitution { map, .. } = p {
            map.k = "4".into();
        }
    });
    let (at, _, reason) = rejected(&c);
    assert_eq!(at, step);
    assert!(reason.contains("not monotone"), "{reason}");
}

/// One step `lhs = rhs` with no domain, as JSON.
fn one_step(lhs: &str, rhs: &str) -> String {
    format!(
        r#"{{"format": "brdfnorm-certificate", "version": 2, "derivation": "x",
        "steps": [{{"step": 1, "subject": "I", "domain": {{"lower_bound": null, "excluded": []}},
        "lhs": {lhs}, "rhs": {rhs}}}]}}"#
    )
}

fn from_json(json: &str) -> Certificate {
    serde_json::from_str(json).unwrap_or_else(|e| panic!("{e}\n{json}"))
}

/// The false certificates of an independent review (one each for the holes it found), all
/// rejected: F = v + v·(2v)⁻¹, which is v + ½, "proved" ∫₀¹ 1 dt = 3/2 when its value at 0 took
/// the first vanishing base only; F = v^(n+1)·(2v)⁻¹ = vⁿ/2 evading the convergence condition;
/// 2^(2³²) read as 1; π to a power beyond i64's reach.
#[test]
fn the_reviews_false_certificates_are_rejected() {
    let v = |b: &str, e0: &str, e1: &str| {
        format!(r#"{{"of": "v", "a": "0", "b": "{b}", "e": ["{e0}", "{e1}"]}}"#)
    };
    let integral = |f: &str, anti: &str| {
        format!(
            r#"{{"node": "integral", "var": "t", "lo": "0", "hi": "1", "f": {f},
            "proof": {{"by": "antiderivative", "antiderivative": {anti}}}}}"#
        )
    };
    let one = r#"[{"num": ["1"]}]"#;
    let constant = |c: &str| format!(r#"{{"node": "constant", "value": [{{"num": ["{c}"]}}]}}"#);
    // ∫₀¹ 1 dt = 3/2: F(0) is ½, not 0.
    let anti = format!(
        r#"[{{"c": {one}, "factors": [{}]}}, {{"c": {one}, "factors": [{}, {}]}}]"#,
        v("1", "0", "1"),
        v("1", "0", "1"),
        v("2", "0", "-1")
    );
    let f = format!(r#"[{{"c": {one}, "factors": []}}]"#);
    let c = from_json(&one_step(&integral(&f, &anti), &constant("3/2")));
    let (at, fact, _) = rejected(&c);
    assert_eq!((at, fact.as_str()), (1, "the two sides"));
    // The same F gives the true value 1.
    let c = from_json(&one_step(&integral(&f, &anti), &constant("1")));
    assert_eq!(check(&c).unwrap().steps, 1);
    // ∫₀¹ (n/2)·v^(n−1) dv = ½ for n > −1: F = vⁿ/2 needs n > 0 at 0.
    let anti = format!(
        r#"[{{"c": {one}, "factors": [{}, {}]}}]"#,
        v("1", "1", "1"),
        v("2", "0", "-1")
    );
    let f = format!(
        r#"[{{"c": [{{"num": ["0", "1/2"]}}], "factors": [{}]}}]"#,
        v("1", "1", "-1")
    );
    let json = one_step(&integral(&f, &anti), &constant("1/2"))
        .replace(r#""lower_bound": null"#, r#""lower_bound": "-1""#);
    let (_, fact, reason) = rejected(&from_json(&json));
    assert_eq!(fact, "a convergence condition");
    assert!(reason.contains("n > 0"), "{reason}");
    // 2^(2³²) = 1.
    let huge = r#"{"node": "constant", "value": [{"num": ["1"], "two": ["0", "4294967296"]}]}"#;
    let (_, fact, _) = rejected(&from_json(&one_step(huge, &constant("1"))));
    assert_eq!(fact, "the two sides");
    // π^(2⁶²)·π^(2⁶²) is refused before it is multiplied.
    let pi = r#"{"node": "constant", "value": [{"num": ["1"], "pi": 4611686018427387904}]}"#;
    let prod = format!(r#"{{"node": "product", "factors": [{pi}, {pi}]}}"#);
    let (_, fact, reason) = rejected(&from_json(&one_step(&prod, &constant("1"))));
    assert_eq!(fact, "a constant");
    assert!(reason.contains("beyond"), "{reason}");
    // A misspelled field is not read as an absent one: `factor` for `factors` would make a
    // monomial a constant.
    let typo = one_step(
        &integral(
            &format!(r#"[{{"c": {one}, "factor": [{}]}}]"#, v("1", "1", "0")),
            "[]",
        ),
        &constant("1"),
    );
    assert!(serde_json::from_str::<Certificate>(&typo).is_err());
}
