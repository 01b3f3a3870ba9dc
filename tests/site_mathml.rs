//! The MathML of every generated HTML page, read with an XML parser: each `<math>` element is
//! well-formed, a bracket with limits is one `<msubsup>` on the whole bracketed group (not the
//! lower limit raised to the upper, as a LaTeX→MathML translation wrote it), minus is U+2212,
//! every fence says whether it stretches and only a `\left…\right` pair does, and a function
//! name is applied with U+2061.

use brdfnorm::report::site::{BENCH_DATA, html_site};
use roxmltree::{Document, Node};

/// Every `<math>…</math>` of every HTML page, with the page's path.
fn formulas() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for p in html_site(BENCH_DATA).unwrap() {
        if !p.path.ends_with(".html") {
            continue;
        }
        let mut rest = p.text.as_str();
        while let Some(k) = rest.find("<math") {
            let end = rest[k..].find("</math>").expect("a closed <math>") + k + "</math>".len();
            out.push((p.path.clone(), rest[k..end].to_string()));
            rest = &rest[end..];
        }
    }
    out
}

fn elements<'a>(n: Node<'a, 'a>) -> impl Iterator<Item = Node<'a, 'a>> {
    n.descendants().filter(|d| d.is_element())
}

fn is_fence(n: &Node) -> bool {
    n.has_tag_name("mo") && matches!(n.text(), Some("(" | ")" | "[" | "]"))
}

#[test]
fn every_formula_is_well_formed_mathml_with_the_structure_latex_means() {
    let all = formulas();
    assert!(all.len() > 150, "only {} formulas", all.len());
    let mut brackets_with_limits = 0;
    let mut minus_signs = 0;
    for (page, m) in &all {
        let doc = Document::parse(m).unwrap_or_else(|e| panic!("{page}: {e}\n{m}"));
        for e in elements(doc.root()) {
            // No ASCII hyphen as an operator: minus is U+2212.
            if e.has_tag_name("mo") {
                assert_ne!(e.text(), Some("-"), "{page}: ASCII minus in {m}");
                if e.text() == Some("\u{2212}") {
                    minus_signs += 1;
                }
            }
            // Every fence states whether it stretches, so nothing grows by MathML's default.
            if is_fence(&e) {
                let st = e.attribute("stretchy");
                assert!(st.is_some(), "{page}: a fence without stretchy in {m}");
                // A stretching fence is one of a pair around its group (LaTeX's \left…\right).
                if st == Some("true") {
                    let parent = e.parent_element().unwrap();
                    let kids: Vec<Node> = parent.children().filter(|c| c.is_element()).collect();
                    let first = kids.first().unwrap();
                    let last = kids.last().unwrap();
                    assert!(
                        is_fence(first)
                            && is_fence(last)
                            && first.attribute("stretchy") == Some("true")
                            && last.attribute("stretchy") == Some("true"),
                        "{page}: a stretching fence outside a pair in {m}"
                    );
                }
            }
            // The old translation's mistake: a closing bracket carrying the limits itself.
            if e.has_tag_name("msub") || e.has_tag_name("msubsup") {
                let base = e.children().find(|c| c.is_element()).unwrap();
                assert!(
                    !(base.has_tag_name("mo") && base.text() == Some("]")),
                    "{page}: limits on the closing bracket alone in {m}"
                );
            }
            // A bracket with limits: <msubsup> whose base is the whole [ … ] group.
            if e.has_tag_name("msubsup") {
                let base = e.children().find(|c| c.is_element()).unwrap();
                let kids: Vec<Node> = base.children().filter(|c| c.is_element()).collect();
                if kids.first().is_some_and(|k| k.text() == Some("[")) {
                    assert_eq!(kids.last().unwrap().text(), Some("]"), "{page}: {m}");
                    assert_eq!(
                        e.children().filter(|c| c.is_element()).count(),
                        3,
                        "{page}: base, lower and upper limit in {m}"
                    );
                    brackets_with_limits += 1;
                }
            }
            // A function name is applied to what follows.
            if e.has_tag_name("mi") && matches!(e.text(), Some("cos" | "sin" | "ln")) {
                let applied = match e.parent_element() {
                    Some(p) if p.has_tag_name("msup") => p.next_sibling_element(),
                    _ => e.next_sibling_element(),
                };
                assert_eq!(
                    applied.and_then(|a| a.text().map(str::to_string)),
                    Some("\u{2061}".to_string()),
                    "{page}: {} not applied in {m}",
                    e.text().unwrap()
                );
            }
        }
    }
    // The Blinn–Phong derivations evaluate brackets with limits (steps 7–10 of each).
    assert!(
        brackets_with_limits >= 6,
        "{brackets_with_limits} brackets with limits"
    );
    assert!(minus_signs > 20, "{minus_signs} minus signs");
}

#[test]
fn the_derivation_is_one_aligned_display_per_lobe() {
    for p in html_site(BENCH_DATA).unwrap() {
        if !p.path.starts_with("lobes/") || !p.path.ends_with(".html") {
            continue;
        }
        assert_eq!(p.text.matches("<mtable").count(), 1, "{}", p.path);
        // The result is the display's last line, not repeated in a display of its own.
        assert_eq!(p.text.matches("display=\"block\"").count(), 1, "{}", p.path);
        // The certificate is stated once, not on every step.
        assert_eq!(p.text.matches("symbolic kernel").count(), 1, "{}", p.path);
    }
}
