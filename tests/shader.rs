//! Shader and source constants: golden files for every format (regenerate with
//! `BRDFNORM_BLESS=1 ./test.sh`), literals that read back as the correctly rounded value, and the
//! command line's errors.

use std::path::Path;
use std::process::Command;

use brdfnorm::lobe::{Exponent, Lobe};
use brdfnorm::numeric::binary::Binary;
use brdfnorm::report::shader::{self, Format};

fn golden(name: &str, got: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden/shader")
        .join(name);
    if std::env::var_os("BRDFNORM_BLESS").is_some() {
        std::fs::write(&path, got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path)
        .unwrap_or_else(|_| panic!("{} missing: run BRDFNORM_BLESS=1 ./test.sh", path.display()));
    assert_eq!(got, want, "{name} differs from its golden file");
}

#[test]
fn every_format_matches_its_golden_file() {
    let n = Exponent::from_integer(37);
    let c = brdfnorm::lobe::constants::constant_for(Lobe::BlinnPhongBrdf, "37", &n).unwrap();
    for (format, ty, name) in [
        (Format::Glsl, Binary::F32, "bp-brdf-37.glsl"),
        (Format::Glsl, Binary::F64, "bp-brdf-37-f64.glsl"),
        (Format::Hlsl, Binary::F32, "bp-brdf-37.hlsl"),
        (Format::Wgsl, Binary::F32, "bp-brdf-37.wgsl"),
        (Format::Rust, Binary::F32, "bp-brdf-37.rs.txt"),
        (Format::Json, Binary::F32, "bp-brdf-37.json"),
        (Format::F32, Binary::F32, "bp-brdf-37.f32.txt"),
    ] {
        golden(
            name,
            &shader::constant(shader::Target::new(format, ty).unwrap(), &c),
        );
    }
    let rows = brdfnorm::lobe::constants::table(Lobe::BlinnPhongBrdf, 0, 7).unwrap();
    for (format, name) in [
        (Format::Glsl, "bp-brdf-table.glsl"),
        (Format::Hlsl, "bp-brdf-table.hlsl"),
        (Format::Wgsl, "bp-brdf-table.wgsl"),
        (Format::Rust, "bp-brdf-table.rs.txt"),
    ] {
        golden(
            name,
            &shader::table(
                shader::Target::new(format, Binary::F32).unwrap(),
                Lobe::BlinnPhongBrdf,
                0,
                &rows,
            ),
        );
    }
}

#[test]
fn literals_read_back_as_the_rounded_values() {
    for lobe in Lobe::ALL {
        let rows = brdfnorm::lobe::constants::table(lobe, 0, 300).unwrap();
        for &(x, y) in &rows {
            let l = shader::literal32(x);
            assert_eq!(l.parse::<f32>().unwrap(), x, "{l}");
            assert!(
                l.contains('.') || l.contains('e'),
                "{l} is not a float literal"
            );
            assert_eq!(shader::literal64(y).parse::<f64>().unwrap(), y);
        }
        // Bit for bit against F(n) typed in here from the closed forms and evaluated at 256 bits
        // (rug rounds that once to f32 and once to f64): a constant one ulp off fails.
        for (k, (x, y)) in rows.iter().enumerate() {
            let f = factor_256(lobe, k as u32);
            assert_eq!(x.to_bits(), f.to_f32().to_bits(), "{lobe} n = {k}: f32 {x}");
            assert_eq!(y.to_bits(), f.to_f64().to_bits(), "{lobe} n = {k}: f64 {y}");
        }
    }
    assert_eq!(shader::literal32(1.0), "1.0");
    assert_eq!(
        shader::identifier(Lobe::Phong, &rug::Rational::from((-1, 2))),
        "PHONG_NORM_M1_OVER_2"
    );
}

#[test]
fn every_exponent_has_its_own_name_and_every_spelling_the_same() {
    // The collision: n = 1/3 and n = 1.3 were both BLINN_PHONG_BRDF_NORM_1_3.
    let name = |n: &str| {
        let e: brdfnorm::lobe::Exponent = n.parse().unwrap();
        shader::identifier(Lobe::BlinnPhongBrdf, e.value())
    };
    let typed = [
        "1/3", "1.3", "1e-3", "-2", "2", "13/10", "0.5", "1/2", "-0.5", "10/3",
    ];
    let mut seen: std::collections::BTreeMap<String, rug::Rational> = Default::default();
    for n in typed {
        let e: brdfnorm::lobe::Exponent = n.parse().unwrap();
        let id = name(n);
        assert!(shader::valid_identifier(&id), "{id}");
        if let Some(v) = seen.insert(id.clone(), e.value().clone()) {
            assert_eq!(&v, e.value(), "{id} names two exponents");
        }
    }
    assert_eq!(name("1.3"), name("13/10"));
    assert_eq!(name("0.5"), name("1/2"));
    assert_ne!(name("1/3"), name("1.3"));
    assert_ne!(name("0.5"), name("-0.5"));
}

#[test]
fn the_glsl_table_has_no_trailing_comma_and_wgsl_refuses_f64() {
    let rows = brdfnorm::lobe::constants::table(Lobe::Phong, 0, 2).unwrap();
    let glsl = shader::table(
        shader::Target::new(Format::Glsl, Binary::F32).unwrap(),
        Lobe::Phong,
        0,
        &rows,
    );
    assert!(glsl.contains("float[3](") && !glsl.contains("f, //"));
    let last = glsl.lines().rev().nth(1).unwrap();
    assert!(
        !last.split("//").next().unwrap().trim_end().ends_with(','),
        "{last}"
    );
    assert!(shader::Target::new(Format::Wgsl, Binary::F64).is_err());
    assert!(brdfnorm::lobe::constants::table(Lobe::Phong, 0, 2_000_000).is_err());
}

fn brdfnorm(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn the_command_line_prints_constants_and_rejects_bad_requests() {
    let out = brdfnorm(&[
        "factor",
        "blinn-phong-brdf",
        "--n",
        "37",
        "--format",
        "glsl",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.ends_with("const float BLINN_PHONG_BRDF_NORM_37 = 1.7195185;\n"),
        "{text}"
    );
    let out = brdfnorm(&[
        "factor",
        "blinn-phong-brdf",
        "--n",
        "37",
        "--format",
        "wgsl",
        "--type",
        "f64",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    let out = brdfnorm(&["factor", "phong", "--table", "5..=1", "--format", "json"]);
    assert_eq!(out.status.code(), Some(2));
    let out = brdfnorm(&["factor", "phong", "--n", "-3", "--format", "f32"]);
    assert_eq!(out.status.code(), Some(2));
    let out = brdfnorm(&["approx", "blinn-phong-brdf"]);
    assert!(out.status.success());
    assert!(
        String::from_utf8(out.stdout)
            .unwrap()
            .contains("+7.520116% at n = 8.763741419")
    );
    // stability refuses an output path that is a file.
    let file = std::env::temp_dir().join(format!("brdfnorm-stab-{}", std::process::id()));
    std::fs::write(&file, "x").unwrap();
    let out = brdfnorm(&[
        "stability",
        "--lobe",
        "phong",
        "--out",
        file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_file(&file).unwrap();
}

/// F(n) for n ≥ 0 at 256 bits, from the formulas of docs/math.md, independently of the library.
fn factor_256(lobe: Lobe, n: u32) -> rug::Float {
    use rug::Float;
    use rug::float::Constant;
    let p = 256;
    let pi = Float::with_val(p, Constant::Pi);
    let nf = Float::with_val(p, n);
    let exp2 = |e: &Float| Float::with_val(p, e.exp2_ref());
    match lobe {
        Lobe::Phong => Float::with_val(p, &nf + 1u32) / (pi * 2u32),
        Lobe::PhongBrdf => Float::with_val(p, &nf + 2u32) / (pi * 2u32),
        Lobe::BlinnPhongBrdf => {
            let num = Float::with_val(p, &nf + 2u32) * Float::with_val(p, &nf + 4u32);
            let den = (exp2(&(-Float::with_val(p, &nf / 2u32))) + &nf) * pi * 8u32;
            num / den
        }
        Lobe::BlinnPhong => {
            let e = exp2(&Float::with_val(p, -Float::with_val(p, &nf + 2u32) / 2u32));
            Float::with_val(p, &nf + 2u32) / (Float::with_val(p, 1u32 - e) * pi * 8u32)
        }
    }
}
