//! The real-document corpus (`tests/corpus/real/`): derivations transcribed verbatim from public
//! documents by a hand other than the reader's, each with its source and a verdict that
//! `scripts/real-corpus-mpmath.py` checks independently with mpmath. The checker runs with
//! `--skip-unreadable` (what it cannot read is listed, and the chains it can read are judged).
//!
//! Every file must be read without a crash, a hang or exit 2, and its JSON must parse. The files
//! the checker already gets right — exit status and first failing line equal to the declared
//! ones — are listed in `GETS_ITS_VERDICT`: a change that loses one of them fails here. The
//! others are printed with what the checker said, as the work still to do.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Files whose declared verdict the checker gives today (a ratchet: add, never remove).
const GETS_ITS_VERDICT: &[&str] = &[
    "cgse-cosine-weighted-cone.md",
    "flinhong-solid-angle.md",
    "games101-notes-solid-angle.md",
    "hanetakachou-lpv-zonal-harmonics.md",
    "hanetakachou-ltc-vector-form-factor.md",
    "pastel-lambertian-brdf-comment.deriv",
    "patricklbell-lambertian-annex-escaped.md",
    "patricklbell-lambertian-annex.md",
    "phaustin-flux-from-radiance.md",
    "phaustin-flux-schwartzchild.md",
    "physicsforums-hemisphere-exponent.txt",
    "rtroyl-v4-one-dimensional-mc.md",
    "rtroyl-v4-pdf-normalization.md",
    "rtroyl-v4-random-directions.md",
    "sakibsaikia-lambertian-brdf-draft.md",
    "scratchapixel-diffuse-lambertian.md",
    "scratchapixel-gi-uniform-hemisphere.md",
    "scratchapixel-perlin-sphere-sampling.md",
    "sibaku-beckmann-distribution.md",
    "sibaku-ggx-distribution.md",
    "sibaku-power-cosine-sector.md",
    "sibaku-uniform-hemisphere.md",
    "tokoik-cosine-lobe-sampling.md",
    "tomasi-01a-flux.md",
    "tomasi-10a-phong-distribution.md",
    "tomasi-10a-uniform-hemisphere.md",
];

/// The declared exit status and first failing line: `expect:` in the header comment, or a
/// notebook's `metadata.brdfnorm.expect`.
fn expectation(path: &Path) -> (i32, Option<usize>) {
    let text = std::fs::read_to_string(path).unwrap();
    let spec = if path.extension().is_some_and(|e| e == "ipynb") {
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["metadata"]["brdfnorm"]["expect"]
            .as_str()
            .unwrap_or_else(|| panic!("{}: no metadata.brdfnorm.expect", path.display()))
            .to_string()
    } else {
        let line = text
            .lines()
            .find(|l| l.contains("expect:"))
            .unwrap_or_else(|| panic!("{}: no 'expect:' line", path.display()));
        line.split("expect:").nth(1).unwrap().to_string()
    };
    let words: Vec<&str> = spec.split_whitespace().collect();
    match words.as_slice() {
        ["exit", "0", ..] => (0, None),
        ["exit", "1", "line", l, ..] => (1, Some(l.parse().unwrap())),
        other => panic!("{}: unreadable expectation {other:?}", path.display()),
    }
}

fn check(file: &Path, json: bool) -> (i32, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_brdfnorm"));
    cmd.arg("check")
        .arg(file)
        .args(["--seed", "20261218", "--skip-unreadable"]);
    if json {
        cmd.arg("--json");
    }
    let o = cmd.output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr),
    )
}

fn first_error_line(out: &str, file: &Path) -> Option<usize> {
    let name = file.display().to_string();
    out.lines().find(|l| l.contains(": error: ")).and_then(|l| {
        l.strip_prefix(&name)?
            .strip_prefix(':')?
            .split(':')
            .next()?
            .parse()
            .ok()
    })
}

fn corpus() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus/real");
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().is_some_and(|n| n != "SOURCES.md"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_real_document_is_read_and_the_known_verdicts_hold() {
    let files = corpus();
    assert!(files.len() >= 30, "the corpus holds {} files", files.len());
    let mut lost = Vec::new();
    let mut right = 0;
    for f in &files {
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        let (want, want_line) = expectation(f);
        let (code, out) = check(f, false);
        assert!(
            code == 0 || code == 1,
            "{name}: exit {code} (a readable file is never exit 2, a crash or a hang)\n{out}"
        );
        let got_line = if code == 1 {
            first_error_line(&out, f)
        } else {
            None
        };
        let gets = code == want && got_line == want_line;
        if gets {
            right += 1;
        } else {
            eprintln!(
                "{name}: declared exit {want} line {want_line:?}, checker exit {code} line {got_line:?}"
            );
        }
        if GETS_ITS_VERDICT.contains(&name.as_str()) && !gets {
            lost.push(format!(
                "{name}: declared exit {want} line {want_line:?}, now exit {code} line {got_line:?}\n{out}"
            ));
        }
        let (_, json) = check(f, true);
        let v: serde_json::Value = serde_json::from_str(&json)
            .unwrap_or_else(|e| panic!("{name}: --json is not one JSON document ({e})\n{json}"));
        assert_eq!(
            v.as_array().map(Vec::len),
            Some(1),
            "{name}: one result per file"
        );
    }
    eprintln!(
        "{right} of {} real documents get their declared verdict",
        files.len()
    );
    assert!(lost.is_empty(), "verdicts lost:\n{}", lost.join("\n"));
    assert!(right >= GETS_ITS_VERDICT.len());
}
