//! Geometric moments M_pqr = ∫ X^p Y^q Z^r of the solid voxels in unit-ball coordinates
//! X = (x − c) / R (Novotni & Klein eq. (9) with their "scaled, pre-integrated" moments):
//! every solid voxel within the ball contributes the exact integral of the monomial over its
//! cube, ∫ X^p dX over [a, b] = (b^{p+1} − a^{p+1}) / (p + 1), so the moments are exact for the
//! 0/1 voxel function, not a midpoint rule.
//!
//! The cube integral factors per axis, so the triple sum is three nested one-axis sums:
//! S_r(i, j) = Σ_k C_r(k), T_qr(i) = Σ_j B_q(j) S_r(i, j), M_pqr = Σ_i A_p(i) T_qr(i), with
//! A, B, C the per-axis integrals: O(N³·order) instead of O(N³·order³).

use rayon::prelude::*;

use super::{UnitBall, VoxelGrid};
use crate::geometry::Real;

/// Geometric moments M_pqr for p + q + r ≤ `order`, of a function on the unit ball.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometricMoments {
    order: usize,
    /// Dense `(order+1)³`, index `(p·(order+1) + q)·(order+1) + r`; entries with
    /// p + q + r > order are 0.
    values: Vec<Real>,
}

impl GeometricMoments {
    /// The moments of `grid`'s solid voxels whose centres lie within `ball` (radius about its
    /// cut-off centre), in the ball's coordinates (centre c → 0, radius → 1), up to total degree
    /// `order`.
    pub fn of(grid: &VoxelGrid, ball: &UnitBall, order: usize) -> Self {
        let n = grid.size();
        let o1 = order + 1;
        let scale = 1.0 / ball.radius;
        // Per-axis cube integrals: axis[d][i·o1 + p] = ∫ X^p over voxel i's extent on axis d.
        let axis: Vec<Vec<Real>> = (0..3)
            .map(|d| {
                let shift = grid.center()[d] - ball.center[d];
                let mut table = vec![0.0; n * o1];
                for i in 0..n {
                    let mid = (grid.offset(i) + shift) * scale;
                    let half = 0.5 * grid.pitch() * scale;
                    monomial_integrals(mid - half, mid + half, &mut table[i * o1..(i + 1) * o1]);
                }
                table
            })
            .collect();
        // Voxel-centre coordinates about the cut-off centre in ball units, for the "beyond the
        // ball counts 0" test.
        let centres: Vec<Vec<Real>> = (0..3)
            .map(|d| {
                (0..n)
                    .map(|i| (grid.offset(i) + grid.center()[d] - ball.cutoff_center[d]) * scale)
                    .collect()
            })
            .collect();

        let values = (0..n)
            .into_par_iter()
            .map(|i| {
                // T_qr(i) for this slab, then its contribution A_p(i) T_qr(i) to every M_pqr.
                let mut t = vec![0.0; o1 * o1];
                let mut s = vec![0.0; o1];
                for j in 0..n {
                    s.fill(0.0);
                    let rho2 = centres[0][i].powi(2) + centres[1][j].powi(2);
                    let mut any = false;
                    for (k, _) in grid.column(i, j).iter().enumerate().filter(|(_, s)| **s) {
                        if rho2 + centres[2][k].powi(2) > 1.0 {
                            continue;
                        }
                        any = true;
                        for (sr, cr) in s.iter_mut().zip(&axis[2][k * o1..(k + 1) * o1]) {
                            *sr += cr;
                        }
                    }
                    if !any {
                        continue;
                    }
                    let b = &axis[1][j * o1..(j + 1) * o1];
                    for q in 0..o1 {
                        for r in 0..o1 - q {
                            t[q * o1 + r] += b[q] * s[r];
                        }
                    }
                }
                let a = &axis[0][i * o1..(i + 1) * o1];
                let mut m = vec![0.0; o1 * o1 * o1];
                for p in 0..o1 {
                    for q in 0..o1 - p {
                        for r in 0..o1 - p - q {
                            m[(p * o1 + q) * o1 + r] = a[p] * t[q * o1 + r];
                        }
                    }
                }
                m
            })
            .reduce(
                || vec![0.0; o1 * o1 * o1],
                |mut x, y| {
                    x.iter_mut().zip(&y).for_each(|(x, y)| *x += y);
                    x
                },
            );
        Self { order, values }
    }

    /// Moments from a function `f(p, q, r)`, for p + q + r ≤ `order` (an analytic solid, for
    /// tests and checks).
    pub fn from_fn(order: usize, f: impl Fn(usize, usize, usize) -> Real) -> Self {
        let o1 = order + 1;
        let mut values = vec![0.0; o1 * o1 * o1];
        for p in 0..o1 {
            for q in 0..o1 - p {
                for r in 0..o1 - p - q {
                    values[(p * o1 + q) * o1 + r] = f(p, q, r);
                }
            }
        }
        Self { order, values }
    }

    /// The largest total degree p + q + r held.
    pub fn order(&self) -> usize {
        self.order
    }

    /// M_pqr (0 when p + q + r exceeds the order).
    pub fn get(&self, p: usize, q: usize, r: usize) -> Real {
        let o1 = self.order + 1;
        if p + q + r > self.order {
            return 0.0;
        }
        self.values[(p * o1 + q) * o1 + r]
    }
}

/// `out[p] = ∫_a^b X^p dX` for p = 0..out.len(), as (b − a)/(p + 1) · Σ_j a^j b^{p−j}: the
/// same value as (b^{p+1} − a^{p+1})/(p + 1) without its cancellation for thin intervals far
/// from 0.
fn monomial_integrals(a: Real, b: Real, out: &mut [Real]) {
    // sum_p = Σ_{j=0}^{p} a^j b^{p−j} obeys sum_p = b·sum_{p−1} + a^p.
    let mut sum = 1.0;
    let mut a_pow = 1.0;
    for (p, value) in out.iter_mut().enumerate() {
        if p > 0 {
            a_pow *= a;
            sum = b * sum + a_pow;
        }
        *value = (b - a) * sum / (p + 1) as Real;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monomial_integrals_match_the_closed_form() {
        let mut out = [0.0; 13];
        monomial_integrals(-0.3, 0.7, &mut out);
        for (p, value) in out.iter().enumerate() {
            let e = (p + 1) as i32;
            let want = (0.7f64.powi(e) - (-0.3f64).powi(e)) / e as Real;
            assert!((value - want).abs() < 1e-15, "p = {p}: {value} vs {want}");
        }
    }
}
