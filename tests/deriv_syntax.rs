//! The `.deriv` syntax: round trips, every error class with its position, and inputs that must
//! neither panic nor hang.

use brdfnorm::derivation::file::parse_file;
use brdfnorm::derivation::parser::{Ast, Func, MAX_DEPTH, parse_expr};
use brdfnorm::derivation::user::check_file;
use proptest::prelude::*;
use rug::Rational;

fn arb_ast() -> impl Strategy<Value = Ast> {
    let leaf = prop_oneof![
        (0i64..50).prop_map(|v| Ast::Num(Rational::from(v))),
        (0i64..5000, 0u32..4).prop_map(|(v, k)| Ast::Num(Rational::from((v, 10i64.pow(k))))),
        prop::sample::select(vec!["n", "t", "θ", "I", "E"]).prop_map(|s| Ast::Var(s.to_string())),
        Just(Ast::Pi),
    ];
    leaf.prop_recursive(5, 40, 3, |inner| {
        let b = |x: Ast| Box::new(x);
        prop_oneof![
            inner.clone().prop_map(move |x| Ast::Neg(b(x))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Ast::Add(b(x), b(y))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Ast::Sub(b(x), b(y))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Ast::Mul(b(x), b(y))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Ast::Div(b(x), b(y))),
            (inner.clone(), inner.clone()).prop_map(move |(x, y)| Ast::Pow(b(x), b(y))),
            (
                inner.clone(),
                prop::sample::select(vec![Func::Cos, Func::Sin, Func::Sqrt, Func::Exp, Func::Ln])
            )
                .prop_map(move |(x, f)| Ast::Call(f, b(x))),
            (inner.clone(), inner.clone(), inner.clone()).prop_map(move |(x, l, h)| Ast::Int {
                body: b(x),
                var: "t".into(),
                lo: b(l),
                hi: b(h)
            }),
            inner.clone().prop_map(move |x| Ast::Hemisphere(b(x))),
            (inner.clone(), inner.clone(), inner.clone(), any::<bool>()).prop_map(
                move |(x, l, h, v)| Ast::Bracket {
                    body: b(x),
                    var: v.then(|| "t".into()),
                    lo: b(l),
                    hi: b(h)
                }
            ),
        ]
    })
}

proptest! {
    /// print → parse gives the same tree.
    #[test]
    fn print_parse_round_trip(a in arb_ast()) {
        let printed = a.to_string();
        let back = parse_expr(&printed);
        prop_assert_eq!(back.as_ref().ok(), Some(&a), "printed as {}", printed);
    }

    /// Arbitrary text never panics the parser.
    #[test]
    fn parser_total_on_arbitrary_text(s in "\\PC{0,60}") {
        let _ = parse_expr(&s);
        let _ = parse_file(format!("n: real\nE = {s}\n").as_bytes());
    }
}

/// Found by the fuzzer: printing must not nest deeper than the input, or a legal input near the
/// depth limit would print as one beyond it.
#[test]
fn printing_does_not_deepen_nesting() {
    for src in [
        format!("{}x", "-".repeat(150)),
        format!("2^{}", "-2^".repeat(60) + "n"),
    ] {
        let a = parse_expr(&src).unwrap();
        assert_eq!(parse_expr(&a.to_string()).unwrap(), a, "{src}");
    }
}

#[test]
fn unicode_and_ascii_spellings_agree() {
    let pairs = [
        (
            "∫_0^{π/2} cos^n θ sin θ dθ",
            "int(cos(theta)^n*sin(theta), theta, 0, pi/2)",
        ),
        ("2π·(n+1)", "2*pi*(n+1)"),
        ("−√2", "-sqrt(2)"),
        ("[t²]_{t=0}^{1}", "[t^2]_{t=0}^{1}"),
    ];
    for (u, a) in pairs {
        assert_eq!(parse_expr(u).unwrap(), parse_expr(a).unwrap(), "{u} vs {a}");
    }
}

#[test]
fn parse_errors_point_at_the_character() {
    let cases: &[(&str, usize, &str)] = &[
        ("(n+2", 5, "expected ')', found the end of the line"),
        (
            "n + * 2",
            5,
            "expected a number, a name, '(' or an integral, found '*'",
        ),
        ("2 $ 3", 3, "unexpected character '$'"),
        (
            "tan(n)",
            1,
            "'tan' reads as the function 'tan', which is outside the language (functions: cos, sin, sqrt, exp, ln, and pow, exp2 in code)",
        ),
        (
            "∫_0^inf t dt",
            5,
            "infinite bounds are not supported: the lobes' integrals are over finite intervals (substitute to a finite interval, e.g. x = t/(1 − t), to have it checked)",
        ),
        (
            "∫_0^1 t",
            8,
            "expected the differential (dx, dθ, dt, …) closing the integral, found the end of the line",
        ),
        ("[t]_0", 6, "expected '^', found the end of the line"),
        (
            "n )",
            3,
            "expected an operator or the end of the line, found ')'",
        ),
        // Found by the fuzzer: a function name used as a variable, printed as a call.
        (
            "cos ln",
            7,
            "expected the argument of ln, found the end of the line",
        ),
    ];
    for &(src, col, msg) in cases {
        let e = parse_expr(src).unwrap_err();
        assert_eq!((e.column, e.message.as_str()), (col, msg), "{src}");
    }
    let deep = format!(
        "{}n{}",
        "(".repeat(MAX_DEPTH + 10),
        ")".repeat(MAX_DEPTH + 10)
    );
    assert!(
        parse_expr(&deep)
            .unwrap_err()
            .message
            .contains("nested more than 200 levels")
    );
}

#[test]
fn file_errors_name_the_problem_and_the_line() {
    // Only a file that cannot be read at all is an error; math that cannot be read is listed with
    // its position and reason, and the rest of the file is still read.
    let err = |s: &[u8]| parse_file(s).unwrap_err();
    let unread = |s: &[u8]| parse_file(s).unwrap().unread[0].clone();
    assert!(unread(b"").reason.starts_with("no derivation found"));
    assert!(
        unread(b"# only a comment\n")
            .reason
            .starts_with("no derivation found")
    );
    assert!(
        unread(b"n: real\n")
            .reason
            .starts_with("no derivation found")
    );
    let e = unread(b"n: complex\nE = 1\n");
    assert_eq!((e.line, e.column), (1, 1));
    assert!(
        e.reason
            .starts_with("expected a header such as 'n: integer >= 0'")
    );
    let e = unread(b"x: real\n");
    assert_eq!(e.reason, "expected '= expression' or 'NAME = expression'");
    let e = unread(b"n: real\n= 1\n");
    assert_eq!(e.line, 2);
    assert!(
        e.reason
            .starts_with("a continuation '= …' before any claim")
    );
    // A name stated again continues its claim (as `derive --format latex` writes `E &= …`).
    let f = parse_file(b"n: real\nE = 1\nE = 2\n").unwrap();
    assert!(!f.claims[0].continues && f.claims[1].continues);
    let e = unread(b"n: real\nE = (1 +\n");
    assert_eq!((e.line, e.column), (2, 9));
    // One line that does not parse hides no other.
    let f = parse_file(b"n: real\nE = 1 +* 2\nF = 2 = 2\n").unwrap();
    assert_eq!(f.claims.len(), 1);
    assert_eq!(f.claims[0].name, "F");
    let e = err(b"n: real\nE = 1\n  = \xff\xfe\n");
    assert_eq!(e.line, 3);
    assert!(e.message.starts_with("the file is not valid UTF-8"));
    let long = format!("n: real\nE = {}1\n", "1+".repeat(600_000));
    let e = err(long.as_bytes());
    assert_eq!(
        e.message,
        "line 2 has 1200005 bytes; at most 100000 are accepted"
    );
    let huge = vec![b'#'; 11 << 20];
    assert!(
        err(&huge)
            .message
            .starts_with("the file has 11534336 bytes; at most 10485760 are accepted")
    );
    // An equation whose left side is an expression is a chain of its own.
    let f = parse_file(b"n: real\n2x = 1\n").unwrap();
    assert_eq!(f.claims[0].name, "line 2");
    assert_eq!(f.claims[0].lines.len(), 2);
}

fn verdicts(src: &str) -> brdfnorm::derivation::user::FileReport {
    check_file(
        "test.deriv",
        &parse_file(src.as_bytes()).unwrap(),
        (0, 8),
        20,
    )
}

#[test]
fn hard_inputs_get_a_verdict_not_a_hang() {
    // A huge exponent is beyond the limits as written: undecided, never evaluated at n = 0 only.
    let r = verdicts("n: real > 0\nA = int(t^(1000000000 n), t, 0, 1)\n  = 1/(1000000000 n + 1)\n");
    assert!(!r.holds);
    assert!(
        matches!(&r.lines[1].verdict, brdfnorm::derivation::user::Verdict::Undecided { reason, .. } if reason.contains("limit")),
        "{:?}",
        r.lines[1].verdict
    );
    // Reversed bounds are a sign, not an error.
    let r = verdicts("n: real > -1\nA = int(t^n, t, 1, 0)\n  = -1/(n+1)\n");
    assert!(r.holds && r.lines[1].report.symbolic == "proved");
    // A free name is a variable of an identity, sampled like n: x + 1 = 2 is false.
    let r = verdicts("n: real\nA = x + 1\n  = 2\n");
    assert!(!r.holds);
    assert!(matches!(
        r.lines[1].verdict,
        brdfnorm::derivation::user::Verdict::False { .. }
    ));
    // Outside the symbolic class (an exponent quadratic in n) but exact once n is fixed.
    let r =
        verdicts("n: integer >= 0\nA = int(t^(n*n), t, 0, 1)\n  = 1/(n*n + 1)\n  = 1/(n^2 + 2)\n");
    assert_eq!(
        r.lines[1].report.strength,
        brdfnorm::derivation::check::Strength::Exact
    );
    assert_eq!(r.lines[1].report.exact_checked, 9);
    let w = r.lines[2].report.witness.as_ref().unwrap();
    assert_eq!(
        (w.n.as_str(), w.lhs.as_str(), w.rhs.as_str()),
        ("0", "1", "1/2")
    );
    // Integer domains check integers only.
    let r = verdicts("n: integer >= 0\nA = 2^n\n  = 2^n * 1\n");
    assert!(r.holds);
    assert_eq!(r.exact_range, (0, 8));
}

/// Found by the fuzzer: a chain of 16 factors whose first is itself a product prints as 18 and
/// must read back as the same tree (long chains are balanced; the count is taken after printing).
#[test]
fn long_chains_print_and_parse_back_to_the_same_tree() {
    use brdfnorm::derivation::parser::{Dialect, parse_expr_in};
    let latex = Dialect {
        latex: true,
        ..Dialect::default()
    };
    let src =
        r"\frac{(n+2)(n+4)}{8\pi\left(2^{-n/2}+n\right)} \ writing the Blinn-Phong BRDF norma";
    let a = parse_expr_in(src, &latex).unwrap();
    assert_eq!(parse_expr(&a.to_string()).unwrap(), a);
    // And a subscript that would not read back as one name is not joined into one.
    let a = parse_expr_in(r"h_{\Omega \,d6ega}\ y", &latex);
    if let Ok(a) = a {
        assert_eq!(parse_expr(&a.to_string()).unwrap(), a);
    }
    for src in [
        r"n t_{lambda}",
        r"t_{cosinenOmega}^{ +0}^1",
        r"E_{dx} + F_{12} + G_{BP}",
    ] {
        if let Ok(a) = parse_expr_in(src, &latex) {
            assert_eq!(parse_expr(&a.to_string()).unwrap(), a, "{src}");
        }
    }
    let a = parse_expr_in(r"n t_{lambda}", &latex).unwrap();
    assert_eq!(parse_expr(&a.to_string()).unwrap(), a);
    // `dpi` is a name, not the differential of π (which is not a variable).
    let a = parse_expr("d dpi").unwrap();
    assert_eq!(parse_expr(&a.to_string()).unwrap(), a);
    for k in [15, 16, 17, 18, 40, 300] {
        let prod = format!("(a*b)/c*{}", vec!["x"; k].join("*"));
        let sum = format!("(a+b)-c+{}", vec!["x"; k].join(" + "));
        for s in [prod, sum] {
            let a = parse_expr(&s).unwrap();
            assert_eq!(parse_expr(&a.to_string()).unwrap(), a, "{s}");
        }
    }
}
