//! Helpers shared by the tests of `check` on documents: the verdict of every line, and the
//! first line that is rejected.

#![allow(dead_code)] // each test crate uses its own subset

use brdfnorm::derivation::document::Kind;
use brdfnorm::derivation::file::parse_document;
use brdfnorm::derivation::user::{Options, Verdict, check_file_with};

/// Every line's verdict, with the exponents −8..=64, 30 digits and a fixed seed.
pub fn check_kind(src: &str, kind: Kind) -> Vec<(usize, Verdict)> {
    let f = parse_document(src.as_bytes(), kind, None)
        .unwrap_or_else(|e| panic!("does not parse: {e}\n{src}"));
    let mut opt = Options::new((-8, 64), 30);
    opt.seed = 42;
    check_file_with("t", &f, &opt)
        .lines
        .into_iter()
        .map(|l| (l.line, l.verdict))
        .collect()
}

/// The first line whose verdict is not a pass (a definition, a step that holds, an equation
/// solved later) is `line`, and it is false with a witness.
pub fn first_false_at(src: &str, kind: Kind, line: usize) {
    let r = check_kind(src, kind);
    let (at, v) = r
        .iter()
        .find(|(_, v)| !v.holds() && !matches!(v, Verdict::Equation { .. }))
        .unwrap_or_else(|| panic!("nothing rejected\n{src}"));
    assert_eq!(*at, line, "{r:?}\n{src}");
    assert!(
        matches!(
            v,
            Verdict::False {
                witness: Some(_),
                ..
            }
        ),
        "line {line}: {v:?}\n{src}"
    );
}

/// Whether pdflatex runs here; a test that needs it says so and passes when it does not
/// (`scripts/compile-latex.sh` installs it as root).
pub fn have_pdflatex() -> bool {
    let have = std::process::Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !have {
        eprintln!("skipped: pdflatex is not installed (scripts/compile-latex.sh installs it)");
    }
    have
}
