//! The math syntax of `.deriv` files: a tokenizer, a recursive-descent parser with positions, and
//! a printer whose output parses back to the same tree.
//!
//! ```text
//! expr    := term (("+" | "-") term)*
//! term    := unary (("*" | "/" | juxtaposition) unary)*
//! unary   := ("-" | "+") unary | power
//! power   := primary ("^" unary | "²" | "³")?
//! primary := number | name | "π" | func arg | "(" expr ")" | "√" primary
//!          | "[" expr "]_" bound "^" bound                 bracket  [F]_{t=0}^{1}
//!          | "∫_" bound "^" bound expr "d" var             integral ∫_0^{π/2} … dθ
//!          | "∫_Ω" expr "dω"                               hemisphere
//!          | "int(" expr "," var "," expr "," expr ")"
//! func    := cos | sin | sqrt | exp | ln, optionally with a power: cos^n θ = (cos θ)^n
//! ```
//!
//! ASCII and Unicode spellings are equal: `pi`/`π`, `theta`/`θ`, `phi`/`φ`, `int`/`∫`, `*`/`·`,
//! `-`/`−`, `sqrt`/`√`, `omega`/`Ω`.

use std::fmt;

use rug::{Integer, Rational};

/// Names that are functions or keywords, never variables.
const RESERVED: [&str; 7] = ["cos", "sin", "sqrt", "exp", "ln", "log", "int"];

const INFINITE: &str =
    "infinite bounds are not supported: the lobes' integrals are over finite intervals";

/// The deepest nesting the parser accepts (each level is a recursion).
pub const MAX_DEPTH: usize = 200;

/// A function of one argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// cos.
    Cos,
    /// sin.
    Sin,
    /// Square root.
    Sqrt,
    /// exp.
    Exp,
    /// Natural logarithm.
    Ln,
}

impl Func {
    fn name(self) -> &'static str {
        match self {
            Func::Cos => "cos",
            Func::Sin => "sin",
            Func::Sqrt => "sqrt",
            Func::Exp => "exp",
            Func::Ln => "ln",
        }
    }
}

/// A parsed expression.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Ast {
    /// An exact number (decimals are rationals).
    Num(Rational),
    /// n, t, θ, φ, or the name of a claim.
    Var(String),
    /// π.
    Pi,
    /// −a.
    Neg(Box<Ast>),
    /// a + b.
    Add(Box<Ast>, Box<Ast>),
    /// a − b.
    Sub(Box<Ast>, Box<Ast>),
    /// a·b.
    Mul(Box<Ast>, Box<Ast>),
    /// a/b.
    Div(Box<Ast>, Box<Ast>),
    /// a^b.
    Pow(Box<Ast>, Box<Ast>),
    /// f(a).
    Call(Func, Box<Ast>),
    /// ∫_lo^hi body d(var).
    Int {
        /// Integrand.
        body: Box<Ast>,
        /// Variable.
        var: String,
        /// Lower bound.
        lo: Box<Ast>,
        /// Upper bound.
        hi: Box<Ast>,
    },
    /// ∫_Ω body dω.
    Hemisphere(Box<Ast>),
    /// \[body\]_lo^hi, in `var` if given.
    Bracket {
        /// The function.
        body: Box<Ast>,
        /// The variable, if written (`[…]_{t=0}^{1}`).
        var: Option<String>,
        /// Lower bound.
        lo: Box<Ast>,
        /// Upper bound.
        hi: Box<Ast>,
    },
}

/// A parse error at a character column (1-based) of the parsed text.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct ParseError {
    /// 1-based column (in characters).
    pub column: usize,
    /// What went wrong and what was expected.
    pub message: String,
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(Rational),
    Ident(String),
    Sym(char),
    End,
}

/// Canonical spelling of a variable or name.
fn canonical_ident(s: &str) -> String {
    match s {
        "theta" => "θ".into(),
        "phi" => "φ".into(),
        "pi" => "π".into(),
        "omega" => "ω".into(),
        "Omega" => "Ω".into(),
        other => other.to_string(),
    }
}

fn is_ident_char(c: char) -> bool {
    c.is_alphanumeric() && !matches!(c, '²' | '³' | 'π')
}

fn tokenize(src: &str) -> Result<Vec<(Tok, usize)>, ParseError> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let col = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit)) {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '-' || chars[j] == '+' || chars[j] == '−') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    i = j;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            let text: String = chars[start..i].iter().collect::<String>().replace('−', "-");
            let v = parse_number(&text).ok_or_else(|| ParseError {
                column: col,
                message: format!("'{text}' is not a number"),
            })?;
            out.push((Tok::Num(v), col));
            continue;
        }
        if c == 'π' {
            out.push((Tok::Ident("π".into()), col));
            i += 1;
            continue;
        }
        if c.is_alphabetic() {
            let start = i;
            while i < chars.len() && (is_ident_char(chars[i])) {
                i += 1;
            }
            let s: String = chars[start..i].iter().collect();
            out.push((Tok::Ident(canonical_ident(&s)), col));
            continue;
        }
        let sym = match c {
            '−' => '-',
            '·' | '×' => '*',
            '+' | '-' | '*' | '/' | '^' | '(' | ')' | '[' | ']' | ',' | '_' | '{' | '}' | '='
            | '∫' | '√' | '²' | '³' => c,
            other => {
                return Err(ParseError {
                    column: col,
                    message: format!("unexpected character '{other}'"),
                });
            }
        };
        out.push((Tok::Sym(sym), col));
        i += 1;
    }
    out.push((Tok::End, chars.len() + 1));
    Ok(out)
}

/// Decimal (with exponent) as an exact rational, bounded so that no input builds a huge number.
fn parse_number(s: &str) -> Option<Rational> {
    let (mant, exp) = match s.find(['e', 'E']) {
        Some(k) => (&s[..k], s[k + 1..].parse::<i64>().ok()?),
        None => (s, 0),
    };
    if mant.matches('.').count() > 1 || mant.len() > 1000 || exp.unsigned_abs() > 1000 {
        return None;
    }
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let digits: Integer = format!("{int}{frac}").parse().ok()?;
    let scale = exp - frac.len() as i64;
    let p = Integer::from(Integer::u_pow_u(10, scale.unsigned_abs() as u32));
    Some(if scale >= 0 {
        Rational::from(digits * p)
    } else {
        Rational::from((digits, p))
    })
}

const D_VARS: [&str; 6] = ["dθ", "dt", "dφ", "dω", "du", "dn"];

struct Parser {
    toks: Vec<(Tok, usize)>,
    pos: usize,
    depth: usize,
    advanced: bool,
}

type PResult = Result<Ast, ParseError>;

impl Parser {
    fn peek(&self) -> &Tok {
        &self.toks[self.pos].0
    }
    fn col(&self) -> usize {
        self.toks[self.pos].1
    }
    fn bump(&mut self) -> Tok {
        let t = self.toks[self.pos].0.clone();
        self.advanced = self.pos + 1 < self.toks.len();
        if self.advanced {
            self.pos += 1;
        }
        t
    }
    /// Undoes the last `bump` (which does not move past the end).
    fn back(&mut self) {
        if self.advanced {
            self.pos -= 1;
            self.advanced = false;
        }
    }
    fn err(&self, expected: &str) -> ParseError {
        let found = match self.peek() {
            Tok::Num(v) => format!("the number {v}"),
            Tok::Ident(s) => format!("'{s}'"),
            Tok::Sym(c) => format!("'{c}'"),
            Tok::End => "the end of the line".into(),
        };
        ParseError {
            column: self.col(),
            message: format!("expected {expected}, found {found}"),
        }
    }
    fn eat(&mut self, c: char) -> bool {
        if *self.peek() == Tok::Sym(c) {
            self.bump();
            true
        } else {
            false
        }
    }
    fn expect(&mut self, c: char) -> Result<(), ParseError> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(self.err(&format!("'{c}'")))
        }
    }
    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ParseError {
                column: self.col(),
                message: format!("expression nested more than {MAX_DEPTH} levels deep"),
            });
        }
        Ok(())
    }

    fn expr(&mut self) -> PResult {
        self.enter()?;
        let mut a = self.term()?;
        loop {
            if self.eat('+') {
                a = Ast::Add(Box::new(a), Box::new(self.term()?));
            } else if self.eat('-') {
                a = Ast::Sub(Box::new(a), Box::new(self.term()?));
            } else {
                break;
            }
        }
        self.depth -= 1;
        Ok(a)
    }

    fn starts_primary(&self) -> bool {
        match self.peek() {
            Tok::Num(_) => true,
            Tok::Ident(s) => !D_VARS.contains(&s.as_str()) && !is_d_var(s),
            Tok::Sym(c) => matches!(c, '(' | '[' | '∫' | '√'),
            Tok::End => false,
        }
    }

    fn term(&mut self) -> PResult {
        let mut a = self.unary()?;
        loop {
            if self.eat('*') {
                a = Ast::Mul(Box::new(a), Box::new(self.unary()?));
            } else if self.eat('/') {
                a = Ast::Div(Box::new(a), Box::new(self.unary()?));
            } else if self.starts_primary() {
                a = Ast::Mul(Box::new(a), Box::new(self.power()?));
            } else {
                break;
            }
        }
        Ok(a)
    }

    fn unary(&mut self) -> PResult {
        self.enter()?;
        let r = if self.eat('-') {
            Ast::Neg(Box::new(self.unary()?))
        } else if self.eat('+') {
            self.unary()?
        } else {
            self.power()?
        };
        self.depth -= 1;
        Ok(r)
    }

    fn power(&mut self) -> PResult {
        let base = self.primary()?;
        self.exponent(base)
    }

    fn exponent(&mut self, base: Ast) -> PResult {
        if self.eat('^') {
            let e = self.unary_no_juxt()?;
            Ok(Ast::Pow(Box::new(base), Box::new(e)))
        } else if self.eat('²') {
            Ok(Ast::Pow(
                Box::new(base),
                Box::new(Ast::Num(Rational::from(2))),
            ))
        } else if self.eat('³') {
            Ok(Ast::Pow(
                Box::new(base),
                Box::new(Ast::Num(Rational::from(3))),
            ))
        } else {
            Ok(base)
        }
    }

    /// An exponent: a signed primary (`^n`, `^-2`, `^(n+1)`, `^{n/2}`), without juxtaposition.
    fn unary_no_juxt(&mut self) -> PResult {
        self.enter()?;
        let r = if self.eat('-') {
            Ast::Neg(Box::new(self.unary_no_juxt()?))
        } else if self.eat('{') {
            let e = self.expr()?;
            self.expect('}')?;
            e
        } else {
            let p = self.primary()?;
            self.exponent(p)?
        };
        self.depth -= 1;
        Ok(r)
    }

    fn bound(&mut self) -> PResult {
        if self.eat('{') {
            let e = self.expr()?;
            self.expect('}')?;
            Ok(e)
        } else if self.eat('(') {
            let e = self.expr()?;
            self.expect(')')?;
            Ok(e)
        } else {
            let neg = self.eat('-');
            let p = self.primary_atom()?;
            Ok(if neg { Ast::Neg(Box::new(p)) } else { p })
        }
    }

    /// A number, name or π (no calls): for bounds.
    fn primary_atom(&mut self) -> PResult {
        let col = self.col();
        match self.bump() {
            Tok::Ident(s) if s == "inf" || s == "infinity" => Err(ParseError {
                column: col,
                message: INFINITE.into(),
            }),
            Tok::Ident(s) if RESERVED.contains(&s.as_str()) => Err(ParseError {
                column: col,
                message: format!("'{s}' is a function, not a value: write {s}(…)"),
            }),
            Tok::Num(v) => Ok(Ast::Num(v)),
            Tok::Ident(s) if s == "π" => Ok(Ast::Pi),
            Tok::Ident(s) => Ok(Ast::Var(s)),
            _ => {
                self.back();
                Err(self.err("a bound (a number, π, or {…})"))
            }
        }
    }

    fn primary(&mut self) -> PResult {
        self.enter()?;
        let r = self.primary_inner();
        self.depth -= 1;
        r
    }

    fn primary_inner(&mut self) -> PResult {
        match self.peek().clone() {
            Tok::Num(v) => {
                self.bump();
                Ok(Ast::Num(v))
            }
            Tok::Sym('(') => {
                self.bump();
                let e = self.expr()?;
                self.expect(')')?;
                Ok(e)
            }
            Tok::Sym('√') => {
                self.bump();
                let arg = self.primary()?;
                Ok(Ast::Call(Func::Sqrt, Box::new(arg)))
            }
            Tok::Sym('[') => {
                self.bump();
                let body = self.expr()?;
                self.expect(']')?;
                self.expect('_')?;
                let (var, lo) = if self.eat('{') {
                    let var = match (
                        self.peek().clone(),
                        &self.toks.get(self.pos + 1).map(|t| t.0.clone()),
                    ) {
                        (Tok::Ident(v), Some(Tok::Sym('='))) => {
                            self.bump();
                            self.bump();
                            Some(v)
                        }
                        _ => None,
                    };
                    let lo = self.expr()?;
                    self.expect('}')?;
                    (var, lo)
                } else {
                    (None, self.bound()?)
                };
                self.expect('^')?;
                let hi = self.bound()?;
                Ok(Ast::Bracket {
                    body: Box::new(body),
                    var,
                    lo: Box::new(lo),
                    hi: Box::new(hi),
                })
            }
            Tok::Sym('∫') => {
                self.bump();
                self.integral_sub()
            }
            Tok::Ident(s) => {
                let col = self.col();
                self.bump();
                match s.as_str() {
                    "π" => Ok(Ast::Pi),
                    "int" => {
                        if self.eat('(') {
                            let body = self.expr()?;
                            self.expect(',')?;
                            let var = match self.bump() {
                                Tok::Ident(v) => v,
                                _ => {
                                    self.back();
                                    return Err(self.err("the integration variable"));
                                }
                            };
                            self.expect(',')?;
                            let lo = self.expr()?;
                            self.expect(',')?;
                            let hi = self.expr()?;
                            self.expect(')')?;
                            Ok(Ast::Int {
                                body: Box::new(body),
                                var,
                                lo: Box::new(lo),
                                hi: Box::new(hi),
                            })
                        } else {
                            self.integral_sub()
                        }
                    }
                    "cos" | "sin" | "sqrt" | "exp" | "ln" | "log" => {
                        let f = match s.as_str() {
                            "cos" => Func::Cos,
                            "sin" => Func::Sin,
                            "sqrt" => Func::Sqrt,
                            "exp" => Func::Exp,
                            _ => Func::Ln,
                        };
                        // cos^e x = (cos x)^e
                        let power = if self.eat('^') {
                            Some(self.unary_no_juxt()?)
                        } else {
                            None
                        };
                        let arg = if self.eat('(') {
                            let e = self.expr()?;
                            self.expect(')')?;
                            e
                        } else {
                            match self.peek() {
                                Tok::Ident(_) | Tok::Num(_) => self.primary_atom()?,
                                _ => return Err(self.err(&format!("the argument of {}", f.name()))),
                            }
                        };
                        let call = Ast::Call(f, Box::new(arg));
                        Ok(match power {
                            Some(e) => Ast::Pow(Box::new(call), Box::new(e)),
                            None => call,
                        })
                    }
                    "inf" | "infinity" => Err(ParseError {
                        column: col,
                        message: INFINITE.into(),
                    }),
                    _ if s
                        .chars()
                        .all(|c| c.is_alphabetic() || c == 'ₙ' || c.is_ascii_digit()) =>
                    {
                        if matches!(self.peek(), Tok::Sym('(')) && !is_known_var(&s) && s.len() > 1
                        {
                            return Err(ParseError {
                                column: col,
                                message: format!(
                                    "unknown function '{s}'; known: cos, sin, sqrt, exp, ln"
                                ),
                            });
                        }
                        Ok(Ast::Var(s))
                    }
                    _ => Err(ParseError {
                        column: col,
                        message: format!("unexpected '{s}'"),
                    }),
                }
            }
            _ => Err(self.err("a number, a name, '(' or an integral")),
        }
    }

    /// After `∫` or `int`: `_lo^hi body dvar` or `_Ω body dω`.
    fn integral_sub(&mut self) -> PResult {
        self.expect('_')?;
        if matches!(self.peek(), Tok::Ident(s) if s == "Ω") {
            self.bump();
            let body = self.expr()?;
            match self.bump() {
                Tok::Ident(d) if d == "dω" || d == "domega" => Ok(Ast::Hemisphere(Box::new(body))),
                _ => {
                    self.back();
                    Err(self.err("'dω' closing the hemisphere integral"))
                }
            }
        } else {
            let lo = self.bound()?;
            self.expect('^')?;
            let hi = self.bound()?;
            let body = self.expr()?;
            match self.bump() {
                Tok::Ident(d) if is_d_var(&d) => {
                    let var = canonical_ident(&d[1..]);
                    Ok(Ast::Int {
                        body: Box::new(body),
                        var,
                        lo: Box::new(lo),
                        hi: Box::new(hi),
                    })
                }
                _ => {
                    self.back();
                    Err(self.err("the differential (dθ, dt, dφ) closing the integral"))
                }
            }
        }
    }
}

fn is_known_var(s: &str) -> bool {
    matches!(s, "n" | "t" | "θ" | "φ" | "u")
}

fn is_d_var(s: &str) -> bool {
    D_VARS.contains(&s) || matches!(s, "dtheta" | "dphi" | "domega")
}

/// Parses one expression (the whole text).
///
/// # Errors
/// [`ParseError`] with the column of the offending character and what was expected.
///
/// ```
/// use brdfnorm::derivation::syntax::parse_expr;
/// let e = parse_expr("2π ∫_0^{π/2} cos^n θ sin θ dθ").unwrap();
/// assert_eq!(e.to_string(), "2*π*int(cos(θ)^n*sin(θ), θ, 0, π/2)");
/// assert_eq!(parse_expr("(n+2").unwrap_err().message, "expected ')', found the end of the line");
/// ```
pub fn parse_expr(src: &str) -> Result<Ast, ParseError> {
    let toks = tokenize(src)?;
    let mut p = Parser {
        toks,
        pos: 0,
        depth: 0,
        advanced: false,
    };
    let e = p.expr()?;
    if *p.peek() != Tok::End {
        return Err(p.err("an operator or the end of the line"));
    }
    Ok(e)
}

/// p/q as an exact decimal when q = 2^a·5^b (every literal the parser reads is one).
fn terminating_decimal(v: &Rational) -> Option<String> {
    if v.cmp0().is_lt() {
        return None;
    }
    let mut q = v.denom().clone();
    let (mut twos, mut fives) = (0u32, 0u32);
    while q.is_divisible_u(2) {
        q /= 2;
        twos += 1;
    }
    while q.is_divisible_u(5) {
        q /= 5;
        fives += 1;
    }
    if q != 1 {
        return None;
    }
    let k = twos.max(fives);
    let scaled = (v.numer() * Integer::from(Integer::u_pow_u(10, k))) / v.denom();
    let digits = format!("{:0>width$}", scaled.to_string(), width = k as usize + 1);
    let (int, frac) = digits.split_at(digits.len() - k as usize);
    Some(format!("{int}.{frac}"))
}

/// Whether an exponent reads back without parentheses: a primary, a power, or a negation of one
/// (`2^-n`, `t^n^2`).
fn plain_exponent(b: &Ast) -> bool {
    match b {
        Ast::Neg(x) => plain_exponent(x),
        other => prec(other) >= 4,
    }
}

fn prec(a: &Ast) -> u8 {
    match a {
        Ast::Add(..) | Ast::Sub(..) => 1,
        Ast::Mul(..) | Ast::Div(..) => 2,
        Ast::Neg(_) => 3,
        Ast::Pow(..) => 4,
        _ => 5,
    }
}

/// Fully explicit ASCII-operator syntax that [`parse_expr`] reads back to the same tree.
impl fmt::Display for Ast {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let wrap = |f: &mut fmt::Formatter<'_>, a: &Ast, min: u8| -> fmt::Result {
            if prec(a) < min {
                write!(f, "({a})")
            } else {
                write!(f, "{a}")
            }
        };
        match self {
            Ast::Num(v) => {
                if *v.denom() == 1 {
                    if v.cmp0().is_lt() {
                        write!(f, "({v})")
                    } else {
                        write!(f, "{v}")
                    }
                } else if let Some(d) = terminating_decimal(v) {
                    f.write_str(&d)
                } else {
                    write!(f, "({}/{})", v.numer(), v.denom())
                }
            }
            Ast::Var(s) => f.write_str(s),
            Ast::Pi => f.write_str("π"),
            Ast::Neg(a) => {
                // "--x" rather than "-(-x)": parentheses would nest deeper than the input did.
                f.write_str("-")?;
                if matches!(a.as_ref(), Ast::Neg(_)) {
                    write!(f, "{a}")
                } else {
                    wrap(f, a, 4)
                }
            }
            Ast::Add(a, b) => {
                wrap(f, a, 1)?;
                f.write_str(" + ")?;
                wrap(f, b, 2)
            }
            Ast::Sub(a, b) => {
                wrap(f, a, 1)?;
                f.write_str(" - ")?;
                wrap(f, b, 2)
            }
            Ast::Mul(a, b) => {
                wrap(f, a, 2)?;
                f.write_str("*")?;
                wrap(f, b, 3)
            }
            Ast::Div(a, b) => {
                wrap(f, a, 2)?;
                f.write_str("/")?;
                wrap(f, b, 3)
            }
            Ast::Pow(a, b) => {
                wrap(f, a, 5)?;
                f.write_str("^")?;
                if plain_exponent(b) {
                    write!(f, "{b}")
                } else {
                    write!(f, "({b})")
                }
            }
            Ast::Call(func, a) => write!(f, "{}({a})", func.name()),
            Ast::Int { body, var, lo, hi } => write!(f, "int({body}, {var}, {lo}, {hi})"),
            Ast::Hemisphere(b) => write!(f, "∫_Ω {b} dω"),
            Ast::Bracket { body, var, lo, hi } => match var {
                Some(v) => write!(f, "[{body}]_{{{v}={lo}}}^{{{hi}}}"),
                None => write!(f, "[{body}]_{{{lo}}}^{{{hi}}}"),
            },
        }
    }
}
