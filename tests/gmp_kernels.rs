//! GMP's Zen kernels, where `select` installs them, compute the same integers as num-bigint (an
//! independent implementation): products at every size GMP's algorithms switch at (basecase,
//! the Toom variants, the FFT), squares, quotients and remainders (which use the low products and
//! `submul_1`), shifts, complements and gcds.
//!
//! One test function only: `select` writes GMP's global table and must run before any other
//! thread of this process uses GMP.

use brdfnorm::numeric::gmp_kernels::{Kept, Selection, select};
use num_bigint::BigUint;
use rand::{Rng, SeedableRng};
use rug::Integer;
use rug::integer::Order;

fn big(x: &Integer) -> BigUint {
    BigUint::from_bytes_le(&x.to_digits::<u8>(Order::Lsf))
}

fn random(limbs: usize, rng: &mut rand_pcg::Pcg64) -> Integer {
    let words: Vec<u64> = (0..limbs).map(|_| rng.random()).collect();
    Integer::from_digits(&words, Order::Lsf)
}

/// What `select` should do here, decided from `cpuid` independently of the module.
fn expected() -> Selection {
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    {
        let v = std::arch::x86_64::__cpuid(0);
        let mut vendor = Vec::new();
        for w in [v.ebx, v.edx, v.ecx] {
            vendor.extend_from_slice(&w.to_le_bytes());
        }
        let eax = std::arch::x86_64::__cpuid(1).eax;
        let family = ((eax >> 8) & 0xf) + ((eax >> 20) & 0xff);
        if vendor != b"AuthenticAMD" || family < 0x1a {
            return Selection::Kept(Kept::OtherProcessor);
        }
        if !(std::is_x86_feature_detected!("bmi2") && std::is_x86_feature_detected!("adx")) {
            return Selection::Kept(Kept::MissingInstructions);
        }
        // Zen 5 or later: GMP 6.3.0's fat.c stops at family 19h, so the Zen kernels.
        assert_eq!(gmp_mpfr_sys::gmp::VERSION_MINOR, 3, "a GMP other than 6.3");
        Selection::Zen
    }
    #[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
    Selection::Kept(Kept::OtherTarget)
}

#[test]
fn kernels_compute_the_same_integers() {
    // SAFETY: the first statement of the only test: no other thread uses GMP yet.
    let chosen = unsafe { select() };
    assert_eq!(chosen, expected());
    // SAFETY: as above. A second call changes nothing.
    assert_eq!(unsafe { select() }, chosen);

    let mut rng = rand_pcg::Pcg64::seed_from_u64(0x5eed_6a9e);
    // Basecase (below 16 limbs), Toom-2 to Toom-8 (up to 6272), then the FFT; unbalanced
    // operands take the Toom-32/42/63 paths.
    let sizes = [
        1usize, 2, 3, 7, 15, 16, 17, 31, 32, 33, 106, 108, 113, 115, 190, 230, 272, 600, 2500,
        6400, 9000,
    ];
    for (i, &n) in sizes.iter().enumerate() {
        let a = random(n, &mut rng);
        let b = random(sizes[sizes.len() - 1 - i].min(n + 40), &mut rng);
        let (ba, bb) = (big(&a), big(&b));
        assert_eq!(
            big(&Integer::from(&a * &b)),
            &ba * &bb,
            "product at {n} limbs"
        );
        assert_eq!(
            big(&Integer::from(&a * &a)),
            &ba * &ba,
            "square at {n} limbs"
        );
        if b != 0 {
            let (q, r) = a.clone().div_rem_floor(b.clone());
            assert_eq!(
                (big(&q), big(&r)),
                (&ba / &bb, &ba % &bb),
                "division at {n} limbs"
            );
        }
        let s = (n as u32 * 7) % 64 + 1;
        assert_eq!(
            big(&Integer::from(&a << s)),
            &ba << s,
            "left shift at {n} limbs"
        );
        assert_eq!(
            big(&Integer::from(&a >> s)),
            &ba >> s,
            "right shift at {n} limbs"
        );
        // !a = −a − 1: GMP's complement.
        assert_eq!(
            big(&(-Integer::from(!&a))),
            &ba + 1u32,
            "complement at {n} limbs"
        );
        let g = Integer::from(a.gcd_ref(&b));
        assert_eq!(
            big(&g),
            num_integer::Integer::gcd(&ba, &bb),
            "gcd at {n} limbs"
        );
    }
    // One-word gcds (gcd_11).
    for _ in 0..200 {
        let (x, y) = (rng.random::<u64>() | 1, rng.random::<u64>() | 1);
        let g = Integer::from(x).gcd(&Integer::from(y));
        assert_eq!(g, num_integer::Integer::gcd(&x, &y));
    }
}
