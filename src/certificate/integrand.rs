//! Integrands as the checker reads them: sums of c(n)·Π baseᵉ⁽ⁿ⁾ in one variable v, each base
//! a + b·v, a + b·cos(kv) or a + b·sin(kv); their derivative, their pull-back by a substitution,
//! a normal form for comparing two of them, their values at the bounds, and the sign of a base
//! between two bounds.

use std::cmp::Ordering;
use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::algebra::{Basis, ExpPoly, Poly, Q, Value, half, q};

/// What a base is affine in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Of {
    V,
    Cos,
    Sin,
}

/// a + b·w with w = v, cos(kv) or sin(kv); b ≠ 0, k = 1 for v.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Base {
    pub of: Of,
    pub a: Q,
    pub b: Q,
    pub k: Q,
}

impl std::fmt::Display for Base {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self.of {
            Of::V => write!(f, "{} + {}·v", self.a, self.b),
            Of::Cos => write!(f, "{} + {}·cos({}·v)", self.a, self.b, self.k),
            Of::Sin => write!(f, "{} + {}·sin({}·v)", self.a, self.b, self.k),
        }
    }
}

impl std::fmt::Display for Point {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Point::Plain(a, b) if b.is_zero() => write!(f, "{a}"),
            Point::Plain(a, b) => write!(f, "{a}+{b}·√2"),
            Point::Angle(r) if r.is_zero() => write!(f, "0"),
            Point::Angle(r) => write!(f, "{r}·π"),
        }
    }
}

impl std::fmt::Display for Affine {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{}·n + {}", self.a, self.b)
    }
}

/// A number a + b√2.
type Surd = (Q, Q);

/// A bound: a + b√2, or rπ for an angle.
#[derive(Clone, Debug, PartialEq)]
pub enum Point {
    Plain(Q, Q),
    Angle(Q),
}

impl Point {
    /// `a`, `a+b·√2` or `r·π`.
    pub(super) fn parse(s: &str) -> Option<Point> {
        let r = |x: &str| x.trim().parse::<Q>().ok();
        if let Some(x) = s.strip_suffix("·π") {
            return Some(Point::Angle(r(x)?));
        }
        Some(match s.split_once('+') {
            Some((a, b)) => Point::Plain(r(a)?, r(b.strip_suffix("·√2")?)?),
            None => Point::Plain(r(s)?, Q::zero()),
        })
    }
}

/// cos(rπ) when it lies in Q(√2): r a multiple of 1/4 or of 1/3.
fn cos_pi(r: &Q) -> Option<Surd> {
    let x = r - (r / q(2)).floor() * q(2);
    let (four, three) = (&x * q(4), &x * q(3));
    if four.is_integer() {
        let i = four.to_integer().to_usize()?;
        let (a, b) = ([1, 0, 0, 0, -1, 0, 0, 0], [0, 1, 0, -1, 0, -1, 0, 1]);
        Some((q(a[i]), half() * q(b[i])))
    } else if three.is_integer() {
        let t = [2, 1, -1, -2, -1, 1];
        Some((half() * q(t[three.to_integer().to_usize()?]), Q::zero()))
    } else {
        None
    }
}

fn sign(z: &Surd) -> Ordering {
    let (sa, sb) = (z.0.cmp(&Q::zero()), z.1.cmp(&Q::zero()));
    if sa == sb || sb == Ordering::Equal {
        sa
    } else if sa == Ordering::Equal {
        sb
    } else if &z.0 * &z.0 > q(2) * &z.1 * &z.1 {
        sa
    } else {
        sb
    }
}

/// j with c = 2^j, if c is a power of two.
fn log2(c: &Q) -> Option<i64> {
    let pow = |x: &BigInt| {
        let k = x.bits().checked_sub(1)?;
        (*x == BigInt::one() << k).then_some(i64::try_from(k).ok()?)
    };
    c.is_positive()
        .then(|| Some(pow(c.numer())? - pow(c.denom())?))
        .flatten()
}

fn two_pow(x: &Q, e: &Affine) -> Value {
    let (basis, f) = Basis::new(0, x * &e.a, x * &e.b);
    Value::of(ExpPoly::term(basis, Poly::constant(f)))
}

fn surd_value(z: &Surd) -> Value {
    let (root, _) = Basis::new(0, Q::zero(), half());
    let whole = ExpPoly::poly(Poly::constant(z.0.clone()));
    Value::of(whole.add(&ExpPoly::term(root, Poly::constant(z.1.clone()))))
}

fn power(v: &Value, m: u32) -> Value {
    (0..m).fold(Value::rational(q(1)), |acc, _| acc.mul(v))
}

/// zᵉ in the class: any z to a natural power, 2^(j/2) to any power.
fn surd_pow(z: &Surd, e: &Affine) -> Option<Value> {
    if let Some(m) = e.natural() {
        return Some(power(&surd_value(z), m));
    }
    let (c, root) = match (z.0.is_zero(), z.1.is_zero()) {
        (_, true) => (&z.0, Q::zero()),
        (true, false) => (&z.1, half()),
        _ => return None,
    };
    Some(two_pow(&(q(log2(c)?) + root), e))
}

impl Base {
    pub(super) fn new(of: Of, a: Q, b: Q, k: Q) -> Base {
        Base { of, a, b, k }
    }
    fn unit(of: Of, k: &Q) -> Base {
        Base::new(of, Q::zero(), q(1), k.clone())
    }
    /// d/dv = c·w: (c, None) for a + b·v, (−bk, sin kv) and (bk, cos kv) for the others.
    fn derivative(&self) -> (Q, Option<Base>) {
        match self.of {
            Of::V => (self.b.clone(), None),
            Of::Cos => (-(&self.b * &self.k), Some(Base::unit(Of::Sin, &self.k))),
            Of::Sin => (&self.b * &self.k, Some(Base::unit(Of::Cos, &self.k))),
        }
    }
    /// The argument of the cosine at a point, in multiples of π (sin x = cos(x − π/2)).
    fn phase(&self, p: &Point) -> Option<Q> {
        let r = match p {
            Point::Angle(r) => r.clone(),
            Point::Plain(x, y) if x.is_zero() && y.is_zero() => Q::zero(),
            Point::Plain(..) => return None,
        };
        Some(&self.k * r - half() * q(i64::from(self.of == Of::Sin)))
    }
    /// The value at a point, when it lies in Q(√2).
    fn at(&self, p: &Point) -> Option<Surd> {
        let w = match (self.of, p) {
            (Of::V, Point::Plain(x, y)) => (x.clone(), y.clone()),
            (Of::V, Point::Angle(r)) if r.is_zero() => (Q::zero(), Q::zero()),
            (Of::V, Point::Angle(_)) => return None,
            _ => cos_pi(&self.phase(p)?)?,
        };
        Some((&self.a + &self.b * w.0, &self.b * w.1))
    }
    /// Whether the base is > 0 at every point strictly between lo and hi: ≥ 0 at both, and for
    /// a cosine > 0 at each extremum ±1 inside (between them a + b·cos is monotone).
    fn positive_between(&self, lo: &Point, hi: &Point) -> bool {
        let (Some(x), Some(y)) = (self.at(lo), self.at(hi)) else {
            return false;
        };
        if sign(&x).is_lt() || sign(&y).is_lt() {
            return false;
        }
        if self.of == Of::V {
            return sign(&x).is_gt() || sign(&y).is_gt();
        }
        self.extrema_between(lo, hi)
            .is_some_and(|ms| ms.iter().all(|m| (&self.a + &self.b * m).is_positive()))
    }
    /// u(p) as a point of the new variable.
    pub(super) fn image(&self, p: &Point) -> Option<Point> {
        self.at(p).map(|(a, b)| Point::Plain(a, b))
    }
    /// Whether the base is monotone between the bounds: affine, or a cosine that does not turn.
    pub(super) fn monotone_between(&self, lo: &Point, hi: &Point) -> bool {
        self.of == Of::V || self.extrema_between(lo, hi).is_some_and(|m| m.is_empty())
    }
    /// cos at the multiples of π strictly between the phases at lo and hi (where it turns).
    fn extrema_between(&self, lo: &Point, hi: &Point) -> Option<Vec<Q>> {
        let (u0, u1) = (self.phase(lo)?, self.phase(hi)?);
        let (u0, u1) = if u0 <= u1 { (u0, u1) } else { (u1, u0) };
        if &u1 - &u0 > q(256) {
            return None;
        }
        let mut m = u0.floor() + q(1);
        let mut out = Vec::new();
        while m < u1 {
            let odd = m.to_integer() % 2 != BigInt::zero();
            out.push(q(1 - 2 * i64::from(odd)));
            m += q(1);
        }
        Some(out)
    }
}

/// a·n + b.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Affine {
    pub a: Q,
    pub b: Q,
}

impl Affine {
    pub(super) fn new(a: Q, b: Q) -> Affine {
        Affine { a, b }
    }
    pub(super) fn constant(b: Q) -> Affine {
        Affine::new(Q::zero(), b)
    }
    fn add(&self, o: &Affine) -> Affine {
        Affine::new(&self.a + &o.a, &self.b + &o.b)
    }
    fn is_zero(&self) -> bool {
        self.a.is_zero() && self.b.is_zero()
    }
    /// The exponent as a natural number, if it is one.
    fn natural(&self) -> Option<u32> {
        (self.a.is_zero() && self.b.is_integer() && !self.b.is_negative())
            .then(|| u32::try_from(self.b.to_integer()).ok())
            .flatten()
    }
    pub(super) fn poly(&self) -> Poly {
        Poly::affine(&self.a, &self.b)
    }
}

/// The exponents of a monomial's bases (absent = 0).
pub type Powers = BTreeMap<Base, Affine>;

/// Σ c·Π baseᵉ.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Integrand(pub Vec<(Value, Powers)>);

/// Why two integrands could not be compared, or a bound not evaluated.
pub(super) type Failure = String;

/// A polynomial in v, c = cos ψ and s = sin ψ with s² = 1 − c² (s of degree ≤ 1).
type Trig = BTreeMap<(u32, u32, u32), Q>;

fn t_mono(v: u32, c: u32, s: u32, x: Q) -> Trig {
    Trig::from([((v, c, s), x)])
}

fn t_add(x: &Trig, y: &Trig, k: &Q) -> Trig {
    let mut out = x.clone();
    for (e, c) in y {
        *out.entry(*e).or_insert_with(Q::zero) += c * k;
    }
    out.retain(|_, c| !c.is_zero());
    out
}

fn t_mul(x: &Trig, y: &Trig) -> Trig {
    let mut out = Trig::new();
    let mut put = |e, p: Q| *out.entry(e).or_insert_with(Q::zero) += p;
    for ((v1, c1, s1), x1) in x {
        for ((v2, c2, s2), x2) in y {
            let (v, c, p) = (v1 + v2, c1 + c2, x1 * x2);
            if s1 + s2 == 2 {
                put((v, c + 2, 0), -p.clone());
                put((v, c, 0), p);
            } else {
                put((v, c, s1 + s2), p);
            }
        }
    }
    out.retain(|_, c| !c.is_zero());
    out
}

/// (cos jψ, sin jψ), by de Moivre: one factor c + i·s at a time.
fn multiple(j: u32) -> (Trig, Trig) {
    let (c1, s1) = (t_mono(0, 1, 0, q(1)), t_mono(0, 0, 1, q(1)));
    let (mut c, mut s) = (t_mono(0, 0, 0, q(1)), Trig::new());
    for _ in 0..j {
        let nc = t_add(&t_mul(&c, &c1), &t_mul(&s, &s1), &q(-1));
        s = t_add(&t_mul(&s, &c1), &t_mul(&c, &s1), &q(1));
        c = nc;
    }
    (c, s)
}

fn gcd(a: &Q, b: &Q) -> Q {
    let (mut x, mut y) = (a.abs(), b.abs());
    while !y.is_zero() {
        let r = &x - (&x / &y).floor() * &y;
        x = std::mem::replace(&mut y, r);
    }
    x
}

/// baseᵉ as λᵉ·(base/λ)ᵉ with λ = |b|, so that one base written at two scales is one base;
/// kept as it is when λᵉ is outside the class.
fn canonical(b: &Base, e: &Affine) -> (Value, Base) {
    let l = b.b.abs();
    let scale = match (e.natural(), log2(&l)) {
        (Some(m), _) => power(&Value::rational(l.clone()), m),
        (None, Some(j)) => two_pow(&q(j), e),
        (None, None) => return (Value::rational(q(1)), b.clone()),
    };
    (scale, Base::new(b.of, &b.a / &l, b.b.signum(), b.k.clone()))
}

/// c·Π bᵉ with every base [`canonical`] and bases that became equal merged (v·(2v)⁻¹ = ½).
fn canonical_monomial(c: &Value, p: &Powers) -> (Value, Powers) {
    let (mut c, mut out) = (c.clone(), Powers::new());
    for (b, e) in p {
        let (s, u) = canonical(b, e);
        c = c.mul(&s);
        out = merge(out, &Powers::from([(u, e.clone())]));
    }
    (c, out)
}

/// p·q for two power products.
fn merge(mut p: Powers, q: &Powers) -> Powers {
    for (b, e) in q {
        let sum = p.get(b).map_or_else(|| e.clone(), |x| x.add(e));
        p.insert(b.clone(), sum);
    }
    p
}

/// A monomial with its powers split into powers kept whole and natural powers to expand.
type Split = (Value, Powers, Powers);

/// Each base's exponent e written as e₀ + m with m natural and e₀ the least exponent of its
/// class (e − e₀ an integer) over the whole sum — absent counting as 0 — so that B^(n+1) and
/// Bⁿ are seen as Bⁿ·B and Bⁿ; a class of natural numbers only is expanded whole.
fn split(monos: &[(Value, Powers)]) -> Vec<Split> {
    let canon: Vec<(Value, Powers)> = monos
        .iter()
        .map(|(c, p)| canonical_monomial(c, p))
        .collect();
    let class = |e: &Affine| (e.a.clone(), &e.b - e.b.floor());
    let zero = Affine::constant(Q::zero());
    let bases: std::collections::BTreeSet<Base> =
        canon.iter().flat_map(|(_, p)| p.keys().cloned()).collect();
    let mut least: BTreeMap<(&Base, (Q, Q)), Q> = BTreeMap::new();
    for b in &bases {
        for (_, p) in &canon {
            let e = p.get(b).unwrap_or(&zero);
            let m = least.entry((b, class(e))).or_insert_with(|| e.b.clone());
            if e.b < *m {
                *m = e.b.clone();
            }
        }
    }
    canon
        .iter()
        .map(|(c, p)| {
            let (mut whole, mut nat) = (Powers::new(), Powers::new());
            for b in &bases {
                let e = p.get(b).unwrap_or(&zero);
                let e0 = &least[&(b, class(e))];
                let rest = Affine::constant(&e.b - e0);
                if e.a.is_zero() && e.b.is_integer() && !e0.is_negative() {
                    nat.insert(b.clone(), e.clone());
                } else {
                    whole.insert(b.clone(), Affine::new(e.a.clone(), e0.clone()));
                    nat.insert(b.clone(), rest);
                }
            }
            (c.clone(), whole, nat)
        })
        .collect()
}

/// (±cos kv)ᵉ = 2^(−e/2)·(1 + cos 2kv)^(e/2) and (±sin kv)ᵉ = 2^(−e/2)·(1 − cos 2kv)^(e/2),
/// for a base > 0: the half-angle forms people write are one base. Whether any was rewritten.
fn half_angle(s: &mut [Split]) -> bool {
    let mut any = false;
    for (c, whole, nat) in s.iter_mut() {
        for (b, e) in std::mem::take(whole) {
            if b.of == Of::V || !b.a.is_zero() || !b.b.abs().is_one() {
                whole.insert(b, e);
                continue;
            }
            let h = Affine::new(&e.a * half(), &e.b * half());
            *c = c.mul(&two_pow(&q(-1), &h));
            let sign = q(if b.of == Of::Cos { 1 } else { -1 });
            let to = Base::new(Of::Cos, q(1), sign, &b.k * q(2));
            *nat = merge(std::mem::take(nat), &Powers::from([(to, h)]));
            any = true;
        }
    }
    any
}

impl Integrand {
    pub(super) fn power(b: Base, e: Affine) -> Integrand {
        Integrand(vec![(Value::rational(q(1)), Powers::from([(b, e)]))])
    }
    fn add(&self, o: &Integrand) -> Integrand {
        Integrand(self.0.iter().chain(&o.0).cloned().collect())
    }
    pub(super) fn mul(&self, o: &Integrand) -> Integrand {
        let mut out = Vec::new();
        for (c1, p1) in &self.0 {
            for (c2, p2) in &o.0 {
                out.push((c1.mul(c2), merge(p1.clone(), p2)));
            }
        }
        Integrand(out)
    }

    /// The normal form: canonical bases, exponents split by [`split`], half-angle forms made one
    /// base, natural powers expanded as polynomials in v, cos ψ, sin ψ for the common angle ψ of
    /// all cosines (cos jψ and sin jψ by de Moivre, sin²ψ = 1 − cos²ψ), equal terms collected.
    /// Every rewrite is an identity where the bases kept whole are > 0.
    fn normal(&self) -> Option<Vec<Value>> {
        let mut s = split(&self.0);
        for _ in 0..4 {
            if !half_angle(&mut s) {
                break;
            }
            let joined: Vec<(Value, Powers)> = s
                .iter()
                .map(|(c, whole, nat)| (c.clone(), merge(whole.clone(), nat)))
                .collect();
            s = split(&joined);
        }
        let psi = s
            .iter()
            .flat_map(|(_, _, n)| n.iter())
            .filter(|(b, e)| b.of != Of::V && !e.is_zero())
            .map(|(b, _)| b.k.clone())
            .reduce(|x, y| gcd(&x, &y));
        let mut map: BTreeMap<(Powers, (u32, u32, u32)), Value> = BTreeMap::new();
        for (c, whole, nat) in s {
            let mut t = t_mono(0, 0, 0, q(1));
            for (b, e) in nat.iter().filter(|(_, e)| !e.is_zero()) {
                let w = match (b.of, &psi) {
                    (Of::V, _) => t_mono(1, 0, 0, q(1)),
                    (of, Some(psi)) => {
                        let j = (&b.k / psi).to_integer().to_u32().filter(|j| *j <= 64)?;
                        let (cj, sj) = multiple(j);
                        if of == Of::Cos { cj } else { sj }
                    }
                    (_, None) => return None,
                };
                let base = t_add(&t_mono(0, 0, 0, b.a.clone()), &w, &b.b);
                for _ in 0..e.natural()? {
                    t = t_mul(&t, &base);
                }
            }
            for (deg, x) in t {
                let v = c.mul(&Value::rational(x));
                let key = (whole.clone(), deg);
                let sum = match map.remove(&key) {
                    Some(s) => s.add(&v),
                    None => v,
                };
                map.insert(key, sum);
            }
        }
        Some(map.into_values().filter(|c| !c.num.is_zero()).collect())
    }

    /// Whether self and o are the same function where their bases kept whole are > 0.
    pub(super) fn same(&self, o: &Integrand) -> bool {
        let minus = Integrand(o.0.iter().map(|(c, p)| (c.neg(), p.clone())).collect());
        self.add(&minus).normal().is_some_and(|v| v.is_empty())
    }

    /// d/dv, by the product rule and (Bᵉ)′ = e·B^(e−1)·B′.
    pub(super) fn derivative(&self) -> Integrand {
        let mut out = Vec::new();
        for (c, p) in &self.0 {
            for (b, e) in p.iter().filter(|(_, e)| !e.is_zero()) {
                let (k, w) = b.derivative();
                let mut rest = p.clone();
                rest.insert(b.clone(), e.add(&Affine::constant(q(-1))));
                let coef = c.mul(&Value::of(ExpPoly::poly(e.poly().scale(&k))));
                let mut m = Integrand(vec![(coef, rest)]);
                if let Some(w) = w {
                    m = m.mul(&Integrand::power(w, Affine::constant(q(1))));
                }
                out.extend(m.0);
            }
        }
        Integrand(out)
    }

    /// g(u(v))·u′(v) for self = g, an integrand in z with bases a + b·z.
    pub(super) fn pulled_back(&self, u: &Base) -> Result<Integrand, Failure> {
        let (k, w) = u.derivative();
        let mut jac = Integrand(vec![(Value::rational(k), Powers::new())]);
        if let Some(w) = w {
            jac = jac.mul(&Integrand::power(w, Affine::constant(q(1))));
        }
        let mut out = Vec::new();
        for (c, p) in &self.0 {
            let mut m = Powers::new();
            for (b, e) in p {
                if b.of != Of::V {
                    return Err("g has a trigonometric base".into());
                }
                let composed = Base::new(u.of, &b.a + &b.b * &u.a, &b.b * &u.b, u.k.clone());
                m.insert(composed, e.clone());
            }
            out.push((c.clone(), m));
        }
        Ok(Integrand(out).mul(&jac))
    }

    /// Every base with an exponent that is not a natural number is > 0 between the bounds.
    pub(super) fn positive_between(&self, lo: &Point, hi: &Point) -> Result<(), Failure> {
        for (b, e) in self.0.iter().flat_map(|(_, p)| p) {
            if e.natural().is_none() && !b.positive_between(lo, hi) {
                return Err(format!(
                    "the base {b} to the power {e} is not shown > 0 between the bounds"
                ));
            }
        }
        Ok(())
    }

    /// The value at a bound, and the conditions it needs: a base that is 0 there must have an
    /// exponent e > 0 (pushed to `positive` when e depends on n; a constant e ≤ 0 fails).
    pub(super) fn at(&self, p: &Point, positive: &mut Vec<Affine>) -> Result<Value, Failure> {
        let mut acc = Value::rational(Q::zero());
        for (c, pw) in &self.0 {
            // Bases merged first (v and 2v are one base), and every base looked at: a term is 0
            // only when each base that vanishes here has an exponent > 0.
            let (mut v, pw) = canonical_monomial(c, pw);
            let mut vanishes = false;
            for (b, e) in pw.iter().filter(|(_, e)| !e.is_zero()) {
                let val = match (b.at(p), p, e.natural()) {
                    (Some(z), ..) if z.0.is_zero() && z.1.is_zero() => {
                        if !e.a.is_zero() {
                            positive.push(e.clone());
                        } else if !e.b.is_positive() {
                            return Err(format!("0^{} at {p}", e.b));
                        }
                        vanishes = true;
                        continue;
                    }
                    (Some(z), ..) => surd_pow(&z, e)
                        .ok_or_else(|| format!("({b})^({e}) at {p} is outside the class"))?,
                    // a + b·v at v = rπ, for a term linear in the angle itself.
                    (None, Point::Angle(r), Some(m)) if b.of == Of::V => {
                        let (pi, _) = Basis::new(1, Q::zero(), Q::zero());
                        let x = ExpPoly::poly(Poly::constant(b.a.clone()))
                            .add(&ExpPoly::term(pi, Poly::constant(&b.b * r)));
                        power(&Value::of(x), m)
                    }
                    _ => return Err(format!("{b} at {p} is outside the class")),
                };
                v = v.mul(&val);
            }
            if !vanishes {
                acc = acc.add(&v);
            }
        }
        Ok(acc)
    }
}
