//! Metamorphic tests of the LaTeX reader: presentation never changes a verdict. Every LaTeX and
//! Markdown derivation of the corpus (`tests/corpus/`, true ones and ones with a planted mistake)
//! is rewritten the way other authors typeset the same rows — thin spaces, `\displaystyle`,
//! `\nonumber`, `\label{…}`, an annotation `\quad\text{…}`, trailing punctuation — or says the
//! same math another way — θ renamed ψ, a power `2^{x}` written `e^{x\ln 2}` or
//! `\exp(x\ln 2)` — and each rewrite must keep the file's verdict: whether it holds, and the
//! line of its first failure.

use std::path::Path;

use brdfnorm::derivation::document::Kind;
use brdfnorm::derivation::file::parse_document;
use brdfnorm::derivation::user::{Options, check_file_with};

/// (holds, line of the first failure, anything not read).
fn verdict(text: &str, kind: Kind) -> (bool, Option<usize>, usize) {
    let f = parse_document(text.as_bytes(), kind, None).unwrap();
    let r = check_file_with("t", &f, &Options::new((-2, 12), 20));
    let first = r.first_failure.map(|k| r.lines[k].line);
    (r.holds, first, r.unread.len())
}

/// A rewrite of a document's text.
type Rewrite = fn(&str) -> String;

/// Each rewrite acts on the rows of aligned displays (`&= …`), line by line, so that line
/// numbers stay where they were.
fn rewrites() -> Vec<(&'static str, Rewrite)> {
    fn rows(text: &str, f: &dyn Fn(&str) -> String) -> String {
        text.lines()
            .map(|l| {
                if l.trim_start().starts_with("&=") {
                    f(l)
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
            + "\n"
    }
    fn before_break(l: &str, insert: &str) -> String {
        match l.rfind("\\\\") {
            Some(k) => format!("{}{insert} {}", &l[..k], &l[k..]),
            None => format!("{l}{insert}"),
        }
    }
    vec![
        ("thin space after =", |t| {
            rows(t, &|l| l.replacen("&=", "&=\\,", 1))
        }),
        ("\\displaystyle", |t| {
            rows(t, &|l| l.replacen("&=", "&= \\displaystyle", 1))
        }),
        ("\\nonumber", |t| {
            rows(t, &|l| before_break(l, " \\nonumber"))
        }),
        ("\\label", |t| {
            rows(t, &|l| before_break(l, " \\label{eq:step}"))
        }),
        ("annotation", |t| {
            rows(t, &|l| before_break(l, " \\quad\\text{by the rule above}"))
        }),
        ("trailing comma", |t| rows(t, &|l| before_break(l, ","))),
        ("\\medspace and \\thinspace", |t| {
            rows(t, &|l| l.replacen("&=", "&=\\medspace\\thinspace", 1))
        }),
        // θ renamed ψ everywhere; not where a hemisphere integral ∫_Ω … dω names θ itself.
        ("θ renamed ψ", |t| {
            if ["\\Omega", "\\omega", "Ω", "ω", "\\mathcal{H}"]
                .iter()
                .any(|h| t.contains(h))
            {
                t.to_string()
            } else {
                t.replace("\\vartheta", "\\psi")
                    .replace("\\theta", "\\psi")
                    .replace('θ', "ψ")
            }
        }),
        ("2^{x} as e^{x ln 2}", |t| {
            powers_of_two(t, |x| format!("e^{{({x})\\ln 2}}"))
        }),
        ("2^{x} as \\exp(x ln 2)", |t| {
            powers_of_two(t, |x| format!("\\exp\\left(({x})\\ln 2\\right)"))
        }),
    ]
}

/// `2^{x}` (x without braces) written as `exp` says: the reader must know e and \exp.
fn powers_of_two(t: &str, as_exp: fn(&str) -> String) -> String {
    let mut out = String::new();
    let mut rest = t;
    while let Some(k) = rest.find("2^{") {
        let after = &rest[k + 3..];
        match after.find(['{', '}']) {
            Some(j)
                if after.as_bytes()[j] == b'}'
                    && !rest[..k].ends_with(|c: char| c.is_ascii_digit() || c == '.') =>
            {
                out.push_str(&rest[..k]);
                out.push_str(&as_exp(&after[..j]));
                rest = &after[j + 1..];
            }
            _ => {
                out.push_str(&rest[..k + 3]);
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

#[test]
fn presentation_never_changes_a_verdict() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .filter(|p| {
            matches!(
                p.extension().and_then(|e| e.to_str()),
                Some("tex") | Some("md")
            )
        })
        .collect();
    files.sort();
    let mut tried = 0;
    let mut false_ones = 0;
    let mut problems = Vec::new();
    let mut changed: std::collections::BTreeMap<&str, usize> = Default::default();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        if !text.lines().any(|l| l.trim_start().starts_with("&=")) {
            continue;
        }
        let kind = Kind::of_path(&f.display().to_string());
        let want = verdict(&text, kind);
        if !want.0 {
            false_ones += 1;
        }
        for (name, rewrite) in rewrites() {
            tried += 1;
            let rewritten = rewrite(&text);
            if rewritten != text {
                *changed.entry(name).or_insert(0) += 1;
            }
            let got = verdict(&rewritten, kind);
            if got != want {
                problems.push(format!(
                    "{}: {name}: verdict {want:?} became {got:?}",
                    f.file_name().unwrap().to_string_lossy()
                ));
            }
        }
    }
    assert!(tried >= 100, "only {tried} rewrites tried");
    assert!(false_ones >= 5, "only {false_ones} files with a mistake");
    // Every rewrite must have had something to act on.
    for (name, _) in rewrites() {
        let n = changed.get(name).copied().unwrap_or(0);
        assert!(n >= 3, "{name} changed only {n} files");
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
