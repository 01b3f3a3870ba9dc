//! Charts (plotters): SVG for the site — text as SVG text, so no fonts are needed and the files
//! are small — and PNG for the LaTeX document, which pdflatex cannot include as SVG.

use plotters::chart::MeshStyle;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::numeric::quadrature::Claim;
use crate::study::speed_accuracy::{Method, Point};

/// Okabe and Ito's palette, told apart with every common colour-vision deficiency (its yellow,
/// unreadable on white, replaced by a grey), then four darker companions for the methods beyond
/// eight.
const PALETTE: [RGBColor; 12] = [
    RGBColor(0, 114, 178),
    RGBColor(230, 159, 0),
    RGBColor(0, 158, 115),
    RGBColor(213, 94, 0),
    RGBColor(86, 180, 233),
    RGBColor(204, 121, 167),
    RGBColor(0, 0, 0),
    RGBColor(110, 110, 110),
    RGBColor(0, 73, 115),
    RGBColor(150, 100, 0),
    RGBColor(0, 100, 73),
    RGBColor(140, 60, 0),
];

/// Charts are drawn at `SCALE` times their display size and their SVG coordinates divided by it
/// ([`descale`]): plotters' backends place everything on whole pixels, which turns a smooth curve
/// into a staircase; at ¼ pixel the curves are smooth.
const SCALE: u32 = 4;

/// A display size in drawing units.
fn s(v: u32) -> u32 {
    v * SCALE
}

fn si(v: i32) -> i32 {
    v * SCALE as i32
}

/// The SVG's geometry in display units: every number of a coordinate, size or stroke attribute
/// (and the root's size and viewBox) divided by [`SCALE`], to at most two decimals; a rotation's
/// angle stays (`x1="5"` becomes `x1="1.25"` at a scale of 4).
fn descale(svg: &str) -> String {
    const GEOMETRY: [&str; 14] = [
        "x",
        "y",
        "x1",
        "y1",
        "x2",
        "y2",
        "cx",
        "cy",
        "r",
        "width",
        "height",
        "points",
        "stroke-width",
        "font-size",
    ];
    let scale_numbers = |v: &str, skip_first: bool| -> String {
        let mut out = String::new();
        let mut num = String::new();
        let mut seen = 0;
        let flush = |num: &mut String, out: &mut String, seen: &mut usize| {
            if num.is_empty() {
                return;
            }
            *seen += 1;
            match num.parse::<f64>() {
                Ok(x) if !(skip_first && *seen == 1) => {
                    let t = format!("{:.2}", x / f64::from(SCALE));
                    let t = t.trim_end_matches('0').trim_end_matches('.');
                    out.push_str(if t == "-0" { "0" } else { t });
                }
                _ => out.push_str(num),
            }
            num.clear();
        };
        for c in v.chars() {
            if c.is_ascii_digit() || c == '.' || (c == '-' && num.is_empty()) {
                num.push(c);
            } else {
                flush(&mut num, &mut out, &mut seen);
                out.push(c);
            }
        }
        flush(&mut num, &mut out, &mut seen);
        out
    };
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(k) = rest.find("=\"") {
        let (head, tail) = rest.split_at(k);
        let name_start = head.rfind(|c: char| c.is_whitespace()).map_or(0, |i| i + 1);
        let name = &head[name_start..];
        let Some(end) = tail[2..].find('"') else {
            break;
        };
        let value = &tail[2..2 + end];
        out.push_str(head);
        out.push_str("=\"");
        out.push_str(&match name {
            n if GEOMETRY.contains(&n) || n == "viewBox" => scale_numbers(value, false),
            // rotate(angle, x, y): the angle stays.
            "transform" => scale_numbers(value, true),
            _ => value.to_string(),
        });
        out.push('"');
        rest = &tail[2 + end + 1..];
    }
    out.push_str(rest);
    out
}

fn color(m: Method) -> RGBColor {
    PALETTE[Method::ALL.iter().position(|&x| x == m).unwrap_or(0) % PALETTE.len()]
}

fn lighter(c: RGBColor) -> RGBColor {
    let mix = |x: u8| ((2 * u16::from(x) + 255) / 3) as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// Plotters reported a failure while drawing; its backend errors are generic over the backend,
/// so the message is what survives.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("drawing a chart failed: {0}")]
pub struct ChartError(String);

type Chart = Result<String, ChartError>;

/// Plotters measures text (for legends and labels, in SVG too) and rasterizes it (in PNG) with a
/// registered font: DejaVu Sans, built in (assets/fonts, with its licence), so every chart is
/// the same on every machine and none depends on the fonts installed.
fn ensure_font() {
    static FONT: std::sync::Once = std::sync::Once::new();
    FONT.call_once(|| {
        // Registering can only fail on a malformed font, and this one is fixed at build time.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../../assets/fonts/DejaVuSans.ttf"),
        );
    });
}

/// One entry of a legend drawn beside a plot: the series' colour, its line (0 solid, 1 dashed,
/// 2 dotted, as drawn by [`draw_line`]) and whether its points are marked (circle, triangle,
/// cross by the same index).
struct KeyEntry {
    label: String,
    colour: RGBColor,
    kind: usize,
    marked: bool,
}

/// A series' line: solid, dashed or dotted by `kind`, so series of one colour stay apart.
fn draw_line<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    series: Vec<(f64, f64)>,
    c: RGBColor,
    kind: usize,
) -> Result<(), ChartError>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let style = c.stroke_width(s(2));
    match kind {
        0 => chart.draw_series(LineSeries::new(series, style)),
        1 => chart.draw_series(DashedLineSeries::new(series, s(8), s(5), style)),
        _ => chart.draw_series(DashedLineSeries::new(series, s(2), s(4), style)),
    }
    .map_err(err)?;
    Ok(())
}

/// The legend in its own area beside the plot, so that no data hides under it: a sample of each
/// line (with its dash and marker) and its name, one row each from `top`, rows shrinking (to a
/// floor of 14 pixels) when there are many entries.
fn side_key<DB: DrawingBackend>(
    key: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[KeyEntry],
    top: u32,
) -> Result<(), ChartError>
where
    DB::ErrorType: 'static,
{
    let height = key.dim_in_pixel().1;
    let room = height.saturating_sub(top + s(40));
    let row = s(19).min((room / entries.len().max(1) as u32).max(s(14)));
    for (k, e) in entries.iter().enumerate() {
        let y = (top + row * k as u32) as i32;
        let style = e.colour.stroke_width(s(2));
        let sample = vec![(si(6), y), (si(34), y)];
        match e.kind {
            0 => key.draw(&PathElement::new(sample, style)),
            1 => key.draw(&DashedPathElement::new(sample, s(8), s(5), style)),
            _ => key.draw(&DashedPathElement::new(sample, s(2), s(4), style)),
        }
        .map_err(err)?;
        if e.marked {
            mark(key, e.kind, (si(20), y), e.colour)?;
        }
        key.draw(&Text::new(
            e.label.clone(),
            (si(42), y - si(7)),
            ("sans-serif", s(12)).into_font(),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// The mesh in the house style, at the drawing scale: 13-pixel labels, 14-pixel axis
/// descriptions, faint grid lines one pixel wide.
fn mesh_style<'m, 'a, 'b, X, Y, DB>(
    m: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged,
    Y: Ranged,
    DB: DrawingBackend,
{
    m.label_style(("sans-serif", s(13)))
        .axis_desc_style(("sans-serif", s(14)))
        .bold_line_style(BLACK.mix(0.2).stroke_width(s(1)))
        .light_line_style(BLACK.mix(0.07).stroke_width(s(1)))
        .axis_style(BLACK.stroke_width(s(1)))
        .set_all_tick_mark_size(s(5))
}

fn err<E: std::fmt::Display>(e: E) -> ChartError {
    ChartError(e.to_string())
}

/// A point marker of one of three shapes (the digit targets of one method: circle, triangle,
/// cross), so that series of one colour stay apart in print and for every reader.
fn mark<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    kind: usize,
    at: (i32, i32),
    c: RGBColor,
) -> Result<(), ChartError>
where
    DB::ErrorType: 'static,
{
    match kind {
        0 => area.draw(&Circle::new(at, s(3), c.filled())),
        1 => area.draw(&TriangleMarker::new(at, s(4), c.filled())),
        _ => area.draw(&Cross::new(at, s(4), c.stroke_width(s(2)))),
    }
    .map_err(err)
}

/// Correct digits against time (log scale), one curve per method and digit target, for one lobe
/// and n: the Pareto front of every way of getting the number. A method's digit targets share its
/// colour and differ in line (solid, dashed, dotted) and marker (circle, triangle, cross); the
/// legend stands beside the plot, so no data hides under it, and the axes are fitted to the data.
pub fn digits_vs_time(points: &[Point], title: &str) -> Chart {
    ensure_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (s(900), s(560))).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", s(20))).map_err(err)?;
        let (plot, key) = root.split_horizontally(s(680));
        let tmin = points
            .iter()
            .map(|p| p.seconds)
            .filter(|s| *s > 0.0)
            .fold(f64::INFINITY, f64::min)
            .max(1e-9);
        let tmax = points
            .iter()
            .map(|p| p.seconds)
            .fold(0.0, f64::max)
            .max(tmin * 10.0);
        // Digits on a log scale too: f64 rules (≤ 17) and 10³-digit rules on one chart; a point
        // with no correct digit sits on the floor at ½.
        let dmax = points.iter().map(|p| p.correct_digits).fold(1.0, f64::max) * 1.5;
        let mut chart = ChartBuilder::on(&plot)
            .margin(s(12))
            .x_label_area_size(s(40))
            .y_label_area_size(s(50))
            .build_cartesian_2d(
                (tmin / 1.5..tmax * 1.5).log_scale(),
                (0.5..dmax).log_scale(),
            )
            .map_err(err)?;
        mesh_style(&mut chart.configure_mesh())
            .x_desc("time (seconds, log scale; best of repeats, nodes included)")
            .x_label_formatter(&|x| format!("{x:.0e}"))
            .y_desc("correct significant digits (log scale)")
            .y_label_formatter(&|y| format!("{y}"))
            .draw()
            .map_err(err)?;
        let mut keys: Vec<(Method, Option<u64>)> =
            points.iter().map(|p| (p.method, p.digits)).collect();
        keys.dedup();
        keys.sort_by_key(|k| (Method::ALL.iter().position(|&m| m == k.0), k.1));
        keys.dedup();
        let mut entries = Vec::new();
        for (m, d) in keys {
            let mut series: Vec<(f64, f64)> = points
                .iter()
                .filter(|p| p.method == m && p.digits == d)
                .map(|p| (p.seconds.max(tmin), p.correct_digits.max(0.5)))
                .collect();
            series.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut targets: Vec<Option<u64>> = points
                .iter()
                .filter(|p| p.method == m)
                .map(|p| p.digits)
                .collect();
            targets.sort();
            targets.dedup();
            let kind = targets.iter().position(|&t| t == d).unwrap_or(0);
            let c = color(m);
            draw_line(&mut chart, series.clone(), c, kind)?;
            let pts = series.iter().copied();
            match kind {
                0 => chart.draw_series(pts.map(|p| Circle::new(p, s(3), c.filled()))),
                1 => chart.draw_series(pts.map(|p| TriangleMarker::new(p, s(4), c.filled()))),
                _ => chart.draw_series(pts.map(|p| Cross::new(p, s(4), c.stroke_width(s(2))))),
            }
            .map_err(err)?;
            let label = match d {
                Some(d) => format!("{} @{d}", m.name()),
                None => m.name().to_string(),
            };
            entries.push(KeyEntry {
                label,
                colour: c,
                kind,
                marked: true,
            });
        }
        side_key(&key, &entries, s(50))?;
        root.present().map_err(err)?;
    }
    Ok(descale(&svg))
}

/// Correct digits against n for each f64 method (the rules a renderer would use, and Monte Carlo)
/// at a fixed time budget: the best it achieves in at most `budget` seconds — where each breaks
/// down as the lobe sharpens. (The arbitrary-precision methods reach their targets everywhere
/// and would flatten this scale; their costs are in the digits-against-time charts.)
pub fn digits_vs_n(points: &[Point], budget: f64, title: &str) -> Chart {
    ensure_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (s(900), s(560))).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let ns: Vec<i64> = {
            let mut v: Vec<i64> = points.iter().map(|p| p.n).collect();
            v.sort();
            v.dedup();
            v
        };
        let nmax = (*ns.last().unwrap_or(&1)).max(1) as f64;
        let dmax = 17.5;
        let root = root.titled(title, ("sans-serif", s(20))).map_err(err)?;
        let (plot, key) = root.split_horizontally(s(700));
        let mut chart = ChartBuilder::on(&plot)
            .margin(s(12))
            .x_label_area_size(s(40))
            .y_label_area_size(s(50))
            .build_cartesian_2d((0.5..nmax * 2.0).log_scale(), 0.0..dmax)
            .map_err(err)?;
        mesh_style(&mut chart.configure_mesh())
            .x_label_formatter(&|x| format!("{x:.0}"))
            .x_desc("n (log scale; n = 0 drawn at 0.5)")
            .y_desc("correct digits within the budget")
            .draw()
            .map_err(err)?;
        let mut entries = Vec::new();
        for m in Method::ALL.into_iter().filter(|m| m.is_f64()) {
            let series: Vec<(f64, f64)> = ns
                .iter()
                .filter_map(|&n| {
                    points
                        .iter()
                        .filter(|p| p.method == m && p.n == n && p.seconds <= budget)
                        .map(|p| p.correct_digits)
                        .reduce(f64::max)
                        .map(|d| ((n as f64).max(0.5), d))
                })
                .collect();
            if series.is_empty() {
                continue;
            }
            let c = color(m);
            draw_line(&mut chart, series.clone(), c, 0)?;
            chart
                .draw_series(series.into_iter().map(|p| Circle::new(p, s(3), c.filled())))
                .map_err(err)?;
            entries.push(KeyEntry {
                label: m.name().to_string(),
                colour: c,
                kind: 0,
                marked: true,
            });
        }
        side_key(&key, &entries, s(50))?;
        root.present().map_err(err)?;
    }
    Ok(descale(&svg))
}

/// What a reader asks of an error estimate: actual minus claimed correct digits, per method, for
/// every converged run — honest where ≥ 0. One row per method, so the f64 rules (claims near 16
/// digits) and the 10³-digit rules are each visible on one axis.
pub fn claimed_vs_actual(points: &[Point], title: &str) -> Chart {
    ensure_font();
    // One row per (method, kind of claim): a proven bound and an estimate are read differently.
    let rows: Vec<(Method, Claim, Vec<f64>)> = Method::ALL
        .iter()
        .flat_map(|&m| [Claim::Bound, Claim::Estimate].map(|c| (m, c)))
        .filter_map(|(m, claim)| {
            let d: Vec<f64> = points
                .iter()
                .filter(|p| p.method == m && p.converged && p.claim == Some(claim))
                .filter_map(|p| p.claimed_digits.map(|c| p.correct_digits - c))
                .collect();
            (!d.is_empty()).then_some((m, claim, d))
        })
        .collect();
    let all = rows.iter().flat_map(|(_, _, d)| d.iter().copied());
    let lo = all.clone().fold(-1.0, f64::min).floor() - 0.5;
    let hi = all.fold(1.0, f64::max).ceil() + 0.5;
    let mut svg = String::new();
    {
        let height = 120 + 34 * rows.len() as u32;
        let root = SVGBackend::with_string(&mut svg, (s(760), s(height))).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let n = rows.len() as f64;
        let names: Vec<String> = rows
            .iter()
            .map(|(m, c, _)| format!("{} ({})", m.name(), c.name()))
            .collect();
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", s(20)))
            .margin(s(12))
            .x_label_area_size(s(40))
            .y_label_area_size(s(230))
            .build_cartesian_2d(lo..hi, -0.5..n - 0.5)
            .map_err(err)?;
        mesh_style(&mut chart.configure_mesh())
            .x_desc("actual − claimed correct digits (≥ 0: the claim was honest)")
            .y_labels(rows.len().max(1))
            .y_label_formatter(&|y| {
                let k = y.round();
                if (y - k).abs() < 1e-9 && k >= 0.0 && (k as usize) < names.len() {
                    names[k as usize].to_string()
                } else {
                    String::new()
                }
            })
            .disable_y_mesh()
            .draw()
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                vec![(0.0, -0.5), (0.0, n - 0.5)],
                BLACK.stroke_width(s(2)),
            ))
            .map_err(err)?;
        for (k, (m, _, d)) in rows.iter().enumerate() {
            let c = color(*m);
            chart
                .draw_series(
                    d.iter()
                        .map(|&x| Circle::new((x, k as f64), s(4), c.mix(0.75).filled())),
                )
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(descale(&svg))
}

/// The stability map of one lobe: error in ulps (log scale) against n, every form in f32 (lighter)
/// and f64, and the f64 methods; left panel n ∈ [−6, 10] linear, right panel n ∈ [10, 10⁷] log.
/// NaN or infinite results are drawn at the top of the scale (10²⁰ ulps); errors above it clip.
pub fn stability(samples: &[crate::study::stability::Sample], lobe: crate::lobe::Lobe) -> Chart {
    ensure_font();
    use crate::lobe::forms::Form;
    use crate::numeric::binary::Binary;
    use crate::study::stability::Source;
    const TOP: f64 = 1e20;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (s(1400), s(620))).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root
            .titled(
                &format!("{lobe}: error of each way of computing F(n), ulps of the format"),
                ("sans-serif", s(20)),
            )
            .map_err(err)?;
        let (plots, key) = root.split_horizontally(s(1180));
        let (left, right) = plots.split_horizontally(s(480));
        let mut sources: Vec<Source> = Vec::new();
        for s in samples.iter().filter(|s| s.lobe == lobe) {
            if !sources.contains(&s.source) {
                sources.push(s.source);
            }
        }
        let colour = |src: Source| -> RGBColor {
            match src {
                Source::Form(f, b) => {
                    let i = Form::ALL.iter().position(|&x| x == f).unwrap_or(0);
                    let c = PALETTE[i % PALETTE.len()];
                    if b == Binary::F32 {
                        lighter(lighter(c))
                    } else {
                        c
                    }
                }
                // Methods after the forms in the palette, and drawn with markers.
                Source::Method(m) => {
                    let i = crate::study::stability::METHODS
                        .iter()
                        .position(|x| x.0 == m)
                        .unwrap_or(0);
                    PALETTE[(Form::ALL.len() + i) % PALETTE.len()]
                }
            }
        };
        let series = |src: Source, lo: f64, hi: f64| -> Vec<(f64, f64)> {
            samples
                .iter()
                .filter(|s| s.lobe == lobe && s.source == src && s.n >= lo && s.n <= hi)
                .map(|s| {
                    let u = if s.ulps.is_finite() { s.ulps } else { TOP };
                    (s.n, u.clamp(0.1, TOP))
                })
                .collect()
        };
        let mut lc = ChartBuilder::on(&left)
            .margin(s(10))
            .x_label_area_size(s(40))
            .y_label_area_size(s(60))
            .build_cartesian_2d(-6.0..10.0, (0.1..TOP).log_scale())
            .map_err(err)?;
        mesh_style(&mut lc.configure_mesh())
            .x_desc("n (linear)")
            .y_desc("error (ulps, log scale)")
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .draw()
            .map_err(err)?;
        let mut rc = ChartBuilder::on(&right)
            .margin(s(10))
            .x_label_area_size(s(40))
            .y_label_area_size(s(60))
            .build_cartesian_2d((10.0..1e7).log_scale(), (0.1..TOP).log_scale())
            .map_err(err)?;
        mesh_style(&mut rc.configure_mesh())
            .x_desc("n (log scale)")
            .x_label_formatter(&|x| format!("{x:.0e}"))
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .draw()
            .map_err(err)?;
        // The top decade is where NaN, ∞ and errors beyond the scale are drawn: shaded and said.
        let band = RGBColor(213, 94, 0).mix(0.10).filled();
        lc.draw_series(std::iter::once(Rectangle::new(
            [(-6.0, TOP / 10.0), (10.0, TOP)],
            band,
        )))
        .map_err(err)?;
        rc.draw_series(std::iter::once(Rectangle::new(
            [(10.0, TOP / 10.0), (1e7, TOP)],
            band,
        )))
        .map_err(err)?;
        rc.draw_series(std::iter::once(Text::new(
            "NaN, ∞ or ≥ 10²⁰ ulps: drawn in this band",
            (14.0, TOP / 2.5),
            ("sans-serif", s(12)).into_font(),
        )))
        .map_err(err)?;
        let l_pts = |src: &Source| series(*src, -6.0, 10.0);
        let mut entries = Vec::new();
        for &src in &sources {
            let c = colour(src);
            // f32 dashed beside its f64 of the same hue: told apart without the lightness.
            let kind = usize::from(matches!(src, Source::Form(_, Binary::F32)));
            draw_line(&mut lc, series(src, -6.0, 10.0), c, kind)?;
            let r = series(src, 10.0, 1e7);
            draw_line(&mut rc, r.clone(), c, kind)?;
            let marked = matches!(src, Source::Method(_));
            entries.push(KeyEntry {
                label: src.label(),
                colour: c,
                kind,
                marked,
            });
            if marked {
                for (chart_pts, is_left) in [(l_pts(&src), true), (r, false)] {
                    let marks = chart_pts
                        .into_iter()
                        .map(|p| Circle::new(p, s(3), c.filled()));
                    if is_left {
                        lc.draw_series(marks).map_err(err)?;
                    } else {
                        rc.draw_series(marks).map_err(err)?;
                    }
                }
            }
        }
        side_key(&key, &entries, s(40))?;
        root.present().map_err(err)?;
    }
    Ok(descale(&svg))
}

/// Normalized albedo F(n)·E(α) = E(α)/E(0) against the light angle, one curve per n (SVG).
pub fn albedo(lobe: crate::lobe::Lobe, curves: &[crate::albedo::Curve]) -> Chart {
    ensure_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (s(ALBEDO_SIZE.0), s(ALBEDO_SIZE.1)))
            .into_drawing_area();
        draw_albedo(&root, lobe, curves)?;
        root.present().map_err(err)?;
    }
    Ok(descale(&svg))
}

/// [`albedo`] as a PNG image of the same size, for documents that cannot include SVG (pdflatex's
/// `\includegraphics`).
///
/// # Errors
/// A drawing or encoding failure.
pub fn albedo_png(
    lobe: crate::lobe::Lobe,
    curves: &[crate::albedo::Curve],
) -> Result<Vec<u8>, ChartError> {
    png(ALBEDO_PNG_SIZE, &|root| draw_albedo(root, lobe, curves))
}

const ALBEDO_SIZE: (u32, u32) = (900, 560);

/// The legend's column beside the albedo plot: room for "n = 256 (on the n = 64 curve)".
const ALBEDO_KEY_WIDTH: u32 = 200;

/// The PNG's display size, smaller than the SVG's: included at 0.9 of the LaTeX document's text
/// width (about 435 pt), its 13-pixel labels print at 13/640·435 ≈ 8.8 pt.
const ALBEDO_PNG_SIZE: (u32, u32) = (640, 420);

/// Draws with the bitmap backend at `size` and encodes the pixels as PNG.
/// Draws a chart on a bitmap area.
type BitmapDraw<'a> =
    dyn Fn(&DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>) -> Result<(), ChartError> + 'a;

fn png(size: (u32, u32), draw: &BitmapDraw<'_>) -> Result<Vec<u8>, ChartError> {
    ensure_font();
    // Drawn at the charts' scale, so the image holds SCALE pixels per display pixel.
    let (w, h) = (s(size.0), s(size.1));
    let mut buf = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        draw(&root)?;
        root.present().map_err(err)?;
    }
    let img = image::RgbImage::from_raw(w, h, buf).ok_or_else(|| err("pixel buffer size"))?;
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .map_err(err)?;
    Ok(out.into_inner())
}

fn draw_albedo<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    lobe: crate::lobe::Lobe,
    curves: &[crate::albedo::Curve],
) -> Result<(), ChartError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(err)?;
    let ymax = curves
        .iter()
        .flat_map(|c| c.1.iter().map(|p| p.1))
        .fold(1.0, f64::max)
        * 1.05;
    // The axis starts a tenth below the lowest value, not at 0 (Phong's curves stay above ½).
    let ymin = curves
        .iter()
        .flat_map(|c| c.1.iter().map(|p| p.1))
        .fold(1.0, f64::min);
    let ymin = ((ymin - 0.05) * 10.0).floor().max(0.0) / 10.0;
    let root = root
        .titled(
            &format!("{lobe}: normalized albedo F(n)·E(α) against the light angle"),
            ("sans-serif", s(20)),
        )
        .map_err(err)?;
    let width = root.dim_in_pixel().0;
    let (plot, key) = root.split_horizontally(width - s(ALBEDO_KEY_WIDTH));
    let mut chart = ChartBuilder::on(&plot)
        .margin(s(12))
        .x_label_area_size(s(40))
        .y_label_area_size(s(50))
        .build_cartesian_2d(0.0..90.0, ymin..ymax)
        .map_err(err)?;
    mesh_style(&mut chart.configure_mesh())
        .x_desc("light angle α from the normal (degrees)")
        .y_desc("F(n)·E(α) = E(α)/E(0)")
        .draw()
        .map_err(err)?;
    // A curve within a line's width of an earlier one is drawn dashed over it, and the legend
    // says so.
    let close = |a: &[(f64, f64)], b: &[(f64, f64)]| {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(p, q)| (p.1 - q.1).abs() <= 0.004 * ymax)
    };
    let mut entries = Vec::new();
    for (i, (n, pts)) in curves.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        let (label, kind) = match curves[..i].iter().find(|(_, q)| close(pts, q)) {
            Some((m, _)) => (format!("n = {n} (on the n = {m} curve)"), 1),
            None => (format!("n = {n}"), 0),
        };
        draw_line(&mut chart, pts.clone(), c, kind)?;
        entries.push(KeyEntry {
            label,
            colour: c,
            kind,
            marked: false,
        });
    }
    side_key(&key, &entries, s(50))
}

/// The interval route's certified margin over (n, α): each proved box drawn in its place, its
/// colour the log₁₀ of its lower bound of (E(0) − E(α))/E(0) (SVG). The n axis is log(1 + n).
pub fn peak_margin(
    lobe: crate::lobe::Lobe,
    outcome: &crate::albedo::branch_and_bound::Outcome,
) -> Chart {
    ensure_font();
    let boxes = &outcome.margins;
    let finite = |b: &&crate::albedo::branch_and_bound::BoxMargin| b.log10_margin.is_finite();
    let lo = boxes
        .iter()
        .filter(finite)
        .map(|b| b.log10_margin)
        .fold(f64::INFINITY, f64::min);
    let hi = boxes
        .iter()
        .filter(finite)
        .map(|b| b.log10_margin)
        .fold(f64::NEG_INFINITY, f64::max);
    // The floor keeps a Phong lobe's 10⁻¹⁰⁰⁰ from flattening the rest of the scale.
    let lo = lo.max(hi - 12.0).floor();
    let hi = hi.ceil().max(lo + 1.0);
    let n_max = boxes.iter().map(|b| b.n.1).fold(1.0, f64::max);
    let colour = |v: f64| {
        let t = ((v.max(lo) - lo) / (hi - lo)).clamp(0.0, 1.0);
        // Dark blue (thin margin) through teal to yellow (wide).
        let stops = [
            (68.0, 1.0, 84.0),
            (33.0, 145.0, 140.0),
            (253.0, 231.0, 37.0),
        ];
        let (i, f) = if t < 0.5 {
            (0, t * 2.0)
        } else {
            (1, t * 2.0 - 1.0)
        };
        let mix = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
        RGBColor(
            mix(stops[i].0, stops[i + 1].0),
            mix(stops[i].1, stops[i + 1].1),
            mix(stops[i].2, stops[i + 1].2),
        )
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (s(ALBEDO_SIZE.0), s(ALBEDO_SIZE.1)))
            .into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root
            .titled(
                &format!("{lobe}: certified margin (E(0) − E(α))/E(0) of each box"),
                ("sans-serif", s(20)),
            )
            .map_err(err)?;
        let width = root.dim_in_pixel().0;
        let (plot, key) = root.split_horizontally(width - s(ALBEDO_KEY_WIDTH));
        let x = |n: f64| (1.0 + n).ln();
        let mut chart = ChartBuilder::on(&plot)
            .margin(s(12))
            .x_label_area_size(s(40))
            .y_label_area_size(s(50))
            .build_cartesian_2d(0.0..x(n_max), 0.0..90.0)
            .map_err(err)?;
        mesh_style(&mut chart.configure_mesh())
            .x_desc("exponent n (axis log(1 + n))")
            .y_desc("light angle α (degrees)")
            .x_label_formatter(&|v| format!("{:.0}", v.exp() - 1.0))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(boxes.iter().map(|b| {
                Rectangle::new(
                    [(x(b.n.0), b.alpha_deg.0), (x(b.n.1), b.alpha_deg.1)],
                    colour(b.log10_margin).filled(),
                )
            }))
            .map_err(err)?;
        // One swatch per power of ten (every second one past 12).
        let decades = (hi - lo) as i32;
        let stride = if decades > 12 { 2 } else { 1 };
        let steps = decades / stride;
        let label_style = ("sans-serif", s(13)).into_font();
        for i in 0..=steps {
            let v = hi - f64::from(i * stride);
            let y = si(60 + 34 * i);
            key.draw(&Rectangle::new(
                [(si(10), y), (si(40), y + si(28))],
                colour(v).filled(),
            ))
            .map_err(err)?;
            key.draw(&Text::new(
                format!("1e{v:.0}"),
                (si(48), y + si(8)),
                label_style.clone(),
            ))
            .map_err(err)?;
        }
        key.draw(&Text::new(
            "lower bound of",
            (si(10), si(20)),
            label_style.clone(),
        ))
        .map_err(err)?;
        key.draw(&Text::new(
            "the margin (per n below 2)",
            (si(10), si(38)),
            label_style,
        ))
        .map_err(err)?;
        root.present().map_err(err)?;
    }
    Ok(descale(&svg))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coinciding_albedo_curves_are_said_to_coincide() {
        let a: Vec<(f64, f64)> = (0..90)
            .map(|d| (f64::from(d), 1.0 - f64::from(d) / 100.0))
            .collect();
        let b: Vec<(f64, f64)> = a.iter().map(|&(x, y)| (x, y - 0.001)).collect();
        let c: Vec<(f64, f64)> = a.iter().map(|&(x, y)| (x, 0.5 * y + 0.4)).collect();
        let svg = albedo(crate::lobe::Lobe::Phong, &[(64.0, a), (256.0, b), (1.0, c)]).unwrap();
        assert!(svg.contains("n = 256 (on the n = 64 curve)"), "{svg}");
        assert!(!svg.contains("n = 1 (on"), "{svg}");
    }

    #[test]
    fn descale_divides_geometry_and_keeps_the_rest() {
        let svg = r#"<svg width="3600" height="2240" viewBox="0 0 3600 2240"><line opacity="0.1" x1="5" y1="-6" stroke-width="4"/><text x="10" font-size="64.6" transform="rotate(270, 40, 80)">a="b"</text></svg>"#;
        assert_eq!(
            descale(svg),
            r#"<svg width="900" height="560" viewBox="0 0 900 560"><line opacity="0.1" x1="1.25" y1="-1.5" stroke-width="1"/><text x="2.5" font-size="16.15" transform="rotate(270, 10, 20)">a="b"</text></svg>"#
        );
    }
}
