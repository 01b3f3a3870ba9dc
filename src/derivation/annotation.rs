//! A row of math taken apart as a reader of mathematics takes it apart: the expressions, the
//! relations between them, and the annotation after them.
//!
//! A row's claim ends where its annotation begins: at the top level of the row (outside every
//! group), `\quad`, `\qquad`, `\text{…}` and the other text commands, a comma or a semicolon, or a
//! final parenthesis holding a condition (`(n > -1)`). Punctuation ending a row (`.`, `,`, `;`) is
//! prose. An annotation that states a domain (`n > -1`, `\text{for } n \ge 0`,
//! `n \in \mathbb{N}`) becomes the chain's domain when none is declared; one that states a
//! substitution (`x = \cos\theta`) is reported as such; anything else is prose.
//!
//! Relations split the claim: `=`, `:=`, `\coloneqq`, `\equiv`, `\overset{…}{=}` assert equality;
//! `\approx`, `\sim`, `\le`, `<`, `\to` are relations that are not equalities (reported, not
//! checked); `\Rightarrow`, `\implies` and `\therefore` end one statement and begin the next.
//!
//! ```
//! use brdfnorm::derivation::annotation::{Meaning, split_text};
//! let s = split_text(r"&= 2\pi\int_0^1 x^n\,\mathrm{d}x \quad\text{with } x = \cos\theta", true);
//! assert_eq!(s.statements[0].pieces.len(), 2);
//! assert_eq!(s.annotation.unwrap().meaning, Meaning::Substitution("x = cos θ".into()));
//! let s = split_text(r"\frac{2\pi}{n+1}, \qquad n > -1.", true);
//! assert_eq!(s.statements[0].pieces.len(), 1);
//! ```

use super::domain::Domain;
use super::latex_commands::{Class, Presentation, Relation, lookup};
use rug::Rational;

/// A run of characters of a row, with the document position of each.
#[derive(Clone, Debug, Default)]
pub struct Span {
    /// The characters.
    pub chars: Vec<char>,
    /// 1-based (line, column) of each character.
    pub pos: Vec<(usize, usize)>,
}

impl Span {
    /// The text, trimmed.
    pub fn text(&self) -> String {
        self.chars.iter().collect::<String>().trim().to_string()
    }
    /// Whether nothing but spaces and alignment marks is in it.
    pub fn is_blank(&self) -> bool {
        self.chars.iter().all(|c| c.is_whitespace() || *c == '&')
    }
    /// (line, column) of the first character that is not blank.
    pub fn start(&self) -> (usize, usize) {
        self.chars
            .iter()
            .position(|c| !c.is_whitespace() && *c != '&')
            .map_or_else(
                || self.pos.first().copied().unwrap_or((0, 0)),
                |k| self.pos[k],
            )
    }
    fn push(&mut self, c: char, p: (usize, usize)) {
        self.chars.push(c);
        self.pos.push(p);
    }
}

/// The relation written before a piece of a statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rel {
    /// What it asserts.
    pub kind: Relation,
    /// As written (`=`, `\approx`, `\overset{(a)}{=}`).
    pub symbol: String,
}

/// One statement of a row: pieces, and the relation before each piece after the first.
#[derive(Clone, Debug, Default)]
pub struct Statement {
    /// The expressions (the first may be blank: a row `&= …` continues the chain before it).
    pub pieces: Vec<Span>,
    /// `relations[k]` stands between `pieces[k]` and `pieces[k + 1]`.
    pub relations: Vec<Rel>,
    /// Introduced by an arrow that reads "becomes" (`… \rightarrow z = u^{…}`): a new
    /// definition of its name, not a restatement to compare.
    pub becomes: bool,
}

/// What an annotation says.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Meaning {
    /// The exponent's domain (`n > -1`).
    Domain(Domain),
    /// A substitution, as plain text (`x = cos θ`).
    Substitution(String),
    /// Anything else.
    Prose,
}

/// The annotation of a row.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Annotation {
    /// Its text as written.
    pub text: String,
    /// Where it starts.
    pub at: (usize, usize),
    /// What it says.
    pub meaning: Meaning,
}

/// A row taken apart.
#[derive(Clone, Debug, Default)]
pub struct Split {
    /// The statements (more than one when `\Rightarrow` and the like separate them).
    pub statements: Vec<Statement>,
    /// The annotation, if the row has one.
    pub annotation: Option<Annotation>,
}

/// Characters that are relations in Unicode and plain text, and what each asserts.
fn char_relation(c: char) -> Option<Relation> {
    Some(match c {
        '≡' | '≔' => Relation::Equal,
        '≈' | '≤' | '≥' | '≠' | '→' | '∼' | '≃' | '≅' | '∝' | '<' | '>' | '∈' => {
            Relation::Other
        }
        '⇒' | '⟹' | '∴' => Relation::Implies,
        _ => return None,
    })
}

/// The name of the command at `i` (a backslash and letters), and the index after it.
fn command_at(chars: &[char], i: usize) -> Option<(String, usize)> {
    if chars.get(i) != Some(&'\\') {
        return None;
    }
    let mut j = i + 1;
    while chars.get(j).is_some_and(|c| c.is_ascii_alphabetic()) {
        j += 1;
    }
    (j > i + 1).then(|| (chars[i + 1..j].iter().collect(), j))
}

/// The index after a `{…}` group (or single token) at `i`, and its inside.
fn group_at(chars: &[char], mut i: usize) -> (usize, String) {
    while chars.get(i).is_some_and(|c| c.is_whitespace()) {
        i += 1;
    }
    match chars.get(i) {
        Some('{') => {
            let mut depth = 0;
            let s = i;
            while i < chars.len() {
                match chars[i] {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            return (i + 1, chars[s + 1..i].iter().collect());
                        }
                    }
                    _ => {}
                }
                i += 1;
            }
            (i, chars[(s + 1).min(i)..i].iter().collect())
        }
        Some('\\') => match command_at(chars, i) {
            Some((n, j)) => (j, format!("\\{n}")),
            None => (
                (i + 2).min(chars.len()),
                chars[i..(i + 2).min(chars.len())].iter().collect(),
            ),
        },
        Some(&c) => (i + 1, c.to_string()),
        None => (i, String::new()),
    }
}

/// Whether the character at `i` follows `\left`, `\right`, `\bigl` or another command that
/// sizes the delimiter after it.
fn after_sized_delimiter(chars: &[char], i: usize) -> bool {
    let mut j = i;
    while j > 0 && chars[j - 1] == ' ' {
        j -= 1;
    }
    let end = j;
    while j > 0 && chars[j - 1].is_ascii_alphabetic() {
        j -= 1;
    }
    let word: String = chars[j..end].iter().collect();
    j > 0
        && chars[j - 1] == '\\'
        && (matches!(word.as_str(), "left" | "right" | "middle")
            || ["big", "Big", "bigg", "Bigg"].iter().any(|b| {
                word.strip_prefix(b)
                    .is_some_and(|r| matches!(r, "" | "l" | "r" | "m"))
            }))
}

/// A relation at `i` at the top level: its kind, its symbol and the index after it.
fn relation_at(chars: &[char], i: usize, latex: bool) -> Option<(Relation, String, usize)> {
    let c = chars[i];
    let next = chars.get(i + 1).copied();
    if matches!(c, '<' | '>') && after_sized_delimiter(chars, i) {
        // `\left< x \right>`: an angle bracket, which the reader names and refuses.
        return None;
    }
    match c {
        ':' if next == Some('=') => return Some((Relation::Equal, ":=".into(), i + 2)),
        '=' if next == Some('>') && !latex => {
            return Some((Relation::Implies, "=>".into(), i + 2));
        }
        '=' if next == Some('=') && !latex => return Some((Relation::Equal, "==".into(), i + 2)),
        '=' => return Some((Relation::Equal, "=".into(), i + 1)),
        '<' | '>' if next == Some('=') => return Some((Relation::Other, format!("{c}="), i + 2)),
        '!' if next == Some('=') => return Some((Relation::Other, "!=".into(), i + 2)),
        '-' if next == Some('>') && !latex => return Some((Relation::Other, "->".into(), i + 2)),
        _ => {}
    }
    if let Some(k) = char_relation(c) {
        return Some((k, c.to_string(), i + 1));
    }
    let (name, j) = command_at(chars, i)?;
    let cmd = lookup(&name)?;
    match &cmd.class {
        Class::Relation(k) => Some((*k, format!("\\{name}"), j)),
        Class::Presentational(Presentation::Over) => {
            // \overset{note}{=}: the relation under the note.
            let (j1, _) = group_at(chars, j);
            let (j2, base) = group_at(chars, j1);
            let b: Vec<char> = base.trim().chars().collect();
            let k = if b.is_empty() {
                None
            } else if b.len() == 1 && b[0] == '=' {
                Some(Relation::Equal)
            } else {
                relation_at(&b, 0, latex).map(|r| r.0)
            }?;
            Some((k, chars[i..j2].iter().collect(), j2))
        }
        _ if name == "not" => {
            // \not= and \not\equiv: not an equality.
            let (j1, _) = group_at(chars, j);
            Some((Relation::Other, chars[i..j1].iter().collect(), j1))
        }
        _ => None,
    }
}

/// Whether an arrow (`\rightarrow`, `\to`, `→`, `->`) is followed by a statement of its own,
/// `… \rightarrow z = u^{…}`: it then reads "becomes" and separates two statements, as
/// `\Rightarrow` does, instead of relating the expressions on either side (`n \to \infty`).
fn arrow_to_statement(chars: &[char], symbol: &str, j: usize, latex: bool) -> bool {
    let arrow = matches!(
        symbol,
        "\\rightarrow" | "\\to" | "\\longrightarrow" | "\\mapsto" | "→" | "->"
    );
    if !arrow {
        return false;
    }
    let mut depth = 0i32;
    (j..chars.len()).any(|k| {
        match chars[k] {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ => {}
        }
        depth <= 0 && relation_at(chars, k, latex).is_some_and(|r| r.0 == Relation::Equal)
    })
}

/// Whether a top-level command at `i` begins an annotation (`\text{…}`, or `\quad` before
/// prose or a condition), and not `\text{d}` (a differential).
fn annotation_starts(chars: &[char], i: usize, before: &Span) -> bool {
    let Some((name, j)) = command_at(chars, i) else {
        return false;
    };
    match lookup(&name).map(|c| &c.class) {
        Some(Class::Text) => {
            let (_, inside) = group_at(chars, j);
            let t = inside.trim();
            t != "d" && !t.is_empty()
        }
        _ if matches!(name.as_str(), "quad" | "qquad" | "hspace") => {
            // Spacing inside an expression (`a \quad b`, `1 + \quad 2`) unless prose or a
            // condition follows: text, a comma, or a relation later in the row, after a complete
            // expression.
            let last = before.chars.iter().rev().find(|c| !c.is_whitespace());
            if matches!(last, Some('+' | '-' | '*' | '/' | '^' | '(' | '{' | '[')) {
                return false;
            }
            let mut k = if name == "hspace" {
                group_at(chars, j).0
            } else {
                j
            };
            loop {
                while chars.get(k).is_some_and(|c| c.is_whitespace()) {
                    k += 1;
                }
                match command_at(chars, k) {
                    Some((n, k2)) if matches!(n.as_str(), "quad" | "qquad") => k = k2,
                    _ => break,
                }
            }
            k < chars.len()
                && relation_at(chars, k, true).is_none()
                && (k..chars.len()).any(|j| {
                    matches!(chars[j], ',' | ';')
                        || relation_at(chars, j, true).is_some()
                        || command_at(chars, j).is_some_and(|(n, _)| {
                            lookup(&n).is_some_and(|c| c.class == Class::Text)
                        })
                })
        }
        _ => false,
    }
}

/// Takes a row apart (see the module docs).
pub fn split(chars: &[char], pos: &[(usize, usize)], latex: bool) -> Split {
    let mut out = Split::default();
    let mut st = Statement::default();
    let mut cur = Span::default();
    let mut depth = 0i32;
    let mut i = 0;
    let mut ann_start: Option<usize> = None;
    // Only spaces and alignment before: a leading \quad is indentation, not an annotation.
    let leading = |cur: &Span, st: &Statement| st.pieces.is_empty() && cur.is_blank();
    while i < chars.len() {
        let c = chars[i];
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ => {}
        }
        if depth <= 0 && !matches!(c, ')' | ']' | '}') {
            if let Some((kind, symbol, j)) = relation_at(chars, i, latex) {
                st.pieces.push(std::mem::take(&mut cur));
                let becomes = arrow_to_statement(chars, &symbol, j, latex);
                if kind == Relation::Implies || becomes {
                    out.statements.push(std::mem::take(&mut st));
                    st.becomes = becomes;
                } else {
                    st.relations.push(Rel { kind, symbol });
                }
                i = j;
                continue;
            }
            // `integrating p(θ): P(θ) = …`: a lead-in ending in a colon, before any relation, is
            // prose.
            if c == ':'
                && st.pieces.is_empty()
                && chars.get(i + 1).is_none_or(|n| n.is_whitespace())
                && !cur.is_blank()
            {
                cur = Span::default();
                i += 1;
                continue;
            }
            let comma = c == ',' || c == ';';
            if (comma || (c == '\\' && annotation_starts(chars, i, &cur))) && !leading(&cur, &st) {
                ann_start = Some(i);
                break;
            }
        }
        // Backslash sequences are copied whole, so that `\{` and `\,` are not seen as a brace or
        // a comma.
        if c == '\\' && i + 1 < chars.len() && !chars[i + 1].is_ascii_alphabetic() {
            if chars[i + 1] == '{' {
                depth += 1;
            } else if chars[i + 1] == '}' {
                depth -= 1;
            }
            cur.push(c, pos[i]);
            cur.push(chars[i + 1], pos[i + 1]);
            i += 2;
            continue;
        }
        cur.push(c, pos[i]);
        i += 1;
    }
    st.pieces.push(cur);
    out.statements.push(st);
    // A final parenthesis holding a condition is an annotation: `… (n > -1)`.
    if ann_start.is_none()
        && let Some(last) = out.statements.last_mut()
        && let Some(piece) = last.pieces.last_mut()
        && let Some(k) = trailing_condition(&piece.chars)
    {
        let ann: String = piece.chars[k..].iter().collect();
        let at = piece.pos[k];
        piece.chars.truncate(k);
        piece.pos.truncate(k);
        out.annotation = Some(Annotation {
            meaning: interpret(&ann),
            text: ann,
            at,
        });
    }
    if let Some(k) = ann_start {
        let text: String = chars[k..].iter().collect();
        let t = text.trim_matches(|c: char| c.is_whitespace() || matches!(c, ',' | ';' | '.'));
        if !t.is_empty() {
            out.annotation = Some(Annotation {
                meaning: interpret(&text),
                text: text.trim().to_string(),
                at: pos[k],
            });
        }
    }
    // Words before the name in plain text are prose: `assume p(θ) = c * sinθ`,
    // `which gives c = 1/(1 - cosθmax)`.
    if !latex {
        for st in &mut out.statements {
            if let Some(first) = st.pieces.first_mut()
                && !st.relations.is_empty()
            {
                strip_prose_words(first);
            }
        }
    }
    // Punctuation ending the row is prose; spacing around a relation is layout.
    let statements = out.statements.len();
    for (k, st) in out.statements.iter_mut().enumerate() {
        let pieces = st.pieces.len();
        for (j, piece) in st.pieces.iter_mut().enumerate() {
            strip_punctuation(piece, k + 1 == statements && j + 1 == pieces);
        }
    }
    out
}

/// Drops leading English words from a plain-text left side: lower-case words of two or more
/// letters, each followed by a space, that are not a function, a Greek letter or `int`, as long as
/// something is left after them.
fn strip_prose_words(piece: &mut Span) {
    let mut k = 0;
    let mut cut = None;
    loop {
        while piece.chars.get(k).is_some_and(|c| c.is_whitespace()) {
            k += 1;
        }
        let s = k;
        while piece.chars.get(k).is_some_and(|c| c.is_ascii_lowercase()) {
            k += 1;
        }
        let word: String = piece.chars[s..k].iter().collect();
        let prose = word.len() >= 2
            && piece.chars.get(k).is_some_and(|c| *c == ' ')
            && !super::tokens::FUNCTIONS.contains(&word.as_str())
            && super::tokens::greek(&word).is_none()
            && !matches!(word.as_str(), "int" | "inf" | "infinity" | "pi");
        if !prose {
            break;
        }
        cut = Some(k);
    }
    if let Some(k) = cut
        && piece.chars[k..].iter().any(|c| !c.is_whitespace())
    {
        piece.chars.drain(..k);
        piece.pos.drain(..k);
    }
}

/// [`split`] on a string whose characters are at line 1 (for tests and examples).
pub fn split_text(text: &str, latex: bool) -> Split {
    let chars: Vec<char> = text.chars().collect();
    let pos: Vec<(usize, usize)> = (1..=chars.len()).map(|c| (1, c)).collect();
    split(&chars, &pos, latex)
}

/// Drops final spacing (`\quad`, `\,`) and, at the end of a row, punctuation:
/// `\frac{2\pi}{n+1}.`, `… ,\;`.
fn strip_punctuation(piece: &mut Span, row_end: bool) {
    loop {
        let n = piece.chars.len();
        if n == 0 {
            return;
        }
        let last = piece.chars[n - 1];
        // \, \; \! \: \quad at the end — before punctuation, whose ',' or ';' it may end in
        // (`\frac{\pi}{2}\,,`); not the `\\` of a row break.
        if n >= 2
            && piece.chars[n - 2] == '\\'
            && (n < 3 || piece.chars[n - 3] != '\\')
            && matches!(last, ',' | ';' | '!' | ':' | ' ')
        {
            piece.chars.truncate(n - 2);
            piece.pos.truncate(n - 2);
            continue;
        }
        if last.is_whitespace() || (row_end && matches!(last, '.' | ',' | ';')) || last == '~' {
            // A decimal point belongs to its number (`2.`): keep it after a digit.
            if last == '.' && n >= 2 && piece.chars[n - 2].is_ascii_digit() {
                return;
            }
            piece.chars.pop();
            piece.pos.pop();
            continue;
        }
        let tail: String = piece
            .chars
            .iter()
            .rev()
            .take(7)
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        if let Some(cut) = ["\\qquad", "\\quad", "\\text{.}", "\\text{,}"]
            .iter()
            .find(|w| tail.ends_with(**w))
        {
            let k = n - cut.chars().count();
            piece.chars.truncate(k);
            piece.pos.truncate(k);
            continue;
        }
        return;
    }
}

/// The start of a final `( … )` that holds a condition (a relation or words), if any.
fn trailing_condition(chars: &[char]) -> Option<usize> {
    let mut end = chars.len();
    while end > 0 && (chars[end - 1].is_whitespace() || matches!(chars[end - 1], '.' | ',')) {
        end -= 1;
    }
    // \right) or ).
    let close = if end >= 1 && chars[end - 1] == ')' {
        end - 1
    } else {
        return None;
    };
    let mut depth = 0;
    let mut k = close + 1;
    while k > 0 {
        k -= 1;
        match chars[k] {
            ')' => depth += 1,
            '(' => {
                depth -= 1;
                if depth == 0 {
                    break;
                }
            }
            _ => {}
        }
    }
    if depth != 0 {
        return None;
    }
    let inside = &chars[k + 1..close];
    let start = if k >= 5 && chars[k - 5..k].iter().collect::<String>() == "\\left" {
        k - 5
    } else {
        k
    };
    let has_relation = (0..inside.len()).any(|j| {
        char_relation(inside[j]).is_some()
            || command_at(inside, j).is_some_and(|(name, _)| {
                name == "forall"
                    || lookup(&name)
                        .is_some_and(|c| matches!(c.class, Class::Text | Class::Relation(_)))
            })
    });
    // Something must remain before it: a lone `(n > -1)` row is not a claim anyway.
    (has_relation
        && chars[..start]
            .iter()
            .any(|c| !c.is_whitespace() && *c != '&'))
    .then_some(start)
}

/// The annotation's text as plain words and math: `\text{for } n \ge 0` is `for n ≥ 0`.
fn plain(text: &str) -> String {
    let mut s = text.to_string();
    for (from, to) in [
        ("\\geqslant", "≥"),
        ("\\leqslant", "≤"),
        ("\\geq", "≥"),
        ("\\leq", "≤"),
        ("\\ge", "≥"),
        ("\\le", "≤"),
        ("\\neq", "≠"),
        ("\\ne", "≠"),
        ("\\gt", ">"),
        ("\\lt", "<"),
        (">=", "≥"),
        ("<=", "≤"),
        ("\\in", "∈"),
        ("\\mathbb{N}", "ℕ"),
        ("\\mathbb N", "ℕ"),
        ("\\mathbb{Z}", "ℤ"),
        ("\\mathbb Z", "ℤ"),
        ("\\mathbb{R}", "ℝ"),
        ("\\mathbb R", "ℝ"),
        ("\\N", "ℕ"),
        ("\\Z", "ℤ"),
        ("\\R", "ℝ"),
        ("\\forall", "for all"),
        ("−", "-"),
    ] {
        s = s.replace(from, to);
    }
    // Commands: text commands keep their words, others their name's letter where it has one.
    let chars: Vec<char> = s.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        if let Some((name, j)) = command_at(&chars, i) {
            match lookup(&name).map(|c| &c.class) {
                Some(Class::Text) | Some(Class::Presentational(_))
                    if chars.get(j) == Some(&'{') =>
                {
                    let (j2, inside) = group_at(&chars, j);
                    out.push(' ');
                    out.push_str(&plain(&inside));
                    out.push(' ');
                    i = j2;
                    continue;
                }
                Some(Class::Meaningful(super::latex_commands::Meaning::Letter(l))) => {
                    out.push_str(l)
                }
                Some(Class::Meaningful(super::latex_commands::Meaning::Pi)) => out.push('π'),
                Some(Class::Meaningful(super::latex_commands::Meaning::Function(f))) => {
                    out.push_str(f);
                    out.push(' ');
                }
                _ => out.push(' '),
            }
            i = j;
            continue;
        }
        let c = chars[i];
        if c == '\\' {
            out.push(' ');
            i += 2;
            continue;
        }
        if !matches!(c, '{' | '}' | '$' | '&' | '~') {
            out.push(c);
        }
        i += 1;
    }
    out.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// What an annotation says: a domain for n, a substitution, or prose.
pub fn interpret(text: &str) -> Meaning {
    let p = plain(text);
    let words = p
        .trim_matches(|c: char| c.is_whitespace() || matches!(c, ',' | ';' | '.' | '(' | ')'))
        .to_string();
    if let Some(d) = domain_of(&words) {
        return Meaning::Domain(d);
    }
    // A substitution: a one-letter name = an expression in another variable.
    let body = words
        .trim_start_matches(|c: char| c.is_alphabetic() && c.is_ascii() || c == ' ')
        .to_string();
    let body = if body.len() < words.len() && words.contains('=') {
        // Leading words such as "with", "where", "substituting", "let".
        let k = words
            .find(|c: char| !(c.is_ascii_alphabetic() || c == ' '))
            .unwrap_or(0);
        let head = words[..k].trim_end();
        let last_word_start = head.rfind(' ').map_or(0, |x| x + 1);
        words[last_word_start..].to_string()
    } else {
        body
    };
    if let Some((l, r)) = body.split_once('=')
        && l.trim().chars().count() == 1
        && l.trim().chars().all(char::is_alphabetic)
        && !r.trim().is_empty()
    {
        return Meaning::Substitution(format!("{} = {}", l.trim(), r.trim()));
    }
    Meaning::Prose
}

/// A domain for n stated in words and symbols: `n > -1`, `for n ≥ 0`, `n ∈ ℕ`, `integer n ≥ 1`.
fn domain_of(words: &str) -> Option<Domain> {
    let w = words.replace("for all", "for").replace("for every", "for");
    let integer_word =
        w.contains("integer") || w.contains("∈ ℕ") || w.contains("∈ ℤ") || w.contains("natural");
    let natural = w.contains("∈ ℕ") || w.contains("natural");
    // n as a word of its own.
    let k = w.match_indices('n').map(|(k, _)| k).find(|&k| {
        let before = w[..k].chars().last();
        let after = w[k + 1..].chars().next();
        !before.is_some_and(|c| c.is_alphanumeric()) && !after.is_some_and(|c| c.is_alphanumeric())
    })?;
    let rest = w[k + 1..].trim_start();
    let bound = |op: &str| -> Option<Rational> {
        let r = rest.strip_prefix(op)?.trim();
        let num: String = r
            .chars()
            .take_while(|c| c.is_ascii_digit() || matches!(c, '-' | '.' | '/' | ' '))
            .collect();
        super::tokens::parse_number(num.trim().trim_end_matches('/')).or_else(|| {
            let (a, b) = num.trim().split_once('/')?;
            let a = super::tokens::parse_number(a.trim())?;
            let b = super::tokens::parse_number(b.trim())?;
            (b != 0).then(|| a / b)
        })
    };
    let lower = if let Some(v) = bound(">") {
        Some((v, true))
    } else if let Some(v) = bound("≥") {
        Some((v, false))
    } else if natural {
        Some((Rational::from(0), false))
    } else if (rest.starts_with('∈') && w.contains('ℝ')) || integer_word {
        None
    } else {
        return None;
    };
    Some(Domain {
        integer: integer_word,
        lower,
    })
}
