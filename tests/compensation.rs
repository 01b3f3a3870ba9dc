//! Energy-compensation tables: every format written from one table, the EXR read back and
//! compared bit for bit with the JSON, the GLSL and WGSL compiled and validated by naga with
//! their sampling function used, and entries checked against computations that are not the
//! table's route (the recurrence at 256 bits for integer Phong n, the slow double integral for
//! Blinn–Phong, mpmath's Mallett–Yuksel value) and against the exact 1/π of Lambert.

use brdfnorm::albedo::compensation::{Quantity, Table, table};
use brdfnorm::albedo::{phong, secondary};
use brdfnorm::lobe::Lobe;
use brdfnorm::numeric::Ball;
use brdfnorm::report::compensation::{Format, render};
use naga::valid::{Capabilities, ValidationFlags, Validator};
use rug::{Float, Rational};

fn small(lobe: Lobe, quantity: Quantity) -> Table {
    let ns: Vec<(Rational, String)> = [0, 1, 2, 7, 64]
        .iter()
        .map(|&k| (Rational::from(k), k.to_string()))
        .collect();
    table(lobe, &ns, 16, quantity, &|| {}).unwrap()
}

fn f32_of(v: &Float) -> f32 {
    // A 256-bit value rounded to f32: the double rounding through f64 cannot matter unless the
    // value sits within 2⁻⁵³ of an f32 midpoint, which the assertion would show as a mismatch.
    v.to_f32()
}

#[test]
fn entries_are_the_correctly_rounded_values_of_other_routes() {
    // Phong, integer n: 1/E by the recurrence at 256 bits.
    let t = small(Lobe::PhongBrdf, Quantity::InverseEnergy);
    for (i, n) in [0u32, 1, 2, 7, 64].iter().enumerate() {
        for (j, mu) in t.mu.iter().enumerate() {
            let alpha = Float::with_val(320, Float::with_val(320, *mu).acos_ref());
            let e = phong::closed(Lobe::PhongBrdf, *n, &Ball::exact(alpha), 256).mid();
            let want = f32_of(&Float::with_val(256, e.recip_ref()));
            assert_eq!(
                t.values[i][j].to_bits(),
                want.to_bits(),
                "n = {n} mu = {mu}"
            );
        }
    }
    // Lambert: exactly 1/π, and a ratio of exactly 1.
    let t = small(Lobe::BlinnPhongBrdf, Quantity::Ratio);
    assert!(t.values[0].iter().all(|&v| v == 1.0));
    let t = small(Lobe::BlinnPhongBrdf, Quantity::InverseEnergy);
    assert!(
        t.values[0]
            .iter()
            .all(|&v| v == std::f32::consts::FRAC_1_PI)
    );
    // Blinn–Phong: a few entries against the double integral over V at 96 bits (whose nested
    // tanh–sinh is too slow for the sharp n = 64).
    for (i, j) in [(1usize, 0usize), (2, 8), (3, 7)] {
        let n = [0, 1, 2, 7, 64][i];
        let alpha = Float::with_val(160, Float::with_val(160, t.mu[j]).acos_ref());
        let (e, err) = secondary(Lobe::BlinnPhongBrdf, &Float::with_val(96, n), &alpha).unwrap();
        assert!(err < 1e-20);
        let want = f32_of(&Float::with_val(96, e.recip_ref()));
        assert_eq!(
            t.values[i][j].to_bits(),
            want.to_bits(),
            "n = {n} mu = {}",
            t.mu[j]
        );
    }
}

#[test]
fn the_exr_reads_back_as_the_json() {
    let t = small(Lobe::BlinnPhongBrdf, Quantity::InverseEnergy);
    let json: serde_json::Value =
        serde_json::from_slice(&render(&t, Format::Json).unwrap()).unwrap();
    let exr = render(&t, Format::Exr).unwrap();
    let img = image::load_from_memory_with_format(&exr, image::ImageFormat::OpenExr)
        .unwrap()
        .into_rgb32f();
    assert_eq!((img.width(), img.height()), (16, 5));
    for (i, row) in json["values"].as_array().unwrap().iter().enumerate() {
        for (j, v) in row.as_array().unwrap().iter().enumerate() {
            let want = v.as_f64().unwrap() as f32;
            let px = img.get_pixel(j as u32, i as u32);
            assert!(
                px.0.iter().all(|c| c.to_bits() == want.to_bits()),
                "({i}, {j})"
            );
            assert_eq!(want.to_bits(), t.values[i][j].to_bits());
        }
    }
    // The CSV carries the same entries.
    let csv = String::from_utf8(render(&t, Format::Csv).unwrap()).unwrap();
    assert_eq!(csv.lines().count(), 1 + 5 * 16);
    let last = csv.lines().last().unwrap();
    assert!(last.starts_with("64,0.96875,"), "{last}");
    assert_eq!(
        last.rsplit(',').next().unwrap().parse::<f32>().unwrap(),
        t.values[4][15]
    );
}

fn validate(module: &naga::Module, what: &str) {
    Validator::new(ValidationFlags::all(), Capabilities::all())
        .validate(module)
        .unwrap_or_else(|e| panic!("{what}: naga rejects the module: {e:?}"));
}

#[test]
fn the_shader_tables_compile_and_sample() {
    for k in [1usize, 16] {
        let ns: Vec<(Rational, String)> = [1, 2]
            .iter()
            .map(|&n| (Rational::from(n), n.to_string()))
            .collect();
        let t = table(Lobe::BlinnPhong, &ns, k, Quantity::Ratio, &|| {}).unwrap();
        let g = String::from_utf8(render(&t, Format::Glsl).unwrap()).unwrap();
        let src = format!(
            "#version 450\n{g}\nlayout(location = 0) in float mu;\nlayout(location = 0) out vec4 color;\nvoid main() {{\n    color = vec4(blinn_phong_albedo(1, mu));\n}}\n"
        );
        let m = naga::front::glsl::Frontend::default()
            .parse(
                &naga::front::glsl::Options::from(naga::ShaderStage::Fragment),
                &src,
            )
            .unwrap_or_else(|e| panic!("GLSL does not parse: {e:?}\n{src}"));
        validate(&m, "GLSL");
        let w = String::from_utf8(render(&t, Format::Wgsl).unwrap()).unwrap();
        let src = format!(
            "{w}\n@fragment\nfn main(@location(0) mu: f32) -> @location(0) vec4<f32> {{\n    return vec4<f32>(blinn_phong_albedo(1u, mu));\n}}\n"
        );
        let m = naga::front::wgsl::parse_str(&src)
            .unwrap_or_else(|e| panic!("WGSL does not parse: {}\n{src}", e.emit_to_string(&src)));
        validate(&m, "WGSL");
        let h = String::from_utf8(render(&t, Format::Hlsl).unwrap()).unwrap();
        assert!(
            h.contains("static const float BLINN_PHONG_ALBEDO[")
                && h.contains("float blinn_phong_albedo(uint row, float mu)")
        );
    }
}

#[test]
fn mallett_yuksel_reference_entry() {
    // 1/E(α) for phong at n = 2.5 and cos α = 0.96875 (α ≈ 14.36°) against the f32 rounding of the
    // route-independent integral in R's frame at 128 bits.
    let t = table(
        Lobe::Phong,
        &[("5/2".parse().unwrap(), "2.5".into())],
        16,
        Quantity::InverseEnergy,
        &|| {},
    )
    .unwrap();
    let alpha = Float::with_val(192, Float::with_val(192, 0.96875).acos_ref());
    let (e, err) = phong::r_frame(Lobe::Phong, &Float::with_val(128, 2.5), &alpha).unwrap();
    assert!(err < 1e-30);
    assert_eq!(
        t.values[0][15],
        f32_of(&Float::with_val(128, e.recip_ref()))
    );
}

#[test]
fn bad_tables_are_refused() {
    let ns = [(Rational::from(1), "1".to_string())];
    assert!(table(Lobe::Phong, &ns, 0, Quantity::Ratio, &|| {}).is_err());
    assert!(table(Lobe::Phong, &ns, 5000, Quantity::Ratio, &|| {}).is_err());
    let bad = [(Rational::from(-1), "-1".to_string())];
    let e = table(Lobe::PhongBrdf, &bad, 4, Quantity::Ratio, &|| {}).unwrap_err();
    assert!(e.is_bad_input());
}
