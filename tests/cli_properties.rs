//! Random inputs for every command: each valid request exits 0 with output that parses (JSON
//! through serde_json, shader source through naga's GLSL and WGSL front ends, EXR through the
//! image crate), and every invalid one exits 2 with one `brdfnorm:` line — never a panic, never
//! exit 0 with nothing. `check` is fed random chains whose truth is known by construction: the
//! expansion of (n + a)(n + b) holds, the same with its constant off by d ≠ 0 fails at every n.

use proptest::prelude::*;
use std::io::Write;
use std::process::{Command, Output, Stdio};

fn brdfnorm(args: &[String]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args(args)
        .output()
        .unwrap()
}

const LOBES: [&str; 4] = ["phong", "phong-brdf", "blinn-phong-brdf", "blinn-phong"];

/// A bound below which exponents are not drawn: E(n) is finite for n > −1 (phong) and n > −2
/// (phong-brdf), as docs/math.md states; the Blinn–Phong lobes converge for every real n
/// (cos(θ/2) ≥ cos(π/4) on the hemisphere), drawn here from −40 on.
fn lower(lobe: &str) -> i64 {
    match lobe {
        "phong" => -1,
        "phong-brdf" => -2,
        _ => -40,
    }
}

/// An exponent inside the lobe's domain, written as an integer, a decimal or a fraction.
fn exponent(lobe: &'static str) -> impl Strategy<Value = String> {
    let lo = lower(lobe);
    prop_oneof![
        ((lo + 1)..200i64).prop_map(|k| k.to_string()),
        ((lo * 100 + 1)..20_000i64)
            .prop_map(|k| format!("{}.{:02}", k / 100, (k % 100).abs()))
            .prop_filter("inside the domain", move |s| s.parse::<f64>().unwrap()
                > lo as f64),
        ((lo * 7 + 1)..700i64, Just(7)).prop_map(|(p, q)| format!("{p}/{q}")),
    ]
}

/// `brdfnorm ARGS` with `input` on standard input.
fn brdfnorm_stdin(args: &[String], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

/// `n + a` as a person writes it (`n - 3`, `n`).
fn plus(a: i64) -> String {
    match a {
        0 => "n".into(),
        a if a < 0 => format!("n - {}", -a),
        a => format!("n + {a}"),
    }
}

/// ` + c·n` / ` - c` terms, written with their sign.
fn term(c: i64, what: &str) -> String {
    match (c, what) {
        (0, _) => String::new(),
        (1, "n") => " + n".into(),
        (-1, "n") => " - n".into(),
        (c, w) if c < 0 => format!(" - {}{w}", -c),
        (c, w) => format!(" + {c}{w}"),
    }
}

fn args(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

fn valid_json(o: &Output) -> serde_json::Value {
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("one JSON document")
}

fn one_line_exit_2(o: &Output) {
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(e.starts_with("brdfnorm: "), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn factor_json_parses_and_names_its_request(
        (lobe, n) in prop::sample::select(LOBES.to_vec()).prop_flat_map(|l| (Just(l), exponent(l))),
        digits in 1u64..80,
        energy in any::<bool>(),
    ) {
        let mut args: Vec<String> = ["factor", lobe, "--n", &n, "--digits", &digits.to_string(), "--json"]
            .iter().map(|s| s.to_string()).collect();
        if energy {
            args.push("--energy".into());
        }
        let v = valid_json(&brdfnorm(&args));
        prop_assert_eq!(&v["lobe"], lobe);
        prop_assert_eq!(v["n"].as_str().unwrap(), n.as_str());
        prop_assert_eq!(v["digits"].as_u64().unwrap(), digits);
        let value = v["value"].as_str().unwrap();
        prop_assert_eq!(value.chars().filter(|c| c.is_ascii_digit()).count() as u64 >= digits, true);
    }

    #[test]
    fn shader_constants_compile(
        (lobe, n) in prop::sample::select(LOBES.to_vec()).prop_flat_map(|l| (Just(l), exponent(l))),
        wgsl in any::<bool>(),
    ) {
        let format = if wgsl { "wgsl" } else { "glsl" };
        let o = brdfnorm(&["factor", lobe, "--n", &n, "--format", format].map(String::from));
        prop_assert_eq!(o.status.code(), Some(0));
        let text = String::from_utf8(o.stdout).unwrap();
        if wgsl {
            naga::front::wgsl::parse_str(&text).expect("WGSL parses");
        } else {
            let src = format!(
                "#version 450\n{text}\nlayout(location = 0) out vec4 color;\nvoid main() {{\n    color = vec4(1.0);\n}}\n"
            );
            naga::front::glsl::Frontend::default()
                .parse(&naga::front::glsl::Options::from(naga::ShaderStage::Fragment), &src)
                .expect("GLSL parses");
        }
    }

    #[test]
    fn albedo_json_parses(
        (lobe, n) in prop::sample::select(LOBES.to_vec()).prop_flat_map(|l| (Just(l), (0i64..64).prop_map(|k| k.to_string()))),
        angle in 0u32..90,
        digits in 5u64..30,
    ) {
        let o = brdfnorm(&["albedo", lobe, "--n", &n, "--angles", &angle.to_string(), "--digits", &digits.to_string(), "--json"].map(String::from));
        let v = valid_json(&o);
        prop_assert_eq!(&v["lobe"], lobe);
        prop_assert_eq!(v["rows"].as_array().unwrap().len(), 1);
    }

    #[test]
    fn invalid_requests_are_one_line_and_exit_2(
        lobe in prop::sample::select(LOBES.to_vec()),
        bad in prop_oneof![
            Just(vec!["factor", "--n", "1/0"]),
            Just(vec!["factor", "--n", "x"]),
            Just(vec!["factor", "--n", "1e40"]),
            Just(vec!["factor", "--n", "3", "--digits", "0"]),
            Just(vec!["factor", "--n", "3", "--format", "glsl", "--name", "9a"]),
            Just(vec!["albedo", "--n", "3", "--angles", "90"]),
            Just(vec!["albedo", "--n", "3", "--angles", "-1"]),
            Just(vec!["approx", "--n", "2..=1"]),
            Just(vec!["factor", "--table", "5..=1"]),
        ],
    ) {
        let mut args: Vec<String> = vec![bad[0].to_string(), lobe.to_string()];
        args.extend(bad[1..].iter().map(|s| s.to_string()));
        one_line_exit_2(&brdfnorm(&args));
    }

    #[test]
    fn check_reads_stdin_and_rejects_exactly_the_planted_step(
        a in -9i64..10,
        b in -9i64..10,
        d in prop_oneof![-5i64..0, 1i64..6],
        plant in any::<bool>(),
        latex in any::<bool>(),
    ) {
        let constant = a * b + if plant { d } else { 0 };
        let expanded = format!("n^2{}{}", term(a + b, " n"), term(constant, ""));
        let (doc, format, claim_line) = if latex {
            (
                format!("\\begin{{align}}\nE &= ({})({}) \\\\\n  &= {expanded}\n\\end{{align}}\n", plus(a), plus(b)),
                "tex",
                3,
            )
        } else {
            (format!("n: real\n\nE = ({})({})\n  = {expanded}\n", plus(a), plus(b)), "deriv", 4)
        };
        let o = brdfnorm_stdin(&args(&["check", "-", "--format", format, "--json", "--seed", "1"]), &doc);
        prop_assert_eq!(o.status.code(), Some(if plant { 1 } else { 0 }), "{}\n{}", doc, String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON document");
        let lines = v[0]["lines"].as_array().unwrap();
        let last = lines.last().unwrap();
        prop_assert_eq!(last["line"].as_u64().unwrap(), claim_line);
        let verdict = last["verdict"].to_string();
        if plant {
            prop_assert!(verdict.contains("false"), "{}", verdict);
        } else {
            prop_assert!(verdict.contains("holds"), "{}", verdict);
        }
    }

    #[test]
    fn derive_renders_every_format(
        lobe in prop::sample::select(LOBES.to_vec()),
        format in prop::sample::select(vec!["text", "markdown", "latex", "json"]),
        at in prop::option::of(0i64..40),
        start in -8i64..8,
        len in 0i64..12,
    ) {
        let range = format!("{start}..={}", start + len);
        let mut a = args(&["derive", lobe, "--format", format, "--exact", &range]);
        if let Some(n) = at {
            a.extend(args(&["--n", &n.to_string()]));
        }
        let o = brdfnorm(&a);
        prop_assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
        prop_assert!(!o.stdout.is_empty());
        if format == "json" {
            let v = valid_json(&o);
            prop_assert_eq!(&v["lobe"], lobe);
            for step in v["steps"].as_array().unwrap() {
                prop_assert_eq!(&step["holds"], &serde_json::Value::Bool(true));
            }
        }
    }

    #[test]
    fn verify_json_counts_every_check(
        lobe in prop::sample::select(LOBES.to_vec()),
        start in 0i64..40,
        len in 0i64..4,
        digits in 1u64..40,
    ) {
        let range = format!("{start}..={}", start + len);
        let v = valid_json(&brdfnorm(&args(&["verify", "--lobe", lobe, "--n", &range, "--digits", &digits.to_string(), "--json"])));
        prop_assert_eq!(v["digits"].as_u64().unwrap(), digits);
        let lobes = v["lobes"].as_array().unwrap();
        prop_assert_eq!(lobes.len(), 1);
        prop_assert_eq!(&lobes[0]["lobe"], lobe);
        prop_assert_eq!(&lobes[0]["checks"], &lobes[0]["passed"]);
        prop_assert!(lobes[0]["checks"].as_u64().unwrap() > 0);
    }

    /// The approximations apply from n = 1 on (each names where it applies), so the exponents
    /// are drawn there; below, the request is an error (tests/cli.rs).
    #[test]
    fn approx_json_has_a_row_per_exponent(
        lobe in prop::sample::select(LOBES.to_vec()),
        n in prop_oneof![
            (1i64..5000).prop_map(|k| k.to_string()),
            (100i64..50_000).prop_map(|k| format!("{}.{:02}", k / 100, k % 100)),
            (7i64..7000).prop_map(|p| format!("{p}/7")),
        ],
    ) {
        let v = valid_json(&brdfnorm(&args(&["approx", lobe, "--n", &n, "--json"])));
        let rows = v.as_array().unwrap();
        prop_assert!(!rows.is_empty());
        for r in rows {
            prop_assert_eq!(r["n"].as_str().unwrap(), n.as_str());
        }
    }

    #[test]
    fn exr_tables_read_back_with_the_image_crate(
        lobe in prop::sample::select(LOBES.to_vec()),
        start in 0i64..20,
        rows in 1i64..6,
        samples in 1u32..24,
        ratio in any::<bool>(),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("table.exr");
        let range = format!("{start}..={}", start + rows - 1);
        let mut a = args(&["albedo", lobe, "--table", "--n", &range, "--angles", &samples.to_string(), "--format", "exr", "--out", out.to_str().unwrap()]);
        if ratio {
            a.push("--ratio".into());
        }
        let o = brdfnorm(&a);
        prop_assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
        let img = image::open(&out).expect("an EXR the image crate reads");
        prop_assert_eq!(img.width(), samples);
        prop_assert_eq!(img.height() as i64, rows);
        let pixels = img.to_rgba32f();
        for p in pixels.pixels() {
            prop_assert!(p[0].is_finite() && p[0] > 0.0, "{:?}", p);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3, ..ProptestConfig::default() })]

    /// The heavy commands, a few random cases each: their output directory is written and their
    /// JSON parses.
    #[test]
    fn bench_and_stability_write_their_outputs(
        lobe in prop::sample::select(LOBES.to_vec()),
        n in 0u32..200,
        digits in 5u32..60,
        method in prop::sample::select(vec!["exact", "closed-form", "gauss-legendre", "tanh-sinh"]),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let bench = dir.path().join("bench");
        let v = valid_json(&brdfnorm(&args(&["bench", "--lobe", lobe, "--n", &n.to_string(), "--digits", &digits.to_string(), "--method", method, "--repeats", "1", "--out", bench.to_str().unwrap(), "--json"])));
        prop_assert!(!v.as_array().unwrap().is_empty());
        prop_assert!(bench.join("points.json").is_file());
        let stab = dir.path().join("stab");
        let v = valid_json(&brdfnorm(&args(&["stability", "--lobe", lobe, "--out", stab.to_str().unwrap(), "--json"])));
        prop_assert!(!v.as_array().unwrap().is_empty());
        prop_assert!(stab.join("stability.csv").is_file());
    }
}
