//! The tokenizer shared by the plain `.deriv` syntax and LaTeX math.
//!
//! Both spellings meet here, so the parser sees one token stream: `\frac{a}{b}` becomes a
//! fraction token and two groups, `\left(` a parenthesis, `\cdot` a product, `cos²θ` and `cosⁿθ`
//! a function power, `dθ`, `\,d\theta` and `\mathrm{d}x` a differential. Every token keeps the
//! column of its first character, so errors point into the text as written.
//!
//! The two modes differ in one rule only: in LaTeX a run of Latin letters is a product of
//! one-letter variables (`xy` is x·y) unless it spells a function (`cos`, sometimes written
//! without the backslash); in plain text a run is one name (`theta`, `E1`, `sinx` = sin x).

use rug::{Integer, Rational};

/// A token.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Tok {
    /// An exact number.
    Num(Rational),
    /// A name, a function name, or a differential `dx` (the letter d and the variable).
    Ident(String),
    /// An operator or delimiter: `+ - * / ^ ( ) [ ] { } , _ | ∫ √`, `⟦` (LaTeX `\left.`, which
    /// opens an evaluation closed by `|`) and `∬` (`\iint`).
    Sym(char),
    /// `\frac`, `\dfrac`, `\tfrac`: two groups follow.
    Frac,
    /// `\sqrt[k]{x}`: two groups follow, the index and the radicand.
    Root,
    /// A bold or arrowed letter (`\mathbf{l}`): a vector, outside the language.
    Vector(String),
    /// The end of the text.
    End,
}

/// Names that are functions or keywords, never variables (`pow` and `exp2` as shader code
/// writes them).
pub(crate) const FUNCTIONS: [&str; 8] = ["cos", "sin", "sqrt", "exp", "ln", "log", "pow", "exp2"];

/// Functions outside the language whose name begins longer words that would otherwise be misread
/// (`cosh x` is not cos(h)·x, `tanx` is not t·a·n·x): refused when a word begins with one.
const LOOKALIKE_PREFIXES: [&str; 16] = [
    "cosh", "sinh", "tanh", "coth", "arccos", "arcsin", "arctan", "acos", "asin", "atan", "tan",
    "cot", "sec", "csc", "log2", "log10",
];

/// Functions outside the language, as text, code and LaTeX without the backslash spell them:
/// refused when a word is exactly one.
const LOOKALIKE_WORDS: [&str; 18] = [
    "abs",
    "max",
    "min",
    "floor",
    "ceil",
    "fract",
    "mix",
    "clamp",
    "saturate",
    "dot",
    "normalize",
    "length",
    "reflect",
    "lerp",
    "smoothstep",
    "sign",
    "lim",
    "sum",
];

/// The function outside the language that a word spells or begins with, if any.
fn lookalike(w: &str) -> Option<&'static str> {
    LOOKALIKE_PREFIXES
        .iter()
        .copied()
        .find(|l| w.starts_with(l))
        .or_else(|| LOOKALIKE_WORDS.iter().copied().find(|l| w == *l))
}

/// LaTeX names of the Greek letters the reader knows, and the letter each stands for.
pub const GREEK: [(&str, &str); 30] = [
    ("alpha", "α"),
    ("beta", "β"),
    ("gamma", "γ"),
    ("delta", "δ"),
    ("epsilon", "ε"),
    ("varepsilon", "ε"),
    ("zeta", "ζ"),
    ("eta", "η"),
    ("theta", "θ"),
    ("vartheta", "θ"),
    ("iota", "ι"),
    ("kappa", "κ"),
    ("lambda", "λ"),
    ("mu", "μ"),
    ("nu", "ν"),
    ("xi", "ξ"),
    ("pi", "π"),
    ("rho", "ρ"),
    ("sigma", "σ"),
    ("tau", "τ"),
    ("upsilon", "υ"),
    ("phi", "φ"),
    ("varphi", "φ"),
    ("chi", "χ"),
    ("psi", "ψ"),
    ("omega", "ω"),
    ("Omega", "Ω"),
    ("Theta", "Θ"),
    ("Phi", "Φ"),
    ("Psi", "Ψ"),
];

/// The letter an ASCII Greek name stands for.
pub(crate) fn greek(name: &str) -> Option<&'static str> {
    GREEK.iter().find(|(k, _)| *k == name).map(|(_, v)| *v)
}

/// One spelling per letter, for a letter the command table names.
fn canonical_letter_str(l: &str) -> String {
    l.chars().map(canonical_letter).collect()
}

/// One spelling per letter: ϑ is θ, ϕ is φ.
fn canonical_letter(c: char) -> char {
    match c {
        'ϑ' => 'θ',
        'ϕ' => 'φ',
        'ϵ' => 'ε',
        other => other,
    }
}

fn is_greek(c: char) -> bool {
    matches!(c, 'α'..='ω' | 'Α'..='Ω' | 'ϑ' | 'ϕ' | 'ϵ') && c != 'π'
}

fn is_latin(c: char) -> bool {
    c.is_ascii_alphabetic()
}

/// Superscript characters and what they stand for.
fn superscript(c: char) -> Option<char> {
    Some(match c {
        '⁰' => '0',
        '¹' => '1',
        '²' => '2',
        '³' => '3',
        '⁴' => '4',
        '⁵' => '5',
        '⁶' => '6',
        '⁷' => '7',
        '⁸' => '8',
        '⁹' => '9',
        'ⁿ' => 'n',
        '⁺' => '+',
        '⁻' => '-',
        '⁽' => '(',
        '⁾' => ')',
        _ => return None,
    })
}

fn subscript(c: char) -> Option<char> {
    Some(match c {
        '₀' => '0',
        '₁' => '1',
        '₂' => '2',
        '₃' => '3',
        '₄' => '4',
        '₅' => '5',
        '₆' => '6',
        '₇' => '7',
        '₈' => '8',
        '₉' => '9',
        '₊' => '+',
        '₋' => '-',
        '₍' => '(',
        '₎' => ')',
        _ => return None,
    })
}

/// Decimal (with exponent) as an exact rational, bounded so that no input builds a huge number.
pub(crate) fn parse_number(s: &str) -> Option<Rational> {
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

struct Lexer<'a> {
    chars: &'a [char],
    i: usize,
    latex: bool,
    out: Vec<(Tok, usize)>,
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

fn err(column: usize, message: impl Into<String>) -> ParseError {
    ParseError {
        column,
        message: message.into(),
    }
}

impl Lexer<'_> {
    fn push(&mut self, t: Tok, col: usize) {
        self.out.push((t, col));
    }
    fn peek(&self) -> Option<char> {
        self.chars.get(self.i).copied()
    }
    fn skip_spaces(&mut self) {
        while self.peek().is_some_and(char::is_whitespace) {
            self.i += 1;
        }
    }
    /// The text of a `{…}` group starting at the cursor (balanced), the cursor moved past it.
    fn raw_group(&mut self) -> Option<String> {
        self.skip_spaces();
        if self.peek() != Some('{') {
            return None;
        }
        let mut depth = 0usize;
        let start = self.i + 1;
        while let Some(c) = self.peek() {
            self.i += 1;
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        return Some(self.chars[start..self.i - 1].iter().collect());
                    }
                }
                _ => {}
            }
        }
        None
    }

    fn number(&mut self) -> Result<(), ParseError> {
        let chars = self.chars;
        let col = self.i + 1;
        let start = self.i;
        while self.i < chars.len() && (chars[self.i].is_ascii_digit() || chars[self.i] == '.') {
            self.i += 1;
        }
        // An exponent `e-3` only when digits follow, so `2e` stays 2·e.
        if self.i < chars.len() && (chars[self.i] == 'e' || chars[self.i] == 'E') && !self.latex {
            let mut j = self.i + 1;
            if j < chars.len() && matches!(chars[j], '-' | '+' | '−') {
                j += 1;
            }
            if j < chars.len() && chars[j].is_ascii_digit() {
                self.i = j;
                while self.i < chars.len() && chars[self.i].is_ascii_digit() {
                    self.i += 1;
                }
            }
        }
        let text: String = chars[start..self.i]
            .iter()
            .collect::<String>()
            .replace('−', "-");
        let v = parse_number(&text).ok_or_else(|| err(col, format!("'{text}' is not a number")))?;
        self.push(Tok::Num(v), col);
        Ok(())
    }

    /// A run of superscript (or subscript) characters as `^{…}` (or `_{…}`).
    fn script(&mut self, sup: bool) -> Result<(), ParseError> {
        let col = self.i + 1;
        let map = if sup { superscript } else { subscript };
        let mut text = String::new();
        while let Some(c) = self.peek().and_then(map) {
            text.push(c);
            self.i += 1;
        }
        self.push(Tok::Sym(if sup { '^' } else { '_' }), col);
        self.push(Tok::Sym('{'), col);
        let inner = tokenize_inner(&text, false)?;
        for (t, _) in inner {
            if t != Tok::End {
                self.push(t, col);
            }
        }
        self.push(Tok::Sym('}'), col);
        Ok(())
    }

    /// A run of letters: names, functions, differentials.
    fn word(&mut self) -> Result<(), ParseError> {
        let col = self.i + 1;
        let start = self.i;
        while self
            .peek()
            .is_some_and(|c| is_latin(c) || (!self.latex && (c.is_ascii_digit() || c == 'ₙ')))
        {
            self.i += 1;
        }
        let w: String = self.chars[start..self.i].iter().collect();
        self.word_text(&w, col)
    }

    /// Whether the text just read is a whole subscript: after `_`, or between `_{` and `}`.
    fn at_label(&self) -> bool {
        let n = self.out.len();
        match (
            n.checked_sub(2).map(|k| &self.out[k].0),
            self.out.last().map(|t| &t.0),
        ) {
            (Some(Tok::Sym('_')), Some(Tok::Sym('{'))) => self.peek() == Some('}'),
            (_, Some(Tok::Sym('_'))) => true,
            _ => false,
        }
    }

    fn word_text(&mut self, w: &str, col: usize) -> Result<(), ParseError> {
        // A word written as a whole subscript is a label (θ_{max}, L_{in}), not a function.
        if self.at_label() && lookalike(w).is_some() {
            self.push(Tok::Ident(w.to_string()), col);
            return Ok(());
        }
        if let Some(l) = lookalike(w) {
            return Err(err(
                col,
                format!(
                    "'{w}' reads as the function '{l}', which is outside the language (functions: cos, sin, sqrt, exp, ln, and pow, exp2 in code)"
                ),
            ));
        }
        if !self.latex && w == "PI" {
            self.push(Tok::Ident("π".into()), col);
            return Ok(());
        }
        if FUNCTIONS.contains(&w) || w == "int" || w == "inf" || w == "infinity" {
            self.push(Tok::Ident(w.to_string()), col);
            return Ok(());
        }
        // Bare Greek names in plain text.
        if !self.latex
            && let Some(g) = greek(w)
        {
            self.push(Tok::Ident(g.to_string()), col);
            return Ok(());
        }
        // A function glued to its argument: sinx, cos2h, costheta — a letter, a Greek name, or
        // digits and a letter; anything longer (`cosine`) is a name the reader does not know.
        if let Some(f) = FUNCTIONS
            .iter()
            .filter(|f| **f != "pow" && **f != "exp2")
            .find(|f| w.starts_with(**f) && w.len() > f.len())
        {
            let rest = &w[f.len()..];
            let arg = rest.trim_start_matches(|c: char| c.is_ascii_digit());
            let plausible = arg.chars().count() == 1
                || (!self.latex && greek(arg).is_some())
                || (self.latex && arg.chars().all(is_latin) && arg.len() <= 2);
            if !plausible {
                return Err(err(
                    col,
                    format!(
                        "unknown name '{w}': write {f}({rest}) or {f} {rest} if you mean the function {f}"
                    ),
                ));
            }
            self.push(Tok::Ident(f.to_string()), col);
            let sub = tokenize_inner(rest, self.latex)?;
            for (t, c) in sub {
                if t != Tok::End {
                    self.push(t, col + f.len() + c - 1);
                }
            }
            return Ok(());
        }
        // A differential: d and one letter, or d and a Greek name (dtheta).
        if let Some(rest) = w.strip_prefix('d')
            && (rest.len() == 1 && rest.chars().all(is_latin)
                || !self.latex && greek(rest).is_some_and(|g| g != "π"))
        {
            let v = greek(rest).unwrap_or(rest);
            self.push(Tok::Ident(format!("d{v}")), col);
            return Ok(());
        }
        // A Greek name without its backslash (`^{pi/2}`, as forum posts and quick notes write
        // it) means the letter: TeX would set the product p·i, which no one writes as a word. The
        // two-letter names that are as likely a product of two variables (n·u, m·u, x·i) and
        // the short ones that are plausible products (e·t·a, c·h·i) are refused instead.
        if self.latex
            && let Some(g) = greek(w)
        {
            if ["nu", "mu", "xi", "eta", "chi"].contains(&w) {
                let spaced: String = w.chars().map(String::from).collect::<Vec<_>>().join(" ");
                return Err(err(
                    col,
                    format!(
                        "'{w}' is the product {spaced} in LaTeX, or the letter {g} without its backslash: write \\{w} for {g}, or {spaced} for the product"
                    ),
                ));
            }
            self.push(Tok::Ident(g.to_string()), col);
            return Ok(());
        }
        if self.latex {
            // x y: one-letter variables.
            for (k, c) in w.chars().enumerate() {
                self.push(Tok::Ident(c.to_string()), col + k);
            }
            return Ok(());
        }
        // Digits in a plain name are allowed after the first letter (E1, x2).
        if w == "omega" {
            self.push(Tok::Ident("ω".into()), col);
        } else {
            self.push(Tok::Ident(w.replace('ₙ', "_n")), col);
        }
        Ok(())
    }

    /// One TeX argument as raw text: a `{…}` group's inside, or a single token (one character, or
    /// a control sequence such as `\pi`) — `\frac12`, `\frac{\sin x}2`, `\sqrt2`.
    fn raw_arg(&mut self) -> Option<String> {
        self.skip_spaces();
        match self.peek()? {
            '{' => self.raw_group(),
            '\\' => {
                let s = self.i;
                self.i += 1;
                if self.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
                    while self.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
                        self.i += 1;
                    }
                } else {
                    self.i += 1;
                }
                Some(self.chars[s..self.i.min(self.chars.len())].iter().collect())
            }
            '}' | '^' | '_' | '&' => None,
            c => {
                self.i += 1;
                Some(c.to_string())
            }
        }
    }

    /// A TeX argument read as math in place, wrapped in `{ }` (a grouping).
    fn arg_tokens(&mut self, col: usize, what: &str) -> Result<(), ParseError> {
        self.skip_spaces();
        // Where the argument's text starts, so that what is in it is placed where it stands.
        let start = self.i + usize::from(self.peek() == Some('{'));
        let Some(a) = self.raw_arg() else {
            return Err(err(col, format!("'{what}' needs an argument")));
        };
        if a.trim().is_empty() && what != "\\frac" && what != "\\sqrt" {
            // \mathop{}: an empty box.
            return Ok(());
        }
        self.push(Tok::Sym('{'), col);
        let sub = tokenize_inner(&a, self.latex).map_err(|e| err(start + e.column, e.message))?;
        for (t, c) in sub {
            if t != Tok::End {
                self.push(t, start + c);
            }
        }
        self.push(Tok::Sym('}'), col);
        Ok(())
    }

    /// Tokens of `text` (LaTeX math) pushed at `col`.
    fn inline(&mut self, text: &str, col: usize) -> Result<(), ParseError> {
        self.inline_as(text, col, self.latex)
    }

    /// Tokens of `text`, read as LaTeX or as plain text (`\mathrm{BP}` is one name), pushed at
    /// `col`.
    fn inline_as(&mut self, text: &str, col: usize, latex: bool) -> Result<(), ParseError> {
        let sub = tokenize_inner(text, latex).map_err(|e| err(col, e.message))?;
        for (t, _) in sub {
            if t != Tok::End {
                self.push(t, col);
            }
        }
        Ok(())
    }

    /// `[…]` raw, if the cursor is at one (an optional argument).
    fn optional_arg(&mut self) -> Option<String> {
        self.skip_spaces();
        if self.peek() != Some('[') {
            return None;
        }
        let s = self.i + 1;
        let e = (s..self.chars.len()).find(|&k| self.chars[k] == ']')?;
        self.i = e + 1;
        Some(self.chars[s..e].iter().collect())
    }

    /// A TeX dimension (`2pt`, `-1.5em`, `{3mu}`): passed over.
    fn skip_dimension(&mut self) {
        self.skip_spaces();
        if self.peek() == Some('{') {
            self.raw_group();
            return;
        }
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | ' '))
        {
            self.i += 1;
        }
        let unit_start = self.i;
        while self.peek().is_some_and(|c| c.is_ascii_alphabetic()) && self.i - unit_start < 2 {
            self.i += 1;
        }
    }

    fn command(&mut self) -> Result<(), ParseError> {
        use super::latex_commands::{Class, Meaning, Presentation, lookup};
        let col = self.i + 1;
        self.i += 1; // the backslash
        let Some(c) = self.peek() else {
            return Err(err(col, "a lone '\\' at the end"));
        };
        if !c.is_ascii_alphabetic() {
            self.i += 1;
            return match c {
                ',' | ';' | '!' | ':' | ' ' | '>' | '\\' | '/' | '@' => Ok(()),
                '{' => {
                    self.push(Tok::Sym('('), col);
                    Ok(())
                }
                '}' => {
                    self.push(Tok::Sym(')'), col);
                    Ok(())
                }
                '|' => Err(err(
                    col,
                    format!(
                        "'\\|': {}",
                        lookup("|").map_or("a norm is outside the language", |c| c.why)
                    ),
                )),
                '%' => Err(err(
                    col,
                    "'\\%' is a literal character (a percent sign), not math the checker reads: write the fraction (5\\% is 5/100)"
                        .to_string(),
                )),
                other => Err(err(
                    col,
                    format!(
                        "'\\{other}' is a literal character, not math the checker reads: leave it out of the formula"
                    ),
                )),
            };
        }
        let start = self.i;
        while self.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
            self.i += 1;
        }
        let name: String = self.chars[start..self.i].iter().collect();
        // `\operatorname*`, `\tag*`, `\hspace*`: the star changes layout only.
        if self.peek() == Some('*') {
            self.i += 1;
        }
        // θ_{\max}: an operator's name as a whole subscript is the label "max".
        if self.at_label() && lookalike(&name).is_some() {
            self.push(Tok::Ident(name), col);
            return Ok(());
        }
        let Some(cmd) = lookup(&name) else {
            return Err(err(
                col,
                format!(
                    "unknown LaTeX command '\\{name}': not a command of KaTeX's or amsmath's lists (macros a document defines with \\newcommand are not expanded: write the math they stand for)"
                ),
            ));
        };
        match &cmd.class {
            Class::Meaningful(m) => match m {
                Meaning::Letter(l) => self.push(Tok::Ident(canonical_letter_str(l)), col),
                Meaning::LatinCapital => {
                    let l = name.chars().next().unwrap_or('X');
                    self.push(Tok::Ident(l.to_string()), col)
                }
                Meaning::Pi => self.push(Tok::Ident("π".into()), col),
                Meaning::Infinity => self.push(Tok::Ident("inf".into()), col),
                Meaning::Function(f) if f == "sqrt" => {
                    if let Some(k) = self.optional_arg() {
                        // \sqrt[k]{x} = x^(1/k).
                        self.push(Tok::Root, col);
                        self.push(Tok::Sym('{'), col);
                        self.inline(&k, col)?;
                        self.push(Tok::Sym('}'), col);
                        return self.arg_tokens(col, "\\sqrt");
                    }
                    self.push(Tok::Ident("sqrt".into()), col);
                    self.skip_spaces();
                    if self.peek() != Some('{') && self.peek() != Some('(') {
                        return self.arg_tokens(col, "\\sqrt");
                    }
                }
                Meaning::Function(f) => self.push(Tok::Ident(f.clone()), col),
                Meaning::Fraction => {
                    self.push(Tok::Frac, col);
                    for _ in 0..2 {
                        self.arg_tokens(col, "\\frac")?;
                    }
                }
                Meaning::Integral => self.push(Tok::Sym('∫'), col),
                Meaning::DoubleIntegral => self.push(Tok::Sym('∬'), col),
                Meaning::Operator(o) | Meaning::Symbol(o) => self.push(Tok::Sym(*o), col),
                Meaning::Prime => self.push(Tok::Sym('′'), col),
                Meaning::SizedDelimiter => self.delimiter(&name, col)?,
                Meaning::OperatorName => {
                    let inner = self.raw_arg().unwrap_or_default();
                    let f = inner.trim();
                    let known_outside = lookup(f).is_some_and(|c| c.class == Class::Outside)
                        || lookalike(f).is_some();
                    if FUNCTIONS.contains(&f) && f != "pow" && f != "exp2" {
                        self.push(Tok::Ident(f.to_string()), col);
                    } else if known_outside || f.is_empty() {
                        return Err(err(
                            col,
                            format!(
                                "'\\operatorname{{{f}}}' is a function outside the language (functions: cos, sin, sqrt, exp, ln)"
                            ),
                        ));
                    } else {
                        // \operatorname{p}(r): a name the document defines, read like p.
                        self.inline_as(f, col, false)?;
                    }
                }
                Meaning::Environment => {
                    let env = self.raw_group().unwrap_or_default();
                    return Err(err(
                        col,
                        format!(
                            "'\\{name}{{{env}}}' inside a row: an environment the reader does not take apart here"
                        ),
                    ));
                }
            },
            Class::Presentational(p) => match p {
                Presentation::Skip | Presentation::Space => {}
                Presentation::SkipArgument => {
                    self.raw_arg();
                }
                Presentation::SkipDimension => self.skip_dimension(),
                Presentation::Keep(k) => {
                    for _ in 1..*k {
                        self.raw_arg();
                    }
                    self.arg_tokens(col, &format!("\\{name}"))?;
                }
                Presentation::Font => {
                    let inner = self.raw_arg().unwrap_or_default();
                    let inner = inner.trim();
                    let name_like = inner
                        .chars()
                        .next()
                        .is_some_and(|c| c.is_ascii_alphabetic())
                        && inner.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
                    if inner == "d" {
                        // \mathrm{d}x: the differential's d, joined to the variable below.
                        self.push(Tok::Ident("d".into()), col);
                    } else if let Some(rest) = inner.strip_prefix("d\\") {
                        // \mathrm{d\omega}: the differential written inside the font.
                        self.push(Tok::Ident("d".into()), col);
                        self.inline(&format!("\\{rest}"), col)?;
                    } else if !name_like && !inner.starts_with('\\') {
                        return Err(err(
                            col,
                            format!(
                                "'\\{name}{{{inner}}}': a font names a symbol (\\mathrm{{d}}, \\mathit{{BRDF}}); around an expression or a number it is not read: write {inner} without the font"
                            ),
                        ));
                    } else if inner.starts_with('\\') || inner.chars().count() <= 1 {
                        self.inline(inner, col)?;
                    } else {
                        // \mathrm{BP}: one name, as the plain spelling reads it.
                        self.inline_as(inner, col, false)?;
                    }
                }
                Presentation::Bold => {
                    let inner = self.raw_arg().unwrap_or_default();
                    let inner = inner.trim().to_string();
                    let after_d = matches!(self.out.last(), Some((Tok::Ident(d), _)) if d == "d");
                    let letter =
                        tokenize_inner(&inner, true)
                            .ok()
                            .and_then(|t| match t.as_slice() {
                                [(Tok::Ident(v), _), (Tok::End, _)] => Some(v.clone()),
                                _ => None,
                            });
                    match letter {
                        // d\boldsymbol{\omega}: the solid-angle measure.
                        Some(v) if after_d && v != "π" => self.push(Tok::Ident(v), col),
                        Some(v) if v != "π" => self.push(Tok::Vector(inner.clone()), col),
                        _ => self.inline(&inner, col)?,
                    }
                }
                Presentation::Brace => {
                    self.arg_tokens(col, &format!("\\{name}"))?;
                    self.skip_spaces();
                    if matches!(self.peek(), Some('_' | '^')) {
                        self.i += 1;
                        self.raw_arg();
                    }
                }
                Presentation::Over => {
                    self.raw_arg();
                    let base = self.raw_arg().unwrap_or_default();
                    if base.trim() == "=" {
                        self.push(Tok::Sym('='), col);
                    } else {
                        self.push(Tok::Sym('{'), col);
                        self.inline(&base, col)?;
                        self.push(Tok::Sym('}'), col);
                    }
                }
            },
            Class::Text => {
                let inner = self.raw_arg().unwrap_or_default();
                let t = inner.trim();
                if t == "d" {
                    self.push(Tok::Ident("d".into()), col);
                } else if !t.is_empty()
                    && t.chars().all(|c| c.is_ascii_alphanumeric())
                    && t.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
                {
                    // E_{\text{BP}}: a word inside math is part of a name.
                    self.push(Tok::Ident(t.to_string()), col);
                } else if !t.is_empty() {
                    return Err(err(
                        col,
                        format!("prose inside an expression: '\\{name}{{{t}}}'"),
                    ));
                }
            }
            Class::Relation(_) => {
                return Err(err(
                    col,
                    format!("'\\{name}' ({}) inside an expression", cmd.why),
                ));
            }
            Class::Outside => {
                return Err(err(col, format!("'\\{name}': {}", cmd.why)));
            }
        }
        Ok(())
    }

    /// The delimiter after `\left`, `\bigl` and the other sizes.
    fn delimiter(&mut self, name: &str, col: usize) -> Result<(), ParseError> {
        self.skip_spaces();
        let Some(d) = self.peek() else {
            return Err(err(col, format!("'\\{name}' without a delimiter")));
        };
        self.i += 1;
        match d {
            '(' | ')' | '[' | ']' | '|' => self.push(Tok::Sym(d), col),
            '.' if name == "left" => self.push(Tok::Sym('⟦'), col),
            '.' => {}
            '<' | '>' => {
                return Err(err(
                    col,
                    format!(
                        "the delimiter '\\{name}{d}' (an angle bracket) is outside the language (delimiters: ( ) [ ] \\{{ \\}} | .)"
                    ),
                ));
            }
            '\\' => {
                let s = self.i;
                while self.peek().is_some_and(|c| c.is_ascii_alphabetic()) {
                    self.i += 1;
                }
                let d2: String = self.chars[s..self.i].iter().collect();
                match d2.as_str() {
                    "" if self.peek() == Some('{') => {
                        self.i += 1;
                        self.push(Tok::Sym('('), col)
                    }
                    "" if self.peek() == Some('}') => {
                        self.i += 1;
                        self.push(Tok::Sym(')'), col)
                    }
                    "lbrace" | "lparen" => self.push(Tok::Sym('('), col),
                    "rbrace" | "rparen" => self.push(Tok::Sym(')'), col),
                    "lbrack" => self.push(Tok::Sym('['), col),
                    "rbrack" => self.push(Tok::Sym(']'), col),
                    "vert" | "rvert" | "lvert" => self.push(Tok::Sym('|'), col),
                    "" if self.peek() == Some('|') => {
                        self.i += 1;
                        return Err(err(
                            col,
                            format!(
                                "the delimiter '\\{name}\\|' (a norm) is outside the language (delimiters: ( ) [ ] \\{{ \\}} | .)"
                            ),
                        ));
                    }
                    _ => {
                        return Err(err(
                            col,
                            format!(
                                "the delimiter '\\{name}\\{d2}' is outside the language (delimiters: ( ) [ ] \\{{ \\}} | .)"
                            ),
                        ));
                    }
                }
            }
            other => {
                return Err(err(col, format!("unsupported delimiter '\\{name}{other}'")));
            }
        }
        Ok(())
    }

    fn run(&mut self) -> Result<(), ParseError> {
        while let Some(c) = self.peek() {
            let col = self.i + 1;
            if c.is_whitespace() || c == '&' || c == '~' {
                self.i += 1;
                continue;
            }
            if c == '%' && self.latex {
                // A LaTeX comment runs to the end of the line.
                while self.peek().is_some_and(|c| c != '\n') {
                    self.i += 1;
                }
                continue;
            }
            if c.is_ascii_digit()
                || (c == '.' && self.chars.get(self.i + 1).is_some_and(char::is_ascii_digit))
            {
                self.number()?;
                continue;
            }
            if c == 'ₙ' {
                // Iₙ in LaTeX text (plain names take it into the word): the subscript n.
                self.push(Tok::Sym('_'), col);
                self.push(Tok::Ident("n".into()), col);
                self.i += 1;
                continue;
            }
            if superscript(c).is_some() {
                self.script(true)?;
                continue;
            }
            if subscript(c).is_some() {
                self.script(false)?;
                continue;
            }
            if c == '\\' {
                self.command()?;
                continue;
            }
            if c == 'π' {
                self.push(Tok::Ident("π".into()), col);
                self.i += 1;
                continue;
            }
            if is_greek(c) {
                self.push(Tok::Ident(canonical_letter(c).to_string()), col);
                self.i += 1;
                // θmax, φmin in plain text: the letter with a label, as θ_max (code comments
                // cannot write the subscript).
                if !self.latex {
                    for label in ["max", "min"] {
                        if starts_with_at(self.chars, self.i, label)
                            && !self
                                .chars
                                .get(self.i + 3)
                                .is_some_and(|c| c.is_alphanumeric())
                        {
                            self.push(Tok::Sym('_'), col + 1);
                            self.push(Tok::Ident(label.into()), col + 1);
                            self.i += 3;
                        }
                    }
                }
                continue;
            }
            if !self.latex
                && starts_with_at(self.chars, self.i, "M_PI")
                && !self
                    .chars
                    .get(self.i + 4)
                    .is_some_and(|c| c.is_alphanumeric())
            {
                // M_PI, as C writes π.
                self.push(Tok::Ident("π".into()), col);
                self.i += 4;
                continue;
            }
            if is_latin(c) {
                self.word()?;
                continue;
            }
            if self.latex && (c == '^' || c == '_') {
                // TeX reads one token after ^ and _: x^12 is x^{1}·2.
                let mut j = self.i + 1;
                while self.chars.get(j).is_some_and(|c| c.is_whitespace()) {
                    j += 1;
                }
                if let Some(&d) = self.chars.get(j)
                    && d.is_ascii_digit()
                {
                    self.push(Tok::Sym(c), col);
                    self.push(Tok::Sym('{'), col);
                    self.push(Tok::Num(Rational::from(d as i64 - '0' as i64)), j + 1);
                    self.push(Tok::Sym('}'), col);
                    self.i = j + 1;
                    continue;
                }
            }
            if c == '\'' || c == '′' {
                self.push(Tok::Sym('′'), col);
                self.i += 1;
                continue;
            }
            if matches!(
                c,
                '<' | '>' | '≈' | '≤' | '≥' | '≠' | '→' | '⇒' | '∼' | '≡' | '≔'
            ) {
                return Err(err(
                    col,
                    format!(
                        "the relation '{c}' inside an expression (a relation separates two expressions of a row)"
                    ),
                ));
            }
            if c == '*' && self.chars.get(self.i + 1) == Some(&'*') {
                self.push(Tok::Sym('^'), col);
                self.i += 2;
                continue;
            }
            let sym = match c {
                '−' | '–' => '-',
                '·' | '×' | '⋅' | '∙' => '*',
                '÷' => '/',
                '+' | '-' | '*' | '/' | '^' | '(' | ')' | '[' | ']' | ',' | '_' | '{' | '}'
                | '|' | '∫' | '√' | '=' => c,
                '∬' => '∬',
                other => return Err(err(col, format!("unexpected character '{other}'"))),
            };
            self.push(Tok::Sym(sym), col);
            self.i += 1;
        }
        Ok(())
    }
}

fn starts_with_at(chars: &[char], i: usize, pat: &str) -> bool {
    pat.chars()
        .enumerate()
        .all(|(k, p)| chars.get(i + k) == Some(&p))
}

fn tokenize_inner(src: &str, latex: bool) -> Result<Vec<(Tok, usize)>, ParseError> {
    let chars: Vec<char> = src.chars().collect();
    let mut lx = Lexer {
        chars: &chars,
        i: 0,
        latex,
        out: Vec::new(),
    };
    lx.run()?;
    let end = chars.len() + 1;
    let mut out = lx.out;
    out.push((Tok::End, end));
    Ok(out)
}

/// A simple subscript at `raw[j]` (the token after `_`): a name, an integer, or `{…}` holding
/// names and integers that read back as one token — its text and the tokens it takes.
fn simple_subscript(raw: &[(Tok, usize)], j: usize) -> Option<(String, usize)> {
    match raw.get(j).map(|x| &x.0) {
        Some(Tok::Ident(s)) if !FUNCTIONS.contains(&s.as_str()) => Some((s.clone(), 1)),
        Some(Tok::Num(v)) if *v.denom() == 1 => Some((v.to_string(), 1)),
        Some(Tok::Sym('{')) => {
            let mut m = j + 1;
            let mut sub = String::new();
            while let Some((tk, _)) = raw.get(m) {
                match tk {
                    Tok::Sym('}') => break,
                    Tok::Ident(s) => sub.push_str(s),
                    Tok::Num(v) if *v.denom() == 1 => sub.push_str(&v.to_string()),
                    _ => return None,
                }
                m += 1;
            }
            // `t_{lambda}` is t_λ, as the plain spelling reads it back.
            let sub = greek(&sub).map_or(sub.clone(), str::to_string);
            (one_token(&sub) && raw.get(m).map(|x| &x.0) == Some(&Tok::Sym('}')))
                .then_some((sub, m + 1 - j))
        }
        _ => None,
    }
}

/// Tokens of `src`, with the differentials and subscripted names joined: `d θ` (LaTeX) and
/// `dθ` become one differential token, `I_n` and `I_{n}` one name, `dω_i` the differential of
/// ω_i, `f'` the name f′.
pub(crate) fn tokenize(src: &str, latex: bool) -> Result<Vec<(Tok, usize)>, ParseError> {
    let raw = tokenize_inner(src, latex)?;
    let mut out: Vec<(Tok, usize)> = Vec::with_capacity(raw.len());
    let mut k = 0;
    while k < raw.len() {
        let (t, col) = &raw[k];
        // d followed by a one-letter variable: a differential (in plain text only when adjacent).
        if let Tok::Ident(d) = t
            && d == "d"
            && let Some((Tok::Ident(v), c2)) = raw.get(k + 1)
            && v.chars().count() == 1
            && v != "π"
            && (latex || *c2 == col + 1)
            && v.chars().all(|c| c.is_alphabetic())
        {
            k += 2;
            let mut var = v.clone();
            if raw.get(k).map(|x| &x.0) == Some(&Tok::Sym('_'))
                && let Some((sub, used)) = simple_subscript(&raw, k + 1)
            {
                var = format!("{var}_{sub}");
                k += 1 + used;
            }
            out.push((Tok::Ident(format!("d{var}")), *col));
            continue;
        }
        // A name with a subscript: I_n, E_{1}, F_{\text{BP}} is F_BP.
        // (Not after ^: in `\int^b_a` both scripts belong to the integral, as TeX reads them.)
        if let Tok::Ident(name) = t
            && !FUNCTIONS.contains(&name.as_str())
            && name != "int"
            && !name.contains('_')
            && name != "π"
            && out.last().map(|x| &x.0) != Some(&Tok::Sym('^'))
            && raw.get(k + 1).map(|x| &x.0) == Some(&Tok::Sym('_'))
            && let Some((sub, used)) = simple_subscript(&raw, k + 2)
        {
            out.push((Tok::Ident(format!("{name}_{sub}")), *col));
            k += 2 + used;
            continue;
        }
        // A starred or primed name: F^*, F^{*}, F^\prime, f^{\prime}.
        if let Tok::Ident(name) = t
            && !FUNCTIONS.contains(&name.as_str())
            && !is_differential(name)
            && raw.get(k + 1).map(|x| &x.0) == Some(&Tok::Sym('^'))
        {
            let mark = |x: Option<&(Tok, usize)>| match x.map(|x| &x.0) {
                Some(Tok::Sym('*')) => Some('*'),
                Some(Tok::Sym('′')) => Some('′'),
                _ => None,
            };
            let (m, used) = match mark(raw.get(k + 2)) {
                Some(m) => (Some(m), 3),
                None if raw.get(k + 2).map(|x| &x.0) == Some(&Tok::Sym('{'))
                    && raw.get(k + 4).map(|x| &x.0) == Some(&Tok::Sym('}')) =>
                {
                    (mark(raw.get(k + 3)), 5)
                }
                None => (None, 0),
            };
            if let Some(m) = m {
                out.push((Tok::Ident(format!("{name}{m}")), *col));
                k += used;
                continue;
            }
        }
        // Primes belong to the name before them: f′, g″.
        if *t == Tok::Sym('′')
            && let Some((Tok::Ident(name), _)) = out.last_mut()
            && !FUNCTIONS.contains(&name.as_str())
        {
            name.push('′');
            k += 1;
            // y''_1 is y_1'': one spelling, the subscript before the primes.
            if raw.get(k).map(|x| &x.0) != Some(&Tok::Sym('′'))
                && raw.get(k).map(|x| &x.0) == Some(&Tok::Sym('_'))
                && !name.contains('_')
                && let Some((sub, used)) = simple_subscript(&raw, k + 1)
            {
                let base = name.trim_end_matches('′').to_string();
                let primes = name.len() - base.len();
                *name = format!("{base}_{sub}{}", &name[name.len() - primes..]);
                k += 1 + used;
            }
            continue;
        }
        out.push((t.clone(), *col));
        k += 1;
    }
    Ok(out)
}

/// Whether a subscript reads back as one token when the joined name is printed: a word, a
/// number, or one Greek letter (`F_{BP}`, `E_{12}`, `I_{ν}`; not `x_{a b}`'s "ab" after a Greek letter).
fn one_token(sub: &str) -> bool {
    // Exactly what the plain tokenizer reads back as a single name (not `cosine`, which it splits
    // into cos·ine, nor a differential).
    matches!(
        tokenize_inner(sub, false).as_deref(),
        Ok([(Tok::Ident(s), _), (Tok::End, _)]) if s == sub && !is_differential(s)
            && !FUNCTIONS.contains(&s.as_str())
    ) || (!sub.is_empty() && sub.chars().all(|c| c.is_ascii_digit()))
        // θ_max: a word that is a function's name elsewhere reads back as a label after `_`.
        || (lookalike(sub).is_some() && sub.chars().all(|c| c.is_ascii_alphabetic()))
}

/// Whether a name is a differential: d and a one-letter variable, perhaps subscripted (`dx`,
/// `dθ`, `dω`, `dω_i`).
pub(crate) fn is_differential(s: &str) -> bool {
    let mut cs = s.chars();
    if cs.next() != Some('d') || !cs.next().is_some_and(|c| c.is_alphabetic() && c != 'π') {
        return false;
    }
    let rest: String = cs.collect();
    let rest = rest.trim_end_matches('′');
    rest.is_empty() || (rest.len() > 1 && rest.starts_with('_') && !rest[1..].contains('_'))
}
