//! The LaTeX the tool writes is LaTeX it reads: `derive --format latex` for every lobe, and every
//! derivation formula of the generated site, parse back with `check` and verify.

use std::path::Path;
use std::process::Command;

const LOBES: [&str; 4] = ["phong", "phong-brdf", "blinn-phong-brdf", "blinn-phong"];

fn check(path: &Path) -> (i32, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
        .arg("check")
        .arg(path)
        .args(["--seed", "11"])
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr),
    )
}

fn scratch(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("brdfnorm-roundtrip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn derive_latex_checks_back_for_every_lobe() {
    for lobe in LOBES {
        let o = Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
            .args(["derive", lobe, "--format", "latex"])
            .output()
            .unwrap();
        assert!(o.status.success());
        let tex = String::from_utf8(o.stdout).unwrap();
        let (code, out) = check(&scratch(&format!("{lobe}.tex"), &tex));
        assert_eq!(code, 0, "{lobe}:\n{out}");
        let steps = tex.matches("&=").count();
        assert!(
            out.contains("steps hold") && steps >= 5,
            "{lobe}: {steps} aligned steps\n{out}"
        );
    }
}

#[test]
fn the_sites_derivation_displays_check_back() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/site/lobes");
    for lobe in LOBES {
        let page = std::fs::read_to_string(dir.join(format!("{lobe}.md"))).unwrap();
        // The derivation: one aligned display, its rules in the column after `&&`.
        let start = page
            .find("$$\n\\begin{aligned}")
            .expect("an aligned display");
        let end = start + 2 + page[start + 2..].find("$$").unwrap() + 2;
        let display = &page[start..end];
        assert!(display.matches("&=").count() >= 5, "{lobe}: {display}");
        let md = format!("<!-- n: real -->\n{display}\n");
        let (code, out) = check(&scratch(&format!("{lobe}.md"), &md));
        assert_eq!(code, 0, "{lobe}:\n{md}\n{out}");
        assert!(out.contains("steps hold"), "{lobe}:\n{out}");
    }
}
