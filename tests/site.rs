//! The generated site: `docs/site/` is exactly `brdfnorm doc`'s output (so the documentation
//! cannot drift from the code), its links resolve, and writing it is safe.

use std::path::Path;

use brdfnorm::report::site::{Page, write};

/// The site, generated once for all the tests of this file (it takes seconds).
fn markdown_site() -> brdfnorm::Result<Vec<Page>> {
    static SITE: std::sync::OnceLock<Vec<Page>> = std::sync::OnceLock::new();
    Ok(SITE
        .get_or_init(|| {
            let json = std::fs::read_to_string(
                Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/bench/points.json"),
            )
            .unwrap();
            brdfnorm::report::site::markdown_site(&json).unwrap()
        })
        .clone())
}

#[test]
fn the_committed_site_is_the_generators_output_byte_for_byte() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/site");
    for page in markdown_site().unwrap() {
        let committed = std::fs::read_to_string(root.join(&page.path)).unwrap_or_else(|_| {
            panic!(
                "docs/site/{} is missing: run `brdfnorm doc --out docs/site`",
                page.path
            )
        });
        assert!(
            committed == page.text,
            "docs/site/{} differs from the generator: run `brdfnorm doc --out docs/site`",
            page.path
        );
    }
}

#[test]
fn every_relative_link_resolves() {
    let pages = markdown_site().unwrap();
    let paths: Vec<&str> = pages.iter().map(|p| p.path.as_str()).collect();
    let mut links = 0;
    for p in &pages {
        let dir = Path::new(&p.path).parent().unwrap_or(Path::new(""));
        for (i, _) in p.text.match_indices("](") {
            let rest = &p.text[i + 2..];
            let target = &rest[..rest.find(')').unwrap()];
            if target.starts_with("http") {
                continue;
            }
            // Normalise a/../b without touching the file system.
            let full = dir.join(target).to_str().unwrap().to_string();
            let mut parts: Vec<&str> = Vec::new();
            for c in full.split('/') {
                match c {
                    ".." => {
                        parts.pop();
                    }
                    "" | "." => {}
                    c => parts.push(c),
                }
            }
            let joined = parts.join("/");
            assert!(
                paths.contains(&joined.as_str()),
                "{}: broken link {target}",
                p.path
            );
            links += 1;
        }
    }
    assert!(links >= 8);
}

#[test]
fn writing_refuses_a_file_and_leaves_other_files_alone() {
    let base = std::env::temp_dir().join(format!("brdfnorm-site-{}", std::process::id()));
    std::fs::create_dir_all(&base).unwrap();
    let keep = base.join("mine.txt");
    std::fs::write(&keep, "not the generator's").unwrap();
    let pages = markdown_site().unwrap();
    write(&base, &pages).unwrap();
    assert_eq!(
        std::fs::read_to_string(&keep).unwrap(),
        "not the generator's"
    );
    assert!(base.join("lobes/phong.md").is_file());
    assert!(write(&keep, &pages).is_err());
    std::fs::remove_dir_all(&base).unwrap();
}

#[test]
fn the_html_site_carries_its_math_as_mathml_and_links_html_pages() {
    let json = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/bench/points.json"),
    )
    .unwrap();
    let pages = brdfnorm::report::site::html_site(&json).unwrap();
    let html: Vec<_> = pages.iter().filter(|p| p.path.ends_with(".html")).collect();
    assert_eq!(html.len(), 9);
    for p in &html {
        assert!(p.text.starts_with("<!DOCTYPE html>"), "{}", p.path);
        assert!(
            !p.text.contains("$$") && !p.text.contains(".md\""),
            "{}",
            p.path
        );
        // The converter reports some failures inside its output; none may reach a page.
        assert!(!p.text.contains("PARSE ERROR"), "{}", p.path);
        if p.path.starts_with("lobes/") {
            assert!(
                !p.text.contains("<code>\\"),
                "{}: a formula fell back to TeX",
                p.path
            );
        }
        let fetches = ["src=\"http", "href=\"http", "<script", "<link"];
        assert!(
            !fetches.iter().any(|f| p.text.contains(f)),
            "{}: no network",
            p.path
        );
    }
    let lobe = html
        .iter()
        .find(|p| p.path == "lobes/blinn-phong-brdf.html")
        .unwrap();
    assert!(
        lobe.text.matches("<math").count() >= 19,
        "every formula is MathML"
    );
    assert!(
        !lobe.text.contains("<code>\\"),
        "no formula fell back to TeX"
    );
    assert!(lobe.text.contains("href=\"../index.html\""));
}

#[test]
fn the_latex_document_is_ascii_and_balanced() {
    let pages = brdfnorm::report::site::latex_document().unwrap();
    let t = std::str::from_utf8(&pages[0].bytes).unwrap();
    assert!(t.starts_with("\\documentclass") && t.ends_with("\\end{document}\n"));
    assert!(t.is_ascii());
    assert_eq!(t.matches('{').count(), t.matches('}').count());
    assert_eq!(t.matches("\\begin{").count(), t.matches("\\end{").count());
    assert_eq!(t.matches("\\section{").count(), 4);
}

#[test]
fn every_derivation_published_on_the_format_page_parses_back_and_checks_as_stated() {
    use brdfnorm::derivation::file::parse_file;
    use brdfnorm::derivation::user::check_file;
    let pages = markdown_site().unwrap();
    let page = pages.iter().find(|p| p.path == "deriv-format.md").unwrap();
    let mut seen = 0;
    for block in page.text.split("\n### `").skip(1) {
        let (head, rest) = block.split_once('\n').unwrap();
        let body = rest.split_once("```text\n").unwrap().1;
        let body = &body[..body.find("```").unwrap()];
        let f = parse_file(body.as_bytes()).unwrap_or_else(|e| panic!("{head}: {}", e.message));
        let r = check_file(head, &f, (0, 64), 30);
        assert_eq!(r.holds, head.contains("every step holds"), "{head}");
        seen += 1;
    }
    assert_eq!(seen, 8);
}
