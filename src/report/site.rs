//! `brdfnorm doc`: the generated, verified documentation site, in Markdown with GitHub math.
//!
//! Every page is computed when it is written — derivations performed and checked by the kernel,
//! factors from the exact routes, constants correctly rounded, approximation errors located — and
//! nothing on it depends on time or machine, so regenerating it is byte-for-byte reproducible
//! (`tests/site.rs` holds the committed `docs/site/` to that).

use std::fmt::Write as _;

use super::math_box::{MathBox, MathMap, Prose, mathml_element, record};
use super::{Error, Result};
use crate::derivation::builtin::derivation;
use crate::derivation::check::{CheckConfig, check};
use crate::lobe::{Exponent, Lobe, closed};
use crate::lobe::{Quantity, binary, digits};
use crate::numeric::binary::Binary;
use crate::report::shader;
use crate::study::approximations;

/// One generated page: its path relative to the site root, and its text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Page {
    /// e.g. `lobes/phong.md`.
    pub path: String,
    /// The Markdown.
    pub text: String,
    /// Every formula of the Markdown, by its LaTeX: the HTML backend writes MathML from these
    /// boxes (a formula missing here is an error, never translated from its LaTeX).
    pub math: MathMap,
}

/// The committed bench run the speed page is drawn from (docs/bench/points.json), built in so
/// that the site can be generated from any directory and by an installed binary.
pub const BENCH_DATA: &str = include_str!("../../docs/bench/points.json");

/// A lobe as its pages introduce it, all from the checked derivation: the lobe at L = N (the
/// integrand of the definition), the derived factor, and the exponents it holds for.
struct Header {
    lobe: MathBox,
    factor: MathBox,
    domain: Prose,
}

/// What the index takes from a lobe's checked derivation, and the lobe's page.
struct LobeSection {
    lobe: Lobe,
    steps: usize,
    header: Header,
    summary: Prose,
    page: Page,
}

fn header(lobe: Lobe, r: &crate::derivation::check::ChainReport) -> Header {
    use super::math_box::Op;
    use super::typeset::{text_box, typeset};
    use crate::derivation::parser::{Ast, parse_expr};
    let first = r.steps.first().map(|s| s.expr.as_str()).unwrap_or("");
    let lobe_box = match parse_expr(first) {
        Ok(Ast::Hemisphere(body)) => typeset(&body),
        _ => text_box(first),
    };
    use super::typeset::n_relation;
    let n = || MathBox::letter("n");
    let mut domain = Prose::default();
    let ln2 = MathBox::Apply {
        func: "ln",
        power: None,
        arg: Box::new(MathBox::Num("2".into())),
    };
    match lobe {
        Lobe::Phong => {
            domain.push_math(n_relation(Op::Gt, &["-1"]));
        }
        Lobe::PhongBrdf => {
            domain.push_math(n_relation(Op::Gt, &["-2"]));
        }
        Lobe::BlinnPhongBrdf => {
            domain.push_text("every real ").push_math(n());
            domain.push_text(" (with ").push_math(ln2).push_text(" at ");
            domain.push_math(n_relation(Op::Eq, &["-2", "-4"]));
            domain.push_text(")");
        }
        Lobe::BlinnPhong => {
            domain.push_text("every real ").push_math(n());
            domain.push_text(" (with ").push_math(ln2).push_text(" at ");
            domain.push_math(n_relation(Op::Eq, &["-2"])).push_text(")");
        }
    }
    Header {
        lobe: lobe_box,
        factor: r
            .factor
            .as_deref()
            .map_or_else(|| MathBox::Text("not derived".into()), text_box),
        domain,
    }
}

/// The exponents of the factor tables: 0, 1, 2, 4, …, 1024.
pub const TABLE_N: [i64; 12] = [0, 1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024];

/// A formula for a Markdown table cell: recorded, and its `|` escaped so that GitHub's table
/// does not split the cell at it.
fn md_cell_math(b: &MathBox, math: &mut MathMap) -> String {
    format!("${}$", record(b, math).replace('|', "\\|"))
}

/// The `.deriv` examples shipped with the tool, checked on the format page.
const EXAMPLES: [(&str, &str); 8] = [
    (
        "phong.deriv",
        include_str!("../../examples/derivations/phong.deriv"),
    ),
    (
        "phong-brdf.deriv",
        include_str!("../../examples/derivations/phong-brdf.deriv"),
    ),
    (
        "blinn-phong-brdf.deriv",
        include_str!("../../examples/derivations/blinn-phong-brdf.deriv"),
    ),
    (
        "blinn-phong.deriv",
        include_str!("../../examples/derivations/blinn-phong.deriv"),
    ),
    (
        "mistake-n-plus-8.deriv",
        include_str!("../../examples/derivations/mistake-n-plus-8.deriv"),
    ),
    (
        "mistake-dropped-sign.deriv",
        include_str!("../../examples/derivations/mistake-dropped-sign.deriv"),
    ),
    (
        "mistake-sum-for-product.deriv",
        include_str!("../../examples/derivations/mistake-sum-for-product.deriv"),
    ),
    (
        "mistake-wrong-antiderivative.deriv",
        include_str!("../../examples/derivations/mistake-wrong-antiderivative.deriv"),
    ),
];

/// The exponents of the albedo page's maximum check (the full 0..=256 run is `albedo
/// --check-max`, 2.5 minutes; the site keeps to what regenerates in seconds).
pub const ALBEDO_CHECK: (u32, u32) = (0, 16);

/// The whole site; `bench_json` is a committed `brdfnorm bench --json` data file (the speed
/// charts are drawn from it, so that regenerating the site does not depend on timings).
///
/// # Errors
/// A bench file that does not parse, or a computation that fails (the tests exclude it).
pub fn markdown_site(bench_json: &str) -> Result<Vec<Page>> {
    let mut pages = Vec::new();
    let mut index = String::from(
        "# brdfnorm: verified normalization factors\n\n\
         Generated by `brdfnorm doc`. Every derivation on these pages was performed and checked \
         step by step by the tool that wrote them, every number comes from an exact route and is \
         correctly rounded, and regenerating the pages reproduces them byte for byte.\n\n\
         | lobe | lobe at L = N | F(n) | domain | derivation |\n|---|---|---|---|---|\n",
    );
    let cfg = CheckConfig::default();
    // The pages share nothing, so they are computed side by side: the four derivation checks,
    // the stability map, the albedo curves and check, and the example files.
    let lobe_pages = || -> Result<Vec<LobeSection>> {
        use rayon::prelude::*;
        Lobe::ALL
            .par_iter()
            .map(|&lobe| {
                let r = check(&derivation(lobe)?, &cfg, None);
                let page = lobe_page(lobe, &r, cfg.exact)?;
                let summary = super::derivation_layout::summary(&r);
                Ok(LobeSection {
                    lobe,
                    steps: r.steps.len(),
                    header: header(lobe, &r),
                    summary,
                    page,
                })
            })
            .collect()
    };
    let (lobes, (stability, (albedo, format))) = rayon::join(lobe_pages, || {
        rayon::join(stability_pages, || rayon::join(albedo_pages, format_page))
    });
    let mut math = MathMap::new();
    for LobeSection {
        lobe,
        steps,
        header: h,
        summary,
        page,
    } in lobes?
    {
        let _ = writeln!(
            index,
            "| [{lobe}](lobes/{lobe}.md) | {} | {} | {} | {steps} steps, {} |",
            md_cell_math(&h.lobe, &mut math),
            md_cell_math(&h.factor, &mut math),
            h.domain.markdown(&mut math),
            summary.markdown(&mut math)
        );
        pages.push(page);
    }
    index.push_str(
        "\nEach lobe page has the derivation (each step's rule, side conditions and the strength \
         of its verification), F(n) exactly and to 20 digits, the f32 constant, and the error of \
         the approximations in use.\n\n\
         - [Speed against accuracy](bench.md): every way of computing the integral, timed and \
         scored.\n\
         - [Stability](stability.md): where each way of evaluating F(n) loses its digits.\n\
         - [Albedo](albedo.md): the energy against the light angle, and whether it is largest at \
         normal incidence.\n\
         - [The `.deriv` format](deriv-format.md), with the checked example files.\n",
    );
    pages.extend(bench_pages(bench_json)?);
    pages.extend(stability?);
    pages.extend(albedo?);
    pages.push(format);
    pages.insert(
        0,
        Page {
            path: "index.md".into(),
            text: index,
            math,
        },
    );
    Ok(pages)
}

fn lobe_page(
    lobe: Lobe,
    r: &crate::derivation::check::ChainReport,
    exact: (i64, i64),
) -> Result<Page> {
    use super::math_box::{Op, markdown_text};
    let mut math = MathMap::new();
    let h = header(lobe, r);
    let mut intro = Prose::text("The lobe at ");
    intro.push_math(MathBox::Row(vec![
        MathBox::letter("L"),
        MathBox::Op(Op::Eq),
        MathBox::letter("N"),
    ]));
    intro.push_text(" is ").push_math(h.lobe.clone());
    intro.push_text(", for ").extend(h.domain.clone());
    intro.push_text(". The derivation below gives its normalization factor.");
    let mut s = format!(
        "[index](../index.md)\n\n# {lobe}\n\n{}\n\n",
        intro.markdown(&mut math)
    );
    // The derivation page's own heading is one level too high here.
    let deriv = super::derive_markdown_with(r, exact, None, &mut math).replacen(
        "# Derivation",
        "## Derivation",
        1,
    );
    s.push_str(&deriv);
    let _ = writeln!(
        s,
        "\n## F(n)\n\n| n | exact | 20 digits | f32 |\n|---|---|---|---|"
    );
    for &k in &TABLE_N {
        let n = Exponent::from_integer(k);
        let e = closed::energy::<rug::Rational>(lobe, k)?;
        let b = super::typeset::factor_box(&e.factor());
        let tex = super::math_box::latex(&b);
        let ex = if tex.len() > 160 {
            format!("({} characters)", tex.len())
        } else {
            md_cell_math(&b, &mut math)
        };
        let v = digits(lobe, Quantity::Factor, &n, 20)?;
        let f32v = binary(lobe, Quantity::Factor, &n, Binary::F32)? as f32;
        let _ = writeln!(s, "| {k} | {ex} | {v} | `{}` |", shader::literal32(f32v));
    }
    let _ = writeln!(s, "\n## Approximations\n");
    for a in approximations::for_lobe(lobe) {
        let an = approximations::analyze(&a)?;
        // In a heading, a formula on the line (a stacked fraction would shrink to script size).
        let formula = super::typeset::text_box_inline(a.formula);
        let _ = writeln!(
            s,
            "### ${}$\n\n{}.\n",
            record(&formula, &mut math),
            super::studies::origin_prose(a.source)
                .capitalized()
                .markdown(&mut math)
        );
        let mut extreme = |e: Option<&approximations::Extreme>, what: &str, sign: f64| {
            let mut p = Prose::default();
            match e {
                Some(e) => {
                    p.push_text(&format!(
                        "- {what} by at most {} at ",
                        super::studies::percent(sign * e.rel, 7).trim_start_matches('+')
                    ));
                    p.push_math(super::typeset::n_relation(Op::Eq, &[&e.at]));
                }
                None => {
                    p.push_text(&format!(
                        "- never {}",
                        what.split(' ').next().unwrap_or(what)
                    ));
                }
            }
            let _ = writeln!(s, "{}", p.markdown(&mut math));
        };
        extreme(an.over.as_ref(), "overestimates (energy gain)", 1.0);
        extreme(an.under.as_ref(), "underestimates (energy loss)", -1.0);
        let _ = writeln!(
            s,
            "\n| n | exact F(n) | approximation | relative error |\n|---|---|---|---|"
        );
        for e in &an.table {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                e.n,
                e.exact,
                e.approx,
                markdown_text(&super::studies::table_percent(e))
            );
        }
        s.push('\n');
    }
    Ok(Page {
        path: format!("lobes/{lobe}.md"),
        text: s,
        math,
    })
}

/// Writes the pages under `dir`: each into a temporary file beside its target, then renamed
/// into place, so a reader never sees half a page; files the site does not contain are left
/// alone. Refuses a `dir` that is a file.
///
/// # Errors
/// [`Error::Write`] naming the path that cannot be written.
pub fn write(dir: &std::path::Path, pages: &[Page]) -> Result<()> {
    super::bundle::write_all(
        dir,
        pages.iter().map(|p| (p.path.as_str(), p.text.as_bytes())),
    )?;
    Ok(())
}

fn svg_page(
    path: String,
    svg: std::result::Result<String, super::chart::ChartError>,
) -> Result<Page> {
    Ok(Page {
        path,
        text: svg?,
        math: MathMap::new(),
    })
}

fn bench_pages(json: &str) -> Result<Vec<Page>> {
    use crate::study::speed_accuracy::Point;
    let points: Vec<Point> = serde_json::from_str(json).map_err(Error::BenchData)?;
    let mut pages = Vec::new();
    let mut s = String::from(
        "[index](index.md)\n\n# Speed against accuracy\n\n\
         Drawn from the committed data of one `brdfnorm bench` run (`docs/bench/points.json`; \
         2026-12-13, the project's 2-core shared machine; see `docs/bench/README.md`). \
         Times vary with the machine; the digits do not.\n\n",
    );
    let charts = super::bundle::bench_charts(&points)?;
    let mut keys: Vec<(Lobe, i64)> = points.iter().map(|p| (p.lobe, p.n)).collect();
    keys.sort();
    keys.dedup();
    // A chart the page names but the bundle did not draw is the generator's inconsistency,
    // reported as such rather than a panic.
    let chart = |name: &str| -> Result<Page> {
        let f = charts.iter().find(|f| f.name == name).ok_or_else(|| {
            Error::Inconsistent(format!(
                "the speed page names bench/{name}, which was not drawn"
            ))
        })?;
        Ok(Page {
            path: format!("bench/{name}"),
            text: String::from_utf8_lossy(&f.bytes).into_owned(),
            math: MathMap::new(),
        })
    };
    for (lobe, n) in keys {
        let page = chart(&format!("digits-vs-time-{lobe}-n{n}.svg"))?;
        let _ = writeln!(
            s,
            "## {lobe}, n = {n}\n\n![{lobe} n = {n}]({})\n",
            page.path
        );
        pages.push(page);
    }
    let page = chart("claimed-vs-actual.svg")?;
    let name = page.path.clone();
    pages.push(page);
    let _ = writeln!(
        s,
        "## Which error claims can be trusted\n\n![claimed against actual]({name})\n\n\
         Every converged run sits on or right of the zero line: no rule claimed more digits than it \
         delivered. A row marked *bound* is a proof — the exact-degree rule, Gauss–Legendre's \
         Bernstein-ellipse bound on the lobes' t-integrands, which are analytic in an ellipse \
         about [0, 1], and Gauss–Laguerre's bound on a tube about [0, ∞) after the peak map; a \
         row marked *estimate* extrapolates from the rule's own convergence and \
         is honest here, on these integrands, without being a proof.\n\n\
         Reading the charts: the exact route and the closed form give every digit in tens of \
         microseconds; exact-degree Gauss–Legendre is the quadrature for polynomial integrands, \
         the Gauss–Laguerre peak map for large n, Romberg for small n; f64 rules stop near 16 \
         digits and Monte Carlo near 3."
    );
    pages.push(Page {
        path: "bench.md".into(),
        text: s,
        math: MathMap::new(),
    });
    Ok(pages)
}

fn stability_pages() -> Result<Vec<Page>> {
    use crate::study::stability;
    let samples = stability::run(&Lobe::ALL, &|| {});
    let rows = stability::summarize(&samples);
    let mut pages = Vec::new();
    let mut s = String::from(
        "[index](index.md)\n\n# Stability: where each way of computing F(n) fails\n\n\
         Every form of F(n) in f32 and f64 over real n from −6 to 10⁷, and the f64 quadrature \
         rules and Monte Carlo at n = 0, 0.5, 1, 2, 5, …, 10⁵, against the correctly rounded value \
         (`brdfnorm stability`). Errors are in ulps of the format at the exact value; a run fails \
         where it loses more than half the format's digits.\n\n",
    );
    for lobe in Lobe::ALL {
        let name = format!("stability/stability-{lobe}.svg");
        pages.push(svg_page(
            name.clone(),
            crate::report::chart::stability(&samples, lobe),
        )?);
        let _ = writeln!(
            s,
            "## {lobe}\n\n![{lobe}]({name})\n\n| source | formula or rung | worst (ulps) | at n | fails |\n|---|---|---|---|---|"
        );
        use super::studies::{failures_text, readable, what_text};
        for r in rows.iter().filter(|r| r.lobe == lobe) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                r.source,
                super::math_box::markdown_text(&what_text(&r.what)),
                readable(r.worst_ulps, 3),
                readable(r.worst_n, 4),
                super::math_box::markdown_text(&failures_text(&r.failures))
            );
        }
        s.push('\n');
    }
    pages.push(Page {
        path: "stability.md".into(),
        text: s,
        math: MathMap::new(),
    });
    Ok(pages)
}

fn albedo_pages() -> Result<Vec<Page>> {
    use crate::albedo::maximum;
    let mut pages = Vec::new();
    let mut s = String::from(
        "[index](index.md)\n\n# Albedo: energy against the light angle\n\n\
         F(n)·E(α) = E(α)/E(0) for light at polar angle α (`brdfnorm albedo`), from the \
         half-vector integral (Blinn–Phong) or the closed form (Phong).\n\n",
    );
    for lobe in Lobe::ALL {
        let curves = crate::albedo::curves(lobe, &[1.0, 4.0, 16.0, 64.0, 256.0], 1.0)?;
        let name = format!("albedo/albedo-{lobe}.svg");
        pages.push(svg_page(
            name.clone(),
            crate::report::chart::albedo(lobe, &curves),
        )?);
        let _ = writeln!(s, "## {lobe}\n\n![{lobe}]({name})\n");
    }
    let (a, b) = ALBEDO_CHECK;
    let ns = maximum::exponents(&a.into(), &b.into(), &1.into())?;
    let verdicts = maximum::check(&Lobe::ALL, &ns, &|| {})?;
    let _ = writeln!(
        s,
        "## Is the maximum at L = N?\n\nThe check of `brdfnorm albedo --check-max` for n = {a}..={b} \
         (the full run over 0..=256 finds no violation either):\n\n```text\n{}```",
        super::studies::maximum_text(&verdicts)
    );
    // What is proved of it (`albedo --prove-max`), and the curves of the exponents where it
    // fails: phong-brdf for −1 < n < 0 (Theorem 3), blinn-phong for n < 0 (Theorem 5), and
    // blinn-phong-brdf for n < 0 (Theorem 6).
    let mut findings = Vec::new();
    for lobe in Lobe::ALL {
        findings.extend(crate::albedo::peak::findings(
            lobe,
            &(-4).into(),
            &1024.into(),
            &|| {},
        )?);
    }
    let _ = writeln!(
        s,
        "\n## Where does the energy peak?\n\nWhat is proved, range by range of n \
         (`brdfnorm albedo --prove-max`; the theorems and their proofs are in docs/math.md, \
         § Where does the energy peak?):\n\n```text\n{}```\n\nWhere the assumption fails the \
         normalized lobe reflects more than it receives. Below, the albedo F(n)·E(α) of the \
         normalized lobe rises above 1 for n < 0.\n",
        super::studies::peak_text(&findings)
    );
    for (lobe, ns) in [
        (Lobe::PhongBrdf, [-0.75, -0.5, -0.25, 0.0, 1.0]),
        (Lobe::BlinnPhong, [-1.0, -0.5, 0.0, 0.5, 2.0]),
        (Lobe::BlinnPhongBrdf, [-1.0, -0.5, 0.0, 0.5, 2.0]),
    ] {
        let curves = crate::albedo::curves(lobe, &ns, 1.0)?;
        let name = format!("albedo/peak-{lobe}.svg");
        pages.push(svg_page(
            name.clone(),
            crate::report::chart::albedo(lobe, &curves),
        )?);
        let _ = writeln!(
            s,
            "### {lobe} around n = 0\n\n![{lobe} around n = 0]({name})\n"
        );
    }
    let _ = writeln!(
        s,
        "### The interval route\n\n\
         `albedo --prove-max` also checks the conclusion by computer, without the theorems' \
         arguments (docs/math.md, § The interval route). Each lobe's loss E(0) − E(α) is \
         ∫₀¹ xⁿ d_α(x) dx, with x = R·V (Phong) or N·H (Blinn–Phong), and d_α is free of n. On a \
         strip of angles, interval arithmetic encloses d_α on cells of x once. Each box of \
         exponents then takes the weights ∫ xⁿ at its two ends, exactly, and the box is proved \
         when the lower bound of the loss is positive. The Blinn–Phong lobes are flat at n = 0, \
         so below n = 2 the boxes bound the loss per unit of n. `--certificate` writes the boxes, \
         and `--check-certificate` re-verifies each one with its own enclosure of the \
         integrand.\n\n\
         Every box of n ∈ [0, 1024] × α ∈ [5°, 90°] is proved for all four lobes \
         (`brdfnorm albedo --prove-max --n 0..=1024`; the run, its timing and the charts of all \
         four lobes are in the repository's `docs/albedo/`). The chart below is computed with \
         this page: the boxes of `phong-brdf` on that range, each coloured by its certified \
         margin.\n\n\
         What remains open: the route stops at α = 5° (`--from-deg` moves it). Every margin \
         vanishes like α² as α → 0, so the strip (0°, 5°) rests on the theorems alone.\n"
    );
    let run = crate::albedo::branch_and_bound::prove(
        Lobe::PhongBrdf,
        &0.into(),
        &1024.into(),
        &5.into(),
        &|_| (),
    );
    let name = "albedo/peak-margin-phong-brdf.svg".to_string();
    pages.push(svg_page(
        name.clone(),
        crate::report::chart::peak_margin(Lobe::PhongBrdf, &run),
    )?);
    let _ = writeln!(
        s,
        "![phong-brdf: certified margin over (n, α)]({name})\n\n{} boxes in {} strips, {}; the \
         smallest certified margin is {}.\n",
        run.boxes,
        run.strips,
        match run.verdict {
            crate::albedo::branch_and_bound::Verdict::Proved => "all proved".to_string(),
            _ => format!("NOT all proved ({} undecided)", run.undecided.len()),
        },
        run.min_margin.as_deref().unwrap_or("none")
    );
    pages.push(Page {
        path: "albedo.md".into(),
        text: s,
        math: MathMap::new(),
    });
    Ok(pages)
}

fn format_page() -> Page {
    use crate::derivation::file::parse_file;
    use crate::derivation::user::check_file;
    use rayon::prelude::*;
    let mut s = String::from("[index](index.md)\n\n# The `.deriv` format\n\n");
    s.push_str(
        include_str!("../../docs/deriv-format.md")
            .trim_start_matches(|c| c != '\n')
            .trim_start(),
    );
    s.push_str("\n\n## The example files, checked\n\n");
    let verdicts: Vec<String> = EXAMPLES
        .par_iter()
        .map(|(name, text)| match parse_file(text.as_bytes()) {
            Ok(f) => {
                let r = check_file(name, &f, (0, 64), 30);
                match r.first_failure {
                    None => "every step holds".to_string(),
                    Some(i) => format!("rejected: the step on line {} is false", r.lines[i].line),
                }
            }
            Err(e) => format!("does not parse: {}", e.message),
        })
        .collect();
    for ((name, text), verdict) in EXAMPLES.iter().zip(verdicts) {
        let _ = writeln!(s, "### `{name}` — {verdict}\n\n```text\n{}```\n", text);
    }
    Page {
        path: "deriv-format.md".into(),
        text: s,
        math: MathMap::new(),
    }
}

/// The site as static HTML that renders its math without a network: every `$…$` and `$$…$$` of
/// the Markdown becomes MathML (which browsers render natively), links to `.md` pages point to
/// the `.html` ones, and the SVG charts are the same files.
///
/// # Errors
/// As [`markdown_site`].
pub fn html_site(bench_json: &str) -> Result<Vec<Page>> {
    markdown_site(bench_json)?
        .into_iter()
        .map(|p| {
            Ok(match p.path.strip_suffix(".md") {
                Some(stem) => Page {
                    path: format!("{stem}.html"),
                    text: to_html(&p.text, stem, &p.math)?,
                    math: MathMap::new(),
                },
                None => p,
            })
        })
        .collect()
}

/// The MathML of a formula of the page, from its box.
///
/// # Errors
/// [`Error::Internal`] when the Markdown shows a formula that was not recorded with its box: the
/// HTML never translates LaTeX.
fn mathml(tex: &str, display: bool, math: &MathMap, stem: &str) -> Result<String> {
    match math.get(tex.trim()) {
        Some(b) if display => Ok(format!(
            "<div class=\"display\">{}</div>",
            mathml_element(b, true)
        )),
        Some(b) => Ok(mathml_element(b, false)),
        None => Err(Error::Inconsistent(format!(
            "{stem}: the formula ${tex}$ has no box to write MathML from"
        ))),
    }
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The pages every HTML page links to, in the navigation bar.
const NAV: [(&str, &str); 9] = [
    ("index", "brdfnorm"),
    ("lobes/phong", "phong"),
    ("lobes/phong-brdf", "phong-brdf"),
    ("lobes/blinn-phong-brdf", "blinn-phong-brdf"),
    ("lobes/blinn-phong", "blinn-phong"),
    ("bench", "speed"),
    ("stability", "stability"),
    ("albedo", "albedo"),
    ("deriv-format", "the .deriv format"),
];

/// Light and dark themes from the reader's setting, print without the navigation, tables that
/// stay readable when wide. No script, no web font, nothing fetched. At phone width an aligned
/// display reflows: each row's `lhs = rhs` on its own line and the rule below it, since three
/// columns do not fit; a paragraph whose inline formula is wider than the screen scrolls (MathML
/// does not break a formula across lines, and an inline formula boxed to scroll alone would lose
/// its baseline).
const CSS: &str = "\
:root{--fg:#1d1d1f;--bg:#fdfdfb;--muted:#5b5b60;--rule:#c9c9cc;--zebra:#f3f3f0;--code:#efefec;--link:#1a5fb4}\
@media (prefers-color-scheme:dark){:root{--fg:#e6e6e3;--bg:#18181a;--muted:#a2a2a8;--rule:#45454a;--zebra:#222226;--code:#2a2a2e;--link:#8ab4f8}\
img{filter:invert(.88) hue-rotate(180deg)}}\
body{color:var(--fg);background:var(--bg);font-family:Georgia,'DejaVu Serif',serif;max-width:60em;margin:0 auto;padding:0 1.2em 3em;line-height:1.5}\
a{color:var(--link)}h1,h2,h3{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;line-height:1.25}\
nav.site{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;font-size:.9em;padding:.6em 0;border-bottom:1px solid var(--rule);margin-bottom:1.5em}\
nav.site a{margin-right:1em;text-decoration:none;white-space:nowrap}nav.site a.here{font-weight:bold;color:var(--fg)}\
nav.toc{font-size:.92em;border-left:3px solid var(--rule);padding:.2em 1em;margin:1em 0 2em}\
nav.toc ul{margin:.3em 0;padding-left:1.2em}nav.toc li{margin:.1em 0}\
.table{overflow-x:auto}table{border-collapse:collapse;margin:1em 0;font-size:.95em}\
th{border-bottom:2px solid var(--fg);text-align:left}td,th{padding:.3em .7em;vertical-align:top}\
tr:nth-child(even) td{background:var(--zebra)}td{border-bottom:1px solid var(--rule)}\
code,pre{background:var(--code);font-size:.92em}pre{padding:.6em;overflow-x:auto}img{max-width:100%}math{font-size:1.08em}\
.display{overflow-x:auto;overflow-y:hidden;margin:1em 0}.display math{font-size:1em}\
@media (max-width:40em){body{padding:0 .6em 2em}.display math{font-size:.85em}p{overflow-x:auto}\
.display mtable,.display mtr{display:block}.display mtd{display:inline-block;text-align:left!important}\
.display mtd:nth-child(3){display:block;padding-left:1.5em;font-size:.85em;margin-bottom:.8ex;white-space:nowrap}}\
@media print{nav.site,nav.toc{display:none}.display{overflow:visible}.display math{font-size:.8em}body{max-width:none;background:#fff;color:#000}a{color:#000}img{filter:none}tr:nth-child(even) td{background:#f2f2f2}}";

/// A heading's anchor: lowercase letters and digits, runs of anything else as one `-`.
fn slug(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        if c.is_alphanumeric() {
            out.extend(c.to_lowercase());
        } else if !out.ends_with('-') && !out.is_empty() {
            out.push('-');
        }
    }
    out.trim_end_matches('-').to_string()
}

fn to_html(md: &str, stem: &str, math: &MathMap) -> Result<String> {
    use pulldown_cmark::{CowStr, Event, HeadingLevel, Options, Parser, Tag, TagEnd, html};
    let opts = Options::ENABLE_TABLES | Options::ENABLE_MATH;
    let mut events: Vec<Event> = Parser::new_ext(md, opts)
        .map(|e| {
            Ok(match e {
                Event::InlineMath(t) => {
                    Event::InlineHtml(CowStr::from(mathml(&t, false, math, stem)?))
                }
                Event::DisplayMath(t) => Event::Html(CowStr::from(mathml(&t, true, math, stem)?)),
                Event::Start(Tag::Link {
                    link_type,
                    dest_url,
                    title,
                    id,
                }) => {
                    let dest = match dest_url.strip_suffix(".md") {
                        Some(s) => CowStr::from(format!("{s}.html")),
                        None => dest_url,
                    };
                    Event::Start(Tag::Link {
                        link_type,
                        dest_url: dest,
                        title,
                        id,
                    })
                }
                e => e,
            })
        })
        .collect::<Result<_>>()?;
    // Anchors on every heading, and the contents of the page from its second and third levels.
    let mut toc = Vec::new();
    let mut i = 0;
    while i < events.len() {
        if let Event::Start(Tag::Heading { level, .. }) = &events[i] {
            let level = *level;
            let mut text = String::new();
            let mut k = i + 1;
            while k < events.len() && !matches!(events[k], Event::End(TagEnd::Heading(_))) {
                if let Event::Text(t) | Event::Code(t) = &events[k] {
                    text.push_str(t);
                }
                k += 1;
            }
            let id = slug(&text);
            if let Event::Start(Tag::Heading { id: h, .. }) = &mut events[i] {
                *h = Some(CowStr::from(id.clone()));
            }
            if matches!(level, HeadingLevel::H2 | HeadingLevel::H3) && !text.trim().is_empty() {
                toc.push((level == HeadingLevel::H3, text, id));
            }
            i = k;
        }
        i += 1;
    }
    let mut body = String::new();
    html::push_html(&mut body, events.into_iter());
    // Wide tables scroll inside their own box instead of widening the page.
    let body = body
        .replace("<table>", "<div class=\"table\"><table>")
        .replace("</table>", "</table></div>");
    let up = "../".repeat(stem.matches('/').count());
    let nav: Vec<String> = NAV
        .iter()
        .map(|(page, label)| {
            let here = if *page == stem { " class=\"here\"" } else { "" };
            format!(
                "<a href=\"{up}{page}.html\"{here}>{}</a>",
                html_escape(label)
            )
        })
        .collect();
    let toc_html = if toc.len() < 2 {
        String::new()
    } else {
        let items: Vec<String> = toc
            .iter()
            .map(|(sub, text, id)| {
                let style = if *sub {
                    " style=\"margin-left:1.2em\""
                } else {
                    ""
                };
                format!(
                    "<li{style}><a href=\"#{id}\">{}</a></li>",
                    html_escape(text)
                )
            })
            .collect();
        format!(
            "<nav class=\"toc\"><strong>Contents</strong>\n<ul>\n{}\n</ul></nav>\n",
            items.join("\n")
        )
    };
    // The contents go after the page's title.
    let body = match body.find("</h1>") {
        Some(k) => format!("{}{toc_html}{}", &body[..k + 5], &body[k + 5..]),
        None => format!("{toc_html}{body}"),
    };
    let title = md
        .lines()
        .find_map(|l| l.strip_prefix("# "))
        .unwrap_or(stem)
        .replace('`', "");
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n\
         <style>{CSS}</style>\n</head>\n<body>\n<nav class=\"site\">{}</nav>\n{body}</body>\n</html>\n",
        html_escape(&title),
        nav.join("")
    ))
}

/// The site's lobe pages as one standalone LaTeX document (`brdfnorm.tex`): per lobe the checked
/// derivation, the factor table with the f32 constants, and the approximation errors.
///
/// # Errors
/// As [`markdown_site`].
pub fn latex_document() -> Result<Vec<super::bundle::File>> {
    use crate::report::derive_latex;
    let mut figures = Vec::new();
    let mut s = String::from(
        "\\documentclass{article}\n\\usepackage{amsmath,amssymb,booktabs,graphicx}\n\\usepackage[margin=2cm]{geometry}\n\
         \\title{brdfnorm: verified normalization factors}\n\\date{}\n\\begin{document}\n\\maketitle\n\
         Generated by \\texttt{brdfnorm doc --format latex}: every derivation was performed and \
         checked step by step, every number comes from an exact route and is correctly rounded.\n",
    );
    let cfg = CheckConfig::default();
    for lobe in Lobe::ALL {
        let d = derivation(lobe)?;
        let r = check(&d, &cfg, None);
        let body = derive_latex(&r, cfg.exact, None);
        let start = body.find("\\section*").unwrap_or(0);
        let end = body.rfind("\\end{document}").unwrap_or(body.len());
        let h = header(lobe, &r);
        let mut intro = Prose::text("The lobe at ");
        intro.push_math(MathBox::Row(vec![
            MathBox::letter("L"),
            MathBox::Op(super::math_box::Op::Eq),
            MathBox::letter("N"),
        ]));
        intro.push_text(" is ").push_math(h.lobe.clone());
        intro.push_text(", for ").extend(h.domain.clone());
        intro.push_text(".");
        let _ = writeln!(s, "\\section{{\\texttt{{{lobe}}}}}\n{}\n", intro.latex());
        s.push_str(&body[start..end].replacen("\\section*", "\\subsection*", 1));
        let _ = writeln!(
            s,
            "\\subsection*{{F(n)}}\n{{\\renewcommand{{\\arraystretch}}{{2.2}}\n\\begin{{tabular}}{{rlll}}\n\\toprule\n$n$ & exact & 20 digits & f32 \\\\\n\\midrule"
        );
        for &k in &TABLE_N {
            let n = Exponent::from_integer(k);
            let ex = super::math_box::latex(&super::typeset::factor_box(
                &closed::energy::<rug::Rational>(lobe, k)?.factor(),
            ));
            let ex = if ex.len() > 80 {
                format!("({} characters)", ex.len())
            } else {
                format!("$\\displaystyle {ex}$")
            };
            let v = digits(lobe, Quantity::Factor, &n, 20)?;
            let f32v = binary(lobe, Quantity::Factor, &n, Binary::F32)? as f32;
            let _ = writeln!(
                s,
                "{k} & {ex} & {v} & \\texttt{{{}}} \\\\",
                shader::literal32(f32v)
            );
        }
        s.push_str(
            "\\bottomrule\n\\end{tabular}}\n\n\\subsection*{Approximations}\n\\begin{itemize}\n",
        );
        for a in approximations::for_lobe(lobe) {
            let an = approximations::analyze(&a)?;
            let over = an
                .over
                .as_ref()
                .map_or("never overestimates".to_string(), |e| {
                    format!(
                        "overestimates by at most {} at $n = {}$",
                        super::studies::percent_latex(e.rel, 7),
                        e.at
                    )
                });
            let under = an
                .under
                .as_ref()
                .map_or("never underestimates".to_string(), |e| {
                    format!(
                        "underestimates by at most {} at $n = {}$",
                        super::studies::percent_latex(-e.rel, 7),
                        e.at
                    )
                });
            let _ = writeln!(
                s,
                "\\item ${}$ ({}): {over}; {under}.",
                super::math_box::latex(&super::typeset::text_box_inline(a.formula)),
                super::studies::origin_prose(a.source).latex()
            );
        }
        s.push_str("\\end{itemize}\n");
        // The albedo chart of the site, as a PNG beside the document.
        let curves = crate::albedo::curves(lobe, &crate::albedo::CHART_EXPONENTS, 1.0)?;
        let name = format!("albedo-{lobe}.png");
        let _ = writeln!(
            s,
            "\\subsection*{{Energy against the light angle}}\n\\begin{{center}}\n\\includegraphics[width=0.9\\textwidth]{{{name}}}\n\\end{{center}}"
        );
        figures.push(super::bundle::File {
            name,
            bytes: super::chart::albedo_png(lobe, &curves)?,
        });
    }
    s.push_str("\\end{document}\n");
    let mut files = vec![super::bundle::File {
        name: "brdfnorm.tex".into(),
        bytes: s.into_bytes(),
    }];
    files.extend(figures);
    Ok(files)
}

/// The pages as files for [`super::bundle::write`].
pub fn files(pages: Vec<Page>) -> Vec<super::bundle::File> {
    pages
        .into_iter()
        .map(|p| super::bundle::File {
            name: p.path,
            bytes: p.text.into_bytes(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_formula_without_its_box_is_an_error_not_a_translation() {
        let r = to_html("the value $x + 1$ here", "p", &MathMap::new());
        assert!(matches!(r, Err(Error::Inconsistent(_))), "{r:?}");
        let mut math = MathMap::new();
        let b = super::super::typeset::text_box("x + 1");
        let tex = record(&b, &mut math);
        let html = to_html(&format!("the value ${tex}$ here"), "p", &math).unwrap();
        assert!(html.contains("<mi>x</mi><mo>+</mo><mn>1</mn>"), "{html}");
    }
}
