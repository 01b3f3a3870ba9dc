//! The studies and the albedo check as text and CSV: the approximation errors, the stability
//! map's summary and samples, the speed-against-accuracy points, the maximum-at-L = N verdicts
//! and the directional-energy table.

use std::fmt::Write as _;

use super::math_box::Prose;
use crate::albedo::Row as AlbedoRow;
use crate::albedo::maximum::{STEP_DEG, Verdict};
use crate::lobe::Lobe;
use crate::study::approximations::{Analysis, Origin};
use crate::study::speed_accuracy::Point;
use crate::study::stability::{RANGES, Row, Sample};

/// A relative error r as a signed percentage to `sig` significant digits, in positional form
/// from 10⁻³ % to 10⁶ % and as m·10ᵏ % outside: `+7.071%`, `+0.02441%`, `+4.764·10⁻⁵%`; exactly 0
/// is `0%`. A real error never prints as `+0.0000%`.
///
/// ```
/// use brdfnorm::report::studies::percent;
/// assert_eq!(percent(0.0707107, 4), "+7.071%");
/// assert_eq!(percent(-0.5, 4), "−50.00%");
/// assert_eq!(percent(4.7642e-7, 2), "+4.8·10⁻⁵%");
/// assert_eq!(percent(0.0, 4), "0%");
/// ```
pub fn percent(r: f64, sig: usize) -> String {
    match percent_parts(r, sig) {
        None => "0%".into(),
        // A minus sign, not a hyphen, as every other number of the reports.
        Some(Percent::Positional(v)) => format!("{}%", v.replacen('-', "−", 1)),
        Some(Percent::Scientific(m, e)) => {
            format!("{}·10{}%", m.replacen('-', "−", 1), superscript(e))
        }
    }
}

/// [`percent`] for LaTeX text: `$+4.764\cdot 10^{-5}$\%`.
pub fn percent_latex(r: f64, sig: usize) -> String {
    match percent_parts(r, sig) {
        None => "0\\%".into(),
        Some(Percent::Positional(v)) => format!("${v}$\\%"),
        Some(Percent::Scientific(m, e)) => format!("${m}\\cdot 10^{{{e}}}$\\%"),
    }
}

/// A percentage as [`percent`] and [`percent_latex`] write it, before the notation.
enum Percent {
    /// `+7.071`.
    Positional(String),
    /// Mantissa and decimal exponent: `+4.764`, −5.
    Scientific(String, i32),
}

/// 100·r to `sig` significant digits, positional from 10⁻³ to 10⁶; `None` for exactly 0.
fn percent_parts(r: f64, sig: usize) -> Option<Percent> {
    if r == 0.0 {
        return None;
    }
    let (mantissa, exp) = scientific(100.0 * r, sig);
    Some(if (-3..6).contains(&exp) {
        let decimals = (sig as i32 - 1 - exp).max(0) as usize;
        Percent::Positional(format!("{:+.decimals$}", 100.0 * r))
    } else {
        Percent::Scientific(mantissa, exp)
    })
}

/// A relative error that is resolved at 200 bits as [`percent`], otherwise the resolution it is
/// below (never a false `0%`).
fn resolved_percent(rel: f64, resolved: bool) -> String {
    if resolved {
        percent(rel, 4)
    } else {
        // EXACT_BELOW = 10⁻⁵⁵ relative is 10⁻⁵³ %.
        "|r| < 10⁻⁵³%".into()
    }
}

/// v rounded to `sig` significant digits as (signed mantissa text, decimal exponent), by Rust's
/// own correctly rounded `{:e}` formatting (so 9.9996 at 4 digits becomes 1.000·10¹).
fn scientific(v: f64, sig: usize) -> (String, i32) {
    let s = format!("{:+.*e}", sig.max(1) - 1, v);
    let (m, e) = s.split_once('e').expect("{:e} has an exponent");
    (
        m.to_string(),
        e.parse().expect("{:e} exponent is an integer"),
    )
}

/// A figure for a reader: `0.846`, `48.98`, `7.20·10³`, `10⁵` (a power of ten alone), with `sig`
/// significant digits; scientific outside [0.01, 10⁴).
///
/// ```
/// use brdfnorm::report::studies::readable;
/// assert_eq!(readable(0.8457, 3), "0.846");
/// assert_eq!(readable(48.97788193684461, 4), "48.98");
/// assert_eq!(readable(7197.0, 3), "7197");
/// assert_eq!(readable(1.217e29, 3), "1.22·10²⁹");
/// assert_eq!(readable(1e5, 3), "10⁵");
/// assert_eq!(readable(-6.0, 3), "−6");
/// assert_eq!(readable(0.0, 3), "0");
/// ```
pub fn readable(v: f64, sig: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return "NaN".into();
    }
    let (m, e) = scientific(v, sig);
    let out = if (0.01..1e4).contains(&v.abs()) {
        // Positional, trailing zeros of the fraction dropped.
        let decimals = (sig as i32 - 1 - e).max(0) as usize;
        let t = format!("{:.*}", decimals, v);
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    } else {
        let mant = m.trim_start_matches('+');
        let mant = if mant.contains('.') {
            mant.trim_end_matches('0').trim_end_matches('.')
        } else {
            mant
        };
        match mant {
            "1" => format!("10{}", superscript(e)),
            "-1" => format!("-10{}", superscript(e)),
            _ => format!("{mant}·10{}", superscript(e)),
        }
    };
    out.replacen('-', "−", 1)
}

/// What a stability row computes, in words: its formula, or its method's rung.
pub fn what_text(w: &crate::study::stability::What) -> String {
    use crate::study::stability::What;
    match w {
        What::Formula(f) => (*f).to_string(),
        What::Intervals(k) => format!("{k} intervals"),
        What::Nodes(k) => format!("{k} nodes"),
        What::SamplesPowerOfTen(k) => {
            format!("10{} samples, cosine-weighted", superscript(*k as i32))
        }
        What::TolerancePowerOfTen(k) => format!("tolerance 10{}", superscript(-(*k as i32))),
    }
}

/// Where a stability row fails, in words: each range of n with its reason, ranges of one reason
/// together, or "none".
pub fn failures_text(failures: &[crate::study::stability::Failure]) -> String {
    let mut by_reason: Vec<(&str, Vec<String>)> = Vec::new();
    for f in failures {
        let range = if f.from == f.to {
            format!("n = {}", readable(f.from, 3))
        } else {
            format!("{} ≤ n ≤ {}", readable(f.from, 3), readable(f.to, 3))
        };
        match by_reason.iter_mut().find(|(r, _)| *r == f.reason) {
            Some((_, v)) => v.push(range),
            None => by_reason.push((&f.reason, vec![range])),
        }
    }
    if by_reason.is_empty() {
        return "none".into();
    }
    by_reason
        .iter()
        .map(|(r, ranges)| format!("{}: {r}", ranges.join(" and ")))
        .collect::<Vec<_>>()
        .join("; ")
}

fn superscript(e: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if e < 0 {
        s.push('⁻');
    }
    for c in e.unsigned_abs().to_string().chars() {
        s.push(DIGITS[c.to_digit(10).expect("a digit") as usize]);
    }
    s
}

/// An entry's error, or the resolution it is below (never a false `0%`).
pub fn table_percent(e: &crate::study::approximations::Entry) -> String {
    if e.zero {
        // Decided exactly, not below a resolution.
        return "0 (exact)".into();
    }
    resolved_percent(e.rel, e.resolved)
}

/// Where an approximation comes from, in words and formulas (`true` marks a formula, in the
/// notation the LaTeX reader reads).
fn origin_pieces(o: Origin) -> Vec<(bool, String)> {
    let words = |w: &str| (false, w.to_string());
    let lobe = |l: Lobe| match l {
        Lobe::Phong => "the original Phong lobe",
        Lobe::PhongBrdf => "the modified (BRDF) Phong lobe",
        Lobe::BlinnPhongBrdf => "the Blinn-Phong BRDF lobe",
        Lobe::BlinnPhong => "the Blinn-Phong lobe without the cosine",
    };
    match o {
        Origin::QuotedInEngines => vec![words(
            "the Blinn-Phong BRDF normalization quoted in real-time rendering texts and engines",
        )],
        Origin::LeadingTerm => vec![
            words("the leading term alone (the factor of the lobe without the cosine, large "),
            (true, "n".into()),
            words(")"),
        ],
        Origin::Asymptotic => vec![
            words("the large-n asymptotic form of the exact factor, its error of the order of "),
            (true, "2^(-n/2)".into()),
        ],
        Origin::WithoutExponentialTerm => vec![
            words("the exact factor without its term "),
            (true, "2^(-(n+2)/2)".into()),
        ],
        Origin::OtherLobe {
            from,
            approximation,
        } => vec![words(&format!(
            "the {} of {}, applied to this lobe",
            if approximation {
                "usual approximation"
            } else {
                "exact factor"
            },
            lobe(from)
        ))],
    }
}

/// Where an approximation comes from, as plain text.
///
/// ```
/// use brdfnorm::report::studies::origin_text;
/// use brdfnorm::study::approximations::Origin;
/// assert_eq!(
///     origin_text(Origin::WithoutExponentialTerm),
///     "the exact factor without its term 2^(-(n+2)/2)"
/// );
/// ```
pub fn origin_text(o: Origin) -> String {
    origin_pieces(o).into_iter().map(|(_, t)| t).collect()
}

/// Where an approximation comes from, as prose with its formulas typeset.
pub fn origin_prose(o: Origin) -> Prose {
    let mut p = Prose::default();
    for (math, t) in origin_pieces(o) {
        if math {
            p.push_math(super::typeset::text_box_inline(&t));
        } else {
            p.push_text(&t);
        }
    }
    p
}

/// The approximation error table as text.
pub fn approximations_text(analyses: &[Analysis]) -> String {
    let mut s = String::new();
    for an in analyses {
        let a = &an.approximation;
        s.push_str(&format!(
            "{} ≈ {} — {}\n",
            a.lobe,
            a.formula,
            origin_text(a.source)
        ));
        match &an.over {
            Some(e) => s.push_str(&format!(
                "  overestimates (energy gain): at most {} at n = {}\n",
                percent(e.rel, 7),
                e.at
            )),
            None => s.push_str("  never overestimates\n"),
        }
        match &an.under {
            Some(e) => s.push_str(&format!(
                "  underestimates (energy loss): at most {} at n = {}\n",
                percent(e.rel, 7),
                e.at
            )),
            None => s.push_str("  never underestimates\n"),
        }
        if !an.exact_at.is_empty() {
            let list: Vec<String> = an.exact_at.iter().map(|n| n.to_string()).collect();
            s.push_str(&format!("  exact at n = {}\n", list.join(", ")));
        }
        s.push_str(&format!(
            "  {:>6}  {:>14}  {:>14}  {:>14}\n",
            "n", "exact F(n)", "approx", "rel. error"
        ));
        for e in &an.table {
            s.push_str(&format!(
                "  {:>6}  {:>14}  {:>14}  {:>14}\n",
                e.n,
                e.exact,
                e.approx,
                table_percent(e)
            ));
        }
        s.push('\n');
    }
    if let Some(an) = analyses.first() {
        s.push_str(&wrap_note(an.figures));
    }
    s
}

/// "figures: …" wrapped at 100 columns: what a study's numbers are and how far they hold.
pub fn wrap_note(figures: &str) -> String {
    let mut out = String::new();
    let mut line = String::from("figures:");
    for w in figures.split_whitespace() {
        if line.chars().count() + 1 + w.chars().count() > 100 {
            out.push_str(&line);
            out.push('\n');
            line = String::from("  ");
        } else {
            line.push(' ');
        }
        line.push_str(w);
    }
    out.push_str(&line);
    out.push('\n');
    out
}

/// `bench`'s summary on the terminal: where the points went, and what they are.
pub fn bench_text(points: usize, out: &std::path::Path) -> String {
    format!(
        "{points} points written to {} (points.csv, points.json, charts)\n{}",
        out.display(),
        wrap_note(crate::study::speed_accuracy::FIGURES)
    )
}

/// The samples as CSV.
pub fn stability_csv(samples: &[Sample]) -> String {
    let mut s = String::from("lobe,source,n,ulps\n");
    for x in samples {
        s.push_str(&format!(
            "{},{},{:e},{:.4e}\n",
            x.lobe.name(),
            x.source.label(),
            x.n,
            x.ulps
        ));
    }
    s
}

fn fmt_ulps(u: f64) -> String {
    if u.is_infinite() {
        "NaN/∞".into()
    } else if u < 10.0 {
        format!("{u:.2}")
    } else {
        format!("{u:.1e}")
    }
}

/// The text summary: per lobe, each source's worst error per range, then where each fails.
pub fn stability_text(rows: &[Row]) -> String {
    let mut s = String::from(
        "Stability map: error of each way of computing F(n), in ulps of the format at the exact \
         value\n(f64 methods: ulps of f64). \"Fails\" = loses more than half the format's digits \
         (> 2^12 ulps in f32, > 2^26.5 in f64).\n",
    );
    s.push_str(&wrap_note(crate::study::stability::FIGURES));
    let mut lobes: Vec<Lobe> = rows.iter().map(|r| r.lobe).collect();
    lobes.dedup();
    for lobe in lobes {
        s.push_str(&format!("\n== {lobe}\n"));
        s.push_str(&format!("{:<30}", "source"));
        for (name, _, _) in RANGES {
            s.push_str(&format!(" {name:>12}"));
        }
        s.push('\n');
        for r in rows.iter().filter(|r| r.lobe == lobe) {
            s.push_str(&format!("{:<30}", r.source));
            for m in &r.max_ulps {
                s.push_str(&format!(" {:>12}", m.map_or("—".into(), fmt_ulps)));
            }
            s.push('\n');
        }
        let stable: Vec<&Row> = rows
            .iter()
            .filter(|r| r.lobe == lobe && r.source.starts_with("stable/"))
            .collect();
        for r in stable {
            s.push_str(&format!(
                "{}: at most {} ulps over the sweep (worst at n = {:e})\n",
                r.source,
                fmt_ulps(r.worst_ulps),
                r.worst_n
            ));
        }
        for r in rows
            .iter()
            .filter(|r| r.lobe == lobe && !r.failures.is_empty())
        {
            for f in &r.failures {
                s.push_str(&format!(
                    "  fails: {} on [{:e}, {:e}], worst {} ulps at n = {:e} — {}\n",
                    r.source,
                    f.from,
                    f.to,
                    fmt_ulps(f.worst_ulps),
                    f.worst_n,
                    f.reason
                ));
            }
        }
    }
    s
}

/// The points as CSV, one row each (header first).
pub fn points_csv(points: &[Point]) -> String {
    let mut s = String::from(
        "method,lobe,n,digits,cost,seconds,correct_digits,claimed_digits,claim,converged\n",
    );
    for p in points {
        s.push_str(&format!(
            "{},{},{},{},{},{:.9e},{:.3},{},{},{}\n",
            p.method.name(),
            p.lobe.name(),
            p.n,
            p.digits.map_or(String::new(), |d| d.to_string()),
            p.cost,
            p.seconds,
            p.correct_digits,
            p.claimed_digits
                .map_or(String::new(), |c| format!("{c:.3}")),
            p.claim.map_or("", |c| c.name()),
            p.converged
        ));
    }
    s
}

/// The verdict table as text: one line per lobe, then every violation.
pub fn maximum_text(verdicts: &[Verdict]) -> String {
    let mut s = format!(
        "Is E(α) ≤ E(0) for all α ∈ [0°, 90°)? Scan every {STEP_DEG}° (Phong: closed forms at \
         64 bits; Blinn–Phong: the half-vector integral in f64), golden-section refinement at \
         interior maxima, E″(0) from a second difference at 256 bits (Phong) or 96 bits \
         (Blinn–Phong) (E′(0) = 0 by symmetry).\n\n"
    );
    s.push_str(&format!(
        "{:<18} {:>11} {:>7} {:>10} {:>24} {:>22}\n",
        "lobe", "n", "holds", "violated", "largest E(α)/E(0), α>0", "max E″(0)/E(0)"
    ));
    let mut lobes: Vec<Lobe> = verdicts.iter().map(|v| v.lobe).collect();
    lobes.dedup();
    for lobe in lobes {
        let vs: Vec<&Verdict> = verdicts.iter().filter(|v| v.lobe == lobe).collect();
        let (lo, hi) = (
            vs.iter().map(|v| v.n).fold(f64::INFINITY, f64::min),
            vs.iter().map(|v| v.n).fold(f64::NEG_INFINITY, f64::max),
        );
        let holds = vs.iter().filter(|v| v.holds).count();
        let best = vs
            .iter()
            .filter(|v| !v.flat)
            .max_by(|a, b| a.max_ratio.total_cmp(&b.max_ratio));
        let curv = vs
            .iter()
            .filter(|v| !v.flat)
            .map(|v| v.curvature)
            .fold(f64::NEG_INFINITY, f64::max);
        s.push_str(&format!(
            "{:<18} {:>11} {:>7} {:>10} {:>24} {:>22}\n",
            lobe.name(),
            format!("{lo}..={hi}"),
            holds,
            vs.len() - holds,
            best.map_or("flat".into(), |b| format!(
                "{:.12} (n={}, {:.1}°)",
                b.max_ratio, b.n, b.max_at_deg
            )),
            if curv.is_finite() {
                format!("{curv:.6}")
            } else {
                "—".into()
            },
        ));
    }
    for v in verdicts.iter().filter(|v| !v.holds) {
        s.push_str(&format!(
            "\nVIOLATION {} n = {}: E(α)/E(0) = {} at α = {:.9}°; the normalizing factor would be 1/max E = {}\n",
            v.lobe,
            v.n,
            v.counterexample.as_deref().unwrap_or("?"),
            v.max_at_deg,
            v.true_factor.as_deref().unwrap_or("?"),
        ));
    }
    let flat: Vec<String> = verdicts
        .iter()
        .filter(|v| v.flat)
        .map(|v| format!("{} n = {}", v.lobe, v.n))
        .collect();
    if !flat.is_empty() {
        s.push_str(&format!(
            "\nFlat (E constant in α, the maximum is everywhere): {}\n",
            flat.join(", ")
        ));
    }
    s
}

/// The directional-energy table of `albedo`: E(α) and F(n)·E(α) to `digits` digits per angle,
/// and, for a cross-checked table, how far the two independent computations agree.
pub fn albedo_text(lobe: Lobe, n: &str, digits: u64, rows: &[AlbedoRow]) -> String {
    let w = digits as usize + 6;
    let cross = rows.iter().any(|r| r.agreement_digits.is_some());
    let mut s = format!(
        "{lobe}, n = {n}: directional energy E(α) and normalized albedo F(n)·E(α) = E(α)/E(0), {digits} digits\n{:>8}  {:>w$}  {:>w$}",
        "α (°)", "E(α)", "F(n)·E(α)",
    );
    s.push_str(if cross { "       agree\n" } else { "\n" });
    for r in rows {
        let _ = write!(s, "{:>8}  {:>w$}  {:>w$}", r.alpha_deg, r.energy, r.albedo);
        match r.agreement_digits {
            Some(a) => {
                let _ = writeln!(s, "  {a:>10.1}");
            }
            None => s.push('\n'),
        }
    }
    if cross {
        s.push_str("agree: decimal digits to which the two independent computations agree at the final precision\n");
    }
    s
}

/// The errors of `approx LOBE --n …`: one line per approximation and exponent.
pub fn errors_at_text(lobe: Lobe, rows: &[crate::study::approximations::ErrorAt]) -> String {
    let mut s = format!(
        "{lobe}: relative error r(n) = A(n)/F(n) − 1 (positive: more energy out than in)\n{:>10}  {:<16}  {:>14}  {:>14}  {:>11}\n",
        "n", "approximation", "exact F(n)", "A(n)", "r(n)"
    );
    for r in rows {
        let rel = resolved_percent(r.rel, r.resolved);
        let _ = writeln!(
            s,
            "{:>10}  {:<16}  {:>14}  {:>14}  {rel:>11}",
            r.n, r.formula, r.exact, r.approx
        );
    }
    s.push_str(&wrap_note(crate::study::approximations::FIGURES));
    s
}

/// One lobe's run of the interval route, timed by the caller.
#[derive(Clone, Debug, serde::Serialize)]
pub struct BoxRun {
    /// The lobe.
    pub lobe: crate::lobe::Lobe,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// What the search found.
    #[serde(flatten)]
    pub outcome: crate::albedo::branch_and_bound::Outcome,
}

/// `albedo --prove-max`, the interval route: per lobe its verdict, boxes, smallest certified
/// margin and time.
pub fn peak_boxes_text(runs: &[BoxRun]) -> String {
    use crate::albedo::branch_and_bound::Verdict;
    let Some(first) = runs.first() else {
        return String::new();
    };
    let (n, from_deg) = (
        &first.outcome.certificate.n,
        &first.outcome.certificate.alpha_deg[0],
    );
    let mut s = format!(
        "\nThe interval route (docs/math.md, § The interval route): E(0) − E(α) enclosed on boxes\n\
         of n × α, n ∈ [{}, {}], α ∈ [{from_deg}°, 90°], the integrand's enclosure n-free per cell.\n\n",
        n[0], n[1]
    );
    for r in runs {
        let o = &r.outcome;
        let verdict = match o.verdict {
            Verdict::Proved => "proved",
            Verdict::Refuted => "refuted",
            Verdict::Undecided => "undecided",
        };
        s.push_str(&format!(
            "{:<18} {verdict:<10} {} boxes in {} strips, {:.1} s\n",
            r.lobe.name(),
            o.boxes,
            o.strips,
            r.seconds
        ));
        if let Some(m) = &o.min_margin {
            s.push_str(&format!(
                "{:<18} smallest certified margin (E(0) − E(α))/E(0) ≥ {m}\n",
                ""
            ));
        }
        if let Some(m) = &o.min_margin_per_n {
            s.push_str(&format!(
                "{:<18} near n = 0, where the lobe is flat: (E(0) − E(α))/(n·E(0)) ≥ {m}\n",
                ""
            ));
        }
        if let Some(w) = &o.witness {
            s.push_str(&format!(
                "{:<18} counterexample at n = {}, α = {}°: (E(0) − E(α))/E(0) ∈ [{}, {}]\n",
                "", w.n, w.alpha_deg, w.margin[0], w.margin[1]
            ));
        }
        for u in o.undecided.iter().take(3) {
            s.push_str(&format!(
                "{:<18} undecided: α ∈ [{}°, {}°], n ∈ [{}, {}]\n",
                "", u[0], u[1], u[2], u[3]
            ));
        }
    }
    s
}

/// `albedo --prove-max --json`: the findings and the interval route's runs.
pub fn peak_json(findings: &[crate::albedo::peak::Finding], runs: &[BoxRun]) -> String {
    super::json_pretty(&serde_json::json!({
        "findings": findings,
        "interval_route": runs,
    }))
}

/// `albedo --check-certificate`: one line per certificate.
pub fn box_check_text(
    results: &[Result<crate::albedo::box_check::Checked, crate::albedo::box_check::CheckError>],
) -> String {
    let mut s = String::new();
    for r in results {
        match r {
            Ok(c) => s.push_str(&format!(
                "{:<18} accepted: {} boxes in {} strips, each re-enclosed by the checker\n",
                c.lobe.name(),
                c.boxes,
                c.strips
            )),
            Err(e) => s.push_str(&format!("REJECTED           {e}\n")),
        }
    }
    s
}

/// `albedo --check-certificate --json`.
pub fn box_check_json(
    results: &[Result<crate::albedo::box_check::Checked, crate::albedo::box_check::CheckError>],
) -> String {
    let rows: Vec<serde_json::Value> = results
        .iter()
        .map(|r| match r {
            Ok(c) => serde_json::json!({"accepted": true, "lobe": c.lobe, "boxes": c.boxes, "strips": c.strips}),
            Err(e) => serde_json::json!({"accepted": false, "reason": e.to_string()}),
        })
        .collect();
    super::json_pretty(&rows)
}

/// `albedo --prove-max`: per lobe and range of n, what is known of E(α) ≤ E(0) for every
/// α ∈ [0°, 90°), how, and what was computed (docs/math.md, § Where does the energy peak?).
pub fn peak_text(findings: &[crate::albedo::peak::Finding]) -> String {
    use crate::albedo::peak::{Evidence, Route, Status};
    let mut s = String::from(
        "Where does the energy peak? Is E(α) ≤ E(0) for every light angle α ∈ [0°, 90°)?\n\
         Theorems 1–6 of docs/math.md, § Where does the energy peak?; enclosures at 128 bits.\n\n",
    );
    for f in findings {
        let range = format!(
            "n ∈ {}{}, {}{}",
            if f.lo_open { "(" } else { "[" },
            f.lo.replace('-', "−"),
            f.hi.replace('-', "−"),
            if f.hi_open { ")" } else { "]" }
        );
        let (status, claim) = match (f.status, f.route) {
            (Status::Proved, Route::Inclusion) => (
                "proved",
                "E(α) < E(0) for 0 < α < 90°: the lune lies in R's cap, whose integral is E(0) (Theorem 1)",
            ),
            (Status::Proved, Route::SingleCrossing) => (
                "proved",
                "E(α) < E(0) for n > 0, α > 0 (equal at n = 0): E(α) − E(0) = ∫ (uⁿ − u₀ⁿ)·D(u) du over u = N·H, D ≥ 0 below u₀ = 1/√2, ≤ 0 above (Theorem 5)",
            ),
            (Status::Proved, Route::Dominance) => (
                "proved",
                "E(α) < E(0) for n > 0, α > 0 (equal at n = 0): the mass of N·V dω above each N·H = t is largest at α = 0, by the bathtub principle (Theorem 6)",
            ),
            (Status::Proved, _) => (
                "proved",
                "E does not increase with α: two-point rearrangement of tⁿ₊ and t₊ (Theorem 2, Baernstein–Taylor 1976)",
            ),
            (Status::Refuted, Route::SingleCrossing) => (
                "refuted",
                "E(α) > E(0) for every α > 0: the single crossing of Theorem 5 with uⁿ − u₀ⁿ of the other sign",
            ),
            (Status::Refuted, Route::Dominance) => (
                "refuted",
                "E(α) > E(0) for every α > 0: the dominance of Theorem 6 against the decreasing uⁿ",
            ),
            (Status::Refuted, Route::Divergence) => (
                "refuted",
                "E(0) = 2π/(n+2) is finite but E(α) = ∞ for every α > 0 (Theorem 4)",
            ),
            (Status::Refuted, _) => (
                "refuted",
                "E(α) > E(0) for 0 < α < α*(n): normalizing at L = N creates energy (Theorem 3)",
            ),
            (Status::Undefined, _) => ("undefined", "E(0) = ∞: nothing to normalize"),
        };
        s.push_str(&format!(
            "{:<18} {:<24} {:<10} {claim}\n",
            f.lobe.name(),
            range,
            status
        ));
        let detail = match &f.evidence {
            Evidence::NonIncreasing {
                ns,
                step_deg,
                holds,
            } => format!(
                "seen on enclosures (both computations, every {step_deg}° to 85°) at n = {}: {}",
                ns.join(", ").replace('-', "−"),
                if *holds {
                    "never rises"
                } else {
                    "RISES — the theorem's check failed"
                }
            ),
            Evidence::Ratio {
                n,
                alpha_deg,
                alpha_star_deg,
                lo,
                hi,
                bits,
                above_one,
                excess_lo,
                cross_checked,
            } => format!(
                "{} at n = {}: E({alpha_deg}°)/E(0) ∈ [{lo}, {hi}] at {bits} bits{}{}{}",
                match above_one {
                    Some(true) => "certified counterexample",
                    Some(false) => "enclosure below 1",
                    None => "enclosure that does not separate the ratio from 1",
                },
                n.replace('-', "−"),
                if *above_one == Some(true) && (lo == "1" || lo.starts_with("1.000")) {
                    format!(", E(α)/E(0) − 1 ≥ {excess_lo}")
                } else {
                    String::new()
                },
                alpha_star_deg
                    .as_ref()
                    .map_or(String::new(), |a| format!(", α* = {a}°")),
                if *cross_checked {
                    ", two independent computations"
                } else {
                    ", one computation (the second does not converge here, or not at this precision)"
                }
            ),
            Evidence::TooFine {
                n,
                alpha_star_deg,
                bits,
            } => format!(
                "at n = {}, α* = {alpha_star_deg}° and the gain needs {bits} bits: not computed",
                n.replace('-', "−")
            ),
            Evidence::Witness {
                n,
                alpha_deg,
                margin,
            } => format!(
                "certified counterexample (interval route) at n = {}, α = {alpha_deg}°: (E(0) − E(α))/E(0) ∈ [{}, {}]",
                n.replace('-', "−"),
                margin[0].replace('-', "−"),
                margin[1].replace('-', "−")
            ),
            Evidence::Infinite => {
                "the arc R·V = 0 rises above the horizon, where the lobe is not integrable".into()
            }
            Evidence::Exact => String::new(),
        };
        if !detail.is_empty() {
            s.push_str(&format!("{:<18} {detail}\n", ""));
        }
    }
    s
}
