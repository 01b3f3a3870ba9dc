//! π by the Chudnovsky series with binary splitting, on GMP integers, split across the cores.
//!
//! 1/π = 12·Σₖ (−1)ᵏ(6k)!(13591409 + 545140134k)/((3k)!(k!)³·640320^(3k+3/2)); each term adds
//! log₁₀(640320³/1728) ≈ 14.18 digits. Binary splitting over [a, b) keeps
//! P = Π p(k), Q = Π q(k), T = Σ (±)…, with p(k) = (6k−5)(2k−1)(6k−1), q(k) = k³·640320³/24, so
//! that π = 426880·√10005·Q(0, N)/T(0, N): two big-integer products per split, then one square
//! root and one division in MPFR. The two halves of the top splits run in parallel (rayon).
//!
//! The result is correctly rounded to the requested precision: it is computed with 64 guard bits
//! and a bound of a few ulps, and rounded only when both ends of the bound round alike (else
//! the guard grows). Each precision is computed once per process and cached; below
//! [`THRESHOLD_BITS`] MPFR's own π (an AGM, cached per thread) is used, it is faster there.
//!
//! ```
//! use brdfnorm::numeric::pi::chudnovsky;
//! use rug::{Float, float::Constant};
//! assert_eq!(chudnovsky(20_000), Float::with_val(20_000, Constant::Pi));
//! ```

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use rug::float::{Constant, Round};
use rug::{Float, Integer};

/// Below this precision MPFR's π is used.
pub const THRESHOLD_BITS: u32 = 30_000;

const A: u64 = 13_591_409;
const B: u64 = 545_140_134;
/// 640320³/24.
const C3_24: u64 = 10_939_058_860_032_000;
/// Splits longer than this many terms run their halves in parallel.
const PARALLEL_TERMS: u64 = 2_000;

struct Split {
    p: Integer,
    q: Integer,
    t: Integer,
}

/// P is needed for a left half (T = T₁Q₂ + P₁T₂) and to form its parent's P; the right spine
/// from the top never needs it, which saves the largest products.
fn split(a: u64, b: u64, need_p: bool) -> Split {
    if b - a == 1 {
        let (p, q) = if a == 0 {
            (Integer::from(1), Integer::from(1))
        } else {
            let p = Integer::from(6 * a - 5) * (2 * a - 1) * (6 * a - 1);
            let q = Integer::from(a) * a * a * C3_24;
            (p, q)
        };
        let mut t = Integer::from(&p * (A + B * a));
        if a % 2 == 1 {
            t = -t;
        }
        return Split { p, q, t };
    }
    let m = (a + b) / 2;
    // Long splits run their halves, and then their three or four products (the largest of the
    // whole series, and independent), two at a time, one per core.
    let par = b - a > PARALLEL_TERMS;
    let (l, r) = both(par, || split(a, m, true), || split(m, b, need_p));
    // T = T₁Q₂ + P₁T₂.
    let ((t1, t2), (q, p)) = both(
        par,
        || {
            both(
                par,
                || Integer::from(&l.t * &r.q),
                || Integer::from(&l.p * &r.t),
            )
        },
        || {
            both(
                par,
                || Integer::from(&l.q * &r.q),
                || need_p.then(|| Integer::from(&l.p * &r.p)),
            )
        },
    );
    Split {
        p: p.unwrap_or_default(),
        q,
        t: t1 + t2,
    }
}

/// (f(), g()): in parallel when `par`, else one after the other.
fn both<A: Send, B: Send>(
    par: bool,
    f: impl FnOnce() -> A + Send,
    g: impl FnOnce() -> B + Send,
) -> (A, B) {
    if par { rayon::join(f, g) } else { (f(), g()) }
}

/// π at `wp` bits from N terms, with an error below 8 ulps: the series' tail is below 2^(−wp−8)
/// for N = wp/47.1 + 2, and six operations round to nearest (√10005, ×426880, Q and T to floats,
/// the product and the quotient), each by at most 2^(−wp) relative, which is at most one ulp
/// of π at `wp` bits.
fn series(wp: u32) -> Float {
    let terms = u64::from(wp) / 47 + 2;
    // √10005 does not depend on the series: computed alongside it.
    let (s, root) = rayon::join(
        || split(0, terms, false),
        || Float::with_val(wp, 10_005u32).sqrt(),
    );
    let num = root * 426_880u32 * Float::with_val(wp, &s.q);
    num / Float::with_val(wp, &s.t)
}

/// π correctly rounded (to nearest) to `prec` bits by the Chudnovsky series (module docs): the
/// series value has an error below 8 ulps at `prec` + guard bits, and it is returned only when
/// both ends of that interval round to the same `prec`-bit float (else the guard doubles).
///
/// ```
/// use brdfnorm::numeric::pi::chudnovsky;
/// // The published digits 3.14159265358979323846264338327950288…
/// let s = chudnovsky(200).to_string_radix(10, Some(36));
/// assert!(s.starts_with("3.1415926535897932384626433832795028"));
/// ```
pub fn chudnovsky(prec: u32) -> Float {
    let mut guard = 64u32;
    loop {
        let wp = prec + guard;
        let v = series(wp);
        // |π − v| < 8 ulps(wp): round both ends.
        let ulp = Float::with_val(wp, 1) << (v.get_exp().unwrap_or(0) - wp as i32 + 3);
        let lo = Float::with_val(wp + 8, &v - &ulp);
        let hi = Float::with_val(wp + 8, &v + &ulp);
        let (rl, rh) = (
            Float::with_val_round(prec, &lo, Round::Nearest).0,
            Float::with_val_round(prec, &hi, Round::Nearest).0,
        );
        if rl == rh {
            return rl;
        }
        guard *= 2;
    }
}

fn cache() -> &'static Mutex<HashMap<u32, Arc<Float>>> {
    static CACHE: OnceLock<Mutex<HashMap<u32, Arc<Float>>>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// π correctly rounded to `prec` bits: MPFR's below [`THRESHOLD_BITS`], else the Chudnovsky
/// value, computed once per precision and process and then cached.
///
/// ```
/// use brdfnorm::numeric::pi::pi;
/// use rug::{Float, float::Constant};
/// assert_eq!(pi(53).to_f64(), std::f64::consts::PI);
/// let big = pi(40_000); // above the threshold: Chudnovsky, checked against MPFR's AGM.
/// assert_eq!(big, Float::with_val(40_000, Constant::Pi));
/// ```
pub fn pi(prec: u32) -> Float {
    if prec < THRESHOLD_BITS {
        return Float::with_val(prec, Constant::Pi);
    }
    if let Some(v) = cache().lock().expect("π cache").get(&prec) {
        return (**v).clone();
    }
    let v = Arc::new(chudnovsky(prec));
    cache()
        .lock()
        .expect("π cache")
        .insert(prec, Arc::clone(&v));
    (*v).clone()
}

/// Drops the cached Chudnovsky values (for benchmarks that time π from nothing); later calls
/// recompute the same correctly rounded values.
///
/// ```
/// use brdfnorm::numeric::pi::{clear_cache, pi};
/// let a = pi(31_000);
/// clear_cache();
/// assert_eq!(pi(31_000), a);
/// ```
pub fn clear_cache() {
    cache().lock().expect("π cache").clear();
}
