//! Shader and source constants: F(n) correctly rounded to the target type, printed as the
//! shortest literal that reads back as that value, with the exact value in a comment.
//!
//! Comments are ASCII (`pi`, `sqrt(2)`): GLSL restricts the source character set.

use serde::Serialize;

use super::{Error, Result};
use crate::lobe::Lobe;
use crate::lobe::constants::Constant;
use crate::numeric::binary::Binary;

/// An output format of `brdfnorm factor`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// The f32 value alone.
    F32,
    /// The f64 value alone.
    F64,
    /// A GLSL `const float` (or `double`).
    Glsl,
    /// An HLSL `static const float` (or `double`).
    Hlsl,
    /// A WGSL `const` (f32 only: WGSL has no f64).
    Wgsl,
    /// A Rust `pub const`.
    Rust,
    /// One JSON document.
    Json,
}

/// π, √2, ·, − and ln written in ASCII.
pub fn ascii(s: &str) -> String {
    s.replace('π', "pi")
        .replace("√2", "sqrt(2)")
        .replace('·', "*")
        .replace('−', "-")
        .replace("ln 2", "ln(2)")
        .chars()
        .map(|c| if c.is_ascii() { c } else { '?' })
        .collect()
}

/// The shortest decimal that reads back as v (Rust's round-trip formatting), with a decimal
/// point or an exponent so that every target language reads a float.
pub fn literal32(v: f32) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'E']) || !v.is_finite() {
        s
    } else {
        s + ".0"
    }
}

/// As [`literal32`], for f64.
pub fn literal64(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'E']) || !v.is_finite() {
        s
    } else {
        s + ".0"
    }
}

/// The constant's name, made from the exponent's exact value so that two exponents never share
/// one and two spellings of one exponent (`0.5`, `1/2`) give the same: `BLINN_PHONG_BRDF_NORM_37`,
/// `…_NORM_M2` for −2, `…_NORM_1_OVER_3` for 1/3, `…_NORM_13_OVER_10` for 1.3.
///
/// ```
/// use brdfnorm::lobe::Lobe;
/// use brdfnorm::report::shader::identifier;
/// use rug::Rational;
/// let id = |n: Rational| identifier(Lobe::BlinnPhongBrdf, &n);
/// assert_eq!(id(Rational::from(37)), "BLINN_PHONG_BRDF_NORM_37");
/// assert_eq!(id(Rational::from((1, 3))), "BLINN_PHONG_BRDF_NORM_1_OVER_3");
/// assert_eq!(id(Rational::from((13, 10))), "BLINN_PHONG_BRDF_NORM_13_OVER_10");
/// assert_eq!(id(Rational::from((-1, 1000))), "BLINN_PHONG_BRDF_NORM_M1_OVER_1000");
/// ```
pub fn identifier(lobe: Lobe, n: &rug::Rational) -> String {
    let sign = if n.cmp0().is_lt() { "M" } else { "" };
    let p = n.numer().clone().abs();
    let value = if *n.denom() == 1 {
        format!("{sign}{p}")
    } else {
        format!("{sign}{p}_OVER_{}", n.denom())
    };
    format!(
        "{}_NORM_{value}",
        lobe.name().to_uppercase().replace('-', "_")
    )
}

/// Whether `name` can name a constant in every target language: an ASCII letter or `_`, then
/// letters, digits and `_`, and not only underscores.
pub fn valid_identifier(name: &str) -> bool {
    let mut cs = name.chars();
    cs.next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && name.chars().any(|c| c != '_')
}

fn formula(lobe: Lobe) -> &'static str {
    match lobe {
        Lobe::Phong => "(n+1)/(2*pi)",
        Lobe::PhongBrdf => "(n+2)/(2*pi)",
        Lobe::BlinnPhongBrdf => "(n+2)(n+4)/(8*pi*(2^(-n/2)+n))",
        Lobe::BlinnPhong => "(n+2)/(8*pi*(1-2^(-(n+2)/2)))",
    }
}

fn header(c: &Constant, ty: Binary) -> String {
    format!(
        "// {} normalization F(n) = {} at n = {}\n// exact: {} = {}...\n// correctly rounded to {} by brdfnorm\n",
        c.lobe,
        formula(c.lobe),
        c.n,
        ascii(&c.exact),
        c.digits,
        ty.name()
    )
}

/// A format and a precision that go together: every source format at f32, and every one but
/// WGSL (which has no 64-bit float) at f64.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Target {
    format: Format,
    ty: Binary,
}

impl Target {
    /// `format` at precision `ty` (the precision of a source constant; F32, F64 and JSON carry
    /// both values whatever `ty` says).
    ///
    /// # Errors
    /// [`Error::WgslHasNoF64`].
    ///
    /// ```
    /// use brdfnorm::numeric::binary::Binary;
    /// use brdfnorm::report::shader::{Format, Target};
    /// assert!(Target::new(Format::Wgsl, Binary::F32).is_ok());
    /// assert!(Target::new(Format::Wgsl, Binary::F64).is_err());
    /// ```
    pub fn new(format: Format, ty: Binary) -> Result<Target> {
        if format == Format::Wgsl && ty == Binary::F64 {
            return Err(Error::WgslHasNoF64);
        }
        Ok(Target { format, ty })
    }
}

/// The constant in the target's format and precision, named by [`identifier`].
pub fn constant(target: Target, c: &Constant) -> String {
    constant_named(target, c, None)
}

/// [`constant`] with the name chosen (`--name`; check it with [`valid_identifier`]).
pub fn constant_named(target: Target, c: &Constant, name: Option<&str>) -> String {
    let Target { format, ty } = target;
    let id = name.map_or_else(|| identifier(c.lobe, &c.value), str::to_string);
    let (l32, l64) = (literal32(c.f32), literal64(c.f64));
    let f64 = ty == Binary::F64;
    match format {
        Format::F32 => format!("{l32}\n"),
        Format::F64 => format!("{l64}\n"),
        Format::Json => serde_json::to_string_pretty(c).expect("serializes") + "\n",
        Format::Glsl if f64 => format!("{}const double {id} = {l64}LF;\n", header(c, ty)),
        Format::Glsl => format!("{}const float {id} = {l32};\n", header(c, ty)),
        Format::Hlsl if f64 => format!("{}static const double {id} = {l64}L;\n", header(c, ty)),
        Format::Hlsl => format!("{}static const float {id} = {l32}f;\n", header(c, ty)),
        // Target::new admits WGSL at f32 only.
        Format::Wgsl => format!("{}const {id}: f32 = {l32}f;\n", header(c, ty)),
        Format::Rust if f64 => format!("{}pub const {id}: f64 = {l64};\n", header(c, ty)),
        Format::Rust => format!("{}pub const {id}: f32 = {l32};\n", header(c, ty)),
    }
}

/// A lookup table F(a), …, F(b) in the target's format: index i holds n = a + i; the array is
/// `<LOBE>_NORM`.
pub fn table(target: Target, lobe: Lobe, a: i64, rows: &[(f32, f64)]) -> String {
    table_named(target, lobe, a, rows, None)
}

/// [`table`] with the array's name chosen (`--name`).
pub fn table_named(
    target: Target,
    lobe: Lobe,
    a: i64,
    rows: &[(f32, f64)],
    name: Option<&str>,
) -> String {
    let Target { format, ty } = target;
    let len = rows.len();
    let b = a + len as i64 - 1;
    let name = name.map_or_else(
        || format!("{}_NORM", lobe.name().to_uppercase().replace('-', "_")),
        str::to_string,
    );
    let f64 = ty == Binary::F64;
    let lits: Vec<String> = rows
        .iter()
        .map(|&(x, y)| if f64 { literal64(y) } else { literal32(x) })
        .collect();
    let head = format!(
        "// {lobe} normalization F(n) = {} for n = {a}..={b}: index i holds n = {a} + i\n// each entry correctly rounded to {} by brdfnorm\n",
        formula(lobe),
        ty.name()
    );
    let list = |suffix: &str| -> String {
        lits.iter()
            .enumerate()
            .map(|(i, l)| format!("    {l}{suffix}, // n = {}", a + i as i64))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let strip_last_comma = |s: String| -> String {
        // GLSL array constructors take no trailing comma.
        match s.rfind(", //") {
            Some(i) => format!("{} //{}", &s[..i], &s[i + 4..]),
            None => s,
        }
    };
    match format {
        Format::F32 | Format::F64 => rows
            .iter()
            .enumerate()
            .map(|(i, &(x, y))| {
                let v = if format == Format::F64 {
                    literal64(y)
                } else {
                    literal32(x)
                };
                format!("{} {v}\n", a + i as i64)
            })
            .collect(),
        Format::Json => {
            #[derive(Serialize)]
            struct T<'a> {
                lobe: Lobe,
                from: i64,
                to: i64,
                r#type: &'a str,
                values: Vec<f64>,
            }
            let values = rows
                .iter()
                .map(|&(x, y)| if f64 { y } else { f64::from(x) })
                .collect();
            serde_json::to_string_pretty(&T {
                lobe,
                from: a,
                to: b,
                r#type: ty.name(),
                values,
            })
            .expect("serializes")
                + "\n"
        }
        Format::Glsl => {
            let t = if f64 { "double" } else { "float" };
            let s = if f64 { "LF" } else { "" };
            format!(
                "{head}const {t} {name}[{len}] = {t}[{len}](\n{}\n);\n",
                strip_last_comma(list(s))
            )
        }
        Format::Hlsl => {
            let (t, s) = if f64 { ("double", "L") } else { ("float", "f") };
            format!(
                "{head}static const {t} {name}[{len}] = {{\n{}\n}};\n",
                list(s)
            )
        }
        // Target::new admits WGSL at f32 only.
        Format::Wgsl => format!(
            "{head}const {name} = array<f32, {len}>(\n{}\n);\n",
            list("f")
        ),
        Format::Rust => {
            let t = if f64 { "f64" } else { "f32" };
            format!(
                "{head}pub const {name}: [{t}; {len}] = [\n{}\n];\n",
                list("")
            )
        }
    }
}
