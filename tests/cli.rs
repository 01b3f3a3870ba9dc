//! The command line: outputs, exit codes, and one-line errors for bad input.

use std::process::{Command, Output};

fn brdfnorm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}
fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

#[test]
fn verify_default_passes() {
    let o = brdfnorm(&["verify"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    for lobe in ["phong", "phong-brdf", "blinn-phong-brdf", "blinn-phong"] {
        assert!(
            out.lines()
                .any(|l| l.starts_with(&format!("{lobe} ")) && l.contains("0..=256")),
            "{out}"
        );
    }
    assert!(
        out.lines()
            .last()
            .unwrap()
            .starts_with("all 3342 checks passed"),
        "{out}"
    );
    assert!(stderr(&o).is_empty(), "no progress bar when piped");
}

#[test]
fn verify_json_is_one_document() {
    let o = brdfnorm(&[
        "verify",
        "--lobe",
        "blinn-phong",
        "--n",
        "-3..=3",
        "--digits",
        "20",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["digits"], 20);
    assert_eq!(v["lobes"][0]["lobe"], "blinn-phong");
    assert_eq!(v["lobes"][0]["checks"], 7 * 3 + 2); // routes + E + F per n, binomial at n = 0, 2
    assert_eq!(v["lobes"][0]["failures"].as_array().unwrap().len(), 0);
}

#[test]
fn factor_outputs() {
    let o = brdfnorm(&["factor", "blinn-phong-brdf", "--n", "37", "--digits", "20"]);
    assert_eq!(stdout(&o), "1.7195184827772681117\n");
    let o = brdfnorm(&["factor", "blinn-phong-brdf", "--n", "1", "--exact"]);
    assert_eq!(stdout(&o), "(15/4 − 15/8·√2)/π\n");
    let o = brdfnorm(&[
        "factor",
        "blinn-phong-brdf",
        "--n",
        "-2",
        "--exact",
        "--energy",
    ]);
    assert_eq!(stdout(&o), "π·(4 − 4·ln 2)\n");
    let o = brdfnorm(&[
        "factor",
        "blinn-phong-brdf",
        "--n",
        "-1.999999999999",
        "--digits",
        "30",
    ]);
    assert_eq!(stdout(&o), "0.259334333936280432384780324478\n");
    let o = brdfnorm(&["factor", "phong", "--n", "3/2", "--digits", "10"]);
    assert_eq!(stdout(&o), "0.3978873577\n"); // (5/2)/(2π)
}

#[test]
fn help_has_worked_examples() {
    for sub in ["verify", "factor", "derive", "check", "bench"] {
        let o = brdfnorm(&[sub, "--help"]);
        assert_eq!(o.status.code(), Some(0));
        assert!(stdout(&o).contains("Examples:"), "{sub}");
        assert!(stdout(&o).contains(&format!("brdfnorm {sub}")), "{sub}");
    }
}

/// Each bad input: exit 2, exactly one line on stderr naming the problem, nothing on stdout, no panic.
#[test]
fn bad_input_is_one_line_and_exit_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["factor", "blinn", "--n", "3"], "unknown lobe 'blinn'"),
        (
            &["verify", "--lobe", "cook-torrance"],
            "unknown lobe 'cook-torrance'",
        ),
        (
            &["factor", "phong", "--n", "-1"],
            "phong diverges for n ≤ -1",
        ),
        (
            &["factor", "phong-brdf", "--n", "-3", "--exact"],
            "phong-brdf diverges for n ≤ -2",
        ),
        (&["verify", "--n", "10..=0"], "the range 10..=0 is empty"),
        (
            &["verify", "--n", "zero..=ten"],
            "'zero..=ten' is not an exponent range",
        ),
        (&["verify", "--digits", "0"], "digits = 0 is out of range"),
        (
            &["factor", "phong", "--n", "1", "--digits", "1000000000"],
            "digits = 1000000000 is out of range",
        ),
        (&["factor", "phong", "--n", "abc"], "'abc' is not a number"),
        (&["factor", "phong", "--n", "1e400"], "is out of range"),
        (
            &["factor", "phong", "--n", "0.5", "--exact"],
            "not an integer",
        ),
        (
            &["factor", "phong", "--n", "5000000", "--exact"],
            "exact evaluation supports |n| ≤ 1000000",
        ),
        (
            &["verify", "--n", "0..=5000000"],
            "verify supports |n| ≤ 1000000",
        ),
        (&["verify", "--digits", "many"], "invalid value 'many'"),
        (&["frobnicate"], "unrecognized subcommand"),
    ];
    for (args, want) in cases {
        let o = brdfnorm(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(stdout(&o).is_empty(), "{args:?}");
        let meaningful: Vec<&str> = err
            .lines()
            .filter(|l| {
                !l.trim().is_empty()
                    && !l.starts_with("Usage:")
                    && !l.starts_with("For more information")
            })
            .collect();
        assert_eq!(meaningful.len(), 1, "{args:?}: {err}");
    }
}

#[test]
fn derive_prints_the_checked_chain() {
    let o = brdfnorm(&["derive", "blinn-phong-brdf"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("= −2π ∫_1^0 ((1+t)/2)^(n/2) t dt"), "{out}");
    assert_eq!(
        out.matches("proved for all n except n ∈ {−2, −4}").count(),
        12,
        "{out}"
    );
    assert!(
        out.trim_end()
            .ends_with("F(n) = (n+2)(n+4)/(8π(n + 2^(−n/2)))    (all n except −2, −4)"),
        "{out}"
    );
    let o = brdfnorm(&["derive", "phong", "--n", "3"]);
    assert!(stdout(&o).contains("at n = 3: 1/4"), "I₃ = 1/4");
    let o = brdfnorm(&["derive", "blinn-phong", "--n", "-2"]);
    assert!(stdout(&o).contains("at n = -2: π·(4·ln 2)"));
    assert!(stdout(&o).contains("not applicable: divides by zero at n = -2"));
}

#[test]
fn derive_formats() {
    let o = brdfnorm(&["derive", "phong", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["holds"], true);
    assert_eq!(v["factor"], "(n+1)/(2π)");
    assert_eq!(v["steps"][5]["rule"], "solve-linear");
    assert_eq!(v["steps"][5]["strength"], "symbolic");
    let o = brdfnorm(&["derive", "phong-brdf", "--format", "markdown"]);
    let md = stdout(&o);
    assert!(md.starts_with("# Derivation: `phong-brdf`"));
    assert!(
        md.contains("$$F(n) = \\left(n+2\\right)/\\left(2\\pi \\right)$$"),
        "{md}"
    );
    let o = brdfnorm(&["derive", "blinn-phong-brdf", "--format", "latex"]);
    let tex = stdout(&o);
    assert!(
        tex.starts_with("\\documentclass{article}") && tex.trim_end().ends_with("\\end{document}")
    );
    assert!(tex.contains("\\begin{align*}"));
    for bad in [
        &["derive", "phong", "--format", "pdf"][..],
        &["derive", "phong", "--n", "1.5"],
        &["derive", "cook-torrance"],
    ] {
        let o = brdfnorm(bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
    }
}

#[test]
fn verify_shows_the_symbolic_verdict() {
    let o = brdfnorm(&["verify", "--n", "0..=4"]);
    let out = stdout(&o);
    assert!(
        out.lines()
            .any(|l| l.starts_with("blinn-phong-brdf") && l.ends_with("all n except −2, −4")),
        "{out}"
    );
    assert!(
        out.lines()
            .any(|l| l.starts_with("phong ") && l.ends_with("all n > −1")),
        "{out}"
    );
}

#[test]
fn check_reports_unreadable_and_unparsable_files_with_exit_2() {
    let dir = std::env::temp_dir().join(format!("brdfnorm-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let o = brdfnorm(&["check", dir.join("missing.deriv").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("brdfnorm: cannot read "),
        "{}",
        stderr(&o)
    );
    assert_eq!(stderr(&o).lines().count(), 1);
    let bad = dir.join("bad.deriv");
    std::fs::write(&bad, "n: real\nE = (n + 2\n").unwrap();
    let o = brdfnorm(&["check", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains("bad.deriv:2:11: expected ')', found the end of the line"),
        "{err}"
    );
    assert!(
        err.lines().last().unwrap().ends_with("|           ^"),
        "{err}"
    );
    let bin = dir.join("binary.deriv");
    std::fs::write(&bin, b"n: real\nE = \xc3\x28\n").unwrap();
    let o = brdfnorm(&["check", bin.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("the file is not valid UTF-8"),
        "{}",
        stderr(&o)
    );
    let o = brdfnorm(&["check", bad.to_str().unwrap(), "--digits", "0"]);
    assert_eq!(o.status.code(), Some(2));
    let o = brdfnorm(&["check", bad.to_str().unwrap(), "--digits", "5000"]);
    assert_eq!(
        stderr(&o),
        "brdfnorm: digits = 5000 is out of range for check: ask for 1 to 1000\n"
    );
    let o = brdfnorm(&["check", bad.to_str().unwrap(), "--n", "0..=50000"]);
    assert!(
        stderr(&o).contains("check --n supports |n| ≤ 20000"),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bench_writes_csv_json_and_charts() {
    let dir = std::env::temp_dir().join(format!("brdfnorm-bench-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.to_str().unwrap();
    let args = [
        "bench",
        "--n",
        "0,5",
        "--digits",
        "20",
        "--method",
        "gauss-kronrod",
        "--method",
        "tanh-sinh",
        "--method",
        "exact",
        "--repeats",
        "1",
        "--out",
        out,
    ];
    let o = brdfnorm(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("points.csv")).unwrap();
    assert!(csv.starts_with(
        "method,lobe,n,digits,cost,seconds,correct_digits,claimed_digits,converged\n"
    ));
    assert_eq!(csv.lines().count(), 1 + 2 * (6 + 1 + 1), "{csv}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("points.json")).unwrap()).unwrap();
    let exact = v
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["method"] == "exact" && p["n"] == 5)
        .unwrap();
    assert_eq!(exact["correct_digits"], 20.0);
    for svg in [
        "digits-vs-time-blinn-phong-brdf-n0.svg",
        "digits-vs-time-blinn-phong-brdf-n5.svg",
        "digits-vs-n-blinn-phong-brdf.svg",
        "claimed-vs-actual.svg",
    ] {
        let s = std::fs::read_to_string(dir.join(svg)).unwrap();
        assert!(s.starts_with("<svg") && s.contains("correct"), "{svg}");
    }
    assert!(
        std::fs::read_dir(&dir).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains(".tmp"))
    );
    // An output path that is a file, and an unknown method: exit 2, one line.
    let file = dir.join("points.csv");
    let o = brdfnorm(&[
        "bench",
        "--method",
        "exact",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("it is a file, not a directory"),
        "{}",
        stderr(&o)
    );
    let o = brdfnorm(&["bench", "--method", "trapezoid", "--out", out]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("brdfnorm: unknown method 'trapezoid'"),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
