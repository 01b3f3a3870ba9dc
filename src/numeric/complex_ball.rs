//! Complex balls: a complex midpoint (MPC, each part rounded to nearest once per operation) and a
//! radius [`Mag`], the disk {z : |z − m| ≤ r}. Their one job is the bound of a rigorous
//! Gauss–Legendre rule: |f| on a Bernstein ellipse about the interval, from one evaluation of f
//! on a disk that contains the ellipse — as Arb's `acb_calc_integrate` does (Petras' algorithm).
//!
//! Each analytic function is applied to a disk only where it is analytic on the whole disk —
//! √ and ln off the cut (−∞, 0], atan off i·[1, ∞) and −i·[1, ∞), ÷ away from 0 — and otherwise
//! returns the whole plane: a successful evaluation is a proof that f is analytic on the disk,
//! which the ellipse bound needs. The radius of f(m ± r) is r·sup|f′| over the disk (the
//! segment from m to any point stays in the disk), plus f(m)'s rounding; exp uses
//! |eᶻ − eᵐ| ≤ |eᵐ|(eʳ − 1). Hand-written for the same reason as [`super::Ball`]; MPC supplies the
//! correctly rounded midpoints.
//!
//! ```
//! use brdfnorm::numeric::{Ball, CBall, Mag};
//! use rug::Float;
//! // e^z on the disk |z| ≤ 1/2: |e^z| ≤ e^(1/2) < 1.6488.
//! let z = CBall::new(Float::with_val(64, 0), Float::with_val(64, 0), Mag::pow2(-1));
//! let m = z.exp().abs_upper().to_float();
//! assert!(m >= Float::with_val(64, 0.5).exp() && m < 1.65);
//! // √z on a disk that reaches the cut is not analytic there: the whole plane.
//! let w = CBall::from_ball(&Ball::exact(Float::with_val(64, -1))).sqrt();
//! assert!(!w.is_finite());
//! ```

use std::cmp::Ordering;

use rug::float::Round;
use rug::{Complex, Float};

use super::ball::{Ball, rounding_error};
use super::mag::Mag;

/// m ± r in the complex plane (module docs); an infinite radius is the whole plane.
#[derive(Clone, Debug)]
pub struct CBall {
    mid: Complex,
    rad: Mag,
}

/// `expr` at `prec` bits, both parts rounded to nearest, with a bound on |error|: the sum of the
/// two parts' half ulps.
fn nearest<T>(prec: u32, expr: T) -> (Complex, Mag)
where
    Complex: rug::ops::AssignRound<T, Round = (Round, Round), Ordering = (Ordering, Ordering)>,
{
    let (v, (a, b)) = Complex::with_val_round(prec, expr, (Round::Nearest, Round::Nearest));
    let err = rounding_error(v.real(), a).add(&rounding_error(v.imag(), b));
    (v, err)
}

/// An upper bound of |z|: |Re z| + |Im z| rounded up (within √2 of |z|, and without the
/// hypotenuse, which would cost more than the operation it bounds).
fn abs_up(z: &Complex) -> Mag {
    Mag::from_float(z.real()).add(&Mag::from_float(z.imag()))
}

/// A lower bound of |z|: max(|Re z|, |Im z|) rounded down.
fn abs_down(z: &Complex) -> Mag {
    Mag::from_float_lower(z.real()).max(Mag::from_float_lower(z.imag()))
}

impl CBall {
    /// The disk of centre re + i·im and radius r (a non-finite centre is the whole plane).
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// let z = CBall::new(Float::with_val(64, 1), Float::with_val(64, -2), Mag::pow2(-10));
    /// assert!(z.is_finite() && z.re().contains(&Float::with_val(64, 1)));
    /// ```
    pub fn new(re: Float, im: Float, rad: Mag) -> CBall {
        let prec = re.prec().max(im.prec());
        let mid = Complex::with_val(prec, (re, im));
        CBall::from_parts(mid, rad)
    }

    fn from_parts(mid: Complex, rad: Mag) -> CBall {
        if !mid.real().is_finite() || !mid.imag().is_finite() {
            return CBall::entire(mid.prec().0);
        }
        CBall { mid, rad }
    }

    /// The whole plane at `prec` bits.
    pub fn entire(prec: u32) -> CBall {
        CBall {
            mid: Complex::new(prec),
            rad: Mag::INFINITY,
        }
    }

    /// A real ball as a disk of the same centre and radius.
    pub fn from_ball(b: &Ball) -> CBall {
        let mid = Complex::with_val(b.prec(), (b.mid_ref(), 0));
        CBall::from_parts(mid, b.rad())
    }

    /// Whether the radius is finite.
    pub fn is_finite(&self) -> bool {
        self.rad.is_finite()
    }

    /// The midpoint's precision.
    pub fn prec(&self) -> u32 {
        self.mid.prec().0
    }

    /// The radius bound.
    pub fn rad(&self) -> Mag {
        self.rad
    }

    /// An upper bound of |z| over the disk.
    pub fn abs_upper(&self) -> Mag {
        abs_up(&self.mid).add(&self.rad)
    }

    /// A lower bound of |z| over the disk (0 if the disk may reach 0).
    pub fn abs_lower(&self) -> Mag {
        abs_down(&self.mid).sub_lower(&self.rad)
    }

    /// The real parts of the disk as a real ball.
    pub fn re(&self) -> Ball {
        Ball::new(self.mid.real().clone(), self.rad)
    }

    /// The imaginary parts of the disk as a real ball.
    pub fn im(&self) -> Ball {
        Ball::new(self.mid.imag().clone(), self.rad)
    }

    /// The sum.
    pub fn add(&self, o: &CBall) -> CBall {
        let (mid, err) = nearest(self.prec().max(o.prec()), &self.mid + &o.mid);
        CBall::from_parts(mid, self.rad.add(&o.rad).add(&err))
    }

    /// The difference.
    pub fn sub(&self, o: &CBall) -> CBall {
        let (mid, err) = nearest(self.prec().max(o.prec()), &self.mid - &o.mid);
        CBall::from_parts(mid, self.rad.add(&o.rad).add(&err))
    }

    /// z·2^e, exact.
    pub fn mul_pow2(&self, e: i32) -> CBall {
        let mid = Complex::with_val(self.prec(), &self.mid << e);
        CBall::from_parts(mid, self.rad.mul(&Mag::pow2(i64::from(e))))
    }

    /// The product: |ab − a′b′| ≤ |a|r_b + |b|r_a + r_a r_b.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// // (1 + 2i)(3 − i) = 5 + 5i, on disks of radius 2^(−20) about each factor.
    /// let a = CBall::new(Float::with_val(64, 1), Float::with_val(64, 2), Mag::pow2(-20));
    /// let b = CBall::new(Float::with_val(64, 3), Float::with_val(64, -1), Mag::pow2(-20));
    /// let p = a.mul(&b);
    /// assert!(p.re().contains(&Float::with_val(64, 5)) && p.im().contains(&Float::with_val(64, 5)));
    /// ```
    pub fn mul(&self, o: &CBall) -> CBall {
        let (mid, err) = nearest(self.prec().max(o.prec()), &self.mid * &o.mid);
        let rad = abs_up(&self.mid)
            .mul(&o.rad)
            .add(&abs_up(&o.mid).mul(&self.rad))
            .add(&self.rad.mul(&o.rad))
            .add(&err);
        CBall::from_parts(mid, rad)
    }

    /// The quotient, |a′/b′ − a/b| ≤ (|a|r_b + |b|r_a)/(|b|(|b| − r_b)); the whole plane when
    /// the divisor's disk may hold 0.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// let one = CBall::from_ball(&Ball::exact(Float::with_val(64, 1)));
    /// let i = CBall::new(Float::with_val(64, 0), Float::with_val(64, 1), Mag::ZERO);
    /// // 1/i = −i exactly; 1 over a disk about 0 is the whole plane.
    /// assert!(one.div(&i).im().contains(&Float::with_val(64, -1)));
    /// assert!(!one.div(&CBall::new(Float::new(64), Float::new(64), Mag::pow2(-3))).is_finite());
    /// ```
    pub fn div(&self, o: &CBall) -> CBall {
        let p = self.prec().max(o.prec());
        let b_lo = abs_down(&o.mid);
        let gap = o.abs_lower();
        if gap.is_zero() || !o.is_finite() || !self.is_finite() {
            return CBall::entire(p);
        }
        let (mid, err) = nearest(p, &self.mid / &o.mid);
        let num = abs_up(&self.mid)
            .mul(&o.rad)
            .add(&abs_up(&o.mid).mul(&self.rad));
        CBall::from_parts(mid, num.div(&b_lo.mul_lower(&gap)).add(&err))
    }

    /// Whether the disk stays off the cut (−∞, 0] of √ and ln: it lies right of the imaginary
    /// axis, or above or below the real one.
    fn off_negative_axis(&self) -> bool {
        let re_right = !self.mid.real().is_sign_negative()
            && Mag::from_float_lower(self.mid.real()) > self.rad;
        re_right || Mag::from_float_lower(self.mid.imag()) > self.rad
    }

    /// f(m ± r) from f(m) rounded to nearest and a bound on |f′| over the disk.
    fn analytic(&self, (mid, err): (Complex, Mag), slope: Mag) -> CBall {
        if !self.is_finite() || !slope.is_finite() {
            return CBall::entire(self.prec());
        }
        CBall::from_parts(mid, self.rad.mul(&slope).add(&err))
    }

    /// Principal √z, for a disk off the cut (else the whole plane): |√′| = 1/(2|√z|).
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// // √(−4 + 0.01i) ≈ 2i, just above the cut.
    /// let z = CBall::new(Float::with_val(64, -4), Float::with_val(64, 0.01), Mag::pow2(-20));
    /// assert!((z.sqrt().im().mid() - 2u32).abs() < 1e-2);
    /// ```
    pub fn sqrt(&self) -> CBall {
        let lower = self.abs_lower();
        if !self.off_negative_axis() || lower.is_zero() {
            return CBall::entire(self.prec());
        }
        let slope = Mag::from_u64(1).div(&lower.sqrt_lower().mul_lower(&Mag::from_u64(2)));
        self.analytic(nearest(self.prec(), self.mid.sqrt_ref()), slope)
    }

    /// Principal ln z, for a disk off the cut (else the whole plane): |ln′| = 1/|z|.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// // ln(−1 + 0.001i) ≈ iπ: the disk stays above the cut.
    /// let z = CBall::new(Float::with_val(64, -1), Float::with_val(64, 1e-3), Mag::pow2(-12));
    /// let pi = Float::with_val(64, rug::float::Constant::Pi);
    /// let l = z.ln();
    /// assert!(l.is_finite() && (l.im().mid() - pi).abs() < 1e-3);
    /// ```
    pub fn ln(&self) -> CBall {
        let lower = self.abs_lower();
        if !self.off_negative_axis() || lower.is_zero() {
            return CBall::entire(self.prec());
        }
        let slope = Mag::from_u64(1).div(&lower);
        self.analytic(nearest(self.prec(), self.mid.ln_ref()), slope)
    }

    /// eᶻ: |eᶻ − eᵐ| ≤ |eᵐ|(eʳ − 1).
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// let z = CBall::from_ball(&Ball::exact(Float::with_val(64, 1)));
    /// assert!(z.exp().re().contains(&Float::with_val(64, 1).exp()));
    /// ```
    pub fn exp(&self) -> CBall {
        if !self.is_finite() {
            return CBall::entire(self.prec());
        }
        let (mid, err) = nearest(self.prec(), self.mid.exp_ref());
        let e_m = abs_up(&mid).add(&err);
        CBall::from_parts(mid, e_m.mul(&self.rad.expm1()).add(&err))
    }

    /// Bounds of |cos| and of |sin| over the disk (the slopes of sin and of cos), given bounds
    /// of |sin m| and |cos m| at the centre. With C = cosh(|Im m| + r) ≥ |sin w|, |cos w| on the
    /// disk (|sin(x + iy)|, |cos(x + iy)| ≤ cosh y; cosh y ≤ 1 + (eʸ − 1)/2 rounded up), the
    /// mean value bound gives |f(w)| ≤ |f(m)| + r·C for f = sin, cos, since f′ = ±(cos, sin) is
    /// bounded by C too; each slope is the lesser of that and C.
    ///
    /// Near a zero of sin (the lobes' bands at θ → 0) the slope of cos is then about |sin m| + r
    /// rather than 1: a power u^(n−1) of a cosine's disk grows by exp(n·r·|sin m|) instead of
    /// exp(n·r), which for n = 10⁵ decides whether a panel is a thousandth of the band or a
    /// tenth.
    fn trig_slopes(&self, sin_m: &Mag, cos_m: &Mag) -> (Mag, Mag) {
        let y = Mag::from_float(self.mid.imag()).add(&self.rad);
        let c = Mag::from_u64(1).add(&y.expm1().mul(&Mag::pow2(-1)));
        let rc = self.rad.mul(&c);
        let (of_sin, of_cos) = (cos_m.add(&rc), sin_m.add(&rc));
        (std::cmp::min(of_sin, c), std::cmp::min(of_cos, c))
    }

    /// sin z.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// // sin(i) = i·sinh 1.
    /// let z = CBall::new(Float::with_val(64, 0), Float::with_val(64, 1), Mag::pow2(-30));
    /// let sinh1 = Float::with_val(64, 1).sinh();
    /// assert!(z.sin().im().contains(&sinh1));
    /// ```
    pub fn sin(&self) -> CBall {
        self.sin_cos().0
    }

    /// cos z.
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// // cos(i) = cosh 1.
    /// let z = CBall::new(Float::with_val(64, 0), Float::with_val(64, 1), Mag::pow2(-30));
    /// assert!(z.cos().re().contains(&Float::with_val(64, 1).cosh()));
    /// ```
    pub fn cos(&self) -> CBall {
        self.sin_cos().1
    }

    /// zᵏ: |zᵏ − mᵏ| ≤ k·r·(|m| + r)^(k−1) on the disk (the mean value bound along the segment
    /// from m), with mᵏ rounded to nearest.
    ///
    /// ```
    /// use brdfnorm::numeric::{CBall, Mag};
    /// use rug::Float;
    /// // (1 + i)⁴ = −4.
    /// let z = CBall::new(Float::with_val(64, 1), Float::with_val(64, 1), Mag::pow2(-40));
    /// assert!(z.pow_u(4).re().contains(&Float::with_val(64, -4)));
    /// ```
    pub fn pow_u(&self, k: u32) -> CBall {
        if !self.is_finite() {
            return CBall::entire(self.prec());
        }
        let (mid, err) = nearest(self.prec(), rug::ops::Pow::pow(&self.mid, k));
        if self.rad.is_zero() || k == 0 {
            return CBall::from_parts(mid, err);
        }
        let rad = Mag::power_radius(&self.rad, &self.abs_upper(), k).add(&err);
        CBall::from_parts(mid, rad)
    }

    /// (sin z, cos z) from one MPC evaluation, each radius its rounding plus r times a bound of
    /// the other's modulus over the disk (`trig_slopes`).
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// let z = CBall::new(Float::with_val(64, 0), Float::with_val(64, 1), Mag::pow2(-30));
    /// let (s, c) = z.sin_cos();
    /// assert!(s.im().contains(&Float::with_val(64, 1).sinh()));
    /// assert!(c.re().contains(&Float::with_val(64, 1).cosh()));
    /// ```
    pub fn sin_cos(&self) -> (CBall, CBall) {
        let p = self.prec();
        let (mut sin, mut cos) = (self.mid.clone(), Complex::new(p));
        let (ds, dc) = sin.sin_cos_round(&mut cos, (Round::Nearest, Round::Nearest));
        let es = rounding_error(sin.real(), ds.0).add(&rounding_error(sin.imag(), ds.1));
        let ec = rounding_error(cos.real(), dc.0).add(&rounding_error(cos.imag(), dc.1));
        let (sin_slope, cos_slope) =
            self.trig_slopes(&abs_up(&sin).add(&es), &abs_up(&cos).add(&ec));
        (
            self.analytic((sin, es), sin_slope),
            self.analytic((cos, ec), cos_slope),
        )
    }

    /// Principal atan z, for a disk off the cuts i·[1, ∞) and −i·[1, ∞) (else the whole plane):
    /// |atan′| = 1/|1 + z²| = 1/(|z − i|·|z + i|) ≤ 1/((|m − i| − r)(|m + i| − r)).
    ///
    /// ```
    /// use brdfnorm::numeric::{Ball, CBall, Mag};
    /// use rug::Float;
    /// // atan 1 = π/4; a disk about i holds a branch point: the whole plane.
    /// let one = CBall::from_ball(&Ball::exact(Float::with_val(64, 1)));
    /// assert!(one.atan().re().mul_pow2(2).contains(&Float::with_val(64, rug::float::Constant::Pi)));
    /// assert!(!CBall::new(Float::new(64), Float::with_val(64, 1), Mag::pow2(-4)).atan().is_finite());
    /// ```
    pub fn atan(&self) -> CBall {
        let p = self.prec();
        let off_axis = Mag::from_float_lower(self.mid.real()) > self.rad;
        let inside = Mag::from_float(self.mid.imag())
            .add(&self.rad)
            .cmp(&Mag::from_u64(1))
            .is_lt();
        if !self.is_finite() || !(off_axis || inside) {
            return CBall::entire(p);
        }
        // |m ∓ i| from m ∓ i rounded at 64 more bits, that rounding subtracted.
        let (below, above) = {
            let q = p + 64;
            let i = Complex::with_val(q, (0, 1));
            let m = Complex::with_val(q, &self.mid);
            let (lo, e1) = nearest(q, &m - &i);
            let (hi, e2) = nearest(q, &m + &i);
            (abs_down(&lo).sub_lower(&e1), abs_down(&hi).sub_lower(&e2))
        };
        let lower = below
            .sub_lower(&self.rad)
            .mul_lower(&above.sub_lower(&self.rad));
        if lower.is_zero() {
            return CBall::entire(p);
        }
        let slope = Mag::from_u64(1).div(&lower);
        self.analytic(nearest(p, self.mid.atan_ref()), slope)
    }
}

/// The operations of an integrand, on real balls and on disks alike, so that one formula serves
/// both: evaluated on real balls at the enclosed nodes, and on a disk about the panel for the
/// ellipse bound ([`super::quadrature::gauss_legendre_certified`]).
pub trait Enclosure: Clone {
    /// The real ball b in this form.
    fn constant(b: &Ball) -> Self;
    /// The sum.
    fn add(&self, o: &Self) -> Self;
    /// The difference.
    fn sub(&self, o: &Self) -> Self;
    /// The product.
    fn mul(&self, o: &Self) -> Self;
    /// The quotient.
    fn div(&self, o: &Self) -> Self;
    /// ·2^e.
    fn mul_pow2(&self, e: i32) -> Self;
    /// Principal square root.
    fn sqrt(&self) -> Self;
    /// Principal logarithm.
    fn ln(&self) -> Self;
    /// Exponential.
    fn exp(&self) -> Self;
    /// Sine.
    fn sin(&self) -> Self;
    /// Cosine.
    fn cos(&self) -> Self;
    /// Sine and cosine together.
    fn sin_cos(&self) -> (Self, Self);
    /// The k-th power.
    fn pow_u(&self, k: u32) -> Self;
    /// Principal arctangent.
    fn atan(&self) -> Self;
    /// The real parts covered, centre ∓ radius, in f64: to steer a choice between formulas that
    /// agree on the real line, never to compute with (a wrong choice only fails an evaluation).
    fn re_range(&self) -> (f64, f64);
    /// Whether the radius is finite (an infinite one is the whole line or plane).
    fn is_finite(&self) -> bool;
}

macro_rules! enclosure_by_inherent {
    ($t:ty, $constant:expr, $center:expr) => {
        impl Enclosure for $t {
            fn constant(b: &Ball) -> Self {
                $constant(b)
            }
            fn add(&self, o: &Self) -> Self {
                <$t>::add(self, o)
            }
            fn sub(&self, o: &Self) -> Self {
                <$t>::sub(self, o)
            }
            fn mul(&self, o: &Self) -> Self {
                <$t>::mul(self, o)
            }
            fn div(&self, o: &Self) -> Self {
                <$t>::div(self, o)
            }
            fn mul_pow2(&self, e: i32) -> Self {
                <$t>::mul_pow2(self, e)
            }
            fn sqrt(&self) -> Self {
                <$t>::sqrt(self)
            }
            fn ln(&self) -> Self {
                <$t>::ln(self)
            }
            fn exp(&self) -> Self {
                <$t>::exp(self)
            }
            fn sin(&self) -> Self {
                <$t>::sin(self)
            }
            fn cos(&self) -> Self {
                <$t>::cos(self)
            }
            fn sin_cos(&self) -> (Self, Self) {
                <$t>::sin_cos(self)
            }
            fn pow_u(&self, k: u32) -> Self {
                <$t>::pow_u(self, k)
            }
            fn atan(&self) -> Self {
                <$t>::atan(self)
            }
            fn re_range(&self) -> (f64, f64) {
                let (c, r): (f64, f64) = $center(self);
                (c - r, c + r)
            }
            fn is_finite(&self) -> bool {
                <$t>::is_finite(self)
            }
        }
    };
}

enclosure_by_inherent!(Ball, |b: &Ball| b.clone(), |b: &Ball| (
    b.mid_ref().to_f64(),
    b.rad().to_float().to_f64()
));
enclosure_by_inherent!(CBall, CBall::from_ball, |z: &CBall| (
    z.mid.real().to_f64(),
    z.rad.to_float().to_f64()
));
