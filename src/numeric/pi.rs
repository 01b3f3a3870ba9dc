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
const PARALLEL_TERMS: u64 = 400;

struct Split {
    p: Integer,
    q: Integer,
    t: Integer,
    /// The odd prime factorizations of P and Q, kept below the top [`PLAIN_LEVELS`] levels.
    fp: Option<Factors>,
    fq: Option<Factors>,
}

/// An odd number's factorization: (prime, power), primes ascending.
type Factors = Vec<(u32, u32)>;

/// The top levels of the splitting neither cancel nor keep factorizations: their lists would be
/// long and their exact divisions large, for a saving that is already mostly taken below.
const PLAIN_LEVELS: u32 = 4;

/// Ranges this short are summed term by term ([`block`]).
const BLOCK_TERMS: u64 = 16;

/// Ranges shorter than this are merged without cancelling: their numbers are a few words long.
const LIST_TERMS: u64 = 64;

/// C³/24 = 2¹⁵·3²·5³·23³·29³; its odd part, for Q's factorization (P is odd, so the 2s never
/// cancel).
const C3_24_ODD: [(u32, u32); 4] = [(3, 2), (5, 3), (23, 3), (29, 3)];

/// Smallest prime factor of every odd number below the limit, and the cofactor m/spf(m) (a sieve
/// of Eratosthenes, indexed by m/2), to factor the terms' p(k) = (6k−5)(2k−1)(6k−1) and k³
/// without a division. Only odd numbers are factored: P is odd, so Q's 2s never cancel.
struct Sieve {
    spf: Vec<u32>,
    rest: Vec<u32>,
}

impl Sieve {
    fn new(limit: usize) -> Sieve {
        let n = limit / 2 + 1;
        let mut spf = vec![0u32; n];
        for i in 1..n {
            if spf[i] == 0 {
                let p = 2 * i + 1;
                spf[i] = p as u32;
                // Odd multiples from p², two p apart.
                for j in (p * p / 2..n).step_by(p) {
                    if spf[j] == 0 {
                        spf[j] = p as u32;
                    }
                }
            }
        }
        let rest = (0..n)
            .map(|i| {
                if i == 0 {
                    1
                } else {
                    ((2 * i + 1) / spf[i] as usize) as u32
                }
            })
            .collect();
        Sieve { spf, rest }
    }

    /// Adds the odd prime factors of m^pow to the tally.
    fn add(&self, m: u64, pow: u32, tally: &mut Tally) {
        let mut m = (m >> m.trailing_zeros()) as usize;
        while m > 1 {
            tally.add(self.spf[m / 2], pow);
            m = self.rest[m / 2] as usize;
        }
    }

    /// The factorization of P(a, b) = Π p(k).
    fn p_factors(&self, a: u64, b: u64) -> Factors {
        Tally::with(self.spf.len(), |t| {
            for k in a.max(1)..b {
                for m in [6 * k - 5, 2 * k - 1, 6 * k - 1] {
                    self.add(m, 1, t);
                }
            }
        })
    }

    /// The odd part of Q(a, b) = Π k³·C³/24.
    fn q_factors(&self, a: u64, b: u64) -> Factors {
        Tally::with(self.spf.len(), |t| {
            let terms = b.saturating_sub(a.max(1)) as u32;
            for &(p, e) in &C3_24_ODD {
                t.add(p, e * terms);
            }
            for k in a.max(1)..b {
                self.add(k, 3, t);
            }
        })
    }
}

/// Exponents by odd prime (at p/2), in a dense per-thread array, and the primes touched: a range's
/// factorization without sorting its repeated entries.
struct Tally {
    power: Vec<u32>,
    primes: Vec<u32>,
}

impl Tally {
    fn add(&mut self, p: u32, e: u32) {
        let slot = &mut self.power[p as usize / 2];
        if *slot == 0 {
            self.primes.push(p);
        }
        *slot += e;
    }

    /// Runs `fill` on the thread's empty tally (for odd primes p, p/2 < `limit`) and returns the
    /// factorization it tallied, leaving the tally empty again.
    fn with(limit: usize, fill: impl FnOnce(&mut Tally)) -> Factors {
        thread_local! {
            static TALLY: std::cell::RefCell<Tally> =
                const { std::cell::RefCell::new(Tally { power: Vec::new(), primes: Vec::new() }) };
        }
        TALLY.with_borrow_mut(|t| {
            if t.power.len() < limit {
                t.power.resize(limit, 0);
            }
            fill(t);
            t.primes.sort_unstable();
            let out = t
                .primes
                .iter()
                .map(|&p| (p, std::mem::take(&mut t.power[p as usize / 2])))
                .collect();
            t.primes.clear();
            out
        })
    }
}

/// The factorization of a product: the two lists merged, powers added.
fn mul_factors(a: &Factors, b: &Factors) -> Factors {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].0.cmp(&b[j].0) {
            std::cmp::Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            std::cmp::Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            std::cmp::Ordering::Equal => {
                out.push((a[i].0, a[i].1 + b[j].1));
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    out
}

/// Takes the common factor g = gcd out of both lists (by their factorizations, no gcd of big
/// numbers) and returns g's factorization.
fn take_common(a: &mut Factors, b: &mut Factors) -> Factors {
    let mut g = Vec::new();
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].0.cmp(&b[j].0) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => {
                let e = a[i].1.min(b[j].1);
                g.push((a[i].0, e));
                a[i].1 -= e;
                b[j].1 -= e;
                i += 1;
                j += 1;
            }
        }
    }
    a.retain(|&(_, e)| e > 0);
    b.retain(|&(_, e)| e > 0);
    g
}

/// Π pᵉ over a factor list: the prime powers packed into words (each below 2⁶⁴), then a product
/// tree over the words (balanced products, as GMP's fast multiplication wants).
fn product(f: &[(u32, u32)]) -> Integer {
    let mut words = Vec::with_capacity(f.len());
    let mut w = 1u64;
    for &(p, e) in f {
        for _ in 0..e {
            match w.checked_mul(u64::from(p)) {
                Some(v) => w = v,
                None => {
                    words.push(w);
                    w = u64::from(p);
                }
            }
        }
    }
    words.push(w);
    product_of_words(&words)
}

fn product_of_words(w: &[u64]) -> Integer {
    if w.len() <= 16 {
        let mut acc = Integer::from(1);
        for &x in w {
            acc *= x;
        }
        return acc;
    }
    let (l, r) = w.split_at(w.len() / 2);
    product_of_words(l) * product_of_words(r)
}

/// P is needed for a left half (T = T₁Q₂ + P₁T₂) and to form its parent's P; the right spine
/// from the top never needs it, which saves the largest products.
///
/// Below the top levels the common factor of P₁ and Q₂ is cancelled before the products (Xue's
/// sieve, as in gmp-chudnovsky): dividing P₁ and Q₂ by g divides the parent's P, Q and T all by
/// g, and the series needs only T/Q. p(k) and k³ share many small primes, so P, Q and T come out
/// markedly shorter and every product above is cheaper.
fn split(a: u64, b: u64, need_p: bool, level: u32, sieve: &Sieve) -> Split {
    if b - a <= BLOCK_TERMS {
        return block(a, b);
    }
    let m = (a + b) / 2;
    // Long splits run their halves, and then their three or four products (the largest of the
    // whole series, and independent), two at a time, one per core.
    let par = b - a > PARALLEL_TERMS;
    let (mut l, mut r) = both(
        par,
        || split(a, m, true, level + 1, sieve),
        || split(m, b, need_p, level + 1, sieve),
    );
    let factored = level >= PLAIN_LEVELS && b - a >= LIST_TERMS;
    let (mut lp, mut rq) = (Vec::new(), Vec::new());
    if factored {
        lp = l.fp.take().unwrap_or_else(|| sieve.p_factors(a, m));
        rq = r.fq.take().unwrap_or_else(|| sieve.q_factors(m, b));
        let g = take_common(&mut lp, &mut rq);
        if !g.is_empty() {
            let g = product(&g);
            l.p.div_exact_mut(&g);
            r.q.div_exact_mut(&g);
        }
    }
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
    let keep = factored && level > PLAIN_LEVELS;
    let (fp, fq) = if keep {
        let rp = r.fp.take().unwrap_or_else(|| {
            if need_p {
                sieve.p_factors(m, b)
            } else {
                Vec::new()
            }
        });
        let lq = l.fq.take().unwrap_or_else(|| sieve.q_factors(a, m));
        (
            need_p.then(|| mul_factors(&lp, &rp)),
            Some(mul_factors(&lq, &rq)),
        )
    } else {
        (None, None)
    };
    Split {
        p: p.unwrap_or_default(),
        q,
        t: t1 + t2,
        fp,
        fq,
    }
}

/// A short range [a, b) term by term, in place: appending term k to (P, Q, T) makes
/// (P·p(k), Q·q(k), T·q(k) + P·p(k)·(±(A + Bk))), each a product by a word, where a split of so
/// few terms would spend its time allocating.
fn block(a: u64, b: u64) -> Split {
    let (mut p, mut q, mut t) = (Integer::from(1), Integer::from(1), Integer::new());
    for k in a..b {
        if k == 0 {
            t = Integer::from(A);
            continue;
        }
        // q(k) = k·k²·C³/24 and p(k) = (6k−5)(6k−1)·(2k−1), each factor below 2⁶⁴ for k < 2³⁰.
        for f in [k, k * k, C3_24] {
            q *= f;
            t *= f;
        }
        p *= (6 * k - 5) * (6 * k - 1);
        p *= 2 * k - 1;
        let c = A + B * k;
        if k % 2 == 1 {
            t -= &p * c;
        } else {
            t += &p * c;
        }
    }
    Split {
        p,
        q,
        t,
        fp: None,
        fq: None,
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

/// π or its reciprocal: the series gives both from the same two numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Value {
    Pi,
    InvPi,
}

/// π (or 1/π) at `wp` bits from N terms, with an error below 8 ulps: the series' tail is below
/// 2^(−wp−8) for N = wp/47 + 2 ([`series_terms`]), and six operations round to nearest (√10005, ×426880, Q and T
/// to floats, the product and the quotient), each by at most 2^(−wp) relative, which is at most
/// one ulp at `wp` bits of π ∈ [2, 4) and of 1/π ∈ [1/4, 1/2).
fn series(wp: u32, value: Value) -> Float {
    let terms = series_terms(wp);
    // √10005 does not depend on the series: computed alongside it.
    let (s, root) = rayon::join(
        || split(0, terms, false, 0, &Sieve::new(6 * terms as usize)),
        || Float::with_val(wp, 10_005u32).sqrt(),
    );
    let num = root * 426_880u32 * Float::with_val(wp, &s.q);
    let t = Float::with_val(wp, &s.t);
    match value {
        Value::Pi => num / t,
        Value::InvPi => t / num,
    }
}

/// The number of terms for `wp` bits: N = wp/47 + 2, whose tail is below 2^(−wp−8) of the sum.
///
/// The terms t_k alternate in sign and shrink: |t_(k+1)/t_k| is
/// 8(6k+1)(6k+3)(6k+5)/((k+1)³·640320³) · (A + B(k+1))/(A + Bk), below
/// 2^(−47.11)·(A + B(k+1))/(A + Bk) since (6k+1)(6k+3)(6k+5) < 216(k+1)³ and
/// 1728/640320³ < 2^(−47.11). So |t_N| < t₀·2^(−47.11·N)·(1 + (B/A)·N), where N > wp/47 + 1
/// gives 47.11·N > wp + 47.11 and 1 + 40.2·N < 2³² for wp < 2³²: |t_N| < t₀·2^(−wp−15). The
/// tail of an alternating series with shrinking terms is at most its first term, and the sum
/// exceeds t₀ − |t₁| > t₀/2: the tail is below 2^(−wp−14) of the sum.
fn series_terms(wp: u32) -> u64 {
    u64::from(wp) / 47 + 2
}

/// 426880·10005: 1/π = (T/Q)·√10005/(426880·10005).
pub const INV_PI_DENOMINATOR: u64 = 4_270_934_400;

/// The series for `wp` bits with its top merge left undone: [0, m) and [m, N) as (P₁, Q₁, T₁)
/// and (Q₂, T₂), so that its sum is T/Q = T₁/Q₁ + (P₁/Q₁)·(T₂/Q₂), within 2^(−wp−8) of the
/// whole series (and 1/π = (T/Q)·√10005/[`INV_PI_DENOMINATOR`]).
///
/// The merge is the series' largest step: three products of two halves, whose results are
/// about twice the wp bits the sum needs. A caller that divides by π skips it
/// ([`crate::numeric::over_pi`]).
///
/// ```
/// use brdfnorm::numeric::pi::{series_halves, INV_PI_DENOMINATOR};
/// use rug::{Float, Integer, Rational, float::Constant};
/// let h = series_halves(40_000);
/// // T/Q from the halves, merged here in integers: T = T₁Q₂ + P₁T₂ and Q = Q₁Q₂.
/// let t = Integer::from(&h.t1 * &h.q2) + Integer::from(&h.p1 * &h.t2);
/// let q = Integer::from(&h.q1 * &h.q2);
/// let root = Float::with_val(40_100, 10_005).sqrt();
/// let inv_pi: Float = Float::with_val(40_100, Rational::from((t, q))) * root / INV_PI_DENOMINATOR;
/// let want = 1 / Float::with_val(40_100, Constant::Pi);
/// let err = Float::with_val(40_100, &inv_pi - &want).abs();
/// assert!(err < (want >> 40_000u32));
/// ```
pub fn series_halves(wp: u32) -> SeriesHalves {
    let terms = series_terms(wp);
    let sieve = Sieve::new(6 * terms as usize);
    let m = terms / 2;
    let (l, r) = rayon::join(
        || split(0, m, true, 1, &sieve),
        || split(m, terms, false, 1, &sieve),
    );
    SeriesHalves {
        p1: l.p,
        q1: l.q,
        t1: l.t,
        q2: r.q,
        t2: r.t,
    }
}

/// The two halves of [`series_halves`].
#[derive(Debug)]
pub struct SeriesHalves {
    /// P of the first half, [0, m).
    pub p1: Integer,
    /// Q of the first half.
    pub q1: Integer,
    /// T of the first half.
    pub t1: Integer,
    /// Q of the second half, [m, N).
    pub q2: Integer,
    /// T of the second half.
    pub t2: Integer,
}

/// The value correctly rounded to `prec` bits from enclosures `enclose(wp)` = (lo, hi) at
/// `prec` + guard bits: returned when both ends round to the same `prec`-bit float, else the
/// guard doubles.
fn round_enclosed(prec: u32, enclose: impl Fn(u32) -> (Float, Float)) -> Float {
    let mut guard = 64u32;
    loop {
        let (lo, hi) = enclose(prec + guard);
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

/// The series value ± 8 ulps at `wp` bits (exact ends at `wp` + 8 bits).
fn series_enclosure(wp: u32, value: Value) -> (Float, Float) {
    let v = series(wp, value);
    let ulp = Float::with_val(wp, 1) << (v.get_exp().unwrap_or(0) - wp as i32 + 3);
    (
        Float::with_val(wp + 8, &v - &ulp),
        Float::with_val(wp + 8, &v + &ulp),
    )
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
    round_enclosed(prec, |wp| series_enclosure(wp, Value::Pi))
}

/// 1/π correctly rounded (to nearest) to `prec` bits by the same series: T/(426880·√10005·Q)
/// where π is (426880·√10005·Q)/T, so a caller that divides by π saves a full-precision
/// division. (F at high precision divides by π inside the series instead:
/// [`crate::numeric::over_pi`].)
///
/// ```
/// use brdfnorm::numeric::pi::chudnovsky_inv;
/// // 1/π = 0.318309886183790671537767526745028724…
/// let s = chudnovsky_inv(200).to_string_radix(10, Some(36));
/// assert!(s.starts_with("3.18309886183790671537767526745028"));
/// ```
pub fn chudnovsky_inv(prec: u32) -> Float {
    round_enclosed(prec, |wp| series_enclosure(wp, Value::InvPi))
}

/// Correctly rounded values by precision.
type Cache = Mutex<HashMap<(u32, Value), Arc<Float>>>;

fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(HashMap::new()))
}

/// The cached value at `prec`, computed by `compute` on a miss.
fn cached(prec: u32, value: Value, compute: impl FnOnce() -> Float) -> Float {
    if let Some(v) = cache().lock().expect("π cache").get(&(prec, value)) {
        return (**v).clone();
    }
    let v = Arc::new(compute());
    cache()
        .lock()
        .expect("π cache")
        .insert((prec, value), Arc::clone(&v));
    (*v).clone()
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
    cached(prec, Value::Pi, || chudnovsky(prec))
}

/// 1/π correctly rounded to `prec` bits: below [`THRESHOLD_BITS`] from MPFR's π rounded down
/// and up (1/π⁺ ≤ 1/π ≤ 1/π⁻, each end rounded outward), else [`chudnovsky_inv`]; cached per
/// precision like [`pi`].
///
/// ```
/// use brdfnorm::numeric::pi::{inv_pi, pi};
/// assert_eq!(inv_pi(53).to_f64(), std::f64::consts::FRAC_1_PI);
/// // Above the threshold the series' reciprocal agrees with MPFR's π inverted at higher precision.
/// let r = rug::Float::with_val(40_000, 1) / pi(40_100);
/// assert_eq!(inv_pi(40_000), r);
/// ```
pub fn inv_pi(prec: u32) -> Float {
    if prec >= THRESHOLD_BITS {
        return cached(prec, Value::InvPi, || chudnovsky_inv(prec));
    }
    cached(prec, Value::InvPi, || {
        round_enclosed(prec, |wp| {
            let lo = Float::with_val_round(wp, Constant::Pi, Round::Down).0;
            let hi = Float::with_val_round(wp, Constant::Pi, Round::Up).0;
            (
                Float::with_val_round(wp, 1 / &hi, Round::Down).0,
                Float::with_val_round(wp, 1 / &lo, Round::Up).0,
            )
        })
    })
}

/// Drops the cached values (for benchmarks that time π from nothing); later calls recompute the
/// same correctly rounded values. The series sums that [`crate::numeric::over_pi`] keeps are
/// dropped by its own `clear_cache`, which calls this one.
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
