//! The generated derivation is set as compactly as a hand-typeset one: the body of
//! `derive blinn-phong-brdf --format latex` (lead, display, details and certificate) is at most
//! 1.25 times the height of the same derivation typeset by hand in amsmath
//! (`tests/data/hand/blinn-phong-brdf.tex`, written independently of the typesetter). Both bodies
//! are measured the same way: set in a `\vbox` at the text width of an article page, display
//! skips included, and the box's height read from TeX's log. Skipped, and saying so, where
//! pdflatex is not installed.

mod common;

use std::process::Command;

/// The text between the section heading's line and `\end{document}`.
fn body(tex: &str) -> String {
    let start = tex.find("\\section").expect("a section");
    let start = start + tex[start..].find('\n').unwrap() + 1;
    let end = tex.rfind("\\end{document}").unwrap();
    tex[start..end].to_string()
}

/// The height in points of `body` set at the article's text width.
fn height(body: &str, dir: &std::path::Path, name: &str) -> f64 {
    let doc = format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath,amssymb}}\n\\begin{{document}}\n\
         \\setbox0=\\vbox{{\\hsize=\\textwidth\\noindent\n{body}\n}}\n\
         \\typeout{{HEIGHT=\\the\\dimexpr\\ht0+\\dp0\\relax}}\n\\end{{document}}\n"
    );
    std::fs::write(dir.join(format!("{name}.tex")), doc).unwrap();
    let o = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error"])
        .arg(format!("{name}.tex"))
        .current_dir(dir)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(o.status.success(), "{name}: {log}");
    let h = log
        .split("HEIGHT=")
        .nth(1)
        .and_then(|r| r.split("pt").next())
        .unwrap_or_else(|| panic!("{name}: no height in {log}"));
    h.parse().unwrap()
}

#[test]
fn the_generated_derivation_is_at_most_a_quarter_taller_than_the_hand_typeset_one() {
    if !common::have_pdflatex() {
        return;
    }
    let hand = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/hand/blinn-phong-brdf.tex"
    ))
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args(["derive", "blinn-phong-brdf", "--format", "latex"])
        .output()
        .unwrap();
    assert!(o.status.success());
    let generated = String::from_utf8(o.stdout).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let h = height(&body(&hand), dir.path(), "hand");
    let g = height(&body(&generated), dir.path(), "generated");
    eprintln!("hand {h:.1} pt, generated {g:.1} pt, ratio {:.3}", g / h);
    assert!(h > 200.0, "the hand derivation measured {h} pt");
    assert!(g <= 1.25 * h, "generated {g:.1} pt against hand {h:.1} pt");
}
