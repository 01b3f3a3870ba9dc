//! The typesetter is the inverse of the LaTeX reader: every formula it writes parses back to the
//! tree it came from — over random chains of the class and every built-in derivation step.

use brdfnorm::derivation::document::Kind;
use brdfnorm::derivation::file::parse_document;
use brdfnorm::derivation::parser::{Ast, Dialect, parse_expr, parse_expr_in};
use brdfnorm::derivation::user::{Options, check_file_with};
use brdfnorm::derivation::{builtin, check, random};
use brdfnorm::lobe::Lobe;
use brdfnorm::report::typeset::{latex, present};

/// The presented tree equals the given one for all n, as the kernel decides: a two-line chain
/// `E = a`, `= present(a)` whose step must hold (symbolically where the class allows, else
/// exactly at n = −2..=6 and numerically).
fn presented_equal(a: &Ast) {
    let p = present(a);
    if &p == a {
        return;
    }
    let src = format!("n: real\n\nE = {a}\n  = {p}\n");
    let f = parse_document(src.as_bytes(), Kind::Deriv, None).unwrap();
    let mut opt = Options::new((-2, 6), 20);
    opt.seed = 7;
    let r = check_file_with("t", &f, &opt);
    assert!(
        r.lines.iter().all(|l| l.verdict.holds()),
        "{src}\n{:?}",
        r.lines
    );
}

fn back(a: &Ast) -> Ast {
    let tex = latex(a);
    let dialect = Dialect {
        latex: true,
        ..Default::default()
    };
    parse_expr_in(&tex, &dialect).unwrap_or_else(|e| panic!("{tex}\ndoes not parse: {e}"))
}

/// The expression of a chain line: after the claim's name and its `=`, or after a leading `=`.
fn rhs(line: &str) -> Option<&str> {
    let t = line.trim();
    if t.is_empty() || t.starts_with('#') || t.starts_with("n:") {
        return None;
    }
    match t.strip_prefix('=') {
        Some(r) => Some(r),
        None => t.split_once(" = ").map(|(_, r)| r),
    }
}

#[test]
fn random_chains_round_trip() {
    let mut seen = 0;
    for seed in 0..400 {
        let c = random::chain(seed);
        for line in c.text.lines() {
            let Some(src) = rhs(line) else { continue };
            let Ok(a) = parse_expr(src) else { continue };
            assert_eq!(back(&a), present(&a), "seed {seed}: {src}\n{}", latex(&a));
            // The kernel's check of the reordering, on a tenth of the chains (it costs a
            // derivation check each; the built-in steps are all checked below).
            if seed % 10 == 0 {
                presented_equal(&a);
            }
            seen += 1;
        }
    }
    assert!(seen > 1000, "only {seen} formulas");
}

#[test]
fn every_builtin_step_round_trips() {
    for lobe in Lobe::ALL {
        let d = builtin::derivation(lobe).unwrap();
        let r = check::check(&d, &check::CheckConfig::symbolic_only(), None);
        for st in &r.steps {
            let a = parse_expr(&st.expr).unwrap_or_else(|e| panic!("{}: {e}", st.expr));
            presented_equal(&a);
            assert_eq!(
                back(&a),
                present(&a),
                "{lobe} step {}: {}\n{}",
                st.number,
                st.expr,
                latex(&a)
            );
        }
    }
}

#[test]
fn typesets_as_a_mathematician_would() {
    let t = |s: &str| latex(&parse_expr(s).unwrap());
    assert_eq!(
        t("((1 + t)/2)^(n/2)"),
        "\\left(\\frac{1 + t}{2}\\right)^{n/2}"
    );
    assert_eq!(t("2^(-n/2)"), "2^{-n/2}");
    // A quotient of two symbols as a function's argument stays on the line, as in
    // tests/data/hand/blinn-phong-brdf.tex.
    assert_eq!(t("cos(theta/2)^n"), "\\cos^{n}(\\theta/2)");
    // Exponents are never stacked; parentheses grow only around tall content.
    assert_eq!(
        t("((1+t)/2)^((n+2)/2)"),
        "\\left(\\frac{1 + t}{2}\\right)^{(n + 2)/2}"
    );
    assert_eq!(
        t("(n+2)*(n+4)/(8*pi*(n + 2^(-n/2)))"),
        "\\frac{(n + 2)(n + 4)}{8\\pi\\,(n + 2^{-n/2})}"
    );
    assert_eq!(
        t("sqrt((1 + cos(theta))/2)"),
        "\\sqrt{\\frac{1 + \\cos\\theta}{2}}"
    );
    assert_eq!(
        t("[t^(n + 1)/(n + 1)]_0^1"),
        "\\left[\\frac{t^{n + 1}}{n + 1}\\right]_{0}^{1}"
    );
    // A subscripted name reads back as one name.
    let a = parse_expr("Iₙ + 1").unwrap();
    assert_eq!(latex(&a), "I_{n} + 1");
    assert_eq!(back(&a), a);
    // Two capitals are unit vectors in a rendering text: their product is a dot product, and
    // reads back as the same product.
    let rv = parse_expr("R*V").unwrap();
    assert_eq!(latex(&rv), "R \\cdot V");
    assert_eq!(back(&rv), rv);
    assert!(!t("R*t").contains("cdot"));
    // The canonical factor order of tests/data/hand/blinn-phong-brdf.tex.
    assert_eq!(
        t("[4/(n+2)*((1+t)/2)^((n+2)/2)*t]_0^1"),
        "\\left[\\frac{4t}{n + 2}\\left(\\frac{1 + t}{2}\\right)^{(n + 2)/2}\\right]_{0}^{1}"
    );
}

/// Every fact of a built-in step is typeset from its typed values: its words are the fact's, and
/// no formula of the kernel's falls back to text (a `=`, `^` or `∫` in a word run would be one).
#[test]
fn every_builtin_fact_is_set_as_formulas() {
    use brdfnorm::report::math_box::Inline;
    use brdfnorm::report::typeset::fact_prose;
    let mut facts = 0;
    for lobe in Lobe::ALL {
        for st in builtin::derivation(lobe).unwrap().steps {
            for f in &st.facts {
                facts += 1;
                for piece in fact_prose(f).0 {
                    match piece {
                        Inline::Text(t) => assert!(
                            !t.contains(['=', '^', '∫', '↦']),
                            "{lobe}: the fact {f} left {t:?} as words"
                        ),
                        Inline::Math(_) => {}
                    }
                }
            }
        }
    }
    // Phong: lobe, Iₙ, by parts, the vanishing cosine, reappears, substitutes (×2 lobes); the
    // Blinn–Phong chains add the half-angle range, the bounds and the power rule.
    assert!(facts >= 20, "{facts} facts");
}
