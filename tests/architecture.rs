//! The layering of docs/architecture.md, held against the code: no module imports a layer above
//! its own, and no two files of one folder import each other in a loop.
//!
//! Imports are read from the source text: every `crate::LAYER` path (in `use` items and inline),
//! and for sibling files every `super::NAME` that names a sibling file. `mod.rs` files are the
//! folder's face (they declare and re-export their children), so they are left out of the loop
//! check; their own imports of other layers still count.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Bottom to top, as docs/architecture.md draws them.
const LAYERS: [&str; 11] = [
    "certificate",
    "exact",
    "numeric",
    "symbolic",
    "lobe",
    "albedo",
    "derivation",
    "verify",
    "study",
    "report",
    "error",
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The source without comments (line and doc comments), so that prose naming a module is not
/// read as an import.
fn code(text: &str) -> String {
    text.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Every identifier that follows `prefix` in `text` (`crate::` → the layer named).
fn after(text: &str, prefix: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for (i, _) in text.match_indices(prefix) {
        let rest = &text[i + prefix.len()..];
        let rest = rest.trim_start_matches('{').trim_start();
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if !name.is_empty() {
            out.insert(name);
        }
        // `crate::{a, b::c}` names several.
        if text[i + prefix.len()..].starts_with('{') {
            let group = &text[i + prefix.len() + 1..];
            let end = group.find('}').unwrap_or(group.len());
            for part in group[..end].split(',') {
                let name: String = part
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() {
                    out.insert(name);
                }
            }
        }
    }
    out
}

fn layer_of(src: &Path, file: &Path) -> Option<&'static str> {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next()?.as_os_str().to_str()?;
    let name = first.strip_suffix(".rs").unwrap_or(first);
    LAYERS.iter().copied().find(|l| *l == name)
}

#[test]
fn no_layer_imports_a_layer_above_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let rank = |l: &str| LAYERS.iter().position(|x| *x == l);
    let mut upward = Vec::new();
    let mut seen = 0;
    for f in &files {
        let Some(layer) = layer_of(&src, f) else {
            continue;
        };
        seen += 1;
        let text = code(&std::fs::read_to_string(f).unwrap());
        for target in after(&text, "crate::") {
            if let (Some(a), Some(b)) = (rank(layer), rank(&target))
                && b > a
            {
                upward.push(format!("{} ({layer}) imports {target}", f.display()));
            }
        }
        // The crate root's façade (`crate::Error`, `crate::digits`, …) sits above every layer.
        for name in [
            "crate::Error",
            "crate::Result",
            "crate::digits",
            "crate::Quantity",
        ] {
            if layer != "error" && text.contains(name) {
                upward.push(format!(
                    "{} ({layer}) uses {name} from the crate root",
                    f.display()
                ));
            }
        }
    }
    assert!(seen > 50, "the walk found only {seen} files");
    assert!(
        upward.is_empty(),
        "imports that run back up:\n{}",
        upward.join("\n")
    );
}

#[test]
fn the_check_sees_an_upward_import() {
    // The reader itself: an import of a higher layer, inline and grouped, is found.
    let text = code(
        "use crate::{exact::QSqrt2, report::x};\nfn f() { crate::study::run(); }\n// crate::cli in prose",
    );
    let found = after(&text, "crate::");
    assert!(found.contains("report") && found.contains("study") && found.contains("exact"));
    assert!(!found.contains("cli"), "comments are not imports");
}

/// Name → child module, from the `pub use child::{A, B};` lines of a folder's mod.rs.
fn reexports(mod_rs: &Path) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let Ok(text) = std::fs::read_to_string(mod_rs) else {
        return out;
    };
    for line in code(&text).lines() {
        let Some(rest) = line.trim().strip_prefix("pub use ") else {
            continue;
        };
        let Some((child, names)) = rest.split_once("::") else {
            continue;
        };
        if child == "crate" || child == "super" {
            continue;
        }
        let names = names
            .trim_end_matches(';')
            .trim_matches(|c| c == '{' || c == '}');
        for n in names.split(',') {
            let n = n.trim();
            if !n.is_empty() {
                out.insert(n.to_string(), child.to_string());
            }
        }
    }
    out
}

#[test]
fn the_loop_check_reads_reexports() {
    let dir = std::env::temp_dir().join(format!("brdfnorm-arch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let m = dir.join("mod.rs");
    std::fs::write(
        &m,
        "mod error;\npub use error::{Error, Result};\npub use x::Y;\n",
    )
    .unwrap();
    let r = reexports(&m);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(r.get("Error").map(String::as_str), Some("error"));
    assert_eq!(r.get("Result").map(String::as_str), Some("error"));
    assert_eq!(r.get("Y").map(String::as_str), Some("x"));
}

#[test]
fn no_two_sibling_files_import_each_other_in_a_loop() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut by_dir: BTreeMap<PathBuf, Vec<PathBuf>> = BTreeMap::new();
    for f in files {
        if f.file_name()
            .is_some_and(|n| n != "mod.rs" && n != "lib.rs" && n != "main.rs")
        {
            by_dir
                .entry(f.parent().unwrap().to_path_buf())
                .or_default()
                .push(f);
        }
    }
    let mut loops = Vec::new();
    for (dir, siblings) in &by_dir {
        let stem = |p: &Path| p.file_stem().unwrap().to_str().unwrap().to_string();
        let names: BTreeSet<String> = siblings.iter().map(|p| stem(p)).collect();
        let module = dir
            .strip_prefix(&src)
            .unwrap()
            .to_str()
            .unwrap()
            .replace('/', "::");
        // `super::Error` names the file that mod.rs re-exports it from (`pub use error::Error`).
        let reexports = reexports(&dir.join("mod.rs"));
        let edges: BTreeMap<String, BTreeSet<String>> = siblings
            .iter()
            .map(|f| {
                let text = code(&std::fs::read_to_string(f).unwrap());
                let mut named = after(&text, "super::");
                if !module.is_empty() {
                    named.extend(after(&text, &format!("crate::{module}::")));
                }
                let to = named
                    .iter()
                    .filter_map(|t| {
                        if names.contains(t) {
                            Some(t.clone())
                        } else {
                            reexports.get(t).cloned()
                        }
                    })
                    .filter(|t| *t != stem(f))
                    .collect();
                (stem(f), to)
            })
            .collect();
        // A loop exists iff some file reaches itself.
        for start in &names {
            let mut stack: Vec<&String> = edges[start].iter().collect();
            let mut visited = BTreeSet::new();
            while let Some(x) = stack.pop() {
                if x == start {
                    loops.push(format!("{}: {start} reaches itself", dir.display()));
                    break;
                }
                if visited.insert(x.clone()) {
                    stack.extend(edges[x].iter());
                }
            }
        }
    }
    assert!(loops.is_empty(), "import loops:\n{}", loops.join("\n"));
}

/// The certificate checker stands alone: it imports no other module of the crate (not the
/// kernel, not the derivations, not even the exact layer) and no crate beyond the integers and
/// rationals it computes with, serde for its format and thiserror for its error — and stays small:
/// about 1 200 lines of code, a fifth of the kernel it re-checks, held here as a ratchet. (The
/// first checker, for the built-in class of six atoms, was under 1 000; reading integrals in any
/// variable, with bases a + b·v, a + b·cos kv, a + b·sin kv and their normal form, took the rest,
/// and the fixes of an independent soundness review a few lines more.)
#[test]
fn the_certificate_checker_imports_nothing_of_the_kernel() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/certificate");
    let mut files = Vec::new();
    rust_files(&dir, &mut files);
    assert!(files.len() >= 4, "{files:?}");
    let allowed = [
        "std",
        "num_bigint",
        "num_rational",
        "num_traits",
        "serde",
        "thiserror",
        "super",
        "self",
    ];
    let mut lines = 0;
    for f in &files {
        let text = code(&std::fs::read_to_string(f).unwrap());
        // Lines of code: comments (the format's documentation) and blank lines not counted.
        lines += text.lines().filter(|l| !l.trim().is_empty()).count();
        let crate_paths = after(&text, "crate::");
        assert!(
            crate_paths.is_empty(),
            "{} imports crate::{crate_paths:?}",
            f.display()
        );
        for l in text
            .lines()
            .map(str::trim)
            .filter(|l| l.starts_with("use "))
        {
            let root = l["use ".len()..]
                .split([':', ';', ' ', '{'])
                .next()
                .unwrap_or("");
            assert!(allowed.contains(&root), "{}: {l}", f.display());
        }
    }
    assert!(
        lines < 1210,
        "the checker has grown to {lines} lines of code"
    );
}

/// The checker of the interval route's certificates re-encloses every box itself: it may use the
/// interval type and the lobe names, never the prover (`branch_and_bound`) nor the albedo
/// routes whose numbers the tests compare it with.
#[test]
fn the_box_checker_does_not_use_the_prover() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/albedo/box_check.rs");
    let text = code(&std::fs::read_to_string(&path).unwrap());
    for forbidden in ["branch_and_bound", "super::", "albedo::", "crate::albedo"] {
        assert!(
            !text.contains(forbidden),
            "box_check.rs mentions {forbidden}"
        );
    }
    let crate_paths = after(&text, "crate::");
    for p in &crate_paths {
        assert!(
            p.starts_with("lobe") || p.starts_with("numeric"),
            "box_check.rs imports crate::{p}"
        );
    }
}
