//! The LaTeX the tool writes compiles: scripts/compile-latex.sh runs pdflatex on the site's
//! brdfnorm.tex and on `derive --format latex` for every lobe, and fails on any error or any
//! overfull box wider than 10 pt. Skipped, and saying so, where pdflatex is not installed.

mod common;

use std::process::Command;

#[test]
fn the_latex_outputs_compile_without_overfull_boxes() {
    if !common::have_pdflatex() {
        return;
    }
    let o = Command::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scripts/compile-latex.sh"
    ))
    .env("BRDFNORM_BIN", env!("CARGO_BIN_EXE_brdfnorm"))
    .output()
    .unwrap();
    let out = String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{out}");
    assert_eq!(out.matches(".pdf (").count(), 5, "{out}");
}
