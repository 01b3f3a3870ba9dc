//! The site's charts keep sub-pixel geometry: plotters places everything on whole pixels, so the
//! charts are drawn at four times their size and their coordinates divided back. A smooth curve
//! then has most of its vertices between pixels; on the whole-pixel grid none would be.

use std::path::Path;

fn svgs(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            svgs(&p, out);
        } else if p.extension().is_some_and(|x| x == "svg") {
            out.push(p);
        }
    }
}

#[test]
fn every_chart_has_fractional_coordinates_and_readable_text() {
    let mut files = Vec::new();
    svgs(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/site"),
        &mut files,
    );
    assert!(files.len() >= 10, "{} charts", files.len());
    for f in &files {
        let svg = std::fs::read_to_string(f).unwrap();
        let coords: Vec<&str> = svg
            .split("points=\"")
            .skip(1)
            .flat_map(|p| p.split('"').next().unwrap().split([' ', ',']))
            .filter(|c| !c.is_empty())
            .collect();
        assert!(!coords.is_empty(), "{}: no curve", f.display());
        let fractional = coords.iter().filter(|c| c.contains('.')).count();
        assert!(
            fractional * 4 >= coords.len(),
            "{}: {fractional} of {} coordinates off the pixel grid",
            f.display(),
            coords.len()
        );
        // Text of at least 11 px at display size (plotters writes the size it was given over
        // 1.24).
        for size in svg.split("font-size=\"").skip(1) {
            let px: f64 = size.split('"').next().unwrap().parse().unwrap();
            assert!(px * 1.24 >= 10.9, "{}: text of {px} px", f.display());
        }
    }
}
