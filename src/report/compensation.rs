//! Energy-compensation tables as a renderer loads them: JSON, CSV, GLSL, HLSL and WGSL arrays
//! with the grid in a comment and a sampling function, and a 32-bit float OpenEXR image (by the
//! `image` crate) whose row i is exponent i and whose column j is μⱼ = (j + ½)/K, the texel
//! centres, so that a linearly filtered texture lookup at (μ, (i + ½)/rows) interpolates in μ.

use serde::Serialize;

use super::Result;
use super::shader::literal32;
use crate::albedo::compensation::{Quantity, Table};

/// An output format of `albedo --table`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// One JSON document: the grid, the exponents and the rows.
    Json,
    /// One line per (n, μ).
    Csv,
    /// A GLSL array and `float NAME(int row, float mu)`.
    Glsl,
    /// An HLSL array and `float NAME(uint row, float mu)`.
    Hlsl,
    /// A WGSL array and `fn NAME(row: u32, mu: f32) -> f32`.
    Wgsl,
    /// A 32-bit float OpenEXR image, R = G = B = the entry.
    #[cfg(feature = "charts")]
    Exr,
}

impl Format {
    /// Whether the output is text (everything but EXR).
    pub fn is_text(self) -> bool {
        #[cfg(feature = "charts")]
        return self != Format::Exr;
        #[cfg(not(feature = "charts"))]
        true
    }
}

fn what(q: Quantity) -> &'static str {
    match q {
        Quantity::InverseEnergy => "1/E(alpha), the factor that gives the lobe albedo 1",
        Quantity::Ratio => "E(alpha)/E(0) = F(n)*E(alpha), the albedo of the normalized lobe",
    }
}

/// The base name of the table's identifiers, e.g. `BLINN_PHONG_BRDF_COMPENSATION`.
fn name(t: &Table) -> String {
    let q = match t.quantity {
        Quantity::InverseEnergy => "COMPENSATION",
        Quantity::Ratio => "ALBEDO",
    };
    format!("{}_{q}", t.lobe.name().to_uppercase().replace('-', "_"))
}

/// The table in a format; EXR is binary, everything else UTF-8 text.
///
/// # Errors
/// [`Error::Image`](super::Error::Image) if the EXR encoder fails.
pub fn render(t: &Table, format: Format) -> Result<Vec<u8>> {
    let rows = t.values.len();
    let k = t.mu.len();
    let name = name(t);
    let lower = name.to_lowercase();
    let head = format!(
        "// {}: {} for each exponent (row) and light direction (column)\n// row i: n = {}\n// column j: mu = cos(alpha) = (j + 0.5)/{k}, the texel centres of a {k}-texel row\n// each entry correctly rounded to f32 by brdfnorm\n",
        t.lobe,
        what(t.quantity),
        t.ns.join(", "),
    );
    let flat: Vec<String> = t
        .values
        .iter()
        .flat_map(|r| r.iter().map(|&v| literal32(v)))
        .collect();
    let lines = |suffix: &str, last_comma: bool| -> String {
        let mut out = Vec::new();
        for (i, row) in flat.chunks(k).enumerate() {
            let body: Vec<String> = row.iter().map(|l| format!("{l}{suffix}")).collect();
            let comma = if i + 1 < rows || last_comma { "," } else { "" };
            out.push(format!("    {}{comma} // n = {}", body.join(", "), t.ns[i]));
        }
        out.join("\n")
    };
    let len = rows * k;
    let text = match format {
        Format::Json => serde_json::to_string_pretty(t).expect("serializes") + "\n",
        Format::Csv => {
            let mut s = String::from("n,mu,value\n");
            for (i, row) in t.values.iter().enumerate() {
                for (j, v) in row.iter().enumerate() {
                    s.push_str(&format!("{},{},{}\n", t.ns[i], t.mu[j], literal32(*v)));
                }
            }
            s
        }
        Format::Glsl => {
            let sample = if k == 1 {
                format!("    return {name}[row];")
            } else {
                format!(
                    "    float x = clamp(mu * {k}.0 - 0.5, 0.0, {}.0);\n    \
                     int j = min(int(x), {});\n    \
                     int base = row * {k};\n    \
                     return mix({name}[base + j], {name}[base + j + 1], x - float(j));",
                    k - 1,
                    k - 2
                )
            };
            format!(
                "{head}const int {name}_ROWS = {rows};\nconst int {name}_SAMPLES = {k};\n\
                 const float {name}[{len}] = float[{len}](\n{}\n);\n\n\
                 // The entry of `row` at mu = cos(alpha) in (0, 1], linear in mu between texel centres.\n\
                 float {lower}(int row, float mu) {{\n{sample}\n}}\n",
                lines("", false)
            )
        }
        Format::Hlsl => {
            let sample = if k == 1 {
                format!("    return {name}[row];")
            } else {
                format!(
                    "    float x = clamp(mu * {k}.0 - 0.5, 0.0, {}.0);\n    \
                     uint j = min((uint)x, {}u);\n    \
                     uint base = row * {k}u;\n    \
                     return lerp({name}[base + j], {name}[base + j + 1], x - (float)j);",
                    k - 1,
                    k - 2
                )
            };
            format!(
                "{head}static const uint {name}_ROWS = {rows};\nstatic const uint {name}_SAMPLES = {k};\n\
                 static const float {name}[{len}] = {{\n{}\n}};\n\n\
                 // The entry of `row` at mu = cos(alpha) in (0, 1], linear in mu between texel centres.\n\
                 float {lower}(uint row, float mu) {{\n{sample}\n}}\n",
                lines("f", false)
            )
        }
        Format::Wgsl => {
            let last = k.saturating_sub(2);
            let sample = if k == 1 {
                format!("    return {name}[row];")
            } else {
                format!(
                    "    let x = clamp(mu * {k}.0 - 0.5, 0.0, {}.0);\n    \
                     let j = min(u32(x), {last}u);\n    \
                     let f = x - f32(j);\n    \
                     let base = row * {k}u;\n    \
                     return mix({name}[base + j], {name}[base + j + 1u], f);",
                    k - 1
                )
            };
            format!(
                "{head}const {name}_ROWS: u32 = {rows}u;\nconst {name}_SAMPLES: u32 = {k}u;\n\
                 var<private> {name}: array<f32, {len}> = array<f32, {len}>(\n{}\n);\n\n\
                 // The entry of `row` at mu = cos(alpha) in (0, 1], linear in mu between texel centres.\n\
                 fn {lower}(row: u32, mu: f32) -> f32 {{\n{sample}\n}}\n",
                lines("f", false)
            )
        }
        #[cfg(feature = "charts")]
        Format::Exr => return exr(t),
    };
    Ok(text.into_bytes())
}

#[cfg(feature = "charts")]
fn exr(t: &Table) -> Result<Vec<u8>> {
    use super::Error;
    let (w, h) = (t.mu.len() as u32, t.values.len() as u32);
    let pixels: Vec<f32> = t
        .values
        .iter()
        .flat_map(|r| r.iter().flat_map(|&v| [v, v, v]))
        .collect();
    let img = image::Rgb32FImage::from_raw(w, h, pixels).ok_or(Error::Image(
        "the pixel buffer does not match the table's size".into(),
    ))?;
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::OpenExr)
        .map_err(|e| Error::Image(e.to_string()))?;
    Ok(out.into_inner())
}
