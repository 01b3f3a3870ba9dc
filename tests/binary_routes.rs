//! The f32/f64 constants of large integer n come from the real-n enclosure (whose cost does not
//! grow with n), the small ones from the exact value. Across the switch, and far beyond it,
//! every constant must equal the exact value rounded independently: 60 correctly rounded digits
//! of the exact route (`digits`), rounded to the binary format by MPFR.

use brdfnorm::lobe::{EXACT_BINARY_LIMIT, Exponent, Lobe, Quantity, binary, digits};
use brdfnorm::numeric::binary::Binary;
use rug::Float;

fn exact_rounded(lobe: Lobe, n: i64, bits: u32) -> f64 {
    let d = digits(lobe, Quantity::Factor, &Exponent::from_integer(n), 60).unwrap();
    let v = Float::with_val(bits, Float::parse(d.to_string()).unwrap());
    v.to_f64()
}

#[test]
fn large_n_agree_with_the_exact_value_in_both_formats() {
    let limit = EXACT_BINARY_LIMIT as i64;
    let ns = [
        limit - 1,
        limit,
        limit + 1,
        limit + 2,
        1_000,
        4_097,
        65_536,
        99_999,
        1_000_000,
    ];
    for lobe in Lobe::ALL {
        for &n in &ns {
            for (target, bits) in [(Binary::F64, 53), (Binary::F32, 24)] {
                let got =
                    binary(lobe, Quantity::Factor, &Exponent::from_integer(n), target).unwrap();
                assert_eq!(
                    got,
                    exact_rounded(lobe, n, bits),
                    "{lobe:?} at n = {n}, {bits} bits"
                );
            }
        }
    }
}
