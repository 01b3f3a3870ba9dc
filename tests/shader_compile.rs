//! Every emitted GLSL and WGSL constant and table, compiled by a real shader front end (naga) and
//! validated, with the literal the compiler reads compared to the correctly rounded value.
//!
//! Not compiled, and text-checked only (tests/shader.rs and its golden files): HLSL, for which naga
//! has no front end; and GLSL at f64, whose `double` literals need the `LF` suffix (without it
//! the literal is a float and is rounded to f32 first), which naga's GLSL preprocessor does not
//! read (`NotSupported64BitLiteral`). The f64 GLSL differs from the compiled f32 GLSL only in the
//! type name and that suffix, which the golden files pin.

use brdfnorm::lobe::constants::{constant_for, table};
use brdfnorm::lobe::{Exponent, Lobe};
use brdfnorm::numeric::binary::Binary;
use brdfnorm::report::shader::{self, Format, Target, identifier};
use naga::valid::{Capabilities, ValidationFlags, Validator};
use naga::{Expression, Literal, Module};

fn validate(module: &Module, what: &str) {
    Validator::new(ValidationFlags::all(), Capabilities::all())
        .validate(module)
        .unwrap_or_else(|e| panic!("{what}: naga rejects the module: {e:?}"));
}

fn glsl(body: &str, use_expr: &str) -> Module {
    let src = format!(
        "#version 450\n{body}\nlayout(location = 0) out vec4 color;\nvoid main() {{\n    color = vec4(float({use_expr}));\n}}\n"
    );
    naga::front::glsl::Frontend::default()
        .parse(
            &naga::front::glsl::Options::from(naga::ShaderStage::Fragment),
            &src,
        )
        .unwrap_or_else(|e| panic!("GLSL does not parse: {e:?}\n{src}"))
}

fn wgsl(body: &str, use_expr: &str) -> Module {
    let src = format!(
        "{body}\n@fragment\nfn main() -> @location(0) vec4<f32> {{\n    return vec4<f32>({use_expr});\n}}\n"
    );
    naga::front::wgsl::parse_str(&src)
        .unwrap_or_else(|e| panic!("WGSL does not parse: {}\n{src}", e.emit_to_string(&src)))
}

/// The value of the named module-scope constant, as the compiler reads it.
fn constant(module: &Module, name: &str) -> Option<f64> {
    let (_, c) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))?;
    match module.global_expressions[c.init] {
        Expression::Literal(Literal::F32(v)) => Some(f64::from(v)),
        Expression::Literal(Literal::F64(v)) => Some(v),
        Expression::Literal(Literal::AbstractFloat(v)) => Some(v),
        _ => None,
    }
}

const LOBES_AND_NS: [(Lobe, &str); 8] = [
    (Lobe::Phong, "0"),
    (Lobe::PhongBrdf, "10"),
    (Lobe::BlinnPhongBrdf, "37"),
    (Lobe::BlinnPhongBrdf, "-2"),
    (Lobe::BlinnPhongBrdf, "2.5"),
    (Lobe::BlinnPhong, "-2"),
    (Lobe::BlinnPhong, "1000"),
    (Lobe::Phong, "1/3"),
];

/// Each constant of [`LOBES_AND_NS`] in `format`, compiled by `compile`, validated, and read
/// back as the correctly rounded f32.
fn constants_compile(format: Format, compile: fn(&str, &str) -> Module) {
    for (lobe, n) in LOBES_AND_NS {
        let e: Exponent = n.parse().unwrap();
        let c = constant_for(lobe, n, &e).unwrap();
        let id = identifier(lobe, e.value());
        let text = shader::constant(Target::new(format, Binary::F32).unwrap(), &c);
        let m = compile(&text, &id);
        validate(&m, &format!("{format:?} {lobe} n = {n}"));
        let v = constant(&m, &id).unwrap_or_else(|| panic!("{id} is not a literal in\n{text}"));
        assert_eq!(
            v,
            f64::from(c.f32),
            "{format:?} {lobe} n = {n}: the compiler reads {v}"
        );
    }
}

#[test]
fn glsl_constants_compile_and_keep_their_value() {
    constants_compile(Format::Glsl, glsl);
}

#[test]
fn wgsl_constants_compile_and_keep_their_value() {
    constants_compile(Format::Wgsl, wgsl);
}

#[test]
fn tables_compile_in_glsl_and_wgsl() {
    for lobe in Lobe::ALL {
        let (a, b) = if lobe.convergence_bound().is_some() {
            (0, 63)
        } else {
            (-8, 255)
        };
        let rows = table(lobe, a, b).unwrap();
        let name = format!("{}_NORM", lobe.name().to_uppercase().replace('-', "_"));
        let text = shader::table(
            Target::new(Format::Glsl, Binary::F32).unwrap(),
            lobe,
            a,
            &rows,
        );
        validate(
            &glsl(&text, &format!("{name}[3]")),
            &format!("{lobe} GLSL table"),
        );
        let text = shader::table(
            Target::new(Format::Wgsl, Binary::F32).unwrap(),
            lobe,
            a,
            &rows,
        );
        let m = wgsl(&text, &format!("{name}[3]"));
        validate(&m, &format!("{lobe} WGSL table"));
    }
}

#[test]
fn the_front_end_rejects_a_broken_shader() {
    // The check can fail: a constant with a missing semicolon and one of the wrong type.
    let src = "#version 450\nconst float X = 1.5\nvoid main() {}\n";
    assert!(
        naga::front::glsl::Frontend::default()
            .parse(
                &naga::front::glsl::Options::from(naga::ShaderStage::Fragment),
                src
            )
            .is_err()
    );
    assert!(naga::front::wgsl::parse_str("const X: f32 = 1.5lf;").is_err());
}
