//! Integrands as the checker reads them: sums of c(n)·Π atomᵉ⁽ⁿ⁾ in t or θ, with a normal form for
//! comparing two of them, differentiation in t, the substitution t = cos θ and the values of the
//! atoms at the bounds.

use std::collections::BTreeMap;

use num_traits::{One, Signed, Zero};

use super::algebra::{Basis, ExpPoly, Poly, Q, Value, q};

/// A factor raised to an exponent affine in n.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Atom {
    T,
    HalfOnePlusT,
    Cos,
    Sin,
    HalfOnePlusCos,
    CosHalf,
}

impl Atom {
    pub(super) fn parse(s: &str) -> Option<Atom> {
        Some(match s {
            "t" => Atom::T,
            "(1+t)/2" => Atom::HalfOnePlusT,
            "cos θ" => Atom::Cos,
            "sin θ" => Atom::Sin,
            "(1+cos θ)/2" => Atom::HalfOnePlusCos,
            "cos(θ/2)" => Atom::CosHalf,
            _ => return None,
        })
    }
    /// The variable the atom is a function of.
    pub(super) fn var(self) -> &'static str {
        match self {
            Atom::T | Atom::HalfOnePlusT => "t",
            _ => "θ",
        }
    }
    /// The atom's value at a bound: Some(0) for 0, Some(k) for 2^k (k = 0 is 1), None if the
    /// bound is not one of the atom's special points.
    fn at(self, bound: &str) -> Option<Option<Q>> {
        let zero = Some(None);
        let two = |k: Q| Some(Some(k));
        match (self, bound) {
            (Atom::T, "0") | (Atom::Cos, "π/2") | (Atom::Sin, "0") => zero,
            (Atom::T, "1") | (Atom::HalfOnePlusT, "1") => two(Q::zero()),
            (Atom::Cos, "0") | (Atom::HalfOnePlusCos, "0") | (Atom::CosHalf, "0") => two(Q::zero()),
            (Atom::Sin, "π/2") => two(Q::zero()),
            (Atom::HalfOnePlusT, "0") | (Atom::HalfOnePlusCos, "π/2") => two(q(-1)),
            (Atom::CosHalf, "π/2") => two(Q::new(q(-1).to_integer(), 2.into())),
            _ => None,
        }
    }
}

/// a·n + b.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Affine {
    pub a: Q,
    pub b: Q,
}

impl Affine {
    pub(super) fn constant(b: Q) -> Affine {
        Affine { a: Q::zero(), b }
    }
    fn add(&self, o: &Affine) -> Affine {
        Affine {
            a: &self.a + &o.a,
            b: &self.b + &o.b,
        }
    }
    fn scale(&self, k: &Q) -> Affine {
        Affine {
            a: &self.a * k,
            b: &self.b * k,
        }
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

/// The exponents of a monomial's atoms (absent = 0).
pub type Powers = BTreeMap<Atom, Affine>;

/// Σ c·Π atomᵉ: a sum of monomials with coefficients in the class.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Integrand(pub Vec<(Value, Powers)>);

/// Why two integrands could not be compared, or a bound not evaluated.
pub(super) type Failure = String;

impl Integrand {
    fn add(&self, o: &Integrand) -> Integrand {
        let mut v = self.0.clone();
        v.extend(o.0.iter().cloned());
        Integrand(v)
    }
    fn scale(&self, c: &Value) -> Integrand {
        Integrand(self.0.iter().map(|(k, p)| (k.mul(c), p.clone())).collect())
    }
    fn monomial(c: Value, p: Powers) -> Integrand {
        Integrand(vec![(c, p)])
    }
    pub(super) fn mul(&self, o: &Integrand) -> Integrand {
        let mut out = Vec::new();
        for (c1, p1) in &self.0 {
            for (c2, p2) in &o.0 {
                let mut p = p1.clone();
                for (a, e) in p2 {
                    let s = p.get(a).map_or_else(|| e.clone(), |x| x.add(e));
                    p.insert(*a, s);
                }
                out.push((c1.mul(c2), p));
            }
        }
        Integrand(out)
    }

    /// The normal form: cos(θ/2)ᵉ = ((1+cos θ)/2)^(e/2) (on 0 ≤ θ ≤ π); sin^k θ = sin^(k−2) θ·(1 −
    /// cos²θ) for natural k ≥ 2; xᵏ = (2y − 1)ᵏ for natural k when the monomial also holds
    /// y = (1+x)/2; atoms with exponent 0 dropped; equal power products collected.
    fn normal(&self) -> Vec<(Powers, Value)> {
        let mut work: Vec<(Value, Powers)> = self.0.clone();
        let mut done: Vec<(Value, Powers)> = Vec::new();
        while let Some((c, mut p)) = work.pop() {
            p.retain(|_, e| !e.is_zero());
            if let Some(e) = p.remove(&Atom::CosHalf) {
                let half = e.scale(&Q::new(1.into(), 2.into()));
                work.push((c, with(p, Atom::HalfOnePlusCos, half)));
                continue;
            }
            if let Some(k) = p
                .get(&Atom::Sin)
                .and_then(Affine::natural)
                .filter(|k| *k >= 2)
            {
                let rest = with(p.clone(), Atom::Sin, Affine::constant(q(i64::from(k) - 2)));
                work.push((c.clone(), rest.clone()));
                work.push((c.neg(), with(rest, Atom::Cos, Affine::constant(q(2)))));
                continue;
            }
            let mut expanded = false;
            for (x, y) in [
                (Atom::T, Atom::HalfOnePlusT),
                (Atom::Cos, Atom::HalfOnePlusCos),
            ] {
                let k = p.get(&x).and_then(Affine::natural);
                if let (Some(k), true) = (k, p.contains_key(&y)) {
                    // xᵏ = Σⱼ C(k,j)·(2y)ʲ·(−1)^(k−j)
                    let mut rest = p.clone();
                    rest.remove(&x);
                    let mut binom = Q::one();
                    for j in 0..=k {
                        let sign = if (k - j) % 2 == 0 { 1 } else { -1 };
                        let coef = &binom * q(sign) * q(1 << j);
                        let mut pj = rest.clone();
                        let e = pj.get(&y).cloned().unwrap_or(Affine::constant(Q::zero()));
                        pj.insert(y, e.add(&Affine::constant(q(i64::from(j)))));
                        work.push((c.mul(&Value::rational(coef)), pj));
                        binom = binom * q(i64::from(k - j)) / q(i64::from(j) + 1);
                    }
                    expanded = true;
                    break;
                }
            }
            if !expanded {
                done.push((c, p));
            }
        }
        let mut map: BTreeMap<Powers, Value> = BTreeMap::new();
        for (c, p) in done {
            let s = match map.remove(&p) {
                Some(x) => x.add(&c),
                None => c,
            };
            map.insert(p, s);
        }
        map.into_iter().filter(|(_, c)| !c.num.is_zero()).collect()
    }

    /// Whether self and o are the same function (wherever their coefficients are defined).
    pub(super) fn same(&self, o: &Integrand) -> bool {
        self.add(&o.scale(&Value::rational(q(-1))))
            .normal()
            .is_empty()
    }

    /// d/dt, by the power rule on each atom: (tᵉ)′ = e·t^(e−1), (((1+t)/2)ᵉ)′ = (e/2)·((1+t)/2)^(e−1).
    pub(super) fn derivative_t(&self) -> Result<Integrand, Failure> {
        let mut out = Integrand::default();
        for (c, p) in &self.0 {
            for (a, e) in p {
                let inner = match a {
                    Atom::T => q(1),
                    Atom::HalfOnePlusT => Q::new(1.into(), 2.into()),
                    _ => return Err(format!("an antiderivative in t holds the θ atom {a:?}")),
                };
                let mut rest = p.clone();
                rest.insert(*a, e.add(&Affine::constant(q(-1))));
                let k = Value::of(ExpPoly::poly(e.poly().scale(&inner)));
                out = out.add(&Integrand::monomial(c.mul(&k), rest));
            }
        }
        Ok(out)
    }

    /// g(cos θ)·(−sin θ): the integrand in θ that t = cos θ (dt = −sin θ dθ) turns into g dt.
    pub(super) fn pulled_back(&self) -> Result<Integrand, Failure> {
        let mut out = Integrand::default();
        for (c, p) in &self.0 {
            let mut th = Powers::new();
            for (a, e) in p {
                let to = match a {
                    Atom::T => Atom::Cos,
                    Atom::HalfOnePlusT => Atom::HalfOnePlusCos,
                    _ => return Err("the integrand in t holds a θ atom".into()),
                };
                th.insert(to, e.clone());
            }
            let s = th
                .get(&Atom::Sin)
                .cloned()
                .unwrap_or(Affine::constant(Q::zero()));
            th.insert(Atom::Sin, s.add(&Affine::constant(q(1))));
            out = out.add(&Integrand::monomial(c.neg(), th));
        }
        Ok(out)
    }

    /// Every monomial's atoms belong to `var`.
    pub(super) fn in_var(&self, var: &str) -> bool {
        self.0.iter().all(|(_, p)| p.keys().all(|a| a.var() == var))
    }

    /// The value at a bound, and the conditions it needs: an atom that is 0 there must have an
    /// exponent e > 0 (pushed to `positive` when e depends on n; a constant e ≤ 0 fails).
    pub(super) fn at(&self, bound: &str, positive: &mut Vec<Affine>) -> Result<Value, Failure> {
        let mut acc = Value::rational(Q::zero());
        'terms: for (c, p) in &self.0 {
            let mut v = c.clone();
            for (a, e) in p {
                match a.at(bound) {
                    None => return Err(format!("{a:?} at {bound} is not in the class")),
                    Some(None) if e.is_zero() => {}
                    Some(None) => {
                        if e.a.is_zero() {
                            if !e.b.is_positive() {
                                return Err(format!("0^{} at {bound}", e.b));
                            }
                        } else {
                            positive.push(e.clone());
                        }
                        continue 'terms;
                    }
                    Some(Some(k)) => {
                        // (2^k)^(a·n + b) = 2^(k·a·n + k·b)
                        let (basis, f) = Basis::new(0, &k * &e.a, &k * &e.b);
                        v = v.mul(&Value::of(ExpPoly::term(basis, Poly::constant(f))));
                    }
                }
            }
            acc = acc.add(&v);
        }
        Ok(acc)
    }

    /// The integrability conditions on the open interval between the bounds: each monomial with
    /// an atom that vanishes at a bound needs that atom's exponent e > −1 (a monomial has one
    /// sign, so the integral of the sum converges absolutely iff each monomial's does).
    pub(super) fn integrable(&self, bounds: [&str; 2], positive: &mut Vec<Affine>) -> bool {
        for (_, p) in &self.0 {
            for (a, e) in p {
                if bounds.iter().any(|b| a.at(b) == Some(None)) {
                    let e1 = e.add(&Affine::constant(q(1)));
                    if e1.a.is_zero() {
                        if !e1.b.is_positive() {
                            return false;
                        }
                    } else {
                        positive.push(e1);
                    }
                }
            }
        }
        true
    }
}

fn with(mut p: Powers, a: Atom, e: Affine) -> Powers {
    if e.is_zero() {
        p.remove(&a);
    } else {
        p.insert(a, e);
    }
    p
}
