//! The box model every formula is typeset into once, and its two backends: LaTeX (amsmath) and
//! MathML (Core, as browsers render it natively). A box says what a mathematician means — a
//! fraction, a fenced group and whether it grows with its content, a function applied to an
//! argument, limits on a bracket — so each backend writes its own idiom for it instead of one
//! format being translated into the other: `\left[ … \right]_0^1` in LaTeX is an `<msubsup>` on a
//! stretchy bracket in MathML, a binary minus is `-` in TeX and `<mo>−</mo>` in MathML, `\cos
//! \theta` is `<mi>cos</mi><mo>&#x2061;</mo><mi>θ</mi>`, and a parenthesis stretches only where
//! LaTeX would write `\left…\right`.

/// One box of typeset mathematics.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MathBox {
    /// Boxes set side by side.
    Row(Vec<MathBox>),
    /// An italic identifier: `tex` is its LaTeX (`\theta`, `n`), `text` its character (`θ`).
    Ident {
        /// The LaTeX.
        tex: String,
        /// The Unicode character(s).
        text: String,
    },
    /// A name of several letters, set upright (`\mathrm{BP}`).
    Word(String),
    /// A non-negative decimal numeral.
    Num(String),
    /// An operator, relation or punctuation.
    Op(Op),
    /// A function applied to its argument, optionally raised to a power on its name
    /// (`\cos^{n}\theta`).
    Apply {
        /// `cos`, `sin`, `ln`, `exp`.
        func: &'static str,
        /// The power written on the name.
        power: Option<Box<MathBox>>,
        /// The argument (already fenced where it needs it).
        arg: Box<MathBox>,
    },
    /// A fraction; `small` sets it at text size inside a display (`\tfrac`).
    Frac {
        /// Numerator.
        num: Box<MathBox>,
        /// Denominator.
        den: Box<MathBox>,
        /// Text size.
        small: bool,
    },
    /// Sub- and superscripts on a base.
    Scripts {
        /// The base.
        base: Box<MathBox>,
        /// The subscript.
        sub: Option<Box<MathBox>>,
        /// The superscript.
        sup: Option<Box<MathBox>>,
    },
    /// A group between delimiters that grow with their content (`stretch`, LaTeX's
    /// `\left…\right`) or keep the text size.
    Fenced {
        /// Parentheses or square brackets.
        delim: Delim,
        /// What is inside.
        body: Box<MathBox>,
        /// Whether the delimiters grow to the content's height.
        stretch: bool,
    },
    /// A square root.
    Sqrt(Box<MathBox>),
    /// The integral sign (the base of its limits).
    Integral,
    /// The differential `d` of a variable (the thin space before it is the caller's).
    Differential(Box<MathBox>),
    /// A thin space (`\,`), between factors that would otherwise run together.
    ThinSpace,
    /// The thin space before a function name or an integral that follows a factor: TeX sets it
    /// by itself (an operator after an ordinary symbol), so LaTeX writes nothing; MathML needs it.
    OperatorGap,
    /// A base with prime marks (`g'`).
    Primed {
        /// The base.
        base: Box<MathBox>,
        /// How many primes.
        primes: usize,
    },
    /// Upright text inside mathematics (`\text{…}`).
    Text(String),
    /// Rows aligned at their relation, each with a note on the right: a derivation display
    /// (amsmath's `aligned` with `&&` before the note; MathML's `<mtable>`).
    Aligned(Vec<AlignedRow>),
}

/// One row of an [`MathBox::Aligned`] display: `lhs = rhs`, and what justifies it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AlignedRow {
    /// The left side; `None` continues the chain above (`&= …`).
    pub lhs: Option<MathBox>,
    /// The right side.
    pub rhs: MathBox,
    /// The note on the right (a rule, a condition), text and mathematics.
    pub note: Prose,
}

/// A piece of prose: words, or mathematics set in the line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Inline {
    /// Words (no markup).
    Text(String),
    /// A formula.
    Math(MathBox),
}

/// Text with mathematics in it — a rule, a note, a verdict, a sentence of a page — kept typed so
/// that each backend sets the words as words and the formulas as formulas.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Prose(pub Vec<Inline>);

/// The formulas of a page, by the LaTeX its Markdown shows them as: the HTML backend writes each
/// formula's MathML from its box, and a formula missing here is an error, never a translation of
/// its LaTeX.
pub type MathMap = std::collections::BTreeMap<String, MathBox>;

impl Prose {
    /// Words alone.
    pub fn text(s: &str) -> Prose {
        Prose(vec![Inline::Text(s.into())])
    }

    /// The prose with its first word capitalized, to start a sentence.
    ///
    /// ```
    /// use brdfnorm::report::math_box::Prose;
    /// assert_eq!(Prose::text("by parts").capitalized().latex(), "By parts");
    /// ```
    pub fn capitalized(&self) -> Prose {
        let mut p = self.clone();
        if let Some(Inline::Text(t)) = p.0.first_mut() {
            let mut c = t.chars();
            if let Some(f) = c.next() {
                *t = f.to_uppercase().collect::<String>() + c.as_str();
            }
        }
        p
    }

    /// Appends words.
    pub fn push_text(&mut self, s: &str) -> &mut Prose {
        match self.0.last_mut() {
            Some(Inline::Text(t)) => t.push_str(s),
            _ => self.0.push(Inline::Text(s.into())),
        }
        self
    }

    /// Appends a formula.
    pub fn push_math(&mut self, b: MathBox) -> &mut Prose {
        self.0.push(Inline::Math(b));
        self
    }

    /// Appends another piece of prose.
    pub fn extend(&mut self, other: Prose) -> &mut Prose {
        for i in other.0 {
            match i {
                Inline::Text(t) => self.push_text(&t),
                Inline::Math(m) => self.push_math(m),
            };
        }
        self
    }

    /// Whether there is nothing to set.
    pub fn is_empty(&self) -> bool {
        self.0
            .iter()
            .all(|i| matches!(i, Inline::Text(t) if t.is_empty()))
    }

    /// Text-mode LaTeX: words escaped, formulas in `$…$`.
    ///
    /// ```
    /// use brdfnorm::report::math_box::{MathBox, Prose};
    /// let mut p = Prose::text("for all ");
    /// p.push_math(MathBox::letter("n"));
    /// assert_eq!(p.latex(), "for all $n$");
    /// ```
    pub fn latex(&self) -> String {
        self.0
            .iter()
            .map(|i| match i {
                Inline::Text(t) => tex_text(t),
                Inline::Math(m) => format!("${}$", latex(m)),
            })
            .collect()
    }

    /// The prose inside a formula (a display's note column): words as `\text{…}`.
    pub fn math_latex(&self) -> String {
        self.0
            .iter()
            .map(|i| match i {
                Inline::Text(t) if t.is_empty() => String::new(),
                Inline::Text(t) => format!("\\text{{{}}}", tex_text(t)),
                Inline::Math(m) => latex(m),
            })
            .collect()
    }

    /// Markdown with GitHub math: words with Markdown's table and emphasis characters escaped,
    /// formulas as `$…$`, each recorded in `math` for the HTML backend.
    pub fn markdown(&self, math: &mut MathMap) -> String {
        self.0
            .iter()
            .map(|i| match i {
                Inline::Text(t) => markdown_text(t),
                Inline::Math(m) => format!("${}$", record(m, math)),
            })
            .collect()
    }

    /// HTML: words escaped, formulas as inline MathML.
    pub fn html(&self) -> String {
        self.0
            .iter()
            .map(|i| match i {
                Inline::Text(t) => xml_escape(t),
                Inline::Math(m) => mathml_element(m, false),
            })
            .collect()
    }

    /// The prose as MathML content (a display's note column): words as `<mtext>`.
    fn mathml(&self) -> String {
        self.0
            .iter()
            .map(|i| match i {
                Inline::Text(t) if t.is_empty() => String::new(),
                Inline::Text(t) => {
                    format!("<mtext>{}</mtext>", xml_escape(&t.replace(' ', "\u{a0}")))
                }
                Inline::Math(m) => mathml(m),
            })
            .collect()
    }
}

/// The LaTeX of `b`, recorded in `math` as the key of its box.
pub fn record(b: &MathBox, math: &mut MathMap) -> String {
    let tex = latex(b);
    math.insert(tex.clone(), b.clone());
    tex
}

/// Words for a Markdown table cell or paragraph: the characters Markdown would read as markup
/// (`|` splitting a cell, `*` and `_` emphasis, `\\`, `$` opening math, `` ` `` code, `<` a tag)
/// escaped; brackets stay, since no `(…)` follows them to make a link.
pub fn markdown_text(t: &str) -> String {
    let mut s = String::new();
    for c in t.chars() {
        if matches!(c, '|' | '*' | '_' | '\\' | '$' | '`' | '<') {
            s.push('\\');
        }
        s.push(c);
    }
    s
}

/// The operators and relations a formula uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// Binary `+`.
    Plus,
    /// Binary `−`.
    Minus,
    /// Unary (prefix) `−`.
    Neg,
    /// `·`.
    Dot,
    /// `=`.
    Eq,
    /// `≠`.
    Ne,
    /// `≤`.
    Le,
    /// `<`.
    Lt,
    /// `>`.
    Gt,
    /// `↦`.
    MapsTo,
    /// `∈`.
    In,
    /// `:=`.
    Defines,
    /// `,` as punctuation.
    Comma,
    /// `/` in an inline quotient.
    Slash,
}

/// A pair of delimiters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delim {
    /// `( … )`.
    Paren,
    /// `[ … ]`.
    Bracket,
}

impl Delim {
    fn chars(self) -> (char, char) {
        match self {
            Delim::Paren => ('(', ')'),
            Delim::Bracket => ('[', ']'),
        }
    }
}

impl Op {
    fn tex(self) -> &'static str {
        match self {
            Op::Plus => " + ",
            Op::Minus => " - ",
            Op::Neg => "-",
            Op::Dot => " \\cdot ",
            Op::Eq => " = ",
            Op::Ne => " \\ne ",
            Op::Le => " \\le ",
            Op::Lt => " < ",
            Op::Gt => " > ",
            Op::MapsTo => " \\mapsto ",
            Op::In => " \\in ",
            Op::Defines => " := ",
            Op::Comma => ", ",
            Op::Slash => "/",
        }
    }

    fn mathml(self) -> &'static str {
        match self {
            Op::Plus => "<mo>+</mo>",
            Op::Minus => "<mo>\u{2212}</mo>",
            Op::Neg => "<mo form=\"prefix\">\u{2212}</mo>",
            Op::Dot => "<mo>\u{22C5}</mo>",
            Op::Eq => "<mo>=</mo>",
            Op::Ne => "<mo>\u{2260}</mo>",
            Op::Le => "<mo>\u{2264}</mo>",
            Op::Lt => "<mo>&lt;</mo>",
            Op::Gt => "<mo>&gt;</mo>",
            Op::MapsTo => "<mo>\u{21A6}</mo>",
            Op::In => "<mo>\u{2208}</mo>",
            Op::Defines => "<mo>\u{2254}</mo>",
            Op::Comma => "<mo separator=\"true\">,</mo>",
            // An inline quotient's slash keeps its size and sits tight, as TeX sets it (MathML's
            // dictionary would let it stretch and space it as a binary operator).
            Op::Slash => "<mo stretchy=\"false\" lspace=\"0\" rspace=\"0\">/</mo>",
        }
    }
}

/// Shorthands for building boxes.
impl MathBox {
    /// A row of boxes (a single box stays itself).
    pub fn row(mut items: Vec<MathBox>) -> MathBox {
        if items.len() == 1 {
            items.pop().unwrap_or(MathBox::Row(Vec::new()))
        } else {
            MathBox::Row(items)
        }
    }

    /// An identifier whose LaTeX and character are the same letter.
    pub fn letter(s: &str) -> MathBox {
        MathBox::Ident {
            tex: s.into(),
            text: s.into(),
        }
    }

    /// Whether the box is taller than a line of text: a display fraction, an integral, a root
    /// or group holding one. Delimiters around such a box grow (`\left…\right`); around anything
    /// else they keep the text size.
    pub fn is_tall(&self) -> bool {
        match self {
            MathBox::Frac { small, .. } => !small,
            MathBox::Integral => true,
            MathBox::Row(v) => v.iter().any(MathBox::is_tall),
            MathBox::Apply { arg, .. } => arg.is_tall(),
            MathBox::Scripts { base, .. } => base.is_tall(),
            MathBox::Fenced { body, .. } | MathBox::Sqrt(body) => body.is_tall(),
            MathBox::Primed { base, .. } => base.is_tall(),
            MathBox::Aligned(_) => true,
            _ => false,
        }
    }
}

/// The box as LaTeX math (amsmath), without the `$…$` around it.
///
/// ```
/// use brdfnorm::report::math_box::{Delim, MathBox, Op, latex};
/// let t = MathBox::letter("t");
/// let frac = MathBox::Frac {
///     num: Box::new(MathBox::letter("t")),
///     den: Box::new(MathBox::Num("2".into())),
///     small: false,
/// };
/// let bracket = MathBox::Scripts {
///     base: Box::new(MathBox::Fenced { delim: Delim::Bracket, body: Box::new(frac), stretch: true }),
///     sub: Some(Box::new(MathBox::Num("0".into()))),
///     sup: Some(Box::new(MathBox::Num("1".into()))),
/// };
/// assert_eq!(latex(&bracket), "\\left[\\frac{t}{2}\\right]_{0}^{1}");
/// let sum = MathBox::row(vec![t, MathBox::Op(Op::Minus), MathBox::Num("1".into())]);
/// assert_eq!(latex(&sum), "t - 1");
/// ```
pub fn latex(b: &MathBox) -> String {
    let mut s = String::new();
    write_latex(b, &mut s);
    s
}

/// Appends `piece` to `out`, with a space where a command name or a letter would otherwise run
/// into the next letter or digit (`\cos t`, not `\cost`).
fn push_tex(out: &mut String, piece: &str) {
    let last = out.chars().last();
    let first = piece.chars().next();
    if let (Some(a), Some(b)) = (last, first)
        && a.is_ascii_alphabetic()
        && b.is_ascii_alphanumeric()
    {
        out.push(' ');
    }
    out.push_str(piece);
}

fn braced(b: &MathBox) -> String {
    format!("{{{}}}", latex(b))
}

fn write_latex(b: &MathBox, out: &mut String) {
    match b {
        MathBox::Row(items) => {
            for i in items {
                let mut piece = String::new();
                write_latex(i, &mut piece);
                push_tex(out, &piece);
            }
        }
        MathBox::Ident { tex, .. } => push_tex(out, tex),
        MathBox::Word(w) => push_tex(out, &format!("\\mathrm{{{w}}}")),
        MathBox::Num(n) => push_tex(out, n),
        MathBox::Op(op) => out.push_str(op.tex()),
        MathBox::Apply { func, power, arg } => {
            push_tex(out, &format!("\\{func}"));
            if let Some(p) = power {
                out.push('^');
                out.push_str(&braced(p));
            }
            let a = latex(arg);
            push_tex(out, &a);
        }
        MathBox::Frac { num, den, small } => {
            let cmd = if *small { "\\tfrac" } else { "\\frac" };
            push_tex(out, &format!("{cmd}{}{}", braced(num), braced(den)));
        }
        MathBox::Scripts { base, sub, sup } => {
            let mut b = latex(base);
            // A base of several boxes is grouped, so the script sits on all of it.
            if matches!(base.as_ref(), MathBox::Row(_)) {
                b = format!("{{{b}}}");
            }
            push_tex(out, &b);
            if let Some(s) = sub {
                out.push('_');
                out.push_str(&braced(s));
            }
            if let Some(s) = sup {
                out.push('^');
                out.push_str(&braced(s));
            }
        }
        MathBox::Fenced {
            delim,
            body,
            stretch,
        } => {
            let (o, c) = delim.chars();
            let inner = latex(body);
            if *stretch {
                push_tex(out, &format!("\\left{o}{inner}\\right{c}"));
            } else {
                push_tex(out, &format!("{o}{inner}{c}"));
            }
        }
        MathBox::Sqrt(x) => push_tex(out, &format!("\\sqrt{}", braced(x))),
        MathBox::Integral => push_tex(out, "\\int"),
        // `d` and its variable are one unit: no space between them, whatever the variable.
        MathBox::Differential(v) => push_tex(out, &format!("d{}", latex(v))),
        MathBox::ThinSpace => out.push_str("\\,"),
        MathBox::OperatorGap => {}
        MathBox::Primed { base, primes } => {
            push_tex(out, &latex(base));
            out.push_str(&"'".repeat(*primes));
        }
        MathBox::Text(t) => push_tex(out, &format!("\\text{{{}}}", tex_text(t))),
        MathBox::Aligned(rows) => {
            out.push_str("\\begin{aligned}\n");
            for (k, r) in rows.iter().enumerate() {
                if let Some(l) = &r.lhs {
                    out.push_str(&latex(l));
                }
                out.push_str(" &= ");
                out.push_str(&latex(&r.rhs));
                if !r.note.is_empty() {
                    // `\quad` opens the note as an annotation, the way authors write one, so a
                    // reader of the display takes what follows as prose, not as a relation.
                    out.push_str(" && \\quad ");
                    out.push_str(&r.note.math_latex());
                }
                out.push_str(if k + 1 < rows.len() { " \\\\\n" } else { "\n" });
            }
            out.push_str("\\end{aligned}");
        }
    }
}

/// Text for `\text{…}`: TeX's specials escaped.
pub fn tex_text(t: &str) -> String {
    let mut s = String::new();
    for c in t.chars() {
        match c {
            '&' | '%' | '#' | '_' | '{' | '}' | '$' => {
                s.push('\\');
                s.push(c);
            }
            '\\' => s.push_str("\\textbackslash{}"),
            other => s.push(other),
        }
    }
    s
}

/// Text for XML character data.
pub fn xml_escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The box as MathML Core, without the `<math>` element around it.
///
/// ```
/// use brdfnorm::report::math_box::{MathBox, mathml};
/// let cos = MathBox::Apply {
///     func: "cos",
///     power: None,
///     arg: Box::new(MathBox::Ident { tex: "\\theta".into(), text: "θ".into() }),
/// };
/// assert_eq!(mathml(&cos), "<mrow><mi>cos</mi><mo>\u{2061}</mo><mi>θ</mi></mrow>");
/// ```
pub fn mathml(b: &MathBox) -> String {
    let mut s = String::new();
    write_mathml(b, &mut s);
    s
}

/// `<math>` around the box: inline, or a display block.
pub fn mathml_element(b: &MathBox, display: bool) -> String {
    let attr = if display { " display=\"block\"" } else { "" };
    format!("<math{attr}>{}</math>", mathml(b))
}

fn write_mathml(b: &MathBox, out: &mut String) {
    match b {
        MathBox::Row(items) => {
            out.push_str("<mrow>");
            for i in items {
                write_mathml(i, out);
            }
            out.push_str("</mrow>");
        }
        MathBox::Ident { text, .. } => {
            out.push_str(&format!("<mi>{}</mi>", xml_escape(text)));
        }
        MathBox::Word(w) => out.push_str(&format!("<mi>{}</mi>", xml_escape(w))),
        MathBox::Num(n) => out.push_str(&format!("<mn>{n}</mn>")),
        MathBox::Op(op) => out.push_str(op.mathml()),
        MathBox::Apply { func, power, arg } => {
            out.push_str("<mrow>");
            match power {
                Some(p) => {
                    out.push_str(&format!("<msup><mi>{func}</mi>"));
                    write_mathml(p, out);
                    out.push_str("</msup>");
                }
                None => out.push_str(&format!("<mi>{func}</mi>")),
            }
            // U+2061 FUNCTION APPLICATION: the name applies to what follows.
            out.push_str("<mo>\u{2061}</mo>");
            write_mathml(arg, out);
            out.push_str("</mrow>");
        }
        MathBox::Frac { num, den, small } => {
            if *small {
                out.push_str("<mstyle displaystyle=\"false\">");
            }
            out.push_str("<mfrac>");
            write_mathml(num, out);
            write_mathml(den, out);
            out.push_str("</mfrac>");
            if *small {
                out.push_str("</mstyle>");
            }
        }
        MathBox::Scripts { base, sub, sup } => {
            let tag = match (sub, sup) {
                (Some(_), Some(_)) => "msubsup",
                (Some(_), None) => "msub",
                (None, Some(_)) => "msup",
                (None, None) => {
                    write_mathml(base, out);
                    return;
                }
            };
            out.push_str(&format!("<{tag}>"));
            write_mathml(base, out);
            for s in [sub, sup].into_iter().flatten() {
                write_mathml(s, out);
            }
            out.push_str(&format!("</{tag}>"));
        }
        MathBox::Fenced {
            delim,
            body,
            stretch,
        } => {
            let (o, c) = delim.chars();
            let st = if *stretch { "true" } else { "false" };
            out.push_str(&format!("<mrow><mo stretchy=\"{st}\">{o}</mo>"));
            write_mathml(body, out);
            out.push_str(&format!("<mo stretchy=\"{st}\">{c}</mo></mrow>"));
        }
        MathBox::Sqrt(x) => {
            out.push_str("<msqrt>");
            write_mathml(x, out);
            out.push_str("</msqrt>");
        }
        MathBox::Integral => out.push_str("<mo>\u{222B}</mo>"),
        MathBox::Differential(v) => {
            out.push_str("<mrow><mi>d</mi>");
            write_mathml(v, out);
            out.push_str("</mrow>");
        }
        MathBox::ThinSpace | MathBox::OperatorGap => out.push_str("<mspace width=\"0.1667em\"/>"),
        MathBox::Primed { base, primes } => {
            out.push_str("<msup>");
            write_mathml(base, out);
            out.push_str(&format!("<mo>{}</mo></msup>", "\u{2032}".repeat(*primes)));
        }
        MathBox::Text(t) => out.push_str(&format!("<mtext>{}</mtext>", xml_escape(t))),
        MathBox::Aligned(rows) => {
            // Three columns: the left side flush right, `= right side` flush left, the note flush
            // left after a gap (columnalign for MathML renderers, text-align for MathML Core).
            let cell = |align: &str, body: &str| {
                format!("<mtd columnalign=\"{align}\" style=\"text-align:{align}\">{body}</mtd>")
            };
            out.push_str(
                "<mtable displaystyle=\"true\" columnspacing=\"0 2em\" rowspacing=\"0.5ex\">",
            );
            for r in rows {
                let lhs = r.lhs.as_ref().map(mathml).unwrap_or_default();
                let rhs = format!("<mrow><mo>=</mo>{}</mrow>", mathml(&r.rhs));
                out.push_str("<mtr>");
                out.push_str(&cell("right", &lhs));
                out.push_str(&cell("left", &rhs));
                // One child per cell: a reflowed cell (phone width) lays its children out as
                // blocks, so the note's words and formulas stay together in one row.
                out.push_str(&cell("left", &format!("<mrow>{}</mrow>", r.note.mathml())));
                out.push_str("</mtr>");
            }
            out.push_str("</mtable>");
        }
    }
}
