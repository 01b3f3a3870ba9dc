//! Every failure quoted in the issue on reading derivations as people write them, as a test: the
//! forms that were refused now read and check, and the false steps that were accepted, or the
//! true ones that were refuted, get the right verdict.

mod common;

use brdfnorm::derivation::check::Strength;
use brdfnorm::derivation::document::Kind;
use brdfnorm::derivation::file::{parse_document, parse_file};
use brdfnorm::derivation::user::Verdict;
use std::process::Command;

use common::check_kind;

fn check(src: &str) -> Vec<(usize, Verdict)> {
    check_kind(src, Kind::Deriv)
}

fn proved(v: &Verdict) -> bool {
    matches!(
        v,
        Verdict::Holds {
            strength: Strength::Symbolic,
            ..
        }
    )
}

/// Every step of the chain is proved for all n.
fn all_proved(src: &str) {
    let r = check(src);
    for (line, v) in &r {
        assert!(
            *v == Verdict::Definition || proved(v),
            "line {line}: {v:?}\n{src}"
        );
    }
}

#[test]
fn any_integration_variable_and_route_is_proved() {
    all_proved("n: real > -1\nE = 2π ∫_0^{π/2} cos^n θ sin θ dθ = 2π ∫_0^1 x^n dx = 2π/(n+1)\n");
    all_proved("n: real > -1\nE = 2π ∫_0^1 μ^n dμ = 2π/(n+1)\n");
    all_proved(
        "n: real\nE = 2π ∫_0^{π/2} cos^n(θ/2) cos θ sin θ dθ\n  = 4π ∫_0^{π/4} cos^n h cos(2h) sin(2h) dh\n  = 8π ∫_{1/√2}^1 c^(n+1)(2c² − 1) dc\n  = 8π(n + 2^(−n/2))/((n+2)(n+4))\n",
    );
    all_proved(
        "n: real\nE = 2π ∫_0^1 ((1+t)/2)^(n/2) t dt\n  = 4π ∫_{1/2}^1 u^(n/2)(2u − 1) du\n  = 4π ([2 u^(n/2+2)/(n/2+2)]_{1/2}^1 − [u^(n/2+1)/(n/2+1)]_{1/2}^1)\n  = 8π(n + 2^(−n/2))/((n+2)(n+4))\n",
    );
}

#[test]
fn function_powers_and_glued_arguments_read() {
    all_proved("n: real\nA = ∫_0^{π/4} (2 cos² h − 1) sin h dh = ∫_0^{π/4} cos(2h) sin h dh\n");
    all_proved("n: real\nB = ∫_0^{π/2} cos²(θ/2) sinθ dθ = ∫_0^{π/2} (1 + cosθ)/2 · sinθ dθ\n");
    all_proved("n: real\nC = ∫_0^{π/2} cos²θ sinθ dθ = 1/3\n");
    // An identity in a free variable is sampled numerically.
    let r = check("n: real\nG = 2 cos² h − 1 = cos(2h)\n");
    assert!(matches!(r[1].1, Verdict::Holds { .. }), "{:?}", r[1]);
}

#[test]
fn a_chain_on_one_line_is_a_claim_and_steps() {
    let f =
        parse_file(b"n: real > -1\nE = 2\xcf\x80/(n+1)\nF = 1/E = (n+1)/(2\xcf\x80)\n").unwrap();
    assert_eq!(f.claims[1].lines.len(), 2);
    all_proved("n: real > -1\nE = 2π/(n+1)\nF = 1/E = (n+1)/(2π)\n");
}

#[test]
fn latex_reads_and_a_wrong_latex_step_is_false_at_its_line() {
    let tex = "% n: real > -1\n\\begin{align}\nE &= \\int_0^{\\pi/2} \\cos^n\\theta \\sin\\theta \\, d\\theta \\\\\n  &= \\frac{1}{n+1} \\\\\n  &= \\frac{2}{n+1}\n\\end{align}\n";
    let r = check_kind(tex, Kind::Tex);
    assert!(proved(&r[1].1), "{:?}", r[1]);
    assert_eq!(r[2].0, 5);
    assert!(matches!(r[2].1, Verdict::False { .. }), "{:?}", r[2]);
    let md = "<!-- n: real > -1 -->\n$$\nE = \\frac{2\\pi}{n+1} = \\frac{2\\pi}{n+2}\n$$\n";
    let r = check_kind(md, Kind::Markdown);
    assert_eq!(r[1].0, 3);
    assert!(matches!(r[1].1, Verdict::False { .. }));
}

#[test]
fn published_sample_points_no_longer_fool_the_fallback() {
    // False at every integer but 1, 5 and 12 — the points the checker once used for integer domains.
    let r = check("n: integer >= 0\nA = 2π/(n+1)\n  = 2π/(n+1) + (n−1)(n−5)(n−12)·sin(1)²\n");
    assert!(matches!(r[1].1, Verdict::False { .. }), "{:?}", r[1]);
}

#[test]
fn identical_overflowing_lines_hold_by_identity() {
    let r = check("n: real > 0\nA = 3^(3^(3^n))\n  = 3^(3^(3^n))\n");
    assert!(proved(&r[1].1), "{:?}", r[1]);
}

#[test]
fn one_mistake_is_reported_once() {
    let r = check("n: real > -1\nE = 2π/(n+1)\n  = 2π/(n+2)\n  = 2π/(n+1)\n");
    assert!(matches!(r[1].1, Verdict::False { .. }));
    match &r[2].1 {
        Verdict::Holds { against, .. } => assert_eq!(*against, 2),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_step_nothing_checked_is_never_a_pass() {
    // ∫ sin^(−1/2) θ cos θ dθ = 2: an integrable singularity, now in the class.
    let r = check("n: real\nE = ∫_0^{π/2} sin^(-1/2) θ cos θ dθ\n  = n\n");
    assert!(matches!(r[1].1, Verdict::False { .. }), "{:?}", r[1]);
    let r = check("n: real\nE = ∫_0^{π/2} sin^(-1/2) θ cos θ dθ\n  = 2\n");
    assert!(proved(&r[1].1), "{:?}", r[1]);
    let r = check("n: real\nE = ∫_0^{π/2} cos^(-1/2) θ sin θ dθ\n  = 2\n");
    assert!(proved(&r[1].1), "{:?}", r[1]);
    // Undecidable (a free name in a function we do not model): undecided, exit 1, with a reason.
    let r = check(
        "n: real\nE = exp(exp(exp(exp(n))))\n  = exp(exp(exp(exp(n)))) + 1/exp(exp(exp(exp(n))))\n",
    );
    assert!(!r[1].1.holds(), "{:?}", r[1]);
}

#[test]
fn the_exponent_limit_cannot_be_stepped_over() {
    let r = check("n: integer >= 0\nA = 2^(100001 n)\n  = 2^(100001 n) + n\n");
    match &r[1].1 {
        Verdict::Undecided { reason, .. } => assert!(reason.contains("limit"), "{reason}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn fractional_powers_at_exact_bounds_are_not_nan() {
    for e in ["n/3 - 1/6", "n/4 + 1/4", "n/6"] {
        let src = format!(
            "n: real > 1\nA = [−cos^({e}) θ]_0^{{π/2}}\n  = [−cos^({e}) θ]_0^{{π/2}} + 0\n  = 1\n"
        );
        let r = check(&src);
        assert!(r[1].1.holds() && r[2].1.holds(), "{e}: {r:?}");
    }
    // Outside the class (θ² beside cos θ), evaluated numerically with cos(π/2) = 0 exactly.
    let r = check("n: real > 1\nA = [θ^2 − cos^(n/3 − 1/6) θ]_0^{π/2}\n  = π^2/4 + 1\n");
    assert!(matches!(r[1].1, Verdict::Holds { .. }), "{:?}", r[1]);
}

#[test]
fn a_pole_in_an_integer_domain_is_not_a_refutation() {
    let r = check("n: integer >= 1\nA = 1/(n−1) + sqrt(3)\n  = (1 + sqrt(3)(n − 1))/(n − 1)\n");
    assert!(matches!(r[1].1, Verdict::Holds { .. }), "{:?}", r[1]);
}

#[test]
fn a_long_flat_sum_does_not_overflow_the_stack() {
    // Run on a thread with a small stack: no recursion on the length of a line.
    let handle = std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(|| {
            let sum = vec!["n"; 3179].join(" + ");
            let src = format!("n: real\nA = {sum}\n  = 3179 n\n");
            check(&src)
        })
        .unwrap();
    let r = handle.join().expect("no stack overflow");
    assert!(proved(&r[1].1), "{:?}", r[1]);
}

#[test]
fn a_numeric_pass_states_its_resolution() {
    let r = check("n: real > 0\nA = exp(n)\n  = exp(n) + 10^(-40)\n");
    match &r[1].1 {
        Verdict::Holds {
            detail, strength, ..
        } => {
            assert_eq!(*strength, Strength::Numeric);
            assert!(detail.starts_with("agrees to 30 digits at "), "{detail}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_step_true_only_at_integers_is_false_under_a_real_domain() {
    let r = check("n: real > 0\nA = 2^n · cos(π n)^2\n  = 2^n\n");
    assert!(matches!(r[1].1, Verdict::False { .. }), "{:?}", r[1]);
    let r = check("n: integer >= 0\nA = 2^n · cos(π n)^2\n  = 2^n\n");
    assert!(matches!(r[1].1, Verdict::Holds { .. }), "{:?}", r[1]);
}

#[test]
fn outside_the_class_is_said_with_its_reason() {
    // cosⁿθ on [π/2, π] is not real for non-integer n; under an integer domain it is exact.
    let r = check("n: integer >= 0\nA = ∫_{π/2}^{π} cos^n θ sin θ dθ\n  = (−1)^n/(n+1)\n");
    assert!(r[1].1.holds(), "{:?}", r[1]);
    let r = check("n: integer >= 0\nA = ∫_{π/2}^{π} cos^n θ sin θ dθ\n  = 1/(n+1)\n");
    match &r[1].1 {
        Verdict::False { witness, .. } => assert_eq!(witness.as_ref().unwrap().n, "1"),
        other => panic!("{other:?}"),
    }
}

fn cli(args: &[&str], stdin_file: Option<(&str, &str)>) -> (i32, String) {
    let dir = std::env::temp_dir().join(format!("brdfnorm-reg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_brdfnorm"));
    cmd.arg("check");
    if let Some((name, text)) = stdin_file {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        cmd.arg(&p);
    }
    cmd.args(args);
    let o = cmd.output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr),
    )
}

#[test]
fn require_seed_and_domain_on_the_command_line() {
    let numeric = "n: real > 0\nA = exp(n)\n  = exp(n)*1\n";
    let (code, out) = cli(&["--seed", "3"], Some(("a.deriv", numeric)));
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("--seed 3"), "{out}");
    let (code, out) = cli(
        &["--require", "symbolic", "--seed", "3"],
        Some(("a.deriv", numeric)),
    );
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("--require symbolic"), "{out}");
    // The same seed gives the same JSON (the points and the verdict).
    let a = cli(&["--seed", "9", "--json"], Some(("b.deriv", numeric))).1;
    let b = cli(&["--seed", "9", "--json"], Some(("b.deriv", numeric))).1;
    assert_eq!(a, b);
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v[0]["seed"], 9);
    // --domain overrides the file's: 1/(n+1) = 1/(n+1)·(n+2)/(n+2) holds, over integers.
    let (code, out) = cli(
        &["--domain", "integer >= 0"],
        Some(("c.deriv", "A = 2^n · cos(π n)^2\n  = 2^n\n")),
    );
    assert_eq!(code, 0, "{out}");
    let (code, out) = cli(&["--domain", "complex"], Some(("c.deriv", "A = 1 = 1\n")));
    assert_eq!(code, 2, "{out}");
    assert!(out.starts_with("brdfnorm: --domain"), "{out}");
}

#[test]
fn documents_point_at_their_own_lines() {
    let tex = "\\documentclass{article}\n\\begin{document}\n% n: real > -1\n\\[ E = \\frac{2\\pi}{n+1} = \\frac{2\\pi}{n+1} \\cdot \\frac{n+3}{n+2} \\]\n\\end{document}\n";
    let (code, out) = cli(&["--seed", "1"], Some(("d.tex", tex)));
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("d.tex:4:27: error: this step does not hold"),
        "{out}"
    );
    // Math that does not parse is reported at its line and column as not read; a file none of
    // whose math could be read exits 2.
    let (code, out) = cli(&[], Some(("e.md", "$$\nE = \\foo{2}\n$$\n")));
    assert_eq!(code, 2, "{out}");
    assert!(
        out.contains("e.md:2:5: error: not read: unknown LaTeX command '\\foo'"),
        "{out}"
    );
}

#[test]
fn found_by_the_fuzzer_an_html_comment_that_closes_on_its_own_dashes() {
    // `<!--->` once sliced the text backwards (a panic); it is an unclosed comment.
    for md in ["<!--->\n$$ E = 1 = 1 $$\n", "<!--", "<!---->$$E = 2 = 2$$"] {
        let _ = parse_document(md.as_bytes(), Kind::Markdown, None);
    }
}

#[test]
fn found_by_the_fuzzer_a_huge_angle_bound_is_refused_not_cut_into_pieces() {
    // The interval was cut at each of ~10⁹⁶ turning points (out of memory); now it is a limit.
    let r = check(
        "n: real\nA = ∫_0^{7777777777777777777777777777π} cos^(n+1) h cos(2h) sin h dh\n  = 1\n",
    );
    assert!(!r[1].1.holds(), "{:?}", r[1]);
}

#[test]
fn a_statement_of_the_solid_angle_measure_is_noted_not_refused() {
    use brdfnorm::derivation::file::parse_document;
    let md = "$$ d\\omega = \\sin\\theta\\,d\\theta\\,d\\phi $$\n$$ d\\omega_i = \\sin(\\theta_i) d\\phi_i d\\theta_i $$\n$$ dA = \\sin\\theta\\,d\\theta $$\n";
    let f = parse_document(md.as_bytes(), Kind::Markdown, None).unwrap();
    assert_eq!(f.measures.len(), 2, "{:?}", f.measures);
    assert!(f.measures[1].reason.starts_with("dω_i = sin θ dθ dφ"));
    // A measure that is not the solid angle's is not read, never taken for one.
    assert_eq!(f.unread.first().map(|u| u.line), Some(3), "{:?}", f.unread);
}

#[test]
fn a_differential_before_a_fraction_bar_takes_the_denominator_into_the_integrand() {
    // ∫_1^2 dx/x is ∫_1^2 (1/x) dx = ln 2, not (∫_1^2 dx)/x.
    let r = check("n: real\nE = ∫_1^2 dx/x = ln 2\n");
    assert!(r.iter().all(|(_, v)| v.holds()), "{r:?}");
    let r = check("n: real\nE = ∫_1^2 dx/x = ln 3\n");
    assert!(matches!(r[1].1, Verdict::False { .. }), "{r:?}");
    all_proved("n: real\nE = ∫_0^1 dx x^n = 1/(n+1)\n");
}

#[test]
fn a_thin_space_before_final_punctuation_is_spacing() {
    for end in ["\\,.", "\\,,", "\\;.", "\\,", "\\;\\text{(Phong)}"] {
        let md = format!("$$ E = 2\\pi\\int_0^1 x^n\\,dx = \\frac{{2\\pi}}{{n+1}}{end} $$\n");
        let f = parse_document(md.as_bytes(), Kind::Markdown, None).unwrap();
        assert!(f.unread.is_empty(), "{end}: {:?}", f.unread);
        let r = check_kind(&md, Kind::Markdown);
        assert!(r.iter().all(|(_, v)| v.holds()), "{end}: {r:?}");
        let wrong = md.replace("{n+1}", "{n+2}");
        let r = check_kind(&wrong, Kind::Markdown);
        assert!(matches!(r[1].1, Verdict::False { .. }), "{end}: {r:?}");
    }
}
