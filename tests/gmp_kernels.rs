//! GMP's Zen kernels, where `select` installs them, compute the same integers as num-bigint (an
//! independent implementation): balanced and unbalanced products at the sizes where GMP's
//! algorithms switch (basecase, the Toom variants, the FFT), squares, quotients by short and by
//! long divisors (the latter through GMP's divide-and-conquer division, which uses the low
//! products), exact quotients, shifts, bitwise operations on negative numbers (which complement
//! limbs), and gcds. On Zen 1 to 4, where GMP chooses its Zen kernels itself, the table GMP fills
//! must be the one `select` writes: the module's list is checked against GMP's own choice.
//!
//! One test function only: `select` writes GMP's global table and must run before any other
//! thread of this process uses GMP.

use brdfnorm::numeric::gmp_kernels::{Kept, Selection, Table, select, table};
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

/// Whether the processor is AMD's, and its family, from `cpuid` (the extended family is added to
/// a base family of Fh).
#[cfg(all(
    target_arch = "x86_64",
    target_os = "linux",
    target_pointer_width = "64"
))]
fn amd_family() -> (bool, u32) {
    let v = std::arch::x86_64::__cpuid(0);
    let mut vendor = Vec::new();
    for w in [v.ebx, v.edx, v.ecx] {
        vendor.extend_from_slice(&w.to_le_bytes());
    }
    let eax = std::arch::x86_64::__cpuid(1).eax;
    let base = (eax >> 8) & 0xf;
    let family = if base == 0xf {
        base + ((eax >> 20) & 0xff)
    } else {
        base
    };
    (vendor == b"AuthenticAMD", family)
}

/// What `select` should do here, decided from `cpuid` independently of the module.
fn expected() -> Selection {
    #[cfg(all(
        target_arch = "x86_64",
        target_os = "linux",
        target_pointer_width = "64"
    ))]
    {
        let (amd, family) = amd_family();
        if !amd || family < 0x1a {
            return Selection::Kept(Kept::OtherProcessor);
        }
        if !(std::is_x86_feature_detected!("bmi2") && std::is_x86_feature_detected!("adx")) {
            return Selection::Kept(Kept::MissingInstructions);
        }
        // Zen 5 or later: GMP 6.3.0's fat.c stops at family 19h, so the Zen kernels.
        assert_eq!(gmp_mpfr_sys::gmp::VERSION_MINOR, 3, "a GMP other than 6.3");
        Selection::Zen
    }
    #[cfg(not(all(
        target_arch = "x86_64",
        target_os = "linux",
        target_pointer_width = "64"
    )))]
    Selection::Kept(Kept::OtherTarget)
}

#[test]
fn kernels_compute_the_same_integers() {
    // On Zen 1 to 4 GMP installs its Zen kernels itself: its table must then hold exactly the
    // entries and thresholds `select` writes on Zen 5.
    #[cfg(all(
        target_arch = "x86_64",
        target_os = "linux",
        target_pointer_width = "64"
    ))]
    {
        let (amd, family) = amd_family();
        if amd && (family == 0x17 || family == 0x19) {
            // A product makes GMP fill its table.
            let x = Integer::from(Integer::u_pow_u(3, 5000));
            let _ = Integer::from(&x * &x);
            assert_eq!(
                table(),
                Some(Table::Zen),
                "GMP's own choice, family {family:#x}"
            );
        }
    }
    // SAFETY: no other thread of this process uses GMP (the lines above ran on this one).
    let chosen = unsafe { select() };
    assert_eq!(chosen, expected());
    // A product, so that GMP has filled its table even where `select` left it alone.
    let x = Integer::from(Integer::u_pow_u(3, 5000));
    let _ = Integer::from(&x * &x);
    match chosen {
        Selection::Zen => assert_eq!(table(), Some(Table::Zen)),
        Selection::Kept(Kept::OtherTarget | Kept::OtherGmp) => assert_eq!(table(), None),
        Selection::Kept(Kept::GmpChose) => assert_eq!(table(), Some(Table::Other)),
        Selection::Kept(_) => assert_ne!(table(), None),
    }
    // SAFETY: as above. A second call changes nothing.
    assert_eq!(unsafe { select() }, chosen);

    let mut rng = rand_pcg::Pcg64::seed_from_u64(0x5eed_6a9e);
    // Basecase (below 16 limbs), Toom-2 to Toom-8 (up to 6272), then the FFT; unbalanced
    // operands take the Toom-32/42/63 paths.
    let sizes = [
        1usize, 2, 3, 7, 15, 16, 17, 31, 32, 33, 106, 107, 108, 113, 115, 190, 230, 272, 600, 2500,
        6400, 9000,
    ];
    for (i, &n) in sizes.iter().enumerate() {
        let a = random(n, &mut rng);
        let b = random(sizes[sizes.len() - 1 - i].min(n + 40), &mut rng);
        let same = random(n, &mut rng);
        let (ba, bb, bs) = (big(&a), big(&b), big(&same));
        assert_eq!(
            big(&Integer::from(&a * &b)),
            &ba * &bb,
            "product, {n} limbs"
        );
        assert_eq!(
            big(&Integer::from(&a * &same)),
            &ba * &bs,
            "balanced, {n} limbs"
        );
        assert_eq!(big(&Integer::from(&a * &a)), &ba * &ba, "square, {n} limbs");
        if b != 0 {
            let (q, r) = a.clone().div_rem_floor(b.clone());
            assert_eq!(
                (big(&q), big(&r)),
                (&ba / &bb, &ba % &bb),
                "quotient, {n} limbs"
            );
        }
        // 2n limbs by n: divide and conquer from about 50 limbs, with low products; and exact.
        let wide = Integer::from(&a * &same) + &b;
        let bw = big(&wide);
        let (q, r) = wide.div_rem_floor(same.clone());
        assert_eq!(
            (big(&q), big(&r)),
            (&bw / &bs, &bw % &bs),
            "2n by n, {n} limbs"
        );
        let exact = Integer::from(&a * &same).div_exact(&same);
        assert_eq!(big(&exact), ba, "exact quotient, {n} limbs");
        // −a = !(a − 1) in two's complement, so (−a) AND s = s with the bits of a − 1 cleared.
        let and = Integer::from(&Integer::from(-&a) & &same);
        let a1 = &ba - 1u32;
        assert_eq!(big(&and), &bs - (&bs & &a1), "AND with −a, {n} limbs");
        let s = (n as u32 * 7) % 64 + 1;
        assert_eq!(
            big(&Integer::from(&a << s)),
            &ba << s,
            "left shift, {n} limbs"
        );
        assert_eq!(
            big(&Integer::from(&a >> s)),
            &ba >> s,
            "right shift, {n} limbs"
        );
        let g = Integer::from(a.gcd_ref(&b));
        assert_eq!(
            big(&g),
            num_integer::Integer::gcd(&ba, &bb),
            "gcd, {n} limbs"
        );
    }
    // One-word gcds (gcd_11).
    for _ in 0..200 {
        let (x, y) = (rng.random::<u64>() | 1, rng.random::<u64>() | 1);
        let g = Integer::from(x).gcd(&Integer::from(y));
        assert_eq!(g, num_integer::Integer::gcd(&x, &y));
    }
}
