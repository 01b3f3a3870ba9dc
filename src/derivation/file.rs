//! The `.deriv` file format: a header naming the exponent's domain, then claims, each a chain of
//! equalities.
//!
//! ```text
//! # Phong, original (comments run from # to the end of the line)
//! n: real > -1
//! E = ∫_Ω cos^n θ dω
//!   = ∫_0^{2π} ∫_0^{π/2} cos^n θ sin θ dθ dφ
//!   = 2π I
//! I = ∫_0^{π/2} cos^n θ sin θ dθ
//!   = [−cos^(n+1) θ]_0^{π/2} − n I
//!   = 1/(n+1)
//! ```
//!
//! A line `NAME = expr` starts a claim; a line `= expr` continues the current one. Names of
//! claims may be used in any expression and stand for the claim's first expression.

use super::annotation::{Meaning, Rel, Span, split};
use super::document::{FileError, Item, Kind, Unread, items};
use super::domain::Domain;
use super::latex_commands::Relation;
use super::parser::{Ast, Dialect, parse_expr_in};

/// The longest line accepted, in bytes.
pub const MAX_LINE: usize = 100_000;
/// The largest file accepted, in bytes.
pub const MAX_FILE: usize = 10 << 20;

/// One expression of a chain.
#[derive(Clone, Debug)]
pub struct Line {
    /// 1-based line in the document.
    pub line: usize,
    /// 1-based column (characters) where the expression starts.
    pub column: usize,
    /// The expression's text (a row broken over several lines is joined with spaces).
    pub text: String,
    /// The parsed expression.
    pub ast: Ast,
    /// The relation to the line before (`=` for a claim's first line): a relation that is not an
    /// equality (`\approx`, `\le`) is reported and not checked.
    pub relation: Rel,
    /// What the row's annotation says, when it is more than prose (`substitution x = cos θ`).
    pub note: Option<String>,
    /// The display block the line is in (an index into the document's displays).
    pub display: usize,
}

/// A value for a name stated in prose (`Back-substituting $v = a_g^2 + u^2$`): not checked, and
/// not a definition; a step whose two lines differ by that name is checked with it substituted.
#[derive(Clone, Debug)]
pub struct Substitution {
    /// 1-based line and column of the statement.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// The name it gives a value (`v`).
    pub name: String,
    /// The value.
    pub value: Ast,
    /// As written.
    pub text: String,
}

/// A claim: its name and its chain of expressions.
#[derive(Clone, Debug)]
pub struct Claim {
    /// The name (`line 12` for a chain that starts with an expression rather than a name).
    pub name: String,
    /// The chain; each line after the first is claimed equal to the one before.
    pub lines: Vec<Line>,
    /// The exponent's domain for this chain.
    pub domain: Domain,
    /// Whether this chain resumes an earlier claim of the same name (`E = …` again): its first
    /// line is then claimed equal to the last line of the earlier one.
    pub continues: bool,
    /// The argument of a function the claim defines (`p(θ) = …`: θ), if it defines one.
    pub param: Option<String>,
    /// How many expressions the chain was written with, read or not: a lone value (`C = 3/8`)
    /// has one, a derivation whose first rows were not read has more than it has lines.
    pub rows: usize,
    /// The document section it stands in (a heading, `\section`, a block comment in code
    /// starts one): a name stated again in a new section is a new case.
    pub section: usize,
}

/// How many display blocks a document has, and what became of them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Displays {
    /// Display blocks found (every region a renderer would typeset as display math).
    pub found: usize,
    /// Blocks read whole.
    pub read: usize,
    /// Blocks with something not read (listed in the file's `unread`).
    pub not_read: usize,
    /// Blocks without an equality: nothing to check (a definition of a symbol, an inequality).
    pub no_claim: usize,
}

/// A parsed file.
#[derive(Clone, Debug)]
pub struct DerivFile {
    /// The domain of the first chain (the header's, the first domain comment's, or the default).
    pub domain: Domain,
    /// Whether a domain was given at all (else every chain is checked for real n).
    pub domain_given: bool,
    /// The claims in document order.
    pub claims: Vec<Claim>,
    /// Math that was found and not read, with the reasons.
    pub unread: Vec<Unread>,
    /// The display blocks.
    pub displays: Displays,
    /// Statements of the measure (`dω = \sin\theta\,d\theta\,d\phi`): recognized as the solid
    /// angle's and noted, not checked.
    pub measures: Vec<Unread>,
    /// Values for names stated in prose, in document order.
    pub substitutions: Vec<Substitution>,
}

/// Parses a `.deriv` file from bytes (a header, if any, gives the domain; else n is real).
///
/// # Errors
/// [`FileError`] for non-UTF-8 input, an oversized file or line, a malformed header, a
/// continuation line before any claim, or an expression that does not parse.
///
/// ```
/// use brdfnorm::derivation::file::parse_file;
/// let f = parse_file("n: real > -1\nF = 1/E = (n+1)/(2π)\n".as_bytes()).unwrap();
/// assert_eq!(f.claims[0].name, "F");
/// assert_eq!(f.claims[0].lines.len(), 2);
/// ```
pub fn parse_file(bytes: &[u8]) -> Result<DerivFile, FileError> {
    parse_document(bytes, Kind::Deriv, None)
}

/// The domain used when a document gives none: every real n.
pub fn default_domain() -> Domain {
    Domain {
        integer: false,
        lower: None,
    }
}

enum Head {
    Named(String, Option<String>),
    Anonymous,
    Continue,
}

struct Chain {
    head: Head,
    at: (usize, usize),
    /// The expressions, each with the relation before it.
    pieces: Vec<(Rel, Span, bool)>,
    domain: Domain,
    /// Whether the domain was declared (a header, a comment, `--domain`), not taken from an
    /// annotation.
    declared: bool,
    note: Option<String>,
    display: usize,
    /// The document section it stands in (see [`Item::Section`]).
    section: usize,
}

/// The claim name a left side spells, if it is one, and the argument of a function it defines:
/// `E`, `I_n`, `F(n)`, `\rho`, `E_{\text{BP}}`, `p(\theta)`, `f′`.
fn claim_name(p: &Span, latex: bool) -> Option<(String, Option<String>)> {
    let text = p.text();
    // A word standing alone as a left side is a name, in LaTeX too (`Area = …`, `pdf(x) = …`),
    // though LaTeX would set it as a product of letters.
    let word = text
        .split(['_', '('])
        .next()
        .is_some_and(|w| w.len() >= 2 && w.chars().all(|c| c.is_ascii_alphabetic()));
    let toks = super::tokens::tokenize(&text, latex && !word).ok()?;
    use super::tokens::Tok;
    let (name, param) = match toks.as_slice() {
        [(Tok::Ident(s), _), (Tok::End, _)] => (s.clone(), None),
        [
            (Tok::Ident(s), _),
            (Tok::Sym('('), _),
            (Tok::Ident(v), _),
            (Tok::Sym(')'), _),
            (Tok::End, _),
        ] if !super::tokens::is_differential(v)
            && !super::tokens::FUNCTIONS.contains(&v.as_str())
            && v != "π" =>
        {
            (s.clone(), Some(v.clone()))
        }
        _ => return None,
    };
    let reserved = super::tokens::FUNCTIONS.contains(&name.as_str())
        || super::tokens::is_differential(&name)
        || matches!(name.as_str(), "n" | "π" | "int" | "inf" | "infinity" | "e");
    (!reserved).then_some((name, param))
}

/// A statement of the solid-angle measure, `dω = sin θ dθ dφ` in any spelling (`d\omega_i`,
/// `\mathrm{d}A`, `\sin\theta\,d\phi\,d\theta`): the note to give, if it is one. Any other
/// statement between differentials is left to the parser, which refuses it.
fn solid_angle_measure(pieces: &[Span], latex: bool) -> Option<String> {
    use super::tokens::{Tok, is_differential, tokenize};
    if pieces.len() != 2 {
        return None;
    }
    let toks = |p: &Span| -> Option<Vec<Tok>> {
        Some(
            tokenize(&p.text(), latex)
                .ok()?
                .into_iter()
                .map(|(t, _)| t)
                .filter(|t| !matches!(t, Tok::Sym('*') | Tok::End))
                .collect(),
        )
    };
    let lhs = toks(&pieces[0])?;
    let [Tok::Ident(d)] = lhs.as_slice() else {
        return None;
    };
    if !is_differential(d) {
        return None;
    }
    let rhs = toks(&pieces[1])?;
    let angle = |v: &str| v.starts_with('θ');
    let mut sin = false;
    let mut dtheta = false;
    let mut dphi = false;
    let mut k = 0;
    while k < rhs.len() {
        match &rhs[k] {
            Tok::Ident(f) if f == "sin" => {
                // sin θ or sin(θ)
                let arg = match (rhs.get(k + 1), rhs.get(k + 2), rhs.get(k + 3)) {
                    (Some(Tok::Sym('(')), Some(Tok::Ident(v)), Some(Tok::Sym(')'))) => {
                        k += 4;
                        v
                    }
                    (Some(Tok::Ident(v)), _, _) => {
                        k += 2;
                        v
                    }
                    _ => return None,
                };
                if !angle(arg) || sin {
                    return None;
                }
                sin = true;
            }
            Tok::Ident(x) if is_differential(x) && x[1..].starts_with('θ') && !dtheta => {
                dtheta = true;
                k += 1;
            }
            Tok::Ident(x) if is_differential(x) && x[1..].starts_with('φ') && !dphi => {
                dphi = true;
                k += 1;
            }
            _ => return None,
        }
    }
    (sin && dtheta && dphi).then(|| {
        format!(
            "{d} = sin θ dθ dφ: the solid angle, the measure ∫_Ω … dω integrates with (noted, not checked)"
        )
    })
}

fn equal() -> Rel {
    Rel {
        kind: Relation::Equal,
        symbol: "=".into(),
    }
}

/// Parses a document of the given kind. `domain` (from the command line) overrides every
/// header and domain comment.
///
/// Math that cannot be read — an expression that does not parse, an environment outside the
/// language, a malformed domain comment — is listed in [`DerivFile::unread`] with its position
/// and reason; everything else is still read.
///
/// # Errors
/// [`FileError`] only when the file cannot be read at all: non-UTF-8 input, an oversized file or
/// line, or a notebook that is not JSON.
///
/// ```
/// use brdfnorm::derivation::document::Kind;
/// use brdfnorm::derivation::file::parse_document;
/// let tex = "% n: real > -1\n\\begin{align}\nE &= 2\\pi \\int_0^1 x^n \\,dx \\\\\n  &= \\frac{2\\pi}{n+1}\n\\end{align}\n";
/// let f = parse_document(tex.as_bytes(), Kind::Tex, None).unwrap();
/// assert_eq!((f.claims[0].lines[1].line, f.claims[0].lines[1].column), (4, 6));
/// ```
pub fn parse_document(
    bytes: &[u8],
    kind: Kind,
    domain: Option<Domain>,
) -> Result<DerivFile, FileError> {
    let whole = |message: String| FileError {
        line: 0,
        column: 0,
        message,
        text: String::new(),
    };
    if bytes.len() > MAX_FILE {
        return Err(whole(format!(
            "the file has {} bytes; at most {MAX_FILE} are accepted",
            bytes.len()
        )));
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1;
        FileError {
            line,
            column: 0,
            message: format!("the file is not valid UTF-8 (at byte {})", e.valid_up_to()),
            text: String::new(),
        }
    })?;
    let src_lines: Vec<&str> = text.lines().collect();
    for (i, raw) in src_lines.iter().enumerate() {
        if raw.len() > MAX_LINE {
            return Err(FileError {
                line: i + 1,
                column: 0,
                message: format!(
                    "line {} has {} bytes; at most {MAX_LINE} are accepted",
                    i + 1,
                    raw.len()
                ),
                text: raw.chars().take(200).collect(),
            });
        }
    }
    let forced = domain.is_some();
    let mut current = domain.clone().unwrap_or_else(default_domain);
    let mut given = forced;
    let mut first_domain: Option<Domain> = domain;
    let mut chains: Vec<Chain> = Vec::new();
    let mut unread: Vec<Unread> = Vec::new();
    let mut measures: Vec<Unread> = Vec::new();
    let mut block_open = false;
    // A display that is a lone expression (`\int_\omega \cos^3\theta\,dA`), waiting for a
    // display right below it that continues it (`= \int_0^{2\pi} …`): the chain's first line.
    let mut lone: Option<Span> = None;
    let mut inline: Vec<super::document::Row> = Vec::new();
    // Substitutions stated in annotations (`\quad\text{with } x = \cos\theta`), in plain words.
    let mut annotated: Vec<((usize, usize), String)> = Vec::new();
    let mut section = 0usize;
    // Per display block: whether something in it was not read, whether it holds a claim.
    let mut blocks: Vec<(bool, bool)> = Vec::new();
    let unread_at = |(line, column): (usize, usize), reason: String| Unread {
        line,
        column,
        reason,
    };
    for item in items(text, kind)? {
        let row = match item {
            Item::Domain(d) => {
                if !forced {
                    first_domain.get_or_insert_with(|| d.clone());
                    current = d;
                    given = true;
                }
                continue;
            }
            Item::Inline(r) => {
                inline.push(r);
                continue;
            }
            Item::Break => {
                block_open = false;
                continue;
            }
            Item::Section(_) => {
                section += 1;
                continue;
            }
            Item::Display(_) => {
                blocks.push((false, false));
                block_open = false;
                continue;
            }
            Item::Unread(u) => {
                if let Some(b) = blocks.last_mut() {
                    b.0 = true;
                }
                unread.push(u);
                continue;
            }
            Item::Row(r) => r,
        };
        let display = blocks.len().saturating_sub(1);
        let parts = split(&row.chars, &row.pos, row.latex);
        let (row_domain, note) = match parts.annotation.as_ref().map(|a| &a.meaning) {
            Some(Meaning::Domain(d)) => (Some(d.clone()), None),
            Some(Meaning::Substitution(t)) => (None, Some(format!("substitution {t}"))),
            _ => (None, None),
        };
        if let Some(a) = &parts.annotation
            && let Meaning::Substitution(t) = &a.meaning
        {
            annotated.push((a.at, t.clone()));
        }
        for (si, st) in parts.statements.into_iter().enumerate() {
            let mut pieces = st.pieces;
            if pieces.len() == 1 {
                let p = pieces.pop().expect("one piece");
                if p.is_blank() {
                    continue;
                }
                // No relation: in display math, the rest of a broken row; in plain text, an error.
                if si == 0
                    && row.display
                    && block_open
                    && let Some(last) = chains.last_mut()
                    && let Some((_, tail, _)) = last.pieces.last_mut()
                {
                    tail.chars.push(' ');
                    tail.pos.push(p.pos.first().copied().unwrap_or((0, 0)));
                    tail.chars.extend(p.chars);
                    tail.pos.extend(p.pos);
                    continue;
                }
                if row.display && si == 0 {
                    lone = Some(p);
                    continue;
                }
                if !row.display {
                    unread.push(unread_at(
                        p.start(),
                        "expected '= expression' or 'NAME = expression'".into(),
                    ));
                    if let Some(b) = blocks.last_mut() {
                        b.0 = true;
                    }
                }
                continue;
            }
            block_open = row.display;
            if let Some(m) = solid_angle_measure(&pieces, row.latex) {
                measures.push(unread_at(pieces[0].start(), m));
                continue;
            }
            let mut first = pieces.remove(0);
            let mut rels = st.relations;
            let below = |l: &Span| {
                let end = l.pos.last().map_or(0, |p| p.0);
                let start = row
                    .chars
                    .iter()
                    .position(|c| !c.is_whitespace() && *c != '&')
                    .map_or(0, |k| row.pos[k].0);
                start > end && start <= end + 2
            };
            let head = if first.is_blank()
                && si == 0
                && let Some(l) = lone.take_if(|l| below(l))
            {
                first = l;
                Head::Anonymous
            } else if first.is_blank() {
                lone = None;
                Head::Continue
            } else {
                lone = None;
                match claim_name(&first, row.latex) {
                    Some((name, param)) if rels[0].kind == Relation::Equal => {
                        Head::Named(name, param)
                    }
                    _ => Head::Anonymous,
                }
            };
            let at_pos = if first.is_blank() {
                row.chars
                    .iter()
                    .position(|c| !c.is_whitespace() && *c != '&')
                    .map_or((0, 0), |k| row.pos[k])
            } else {
                first.start()
            };
            let mut list: Vec<(Rel, Span, bool)> = Vec::new();
            if matches!(head, Head::Anonymous) {
                list.push((equal(), first, row.latex));
            } else if matches!(head, Head::Named(..)) {
                rels[0] = equal();
            }
            let last = pieces.len().saturating_sub(1);
            for (j, (rel, p)) in rels.into_iter().zip(pieces).enumerate() {
                if p.is_blank() {
                    let (l, c) = p.pos.first().copied().unwrap_or(at_pos);
                    // Prose where the expression should be: `L = \text{area} + 1` ends the row
                    // at the text, as an annotation.
                    let (place, message) = match &parts.annotation {
                        Some(a) if j == last && a.text.starts_with("\\text") => (
                            a.at,
                            format!(
                                "expected an expression after '{}', found the prose '{}': a name in text is written \\mathrm{{…}}",
                                rel.symbol, a.text
                            ),
                        ),
                        _ => (
                            (l, c.saturating_sub(1).max(1)),
                            format!("expected an expression after '{}'", rel.symbol),
                        ),
                    };
                    unread.push(unread_at(place, message));
                    if let Some(b) = blocks.last_mut() {
                        b.0 = true;
                    }
                    continue;
                }
                list.push((rel, p, row.latex));
            }
            if let Some(b) = blocks.last_mut() {
                b.1 = true;
            }
            // An annotation's domain: the chain's, unless one was declared.
            if let Some(d) = &row_domain
                && !given
                && matches!(head, Head::Continue)
                && let Some(c) = chains
                    .iter_mut()
                    .rev()
                    .find(|c| !matches!(c.head, Head::Continue))
                && !c.declared
            {
                c.domain = d.clone();
            }
            let (chain_domain, declared) = match (&row_domain, given) {
                (Some(d), false) => (d.clone(), false),
                _ => (current.clone(), given),
            };
            // A replacement (`… \rightarrow z = u^{…}`) moves the text to a new case, as a
            // new section does.
            if st.becomes {
                section += 1;
            }
            chains.push(Chain {
                head,
                at: at_pos,
                pieces: list,
                domain: chain_domain,
                declared,
                note: note.clone(),
                display,
                section,
            });
        }
    }
    // Names first, so that `E(n)` reads as the claim E wherever it is used.
    let names: std::collections::BTreeSet<String> = chains
        .iter()
        .filter_map(|c| match &c.head {
            Head::Named(n, _) => Some(n.clone()),
            _ => None,
        })
        .collect();
    // Words used as names anywhere: `\mathit{test}` makes a later `test` that name.
    let mut words: std::collections::BTreeSet<String> = names.clone();
    for chain in &chains {
        for (_, p, latex) in &chain.pieces {
            let text: String = p.chars.iter().collect();
            if let Ok(toks) = super::tokens::tokenize(&text, *latex) {
                for (t, _) in toks {
                    if let super::tokens::Tok::Ident(w) = t
                        && w.len() >= 2
                        && w.chars().all(|c| c.is_ascii_alphabetic())
                        && !super::tokens::FUNCTIONS.contains(&w.as_str())
                        && !super::tokens::is_differential(&w)
                        && !matches!(w.as_str(), "int" | "inf" | "infinity")
                    {
                        words.insert(w);
                    }
                }
            }
        }
    }
    let mut functions: std::collections::BTreeMap<String, Vec<(String, Ast)>> = Default::default();
    let mut claims: Vec<Claim> = Vec::new();
    for chain in chains {
        let rows = chain.pieces.len();
        let mut lines = Vec::new();
        // Whether a relation that is not an equality stands between the last line read and the
        // next (an unread line in between keeps the claim only if every relation was `=`).
        let mut carried: Option<Rel> = None;
        for (rel, p, latex) in &chain.pieces {
            let dialect = Dialect {
                latex: *latex,
                claims: names.clone(),
                words: words.clone(),
                functions: functions.clone(),
            };
            let src: String = p.chars.iter().collect();
            let lead = src
                .chars()
                .take_while(|c| c.is_whitespace() || *c == '&')
                .count();
            let body: String = src.chars().skip(lead).collect();
            let body = body
                .trim_end_matches(|c: char| c.is_whitespace() || c == '&')
                .to_string();
            let rel = match &carried {
                Some(c) if rel.kind == Relation::Equal => c.clone(),
                _ => rel.clone(),
            };
            match parse_expr_in(&body, &dialect) {
                Ok(ast) => {
                    let (line, column) = p.start();
                    lines.push(Line {
                        line,
                        column,
                        text: body,
                        ast,
                        relation: rel,
                        note: chain.note.clone(),
                        display: chain.display,
                    });
                    carried = None;
                }
                Err(e) => {
                    let k = (lead + e.column - 1).min(p.pos.len().saturating_sub(1));
                    let mut place = p.pos.get(k).copied().unwrap_or(chain.at);
                    if lead + e.column > p.pos.len() {
                        // At the end of the expression: just after its last character.
                        place.1 += 1;
                    }
                    unread.push(unread_at(place, e.message));
                    if let Some(b) = blocks.get_mut(chain.display) {
                        b.0 = true;
                    }
                    if rel.kind != Relation::Equal {
                        carried = Some(rel);
                    }
                }
            }
        }
        // A chain none of whose lines could be read still stands: the rows that continue it
        // belong to it, not to the claim before it (they are compared among themselves).
        match chain.head {
            Head::Named(name, param) => {
                if let Some(v) = &param
                    && let Some(first) = lines.first()
                {
                    // The most recent definition is the one a later use means.
                    let defs = functions.entry(name.clone()).or_default();
                    defs.retain(|(p, _)| p != v);
                    defs.push((v.clone(), first.ast.clone()));
                }
                // p(ω) and p(θ) are two functions (the same letter for two densities, as texts
                // write them); E(n) is E.
                let name = match &param {
                    Some(v) if v != "n" => format!("{name}({v})"),
                    _ => name,
                };
                // A name stated again resumes or restates it within its section; in a new section
                // (or after a replacing arrow) it is a new case.
                let continues = claims
                    .iter()
                    .any(|c| c.name == name && c.section == chain.section);
                claims.push(Claim {
                    name,
                    lines,
                    domain: chain.domain,
                    continues,
                    param,
                    rows,
                    section: chain.section,
                });
            }
            Head::Anonymous => {
                claims.push(Claim {
                    name: format!("line {}", chain.at.0),
                    lines,
                    domain: chain.domain,
                    continues: false,
                    param: None,
                    rows,
                    section: chain.section,
                });
            }
            Head::Continue => match claims.last_mut() {
                Some(c) => {
                    c.rows += rows;
                    c.lines.extend(lines);
                }
                None => {
                    unread.push(unread_at(
                        chain.at,
                        "a continuation '= …' before any claim: start with 'NAME = expression'"
                            .into(),
                    ));
                }
            },
        }
    }
    claims.retain(|c| !c.lines.is_empty());
    // Inline statements `name = value`: read with the document's dialect; any that does not
    // read is prose, as inline math is.
    let dialect = Dialect {
        latex: true,
        claims: names.clone(),
        words: words.clone(),
        functions: functions.clone(),
    };
    let substitutions: Vec<Substitution> = inline
        .iter()
        .filter_map(|r| {
            let parts = split(&r.chars, &r.pos, r.latex);
            let [st] = &parts.statements[..] else {
                return None;
            };
            let [left, right] = &st.pieces[..] else {
                return None;
            };
            let (name, None) = claim_name(left, r.latex)? else {
                return None;
            };
            if st
                .relations
                .first()
                .is_none_or(|rel| rel.kind != Relation::Equal)
                || name == "n"
            {
                return None;
            }
            let value = parse_expr_in(right.text().trim(), &dialect).ok()?;
            let (line, column) = left.start();
            Some(Substitution {
                line,
                column,
                name,
                value,
                text: format!("{} = {}", left.text().trim(), right.text().trim()),
            })
        })
        .collect();
    // An annotation's substitution, read as the plain text `interpret` made of it.
    let plain = Dialect {
        latex: false,
        ..dialect.clone()
    };
    let mut substitutions = substitutions;
    substitutions.extend(annotated.into_iter().filter_map(|((line, column), t)| {
        let (name, value) = t.split_once('=')?;
        let name = name.trim().to_string();
        (name != "n").then_some(())?;
        Some(Substitution {
            line,
            column,
            value: parse_expr_in(value.trim(), &plain).ok()?,
            text: t.clone(),
            name,
        })
    }));
    substitutions.sort_by_key(|s| (s.line, s.column));
    if claims.is_empty() && unread.is_empty() {
        unread.push(unread_at(
            (0, 0),
            match kind {
                Kind::Deriv => {
                    "no derivation found: expected claims 'NAME = expression' followed by lines '= expression'".into()
                }
                Kind::Tex => "no derivation found: no display math (align, equation, \\[ … \\]) with an '='".into(),
                Kind::Markdown | Kind::Notebook => "no derivation found: no display math ($$ … $$, \\[ … \\], ```math) with an '='".into(),
            },
        ));
    }
    unread.sort_by_key(|u| (u.line, u.column));
    let displays = Displays {
        found: blocks.len(),
        read: blocks.iter().filter(|b| !b.0 && b.1).count(),
        not_read: blocks.iter().filter(|b| b.0).count(),
        no_claim: blocks.iter().filter(|b| !b.0 && !b.1).count(),
    };
    Ok(DerivFile {
        domain: first_domain.unwrap_or_else(default_domain),
        domain_given: given,
        claims,
        unread,
        displays,
        measures,
        substitutions,
    })
}
