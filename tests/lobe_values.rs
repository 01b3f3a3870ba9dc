//! The four lobes: exact values in the tool's own notation, route agreement, domains, digits.

use brdfnorm::Quantity;
use brdfnorm::lobe::Error;
use brdfnorm::lobe::{Exponent, Lobe, closed, direct};
use num_rational::BigRational;
use rug::Rational;

fn exact_e(lobe: Lobe, n: i64) -> String {
    closed::energy::<Rational>(lobe, n).unwrap().to_string()
}
fn exact_f(lobe: Lobe, n: i64) -> String {
    closed::energy::<Rational>(lobe, n)
        .unwrap()
        .factor()
        .to_string()
}

/// Exact test vectors, written as `brdfnorm factor --exact` prints them.
#[test]
fn exact_table() {
    use Lobe::*;
    let table: &[(Lobe, i64, &str, &str)] = &[
        (Phong, 0, "2π", "1/(2π)"),
        (Phong, 37, "π/19", "19/π"),
        (PhongBrdf, 0, "π", "1/π"),
        (PhongBrdf, 37, "2π/39", "39/(2π)"),
        (BlinnPhongBrdf, 0, "π", "1/π"),
        (
            BlinnPhongBrdf,
            1,
            "π·(8/15 + 4/15·√2)",
            "(15/4 − 15/8·√2)/π",
        ),
        (BlinnPhongBrdf, 2, "5π/6", "6/(5π)"),
        (BlinnPhongBrdf, -1, "π·(−8/3 + 8/3·√2)", "(3/8 + 3/8·√2)/π"),
        (BlinnPhongBrdf, -2, "π·(4 − 4·ln 2)", "1/(π·(4 − 4·ln 2))"),
        (BlinnPhongBrdf, -4, "π·(−4 + 8·ln 2)", "1/(π·(−4 + 8·ln 2))"),
        (
            BlinnPhongBrdf,
            64,
            "π·(274877906945/(561·2^32))",
            "2409476653056/(274877906945π)",
        ),
        (BlinnPhong, 0, "2π", "1/(2π)"),
        (BlinnPhong, 2, "3π/2", "2/(3π)"),
        (BlinnPhong, -2, "π·(4·ln 2)", "1/(π·(4·ln 2))"),
    ];
    for &(lobe, n, e, f) in table {
        assert_eq!(exact_e(lobe, n), e, "E of {lobe} at n = {n}");
        assert_eq!(exact_f(lobe, n), f, "F of {lobe} at n = {n}");
    }
}

#[test]
fn blinn_phong_brdf_at_one_is_15_2_minus_sqrt2_over_8pi() {
    // F(1) = 15/(8π(1 + √2/2)) = 15(2 − √2)/(8π)
    let f = closed::energy::<Rational>(Lobe::BlinnPhongBrdf, 1)
        .unwrap()
        .factor();
    let brdfnorm::lobe::Factor::Algebraic { times_pi } = f else {
        panic!("algebraic at n = 1")
    };
    let want = brdfnorm::exact::QSqrt2::new(Rational::from((15, 4)), Rational::from((-15, 8)));
    assert_eq!(times_pi, want);
}

/// Route (a) = route (b) over a wide range including negative and exceptional exponents, in both
/// backends, and the binomial route agrees for even n.
#[test]
fn routes_agree_everywhere() {
    for lobe in Lobe::ALL {
        for n in -40..=300 {
            let a = closed::energy::<Rational>(lobe, n);
            let b = direct::energy::<Rational>(lobe, n);
            match (a, b) {
                (Ok(a), Ok(b)) => {
                    assert_eq!(a, b, "{lobe} n = {n}");
                    assert!(a.is_positive(), "{lobe} n = {n}: energy must be positive");
                    if let Some(c) = direct::energy_binomial::<Rational>(lobe, n) {
                        assert_eq!(c, b, "binomial {lobe} n = {n}");
                    }
                }
                (Err(Error::Diverges { .. }), Err(Error::Diverges { .. })) => {
                    assert!(lobe.convergence_bound().is_some_and(|b| n <= b));
                }
                (a, b) => panic!("{lobe} n = {n}: routes disagree on convergence: {a:?} vs {b:?}"),
            }
        }
        for n in [-7, -4, -3, -2, -1, 0, 1, 2, 3, 101, 1000] {
            let (Ok(a), Ok(b)) = (
                closed::energy::<BigRational>(lobe, n),
                closed::energy::<Rational>(lobe, n),
            ) else {
                continue;
            };
            assert_eq!(
                a.over_pi.convert::<Rational>(),
                b.over_pi,
                "backends {lobe} n = {n}"
            );
            let d = direct::energy::<BigRational>(lobe, n).unwrap();
            assert_eq!(d, a, "num backend routes {lobe} n = {n}");
        }
    }
}

#[test]
fn domains_and_their_messages() {
    let e = closed::energy::<Rational>(Lobe::Phong, -1).unwrap_err();
    assert_eq!(e.to_string(), "phong diverges for n ≤ -1 (got n = -1)");
    let e = direct::energy::<Rational>(Lobe::PhongBrdf, -2).unwrap_err();
    assert_eq!(e.to_string(), "phong-brdf diverges for n ≤ -2 (got n = -2)");
    assert!(closed::energy::<Rational>(Lobe::PhongBrdf, -1).is_ok());
    assert!(closed::energy::<Rational>(Lobe::BlinnPhong, -100).is_ok());
    let n: Exponent = "-0.999".parse().unwrap();
    assert!(brdfnorm::factor_digits(Lobe::Phong, &n, 10).is_ok());
    let n: Exponent = "-1".parse().unwrap();
    assert!(matches!(
        brdfnorm::factor_digits(Lobe::Phong, &n, 10),
        Err(Error::Diverges { .. })
    ));
    assert_eq!("phong-brdf".parse::<Lobe>().unwrap(), Lobe::PhongBrdf);
    assert_eq!(
        "blinn".parse::<Lobe>().unwrap_err().to_string(),
        "unknown lobe 'blinn'; expected one of: phong, phong-brdf, blinn-phong-brdf, blinn-phong"
    );
}

/// Digits against an independent source. Provenance: mpmath 1.3.0, `mp.dps = 90`, tanh-sinh
/// `quad` of the reduced integrand 2π∫₀¹ f(t) dt (split at t = 1/2), reciprocal printed with
/// `nstr(…, 60)`. These use no closed form.
#[test]
fn digits_match_independent_quadrature() {
    use Lobe::*;
    let table: &[(Lobe, &str, &str)] = &[
        (
            Phong,
            "37",
            "6.04788783749202275921758300815554575730946653813734505241136",
        ),
        (
            PhongBrdf,
            "37",
            "6.20704278058391809498646677152806011934392618387780150115903",
        ),
        (
            BlinnPhongBrdf,
            "37",
            "1.71951848277726811174799387588767479494368772270527614328826",
        ),
        (
            BlinnPhong,
            "37",
            "1.55176278800713635508568917365250189269267545969767604417076",
        ),
        (
            BlinnPhongBrdf,
            "1",
            "0.349615526791928078058628983725038419010409077470404029134282",
        ),
        (
            BlinnPhongBrdf,
            "-2",
            "0.259334333936252278023348340488318173528336632669608136599604",
        ),
        (
            BlinnPhongBrdf,
            "-4",
            "0.206002156788537593552471713340220444372570223207330399335602",
        ),
        (
            BlinnPhong,
            "-2",
            "0.114806023565821292811024687824400371373477338898485825602362",
        ),
        (
            BlinnPhongBrdf,
            "-1.999999999999",
            "0.259334333936280432384780324478025556074881861139207157836342",
        ),
        (
            BlinnPhongBrdf,
            "-4.000000000001",
            "0.206002156788512487198989718769141300456769190472131474843068",
        ),
        (
            BlinnPhong,
            "-1.999999999999",
            "0.114806023565841187178911175890515232638959285466950714705528",
        ),
        (
            BlinnPhongBrdf,
            "-7/3",
            "0.250028775596932884124724286739109705623553269241058538070378",
        ),
        // quad loses digits on the t^(−1/2) endpoint singularity (it printed …228706377…), so
        // this one is mpmath's 1/(4π) at the same precision.
        (
            Phong,
            "-0.5",
            "0.0795774715459476678844418816862571810172298228702282243738337",
        ),
    ];
    for &(lobe, n, want) in table {
        let n: Exponent = n.parse().unwrap();
        let sig = want
            .trim_start_matches(['0', '.'])
            .bytes()
            .filter(u8::is_ascii_digit)
            .count() as u64;
        // All 60 digits as given (the reference's last digit is rounded, as ours is).
        let got = brdfnorm::digits(lobe, Quantity::Factor, &n, sig).unwrap();
        assert_eq!(got.to_string(), want, "{lobe} n = {n}");
        // And every shorter rounding agrees with rounding the reference string.
        for d in [1u64, 5, 17, 30] {
            let short = brdfnorm::digits(lobe, Quantity::Factor, &n, d).unwrap();
            assert_eq!(
                short.digits,
                round_digits(want, d as usize),
                "{lobe} n = {n}, {d} digits"
            );
        }
    }
}

/// Rounds the significant digits of a decimal string (for reference values with many spare digits).
fn round_digits(s: &str, d: usize) -> String {
    let sig: Vec<u8> = s
        .bytes()
        .filter(u8::is_ascii_digit)
        .skip_while(|&b| b == b'0')
        .collect();
    let mut head: Vec<u8> = sig[..d].to_vec();
    if sig[d] >= b'5' {
        let mut i = d;
        loop {
            i -= 1;
            if head[i] == b'9' {
                head[i] = b'0';
                if i == 0 {
                    head.insert(0, b'1');
                    head.pop();
                    break;
                }
            } else {
                head[i] += 1;
                break;
            }
        }
    }
    String::from_utf8(head).unwrap()
}

/// Next to the 0/0 exponent no cancellation reaches the output: the digits at n = −2 ± 10⁻ᵏ
/// converge to those at −2 as k grows, and are stable when asked for far more digits than k.
#[test]
fn near_exceptional_exponents_keep_all_digits() {
    for (lobe, r) in [
        (Lobe::BlinnPhongBrdf, -2),
        (Lobe::BlinnPhongBrdf, -4),
        (Lobe::BlinnPhong, -2),
    ] {
        let at: Exponent = r.to_string().parse().unwrap();
        let exact = brdfnorm::digits(lobe, Quantity::Energy, &at, 40).unwrap();
        for k in [12u32, 30, 60] {
            let n: Exponent = format!("{r}.{}1", "0".repeat(k as usize - 1))
                .replace("-", "-")
                .parse()
                .unwrap();
            let v = brdfnorm::digits(lobe, Quantity::Energy, &n, 40).unwrap();
            // |E(−2 ± 10⁻ᵏ) − E(−2)| ~ 10⁻ᵏ, so the first ~k digits agree.
            let common = v
                .digits
                .bytes()
                .zip(exact.digits.bytes())
                .take_while(|(a, b)| a == b)
                .count();
            assert!(
                common + 2 >= (k as usize).min(40),
                "{lobe} at {n}: {v} vs {exact}"
            );
        }
    }
}

#[test]
fn real_exponents_are_taken_exactly_as_typed() {
    // 0.1 as a rational is 1/10; through f64 it would be 0.1000000000000000055511151231257827…
    let a: Exponent = "0.1".parse().unwrap();
    let b: Exponent = "1/10".parse().unwrap();
    assert_eq!(a.value(), b.value());
    let fa = brdfnorm::factor_digits(Lobe::Phong, &a, 40).unwrap();
    // (n+1)/(2π) at n = 1/10 is 11/(20π) = 0.17507043740108486934…
    assert_eq!(fa.to_string(), "0.1750704374010848693457721397097657982379");
    for bad in ["", "abc", "1..2", "1/0", "--1", "1e", "0x10", "½"] {
        assert!(
            matches!(bad.parse::<Exponent>(), Err(Error::BadNumber(_))),
            "{bad:?}"
        );
    }
    assert!(matches!(
        "1e30".parse::<Exponent>(),
        Err(Error::ExponentOutOfRange { .. })
    ));
    assert!(matches!(
        "1e999999999999".parse::<Exponent>(),
        Err(Error::ExponentOutOfRange { .. })
    ));
    assert!("1e-999999999999".parse::<Exponent>().is_err());
    assert_eq!("−2".parse::<Exponent>().unwrap().as_integer(), Some(-2));
}
