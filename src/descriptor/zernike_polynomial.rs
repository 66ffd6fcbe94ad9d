//! Direct evaluation of the Zernike polynomials Z_nlm(x) = R_nl(r) Y_lm(θ, φ) in Novotni &
//! Klein's normalisation, by a route independent of the χ coefficients: the radial part from
//! its Jacobi form and the harmonic part from the associated-Legendre recurrences. It exists to
//! check the fast route (moments through χ and geometric moments) and to document the
//! convention.
//!
//! With the standard orthonormal spherical harmonics Y^std_lm (Condon–Shortley phase),
//! Novotni & Klein's harmonic polynomials are e_lm = (−i)^m √(4π) r^l Y^std_lm, and their radial
//! polynomials are R_nl(r) = √((2n+3)/3) r^l P_k^{(0, l+½)}(2r² − 1), k = (n − l)/2: the unique
//! polynomials in r² (times r^l) with positive leading coefficient and ∫₀¹ R_nl² r² dr = 1/3, so
//! that 3/(4π) ∫_{ball} |Z_nlm|² = 1.

use super::Complex;
use crate::geometry::{Real, Vector};

/// Z_nlm at `x` (any point; the polynomial extends beyond the unit ball), for n − l even and
/// non-negative and |m| ≤ l; `None` otherwise. Z_{nl(−m)} = (−1)^m conj(Z_nlm).
pub fn zernike_polynomial(n: usize, l: usize, m: i32, x: &Vector) -> Option<Complex> {
    let abs_m = m.unsigned_abs() as usize;
    if l > n || !(n - l).is_multiple_of(2) || abs_m > l {
        return None;
    }
    let k = (n - l) / 2;
    let r2 = x.norm_squared();
    let radial =
        ((2 * n + 3) as Real / 3.0).sqrt() * jacobi(k, 0.0, l as Real + 0.5, 2.0 * r2 - 1.0);
    // √(4π) Y^std_lm r^l = √((2l+1)(l−m)!/(l+m)!) · r^l P_l^m(cos θ) e^{imφ}.
    // (l−m)!/(l+m)! = 1 / Π_{i=1}^{2m} (l − m + i).
    let ratio: Real = (1..=2 * abs_m)
        .map(|i| (l - abs_m + i) as Real)
        .product::<Real>()
        .recip();
    let harmonic = solid_legendre(l, abs_m, x) * ((2 * l + 1) as Real * ratio).sqrt();
    // (−i)^m.
    let phase = match abs_m % 4 {
        0 => Complex::new(1.0, 0.0),
        1 => Complex::new(0.0, -1.0),
        2 => Complex::new(-1.0, 0.0),
        _ => Complex::new(0.0, 1.0),
    };
    let z = phase * harmonic * radial;
    Some(if m >= 0 {
        z
    } else if abs_m % 2 == 1 {
        -z.conj()
    } else {
        z.conj()
    })
}

/// The Jacobi polynomial P_k^{(α, β)}(t) by its three-term recurrence.
fn jacobi(k: usize, alpha: Real, beta: Real, t: Real) -> Real {
    let mut previous = 1.0;
    if k == 0 {
        return previous;
    }
    let mut current = (alpha + 1.0) + (alpha + beta + 2.0) * (t - 1.0) / 2.0;
    for j in 2..=k {
        let j = j as Real;
        let s = 2.0 * j + alpha + beta;
        let a = 2.0 * j * (j + alpha + beta) * (s - 2.0);
        let b = (s - 1.0) * (s * (s - 2.0) * t + alpha * alpha - beta * beta);
        let c = 2.0 * (j + alpha - 1.0) * (j + beta - 1.0) * s;
        let next = (b * current - c * previous) / a;
        previous = current;
        current = next;
    }
    current
}

/// r^l P_l^m(cos θ) e^{imφ} at `x`, m ≥ 0, Condon–Shortley phase, as a polynomial in x, y, z:
/// r^m P_m^m e^{imφ} = (−1)^m (2m−1)!! (x + iy)^m, then
/// (l − m) r^l P_l^m = (2l − 1) z r^{l−1} P_{l−1}^m − (l + m − 1) r² r^{l−2} P_{l−2}^m.
fn solid_legendre(l: usize, m: usize, x: &Vector) -> Complex {
    let xy = Complex::new(x.x, x.y);
    let double_factorial: Real = (1..=m).map(|i| (2 * i - 1) as Real).product();
    let sign = if m % 2 == 1 { -1.0 } else { 1.0 };
    let mut previous = Complex::new(0.0, 0.0);
    let mut current = xy.powu(m as u32) * (sign * double_factorial);
    let r2 = x.norm_squared();
    for degree in m + 1..=l {
        let d = degree as Real;
        let next = (current * ((2.0 * d - 1.0) * x.z) - previous * ((d + m as Real - 1.0) * r2))
            / (d - m as Real);
        previous = current;
        current = next;
    }
    current
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::descriptor::ChiCoefficients;

    #[test]
    fn the_direct_polynomials_equal_the_chi_expansion() {
        let chi = ChiCoefficients::compute(8);
        let points = [
            Vector::new(0.3, -0.2, 0.5),
            Vector::new(-0.7, 0.1, -0.4),
            Vector::new(0.05, 0.9, 0.2),
        ];
        for x in &points {
            for n in 0..=8 {
                for l in (n % 2..=n).step_by(2) {
                    for m in 0..=l {
                        let expansion =
                            chi.terms(n, l, m)
                                .iter()
                                .fold(Complex::new(0.0, 0.0), |s, t| {
                                    let [r, p, q] = t.exponents.map(i32::from);
                                    s + t.value * (x.x.powi(r) * x.y.powi(p) * x.z.powi(q))
                                });
                        let direct = zernike_polynomial(n, l, m as i32, x).unwrap_or_default();
                        assert!(
                            (direct - expansion).norm() < 1e-11,
                            "Z_{n}{l}{m}({x:?}): {direct} vs {expansion}"
                        );
                    }
                }
            }
        }
    }
}
