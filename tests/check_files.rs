//! `brdfnorm check` on the example derivations: golden output, exit codes, and the line at which
//! each known mistake is caught. Regenerate the golden files with `BRDFNORM_BLESS=1 ./test.sh`.

use std::path::Path;
use std::process::Command;

fn check(file: &Path) -> (Option<i32>, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .arg("check")
        .arg(file)
        .args(["--seed", "0"])
        .output()
        .unwrap();
    (o.status.code(), String::from_utf8(o.stdout).unwrap())
}

#[test]
fn golden_output_for_every_example() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<_> = std::fs::read_dir(dir.join("examples/derivations"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 8);
    for f in files {
        let rel = f.strip_prefix(dir).unwrap();
        let (code, out) = {
            let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
                .current_dir(dir)
                .arg("check")
                .arg(rel)
                .args(["--seed", "0"])
                .output()
                .unwrap();
            (o.status.code(), String::from_utf8(o.stdout).unwrap())
        };
        let name = f.file_stem().unwrap().to_string_lossy().to_string();
        let want_code = if name.starts_with("mistake-") { 1 } else { 0 };
        assert_eq!(code, Some(want_code), "{name}:\n{out}");
        let golden = dir.join("tests/golden/check").join(format!("{name}.txt"));
        if std::env::var_os("BRDFNORM_BLESS").is_some() {
            std::fs::write(&golden, &out).unwrap();
        }
        let want = std::fs::read_to_string(&golden)
            .unwrap_or_else(|_| panic!("missing {}", golden.display()));
        assert_eq!(
            out,
            want,
            "{name}: output differs from {}",
            golden.display()
        );
    }
}

#[test]
fn each_mistake_is_caught_at_its_line_with_a_witness() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/derivations");
    let cases = [
        (
            "mistake-n-plus-8.deriv",
            "20:5: error",
            "at n = 1: the line before is (15/4 − 15/8·√2)/π, this line is (9/8)/π",
        ),
        (
            "mistake-sum-for-product.deriv",
            "17:5: error",
            "at n = 0: the line before is π, this line is 4π/3",
        ),
        (
            "mistake-dropped-sign.deriv",
            "9:5: error",
            "at n = 0: the line before is π, this line is −π",
        ),
        (
            "mistake-wrong-antiderivative.deriv",
            "12:5: error",
            "at n = 0: the line before is π, this line is π/2",
        ),
    ];
    for (file, at, witness) in cases {
        let (code, out) = check(&dir.join(file));
        assert_eq!(code, Some(1));
        let first_error = out.lines().find(|l| l.contains(": error:")).unwrap();
        assert!(
            first_error.ends_with(&format!("{file}:{at}: this step does not hold")),
            "{first_error}"
        );
        assert!(out.contains(witness), "{file}:\n{out}");
        assert_eq!(
            out.matches(": error:").count(),
            1,
            "one error, the rest are notes"
        );
    }
}

#[test]
fn correct_files_report_strength_per_step() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/derivations");
    let (_, out) = check(&dir.join("phong.deriv"));
    assert!(out.contains("✓ proved for all n > −1"));
    assert!(out.contains("all 8 steps hold"), "{out}");
    let (_, out) = check(&dir.join("blinn-phong-brdf.deriv"));
    assert_eq!(
        out.matches("✓ proved for all n except n ∈ {−2, −4}")
            .count(),
        11,
        "{out}"
    );
}

#[test]
fn json_report() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/derivations");
    let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .arg("check")
        .arg(dir.join("mistake-n-plus-8.deriv"))
        .arg("--json")
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v[0]["holds"], false);
    let k = v[0]["first_failure"].as_u64().unwrap() as usize;
    assert_eq!(v[0]["lines"][k]["line"], 20);
    assert_eq!(v[0]["lines"][k]["report"]["witness"]["n"], "1");
}
