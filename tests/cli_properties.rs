//! Random inputs for the commands a user types most: every valid request exits 0 with output
//! that parses (JSON through serde_json, shader source through naga's GLSL and WGSL front ends),
//! and every invalid one exits 2 with one `brdfnorm:` line — never a panic, never exit 0 with
//! nothing.

use proptest::prelude::*;
use std::process::{Command, Output};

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
}
