//! Names a text states more than once, and the notation around them: a constant solved again for
//! a new density (`C = 1/2`, later `C = 3/8`), a symbol derived afresh for a new case (`r₂ = ∫ …`
//! twice), a letter that is an integration variable in one place and an unknown in another,
//! one letter for two densities told apart by their argument (`p(θ)`, `p(φ)`), a display that
//! is a lone expression continued by the display below it, `θ_{max}`, and `[−cos θ]_0^θ`.
//!
//! Each reading is tested both ways: the true text passes, and the same text with one value
//! changed is rejected at that line, with a witness.

mod common;

use brdfnorm::derivation::document::Kind;
use brdfnorm::derivation::file::parse_document;
use brdfnorm::derivation::user::Verdict;

fn check_md(src: &str) -> Vec<(usize, Verdict)> {
    common::check_kind(src, Kind::Markdown)
}

/// Every line is a definition, an equation solved later, or a step that holds.
fn all_hold(src: &str) {
    for (line, v) in check_md(src) {
        assert!(
            v.holds() || matches!(v, Verdict::Equation { .. }),
            "line {line}: {v:?}\n{src}"
        );
    }
}

/// The first line whose verdict is not a pass is `line`, and it is false with a witness.
fn first_false_at(src: &str, line: usize) {
    common::first_false_at(src, Kind::Markdown, line)
}

/// The true text passes, and with `from` replaced by `to` it is rejected first at `line`.
fn both_ways(src: &str, from: &str, to: &str, line: usize) {
    all_hold(src);
    assert!(
        src.contains(from),
        "the mutation must change the text: {from}"
    );
    first_false_at(&src.replace(from, to), line);
}

/// The step at `line` is not decided, for a reason containing `why`.
fn undecided_at(src: &str, line: usize, why: &str) {
    let r = check_md(src);
    match &r.iter().rfind(|(l, _)| *l == line).expect("the line").1 {
        Verdict::Undecided { reason, .. } => assert!(reason.contains(why), "{reason}"),
        other => panic!("line {line}: {other:?}\n{src}"),
    }
}

const TWO_DENSITIES: &str = "\
$$ 1 = \\int_{0}^{2} C \\cdot r dr $$
$$ = C \\cdot \\frac{r^2}{2} \\Big|_{0}^{2} $$
$$ C = \\frac{1}{2} $$

A quadratic density:

$$ 1 = \\int_{0}^{2} C \\cdot r^2 dr $$
$$ = C \\cdot \\frac{r^3}{3} \\Big|_{0}^{2} $$
$$ C = \\frac{3}{8} $$
";

#[test]
fn a_constant_solved_again_for_a_new_equation_takes_the_new_value() {
    // The second solution wrong: rejected where it is stated, not where the first one was.
    both_ways(TWO_DENSITIES, "{3}{8}", "{3}{7}", 9);
    // The first one wrong: the second chain is unaffected.
    let r = check_md(&TWO_DENSITIES.replace("{1}{2} $$", "{1}{3} $$"));
    assert!(matches!(
        r.iter().find(|(l, _)| *l == 3).unwrap().1,
        Verdict::False { .. }
    ));
    assert!(
        r.iter()
            .filter(|(l, _)| *l > 3)
            .all(|(_, v)| v.holds() || matches!(v, Verdict::Equation { .. }))
    );
}

#[test]
fn equations_on_separate_lines_are_solved_by_the_value_after_them() {
    let src = "\
$$ 1 = C \\int_{0}^{2 \\pi} \\int_{0}^{\\pi / 2} \\cos(\\theta) \\sin(\\theta) d\\theta d\\phi $$
$$ 1 = C \\cdot 2 \\pi \\frac{1}{2} $$
$$ 1 = C \\cdot \\pi $$
$$ C = \\frac{1}{\\pi} $$
";
    both_ways(src, "\\cdot 2 \\pi \\frac{1}{2}", "\\cdot 2 \\pi", 2);
}

const RESTATED_DERIVATION: &str = "\
$$ r_2 = \\int_{0}^{\\theta} \\frac{1}{2} \\sin(t) dt $$
$$ = \\frac{1 - \\cos(\\theta)}{2} $$

$$ \\cos(\\theta) = 1 - 2 r_2 $$

Cosine density:

$$ r_2 = \\int_{0}^{\\theta} 2 \\cos(t) \\sin(t) dt $$
$$ = 1 - \\cos^2(\\theta) $$

$$ \\cos(\\theta) = \\sqrt{1 - r_2} $$
";

#[test]
fn a_name_derived_afresh_is_a_new_definition_in_force_after_it() {
    // The new derivation's own step is still checked.
    both_ways(RESTATED_DERIVATION, "= 1 - \\cos^2", "= 1 + \\cos^2", 9);
    // A wrong relation in the name is not passed: false for the r₂ in force, and not decided
    // only because r₂ might mean a case the text left out (see the next test).
    undecided_at(
        &RESTATED_DERIVATION.replace("\\sqrt{1 - r_2}", "\\sqrt{1 - 2 r_2}"),
        11,
        "false if r_2 is the one in force here",
    );
}

#[test]
fn a_relation_in_a_name_that_may_mean_an_unstated_case_is_not_decided() {
    // "The same steps give": r₂ for the hemisphere was never written down, and the relation is
    // false for the r₂ in force. Two definitions of r₂ exist; the honest answer is undecided.
    let src = format!(
        "{RESTATED_DERIVATION}\nUniform on the hemisphere the same steps give\n\n$$ \\cos(\\theta) = 1 - r_2 $$\n"
    );
    undecided_at(&src, 15, "defines r_2 2 times (lines 1, 8)");
    // With one definition of r₂ there is nothing else it could mean: false.
    let once = "$$ r_2 = \\frac{1 - \\cos(\\theta)}{2} $$\n\n$$ \\cos(\\theta) = 1 - r_2 $$\n";
    first_false_at(once, 3);
}

#[test]
fn a_letter_integrated_elsewhere_is_an_unknown_where_a_value_solves_for_it() {
    let src = "\
$$ I = \\int_{0}^{2} x^2 dx = \\frac{8}{3} $$

The median x of p(r) = r/2 solves

$$ \\int_{0}^{x}  \\frac{r}{2} dr  = \\int_{x}^{2}  \\frac{r}{2} dr $$

$$ 0.5 = \\frac{x^2}{4} $$
$$ x^2 = 2$$
$$ x = \\sqrt{2}$$
";
    // A wrong value makes every equation it solves false: the first is reported.
    both_ways(src, "x = \\sqrt{2}", "x = \\sqrt{3}", 5);
}

#[test]
fn one_letter_for_two_densities_is_told_apart_by_its_argument() {
    let src = "\
$$p(\\theta) = \\sin \\theta$$

$$p(\\phi) = \\dfrac{1}{2\\pi}$$

$$P = \\int_0^\\theta p(\\theta) \\, d\\theta = \\int_0^\\theta \\sin \\theta \\, d\\theta$$

$$Q = \\int_0^\\phi p(\\phi) \\, d\\phi = \\dfrac{\\phi}{2\\pi}$$
";
    both_ways(src, "= \\int_0^\\theta \\sin", "= \\int_0^\\theta \\cos", 5);
}

#[test]
fn a_lone_expression_continued_by_the_display_below_starts_the_chain() {
    let src = "\
$$ \\int_{0}^{2 \\pi} \\int_{0}^{\\pi /2} \\cos^3(\\theta) \\sin(\\theta) d\\theta d\\phi $$
$$ = 2 \\pi \\int_{0}^{\\pi/2} \\cos^3(\\theta) \\sin(\\theta) d\\theta = \\frac{\\pi}{2} $$
";
    let r = check_md(src);
    assert_eq!(r.len(), 3, "{r:?}");
    assert_eq!(r[0], (1, Verdict::Definition));
    both_ways(src, "\\frac{\\pi}{2}", "\\frac{\\pi}{4}", 2);
    // Separated by prose, the expression stands alone and the `=` row continues nothing.
    let apart = src.replace(
        "$$\n$$ =",
        "$$\n\nSo, integrating over φ first and then θ, we get\n\n$$ =",
    );
    let r = check_md(&apart);
    assert!(r.iter().all(|(l, _)| *l != 1), "{r:?}");
}

#[test]
fn a_word_as_a_whole_subscript_is_a_label() {
    let src = "$$ S = 2 \\pi (1 - \\cos\\theta_{max}) = 2 \\pi - 2 \\pi \\cos \\theta_{max} $$\n";
    both_ways(src, "- 2 \\pi \\cos", "- \\pi \\cos", 1);
}

#[test]
fn an_evaluation_bar_in_the_letter_of_its_bound() {
    let src = "$$ \\int_0^\\theta \\sin \\theta \\, d\\theta = \\left [ -\\cos \\theta \\right ]_0^{\\theta} = 1 - \\cos \\theta $$\n";
    both_ways(src, "= 1 - \\cos", "= 1 + \\cos", 1);
}

#[test]
fn a_value_stated_again_right_after_its_chain_is_compared_with_it() {
    let src = "$$ F = \\frac{1}{2\\pi} \\int_0^1 2 x \\, dx = \\frac{1}{2\\pi} $$\n$$ F = \\frac{1}{2\\pi} $$\n";
    both_ways(
        src,
        "$$ F = \\frac{1}{2\\pi} $$",
        "$$ F = \\frac{1}{\\pi} $$",
        2,
    );
}

#[test]
fn a_value_stated_again_after_other_claims_is_a_new_case_or_a_slip() {
    let src = "\
$$ x = \\cos(2 \\pi b) \\sqrt{1 - a^2} $$

$$ z = a $$

For the sphere:

$$ x = \\cos(2 \\pi b) \\sqrt{1 - a^2} $$
";
    all_hold(src);
    undecided_at(
        &src.replace(
            "$$\n\nFor the sphere:\n\n$$ x = \\cos(2 \\pi b) \\sqrt{1 - a^2}",
            "$$\n\nFor the sphere:\n\n$$ x = \\cos(2 \\pi b) 2 \\sqrt{a - a^2}",
        ),
        7,
        "x is stated again with a value other than the one at line 1",
    );
}

#[test]
fn a_second_bare_name_at_the_head_of_a_chain_is_an_alias() {
    let src = "$$ F_2 = F^* = \\int_0^{2\\pi}\\int_0^{\\pi/2} B \\cos \\theta \\sin \\theta \\, d\\theta \\, d \\phi = \\pi B $$\n";
    both_ways(src, "= \\pi B", "= 2 \\pi B", 1);
}

#[test]
fn a_hemisphere_integral_with_its_angles_written_out() {
    let src = "$$ \\int_{\\mathcal{H}^2} \\cos^n\\theta\\,\\sin\\theta\\,\\mathrm{d}\\theta\\,\\mathrm{d}\\varphi = \\frac{2\\pi}{n + 1} $$\n";
    let r = check_md(src);
    assert!(r.iter().all(|(_, v)| v.holds()), "{r:?}");
    first_false_at(&src.replace("{2\\pi}{n + 1}", "{2\\pi}{n + 2}"), 1);
    // Only one angle written: refused, naming the missing one.
    let one =
        "$$ \\int_{\\mathcal{H}^2} \\cos\\theta\\,\\sin\\theta\\,\\mathrm{d}\\theta = \\pi $$\n";
    let doc = parse_document(one.as_bytes(), Kind::Markdown, None).unwrap();
    assert!(
        doc.unread
            .iter()
            .any(|u| u.reason.contains("'dφ' after 'dθ'")),
        "{:?}",
        doc.unread
    );
}

#[test]
fn an_operator_name_as_a_whole_subscript_is_a_label() {
    let src = "$$ C = \\frac{1}{\\pi(1-\\cos^2(\\theta_{\\max}))} = \\frac{1}{\\pi \\sin^2 \\theta_{\\max}} $$\n";
    both_ways(src, "\\pi \\sin^2", "\\pi \\cos^2", 1);
}

const BACK_SUBSTITUTION: &str = "\
$$\\begin{aligned}
a^2 \\int_1^2 \\frac{1}{v^2} dv &= a^2 [-\\frac{1}{v}]_1^2
\\end{aligned}$$

Back-substituting $v = a^2 + u^2$:

$$\\begin{aligned}
-a^2 \\frac{1}{v} &= -a^2 \\frac{1}{a^2 + u^2}
\\end{aligned}$$
";

#[test]
fn a_substitution_stated_in_prose_joins_two_names() {
    all_hold(BACK_SUBSTITUTION);
    let r = check_md(BACK_SUBSTITUTION);
    match &r.iter().rfind(|(l, _)| *l == 8).expect("line 8").1 {
        Verdict::Holds { detail, .. } => {
            assert!(
                detail.starts_with("with v = a^2 + u^2 (line 5) substituted"),
                "{detail}"
            )
        }
        other => panic!("{other:?}"),
    }
    // A wrong step, or a substitution that does not make it true, is not passed: without a
    // value that joins them the two names stay two names.
    let why = "the two lines use different free names";
    for (from, to) in [
        ("{a^2 + u^2}\n", "{a^2 + 2u^2}\n"),
        ("$v = a^2 + u^2$", "$v = a^2 - u^2$"),
    ] {
        assert!(BACK_SUBSTITUTION.contains(from));
        undecided_at(&BACK_SUBSTITUTION.replace(from, to), 8, why);
    }
    // Stated after the step, it is not used.
    let after = BACK_SUBSTITUTION.replace("Back-substituting $v = a^2 + u^2$:", "Then:")
        + "\nwhere $v = a^2 + u^2$.\n";
    undecided_at(&after, 8, why);
}
