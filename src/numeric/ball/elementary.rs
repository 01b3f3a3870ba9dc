//! ln, exp and atan of an exact float at working precisions up to [`LIMIT`] bits, with a bound
//! on the error: a table-driven argument reduction, then a short series summed in place at the
//! midpoint with an a-priori bound on its rounding (docs/math.md, § What "checked" means,
//! "Logarithm, exponential and arctangent at low precision").
//!
//! Hand-written for speed, not for precision: MPFR's algorithms serve every precision (the AGM
//! for ln, repeated square roots before the series for atan) and cost some 28 000, 16 000 and
//! 34 000 instructions at 127 bits, which made them half the cost of the albedo band's integrand;
//! these cost about 12 000 each. A table at steps of 1/64 brings the argument to 1/128, after which
//! about w/14 terms of a series do — Arb's scheme for `arb_log`, `arb_exp` and `arb_atan` below
//! 4600 bits, with the table values computed by MPFR at the working precision on first use
//! instead of stored.
//!
//! - atan x: atan(−x) = −atan x and atan x = π/2 − atan(1/x) bring x into [0, 1]; with c = j/64
//!   the nearest table point, atan x = atan c + atan t for t = (x − c)/(1 + xc), |t| ≤ 1/128
//!   (the tangent subtraction formula, valid since xc > −1). Then atan t = Σᵢ₌₀^(N−1) (−1)ⁱ
//!   t^(2i+1)/(2i+1) within |t|^(2N+1)/(2N+1), an alternating series of decreasing terms.
//! - ln x: x = m·2^s with m ∈ [45/64, 90/64); with c = j/64 the nearest table point, ln x =
//!   s·ln 2 + ln c + 2 atanh z for z = (m − c)/(m + c), |z| ≤ (1/128)/(89/64) = 1/178, and
//!   atanh z = Σᵢ₌₀^(N−1) z^(2i+1)/(2i+1) within |z|^(2N+1)/((2N + 1)(1 − z²)), the tail being
//!   below the geometric series of its first term. Near x = 1, c = 1 and ln c = 0: the value
//!   keeps its relative accuracy.
//! - eˣ: see [`exp`].

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use rug::Float;

use super::{Ball, nearest};
use crate::numeric::mag::Mag;

/// Above this precision MPFR's own algorithms are used: the series grows as w/14 terms, each a
/// product at w bits, while MPFR's methods grow more slowly. (60 digits in the albedo's Ziv loop
/// take 270 bits.)
pub(super) const LIMIT: u32 = 320;
/// Below this precision MPFR's own algorithms are used (and cost little).
const MIN_PREC: u32 = 8;

/// Bits carried beyond the result's precision: the series' rounding (4·2^(−w)), its remainder
/// (2^(−w)) and the reduction's few ball operations stay below 2⁻⁴ of the result's last bit, so
/// the result, rounded to nearest, is within 0.57 ulp — against MPFR's correctly rounded 0.5.
/// (8 rather than more: at 25 digits the albedo band's 119 bits then run the series at 127,
/// MPFR's two-limb fast paths.)
const GUARD: u32 = 8;

/// Table points j/64.
const STEP_BITS: u32 = 6;
const STEPS: usize = 1 << STEP_BITS;
/// ln's table covers [45/64, 90/64]: m is in [45/64, 90/64), and j = round(64 m).
const LN_FIRST: usize = 45;
const LN_LAST: usize = 90;
/// More series terms than any precision up to [`LIMIT`] asks for (24 for the odd series at
/// w = 328, and 31 for exp's Taylor series at |s| ≤ 1/128).
const MAX_TERMS: usize = 40;
/// exp's table covers j/64 for |j| ≤ 23: |x − k·ln 2| ≤ ln 2/2 < 23/64.
const EXP_HALF: usize = 23;
/// exp reduces x by k·ln 2 for |x| ≤ 2²⁰ (so |k| < 2²¹): ln 2 carries this many more bits,
/// so that k·ln 2 keeps the working precision.
const EXP_REDUCTION_BITS: u32 = 24;
/// Beyond this |x| exp is left to MPFR.
const EXP_ARGUMENT_LIMIT: f64 = 1_048_576.0;

/// The values used at one working precision, each computed on first use (a lone value then pays
/// for the few table points it needs, not for the table).
struct Tables {
    prec: u32,
    /// atan(j/64), j = 0..=64.
    atan: Vec<OnceLock<Ball>>,
    /// ln(j/64), j = 45..=90.
    ln: Vec<OnceLock<Ball>>,
    /// exp(j/64), j = −23..=23.
    exp: Vec<OnceLock<Ball>>,
    half_pi: OnceLock<Ball>,
    ln2: OnceLock<Ball>,
    /// ln 2 with [`EXP_REDUCTION_BITS`] more bits, for x − k·ln 2.
    ln2_wide: OnceLock<Ball>,
    /// 1/i! rounded to nearest, i < [`MAX_TERMS`].
    factorial: OnceLock<Vec<Float>>,
    /// 1/(2i + 1) and (−1)ⁱ/(2i + 1) rounded to nearest, i < [`MAX_TERMS`].
    odd: OnceLock<(Vec<Float>, Vec<Float>)>,
    /// How many terms the odd series and exp's series take at this precision, for |t| ≤
    /// [`reduced_bound`].
    terms: OnceLock<(usize, usize)>,
}

impl Tables {
    fn new(prec: u32) -> Tables {
        Tables {
            prec,
            atan: (0..=STEPS).map(|_| OnceLock::new()).collect(),
            ln: (LN_FIRST..=LN_LAST).map(|_| OnceLock::new()).collect(),
            exp: (0..=2 * EXP_HALF).map(|_| OnceLock::new()).collect(),
            half_pi: OnceLock::new(),
            ln2: OnceLock::new(),
            ln2_wide: OnceLock::new(),
            factorial: OnceLock::new(),
            odd: OnceLock::new(),
            terms: OnceLock::new(),
        }
    }

    /// f(j/64) by MPFR at this precision, rounded to nearest with its rounding error.
    fn point(&self, j: i32, f: impl Fn(&Float, u32) -> (Float, Mag)) -> Ball {
        let (v, err) = f(&(Float::with_val(self.prec, j) >> STEP_BITS), self.prec);
        Ball::new(v, err)
    }

    fn atan(&self, j: usize) -> &Ball {
        self.atan[j].get_or_init(|| self.point(j as i32, |c, p| nearest(p, c.atan_ref())))
    }

    fn ln(&self, j: usize) -> &Ball {
        self.ln[j - LN_FIRST].get_or_init(|| self.point(j as i32, |c, p| nearest(p, c.ln_ref())))
    }

    /// exp(j/64) for −23 ≤ j ≤ 23.
    fn exp(&self, j: i32) -> &Ball {
        let i = usize::try_from(j + EXP_HALF as i32).expect("j ≥ −23");
        self.exp[i].get_or_init(|| self.point(j, |c, p| nearest(p, c.exp_ref())))
    }

    fn ln2_wide(&self) -> &Ball {
        self.ln2_wide
            .get_or_init(|| Ball::ln2(self.prec + EXP_REDUCTION_BITS))
    }

    fn factorial(&self) -> &[Float] {
        self.factorial.get_or_init(|| {
            let mut f = Vec::with_capacity(MAX_TERMS);
            let mut inv = rug::Rational::from(1);
            for i in 0..MAX_TERMS {
                if i > 0 {
                    inv /= i as u32;
                }
                f.push(Float::with_val(self.prec, &inv));
            }
            f
        })
    }

    /// (N for the odd series, N for exp's): the fewest terms with T^(2N) ≤ 2^(−prec) and with
    /// 2T^N/N! ≤ 2^(−prec) at T = [`reduced_bound`], counted in f64 once per precision (only the
    /// count is steered by it: each remainder is bounded rigorously at the argument's own T).
    fn terms(&self) -> (usize, usize) {
        *self.terms.get_or_init(|| {
            let b = -reduced_bound().to_float().to_f64().log2();
            let w = f64::from(self.prec);
            let odd = ((w / (2.0 * b)).ceil() as usize).clamp(1, MAX_TERMS);
            let (mut exp, mut log_term) = (1usize, 1.0 - b);
            while log_term > -w && exp < MAX_TERMS {
                exp += 1;
                log_term -= b + (exp as f64).log2();
            }
            (odd, exp)
        })
    }

    fn half_pi(&self) -> &Ball {
        self.half_pi
            .get_or_init(|| Ball::pi(self.prec).mul_pow2(-1))
    }

    fn ln2(&self) -> &Ball {
        self.ln2.get_or_init(|| Ball::ln2(self.prec))
    }

    /// (1/(2i + 1), (−1)ⁱ/(2i + 1)) rounded to nearest, for i < [`MAX_TERMS`].
    fn odd(&self) -> &(Vec<Float>, Vec<Float>) {
        self.odd.get_or_init(|| {
            let plus: Vec<Float> = (0..MAX_TERMS)
                .map(|i| Float::with_val(self.prec, 1) / (2 * i as u32 + 1))
                .collect();
            let alternating = plus
                .iter()
                .enumerate()
                .map(|(i, c)| if i % 2 == 0 { c.clone() } else { -c.clone() })
                .collect();
            (plus, alternating)
        })
    }
}

/// The tables at precision `prec`, shared by all threads; each thread keeps the last one it
/// used, so the common case takes no lock.
fn tables(prec: u32) -> Arc<Tables> {
    thread_local! {
        static LAST: RefCell<Option<Arc<Tables>>> = const { RefCell::new(None) };
    }
    static ALL: OnceLock<Mutex<HashMap<u32, Arc<Tables>>>> = OnceLock::new();
    LAST.with(|last| {
        let mut last = last.borrow_mut();
        if let Some(t) = last.as_ref().filter(|t| t.prec == prec) {
            return Arc::clone(t);
        }
        let all = ALL.get_or_init(|| Mutex::new(HashMap::new()));
        // A poisoned lock only means another thread panicked while inserting: the map is intact.
        let mut all = all.lock().unwrap_or_else(|e| e.into_inner());
        let t = Arc::clone(
            all.entry(prec)
                .or_insert_with(|| Arc::new(Tables::new(prec))),
        );
        *last = Some(Arc::clone(&t));
        t
    })
}

/// The most a reduced argument may be: 1/128 and a hair (the reductions give |t| ≤ 1/128, |z| ≤
/// 1/178 and |s| ≤ 1/128, each plus its balls' rounding).
fn reduced_bound() -> Mag {
    Mag::pow2(-7).add(&Mag::pow2(-17))
}

/// Σᵢ₌₀^(N−1) cᵢ t^(2i+1) (|cᵢ| ≤ 1, each the float nearest its value) for every t in the ball,
/// N = `terms`, with the remainder bound `tail(T, N)` (T ≥ |t| on the ball) in the radius. `None`
/// if |t| may exceed [`reduced_bound`].
///
/// Horner's rule in u = t_m² ≤ 2⁻¹⁴(1 + 2⁻⁹) runs in place on floats at `prec` bits, at the
/// midpoint t_m, with an a-priori bound on its rounding instead of a radius per operation
/// ([`horner`]; docs/math.md): at most 4·|t_m|·2^(−prec) on the sum, the product by t_m
/// included. The ball's radius r enters through the derivative: at most r·`slope`(T).
fn odd_series(
    t: &Ball,
    coefficients: &[Float],
    terms: usize,
    prec: u32,
    tail: fn(&Mag, usize) -> Mag,
    slope: fn(&Mag) -> Mag,
) -> Option<Ball> {
    let bound = Mag::from_float(t.mid_ref()).add(&t.rad());
    if bound.is_zero() {
        return Some(t.clone());
    }
    if bound > reduced_bound() {
        return None;
    }
    Some(first_terms(
        t,
        &bound,
        &coefficients[..terms],
        prec,
        tail,
        slope,
    ))
}

/// The series of [`odd_series`] cut after `coefficients.len()` terms, at `prec` bits, for every t
/// in the ball (|t| ≤ T = `bound` ≤ 1/64), its remainder and rounding in the radius.
fn first_terms(
    t: &Ball,
    bound: &Mag,
    coefficients: &[Float],
    prec: u32,
    tail: fn(&Mag, usize) -> Mag,
    slope: fn(&Mag) -> Mag,
) -> Ball {
    let terms = coefficients.len();
    let tm = t.mid_ref();
    // Horner in u = t_m² (its own rounding moves the sum by at most 1.1·u·2^(−prec)), then the
    // product by t_m: |t_m|·(2.1 + 0.01 + 1.001)·2^(−prec) ≤ 4·|t_m|·2^(−prec) in all.
    let mut acc = horner(&Float::with_val(prec, tm * tm), coefficients, prec);
    acc *= tm;
    let rounding = Mag::from_float(tm).mul(&Mag::pow2(2 - i64::from(prec)));
    let spread = t.rad().mul(&slope(bound));
    let rad = rounding.add(&tail(bound, terms)).add(&spread);
    Ball::new(acc, rad)
}

/// Σᵢ cᵢ xⁱ by Horner's rule, in place at `prec` bits (no allocation past the accumulator), for
/// |x| ≤ 2⁻⁶ exact and |cᵢ| ≤ 1 each the float nearest its value: within 2.1·2^(−prec) of the
/// exact sum of the exact coefficients. (Every partial sum stays below 1.016; each step's two
/// roundings add at most 1.032·2^(−prec), and the error carried is multiplied by |x|, so the
/// steps add up to 1.05·2^(−prec); the coefficients' rounding adds 2^(−prec)·Σ|cᵢ||x|ⁱ ≤
/// 1.016·2^(−prec).)
fn horner(x: &Float, coefficients: &[Float], prec: u32) -> Float {
    let (last, rest) = coefficients.split_last().expect("at least one coefficient");
    let mut acc = Float::with_val(prec, last);
    for c in rest.iter().rev() {
        acc *= x;
        acc += c;
    }
    acc
}

/// |atan′| ≤ 1.
fn atan_slope(_: &Mag) -> Mag {
    Mag::from_u64(1)
}

/// |atanh′(t)| = 1/(1 − t²) ≤ 1/(1 − T²).
fn atanh_slope(t: &Mag) -> Mag {
    Mag::from_u64(1).div(&Mag::from_u64(1).sub_lower(&t.mul(t)))
}

/// The alternating series' remainder: T^(2N+1)/(2N + 1).
fn atan_tail(t: &Mag, n: usize) -> Mag {
    t.pow_u(2 * n as u32 + 1)
        .div(&Mag::from_u64(2 * n as u64 + 1))
}

/// The positive series' remainder: T^(2N+1)/((2N + 1)(1 − T²)).
fn atanh_tail(t: &Mag, n: usize) -> Mag {
    let one_minus = Mag::from_u64(1).sub_lower(&t.mul(t));
    atan_tail(t, n).div(&one_minus)
}

/// The ball at w bits rounded to `prec`: the midpoint to nearest, its rounding added.
fn finish(b: &Ball, prec: u32) -> (Float, Mag) {
    let (mid, err) = nearest(prec, b.mid_ref());
    (mid, err.add(&b.rad()))
}

/// Whether the table route applies: x finite and exact at the working precision (it has at most
/// `prec` bits, so that moving it to w bits rounds nothing), and `prec` from [`MIN_PREC`] to
/// [`LIMIT`] (below, the Horner lemma's w ≥ 16 would not hold).
fn in_range(x: &Float, prec: u32) -> bool {
    x.is_finite() && x.prec() <= prec && (MIN_PREC..=LIMIT).contains(&prec)
}

/// atan x at `prec` ≤ [`LIMIT`] bits for a finite x: the value rounded to nearest and a bound on
/// its distance from atan x (module docs); `None` where the reduction does not apply.
pub(super) fn atan(x: &Float, prec: u32) -> Option<(Float, Mag)> {
    if x.is_zero() {
        return Some((Float::with_val(prec, 0), Mag::ZERO));
    }
    if !in_range(x, prec) {
        return None;
    }
    let w = prec + GUARD;
    let tables = tables(w);
    let y = Ball::exact(Float::with_val(w, x.abs_ref()));
    let one = Ball::exact(Float::with_val(w, 1));
    let inverted = *y.mid_ref() > 1;
    let z = if inverted { one.div(&y) } else { y };
    let j = (z.mid_ref().to_f64() * STEPS as f64)
        .round()
        .clamp(0.0, STEPS as f64) as usize;
    let t = if j == 0 {
        z
    } else {
        let c = Float::with_val(w, j) >> STEP_BITS;
        z.sub(&Ball::exact(c.clone()))
            .div(&one.add(&z.mul_exact(&c)))
    };
    let s = odd_series(
        &t,
        &tables.odd().1,
        tables.terms().0,
        w,
        atan_tail,
        atan_slope,
    )?;
    let mut r = tables.atan(j).add(&s);
    if inverted {
        r = tables.half_pi().sub(&r);
    }
    if x.is_sign_negative() {
        r = r.neg();
    }
    Some(finish(&r, prec))
}

/// ln x at `prec` ≤ [`LIMIT`] bits for a finite x > 0: the value rounded to nearest and a bound
/// on its distance from ln x (module docs); `None` where the reduction does not apply.
pub(super) fn ln(x: &Float, prec: u32) -> Option<(Float, Mag)> {
    if *x <= 0 || !in_range(x, prec) {
        return None;
    }
    let w = prec + GUARD;
    let tables = tables(w);
    // x = f·2^e with f ∈ [1/2, 1): m = 2f ∈ [1, 90/64), or f itself once 2f reaches 90/64.
    let e = x.get_exp()?;
    let f = Float::with_val(w, x) >> e;
    // (Which side of 45/64 f falls on only picks the table point: an f64 comparison will do.)
    let (m, s) = if f.to_f64() >= 45.0 / 64.0 {
        (f, e)
    } else {
        (f << 1u32, e - 1)
    };
    let j = ((m.to_f64() * STEPS as f64).round() as usize).clamp(LN_FIRST, LN_LAST);
    let c = Ball::exact(Float::with_val(w, j) >> STEP_BITS);
    let m = Ball::exact(m);
    let z = m.sub(&c).div(&m.add(&c));
    let series = odd_series(
        &z,
        &tables.odd().0,
        tables.terms().0,
        w,
        atanh_tail,
        atanh_slope,
    )?;
    let mut r = tables.ln(j).add(&series.mul_pow2(1));
    if s != 0 {
        r = r.add(&tables.ln2().mul_exact(&Float::with_val(64, s)));
    }
    Some(finish(&r, prec))
}

/// eˣ at `prec` ≤ [`LIMIT`] bits for a finite |x| ≤ 2²⁰: the value rounded to nearest and a bound
/// on its distance from eˣ; `None` where the reduction does not apply.
///
/// x = k·ln 2 + j/64 + s with k = round(x/ln 2), j = round(64(x − k·ln 2)) and |s| ≤ 1/128
/// (and a hair), so eˣ = 2ᵏ·e^(j/64)·eˢ, and eˢ = Σᵢ₌₀^(N−1) sⁱ/i! within
/// |s|^N/N!·1/(1 − |s|/(N + 1)) ≤ 2|s|^N/N!.
pub(super) fn exp(x: &Float, prec: u32) -> Option<(Float, Mag)> {
    if x.is_zero() {
        return Some((Float::with_val(prec, 1), Mag::ZERO));
    }
    if !in_range(x, prec) || x.to_f64().abs() > EXP_ARGUMENT_LIMIT {
        return None;
    }
    let w = prec + GUARD;
    let tables = tables(w);
    let k = (x.to_f64() / std::f64::consts::LN_2).round();
    let r = Ball::exact(x.clone()).sub(&tables.ln2_wide().mul_exact(&Float::with_val(64, k)));
    let j = ((r.mid_ref().to_f64() * STEPS as f64).round() as i32)
        .clamp(-(EXP_HALF as i32), EXP_HALF as i32);
    let s = r
        .sub(&Ball::exact(Float::with_val(w, j) >> STEP_BITS))
        .with_prec(w);
    let bound = Mag::from_float(s.mid_ref()).add(&s.rad());
    if bound > reduced_bound() {
        return None;
    }
    let terms = tables.terms().1;
    let series = exp_series(&s, &bound, &tables.factorial()[..terms], w);
    let e = tables.exp(j).mul(&series).mul_pow2(k as i32);
    Some(finish(&e, prec))
}

/// Σᵢ₌₀^(N−1) sⁱ/i! for N = `coefficients.len()` (the 1/i! rounded to nearest) at `prec` bits,
/// for every s in the ball (|s| ≤ T = `bound` ≤ 1/64): Horner at the midpoint (within 2.1·2^(−prec),
/// counted as 4), the remainder 2T^N/N!, and the radius r through e^(s ± r) − eˢ ≤ r·e^T ≤
/// r(1 + 2T).
fn exp_series(s: &Ball, bound: &Mag, coefficients: &[Float], prec: u32) -> Ball {
    let sum = horner(s.mid_ref(), coefficients, prec);
    let n = coefficients.len();
    // N! rounded down, the divisor of an upper bound (i ≤ 40 < 2³⁰ is exact as a Mag).
    let factorial = (2..=n as u64).fold(Mag::from_u64(1), |f, i| f.mul_lower(&Mag::from_u64(i)));
    let tail = bound.pow_u(n as u32).mul(&Mag::from_u64(2)).div(&factorial);
    let slope = Mag::from_u64(1).add(&bound.mul(&Mag::from_u64(2)));
    let rad = Mag::pow2(2 - i64::from(prec))
        .add(&tail)
        .add(&s.rad().mul(&slope));
    Ball::new(sum, rad)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series cut short against MPFR's atan and atanh at 600 bits: the ball holds the
    /// value, so the remainder bound covers the truncation, and that bound is within a factor
    /// 2/(1 − t²) of the truncation itself.
    #[test]
    fn a_short_series_is_held_by_its_remainder_bound() {
        let w = 256;
        let tables = Tables::new(w);
        let (plus, alternating) = tables.odd();
        for t in ["0.015", "-0.0123", "0.01", "0.0078"] {
            let x = Float::with_val(w, Float::parse(t).unwrap());
            let ball = Ball::exact(x.clone());
            let bound = Mag::from_float(&x);
            for terms in [1, 2, 5] {
                type Tail = fn(&Mag, usize) -> Mag;
                type Slope = fn(&Mag) -> Mag;
                let cases: [(&[Float], Tail, Slope, Float); 2] = [
                    (
                        alternating,
                        atan_tail,
                        atan_slope,
                        Float::with_val(600, x.atan_ref()),
                    ),
                    (
                        plus,
                        atanh_tail,
                        atanh_slope,
                        Float::with_val(600, x.atanh_ref()),
                    ),
                ];
                for (coefficients, tail, slope, want) in cases {
                    let got = first_terms(&ball, &bound, &coefficients[..terms], w, tail, slope);
                    let err = Float::with_val(600, &want - got.mid_ref()).abs();
                    let rad = got.rad().to_float();
                    assert!(
                        err <= rad,
                        "{t}, {terms} terms: error {err} above the bound {rad}"
                    );
                    let one_minus = Float::with_val(64, 1) - Float::with_val(64, &x * &x);
                    let sharp = Float::with_val(64, &err * 2u32) / one_minus;
                    assert!(
                        rad <= sharp,
                        "{t}, {terms} terms: bound {rad} loose against {err}"
                    );
                }
            }
        }
    }

    /// eˢ's series cut short against MPFR at 600 bits: held, and its bound within 3× of the
    /// truncation (the remainder is at least its first term, the bound twice that).
    #[test]
    fn a_short_exp_series_is_held_by_its_remainder_bound() {
        let w = 256;
        let tables = Tables::new(w);
        for s in ["0.0078", "-0.0078", "0.001", "-0.015"] {
            let x = Float::with_val(w, Float::parse(s).unwrap());
            let want = Float::with_val(600, x.exp_ref());
            for terms in [1, 2, 6] {
                let got = exp_series(
                    &Ball::exact(x.clone()),
                    &Mag::from_float(&x),
                    &tables.factorial()[..terms],
                    w,
                );
                let err = Float::with_val(600, &want - got.mid_ref()).abs();
                let rad = got.rad().to_float();
                assert!(
                    err <= rad,
                    "{s}, {terms} terms: error {err} above the bound {rad}"
                );
                assert!(
                    rad <= Float::with_val(64, &err * 3u32),
                    "{s}, {terms} terms: {rad} loose"
                );
            }
        }
    }

    /// At 24 bits with every term the rounding, not the remainder, is what the radius must hold
    /// (4·|t|·2⁻²⁴ for the odd series, 4·2⁻²⁴ for eˢ): the sums at 24 bits against MPFR at 600.
    #[test]
    fn the_series_rounding_is_held_at_low_precision() {
        let w = 24;
        let tables = Tables::new(w);
        let (plus, alternating) = tables.odd();
        for t in ["0.0078", "-0.0071", "0.0059", "0.00123"] {
            let x = Float::with_val(w, Float::parse(t).unwrap());
            let ball = Ball::exact(x.clone());
            let bound = Mag::from_float(&x);
            let a = first_terms(&ball, &bound, &alternating[..8], w, atan_tail, atan_slope);
            let h = first_terms(&ball, &bound, &plus[..8], w, atanh_tail, atanh_slope);
            let e = exp_series(&ball, &bound, &tables.factorial()[..12], w);
            assert!(
                a.contains(&Float::with_val(600, x.atan_ref())),
                "atan {t}: {a:?}"
            );
            assert!(
                h.contains(&Float::with_val(600, x.atanh_ref())),
                "atanh {t}: {h:?}"
            );
            assert!(
                e.contains(&Float::with_val(600, x.exp_ref())),
                "exp {t}: {e:?}"
            );
        }
    }

    /// A ball's radius enters through the slope: atan, atanh and exp of 0.007 ± 10⁻³⁰ hold the
    /// values at both ends.
    #[test]
    fn the_series_holds_the_ends_of_its_ball() {
        let w = 256;
        let tables = Tables::new(w);
        let (plus, alternating) = tables.odd();
        let m = Float::with_val(w, Float::parse("0.007").unwrap());
        let r = Float::with_val(w, Float::parse("1e-30").unwrap());
        let ball = Ball::new(m.clone(), Mag::from_float(&r));
        for end in [Float::with_val(w, &m - &r), Float::with_val(w, &m + &r)] {
            let a = odd_series(&ball, alternating, 12, w, atan_tail, atan_slope).unwrap();
            let h = odd_series(&ball, plus, 12, w, atanh_tail, atanh_slope).unwrap();
            assert!(a.contains(&Float::with_val(600, end.atan_ref())));
            assert!(h.contains(&Float::with_val(600, end.atanh_ref())));
            let bound = Mag::from_float(&m).add(&ball.rad());
            let e = exp_series(&ball, &bound, &tables.factorial()[..30], w);
            assert!(e.contains(&Float::with_val(600, end.exp_ref())));
        }
    }
}
