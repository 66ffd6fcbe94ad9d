//! The χ coefficients of Novotni & Klein (eq. (8) with (4)–(6)): each Zernike polynomial
//! Z_nlm(x) = R_nl(r) Y_lm(θ, φ) written as a polynomial Σ χ^{rst}_{nlm} x^r y^s z^t, so that a
//! Zernike moment is a linear combination of geometric moments (eq. (10)):
//! Ω_nlm = 3/(4π) Σ conj(χ^{rst}_{nlm}) M_rst.
//!
//! The normalisation is Novotni & Klein's, the one the reference implementation used: harmonic
//! polynomials with c_lm = √((2l+1)(l+m)!(l−m)!) / l! (so that ∫_{S²} |Y_lm|² = 4π) and radial
//! coefficients q^ν_kl with √((2l+4k+3)/3), making the Z_nlm orthonormal under
//! 3/(4π) ∫_{ball}. The coefficients depend only on the order: they are computed once per order
//! and shared.

use std::sync::{Arc, Mutex, OnceLock};

use super::Complex;
use crate::geometry::Real;

/// One term χ x^r y^s z^t of a Zernike polynomial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChiTerm {
    /// Exponents (r, s, t) of x, y, z.
    pub exponents: [u8; 3],
    /// χ^{rst}_{nlm}: real or purely imaginary (a power of i times a real).
    pub value: Complex,
}

/// The χ coefficients of every Z_nlm with n ≤ order, l ≡ n (mod 2), 0 ≤ m ≤ l (the m < 0
/// polynomials follow by Z_{nl(−m)} = (−1)^m conj(Z_nlm)).
#[derive(Debug, Clone, PartialEq)]
pub struct ChiCoefficients {
    order: usize,
    /// One list of terms per (n, l, m), in [`nlm_index`] order; like terms merged.
    terms: Vec<Vec<ChiTerm>>,
}

impl ChiCoefficients {
    /// The coefficients to `order` (≤ 25), computed on first use and shared afterwards.
    pub fn for_order(order: usize) -> Arc<Self> {
        static CACHE: OnceLock<Mutex<Vec<Option<Arc<ChiCoefficients>>>>> = OnceLock::new();
        let cache = CACHE.get_or_init(|| Mutex::new(Vec::new()));
        // A poisoned lock only means another thread panicked mid-insert of an Arc: the vector
        // is still well formed.
        let mut cache = cache.lock().unwrap_or_else(|e| e.into_inner());
        if cache.len() <= order {
            cache.resize(order + 1, None);
        }
        cache[order]
            .get_or_insert_with(|| Arc::new(Self::compute(order)))
            .clone()
    }

    /// Computes the coefficients to `order` (Novotni & Klein eq. (8)).
    pub fn compute(order: usize) -> Self {
        let o1 = order + 1;
        let binomial = Binomials::new(2 * order + 2);
        let mut terms = Vec::new();
        // Dense scratch over (r, s, t) to merge like terms.
        let mut scratch = vec![Complex::new(0.0, 0.0); o1 * o1 * o1];
        for n in 0..=order {
            for l in (n % 2..=n).step_by(2) {
                let k = (n - l) / 2;
                for m in 0..=l {
                    scratch.fill(Complex::new(0.0, 0.0));
                    // c_lm / 2^m (eq. (5) and the (x + iy)^m expansion of eq. (6)).
                    let w = harmonic_normalisation(l, m) / 2f64.powi(m as i32);
                    for nu in 0..=k {
                        let w_nu = w * radial_coefficient(&binomial, k, l, nu);
                        // |x|^{2ν} = Σ_α Σ_β C(ν, α) C(ν−α, β) x^{2α} y^{2β} z^{2(ν−α−β)}.
                        for alpha in 0..=nu {
                            for beta in 0..=nu - alpha {
                                let w_ab =
                                    w_nu * binomial.get(nu, alpha) * binomial.get(nu - alpha, beta);
                                // (ix − y)^m = Σ_u C(m, u) (ix)^u (−y)^{m−u}.
                                for u in 0..=m {
                                    let w_u = w_ab * binomial.get(m, u);
                                    // The harmonic polynomial's sum over μ (eq. (6)).
                                    for mu in 0..=(l - m) / 2 {
                                        let w_mu = w_u
                                            * binomial.get(l, mu)
                                            * binomial.get(l - mu, m + mu)
                                            / 4f64.powi(mu as i32);
                                        // (x² + y²)^μ = Σ_v C(μ, v) x^{2v} y^{2(μ−v)}.
                                        for v in 0..=mu {
                                            let sign =
                                                if (m - u + mu) % 2 == 1 { -1.0 } else { 1.0 };
                                            let magnitude = sign * w_mu * binomial.get(mu, v);
                                            let value = match u % 4 {
                                                0 => Complex::new(magnitude, 0.0),
                                                1 => Complex::new(0.0, magnitude),
                                                2 => Complex::new(-magnitude, 0.0),
                                                _ => Complex::new(0.0, -magnitude),
                                            };
                                            let r = 2 * (v + alpha) + u;
                                            let s = 2 * (mu - v + beta) + m - u;
                                            let t = 2 * (nu - alpha - beta) + (l - m - 2 * mu);
                                            scratch[(r * o1 + s) * o1 + t] += value;
                                        }
                                    }
                                }
                            }
                        }
                    }
                    let mut list = Vec::new();
                    for (index, value) in scratch.iter().enumerate() {
                        if value.re != 0.0 || value.im != 0.0 {
                            let (r, s, t) = (index / (o1 * o1), index / o1 % o1, index % o1);
                            list.push(ChiTerm {
                                exponents: [r as u8, s as u8, t as u8],
                                value: *value,
                            });
                        }
                    }
                    terms.push(list);
                }
            }
        }
        Self { order, terms }
    }

    /// The largest n.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The terms of Z_nlm, 0 ≤ m ≤ l ≤ n ≤ order, n − l even.
    pub fn terms(&self, n: usize, l: usize, m: usize) -> &[ChiTerm] {
        &self.terms[nlm_index(n, l, m)]
    }

    /// The term lists in [`nlm_index`] order.
    pub(crate) fn all_terms(&self) -> &[Vec<ChiTerm>] {
        &self.terms
    }
}

/// The position of (n, l, m), m ≥ 0, in the order n, then l = n mod 2, n mod 2 + 2, ..., then m.
pub(crate) fn nlm_index(n: usize, l: usize, m: usize) -> usize {
    // Entries before order n: Σ_{n'<n} Σ_{l'} (l'+1); before l within n: Σ_{l'<l} (l'+1).
    let before_n: usize = (0..n)
        .map(|n2| (n2 % 2..=n2).step_by(2).map(|l2| l2 + 1).sum::<usize>())
        .sum();
    let before_l: usize = (n % 2..l).step_by(2).map(|l2| l2 + 1).sum();
    before_n + before_l + m
}

/// c_lm = √((2l+1)(l+m)!(l−m)!) / l! (Novotni & Klein eq. (5)).
fn harmonic_normalisation(l: usize, m: usize) -> Real {
    // (l+m)!(l−m)!/(l!)² = Π_{i=1}^{m} (l+i)/(l−m+i), kept as a ratio to stay in range.
    let ratio: Real = (1..=m)
        .map(|i| (l + i) as Real / (l - m + i) as Real)
        .product();
    ((2 * l + 1) as Real * ratio).sqrt()
}

/// q^ν_kl = (−1)^{k+ν} / 2^{2k} · √((2l+4k+3)/3) · C(2k, k) C(k, ν) C(2(k+l+ν)+1, 2k)
/// / C(k+l+ν, k) (Novotni & Klein eq. (4)), the coefficient of r^{2ν+l} in R_nl, n = 2k + l.
fn radial_coefficient(binomial: &Binomials, k: usize, l: usize, nu: usize) -> Real {
    let sign = if (k + nu) % 2 == 1 { -1.0 } else { 1.0 };
    sign / 4f64.powi(k as i32)
        * (((2 * l + 4 * k + 3) as Real) / 3.0).sqrt()
        * binomial.get(2 * k, k)
        * binomial.get(k, nu)
        * binomial.get(2 * (k + l + nu) + 1, 2 * k)
        / binomial.get(k + l + nu, k)
}

/// Pascal's triangle in f64, exact to C(52, 26) < 2^53.
struct Binomials {
    rows: Vec<Vec<Real>>,
}

impl Binomials {
    fn new(max: usize) -> Self {
        let mut rows: Vec<Vec<Real>> = Vec::with_capacity(max + 1);
        for n in 0..=max {
            let mut row = vec![1.0; n + 1];
            for k in 1..n {
                row[k] = rows[n - 1][k - 1] + rows[n - 1][k];
            }
            rows.push(row);
        }
        Self { rows }
    }

    fn get(&self, n: usize, k: usize) -> Real {
        if k > n { 0.0 } else { self.rows[n][k] }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn z000_is_the_constant_one() {
        let chi = ChiCoefficients::compute(2);
        let terms = chi.terms(0, 0, 0);
        assert_eq!(terms.len(), 1);
        assert_eq!(terms[0].exponents, [0, 0, 0]);
        assert!((terms[0].value - Complex::new(1.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn nlm_indices_run_in_order() {
        let mut expected = 0;
        for n in 0..=12 {
            for l in (n % 2..=n).step_by(2) {
                for m in 0..=l {
                    assert_eq!(nlm_index(n, l, m), expected);
                    expected += 1;
                }
            }
        }
        assert_eq!(ChiCoefficients::compute(12).all_terms().len(), expected);
    }
}
