//! The math syntax of derivations — the plain `.deriv` spelling and LaTeX math — a
//! recursive-descent parser with positions over the tokens of `tokens.rs`, and a printer
//! whose output parses back to the same tree.
//!
//! ```text
//! expr    := term (("+" | "-") term)*
//! term    := unary (("*" | "/" | juxtaposition) unary | "|_" bound "^" bound)*
//! unary   := ("-" | "+") unary | power
//! power   := primary ("^" exponent)?              ² ³ ⁿ are "^" and a group
//! primary := number | name | "π" | func arg | "(" expr ")" | "{" expr "}" | "√" primary
//!          | "\frac" group group
//!          | "[" expr "]" ("_" bound "^" bound)?   bracket [F]_{t=0}^{1}, or grouping
//!          | "\left." expr "|_" bound "^" bound   evaluation bar
//!          | "∫_" bound "^" bound expr "d"var       integral ∫_0^{π/2} … dθ, any variable
//!          | "∫_" bound "^" bound "d"var term       the differential first
//!          | "∫_Ω" expr "dω"                        hemisphere (also \iint_\Omega)
//!          | "int(" expr "," var "," expr "," expr ")"
//! func    := cos | sin | sqrt | exp | ln, optionally with a power: cos^n θ = (cos θ)^n
//! ```
//!
//! ASCII, Unicode and LaTeX spellings are equal: `pi`/`π`/`\pi`, `theta`/`θ`/`\theta`,
//! `int`/`∫`/`\int`, `*`/`·`/`\cdot`, `-`/`−`, `sqrt`/`√`/`\sqrt`, `omega`/`Ω`/`\Omega`.
//! Sums and products longer than 16 operands are built balanced, so no later pass recurses on
//! the length of a line.

use std::fmt;

use rug::{Integer, Rational};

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
    /// The function's name as written.
    pub fn name(self) -> &'static str {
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

pub use super::tokens::ParseError;
use super::tokens::{FUNCTIONS, Tok, is_differential, tokenize};

/// A lower limit and the variable it names, if it names one (`{t=0}`).
struct LowerLimit(Option<String>, Ast);

const INFINITE: &str = "infinite bounds are not supported: the lobes' integrals are over finite intervals (substitute to a finite interval, e.g. x = t/(1 − t), to have it checked)";

/// The deepest nesting the parser accepts (each level is a recursion).
pub const MAX_DEPTH: usize = 200;

/// Sums and products with more operands than this are built as balanced trees, so that a long
/// flat line costs recursion depth log₂ of its length in every later pass, not its length.
const FLAT_CHAIN: usize = 16;

/// How the text is read.
#[derive(Clone, Debug, Default)]
pub struct Dialect {
    /// LaTeX math: runs of Latin letters are products of one-letter variables.
    pub latex: bool,
    /// Names of claims that may be written with an argument, `E(n)`, meaning the claim itself.
    pub claims: std::collections::BTreeSet<String>,
    /// Words the document uses as names (`\mathit{BRDF}`, `Area = …`): a run of letters in LaTeX
    /// that spells one is that name, not a product of letters.
    pub words: std::collections::BTreeSet<String>,
    /// Functions the document defines with an argument (`p(θ) = …`): for each letter, its
    /// definitions by parameter, the most recent last. A use `p(x)` is the body with the
    /// parameter replaced by x; texts write one letter for several densities and tell them
    /// apart by the argument's letter (`p(θ)`, `p(φ)`), so a use whose argument is a parameter's
    /// letter means that definition, any other the most recent.
    pub functions: std::collections::BTreeMap<String, Vec<(String, Ast)>>,
}

struct Parser {
    toks: Vec<(Tok, usize)>,
    pos: usize,
    depth: usize,
    advanced: bool,
    /// Open `\left.` evaluations: inside one, `|_a^b` closes it instead of acting postfix.
    open_evals: usize,
    claims: std::collections::BTreeSet<String>,
    functions: std::collections::BTreeMap<String, Vec<(String, Ast)>>,
}

type PResult = Result<Ast, ParseError>;

/// a₁ ± a₂ ± … as a left-nested chain when short (so that printing reproduces it), balanced when
/// long. The first term's own chain counts: `(a + b) + c` prints as `a + b + c`, and the tree
/// must not change shape when read back.
fn build_sum(mut terms: Vec<(bool, Ast)>) -> Ast {
    // Unfold the first term's left spine into the list.
    loop {
        let (neg, first) = &terms[0];
        if *neg {
            break;
        }
        let (a, b, sub) = match first {
            Ast::Add(a, b) => ((**a).clone(), (**b).clone(), false),
            Ast::Sub(a, b) => ((**a).clone(), (**b).clone(), true),
            _ => break,
        };
        if chain_len_sum(first) + terms.len() <= FLAT_CHAIN + 1 {
            break;
        }
        terms[0] = (false, a);
        terms.insert(1, (sub, b));
    }
    if terms.len() <= FLAT_CHAIN {
        let mut it = terms.into_iter();
        let (neg0, first) = it.next().expect("a sum has a first term");
        let mut acc = if neg0 {
            Ast::Neg(Box::new(first))
        } else {
            first
        };
        for (neg, t) in it {
            acc = if neg {
                Ast::Sub(Box::new(acc), Box::new(t))
            } else {
                Ast::Add(Box::new(acc), Box::new(t))
            };
        }
        return acc;
    }
    let items: Vec<Ast> = terms
        .into_iter()
        .map(|(neg, t)| if neg { Ast::Neg(Box::new(t)) } else { t })
        .collect();
    balanced(items, &|a, b| Ast::Add(Box::new(a), Box::new(b)))
}

/// The number of terms a sum prints as at its top level (its left spine).
fn chain_len_sum(a: &Ast) -> usize {
    let mut n = 1;
    let mut x = a;
    while let Ast::Add(l, _) | Ast::Sub(l, _) = x {
        n += 1;
        x = l;
    }
    n
}

/// The number of factors a product prints as at its top level (its left spine).
fn chain_len_product(a: &Ast) -> usize {
    let mut n = 1;
    let mut x = a;
    while let Ast::Mul(l, _) | Ast::Div(l, _) = x {
        n += 1;
        x = l;
    }
    n
}

fn balanced(mut items: Vec<Ast>, join: &dyn Fn(Ast, Ast) -> Ast) -> Ast {
    // Pairwise passes: depth ⌈log₂ len⌉, no recursion on the length.
    while items.len() > 1 {
        let mut next = Vec::with_capacity(items.len().div_ceil(2));
        let mut it = items.into_iter();
        while let Some(a) = it.next() {
            match it.next() {
                Some(b) => next.push(join(a, b)),
                None => next.push(a),
            }
        }
        items = next;
    }
    items.pop().expect("at least one item")
}

/// a₁ ·/ a₂ ·/ … likewise: a long chain is (balanced product of the numerators) / (balanced
/// product of the denominators).
fn build_product(mut factors: Vec<(bool, Ast)>) -> Ast {
    loop {
        let (a, b, div) = match &factors[0].1 {
            Ast::Mul(a, b) => ((**a).clone(), (**b).clone(), false),
            Ast::Div(a, b) => ((**a).clone(), (**b).clone(), true),
            _ => break,
        };
        if chain_len_product(&factors[0].1) + factors.len() <= FLAT_CHAIN + 1 {
            break;
        }
        factors[0] = (false, a);
        factors.insert(1, (div, b));
    }
    if factors.len() <= FLAT_CHAIN {
        let mut it = factors.into_iter();
        let (_, mut acc) = it.next().expect("a product has a first factor");
        for (div, f) in it {
            acc = if div {
                Ast::Div(Box::new(acc), Box::new(f))
            } else {
                Ast::Mul(Box::new(acc), Box::new(f))
            };
        }
        return acc;
    }
    let (den, num): (Vec<_>, Vec<_>) = factors.into_iter().partition(|(d, _)| *d);
    let mul = |a, b| Ast::Mul(Box::new(a), Box::new(b));
    let top = balanced(num.into_iter().map(|x| x.1).collect(), &mul);
    if den.is_empty() {
        top
    } else {
        Ast::Div(
            Box::new(top),
            Box::new(balanced(den.into_iter().map(|x| x.1).collect(), &mul)),
        )
    }
}

impl Parser {
    fn peek(&self) -> &Tok {
        &self.toks[self.pos].0
    }
    fn peek_at(&self, k: usize) -> &Tok {
        &self.toks[(self.pos + k).min(self.toks.len() - 1)].0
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
            Tok::Sym('⟦') => "'\\left.'".into(),
            Tok::Sym(c) => format!("'{c}'"),
            Tok::Frac => "'\\frac'".into(),
            Tok::Root => "'\\sqrt[…]'".into(),
            Tok::Vector(v) => format!("the vector '{v}'"),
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
        let mut terms = vec![(false, self.term()?)];
        loop {
            if self.eat('+') {
                terms.push((false, self.term()?));
            } else if self.eat('-') {
                terms.push((true, self.term()?));
            } else {
                break;
            }
        }
        self.depth -= 1;
        Ok(build_sum(terms))
    }

    fn starts_primary(&self) -> bool {
        match self.peek() {
            Tok::Num(_) | Tok::Frac | Tok::Root | Tok::Vector(_) => true,
            Tok::Ident(s) => !is_differential(s),
            Tok::Sym(c) => matches!(c, '(' | '[' | '{' | '∫' | '∬' | '√' | '⟦'),
            Tok::End => false,
        }
    }

    /// A postfix evaluation bar `|_a^b` (LaTeX `\Big|_0^1`) applies to the product before it.
    fn at_postfix_bar(&self) -> bool {
        self.open_evals == 0 && *self.peek() == Tok::Sym('|') && *self.peek_at(1) == Tok::Sym('_')
    }

    fn term(&mut self) -> PResult {
        let first = self.unary()?;
        self.term_after(first)
    }

    /// The rest of a product whose first factor is read: `· b / c …`.
    fn term_after(&mut self, first: Ast) -> PResult {
        let mut factors = vec![(false, first)];
        loop {
            if self.eat('*') {
                factors.push((false, self.unary()?));
            } else if self.eat('/') {
                factors.push((true, self.unary()?));
            } else if self.at_postfix_bar() {
                self.bump();
                let body = build_product(std::mem::take(&mut factors));
                factors.push((false, self.bracket_bounds(body)?));
            } else if self.starts_primary() {
                factors.push((false, self.power()?));
            } else {
                break;
            }
        }
        Ok(build_product(factors))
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
        let at = self.col();
        if self.eat('^') {
            let e = self.unary_no_juxt()?;
            if let Ast::Var(f) = &base
                && e == Ast::Neg(Box::new(Ast::Num(Rational::from(1))))
                && *self.peek() == Tok::Sym('(')
            {
                // F^{-1}(u): an inverse function, not F⁻¹·u.
                return Err(ParseError {
                    column: at,
                    message: format!(
                        "'{f}^{{-1}}(…)' is an inverse function, outside the language; write 1/{f}·(…) for the reciprocal"
                    ),
                });
            }
            if base == euler() {
                // e^x is exp x.
                return Ok(Ast::Call(Func::Exp, Box::new(e)));
            }
            let p = Ast::Pow(Box::new(base), Box::new(e));
            // x^a^b is x^(a^b) — already read by the exponent itself.
            Ok(p)
        } else {
            Ok(base)
        }
    }

    /// An exponent: a signed primary (`^n`, `^-2`, `^(n+1)`, `^{n/2}`), without juxtaposition.
    fn unary_no_juxt(&mut self) -> PResult {
        self.enter()?;
        let r = if self.eat('-') {
            Ast::Neg(Box::new(self.unary_no_juxt()?))
        } else if self.eat('+') {
            self.unary_no_juxt()?
        } else if self.eat('{') {
            let e = self.expr()?;
            self.expect('}')?;
            self.exponent(e)?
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
        } else if *self.peek() == Tok::Frac || matches!(self.peek(), Tok::Ident(s) if s == "sqrt") {
            // `^\frac{π}{2}`, `^\sqrt{3}`, `^sqrt(3)`: one command and its arguments, as TeX
            // takes them.
            self.primary()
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
            Tok::Ident(s) if s == "int" => Err(ParseError {
                column: col,
                message: "an integral in a bound: put the bound in braces, ^{∫ …}".into(),
            }),
            Tok::Ident(s) if FUNCTIONS.contains(&s.as_str()) => Err(ParseError {
                column: col,
                message: format!(
                    "'{s}' in a bound: put the bound in braces, ^{{{s}(…)}} (LaTeX ^{{\\{s} …}})"
                ),
            }),
            Tok::Num(v) => Ok(Ast::Num(v)),
            Tok::Ident(s) if s == "π" => Ok(Ast::Pi),
            Tok::Ident(s) if is_differential(&s) => {
                self.back();
                Err(self.err("a value"))
            }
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

    /// `{…}` or one token: the arguments of `\frac`.
    fn group(&mut self) -> PResult {
        if self.eat('{') {
            let e = self.expr()?;
            self.expect('}')?;
            Ok(e)
        } else {
            Err(self.err("'{' opening an argument of \\frac"))
        }
    }

    /// `_lo^hi` (or `^hi_lo`) after a bracket or an evaluation bar, and the bracket built.
    fn bracket_bounds(&mut self, body: Ast) -> PResult {
        let (var, lo, hi) = if self.eat('_') {
            let LowerLimit(var, lo) = self.lower_limit()?;
            self.expect('^')?;
            let LowerLimit(v2, hi) = self.lower_limit()?;
            (var.or(v2), lo, hi)
        } else if self.eat('^') {
            let LowerLimit(v2, hi) = self.lower_limit()?;
            self.expect('_')?;
            let LowerLimit(var, lo) = self.lower_limit()?;
            (var.or(v2), lo, hi)
        } else {
            return Err(self.err("'_' and the bounds of the evaluation"));
        };
        Ok(Ast::Bracket {
            body: Box::new(body),
            var,
            lo: Box::new(lo),
            hi: Box::new(hi),
        })
    }

    /// A limit, possibly naming the variable: `{t=0}`, `{x = 1/2}`, `{\theta=\pi/2}`.
    fn lower_limit(&mut self) -> Result<LowerLimit, ParseError> {
        if *self.peek() == Tok::Sym('{')
            && let Tok::Ident(v) = self.peek_at(1).clone()
            && *self.peek_at(2) == Tok::Sym('=')
        {
            self.bump();
            self.bump();
            self.bump();
            let lo = self.expr()?;
            self.expect('}')?;
            return Ok(LowerLimit(Some(v), lo));
        }
        Ok(LowerLimit(None, self.bound()?))
    }

    fn primary_inner(&mut self) -> PResult {
        match self.peek().clone() {
            Tok::Num(v) => {
                self.bump();
                Ok(Ast::Num(v))
            }
            Tok::Frac => {
                self.bump();
                let a = self.group()?;
                let b = self.group()?;
                Ok(Ast::Div(Box::new(a), Box::new(b)))
            }
            Tok::Root => {
                // \sqrt[k]{x} = x^(1/k).
                self.bump();
                let k = self.group()?;
                let x = self.group()?;
                Ok(Ast::Pow(
                    Box::new(x),
                    Box::new(Ast::Div(Box::new(Ast::Num(Rational::from(1))), Box::new(k))),
                ))
            }
            Tok::Vector(v) => Err(ParseError {
                column: self.col(),
                message: format!(
                    "'{v}' in bold is a vector: vectors are outside the language (write the angle, e.g. cos θ for n·l)"
                ),
            }),
            Tok::Sym('(') => {
                self.bump();
                let e = self.expr()?;
                self.expect(')')?;
                Ok(e)
            }
            Tok::Sym('{') => {
                self.bump();
                let e = self.expr()?;
                self.expect('}')?;
                Ok(e)
            }
            Tok::Sym('√') => {
                self.bump();
                let arg = self.primary()?;
                Ok(Ast::Call(Func::Sqrt, Box::new(arg)))
            }
            Tok::Sym('⟦') => {
                self.bump();
                self.open_evals += 1;
                let body = self.expr();
                self.open_evals -= 1;
                let body = body?;
                self.expect('|')?;
                self.bracket_bounds(body)
            }
            Tok::Sym('[') => {
                self.bump();
                let saved = self.open_evals;
                self.open_evals = 0;
                let body = self.expr();
                self.open_evals = saved;
                let body = body?;
                self.expect(']')?;
                if matches!(self.peek(), Tok::Sym('_') | Tok::Sym('^')) {
                    self.bracket_bounds(body)
                } else {
                    // Square brackets as parentheses: 8π/(n+2) [1 − …].
                    Ok(body)
                }
            }
            Tok::Sym('∫') => {
                self.bump();
                self.integral_sub()
            }
            Tok::Sym('∬') => {
                let col = self.col();
                self.bump();
                if *self.peek() == Tok::Sym('_')
                    && (matches!(self.peek_at(1), Tok::Ident(s) if s == "Ω")
                        || *self.peek_at(1) == Tok::Sym('{')
                            && matches!(self.peek_at(2), Tok::Ident(s) if s == "Ω"))
                {
                    self.integral_sub()
                } else {
                    Err(ParseError {
                        column: col,
                        message: "\\iint is read over Ω only (\\iint_\\Omega f \\,d\\omega); write two \\int for other domains".into(),
                    })
                }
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
                    "cos" | "sin" | "sqrt" | "exp" | "ln" | "log" => self.call(&s),
                    "pow" | "exp2" => {
                        // pow(a, b) and exp2(x), as shader code writes them.
                        if !self.eat('(') {
                            return Err(self.err(&format!("'(' after {s}")));
                        }
                        let a = self.expr()?;
                        let r = if s == "pow" {
                            self.expect(',')?;
                            let b = self.expr()?;
                            Ast::Pow(Box::new(a), Box::new(b))
                        } else {
                            Ast::Pow(Box::new(Ast::Num(Rational::from(2))), Box::new(a))
                        };
                        self.expect(')')?;
                        Ok(r)
                    }
                    "inf" | "infinity" => Err(ParseError {
                        column: col,
                        message: INFINITE.into(),
                    }),
                    _ if is_differential(&s) => {
                        self.back();
                        Err(self.err("a value (a differential closes an integral)"))
                    }
                    _ if *self.peek() == Tok::Sym('(') && self.functions.contains_key(&s) => {
                        // p(x) for a function the document defined as p(θ) = …: its body at x.
                        self.bump();
                        let arg = self.expr()?;
                        self.expect(')')?;
                        let defs = &self.functions[&s];
                        let (param, body) = match &arg {
                            Ast::Var(v) => defs.iter().find(|(p, _)| p == v),
                            _ => None,
                        }
                        .or(defs.last())
                        .expect("a defined function has a definition");
                        Ok(subst_var(body, param, &arg))
                    }
                    _ => {
                        // E(n) for a claim E: the claim itself.
                        if self.claims.contains(&s)
                            && *self.peek() == Tok::Sym('(')
                            && matches!(self.peek_at(1), Tok::Ident(v) if v == "n")
                            && *self.peek_at(2) == Tok::Sym(')')
                        {
                            self.bump();
                            self.bump();
                            self.bump();
                            return Ok(Ast::Var(s));
                        }
                        // F(b) with F not (yet) defined as a function: a function the checker does
                        // not know, not the product F·b it would otherwise be read as.
                        if *self.peek() == Tok::Sym('(')
                            && s != "n"
                            && matches!(self.peek_at(1), Tok::Ident(v) if !is_differential(v) && !FUNCTIONS.contains(&v.as_str()) && v != "π")
                            && *self.peek_at(2) == Tok::Sym(')')
                        {
                            let why = if self.claims.contains(&s) {
                                format!("'{s}(…)' is used before the document defines {s}")
                            } else {
                                format!(
                                    "'{s}(…)': {s} is applied like a function the document does not define (define it first, {s}(x) = …, or write a product as {s}·(…))"
                                )
                            };
                            return Err(ParseError {
                                column: col,
                                message: why,
                            });
                        }
                        if *self.peek() == Tok::Sym('(')
                            && !self.claims.contains(&s)
                            && s.chars().count() > 1
                            && !s.contains('_')
                        {
                            return Err(ParseError {
                                column: col,
                                message: format!(
                                    "unknown function '{s}'; known: cos, sin, sqrt, exp, ln (and pow, exp2 in code)"
                                ),
                            });
                        }
                        if s == "e" && !self.claims.contains(&s) {
                            return Ok(euler());
                        }
                        Ok(Ast::Var(s))
                    }
                }
            }
            _ => Err(self.err("a number, a name, '(' or an integral")),
        }
    }

    /// f, f^e, f² followed by its argument: `cos θ`, `cos(θ/2)`, `cos^n θ`, `sin²(2h)`,
    /// `\cos 2\theta`, `\sqrt{2}`.
    fn call(&mut self, s: &str) -> PResult {
        let f = match s {
            "cos" => Func::Cos,
            "sin" => Func::Sin,
            "sqrt" => Func::Sqrt,
            "exp" => Func::Exp,
            _ => Func::Ln,
        };
        // cos^e x = (cos x)^e
        let at = self.col();
        let power = if self.eat('^') {
            Some(self.unary_no_juxt()?)
        } else {
            None
        };
        if power == Some(Ast::Neg(Box::new(Ast::Num(Rational::from(1))))) && f != Func::Sqrt {
            // \cos^{-1} x is arccos x by convention, not 1/cos x: refused, never misread.
            return Err(ParseError {
                column: at,
                message: format!(
                    "'{}^{{-1}}' is the inverse function (arc{}), outside the language; write 1/{}(…) for the reciprocal",
                    f.name(),
                    f.name(),
                    f.name()
                ),
            });
        }
        let arg = if self.eat('(') {
            let e = self.expr()?;
            self.expect(')')?;
            e
        } else if self.eat('{') {
            let e = self.expr()?;
            self.expect('}')?;
            e
        } else if *self.peek() == Tok::Sym('[') && f != Func::Sqrt {
            self.primary()?
        } else {
            match self.peek().clone() {
                // cos 2h, \sin 2\theta: a number times a name.
                Tok::Num(v) if matches!(self.peek_at(1), Tok::Ident(x) if !is_differential(x) && !FUNCTIONS.contains(&x.as_str())) =>
                {
                    self.bump();
                    let x = self.primary_atom()?;
                    Ast::Mul(Box::new(Ast::Num(v)), Box::new(x))
                }
                Tok::Ident(x) if FUNCTIONS.contains(&x.as_str()) => {
                    // sin cos θ is sin(cos θ)
                    self.bump();
                    self.call(&x)?
                }
                Tok::Ident(x) if !is_differential(&x) => self.primary_atom()?,
                Tok::Num(_) => self.primary_atom()?,
                Tok::Frac | Tok::Sym('√') => self.primary()?,
                _ => return Err(self.err(&format!("the argument of {}", f.name()))),
            }
        };
        let call = Ast::Call(f, Box::new(arg));
        Ok(match power {
            Some(e) => Ast::Pow(Box::new(call), Box::new(e)),
            None => call,
        })
    }

    /// The upper hemisphere written as a domain of integration after `_`: Ω, Ω⁺, Ω_+, `{\Omega^+}`,
    /// H², `\mathcal{H}^2`, `\mathcal{H}^2_+`, S²₊, `\mathbb{S}^2_+`. Consumes it and returns
    /// true when it is one; the whole sphere S² is refused.
    fn hemisphere_domain(&mut self) -> Result<bool, ParseError> {
        let start = self.pos;
        let col = self.col();
        let braced = self.eat('{');
        let letter = match self.peek() {
            Tok::Ident(s) if matches!(s.as_str(), "Ω" | "H" | "S") => s.clone(),
            _ => {
                self.pos = start;
                return Ok(false);
            }
        };
        self.bump();
        let (mut plus, mut two, mut scripts) = (false, false, 0);
        while matches!(self.peek(), Tok::Sym('^') | Tok::Sym('_')) {
            let save = self.pos;
            self.bump();
            let inner_braced = self.eat('{');
            let mut any = false;
            loop {
                match self.peek() {
                    Tok::Sym('+') => plus = true,
                    Tok::Num(v) if *v == 2 => two = true,
                    _ => break,
                }
                any = true;
                self.bump();
                if !inner_braced {
                    break;
                }
            }
            if !any || (inner_braced && !self.eat('}')) {
                self.pos = save;
                break;
            }
            scripts += 1;
        }
        if braced && !self.eat('}') {
            self.pos = start;
            return Ok(false);
        }
        let next_is_bound = *self.peek() == Tok::Sym('^');
        let hemisphere = match letter.as_str() {
            "Ω" => true,
            "H" => (scripts > 0 || !next_is_bound) && !(scripts == 0 && braced && next_is_bound),
            _ if plus => true,
            _ if two => {
                return Err(ParseError {
                    column: col,
                    message: "an integral over the whole sphere S² is outside the language (the lobes integrate over the upper hemisphere: S²₊, H², Ω)".into(),
                });
            }
            _ => false,
        };
        if !hemisphere || (letter != "Ω" && scripts == 0 && next_is_bound) {
            self.pos = start;
            return Ok(false);
        }
        Ok(true)
    }

    /// After `∫` or `int`: `_lo^hi body dvar` (bounds in either order, either naming the
    /// variable), `_Ω body dω` (any name of the hemisphere, dω with any subscript), or the
    /// differential first: `∫_0^1 dx x^n`, `∫_0^7 dx`.
    fn integral_sub(&mut self) -> PResult {
        let col = self.col();
        let (named, lo, hi) = if self.eat('_') {
            if self.hemisphere_domain()? {
                return self.hemisphere_integral();
            }
            let LowerLimit(v1, lo) = self.lower_limit()?;
            self.expect('^')?;
            let LowerLimit(v2, hi) = self.lower_limit()?;
            (v1.or(v2), lo, hi)
        } else if self.eat('^') {
            let LowerLimit(v2, hi) = self.lower_limit()?;
            self.expect('_')?;
            let LowerLimit(v1, lo) = self.lower_limit()?;
            (v1.or(v2), lo, hi)
        } else if self.eat('[') {
            // ∫[a, b] f dx: the interval written after the sign, as code comments write it.
            let lo = self.expr()?;
            self.expect(',')?;
            let hi = self.expr()?;
            self.expect(']')?;
            (None, lo, hi)
        } else {
            return Err(ParseError {
                column: col,
                message: "expected the bounds of the integral (∫_a^b); indefinite integrals are not checked".into(),
            });
        };
        let build = |body: Ast, d: &str, at: usize| -> PResult {
            let var = d[1..].to_string();
            if let Some(v) = &named
                && *v != var
            {
                return Err(ParseError {
                    column: at,
                    message: format!("the bounds name {v} but the differential is {d}"),
                });
            }
            Ok(Ast::Int {
                body: Box::new(body),
                var,
                lo: Box::new(lo.clone()),
                hi: Box::new(hi.clone()),
            })
        };
        // The differential first: the integrand is the product after it (1 if none).
        if let Tok::Ident(d) = self.peek().clone()
            && is_differential(&d)
        {
            let at = self.col();
            self.bump();
            let body = if self.starts_primary() {
                self.term()?
            } else if matches!(self.peek(), Tok::Sym('/' | '*')) {
                // `∫_1^2 dx/x`: the integrand is 1/x, not the integral divided by x.
                self.term_after(Ast::Num(Rational::from(1)))?
            } else {
                Ast::Num(Rational::from(1))
            };
            return build(body, &d, at);
        }
        let body = self.expr()?;
        let at = self.col();
        match self.bump() {
            Tok::Ident(d) if is_differential(&d) => build(body, &d, at),
            _ => {
                self.back();
                Err(self.err("the differential (dx, dθ, dt, …) closing the integral"))
            }
        }
    }

    /// `f dω` after a hemisphere domain, or `dω f`; with `dω_i`, θ_i and φ_i in f are its
    /// polar and azimuthal angles.
    fn hemisphere_integral(&mut self) -> PResult {
        let is_solid_angle =
            |d: &str| is_differential(d) && (d[1..].starts_with('ω') || d[1..].starts_with('Ω'));
        let (body, d) = if let Tok::Ident(d) = self.peek().clone()
            && is_solid_angle(&d)
        {
            self.bump();
            let body = if self.starts_primary() {
                self.term()?
            } else {
                Ast::Num(Rational::from(1))
            };
            (body, d)
        } else {
            let body = self.expr()?;
            match self.bump() {
                Tok::Ident(d) if is_solid_angle(&d) => (body, d),
                // `∫_{H²} f sin θ dθ dφ`: the hemisphere in its angles, the measure written out;
                // θ over [0, π/2] and φ over [0, 2π], in either order.
                Tok::Ident(d1) if d1 == "dθ" || d1 == "dφ" => {
                    let other = if d1 == "dθ" { "dφ" } else { "dθ" };
                    if !matches!(self.peek(), Tok::Ident(d2) if d2 == other) {
                        self.back();
                        return Err(self.err(&format!(
                            "'{other}' after '{d1}' (over the hemisphere both angles are integrated)"
                        )));
                    }
                    self.bump();
                    let two = || Box::new(Ast::Num(Rational::from(2)));
                    let zero = || Box::new(Ast::Num(Rational::from(0)));
                    let inner = Ast::Int {
                        body: Box::new(body),
                        var: "θ".into(),
                        lo: zero(),
                        hi: Box::new(Ast::Div(Box::new(Ast::Pi), two())),
                    };
                    return Ok(Ast::Int {
                        body: Box::new(inner),
                        var: "φ".into(),
                        lo: zero(),
                        hi: Box::new(Ast::Mul(two(), Box::new(Ast::Pi))),
                    });
                }
                _ => {
                    self.back();
                    return Err(self.err("'dω' closing the hemisphere integral"));
                }
            }
        };
        let body = match d.split_once('_') {
            Some((_, sub)) => {
                let b = subst_var(&body, &format!("θ_{sub}"), &Ast::Var("θ".into()));
                subst_var(&b, &format!("φ_{sub}"), &Ast::Var("φ".into()))
            }
            None => body,
        };
        Ok(Ast::Hemisphere(Box::new(body)))
    }
}

/// `a` with the free variable `v` replaced by the expression `by` (an integral or bracket in `v`
/// binds it inside).
pub(crate) fn subst_var(a: &Ast, v: &str, by: &Ast) -> Ast {
    let r = |x: &Ast| Box::new(subst_var(x, v, by));
    match a {
        Ast::Var(s) if s == v => by.clone(),
        Ast::Num(_) | Ast::Var(_) | Ast::Pi => a.clone(),
        Ast::Neg(x) => Ast::Neg(r(x)),
        Ast::Add(x, y) => Ast::Add(r(x), r(y)),
        Ast::Sub(x, y) => Ast::Sub(r(x), r(y)),
        Ast::Mul(x, y) => Ast::Mul(r(x), r(y)),
        Ast::Div(x, y) => Ast::Div(r(x), r(y)),
        Ast::Pow(x, y) => Ast::Pow(r(x), r(y)),
        Ast::Call(f, x) => Ast::Call(*f, r(x)),
        // An inner integral or bracket in the same variable binds it.
        Ast::Int { var, .. } | Ast::Bracket { var: Some(var), .. } if var == v => a.clone(),
        Ast::Int { body, var, lo, hi } => Ast::Int {
            body: r(body),
            var: var.clone(),
            lo: r(lo),
            hi: r(hi),
        },
        Ast::Hemisphere(x) => Ast::Hemisphere(r(x)),
        Ast::Bracket { body, var, lo, hi } => Ast::Bracket {
            body: r(body),
            var: var.clone(),
            lo: r(lo),
            hi: r(hi),
        },
    }
}

/// In LaTeX a run of letters is a product, except where it spells a name the document uses as one
/// (`Area = …`, then `2\,Area`; `\mathit{test}`, then `test`): there the letters are joined back
/// into that name.
fn join_claim_words<'a>(toks: &mut Vec<(Tok, usize)>, names: impl Iterator<Item = &'a String>) {
    let words: Vec<&String> = names
        .filter(|c| c.chars().count() >= 2 && c.chars().all(|x| x.is_ascii_alphabetic()))
        .collect();
    if words.is_empty() {
        return;
    }
    let mut k = 0;
    while k < toks.len() {
        let found = words.iter().find(|w| {
            w.chars().enumerate().all(|(j, c)| {
                matches!(toks.get(k + j), Some((Tok::Ident(s), col))
                    if s.len() == 1 && s.starts_with(c) && *col == toks[k].1 + j)
            }) && !matches!(toks.get(k + w.len()), Some((Tok::Ident(s), col))
                if s.len() == 1 && s.chars().all(|c| c.is_ascii_alphabetic()) && *col == toks[k].1 + w.len())
        });
        if let Some(w) = found {
            let col = toks[k].1;
            toks.splice(k..k + w.len(), [(Tok::Ident((*w).clone()), col)]);
        }
        k += 1;
    }
}

/// Euler's number: `e` and `\mathrm{e}` are exp(1), and `e^x` is exp(x).
fn euler() -> Ast {
    Ast::Call(Func::Exp, Box::new(Ast::Num(Rational::from(1))))
}

/// Parses one expression (the whole text) in the plain `.deriv` syntax.
///
/// # Errors
/// [`ParseError`] with the column of the offending character and what was expected.
///
/// ```
/// use brdfnorm::derivation::parser::parse_expr;
/// let e = parse_expr("2π ∫_0^{π/2} cos^n θ sin θ dθ").unwrap();
/// assert_eq!(e.to_string(), "2*π*int(cos(θ)^n*sin(θ), θ, 0, π/2)");
/// assert_eq!(parse_expr("sin²θ").unwrap(), parse_expr("(sin θ)^2").unwrap());
/// assert_eq!(parse_expr("(n+2").unwrap_err().message, "expected ')', found the end of the line");
/// ```
pub fn parse_expr(src: &str) -> Result<Ast, ParseError> {
    parse_expr_in(src, &Dialect::default())
}

/// Parses one expression in the given dialect (LaTeX math or plain text).
///
/// # Errors
/// [`ParseError`] with the column of the offending character and what was expected.
///
/// ```
/// use brdfnorm::derivation::parser::{Dialect, parse_expr, parse_expr_in};
/// let latex = Dialect { latex: true, ..Dialect::default() };
/// let a = parse_expr_in(r"\int_0^{\pi/2} \cos^n\theta \sin\theta \, d\theta", &latex).unwrap();
/// assert_eq!(a, parse_expr("∫_0^{π/2} cos^n θ sin θ dθ").unwrap());
/// let b = parse_expr_in(r"\frac{2\pi}{n+1}", &latex).unwrap();
/// assert_eq!(b, parse_expr("(2π)/(n+1)").unwrap());
/// ```
pub fn parse_expr_in(src: &str, dialect: &Dialect) -> Result<Ast, ParseError> {
    let mut toks = tokenize(src, dialect.latex)?;
    if dialect.latex {
        join_claim_words(&mut toks, dialect.claims.iter().chain(&dialect.words));
    } else {
        glue_divisors(&mut toks, src);
    }
    let mut p = Parser {
        toks,
        pos: 0,
        depth: 0,
        advanced: false,
        open_evals: 0,
        claims: dialect.claims.clone(),
        functions: dialect.functions.clone(),
    };
    let e = p.expr()?;
    if *p.peek() != Tok::End {
        return Err(p.err("an operator or the end of the line"));
    }
    Ok(e)
}

/// In plain text a number glued to the name after a slash is the divisor whole: `1/2π` is
/// 1/(2π) and `sinθ/4π` is sinθ/(4π), as code comments and notes mean them (with a space,
/// `1/2 π`, it stays (1/2)·π). Only the one name right after the number is taken.
fn glue_divisors(toks: &mut Vec<(Tok, usize)>, src: &str) {
    let chars: Vec<char> = src.chars().collect();
    let mut k = 0;
    while k + 2 < toks.len() {
        let glued = toks[k].0 == Tok::Sym('/')
            && matches!(toks[k + 1].0, Tok::Num(_))
            && matches!(&toks[k + 2].0, Tok::Ident(v)
                if !FUNCTIONS.contains(&v.as_str()) && !is_differential(v))
            && {
                // The number's text ends right where the name begins.
                let start = toks[k + 1].1.saturating_sub(1);
                let end = (start..chars.len())
                    .find(|&j| !(chars[j].is_ascii_digit() || chars[j] == '.'))
                    .unwrap_or(chars.len());
                end > start && end + 1 == toks[k + 2].1 && !chars[end].is_whitespace()
            }
            && !matches!(toks.get(k + 3).map(|t| &t.0), Some(Tok::Sym('^' | '(')));
        if glued {
            let (c1, c2) = (toks[k + 1].1, toks[k + 2].1);
            toks.insert(k + 1, (Tok::Sym('('), c1));
            toks.insert(k + 4, (Tok::Sym(')'), c2));
            k += 5;
        } else {
            k += 1;
        }
    }
}

/// p/q as an exact decimal when q = 2^a·5^b (every literal the parser reads is one).
pub(crate) fn terminating_decimal(v: &Rational) -> Option<String> {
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
