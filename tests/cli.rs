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
        (
            &["factor", "blinn", "--n", "3"],
            "invalid value 'blinn' for '<LOBE>' (expected one of: phong, phong-brdf, blinn-phong-brdf, blinn-phong)",
        ),
        (
            &["verify", "--lobe", "cook-torrance"],
            "invalid value 'cook-torrance' for '--lobe <LOBE>'",
        ),
        (
            &["factor", "blinn-phong-brd", "--n", "3"],
            "did you mean 'blinn-phong-brdf'?",
        ),
        (&["verify", "--digit", "5"], "did you mean '--digits'?"),
        (&["verfy"], "or 'verify'?"),
        (&[], "a command is required: verify, derive, check"),
        (
            &["albedo", "phong", "--n", "3", "--angles", "10,90"],
            "light angle 90° is outside [0°, 90°)",
        ),
        (
            &["albedo", "--check-max", "--n", "-1..=3"],
            "the maximum check takes exponents from 0 to 4096",
        ),
        (
            &["albedo", "--check-max", "--n", "0.5..=3", "--step", "0"],
            "not 1/2..=3 step 0",
        ),
        (
            &["albedo", "phong", "--n", "3", "--step", "0.5"],
            "the following required arguments were not provided",
        ),
        (
            &["approx", "phong", "--n", "0.5..=3"],
            "approx --n takes an integer range A..=B (or one exponent), not 0.5..=3",
        ),
        (
            &["albedo", "phong-brdf", "--n", "-1.5", "--angles", "10"],
            "E(α) of phong-brdf is infinite for α > 0 at n = -1.5",
        ),
        (
            &[
                "factor", "phong", "--n", "1", "--format", "wgsl", "--type", "f64",
            ],
            "WGSL has no f64 type",
        ),
        (
            &["approx", "phong", "--n", "0..=20000"],
            "more than 10000 exponents",
        ),
        (
            &["albedo", "phong", "--n", "1..=5"],
            "albedo --n (without --check-max) takes one exponent, not the range 1..=5",
        ),
        (
            &[
                "factor",
                "phong",
                "--table=-9223372036854775808..=9223372036854775807",
            ],
            "a table supports |n| ≤ 1000000",
        ),
        (
            &["factor", "phong", "--n", "3", "--type", "f64"],
            "required arguments were not provided: --format <FORMAT>",
        ),
        (
            &["albedo", "--check-max", "--angles", "10"],
            "'--check-max' cannot be used with '--angles <ANGLES>'",
        ),
        (&["check"], "required arguments were not provided: <FILES>"),
        (
            &["derive", "phong", "--exact", "0..=20000"],
            "derive --exact supports |n| ≤ 10000",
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
        (&["verify", "--digits", "0"], "0 is not in 1..=10000000"),
        (
            &["factor", "phong", "--n", "1", "--digits", "1000000000"],
            "1000000000 is not in 1..=10000000",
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
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("brdfnorm: "), "{args:?}: {err}");
        assert!(!err.contains("error:"), "{args:?}: {err}");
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
    // One aligned display whose last row is the result, stated once.
    assert!(md.contains("$$\n\\begin{aligned}\n"), "{md}");
    assert!(
        md.contains("F &= \\frac{n + 2}{2\\pi} && \\quad F = 1/E"),
        "{md}"
    );
    assert_eq!(md.matches("\\frac{n + 2}{2\\pi}").count(), 1, "{md}");
    let o = brdfnorm(&["derive", "blinn-phong-brdf", "--format", "latex"]);
    let tex = stdout(&o);
    assert!(
        tex.starts_with("\\documentclass{article}") && tex.trim_end().ends_with("\\end{document}")
    );
    assert!(tex.contains("\\begin{align*}"));
    // The two defects of the old transliteration: the azimuth integral (step 3) and the
    // half-angle formula (step 4), which read √2·((1+cos θ)/2); both are typeset from boxes.
    assert!(
        tex.contains("$\\int_{0}^{2\\pi}d\\varphi = 2\\pi$"),
        "{tex}"
    );
    assert!(
        tex.contains("$\\cos(\\theta/2) = \\sqrt{(1 + \\cos\\theta)/2}$"),
        "{tex}"
    );
    // The rule stands in a right-hand column (a tag), the certificate once.
    assert!(tex.contains("\\tag*{by parts}"), "{tex}");
    assert_eq!(tex.matches("symbolic kernel").count(), 1, "{tex}");
    assert!(!tex.contains("\\hat{}") && !tex.contains("$$"), "{tex}");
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
            .any(|l| l.starts_with("blinn-phong-brdf")
                && l.ends_with("all n except −2, −4, certified")),
        "{out}"
    );
    assert!(
        out.lines()
            .any(|l| l.starts_with("phong ") && l.ends_with("all n > −1, certified")),
        "{out}"
    );
}

#[test]
fn check_reports_unreadable_files_with_exit_2_and_unparsable_math_with_exit_1() {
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
    // The expression that does not parse is listed with its position and a caret under the
    // character; with nothing else in the file, nothing could be read: exit 2.
    let o = brdfnorm(&["check", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let out = stdout(&o);
    assert!(
        out.contains("bad.deriv:2:11: error: not read: expected ')', found the end of the line"),
        "{out}"
    );
    assert!(out.contains("\n  |           ^\n"), "{out}");
    // A missing file among readable ones: the others are still checked, the run exits 2.
    let good = dir.join("good.deriv");
    std::fs::write(&good, "n: real\nE = 1 = 1\nF = (1 +* 2\n").unwrap();
    let o = brdfnorm(&[
        "check",
        good.to_str().unwrap(),
        dir.join("missing.deriv").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stdout(&o).contains("the 1 step holds"), "{}", stdout(&o));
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
        "brdfnorm: invalid value '5000' for '--digits <DIGITS>': 5000 is not in 1..=1000; see 'brdfnorm --help'\n"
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
        "method,lobe,n,digits,cost,seconds,correct_digits,claimed_digits,claim,converged\n"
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
        stderr(&o).starts_with(
            "brdfnorm: invalid value 'trapezoid' for '--method <METHOD>' (expected one of: simpson, gauss-legendre,"
        ),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn negative_range_starts_are_read() {
    let o = brdfnorm(&["factor", "blinn-phong-brdf", "--table", "-3..=3"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert_eq!(out.lines().count(), 7, "{out}");
    // n = -2 is the 0/0 point: F = 1/(4π(1 − ln 2)) = 0.2593343…, rounded to f32.
    let f = (1.0 / (4.0 * std::f64::consts::PI * (1.0 - std::f64::consts::LN_2))) as f32;
    assert!(out.lines().any(|l| l == format!("-2 {f}")), "{out}");
    let o = brdfnorm(&[
        "verify",
        "--lobe",
        "phong-brdf",
        "--n",
        "-1..=3",
        "--digits",
        "20",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn approx_at_one_exponent_and_over_a_range() {
    let o = brdfnorm(&["approx", "blinn-phong-brdf", "--n", "32"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    // (n+8)/(8π) against F(32) = 34·36/(8π(2^(−16) + 32)): the ratio is exactly
    // 40·(2^(−16) + 32)/(34·36) = 9320680/8912896, independently of the tool.
    let want = 9_320_680.0 / 8_912_896.0 - 1.0;
    let line = out.lines().find(|l| l.contains("(n+8)/(8π)")).expect(&out);
    // Four significant digits: +4.575%.
    assert!(line.contains(&format!("{:+.3}%", 100.0 * want)), "{line}");
    assert!(line.contains("1.521918418"), "{line}");
    // The large-n form errs by 38.25·(32 + 2^(−16))/1224 − 1 = 2^(−16)·38.25/1224 ≈ 4.768·10⁻⁷:
    // printed to its significant digits, not as +0.0000%.
    let want = 38.25 / 1224.0 / 65536.0;
    assert_eq!(format!("{:.3e}", 100.0 * want), "4.768e-5");
    let line = out
        .lines()
        .find(|l| l.contains("(n+6+8/n)/(8π)"))
        .expect(&out);
    assert!(line.ends_with("+4.768·10⁻⁵%"), "{line}");
    let o = brdfnorm(&["approx", "blinn-phong-brdf", "--n", "0..=4", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let rows = v.as_array().unwrap();
    // Five exponents, three approximations each except (n+6+8/n)/(8π) at n = 0.
    assert_eq!(rows.len(), 5 * 3 - 1);
    assert_eq!(rows[0]["rel"], 0.0, "(n+8)/(8π) is exact at n = 0");
}

#[test]
fn help_explains_each_lobe() {
    let o = brdfnorm(&["--help"]);
    let out = stdout(&o);
    for want in [
        "phong             cosⁿθ",
        "F = (n+1)/(2π)",
        "F = (n+2)/(2π)",
        "F = (n+2)(n+4)/(8π(2^(−n/2)+n))",
        "the lobe engines approximate with (n+8)/(8π)",
        "F = (n+2)/(8π(1 − 2^(−(n+2)/2)))",
    ] {
        assert!(out.contains(want), "{want}: {out}");
    }
    let o = brdfnorm(&["factor", "--help"]);
    let out = stdout(&o);
    assert!(
        out.contains("blinn-phong-brdf") && out.contains("the one engines approximate"),
        "{out}"
    );
}

#[test]
fn completions_and_man_page_are_generated() {
    for shell in ["bash", "zsh", "fish", "powershell"] {
        let o = brdfnorm(&["completions", shell]);
        assert_eq!(o.status.code(), Some(0), "{shell}: {}", stderr(&o));
        let out = stdout(&o);
        for sub in [
            "verify",
            "derive",
            "check",
            "factor",
            "albedo",
            "completions",
        ] {
            assert!(out.contains(sub), "{shell} completions lack {sub}");
        }
        assert!(out.contains("blinn-phong-brdf"), "{shell}: lobe values");
    }
    let o = brdfnorm(&["man"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.starts_with(".ie") || out.contains(".TH brdfnorm"),
        "{out}"
    );
    assert!(
        out.contains("verify") && out.contains("completions"),
        "{out}"
    );
}

#[test]
fn internal_failures_exit_1_and_bad_input_exits_2() {
    use brdfnorm::numeric::quadrature::NotConverged;
    let internal: brdfnorm::Error = brdfnorm::albedo::Error::Quadrature {
        part: "over-V",
        source: NotConverged { evaluations: 7 },
    }
    .into();
    assert_eq!(internal.exit_code(), 1, "{internal}");
    assert_eq!(
        internal.to_string(),
        "the over-V quadrature did not converge"
    );
    let undecided: brdfnorm::Error = brdfnorm::numeric::Error::RoundingUndecided {
        digits: 10,
        max_prec: 1 << 16,
    }
    .into();
    assert_eq!(undecided.exit_code(), 1);
    let bad: brdfnorm::Error = brdfnorm::albedo::Error::AngleOutOfRange(90.0).into();
    assert_eq!(bad.exit_code(), 2);
    // Through the layers: an internal failure keeps its source.
    let e: brdfnorm::Error = brdfnorm::report::Error::Albedo(brdfnorm::albedo::Error::Quadrature {
        part: "half-vector",
        source: NotConverged { evaluations: 3 },
    })
    .into();
    assert_eq!(e.exit_code(), 1);
    let mut chain = Vec::new();
    let mut cur: Option<&dyn std::error::Error> = Some(&e);
    while let Some(x) = cur {
        chain.push(x.to_string());
        cur = x.source();
    }
    assert!(
        chain.iter().any(|s| s.contains("3 integrand evaluations")),
        "{chain:?}"
    );
}

/// `./brdfnorm` runs the binary cargo reports, wherever CARGO_TARGET_DIR puts it: checked with a
/// stand-in `cargo` on PATH that reports the real binary under an unrelated target directory.
#[test]
fn the_wrapper_script_honours_cargo_target_dir() {
    let dir = std::env::temp_dir().join(format!("brdfnorm-wrapper-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fake = dir.join("cargo");
    std::fs::write(
        &fake,
        format!(
            "#!/bin/sh\necho '{{\"reason\":\"compiler-artifact\",\"executable\":\"{}\"}}'\n",
            env!("CARGO_BIN_EXE_brdfnorm")
        ),
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let path = format!(
        "{}:{}",
        dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let o = Command::new(concat!(env!("CARGO_MANIFEST_DIR"), "/brdfnorm"))
        .args(["factor", "phong", "--n", "1", "--exact"])
        .env("PATH", path)
        .env("CARGO_TARGET_DIR", dir.join("elsewhere"))
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // phong at n = 1: F = 2/(2π) = 1/π.
    assert_eq!(stdout(&o), "1/π\n");
}

/// `doc` needs nothing from the repository: run from the filesystem root and from a temporary
/// directory, it writes the same site as the committed one.
#[test]
fn doc_works_from_any_directory() {
    let committed =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/site/bench.md"))
            .unwrap();
    for (i, cwd) in [std::path::PathBuf::from("/"), std::env::temp_dir()]
        .iter()
        .enumerate()
    {
        let out =
            std::env::temp_dir().join(format!("brdfnorm-doc-anywhere-{}-{i}", std::process::id()));
        let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
            .current_dir(cwd)
            .args(["doc", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(0),
            "from {}: {}",
            cwd.display(),
            stderr(&o)
        );
        let bench = std::fs::read_to_string(out.join("bench.md")).unwrap();
        let _ = std::fs::remove_dir_all(&out);
        assert_eq!(bench, committed, "from {}", cwd.display());
    }
}

#[test]
fn a_constant_or_table_takes_the_name_given() {
    let o = brdfnorm(&[
        "factor",
        "blinn-phong-brdf",
        "--n",
        "1/3",
        "--format",
        "glsl",
        "--name",
        "SPEC_NORM",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("const float SPEC_NORM = "),
        "{}",
        stdout(&o)
    );
    let o = brdfnorm(&[
        "factor",
        "phong",
        "--table",
        "0..=3",
        "--format",
        "hlsl",
        "--name",
        "PhongTable",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("PhongTable["), "{}", stdout(&o));
    // Without --name, 1/3 and 1.3 no longer share one.
    let name = |n: &str| {
        let o = brdfnorm(&["factor", "blinn-phong-brdf", "--n", n, "--format", "glsl"]);
        stdout(&o)
            .lines()
            .find_map(|l| {
                l.strip_prefix("const float ")
                    .map(|r| r.split(' ').next().unwrap().to_string())
            })
            .unwrap()
    };
    assert_ne!(name("1/3"), name("1.3"));
    // A name no shader accepts: one line, exit 2.
    let o = brdfnorm(&[
        "factor", "phong", "--n", "3", "--format", "glsl", "--name", "3x",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(stderr(&o).lines().count(), 1, "{}", stderr(&o));
    assert!(stderr(&o).starts_with("brdfnorm: "), "{}", stderr(&o));
}

#[test]
fn negative_and_fractional_arguments_get_their_own_answers() {
    // A negative angle reaches the angle check (not clap's "unexpected argument").
    let o = brdfnorm(&["albedo", "phong", "--n", "3", "--angles", "-5"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.contains("-5") && !e.contains("unexpected argument"),
        "{e}"
    );
    // An exponent where no approximation applies is an error that says where they apply, not
    // a header with nothing under it.
    for json in [false, true] {
        let mut args = vec!["approx", "blinn-phong-brdf", "--n=-2"];
        if json {
            args.push("--json");
        }
        let o = brdfnorm(&args);
        assert_eq!(o.status.code(), Some(2), "{}", stdout(&o));
        assert!(stdout(&o).is_empty(), "{}", stdout(&o));
        let e = stderr(&o);
        assert!(
            e.starts_with("brdfnorm: no approximation of blinn-phong-brdf applies at n = -2"),
            "{e}"
        );
    }
    // A decimal step is exact: 0.3 three times is 0.9, printed as 0.9.
    let o = check_max_in_steps_of_three_tenths(&[]);
    assert!(stdout(&o).contains("0..=0.9 "), "{}", stdout(&o));
}

/// `albedo phong --check-max --n 0..=1 --step 0.3` and `more`, which must succeed.
fn check_max_in_steps_of_three_tenths(more: &[&str]) -> Output {
    let mut args = vec![
        "albedo",
        "phong",
        "--check-max",
        "--n",
        "0..=1",
        "--step",
        "0.3",
    ];
    args.extend(more);
    let o = brdfnorm(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    o
}

#[test]
fn man_writes_every_page_the_pages_refer_to() {
    let dir = std::env::temp_dir().join(format!("brdfnorm-man-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = brdfnorm(&["man", "--out", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let pages: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(pages.len() >= 12, "{pages:?}");
    for p in &pages {
        let text = std::fs::read_to_string(dir.join(p)).unwrap();
        assert!(text.contains(".TH "), "{p} is not a man page");
        // Every brdfnorm-…(1) reference names a page that was written.
        for (k, _) in text.match_indices("(1)") {
            let head = &text[..k];
            let start = head.rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '\\'));
            let name = head[start.map_or(0, |s| s + 1)..].replace("\\-", "-");
            if name.starts_with("brdfnorm") {
                assert!(
                    pages.contains(&format!("{name}.1")),
                    "{p} refers to {name}(1)"
                );
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn json_documents_name_the_lobe_and_the_exponent_both_ways() {
    // albedo: at α = 0 the normalized lobe's albedo is 1 by definition (F = 1/E(0)).
    let o = brdfnorm(&[
        "albedo", "phong", "--n", "1/2", "--angles", "0,45", "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["lobe"], "phong");
    assert_eq!(v["n"], "1/2");
    assert_eq!(v["n_value"], 0.5);
    assert_eq!(v["digits"], 20);
    assert_eq!(v["rows"].as_array().unwrap().len(), 2);
    assert!(
        v["rows"][0]["albedo"]
            .as_str()
            .unwrap()
            .starts_with("1.0000000000"),
        "{v}"
    );
    // factor: F(3) of phong is (3+1)/(2π) = 2/π = 0.63661977236758134308…
    let o = brdfnorm(&[
        "factor", "phong", "--n", "3", "--exact", "--digits", "12", "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["lobe"], "phong");
    assert_eq!(v["n"], "3");
    assert_eq!(v["n_value"], 3.0);
    assert_eq!(v["quantity"], "factor");
    assert_eq!(v["exact"], "2/π");
    assert_eq!(v["value"], "0.636619772368");
    // albedo --check-max: the stepped exponents 0, 3/10, 3/5, 9/10 are exact strings, each
    // beside its nearest double.
    let o = check_max_in_steps_of_three_tenths(&["--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let rows = v.as_array().unwrap();
    let ns: Vec<&str> = rows.iter().map(|r| r["n"].as_str().unwrap()).collect();
    assert_eq!(ns, ["0", "3/10", "3/5", "9/10"]);
    assert_eq!(rows[3]["n_value"], 0.9);
    assert!(rows.iter().all(|r| r["lobe"] == "phong"));
}

/// `derive --certificate` writes a certificate that `certify` accepts; the same file with one
/// fact corrupted is rejected (exit 1, the step named), and a file that is no certificate is bad
/// input (exit 2, one `brdfnorm:` line), while the other files are still checked.
#[test]
fn derive_writes_a_certificate_that_certify_accepts_and_a_corrupted_one_it_rejects() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("phong.json");
    let o = brdfnorm(&["derive", "phong", "--certificate", good.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let o = brdfnorm(&["certify", good.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("accepted: 7 steps"), "{}", stdout(&o));
    // Phong's factor (n + 1)/(2π) = (1/2 + n/2)/π claimed as (n + 2)/(2π) = (1 + n/2)/π.
    let text = std::fs::read_to_string(&good).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut v = v;
    let last = v["steps"].as_array_mut().unwrap().last_mut().unwrap();
    let step = last["step"].as_u64().unwrap();
    let rhs = serde_json::to_string(&last["rhs"]).unwrap();
    assert!(rhs.contains(r#"["1/2","1/2"]"#), "{rhs}");
    last["rhs"] =
        serde_json::from_str(&rhs.replacen(r#"["1/2","1/2"]"#, r#"["1","1/2"]"#, 1)).unwrap();
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, serde_json::to_string(&v).unwrap()).unwrap();
    let o = brdfnorm(&["certify", bad.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(r[0]["accepted"], false);
    assert_eq!(r[0]["step"].as_u64(), Some(step));
    let junk = dir.path().join("junk.json");
    std::fs::write(&junk, "{\"format\": \"something else\"}").unwrap();
    let o = brdfnorm(&["certify", junk.to_str().unwrap(), good.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.starts_with("brdfnorm: ") && err.contains("junk.json"),
        "{err}"
    );
    assert!(
        stdout(&o).contains("accepted"),
        "the good file is still checked"
    );
    // An output place that cannot exist is refused before any work.
    let o = brdfnorm(&[
        "derive",
        "phong",
        "--certificate",
        "/nonexistent/dir/c.json",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

/// `check --certificate DIR` writes one certificate per file, named after it, that `certify`
/// accepts; a DIR that is a file is refused before any work (exit 2, one line).
#[test]
fn check_writes_a_certificate_per_file_that_certify_accepts() {
    let dir = tempfile::tempdir().unwrap();
    let certs = dir.path().join("certs");
    let root = env!("CARGO_MANIFEST_DIR");
    let phong = format!("{root}/examples/derivations/phong.deriv");
    let post = format!("{root}/tests/corpus/ok-phong-blog.md");
    let o = brdfnorm(&[
        "check",
        &phong,
        &post,
        "--certificate",
        certs.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let mut names: Vec<String> = std::fs::read_dir(&certs)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["ok-phong-blog.md.cert.json", "phong.deriv.cert.json"]
    );
    let paths: Vec<String> = names
        .iter()
        .map(|n| certs.join(n).to_string_lossy().into_owned())
        .collect();
    let mut args = vec!["certify", "--json"];
    args.extend(paths.iter().map(String::as_str));
    let o = brdfnorm(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let r: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(r.as_array().unwrap().iter().all(|x| x["accepted"] == true));
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let o = brdfnorm(&["check", &phong, "--certificate", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.starts_with("brdfnorm: ") && err.lines().count() == 1,
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
}

#[test]
fn the_f64_studies_say_what_their_figures_are() {
    // approx, both forms, text and JSON: estimates, with how they were obtained.
    let o = brdfnorm(&["approx", "blinn-phong-brdf"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // The note is wrapped for the terminal: compare with its words rejoined.
    let flat = |s: String| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let out = flat(stdout(&o));
    assert!(
        out.contains("figures: F(n) (enclosed at 200 bits)"),
        "{out}"
    );
    assert!(out.contains("golden-section estimate"), "{out}");
    let o = brdfnorm(&["approx", "phong", "--n", "3"]);
    assert!(flat(stdout(&o)).contains("not a correctly rounded value"));
    let o = brdfnorm(&["approx", "phong", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v[0]["figures"].as_str().unwrap().contains("estimate"));
    // stability: measurements against a 160-bit enclosure, not bounds.
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().to_str().unwrap();
    let o = brdfnorm(&["stability", "--lobe", "phong", "--out", out_dir]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = flat(stdout(&o));
    assert!(out.contains("figures: errors measured in ulps"), "{out}");
    assert!(out.contains("not bounds between them"), "{out}");
}
