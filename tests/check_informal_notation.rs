//! Notation of informal documents: forum posts (`[tex]…[/tex]`), Greek names written without
//! their backslash, an arrow that replaces a value (`… \rightarrow z = u^{…}`), a brace around
//! rows (`\left\{\begin{array} … \end{array}\right.`), sections that start new cases, and the
//! plain text of code comments (`∫[0,θ]`, `θmax`, `1/2π`, a lead-in ending in a colon, words
//! before the name).
//!
//! Each reading is tested both ways: the true text passes, and the same text with one value
//! changed is rejected at that line, with a witness. The values were checked by hand and against
//! mpmath (`mp.quad`) at n = 0, 1, 7/2.

mod common;

use brdfnorm::derivation::document::Kind;
use brdfnorm::derivation::file::parse_document;
use brdfnorm::derivation::user::Verdict;

fn check(src: &str, kind: Kind) -> Vec<(usize, Verdict)> {
    common::check_kind(src, kind)
}

/// At least `steps` steps hold and every line is a definition, an equation solved later, or a
/// step that holds.
fn all_hold(src: &str, kind: Kind, steps: usize) {
    let r = check(src, kind);
    for (line, v) in &r {
        assert!(
            v.holds() || matches!(v, Verdict::Equation { .. }),
            "line {line}: {v:?}\n{src}"
        );
    }
    let held = r
        .iter()
        .filter(|(_, v)| matches!(v, Verdict::Holds { .. }))
        .count();
    assert!(
        held >= steps,
        "{held} steps hold, wanted {steps}: {r:?}\n{src}"
    );
}

use common::first_false_at;

/// The true text passes with at least `steps` steps, and with `from` replaced by `to` it is
/// rejected first at `line`.
fn both_ways(src: &str, kind: Kind, steps: usize, from: &str, to: &str, line: usize) {
    all_hold(src, kind, steps);
    assert!(
        src.contains(from),
        "the mutation must change the text: {from}"
    );
    first_false_at(&src.replace(from, to), kind, line);
}

#[test]
fn a_forum_post_reads_its_tex_tags_as_display_math() {
    let post = "\
The poster asks about

[tex]\\int_0^{\\pi/2} \\cos^n\\theta \\sin\\theta \\, d\\theta = \\frac{1}{n+1}[/tex]

and whether [itex]x = \\cos\\theta[/itex] is the right substitution. Then

[TEX]\\int_0^1 x^n dx =

\\frac{1}{n+1}[/TEX]
";
    both_ways(
        post,
        Kind::Deriv,
        2,
        "=\n\n\\frac{1}{n+1}",
        "=\n\n\\frac{1}{n+2}",
        9,
    );
    // The prose around the tags is not math: a wrong formula in prose is not a claim.
    let prose = format!("{post}\nSo 1 = 2 in the poster's words.\n");
    all_hold(&prose, Kind::Deriv, 2);
}

#[test]
fn a_greek_name_without_its_backslash_is_the_letter() {
    let md = "$$ \\int_0^{pi/2} \\cos\\theta \\sin\\theta \\, d\\theta = \\frac{1}{2} $$\n";
    both_ways(md, Kind::Markdown, 1, "{pi/2}", "{pi/3}", 1);
    // Two letters that are as likely a product are refused, with both readings offered.
    let f = parse_document(b"$$ E = nu + 1 $$\n$$ = 1 + nu $$\n", Kind::Markdown, None).unwrap();
    let why = &f.unread.first().expect("refused").reason;
    assert!(why.contains("\\nu") && why.contains("n u"), "{why}");
}

#[test]
fn an_arrow_before_a_statement_replaces_the_value() {
    // 1 − u is uniform when u is: the text replaces it, and what follows uses the new z.
    let md = "\
$$ z = (1-u)^{\\frac{1}{2}} \\ \\rightarrow\\ z = u^{\\frac{1}{2}} $$

$$ w = z^4 = u^2 $$
";
    both_ways(md, Kind::Markdown, 1, "= u^2 $$", "= (1-u)^2 $$", 3);
    // `n \to \infty` relates two expressions: not a statement of its own, nothing replaced.
    let f = parse_document(b"$$ a = n \\to \\infty $$\n", Kind::Markdown, None).unwrap();
    assert!(f.claims.iter().all(|c| c.name == "a"), "{:?}", f.claims);
}

#[test]
fn a_brace_around_rows_groups_definitions() {
    let md = "\
$$\\left\\{\\begin{array}{l} r(\\theta)=\\cos^n\\theta\\\\ d(\\theta)=\\cos^n\\theta\\sin\\theta \\end{array}\\right.$$

$$ \\int_0^{\\pi/2} d(\\theta) \\, d\\theta = \\frac{1}{n+1} $$
";
    both_ways(md, Kind::Markdown, 1, "{1}{n+1}", "{1}{n+2}", 3);
    let f = parse_document(md.as_bytes(), Kind::Markdown, None).unwrap();
    assert!(f.unread.is_empty(), "{:?}", f.unread);
}

/// The same name stated for two cases, in two sections.
const TWO_CASES: &str = "\
## The hemisphere

$$ x = \\cos\\theta $$

## Twice the angle's cosine

$$ x = 2\\cos\\theta $$

$$ y = x^2 = 4\\cos^2\\theta $$
";

#[test]
fn a_name_stated_again_in_a_new_section_is_a_new_case() {
    both_ways(TWO_CASES, Kind::Markdown, 1, "= 4\\cos^2", "= \\cos^2", 9);
    // Without the heading the second value resumes the first and is compared with it.
    let flat = TWO_CASES.replace("## Twice the angle's cosine\n", "");
    first_false_at(&flat, Kind::Markdown, 6);
    // A block comment in code is a section too.
    let code = "\
/*
 * x = cos(θ)
 */
/*
 * x = 2*cos(θ)
 * y = x^2 = 4*cos(θ)^2
 */
";
    both_ways(code, Kind::Deriv, 1, "= 4*cos", "= 3*cos", 6);
}

#[test]
fn code_comments_write_intervals_labels_and_divisors_their_way() {
    let code = "\
 * integrating p(θ): P(θ) = ∫[0,θ]sinθ'dθ' = 1-cosθ
 * the area of the cap is s = ∫[0, 2π]∫[0, θmax]sinθdθdφ = 2π(1 - cosθmax)
 * assume p(φ) = 1/2π
 * which gives Q = ∫[0,2π]p(φ)dφ = 1
";
    both_ways(code, Kind::Deriv, 3, "= 1-cosθ", "= 2-cosθ", 1);
    both_ways(
        code,
        Kind::Deriv,
        3,
        "= 2π(1 - cosθmax)",
        "= π(1 - cosθmax)",
        2,
    );
    // 1/2π is 1/(2π): with (1/2)·π the last line would be π², not 1.
    both_ways(code, Kind::Deriv, 3, "dφ = 1\n", "dφ = 2\n", 4);
    // With a space the divisor is the number alone: 1/2 π is π/2.
    all_hold("a = 1/2 π\n= π/2\n", Kind::Deriv, 1);
}
