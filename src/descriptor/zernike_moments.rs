//! 3-D Zernike moments Ω_nlm of a function on the unit ball, from its geometric moments
//! (Novotni & Klein eq. (10)): Ω_nlm = 3/(4π) Σ_{r+s+t≤n} conj(χ^{rst}_{nlm}) M_rst.

use super::chi_coefficients::nlm_index;
use super::{ChiCoefficients, Complex, GeometricMoments};
use crate::geometry::Real;

/// The Zernike moments Ω_nlm for n ≤ order, l = n mod 2, ..., n, and −l ≤ m ≤ l.
#[derive(Debug, Clone, PartialEq)]
pub struct ZernikeMoments {
    order: usize,
    /// Ω_nlm for m ≥ 0, in (n, l, m) order.
    values: Vec<Complex>,
}

impl ZernikeMoments {
    /// The moments to the order of `moments` (Novotni & Klein eq. (10)).
    pub fn from_geometric(moments: &GeometricMoments) -> Self {
        let chi = ChiCoefficients::for_order(moments.order());
        let factor = 3.0 / (4.0 * std::f64::consts::PI);
        let values = chi
            .all_terms()
            .iter()
            .map(|terms| {
                let sum = terms.iter().fold(Complex::new(0.0, 0.0), |sum, term| {
                    let [r, s, t] = term.exponents.map(usize::from);
                    sum + term.value.conj() * moments.get(r, s, t)
                });
                sum * factor
            })
            .collect();
        Self {
            order: moments.order(),
            values,
        }
    }

    /// The largest n.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Ω_nlm, for n ≤ order, n − l even and non-negative, |m| ≤ l; `None` otherwise. For a real
    /// function Ω_{nl(−m)} = (−1)^m conj(Ω_nlm), which is how m < 0 is answered.
    pub fn get(&self, n: usize, l: usize, m: i32) -> Option<Complex> {
        let abs_m = m.unsigned_abs() as usize;
        if n > self.order || l > n || !(n - l).is_multiple_of(2) || abs_m > l {
            return None;
        }
        let value = self.values[nlm_index(n, l, abs_m)];
        Some(if m >= 0 {
            value
        } else if abs_m % 2 == 1 {
            -value.conj()
        } else {
            value.conj()
        })
    }

    /// ‖Ω_nl‖² = Σ_{m=−l}^{l} |Ω_nlm|² = |Ω_nl0|² + 2 Σ_{m>0} |Ω_nlm|² (by the conjugate
    /// symmetry above).
    pub(crate) fn norm_squared(&self, n: usize, l: usize) -> Real {
        let start = nlm_index(n, l, 0);
        let row = &self.values[start..=start + l];
        row[0].norm_sqr() + 2.0 * row[1..].iter().map(|v| v.norm_sqr()).sum::<Real>()
    }
}
