//! The one typesetting of an expression: the reader's tree set into the box model of
//! [`super::math_box`] as a mathematician would write it — display fractions as `\frac`, every
//! quotient inside an exponent or a limit with a slash (`2^{-(n+4)/2}`), delimiters that grow
//! only around tall content, `\,d\theta` before a differential, limits on a sized bracket,
//! parentheses only where precedence needs them, `\cos^{n}\theta`, `\sqrt{…}` — and from the box
//! both LaTeX ([`latex`]) and MathML ([`mathml`]). The LaTeX is the inverse of the LaTeX reader:
//! what it writes, [`crate::derivation::parser::parse_expr_in`] reads back to the same tree
//! (`tests/typeset_round_trip.rs` holds it to that over random trees and every built-in step).

use super::math_box::{self, Delim, Inline, MathBox, Op, Prose};
use crate::derivation::parser::{Ast, Func};
use crate::derivation::tokens::GREEK;

/// Where a formula is set: on the line, or in a script (an exponent or a limit), where every
/// quotient is written with a slash and nothing is stacked.
#[derive(Clone, Copy)]
struct Ctx {
    script: bool,
}

const LINE: Ctx = Ctx { script: false };
const SCRIPT: Ctx = Ctx { script: true };

/// The binding strength of a node: what may stand unparenthesized where.
fn prec(a: &Ast) -> u8 {
    match a {
        Ast::Add(..) | Ast::Sub(..) => 1,
        Ast::Mul(..) => 2,
        Ast::Neg(_) => 3,
        Ast::Num(v) if v.cmp0().is_lt() => 3,
        Ast::Pow(..) => 4,
        // An integral ends at its differential and a fraction is a closed box.
        _ => 5,
    }
}

/// Delimiters around `body`, growing with it when it is tall.
fn fence(delim: Delim, body: MathBox) -> MathBox {
    let stretch = body.is_tall();
    MathBox::Fenced {
        delim,
        body: Box::new(body),
        stretch,
    }
}

fn wrap(a: &Ast, min: u8, cx: Ctx) -> MathBox {
    let b = boxed(a, cx);
    if prec(a) < min {
        fence(Delim::Paren, b)
    } else {
        b
    }
}

/// A variable or claim name: one Latin letter as is, a Greek letter by its command, anything
/// longer upright (the reader takes a run of italic letters as a product of one-letter names).
fn name(s: &str) -> MathBox {
    // f′ is f', F* is F^*: the marks the reader joins to a name, written back as TeX writes them.
    if let Some(base) = s.strip_suffix('′') {
        return MathBox::Primed {
            base: Box::new(name(base)),
            primes: 1,
        };
    }
    if let Some(base) = s.strip_suffix('*') {
        return MathBox::Scripts {
            base: Box::new(MathBox::Row(vec![name(base)])),
            sub: None,
            sup: Some(Box::new(MathBox::Ident {
                tex: "*".into(),
                text: "\u{2217}".into(),
            })),
        };
    }
    if s == "φ" {
        return MathBox::Ident {
            tex: "\\varphi".into(),
            text: "φ".into(),
        };
    }
    if let Some((cmd, _)) = GREEK.iter().find(|(_, g)| *g == s) {
        return MathBox::Ident {
            tex: format!("\\{cmd}"),
            text: s.into(),
        };
    }
    if s.chars().count() == 1 && s.chars().all(|c| c.is_ascii_alphabetic()) {
        return MathBox::letter(s);
    }
    // Iₙ, read as I_n: a letter with a one-character subscript.
    if let Some((head, sub)) = s.split_once('_')
        && head.chars().count() == 1
        && sub.chars().count() == 1
    {
        return MathBox::Scripts {
            base: Box::new(name(head)),
            sub: Some(Box::new(name(sub))),
            sup: None,
        };
    }
    MathBox::Word(s.into())
}

fn number(v: &rug::Rational) -> MathBox {
    let magnitude = |v: &rug::Rational| -> MathBox {
        if *v.denom() == 1 {
            return MathBox::Num(v.numer().to_string());
        }
        match crate::derivation::parser::terminating_decimal(v) {
            Some(d) => MathBox::Num(d),
            None => MathBox::Fenced {
                delim: Delim::Paren,
                body: Box::new(MathBox::Row(vec![
                    MathBox::Num(v.numer().to_string()),
                    MathBox::Op(Op::Slash),
                    MathBox::Num(v.denom().to_string()),
                ])),
                stretch: false,
            },
        }
    };
    if v.cmp0().is_lt() {
        MathBox::Row(vec![MathBox::Op(Op::Neg), magnitude(&-v.clone())])
    } else {
        magnitude(v)
    }
}

/// A single symbol: a number, a name, π.
fn simple(a: &Ast) -> bool {
    prec(a) >= 5 && !matches!(a, Ast::Div(..) | Ast::Call(..))
}

/// `x/y` on one line, the way a quotient is written in a script or a function's argument:
/// each side parenthesized unless it is a single symbol (`-(n+4)/2` keeps the reader's shape,
/// the negation of the numerator).
fn slash(x: &Ast, y: &Ast, cx: Ctx) -> MathBox {
    let side = |a: &Ast| {
        if simple(a) {
            boxed(a, cx)
        } else {
            MathBox::Fenced {
                delim: Delim::Paren,
                body: Box::new(boxed(a, cx)),
                stretch: false,
            }
        }
    };
    let num = match x {
        Ast::Neg(inner) => MathBox::Row(vec![MathBox::Op(Op::Neg), side(inner)]),
        other => side(other),
    };
    MathBox::Row(vec![num, MathBox::Op(Op::Slash), side(y)])
}

/// Whether a factor's LaTeX would run into the one before it (a digit after a digit, a number
/// or a sign after a factor), or the product is of two capitals, which rendering texts use for
/// unit vectors (`R \cdot V`, the cosine between them): then the product is written with `\cdot`.
fn needs_dot(left: &Ast, left_tex: &str, right: &Ast, right_tex: &str) -> bool {
    let capital = |a: &Ast| matches!(a, Ast::Var(v) if v.chars().count() == 1 && v.chars().all(|c| c.is_ascii_uppercase()));
    if capital(left) && capital(right) {
        return true;
    }
    let l = left_tex.chars().last();
    let r = right_tex.chars().next();
    matches!((l, r), (Some(a), Some(b)) if (a.is_ascii_digit() || a == '.') && (b.is_ascii_digit() || b == '.' || b == '-'))
        || matches!(right, Ast::Num(_) | Ast::Neg(_))
        || matches!(right, Ast::Pow(b, _) if matches!(b.as_ref(), Ast::Num(_)))
}

fn func(f: Func) -> &'static str {
    match f {
        Func::Cos => "cos",
        Func::Sin => "sin",
        Func::Sqrt => "sqrt",
        Func::Exp => "exp",
        Func::Ln => "ln",
    }
}

/// A function's argument: a single symbol bare (`\cos\theta`), a quotient of two symbols on the
/// line (`\cos(\theta/2)`), anything else in parentheses.
fn argument(a: &Ast, cx: Ctx) -> MathBox {
    match a {
        Ast::Var(_) => boxed(a, cx),
        Ast::Div(x, y) if simple(x) && simple(y) => MathBox::Fenced {
            delim: Delim::Paren,
            body: Box::new(slash(x, y, cx)),
            stretch: false,
        },
        other => fence(Delim::Paren, boxed(other, cx)),
    }
}

fn product(x: &Ast, y: &Ast, cx: Ctx) -> MathBox {
    // On a script's line a quotient next to a factor would be misread (`1/2 n`): fence it.
    let operand = |a: &Ast, min: u8| {
        if cx.script && matches!(a, Ast::Div(..)) {
            fence(Delim::Paren, boxed(a, cx))
        } else {
            wrap(a, min, cx)
        }
    };
    let l = operand(x, 2);
    let r = operand(y, 3);
    let (lt, rt) = (math_box::latex(&l), math_box::latex(&r));
    if needs_dot(x, &lt, y, &rt) {
        return MathBox::Row(vec![l, MathBox::Op(Op::Dot), r]);
    }
    let function = ["\\cos", "\\sin", "\\ln", "\\exp", "\\int", "\\left[", "["]
        .iter()
        .any(|f| rt.starts_with(f));
    // Only a parenthesis of text size: a growing one is clearly not an argument.
    let paren = rt.starts_with('(');
    let operator = ["\\cos", "\\sin", "\\ln", "\\exp", "\\int"]
        .iter()
        .any(|f| rt.starts_with(f));
    if operator && !lt.ends_with("\\pi") && !lt.chars().all(|c| c.is_ascii_digit()) {
        // cos θ sin θ: the space TeX sets before an operator by itself, and MathML must be told.
        MathBox::Row(vec![l, MathBox::OperatorGap, r])
    } else if (function || paren) && lt.ends_with("\\pi") && !operator {
        // A thin space between π and a parenthesis or bracket (8π (n + 2)), so neither reads
        // as an argument.
        MathBox::Row(vec![l, MathBox::ThinSpace, r])
    } else if function && !lt.ends_with("\\pi") && !lt.chars().all(|c| c.is_ascii_digit()) {
        MathBox::Row(vec![l, MathBox::ThinSpace, r])
    } else {
        MathBox::Row(vec![l, r])
    }
}

fn boxed(a: &Ast, cx: Ctx) -> MathBox {
    match a {
        Ast::Num(v) => number(v),
        Ast::Var(s) => name(s),
        Ast::Pi => MathBox::Ident {
            tex: "\\pi".into(),
            text: "π".into(),
        },
        Ast::Neg(x) => MathBox::Row(vec![MathBox::Op(Op::Neg), wrap(x, 4, cx)]),
        Ast::Add(x, y) => MathBox::Row(vec![wrap(x, 1, cx), MathBox::Op(Op::Plus), wrap(y, 2, cx)]),
        Ast::Sub(x, y) => {
            MathBox::Row(vec![wrap(x, 1, cx), MathBox::Op(Op::Minus), wrap(y, 2, cx)])
        }
        Ast::Mul(x, y) => product(x, y, cx),
        Ast::Div(x, y) if cx.script => slash(x, y, cx),
        Ast::Div(x, y) => MathBox::Frac {
            num: Box::new(boxed(x, cx)),
            den: Box::new(boxed(y, cx)),
            small: false,
        },
        Ast::Pow(b, e) => {
            let sup = Some(Box::new(boxed(e, SCRIPT)));
            match b.as_ref() {
                // cosⁿθ: the power on the function name.
                Ast::Call(f @ (Func::Cos | Func::Sin), x) => MathBox::Apply {
                    func: func(*f),
                    power: sup,
                    arg: Box::new(argument(x, cx)),
                },
                // A fraction, a root or a call as a base reads as powering its last box.
                Ast::Div(..) | Ast::Call(..) | Ast::Int { .. } | Ast::Bracket { .. } => {
                    MathBox::Scripts {
                        base: Box::new(fence(Delim::Paren, boxed(b, cx))),
                        sub: None,
                        sup,
                    }
                }
                _ => MathBox::Scripts {
                    base: Box::new(wrap(b, 5, cx)),
                    sub: None,
                    sup,
                },
            }
        }
        Ast::Call(Func::Sqrt, x) => MathBox::Sqrt(Box::new(boxed(x, cx))),
        Ast::Call(f, x) => MathBox::Apply {
            func: func(*f),
            power: None,
            arg: Box::new(argument(x, cx)),
        },
        Ast::Int { body, var, lo, hi } => MathBox::Row(vec![
            MathBox::Scripts {
                base: Box::new(MathBox::Integral),
                sub: Some(Box::new(boxed(lo, SCRIPT))),
                sup: Some(Box::new(boxed(hi, SCRIPT))),
            },
            boxed(body, cx),
            MathBox::ThinSpace,
            MathBox::Differential(Box::new(name(var))),
        ]),
        Ast::Hemisphere(b) => MathBox::Row(vec![
            MathBox::Scripts {
                base: Box::new(MathBox::Integral),
                sub: Some(Box::new(MathBox::Ident {
                    tex: "\\Omega".into(),
                    text: "Ω".into(),
                })),
                sup: None,
            },
            boxed(b, cx),
            MathBox::ThinSpace,
            MathBox::Differential(Box::new(name("ω"))),
        ]),
        Ast::Bracket { body, var, lo, hi } => {
            let lo = match var {
                Some(v) => MathBox::Row(vec![name(v), MathBox::Op(Op::Eq), boxed(lo, SCRIPT)]),
                None => boxed(lo, SCRIPT),
            };
            MathBox::Scripts {
                base: Box::new(fence(Delim::Bracket, boxed(body, cx))),
                sub: Some(Box::new(lo)),
                sup: Some(Box::new(boxed(hi, SCRIPT))),
            }
        }
    }
}

/// Where a factor goes in a product as a mathematician orders it: numbers and numeric
/// fractions, then π, then sums (a coefficient in parentheses: `(n + 1) I_n`, which after a name
/// would read as its argument), then single variables, then everything compound —
/// `\frac{4t}{n+2}(…)^{…}`, `t\,(…)^{…}`.
fn rank(a: &Ast) -> u8 {
    match a {
        Ast::Pi => 1,
        a if constant(a) => 0,
        Ast::Div(x, _) if constant(x) => 0,
        Ast::Add(..) | Ast::Sub(..) => 2,
        Ast::Var(_) => 3,
        _ => 4,
    }
}

/// A number or π, or a product or quotient of them (`8π`, `−2`, `3/4`).
fn constant(a: &Ast) -> bool {
    match a {
        Ast::Num(_) | Ast::Pi => true,
        Ast::Neg(x) => constant(x),
        Ast::Mul(x, y) | Ast::Div(x, y) => constant(x) && constant(y),
        _ => false,
    }
}

fn factors(a: &Ast, out: &mut Vec<Ast>) {
    match a {
        Ast::Mul(x, y) => {
            factors(x, out);
            factors(y, out);
        }
        other => out.push(present(other)),
    }
}

fn product_of(fs: Vec<Ast>) -> Ast {
    let mut it = fs.into_iter();
    let first = it.next().unwrap_or(Ast::Num(1.into()));
    it.fold(first, |acc, f| Ast::Mul(Box::new(acc), Box::new(f)))
}

/// The tree as it is presented: every product's factors in a mathematician's order — numbers,
/// π, sums, single variables, the rest; a stable sort, so factors of one rank keep their order —
/// and a numeric fraction followed by single
/// symbols taking them into its numerator — `4/(n+2)·P·t` is presented as `(4t)/(n+2)·P`.
/// Only commutativity and associativity of the product are used, so the presented tree equals
/// the given one for every n (`tests/typeset_round_trip.rs` has the kernel check that).
///
/// ```
/// use brdfnorm::derivation::parser::parse_expr;
/// use brdfnorm::report::typeset::present;
/// let a = parse_expr("4/(n+2)*((1+t)/2)^((n+2)/2)*t").unwrap();
/// assert_eq!(present(&a), parse_expr("(4*t)/(n+2)*((1+t)/2)^((n+2)/2)").unwrap());
/// ```
pub fn present(a: &Ast) -> Ast {
    let b = |x: &Ast| Box::new(present(x));
    match a {
        Ast::Mul(..) => {
            let mut fs = Vec::new();
            factors(a, &mut fs);
            fs.sort_by_key(rank);
            // A leading numeric fraction takes the symbols after it into its numerator.
            if let Some(Ast::Div(num, den)) = fs.first()
                && matches!(num.as_ref(), Ast::Num(_))
            {
                let symbols = fs[1..]
                    .iter()
                    .take_while(|f| matches!(f, Ast::Pi | Ast::Var(_)))
                    .count();
                if symbols > 0 {
                    let (num, den) = (num.as_ref().clone(), den.as_ref().clone());
                    let rest = fs.split_off(1 + symbols);
                    // 1·t is t.
                    let mut top = if matches!(&num, Ast::Num(v) if *v == 1) {
                        Vec::new()
                    } else {
                        vec![num]
                    };
                    top.extend(fs.drain(1..));
                    let mut out = vec![Ast::Div(Box::new(product_of(top)), Box::new(den))];
                    out.extend(rest);
                    return product_of(out);
                }
            }
            product_of(fs)
        }
        Ast::Num(_) | Ast::Var(_) | Ast::Pi => a.clone(),
        Ast::Neg(x) => Ast::Neg(b(x)),
        Ast::Add(x, y) => Ast::Add(b(x), b(y)),
        Ast::Sub(x, y) => Ast::Sub(b(x), b(y)),
        Ast::Div(x, y) => Ast::Div(b(x), b(y)),
        Ast::Pow(x, y) => Ast::Pow(b(x), b(y)),
        Ast::Call(f, x) => Ast::Call(*f, b(x)),
        Ast::Int { body, var, lo, hi } => Ast::Int {
            body: b(body),
            var: var.clone(),
            lo: b(lo),
            hi: b(hi),
        },
        Ast::Hemisphere(x) => Ast::Hemisphere(b(x)),
        Ast::Bracket { body, var, lo, hi } => Ast::Bracket {
            body: b(body),
            var: var.clone(),
            lo: b(lo),
            hi: b(hi),
        },
    }
}

/// The box of `a` as presented ([`present`]), from which both backends write.
pub fn typeset(a: &Ast) -> MathBox {
    boxed(&present(a), LINE)
}

/// The box of `a` for a formula set inside a sentence: quotients on the line (`\theta/2`), as
/// in a script, so that the line's spacing is not broken by a stacked fraction.
pub fn typeset_inline(a: &Ast) -> MathBox {
    boxed(&present(a), SCRIPT)
}

/// LaTeX math for `a`, read back by the LaTeX reader to the presented tree ([`present`]).
///
/// ```
/// use brdfnorm::derivation::parser::parse_expr;
/// use brdfnorm::report::typeset::latex;
/// let a = parse_expr("8*pi/(n + 2)*(1 - 4/(n + 4)*(1 - 2^(-(n + 4)/2)))").unwrap();
/// assert_eq!(
///     latex(&a),
///     "\\frac{8\\pi}{n + 2}\\left(1 - \\frac{4}{n + 4}(1 - 2^{-(n + 4)/2})\\right)"
/// );
/// let b = parse_expr("int(cos(theta)^n*sin(theta), theta, 0, pi/2)").unwrap();
/// assert_eq!(latex(&b), "\\int_{0}^{\\pi/2}\\cos^{n}\\theta\\sin\\theta\\,d\\theta");
/// let c = parse_expr("((1+t)/2)^((n+2)/2)").unwrap();
/// assert_eq!(latex(&c), "\\left(\\frac{1 + t}{2}\\right)^{(n + 2)/2}");
/// ```
pub fn latex(a: &Ast) -> String {
    math_box::latex(&typeset(a))
}

/// MathML for `a` (the content of a `<math>` element), from the same box as [`latex`].
///
/// ```
/// use brdfnorm::derivation::parser::parse_expr;
/// use brdfnorm::report::typeset::mathml;
/// let a = parse_expr("n - 1").unwrap();
/// assert_eq!(mathml(&a), "<mrow><mi>n</mi><mo>\u{2212}</mo><mn>1</mn></mrow>");
/// ```
pub fn mathml(a: &Ast) -> String {
    math_box::mathml(&typeset(a))
}

/// The box of an expression given as the kernel's or the reader's plain text, parsed and
/// typeset; text the reader does not take (a name with a Unicode subscript, `Iₙ`) is set as the
/// name it spells.
///
/// ```
/// use brdfnorm::report::math_box::latex;
/// use brdfnorm::report::typeset::text_box;
/// assert_eq!(latex(&text_box("(n+1)/(2π)")), "\\frac{n + 1}{2\\pi}");
/// assert_eq!(latex(&text_box("Iₙ")), "I_{n}");
/// ```
pub fn text_box(text: &str) -> MathBox {
    text_box_in(text, LINE)
}

/// [`text_box`] in a sentence ([`typeset_inline`]).
pub fn text_box_inline(text: &str) -> MathBox {
    text_box_in(text, SCRIPT)
}

fn text_box_in(text: &str, cx: Ctx) -> MathBox {
    match crate::derivation::parser::parse_expr(text) {
        Ok(a) => boxed(&present(&a), cx),
        Err(_) => name(text.trim().replace('ₙ', "_n").as_str()),
    }
}

/// `n op v₁, v₂, …`: the exponent related to values written as the kernel writes them (a `−` is
/// read as a minus), e.g. `n ≠ −2, −4`, `n > −1`, `n = 3/2`.
///
/// ```
/// use brdfnorm::report::math_box::{Op, latex};
/// use brdfnorm::report::typeset::n_relation;
/// assert_eq!(latex(&n_relation(Op::Ne, &["−2", "−4"])), "n \\ne -2, -4");
/// ```
pub fn n_relation<S: AsRef<str>>(op: Op, values: &[S]) -> MathBox {
    let mut items = vec![MathBox::letter("n"), MathBox::Op(op)];
    for (k, v) in values.iter().enumerate() {
        if k > 0 {
            items.push(MathBox::Op(Op::Comma));
        }
        items.push(text_box_inline(&v.as_ref().replace('−', "-")));
    }
    MathBox::Row(items)
}

/// [`text_box`] as LaTeX.
pub fn text_latex(text: &str) -> String {
    math_box::latex(&text_box(text))
}

fn ident(tex: &str, text: &str) -> MathBox {
    MathBox::Ident {
        tex: tex.into(),
        text: text.into(),
    }
}

fn theta() -> MathBox {
    ident("\\theta", "θ")
}

fn differential(v: MathBox) -> MathBox {
    MathBox::Differential(Box::new(v))
}

fn sin_theta() -> MathBox {
    MathBox::Apply {
        func: "sin",
        power: None,
        arg: Box::new(theta()),
    }
}

/// A step's rule as the right-hand column of a paper states it: short, its formula typeset.
///
/// ```
/// use brdfnorm::derivation::Rule;
/// use brdfnorm::report::typeset::rule_prose;
/// assert_eq!(
///     rule_prose(Rule::SphericalCoordinates).latex(),
///     "$d\\omega = \\sin\\theta\\,d\\theta\\,d\\varphi$"
/// );
/// assert_eq!(rule_prose(Rule::IntegrationByParts).latex(), "by parts");
/// ```
pub fn rule_prose(rule: crate::derivation::Rule) -> Prose {
    use crate::derivation::Rule;
    let math = |b: MathBox| {
        let mut p = Prose::default();
        p.push_math(b);
        p
    };
    let eq = |l: MathBox, r: MathBox| MathBox::Row(vec![l, MathBox::Op(Op::Eq), r]);
    match rule {
        Rule::Definition => Prose::text("definition"),
        Rule::SphericalCoordinates => math(eq(
            differential(ident("\\omega", "ω")),
            MathBox::Row(vec![
                sin_theta(),
                MathBox::ThinSpace,
                differential(theta()),
                MathBox::ThinSpace,
                differential(ident("\\varphi", "φ")),
            ]),
        )),
        Rule::AzimuthIntegral => {
            let mut p = Prose::text("independent of ");
            p.push_math(ident("\\varphi", "φ"));
            p
        }
        Rule::HalfAngle => Prose::text("half-angle formula"),
        Rule::Substitution => {
            let t = MathBox::letter("t");
            let mut p = math(eq(
                t.clone(),
                MathBox::Apply {
                    func: "cos",
                    power: None,
                    arg: Box::new(theta()),
                },
            ));
            p.push_text(", ");
            p.push_math(eq(
                differential(t),
                MathBox::Row(vec![
                    MathBox::Op(Op::Neg),
                    sin_theta(),
                    MathBox::ThinSpace,
                    differential(theta()),
                ]),
            ));
            p
        }
        Rule::SwapBounds => Prose::text("swap the bounds"),
        Rule::IntegrationByParts => Prose::text("by parts"),
        Rule::FactorConstant => Prose::text("constant factor"),
        Rule::PowerRule => Prose::text("power rule"),
        Rule::EvaluateBrackets => Prose::text("evaluate the brackets"),
        Rule::Simplify => Prose::text("simplify"),
        Rule::SolveLinear => Prose::text("solve for the integral"),
        Rule::SubstituteValue => Prose::text("substitute the integral's value"),
        Rule::Reciprocal => math(eq(
            MathBox::letter("F"),
            MathBox::Row(vec![
                MathBox::Num("1".into()),
                MathBox::Op(Op::Slash),
                MathBox::letter("E"),
            ]),
        )),
    }
}

/// The identity a rule applies, where it has one a reader wants to see: the half-angle formula,
/// the azimuth integral.
///
/// ```
/// use brdfnorm::derivation::Rule;
/// use brdfnorm::report::math_box::latex;
/// use brdfnorm::report::typeset::rule_formula;
/// let f = rule_formula(Rule::HalfAngle).unwrap();
/// assert_eq!(latex(&f), "\\cos(\\theta/2) = \\sqrt{(1 + \\cos\\theta)/2}");
/// ```
pub fn rule_formula(rule: crate::derivation::Rule) -> Option<MathBox> {
    use crate::derivation::Rule;
    use crate::derivation::parser::parse_expr;
    let eq = |l: MathBox, r: MathBox| MathBox::Row(vec![l, MathBox::Op(Op::Eq), r]);
    match rule {
        Rule::HalfAngle => Some(eq(
            typeset_inline(&parse_expr("cos(θ/2)").ok()?),
            typeset_inline(&parse_expr("sqrt((1 + cos(θ))/2)").ok()?),
        )),
        Rule::AzimuthIntegral => {
            let two_pi = typeset_inline(&parse_expr("2π").ok()?);
            Some(eq(
                MathBox::Row(vec![
                    MathBox::Scripts {
                        base: Box::new(MathBox::Integral),
                        sub: Some(Box::new(MathBox::Num("0".into()))),
                        sup: Some(Box::new(two_pi.clone())),
                    },
                    differential(ident("\\varphi", "φ")),
                ]),
                two_pi,
            ))
        }
        _ => None,
    }
}

/// A formula the kernel printed (a fact's integrand, antiderivative, value), typeset in a sentence;
/// words for the rare text the LaTeX reader cannot read back (none in the built-in derivations:
/// tests/typeset_round_trip.rs asserts every fact of theirs is set as formulas).
fn kernel_formula(text: &str) -> Inline {
    match side_box(text) {
        Some(b) => Inline::Math(b),
        None => Inline::Text(text.to_string()),
    }
}

/// `lhs op rhs`, both sides printed by the kernel.
fn kernel_relation(lhs: &str, op: Op, rhs: &str) -> Inline {
    match (side_box(lhs), side_box(rhs)) {
        (Some(l), Some(r)) => Inline::Math(MathBox::Row(vec![l, MathBox::Op(op), r])),
        _ => Inline::Text(format!("{lhs} {} {rhs}", op_text(op))),
    }
}

fn op_text(op: Op) -> &'static str {
    match op {
        Op::Eq => "=",
        Op::Defines => ":=",
        Op::Gt => ">",
        Op::MapsTo => "↦",
        _ => "?",
    }
}

/// A built-in step's fact as prose: its words from the fact's kind, its formulas typeset from the
/// kernel's values — nothing is guessed from a sentence.
///
/// ```
/// use brdfnorm::derivation::fact::Fact;
/// use brdfnorm::report::typeset::fact_prose;
/// use brdfnorm::symbolic::{Affine, Bound};
/// let v = Fact::CosVanishes { exponent: Affine::n().add_const(1) };
/// assert_eq!(fact_prose(&v).latex(), "$\\cos^{n + 1}(\\pi/2) = 0$ for $n + 1 > 0$");
/// let s = Fact::Substitution { bounds: vec![(Bound::Zero, Bound::One)] };
/// assert_eq!(fact_prose(&s).latex(), "$\\theta = 0 \\mapsto t = 1$");
/// ```
pub fn fact_prose(fact: &crate::derivation::fact::Fact) -> Prose {
    use crate::derivation::fact::{Fact, LobeAngle};
    let mut p = Prose::default();
    let push = |p: &mut Prose, i: Inline| {
        match i {
            Inline::Text(t) => p.push_text(&t),
            Inline::Math(m) => p.push_math(m),
        };
    };
    match fact {
        Fact::Lobe { lobe, angle } => {
            p.push_text("lobe ");
            push(&mut p, kernel_formula(&lobe.to_string()));
            p.push_text(" at ");
            push(&mut p, kernel_relation("L", Op::Eq, "N"));
            match angle {
                LobeAngle::Mirror => {
                    p.push_text(" (");
                    push(&mut p, kernel_relation("R", Op::Eq, "N"));
                    p.push_text(", ");
                    push(&mut p, kernel_relation("R·V", Op::Eq, "cos θ"));
                    p.push_text(")");
                }
                LobeAngle::HalfVector => {
                    p.push_text(": ");
                    push(&mut p, kernel_relation("θₕ", Op::Eq, "θ/2"));
                }
            }
        }
        Fact::Names { name, value } => {
            push(
                &mut p,
                kernel_relation(name, Op::Defines, &value.to_string()),
            );
        }
        Fact::ByParts {
            f,
            g_prime,
            f_prime,
            g,
        } => {
            push(&mut p, kernel_relation("f", Op::Eq, &f.to_string()));
            p.push_text(", ");
            push(&mut p, kernel_relation("g′", Op::Eq, &g_prime.to_string()));
            p.push_text(": ");
            push(&mut p, kernel_relation("f′", Op::Eq, &f_prime.to_string()));
            p.push_text(", ");
            push(&mut p, kernel_relation("g", Op::Eq, &g.to_string()));
        }
        Fact::CosVanishes { exponent } => {
            let e = exponent.to_string();
            push(
                &mut p,
                kernel_relation(&format!("cos(π/2)^({e})"), Op::Eq, "0"),
            );
            p.push_text(" for ");
            push(&mut p, kernel_relation(&e, Op::Gt, "0"));
        }
        Fact::Reappears { name } => {
            push(&mut p, kernel_formula(name));
            p.push_text(" appears on both sides");
        }
        Fact::Substitutes { subject, value } => {
            push(&mut p, kernel_relation(subject, Op::Eq, &value.to_string()));
        }
        Fact::HalfAngleRange => {
            p.push_text("valid for ");
            if let Some(range) = relation_box("0 ≤ θ ≤ π") {
                p.push_math(range);
            }
        }
        Fact::Substitution { bounds } => {
            for (k, (from, to)) in bounds.iter().enumerate() {
                if k > 0 {
                    p.push_text(", ");
                }
                let (Some(a), Some(b)) = (side_box(from.text()), side_box(to.text())) else {
                    p.push_text(&format!("θ = {} ↦ t = {}", from.text(), to.text()));
                    continue;
                };
                p.push_math(MathBox::Row(vec![
                    theta(),
                    MathBox::Op(Op::Eq),
                    a,
                    MathBox::Op(Op::MapsTo),
                    MathBox::letter("t"),
                    MathBox::Op(Op::Eq),
                    b,
                ]));
            }
        }
        Fact::PowerRule { f, anti } => {
            let var = f.var().symbol();
            push(
                &mut p,
                kernel_relation(&format!("∫ {f} d{var}"), Op::Eq, &anti.to_string()),
            );
        }
        Fact::CommonDenominator => {
            p.push_text("common denominator");
        }
        Fact::CanonicalForm => {
            p.push_text("canonical form");
        }
    }
    p
}

/// `a ↦ b`, `a ≤ b ≤ c` (or `<`, `>`, `≠`), `a = b`, nested in that order of looseness.
fn relation_box(x: &str) -> Option<MathBox> {
    for (rel, op) in [
        ("↦", Op::MapsTo),
        ("≤", Op::Le),
        ("≠", Op::Ne),
        ("<", Op::Lt),
        (">", Op::Gt),
        (":=", Op::Defines),
        ("=", Op::Eq),
    ] {
        if x.contains(rel) {
            let mut items = Vec::new();
            for (k, part) in x.split(rel).enumerate() {
                if k > 0 {
                    items.push(MathBox::Op(op));
                }
                items.push(relation_box(part)?);
            }
            return Some(MathBox::Row(items));
        }
    }
    side_box(x)
}

/// A run of two or more Latin letters that is no function or Greek name: prose.
fn is_word(w: &str) -> bool {
    const MATH: [&str; 12] = [
        "cos", "sin", "sqrt", "exp", "ln", "log", "pi", "theta", "phi", "omega", "int", "dt",
    ];
    w.chars().count() >= 2 && w.chars().all(|c| c.is_ascii_alphabetic()) && !MATH.contains(&w)
}

/// One side of a relation: an expression, possibly primed (`g′`) or an indefinite integral
/// `∫ f dt`; `None` when it holds prose or does not parse.
fn side_box(x: &str) -> Option<MathBox> {
    use crate::derivation::parser::parse_expr;
    let x = x
        .trim()
        .replace('′', "'")
        .replace('ₕ', "_h")
        .replace('ₙ', "_n");
    if x.split(|c: char| !c.is_ascii_alphabetic()).any(is_word) {
        return None;
    }
    if let Ok(a) = parse_expr(&x) {
        return Some(typeset_inline(&a));
    }
    if let Some(inner) = x.strip_prefix('∫') {
        let (f, var) = inner.trim().rsplit_once(" d")?;
        let v = parse_expr(var).ok()?;
        return Some(MathBox::Row(vec![
            MathBox::Integral,
            side_box(f)?,
            MathBox::ThinSpace,
            differential(typeset_inline(&v)),
        ]));
    }
    let base = x.trim_end_matches('\'');
    let primes = x.len() - base.len();
    parse_expr(base).ok().map(|a| MathBox::Primed {
        base: Box::new(typeset_inline(&a)),
        primes,
    })
}

/// An exact factor F(n) as a mathematician writes it: over one common denominator, the integer
/// content taken out — `\frac{30 - 15\sqrt{2}}{8\pi}` for (15/4 − 15/8·√2)/π,
/// `\frac{1}{4\pi\,(1 - \ln 2)}` for 1/(π·(4 − 4·ln 2)).
///
/// ```
/// use brdfnorm::lobe::{Lobe, closed};
/// use brdfnorm::report::math_box::latex;
/// use brdfnorm::report::typeset::factor_box;
/// use rug::Rational;
/// let f = |l, n| latex(&factor_box(&closed::energy::<Rational>(l, n).unwrap().factor()));
/// assert_eq!(f(Lobe::BlinnPhongBrdf, 1), "\\frac{30 - 15\\sqrt{2}}{8\\pi}");
/// assert_eq!(f(Lobe::BlinnPhongBrdf, -2), "\\frac{1}{4\\pi\\,(1 - \\ln 2)}");
/// assert_eq!(f(Lobe::Phong, 1), "\\frac{1}{\\pi}");
/// assert_eq!(f(Lobe::Phong, 2), "\\frac{3}{2\\pi}");
/// ```
pub fn factor_box(f: &crate::lobe::Factor<rug::Rational>) -> MathBox {
    use crate::lobe::Factor;
    use rug::{Integer, Rational};
    // Integers c₁…c_k and d with (c₁, …, c_k)/d the given rationals, d > 0 the least.
    let common = |qs: &[&Rational]| -> (Vec<Integer>, Integer) {
        let d = qs
            .iter()
            .fold(Integer::from(1), |acc, q| acc.lcm(q.denom()));
        let cs = qs
            .iter()
            .map(|q| q.numer() * Integer::from(&d / q.denom()))
            .collect();
        (cs, d)
    };
    let sqrt2 = || MathBox::Sqrt(Box::new(MathBox::Num("2".into())));
    let ln2 = || MathBox::Apply {
        func: "ln",
        power: None,
        arg: Box::new(MathBox::Num("2".into())),
    };
    // A sum c₀ + c₁·u₁ + … with units u (1, √2, ln 2, √2 ln 2).
    let sum = |cs: &[Integer], units: &[Vec<MathBox>]| -> MathBox {
        let mut items = Vec::new();
        for (c, u) in cs.iter().zip(units) {
            if *c == 0 {
                continue;
            }
            let neg = *c < 0;
            let a = Integer::from(c.abs_ref());
            match (items.is_empty(), neg) {
                (true, false) => {}
                (true, true) => items.push(MathBox::Op(Op::Neg)),
                (false, false) => items.push(MathBox::Op(Op::Plus)),
                (false, true) => items.push(MathBox::Op(Op::Minus)),
            }
            if a != 1 || u.is_empty() {
                items.push(MathBox::Num(a.to_string()));
            }
            items.extend(u.iter().cloned());
        }
        if items.is_empty() {
            MathBox::Num("0".into())
        } else {
            MathBox::row(items)
        }
    };
    let pi = || ident("\\pi", "π");
    match f {
        Factor::Algebraic { times_pi } => {
            let (cs, d) = common(&[times_pi.a(), times_pi.b()]);
            let num = sum(&cs, &[vec![], vec![sqrt2()]]);
            let den = if d == 1 {
                pi()
            } else {
                MathBox::Row(vec![MathBox::Num(d.to_string()), pi()])
            };
            MathBox::Frac {
                num: Box::new(num),
                den: Box::new(den),
                small: false,
            }
        }
        Factor::Reciprocal { energy_over_pi: e } => {
            let (alg, ln2p) = (e.alg(), e.ln2_part());
            let (mut cs, d) = common(&[alg.a(), alg.b(), ln2p.a(), ln2p.b()]);
            // The integer content of the energy goes in front of π.
            let g = cs.iter().fold(Integer::new(), |acc, c| acc.gcd(c));
            if g > 1 {
                for c in &mut cs {
                    *c /= &g;
                }
            }
            let inner = sum(
                &cs,
                &[vec![], vec![sqrt2()], vec![ln2()], vec![sqrt2(), ln2()]],
            );
            let mut den = Vec::new();
            if g > 1 {
                den.push(MathBox::Num(g.to_string()));
            }
            den.push(pi());
            den.push(MathBox::ThinSpace);
            den.push(fence(Delim::Paren, inner));
            MathBox::Frac {
                num: Box::new(MathBox::Num(d.to_string())),
                den: Box::new(MathBox::Row(den)),
                small: false,
            }
        }
    }
}
