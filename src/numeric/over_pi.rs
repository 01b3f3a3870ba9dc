//! x/π at high precision, with the series' top merge folded into the one division.
//!
//! Binary splitting ends by merging its two halves, T = T₁Q₂ + P₁T₂ and Q = Q₁Q₂: three products
//! whose results are twice as long as the sum needs, then Q and T rounded, a product by √10005
//! and the division. A caller that wants x/π needs none of that. With the halves left apart
//! ([`super::pi::series_halves`]),
//!
//! 1/π = (T₁/Q₁ + (P₁/Q₁)·(T₂/Q₂))·√10005/(426880·10005),
//!
//! and the second term is about P₁/Q₁ ≈ 2^(−p/2) of the first, so it needs only the precision
//! its share of the sum calls for. One core forms T₁/Q₁ at p bits while the other forms the
//! second term; x·√10005 is formed beside the series; one product remains, on both cores
//! ([`Ball::mul_two_cores`]). Every step is a ball operation, so the result encloses x/π
//! whatever precision the second term is given, and the sum is widened by the series' tail,
//! 2^(−p−8) of it (the term count of [`super::pi::series_halves`]).
//!
//! ```
//! use brdfnorm::numeric::{Ball, over_pi::over_pi};
//! use rug::{Float, float::Constant};
//! let x = Ball::exact(Float::with_val(40_000, 3)).sqrt();
//! let r = over_pi(40_000, || x.clone());
//! let want = Float::with_val(40_100, 3).sqrt() / Float::with_val(40_100, Constant::Pi);
//! assert!(r.contains(&want) && r.rad().bit_length().unwrap() < -39_990);
//! ```

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use rug::{Float, Integer};

use super::ball::Ball;
use super::mag::Mag;
use super::pi::{self, SeriesHalves};

/// x/π at `prec` bits, with x computed beside π's series (module docs), one per core.
///
/// The series' sum and √10005 are kept per precision and process: a later call at the same
/// precision is x·(1/π), that 1/π formed from them once (one product). Below
/// [`pi::THRESHOLD_BITS`] it is x·[`Ball::inv_pi`].
///
/// ```
/// use brdfnorm::numeric::{Ball, over_pi::over_pi};
/// use rug::{Float, float::Constant};
/// let pi = Float::with_val(50_100, Constant::Pi);
/// for k in [-7, 1_000_003] {
///     // The first call sums the series; the second reuses it.
///     let x = Ball::exact(Float::with_val(50_000, k));
///     let r = over_pi(50_000, || x.clone());
///     assert!(r.contains(&(Float::with_val(50_100, k) / &pi)));
/// }
/// ```
pub fn over_pi(prec: u32, x: impl FnOnce() -> Ball + Send) -> Ball {
    if prec < pi::THRESHOLD_BITS {
        return x().mul(&Ball::inv_pi(prec));
    }
    if let Some(inv_pi) = kept_inv_pi(prec) {
        return x().mul(&inv_pi);
    }
    let (halves, (x, root)) = rayon::join(
        || pi::series_halves(prec),
        || {
            let root = Ball::exact(Float::with_val(prec, 10_005u32)).sqrt();
            (x().mul(&root), root)
        },
    );
    let sum = series_sum(&halves, prec);
    // Nothing else runs now: the product takes both cores.
    let value = x
        .mul_two_cores(&sum)
        .div_integer(&Integer::from(pi::INV_PI_DENOMINATOR));
    // A call at the same precision beside this one may have kept its own (the same) sums first.
    kept()
        .lock()
        .expect("kept series")
        .entry(prec)
        .or_insert(Kept {
            sum,
            root,
            inv_pi: None,
        });
    value
}

/// T/Q = T₁/Q₁ + (P₁/Q₁)·(T₂/Q₂) at `prec` bits, widened by the series' tail.
fn series_sum(h: &SeriesHalves, prec: u32) -> Ball {
    let int = |z: &Integer, p: u32| Ball::integer(z, p);
    let bits = |z: &Integer| i64::from(z.significant_bits());
    // T₁/Q₁ ≈ 2^e1 and the second term ≈ 2^e2, which needs prec − (e1 − e2) bits of its own.
    let e1 = bits(&h.t1) - bits(&h.q1);
    let e2 = bits(&h.p1) - bits(&h.q1) + bits(&h.t2) - bits(&h.q2);
    let p2 = (i64::from(prec) - (e1 - e2) + 16).clamp(64, i64::from(prec)) as u32;
    let (first, second) = rayon::join(
        || int(&h.t1, prec).div(&int(&h.q1, prec)),
        || {
            let ratio = int(&h.p1, p2).div(&int(&h.q1, p2));
            ratio.mul(&int(&h.t2, p2).div(&int(&h.q2, p2)))
        },
    );
    let sum = first.add(&second);
    let tail = Mag::from_float(sum.mid_ref())
        .add(&sum.rad())
        .mul(&Mag::pow2(-i64::from(prec) - 8));
    Ball::new(sum.mid(), sum.rad().add(&tail))
}

/// What a first call leaves for later ones at its precision.
struct Kept {
    sum: Ball,
    root: Ball,
    /// sum·√10005/(426880·10005), formed when a second value needs it.
    inv_pi: Option<Ball>,
}

fn kept() -> &'static Mutex<HashMap<u32, Kept>> {
    static KEPT: OnceLock<Mutex<HashMap<u32, Kept>>> = OnceLock::new();
    KEPT.get_or_init(|| Mutex::new(HashMap::new()))
}

/// 1/π from the kept series at `prec`, if a call has summed it. Its product is formed outside
/// the lock, so that calls at other precisions do not wait for it.
fn kept_inv_pi(prec: u32) -> Option<Ball> {
    let (sum, root) = {
        let kept = kept().lock().expect("kept series");
        let k = kept.get(&prec)?;
        if let Some(inv_pi) = &k.inv_pi {
            return Some(inv_pi.clone());
        }
        (k.sum.clone(), k.root.clone())
    };
    let inv_pi = sum
        .mul(&root)
        .div_integer(&Integer::from(pi::INV_PI_DENOMINATOR));
    if let Some(k) = kept().lock().expect("kept series").get_mut(&prec) {
        k.inv_pi.get_or_insert_with(|| inv_pi.clone());
    }
    Some(inv_pi)
}

/// Drops every cached π: the kept series sums here and [`pi::clear_cache`]'s values (for
/// benchmarks that time π from nothing); later calls recompute the same enclosures.
///
/// ```
/// use brdfnorm::numeric::{Ball, over_pi};
/// use rug::Float;
/// let x = Ball::exact(Float::with_val(31_000, 2));
/// let a = over_pi::over_pi(31_000, || x.clone());
/// over_pi::clear_cache();
/// let b = over_pi::over_pi(31_000, || x.clone());
/// assert_eq!((a.mid(), a.rad()), (b.mid(), b.rad()));
/// ```
pub fn clear_cache() {
    kept().lock().expect("kept series").clear();
    pi::clear_cache();
}
