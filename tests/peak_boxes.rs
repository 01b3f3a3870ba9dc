//! The interval route to E(α) ≤ E(0) (docs/math.md, § The interval route): its boxes cover the
//! range, its margins are below the true ones (computed by the albedo routes, which share no code
//! with it), lobes whose energy rises off the normal are refuted at a point the albedo routes
//! confirm, and the checker rejects a certificate with a box removed, a strip removed, an
//! enclosure moved, or too few cells.

use brdfnorm::albedo::box_check::{CheckError, NBox, check};
use brdfnorm::albedo::branch_and_bound::{Verdict, prove};
use brdfnorm::albedo::{both, single};
use brdfnorm::lobe::Lobe;
use brdfnorm::numeric::Ball;
use rug::{Float, Rational};

fn r(s: &str) -> Rational {
    s.parse().unwrap()
}

/// (E(0) − E(α))/E(0) at (n, α°) from the default albedo route, enclosed at 128 bits.
fn true_margin(lobe: Lobe, n: &Rational, deg: &Rational) -> (f64, f64) {
    let p = 128;
    let nf = Float::with_val(p, n);
    let a = Float::with_val(p, Float::with_val(p, rug::float::Constant::Pi) * deg) / 180u32;
    let e = single(lobe, &nf, &Ball::exact(a)).unwrap();
    let e0 = single(lobe, &nf, &Ball::exact(Float::with_val(p, 0))).unwrap();
    let m = e0.sub(&e).div(&e0);
    (m.lo().to_f64(), m.hi().to_f64())
}

#[test]
fn the_boxes_cover_the_range_and_their_margins_are_below_the_true_ones() {
    for lobe in [Lobe::PhongBrdf, Lobe::BlinnPhongBrdf] {
        let (a, b, delta) = (r("0"), r("24"), r("20"));
        let o = prove(lobe, &a, &b, &delta, &|_| ());
        assert_eq!(o.verdict, Verdict::Proved, "{lobe}: {:?}", o.undecided);
        let c = &o.certificate;
        // Covering, read off the certificate alone: every point of a grid over the range lies in
        // a box (ends included), and the boxes of a strip do not overlap.
        for i in 0..=40 {
            let deg = &delta + Rational::from((i * 70, 40));
            let strips: Vec<_> = c
                .strips
                .iter()
                .filter(|s| r(&s.alpha_deg[0]) <= deg && deg <= r(&s.alpha_deg[1]))
                .collect();
            assert!(!strips.is_empty(), "{lobe}: α = {deg} in no strip");
            for j in 0..=48 {
                let n = Rational::from((j, 2));
                for s in &strips {
                    let inside = s
                        .boxes
                        .iter()
                        .filter(|x| r(&x.n[0]) <= n && n <= r(&x.n[1]))
                        .count();
                    assert!(
                        (1..=2).contains(&inside),
                        "{lobe}: n = {n} in {inside} boxes"
                    );
                }
            }
        }
        assert!(check(c).is_ok());
        // Each box's certified margin is at most the true margin at its corners and middle.
        for m in o.margins.iter().filter(|m| !m.divided).step_by(7) {
            for (n, deg) in [
                (m.n.0, m.alpha_deg.0),
                (m.n.1, m.alpha_deg.1),
                ((m.n.0 + m.n.1) / 2.0, (m.alpha_deg.0 + m.alpha_deg.1) / 2.0),
            ] {
                let (n, deg) = (
                    Rational::from_f64(n).unwrap(),
                    Rational::from_f64(deg).unwrap(),
                );
                let (_, hi) = true_margin(lobe, &n, &deg);
                assert!(
                    m.log10_margin <= hi.log10() + 1e-9,
                    "{lobe}: n = {n}, α = {deg}: certified 10^{} above the true {hi}",
                    m.log10_margin
                );
            }
        }
    }
}

#[test]
fn lobes_whose_energy_rises_off_the_normal_are_refuted_at_a_confirmed_point() {
    // Modified Phong at −1/2 < n < −2/5 (Theorem 3: E rises below α* ≈ 18°) and Blinn–Phong at
    // n < 0 (Theorem 5: E rises at every α).
    for (lobe, a, b) in [
        (Lobe::PhongBrdf, r("-1/2"), r("-2/5")),
        (Lobe::BlinnPhong, r("-1"), r("-1/2")),
    ] {
        let o = prove(lobe, &a, &b, &r("5"), &|_| ());
        assert_eq!(o.verdict, Verdict::Refuted, "{lobe}");
        let w = o.witness.expect("a witness");
        let (n, deg) = (r(&w.n), r(&w.alpha_deg));
        let in_range = (5.0..=90.0).contains(&deg.to_f64());
        assert!(a <= n && n <= b && in_range, "{w:?}");
        assert!(w.margin[1].parse::<f64>().unwrap() < 0.0, "{w:?}");
        // The albedo routes (both computations) agree that E(α) > E(0) there.
        let p = 128;
        let nf = Float::with_val(p, &n);
        let alpha =
            Float::with_val(p, Float::with_val(p, rug::float::Constant::Pi) * &deg) / 180u32;
        let e = both(lobe, &nf, &Ball::exact(alpha)).unwrap();
        let e0 = both(lobe, &nf, &Ball::exact(Float::with_val(p, 0))).unwrap();
        assert!(e.lo() > e0.hi(), "{lobe} at {w:?}: {e:?} vs {e0:?}");
        // And the witness's enclosure of (E(0) − E(α))/E(0) holds their value.
        let m = e0.sub(&e).div(&e0).mid().to_f64();
        let (lo, hi): (f64, f64) = (w.margin[0].parse().unwrap(), w.margin[1].parse().unwrap());
        assert!(lo <= m && m <= hi, "{lobe}: {m} outside {w:?}");
    }
    // At n = −2 the closed form of E(0) is 0/0 for the Blinn–Phong lobes; its limit is used.
    for lobe in [Lobe::BlinnPhong, Lobe::BlinnPhongBrdf] {
        let o = prove(lobe, &r("-2"), &r("-2"), &r("30"), &|_| ());
        let w = o.witness.expect("a witness");
        let p = 128;
        let nf = Float::with_val(p, -2);
        let deg = r(&w.alpha_deg);
        let alpha =
            Float::with_val(p, Float::with_val(p, rug::float::Constant::Pi) * &deg) / 180u32;
        let e = single(lobe, &nf, &Ball::exact(alpha)).unwrap();
        let e0 = single(lobe, &nf, &Ball::exact(Float::with_val(p, 0))).unwrap();
        let m = e0.sub(&e).div(&e0).mid().to_f64();
        let (lo, hi): (f64, f64) = (w.margin[0].parse().unwrap(), w.margin[1].parse().unwrap());
        assert!(lo <= m && m <= hi && hi < 0.0, "{lobe}: {m} outside {w:?}");
    }
}

#[test]
fn a_tampered_certificate_is_rejected_at_the_box_that_fails() {
    let o = prove(Lobe::BlinnPhong, &r("0"), &r("16"), &r("30"), &|_| ());
    assert_eq!(o.verdict, Verdict::Proved);
    let good = o.certificate;
    assert!(check(&good).is_ok());
    let (si, bi) = (
        good.strips.len() / 2,
        good.strips[good.strips.len() / 2].boxes.len() / 2,
    );
    // One enclosure narrowed to a value the box does not take.
    let mut bad = good.clone();
    let d = &mut bad.strips[si].boxes[bi].d;
    let hi: f64 = d[1].parse().unwrap();
    *d = [format!("{:e}", hi * 4.0), format!("{:e}", hi * 5.0)];
    match check(&bad) {
        Err(CheckError::Box {
            strip,
            index,
            reason,
            ..
        }) => {
            assert_eq!((strip, index), (si, bi));
            assert!(reason.contains("misses"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    // One box removed.
    let mut bad = good.clone();
    bad.strips[si].boxes.remove(bi);
    assert!(
        matches!(check(&bad), Err(CheckError::Covering(ref m)) if m.contains(&format!("strip {si}"))),
        "{:?}",
        check(&bad)
    );
    // One strip removed.
    let mut bad = good.clone();
    bad.strips.remove(si);
    assert!(matches!(check(&bad), Err(CheckError::Covering(_))));
    // Too few cells for the checker to prove the box.
    let mut bad = good.clone();
    bad.strips[0].cells = 1;
    match check(&bad) {
        Err(CheckError::Box { strip, reason, .. }) => {
            assert_eq!(strip, 0);
            assert!(reason.contains("not > 0"), "{reason}");
        }
        other => panic!("{other:?}"),
    }
    // Each strip's boxes merged into one wide box, its enclosure left open: the negative cells
    // must count at the box's larger weight (n₀), and then the lower bound is not positive.
    let mut bad = good.clone();
    for s in &mut bad.strips {
        let (first, last) = (
            s.boxes[0].n[0].clone(),
            s.boxes.last().unwrap().n[1].clone(),
        );
        s.boxes = vec![NBox {
            n: [first, last],
            divided: false,
            d: ["-1e9".into(), "1e9".into()],
        }];
    }
    match check(&bad) {
        Err(CheckError::Box { reason, .. }) => assert!(reason.contains("not > 0"), "{reason}"),
        other => panic!("{other:?}"),
    }
    // A D/n box where the lobe is not flat at n = 0.
    let mut bad = good.clone();
    bad.lobe = "phong".into();
    bad.strips[0].boxes[0].divided = true;
    assert!(matches!(check(&bad), Err(CheckError::Box { .. })));
}

#[test]
fn the_command_writes_a_certificate_that_the_check_accepts_and_refuses_bad_files() {
    let dir = std::env::temp_dir().join(format!("brdfnorm-peak-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cert = dir.join("peak.json");
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_brdfnorm"))
            .args(args)
            .output()
            .unwrap()
    };
    let c = cert.to_str().unwrap();
    let o = run(&[
        "albedo",
        "phong-brdf",
        "--prove-max",
        "--n",
        "0..=32",
        "--from-deg",
        "10",
        "--certificate",
        c,
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("smallest certified margin"), "{text}");
    let o = run(&["albedo", "--check-certificate", c]);
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&o.stdout).contains("accepted"));
    // A certificate whose box is moved: exit 1, the box named.
    let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(&cert).unwrap()).unwrap();
    v[0]["strips"][0]["boxes"][0]["d"] = serde_json::json!(["5", "6"]);
    std::fs::write(&cert, serde_json::to_vec(&v).unwrap()).unwrap();
    let o = run(&["albedo", "--check-certificate", c]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stdout).contains("strip 0"));
    // Not a certificate: one line, exit 2.
    std::fs::write(&cert, b"{}").unwrap();
    let o = run(&["albedo", "--check-certificate", c]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("brdfnorm: ") && err.lines().count() == 1,
        "{err}"
    );
    // A bad smallest angle: exit 2.
    let o = run(&["albedo", "--prove-max", "--n", "0..=4", "--from-deg", "0"]);
    assert_eq!(o.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).ok();
}
