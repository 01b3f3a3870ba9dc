//! Finding the derivations in a document: the rows of `.deriv` text, of LaTeX display math in a
//! `.tex` file, and of every display a Markdown renderer would typeset — `$$ … $$`, `\[ … \]`
//! (also escaped as `\\[`), ```` ```math ```` and ```` ```deriv ```` fences, LaTeX environments
//! written directly in Markdown, inside lists and quotes — and of a Jupyter notebook's Markdown
//! cells. Each row keeps the document position of every character, so that a diagnostic points at
//! the line and column the author wrote. A display the reader cannot take apart (a `cases`
//! environment, MathML markup) is listed as *not read*, with its position and the reason, never
//! skipped in silence.

use super::domain::{Domain, parse_header};

/// An error at a position of a file.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{line}:{column}: {message}")]
pub struct FileError {
    /// 1-based line (0 for the whole file).
    pub line: usize,
    /// 1-based column (0 for the whole line).
    pub column: usize,
    /// What is wrong and what was expected.
    pub message: String,
    /// The offending line's text, for the caret display.
    pub text: String,
}

/// The kind of document, from its file name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `.deriv` (and anything not recognized): plain rows, `#` comments, `n: …` headers; a text
    /// holding forum math tags (`[tex]…[/tex]`, BBCode) is read as a forum post instead.
    Deriv,
    /// `.tex`: LaTeX display environments, `% n: …` comments.
    Tex,
    /// `.md`, `.markdown`: `$$` blocks and `deriv` fences, `<!-- n: … -->` comments.
    Markdown,
    /// `.ipynb`: a Jupyter notebook, its Markdown cells read as Markdown.
    Notebook,
}

impl Kind {
    /// The kind for a path's extension.
    pub fn of_path(path: &str) -> Kind {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".tex") || lower.ends_with(".latex") {
            Kind::Tex
        } else if lower.ends_with(".md") || lower.ends_with(".markdown") {
            Kind::Markdown
        } else if lower.ends_with(".ipynb") {
            Kind::Notebook
        } else {
            Kind::Deriv
        }
    }

    /// The kind `--format` names: `deriv`, `tex` (or `latex`), `md` (or `markdown`), `ipynb`.
    pub fn of_format(name: &str) -> Option<Kind> {
        Some(match name {
            "deriv" | "txt" | "text" => Kind::Deriv,
            "tex" | "latex" => Kind::Tex,
            "md" | "markdown" => Kind::Markdown,
            "ipynb" | "notebook" => Kind::Notebook,
            _ => return None,
        })
    }
}

/// A region of math that was found and not read: where, what, and why.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Unread {
    /// 1-based line (0 for the whole file).
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// Why it was not read, naming the construct.
    pub reason: String,
}

/// One row of math: its characters, each with its (line, column) in the document.
#[derive(Clone, Debug)]
pub struct Row {
    /// The characters.
    pub chars: Vec<char>,
    /// 1-based (line, column) of each character.
    pub pos: Vec<(usize, usize)>,
    /// LaTeX math (else the plain syntax).
    pub latex: bool,
    /// From a display block that may continue a row without `=` (a broken long line).
    pub display: bool,
}

/// What a document holds, in order.
#[derive(Clone, Debug)]
pub enum Item {
    /// The exponent's domain from here on.
    Domain(Domain),
    /// A row of math.
    Row(Row),
    /// The end of a display block or fence: a following row without `=` starts nothing.
    Break,
    /// Inline math in prose stating one value for one name (`Back-substituting $v = a^2 + u^2$`):
    /// not a claim to check, but a substitution a step may rely on.
    Inline(Row),
    /// A display block starts here (for the count of displays found).
    Display((usize, usize)),
    /// A region of math that is not read, with the reason.
    Unread(Unread),
    /// A new section starts at this line (a heading, `\section`, a new block comment in code): a
    /// name stated again after it starts a new case rather than restating the old value.
    Section(usize),
}

/// Character positions of a whole text.
fn positions(text: &[char]) -> Vec<(usize, usize)> {
    let mut out = Vec::with_capacity(text.len());
    let (mut line, mut col) = (1, 1);
    for &c in text {
        out.push((line, col));
        if c == '\n' {
            line += 1;
            col = 1;
        } else {
            col += 1;
        }
    }
    out
}

fn starts(text: &[char], i: usize, pat: &str) -> bool {
    (i..).zip(pat.chars()).all(|(k, p)| text.get(k) == Some(&p))
}

/// A domain comment (`n: real > -1`) or none.
fn domain_comment(body: &str, line: usize, raw_line: &str) -> Option<Result<Domain, FileError>> {
    let t = body.trim();
    if !t.starts_with("n:") && !t.starts_with("n :") {
        return None;
    }
    Some(parse_header(t).map_err(|e| FileError {
        line,
        column: 1,
        message: e.to_string(),
        text: raw_line.chars().take(200).collect(),
    }))
}

/// Whether a plain line goes on to the next: it ends in an operator, or a parenthesis is open.
fn continues(line: &[char]) -> bool {
    let depth: i64 = line
        .iter()
        .map(|c| match c {
            '(' | '[' | '{' => 1,
            ')' | ']' | '}' => -1,
            _ => 0,
        })
        .sum();
    let last = line.iter().rev().find(|c| !c.is_whitespace());
    depth > 0
        || matches!(
            last,
            Some('+' | '-' | '−' | '*' | '/' | '^' | '(' | ',' | '·' | '×')
        )
}

/// A domain comment as an item: the domain, or the reason it cannot be read.
fn domain_item(d: Result<Domain, FileError>) -> Item {
    match d {
        Ok(d) => Item::Domain(d),
        Err(e) => Item::Unread(Unread {
            line: e.line,
            column: e.column,
            reason: e.message,
        }),
    }
}

/// Plain `.deriv` rows (also the inside of a Markdown `deriv` fence): one row a line (a line that
/// ends in an operator or leaves a parenthesis open goes on to the next), `#` to the end of the
/// line a comment, a line `n: …` a domain, a trailing `;` (as code writes it) prose.
fn deriv_rows(
    text: &[char],
    pos: &[(usize, usize)],
    lines: &[&str],
    out: &mut Vec<Item>,
) -> Result<(), FileError> {
    let mut start = 0;
    let mut pending: Option<Row> = None;
    while start < text.len() {
        let end = (start..text.len())
            .find(|&k| text[k] == '\n')
            .unwrap_or(text.len());
        // Code comments' decorations (`//`, `/*`, ` * `, `*/`) are not math: derivations kept in
        // shader comments read as they are written there.
        let mut from = start;
        let first = skip_spaces(text, start);
        if first + 1 < end && text[first] == '/' && text[first + 1] == '*' {
            out.push(Item::Section(pos[first].0));
        }
        loop {
            let mut k = from;
            while k < end && (text[k] == ' ' || text[k] == '\t') {
                k += 1;
            }
            let two: String = text[k..(k + 2).min(end)].iter().collect();
            let skip = match two.as_str() {
                "//" | "/*" | "*/" => 2,
                _ if text.get(k) == Some(&'*') && (k + 1 == end || text[k + 1] == ' ') => 1,
                _ => 0,
            };
            if skip == 0 {
                break;
            }
            let mut j = k + skip;
            while j < end && text[j] == '/' {
                j += 1;
            }
            from = j;
        }
        let mut body_end = (from..end).find(|&k| text[k] == '#').unwrap_or(end);
        if let Some(k) =
            (from..body_end.saturating_sub(1)).find(|&k| text[k] == '*' && text[k + 1] == '/')
        {
            body_end = k;
        }
        while body_end > from && (text[body_end - 1].is_whitespace() || text[body_end - 1] == ';') {
            body_end -= 1;
        }
        let chars = &text[from..body_end];
        let s: String = chars.iter().collect();
        if !s.trim().is_empty() {
            let line = pos[from].0;
            let raw = lines.get(line - 1).copied().unwrap_or("");
            if pending.is_none()
                && let Some(d) = domain_comment(&s, line, raw)
            {
                let indent = s.chars().take_while(|c| c.is_whitespace()).count();
                match d {
                    Ok(d) => out.push(Item::Domain(d)),
                    Err(e) => out.push(Item::Unread(Unread {
                        line,
                        column: indent + 1,
                        reason: e.message,
                    })),
                }
            } else {
                let mut row = pending.take().unwrap_or(Row {
                    chars: Vec::new(),
                    pos: Vec::new(),
                    latex: false,
                    display: false,
                });
                if !row.chars.is_empty() {
                    row.chars.push(' ');
                    row.pos.push(pos[from]);
                }
                row.chars.extend_from_slice(chars);
                row.pos.extend_from_slice(&pos[from..body_end]);
                if continues(&row.chars) {
                    pending = Some(row);
                } else {
                    out.push(Item::Row(row));
                }
            }
        }
        start = end + 1;
    }
    if let Some(row) = pending {
        out.push(Item::Row(row));
    }
    Ok(())
}

/// The index just past a balanced `{…}` group starting at `i` (or `i` if none starts there).
fn skip_group(text: &[char], mut i: usize) -> usize {
    while text.get(i).is_some_and(|c| c.is_whitespace()) {
        i += 1;
    }
    if text.get(i) != Some(&'{') {
        return i;
    }
    let mut depth = 0;
    while i < text.len() {
        match text[i] {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return i + 1;
                }
            }
            _ => {}
        }
        i += 1;
    }
    i
}

/// The name of the environment of a `\begin{…}` or `\end{…}` at `i`, and the index after it.
fn env_name(text: &[char], i: usize, what: &str) -> Option<(String, usize)> {
    if !starts(text, i, what) {
        return None;
    }
    let s = i + what.chars().count();
    let e = (s..text.len()).find(|&k| text[k] == '}')?;
    Some((text[s..e].iter().collect(), e + 1))
}

/// Rows of a block of display math: `\\` ends a row; `\begin{aligned}`, `\end{split}` and the
/// like (with their arguments: `{rcl}` of an array is a column spec, not math), `\intertext{…}`
/// and `%` comments are not math. A block holding an environment outside the language, or one
/// the reader does not know, is not read: its rows are dropped and the reason is given.
fn math_rows(text: &[char], pos: &[(usize, usize)], out: &mut Vec<Item>) {
    use super::latex_commands::{EnvClass, environment};
    let at = pos.first().copied().unwrap_or((0, 0));
    out.push(Item::Display(at));
    let mark = out.len();
    let mut row: Vec<char> = Vec::new();
    let mut rpos: Vec<(usize, usize)> = Vec::new();
    let flush = |row: &mut Vec<char>, rpos: &mut Vec<(usize, usize)>, out: &mut Vec<Item>| {
        if row.iter().any(|c| !c.is_whitespace()) {
            out.push(Item::Row(Row {
                chars: std::mem::take(row),
                pos: std::mem::take(rpos),
                latex: true,
                display: true,
            }));
        } else {
            row.clear();
            rpos.clear();
        }
    };
    let mut i = 0;
    while i < text.len() {
        if starts(text, i, "\\\\") {
            flush(&mut row, &mut rpos, out);
            i += 2;
            // \\[2pt] and \\*: spacing, not math.
            if text.get(i) == Some(&'*') {
                i += 1;
            }
            if text.get(i) == Some(&'[') {
                while i < text.len() && text[i] != ']' {
                    i += 1;
                }
                i += 1;
            }
            continue;
        }
        if let Some((name, after)) = env_name(text, i, "\\begin{") {
            match environment(&name) {
                Some(e) if e.class == EnvClass::Outside => {
                    out.truncate(mark);
                    out.push(Item::Unread(Unread {
                        line: pos[i].0,
                        column: pos[i].1,
                        reason: format!("\\begin{{{name}}}: {}", e.why),
                    }));
                    out.push(Item::Break);
                    return;
                }
                Some(e) => {
                    let mut j = after;
                    let mut k = j;
                    while text.get(k).is_some_and(|c| c.is_whitespace()) {
                        k += 1;
                    }
                    if e.optional && text.get(k) == Some(&'[') {
                        j = (k..text.len())
                            .find(|&x| text[x] == ']')
                            .map_or(k, |x| x + 1);
                    }
                    for _ in 0..e.groups {
                        j = skip_group(text, j);
                    }
                    i = j;
                    continue;
                }
                None => {
                    out.truncate(mark);
                    out.push(Item::Unread(Unread {
                        line: pos[i].0,
                        column: pos[i].1,
                        reason: format!(
                            "\\begin{{{name}}}: an environment the reader does not know (display math is read in equation, align, aligned, gathered, multline, array and the other amsmath environments)"
                        ),
                    }));
                    out.push(Item::Break);
                    return;
                }
            }
        }
        if let Some((_, after)) = env_name(text, i, "\\end{") {
            i = after;
            // `\end{array}\right.`: the closing half of a brace around the rows, as below.
            if let Some(k) = sized_delimiter(text, after, "\\right") {
                i = k;
            }
            continue;
        }
        // `\left\{ \begin{array}`: a brace that groups the rows (the cases idiom), spanning row
        // breaks, so no row holds both halves; it groups statements, not an expression.
        if let Some(k) = sized_delimiter(text, i, "\\left")
            && env_name(text, skip_spaces(text, k), "\\begin{").is_some()
        {
            i = k;
            continue;
        }
        if starts(text, i, "\\intertext{") || starts(text, i, "\\shortintertext{") {
            flush(&mut row, &mut rpos, out);
            let s = (i..text.len()).find(|&k| text[k] == '{').unwrap_or(i);
            i = skip_group(text, s);
            continue;
        }
        if text[i] == '%' && (i == 0 || text[i - 1] != '\\') {
            while i < text.len() && text[i] != '\n' {
                i += 1;
            }
            continue;
        }
        row.push(if text[i] == '\n' { ' ' } else { text[i] });
        rpos.push(pos[i]);
        i += 1;
    }
    flush(&mut row, &mut rpos, out);
    out.push(Item::Break);
}

/// The index after spaces from `i`.
fn skip_spaces(text: &[char], mut i: usize) -> usize {
    while text.get(i).is_some_and(|c| c.is_whitespace()) {
        i += 1;
    }
    i
}

/// After spaces from `i`, `\left` or `\right` (as `which` names) with its delimiter: the index
/// after the delimiter.
fn sized_delimiter(text: &[char], i: usize, which: &str) -> Option<usize> {
    let i = skip_spaces(text, i);
    if !starts(text, i, which)
        || text
            .get(i + which.len())
            .is_some_and(|c| c.is_ascii_alphabetic())
    {
        return None;
    }
    let d = skip_spaces(text, i + which.len());
    match text.get(d)? {
        '\\' if text
            .get(d + 1)
            .is_some_and(|c| matches!(c, '{' | '}' | '|')) =>
        {
            Some(d + 2)
        }
        '\\' => {
            let mut e = d + 1;
            while text.get(e).is_some_and(|c| c.is_ascii_alphabetic()) {
                e += 1;
            }
            let name: String = text[d + 1..e].iter().collect();
            matches!(
                name.as_str(),
                "lbrace" | "rbrace" | "vert" | "lvert" | "rvert"
            )
            .then_some(e)
        }
        '.' | '(' | ')' | '[' | ']' | '|' => Some(d + 1),
        _ => None,
    }
}

/// Whether an environment is display math of its own.
fn is_display_env(name: &str) -> bool {
    use super::latex_commands::{EnvClass, environment};
    environment(name).is_some_and(|e| e.class == EnvClass::Display)
}

/// Environments whose inside is not LaTeX to read (code, comments).
const VERBATIM_ENVS: [&str; 6] = [
    "verbatim",
    "verbatim*",
    "lstlisting",
    "minted",
    "comment",
    "Verbatim",
];

/// The rows of display math in a LaTeX document, with the domains set by `% n: …` comments.
fn tex_items(
    text: &[char],
    pos: &[(usize, usize)],
    lines: &[&str],
    out: &mut Vec<Item>,
) -> Result<(), FileError> {
    let mut i = 0;
    while i < text.len() {
        let c = text[i];
        if c == '%' && (i == 0 || text[i - 1] != '\\') {
            let end = (i..text.len())
                .find(|&k| text[k] == '\n')
                .unwrap_or(text.len());
            let body: String = text[i + 1..end].iter().collect();
            let line = pos[i].0;
            if let Some(d) = domain_comment(&body, line, lines.get(line - 1).copied().unwrap_or(""))
            {
                out.push(domain_item(d));
            }
            i = end;
            continue;
        }
        if c == '\\'
            && [
                "chapter",
                "section",
                "subsection",
                "subsubsection",
                "paragraph",
            ]
            .iter()
            .any(|s| {
                starts(text, i + 1, s) && matches!(text.get(i + 1 + s.len()), Some('{' | '*' | '['))
            })
        {
            out.push(Item::Section(pos[i].0));
        }
        if let Some((name, after)) = env_name(text, i, "\\begin{")
            && VERBATIM_ENVS.contains(&name.as_str())
        {
            let close = format!("\\end{{{name}}}");
            i = (after..text.len())
                .find(|&k| starts(text, k, &close))
                .map_or(text.len(), |k| k + close.chars().count());
            continue;
        }
        if starts(text, i, "\\verb") && !text.get(i + 5).is_some_and(|c| c.is_alphabetic()) {
            // \verb|…|: code, to the next delimiter.
            let d = text.get(i + 5).copied().unwrap_or(' ');
            i = (i + 6..text.len())
                .find(|&k| text[k] == d)
                .map_or(text.len(), |k| k + 1);
            continue;
        }
        if starts(text, i, "\\(") {
            // Inline math is prose.
            i = (i + 2..text.len())
                .find(|&k| starts(text, k, "\\)"))
                .map_or(text.len(), |k| k + 2);
            continue;
        }
        if text[i] == '$' && !starts(text, i, "$$") && (i == 0 || text[i - 1] != '\\') {
            i = (i + 1..text.len())
                .find(|&k| text[k] == '$' && text[k - 1] != '\\')
                .map_or(text.len(), |k| k + 1);
            continue;
        }
        let open: Option<(usize, String)> = if starts(text, i, "\\[") {
            Some((2, "\\]".into()))
        } else if starts(text, i, "$$") {
            Some((2, "$$".into()))
        } else if let Some((name, after)) = env_name(text, i, "\\begin{") {
            is_display_env(&name).then(|| (after - i, format!("\\end{{{name}}}")))
        } else {
            None
        };
        if let Some((skip, close)) = open {
            let start = i + skip;
            let end = (start..text.len())
                .find(|&k| starts(text, k, &close))
                .unwrap_or(text.len());
            // alignat and IEEEeqnarray take arguments (columns), dmath an optional one.
            let mut s = start;
            if let Some(e) = close
                .strip_prefix("\\end{")
                .and_then(|n| n.strip_suffix('}'))
                .and_then(super::latex_commands::environment)
            {
                let mut k = s;
                while text.get(k).is_some_and(|c| c.is_whitespace()) {
                    k += 1;
                }
                if e.optional && text.get(k) == Some(&'[') {
                    s = (k..end).find(|&x| text[x] == ']').map_or(k, |x| x + 1);
                }
                for _ in 0..e.groups {
                    s = skip_group(text, s);
                }
            }
            let s = s.min(end);
            math_rows(&text[s..end], &pos[s..end], out);
            i = end + close.chars().count();
            continue;
        }
        i += 1;
    }
    Ok(())
}

/// Fence info strings that name math: GitHub and GitLab render ```` ```math ```` as display math,
/// and blog engines with a math renderer take ```` ```latex ```` and ```` ```tex ```` fences too.
const MATH_FENCES: [&str; 5] = ["math", "katex", "mathjax", "latex", "tex"];

/// The text with blockquote markers (`>` at a line's start, after up to three spaces, repeated)
/// blanked to spaces, so that math in quotes reads as math and every column stays where it was.
fn unquote(text: &[char]) -> Vec<char> {
    let mut out = text.to_vec();
    let mut i = 0;
    while i < out.len() {
        let mut k = i;
        loop {
            let mut j = k;
            while j < out.len() && out[j] == ' ' && j - k < 3 {
                j += 1;
            }
            if out.get(j) == Some(&'>') {
                out[j] = ' ';
                k = j + 1;
            } else {
                break;
            }
        }
        i = (i..out.len())
            .find(|&x| out[x] == '\n')
            .map_or(out.len(), |x| x + 1);
    }
    out
}

/// The display blocks, fences and domain comments of a Markdown document (see the module
/// docs); inline code, inline math and other fences are prose.
fn markdown_items(
    text: &[char],
    pos: &[(usize, usize)],
    lines: &[&str],
    out: &mut Vec<Item>,
) -> Result<(), FileError> {
    let text = &unquote(text)[..];
    let mut i = 0;
    let mut at_line_start = true;
    while i < text.len() {
        let c = text[i];
        if at_line_start {
            // An ATX heading (`## Sampling`) opens a section, unless the line is math itself.
            let h = skip_spaces(text, i);
            let hashes = (h..text.len()).take_while(|&k| text[k] == '#').count();
            if (1..=6).contains(&hashes)
                && h - i <= 3
                && text
                    .get(h + hashes)
                    .is_some_and(|c| *c == ' ' || *c == '\t')
            {
                let eol = (h..text.len())
                    .find(|&k| text[k] == '\n')
                    .unwrap_or(text.len());
                let heading: String = text[h..eol].iter().collect();
                if !heading.contains('$') && !heading.contains("\\[") {
                    out.push(Item::Section(pos[h].0));
                }
            }
            // A fence: ``` or ~~~ after up to three spaces (or a list item's indentation).
            let mut k = i;
            while k < text.len() && text[k] == ' ' && k - i < 8 {
                k += 1;
            }
            if starts(text, k, "```") || starts(text, k, "~~~") {
                let fence = text[k];
                let mut f = k;
                while f < text.len() && text[f] == fence {
                    f += 1;
                }
                let ticks = f - k;
                let eol = (f..text.len())
                    .find(|&x| text[x] == '\n')
                    .unwrap_or(text.len());
                let info: String = text[f..eol].iter().collect();
                let body_start = (eol + 1).min(text.len());
                // The closing fence: a line of at least as many fence characters.
                let mut close = text.len();
                let mut after = text.len();
                let mut l = body_start;
                while l < text.len() {
                    let le = (l..text.len())
                        .find(|&x| text[x] == '\n')
                        .unwrap_or(text.len());
                    let line: String = text[l..le].iter().collect();
                    let t = line.trim();
                    if t.len() >= ticks && t.chars().all(|x| x == fence) {
                        close = l;
                        after = le;
                        break;
                    }
                    l = le + 1;
                }
                let lang = info
                    .trim()
                    .trim_start_matches('{')
                    .split(|c: char| c.is_whitespace() || c == '}' || c == ',')
                    .next()
                    .unwrap_or("")
                    .to_ascii_lowercase();
                if lang == "deriv" {
                    out.push(Item::Display(pos[body_start.min(pos.len() - 1)]));
                    deriv_rows(
                        &text[body_start..close],
                        &pos[body_start..close],
                        lines,
                        out,
                    )?;
                    out.push(Item::Break);
                } else if MATH_FENCES.contains(&lang.as_str()) {
                    math_rows(&text[body_start..close], &pos[body_start..close], out);
                }
                i = after;
                continue;
            }
        }
        if starts(text, i, "<!--") {
            // The comment closes after its opening: `<!--->` is not closed by its own dashes.
            let end = (i + 4..text.len())
                .find(|&k| starts(text, k, "-->"))
                .unwrap_or(text.len());
            let body: String = text[i + 4..end].iter().collect();
            let line = pos[i].0;
            if let Some(d) = domain_comment(&body, line, lines.get(line - 1).copied().unwrap_or(""))
            {
                out.push(domain_item(d));
            }
            i = (end + 3).min(text.len());
            continue;
        }
        if starts(text, i, "<math") {
            let end = (i..text.len())
                .find(|&k| starts(text, k, "</math>"))
                .map_or(text.len(), |k| k + 7);
            out.push(Item::Display(pos[i]));
            out.push(Item::Unread(Unread {
                line: pos[i].0,
                column: pos[i].1,
                reason: "MathML markup (<math>) is not read: write the math in LaTeX".into(),
            }));
            i = end;
            continue;
        }
        if c == '`' {
            // Inline code: skip to the matching backtick run.
            let mut k = i;
            while k < text.len() && text[k] == '`' {
                k += 1;
            }
            let n = k - i;
            let mut j = k;
            let mut found = None;
            while j < text.len() {
                if text[j] == '`' {
                    let mut m = j;
                    while m < text.len() && text[m] == '`' {
                        m += 1;
                    }
                    if m - j == n {
                        found = Some(m);
                        break;
                    }
                    j = m;
                } else {
                    j += 1;
                }
            }
            if let Some(m) = found {
                at_line_start = false;
                i = m;
                continue;
            }
        }
        // Display math: $$ … $$, \[ … \], escaped \\[ … \\], and environments written directly.
        let open: Option<(usize, String)> = if starts(text, i, "$$") {
            Some((2, "$$".into()))
        } else if starts(text, i, "\\\\[") {
            Some((3, "\\\\]".into()))
        } else if starts(text, i, "\\[") {
            Some((2, "\\]".into()))
        } else if let Some((name, after)) = env_name(text, i, "\\begin{") {
            is_display_env(&name).then(|| (after - i, format!("\\end{{{name}}}")))
        } else {
            None
        };
        if let Some((skip, close)) = open {
            let start = i + skip;
            let end = (start..text.len())
                .find(|&k| starts(text, k, &close))
                .unwrap_or(text.len());
            if close == "\\\\]" {
                // Escaped delimiters mean the Markdown engine unescapes the math: `\\;` is `\;`.
                let (t, p) = markdown_unescape(&text[start..end], &pos[start..end]);
                math_rows(&t, &p, out);
            } else {
                math_rows(&text[start..end], &pos[start..end], out);
            }
            i = (end + close.chars().count()).min(text.len());
            at_line_start = false;
            continue;
        }
        // Inline math is prose — unless it is typeset as display (`$\displaystyle …$`) or states
        // an integral equal to something, a derivation step written in a sentence.
        if c == '$' && (i == 0 || text[i - 1] != '\\') {
            let close = (i + 1..text.len()).find(|&k| {
                text[k] == '$' && text[k - 1] != '\\'
                    || text[k] == '\n' && text.get(k + 1) == Some(&'\n')
            });
            let end = close.unwrap_or(text.len());
            let inner: String = text[i + 1..end].iter().collect();
            let t = inner.trim_start();
            if close.is_some_and(|k| text[k] == '$')
                && (t.starts_with("\\displaystyle")
                    || (inner.contains("\\int") && inner.contains('=')))
            {
                math_rows(&text[i + 1..end], &pos[i + 1..end], out);
            } else if close.is_some_and(|k| text[k] == '$') && inner.matches('=').count() == 1 {
                out.push(Item::Inline(Row {
                    chars: text[i + 1..end].to_vec(),
                    pos: pos[i + 1..end].to_vec(),
                    latex: true,
                    display: false,
                }));
            }
            i = (end + 1).min(text.len());
            at_line_start = false;
            continue;
        }
        if starts(text, i, "\\(") || starts(text, i, "\\\\(") {
            let close = if starts(text, i, "\\\\(") {
                "\\\\)"
            } else {
                "\\)"
            };
            i = (i + 2..text.len())
                .find(|&k| starts(text, k, close))
                .map_or(text.len(), |k| k + close.len());
            at_line_start = false;
            continue;
        }
        at_line_start = c == '\n';
        i += 1;
    }
    Ok(())
}

/// Markdown's backslash escapes undone, positions kept: a backslash before ASCII punctuation
/// stands for that character.
fn markdown_unescape(text: &[char], pos: &[(usize, usize)]) -> (Vec<char>, Vec<(usize, usize)>) {
    let (mut t, mut p) = (
        Vec::with_capacity(text.len()),
        Vec::with_capacity(text.len()),
    );
    let mut i = 0;
    while i < text.len() {
        if text[i] == '\\' && text.get(i + 1).is_some_and(|c| c.is_ascii_punctuation()) {
            t.push(text[i + 1]);
            p.push(pos[i]);
            i += 2;
            continue;
        }
        t.push(text[i]);
        p.push(pos[i]);
        i += 1;
    }
    (t, p)
}

/// A notebook's Markdown cells as one Markdown text, with the line and column in the notebook
/// file of each of its lines (each source line of a cell is found where the JSON holds it).
fn notebook_markdown(text: &str) -> Result<(String, Vec<(usize, usize)>), FileError> {
    let whole = |message: String| FileError {
        line: 0,
        column: 0,
        message,
        text: String::new(),
    };
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| whole(format!("not a Jupyter notebook: {e}")))?;
    let cells = v
        .get("cells")
        .and_then(|c| c.as_array())
        .ok_or_else(|| whole("not a Jupyter notebook: no \"cells\" array".into()))?;
    let mut md = String::new();
    let mut map = Vec::new();
    let mut cursor = 0;
    for cell in cells {
        if cell.get("cell_type").and_then(|t| t.as_str()) != Some("markdown") {
            continue;
        }
        let source: Vec<String> = match cell.get("source") {
            Some(serde_json::Value::String(s)) => {
                s.split_inclusive('\n').map(String::from).collect()
            }
            Some(serde_json::Value::Array(a)) => a
                .iter()
                .filter_map(|x| x.as_str())
                .flat_map(|s| {
                    s.split_inclusive('\n')
                        .map(String::from)
                        .collect::<Vec<_>>()
                })
                .collect(),
            _ => Vec::new(),
        };
        for l in source {
            let body = l.strip_suffix('\n').unwrap_or(&l);
            let enc = serde_json::to_string(body).unwrap_or_default();
            let needle = &enc[..enc.len().saturating_sub(1)];
            let place = text[cursor..].find(needle).map(|k| cursor + k);
            let (line, col) = match place {
                Some(k) => {
                    cursor = k + needle.len();
                    let line = text[..k].matches('\n').count() + 1;
                    let col = text[..k]
                        .rsplit('\n')
                        .next()
                        .map_or(0, |x| x.chars().count());
                    (line, col + 1)
                }
                None => (0, 0),
            };
            map.push((line, col));
            md.push_str(body);
            md.push('\n');
        }
        map.push((0, 0));
        md.push('\n');
    }
    Ok((md, map))
}

/// Forum markup's math tags: `[tex]` (and `[math]`, `[latex]`) set display math, `[itex]` inline.
const BBCODE_TAGS: [(&str, bool); 4] = [
    ("tex", true),
    ("math", true),
    ("latex", true),
    ("itex", false),
];

/// The forum math tag opening at `i`: its name's length in characters and whether it is display.
fn bbcode_tag(text: &[char], i: usize) -> Option<(&'static str, bool)> {
    if text.get(i) != Some(&'[') {
        return None;
    }
    BBCODE_TAGS.iter().copied().find(|(name, _)| {
        let want = format!("{name}]");
        want.chars().enumerate().all(|(k, c)| {
            text.get(i + 1 + k)
                .is_some_and(|t| t.to_ascii_lowercase() == c)
        })
    })
}

/// Whether a plain text is a forum post: it holds a math tag of forum markup (BBCode), so
/// what lies outside the tags is prose, not rows.
fn has_bbcode(text: &[char]) -> bool {
    (0..text.len()).any(|i| {
        bbcode_tag(text, i).is_some_and(|(name, _)| {
            let close: Vec<char> = format!("[/{name}]").chars().collect();
            text[i..].windows(close.len()).any(|w| {
                w.iter()
                    .zip(&close)
                    .all(|(a, b)| a.to_ascii_lowercase() == *b)
            })
        })
    })
}

/// A forum post (BBCode, as Physics Forums and phpBB write math): each `[tex]…[/tex]` is a display
/// block, each `[itex]…[/itex]` inline math stating at most a substitution; the rest is prose.
fn bbcode_items(text: &[char], pos: &[(usize, usize)], out: &mut Vec<Item>) {
    let mut i = 0;
    while i < text.len() {
        let Some((name, display)) = bbcode_tag(text, i) else {
            i += 1;
            continue;
        };
        let start = i + name.len() + 2;
        let close: Vec<char> = format!("[/{name}]").chars().collect();
        let end = (start..text.len())
            .find(|&k| {
                text[k..].len() >= close.len()
                    && text[k..k + close.len()]
                        .iter()
                        .zip(&close)
                        .all(|(a, b)| a.to_ascii_lowercase() == *b)
            })
            .unwrap_or(text.len());
        let inner: String = text[start..end].iter().collect();
        if display {
            math_rows(&text[start..end], &pos[start..end], out);
        } else if inner.matches('=').count() == 1 {
            out.push(Item::Inline(Row {
                chars: text[start..end].to_vec(),
                pos: pos[start..end].to_vec(),
                latex: true,
                display: false,
            }));
        }
        i = (end + close.len()).min(text.len());
    }
}

/// The items of a document of the given kind.
///
/// # Errors
/// [`FileError`] for a malformed domain line or comment.
pub fn items(text: &str, kind: Kind) -> Result<Vec<Item>, FileError> {
    if kind == Kind::Notebook {
        let (md, map) = notebook_markdown(text)?;
        let mut out = items(&md, Kind::Markdown)?;
        // Positions in the joined Markdown, moved to where the notebook file holds each line.
        let place = |(l, c): (usize, usize)| match map.get(l.wrapping_sub(1)) {
            Some(&(fl, fc)) if fl > 0 => (fl, fc + c),
            _ => (l, c),
        };
        for it in &mut out {
            match it {
                Item::Row(r) | Item::Inline(r) => r.pos.iter_mut().for_each(|p| *p = place(*p)),
                Item::Display(p) => *p = place(*p),
                Item::Unread(u) => (u.line, u.column) = place((u.line, u.column)),
                Item::Section(l) => *l = place((*l, 1)).0,
                Item::Domain(_) | Item::Break => {}
            }
        }
        return Ok(out);
    }
    let chars: Vec<char> = text.chars().collect();
    let pos = positions(&chars);
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    match kind {
        Kind::Deriv if has_bbcode(&chars) => bbcode_items(&chars, &pos, &mut out),
        Kind::Deriv => {
            out.push(Item::Display((1, 1)));
            deriv_rows(&chars, &pos, &lines, &mut out)?
        }
        Kind::Tex => tex_items(&chars, &pos, &lines, &mut out)?,
        Kind::Markdown | Kind::Notebook => markdown_items(&chars, &pos, &lines, &mut out)?,
    }
    Ok(out)
}
