//! A fast, one-sided force-closure test: a certificate that the origin lies outside the
//! convex hull of the primitive wrenches, found by a few Frank–Wolfe steps towards the hull
//! point nearest the origin (Gilbert's distance algorithm, the distance-to-origin test the
//! issue suggests).
//!
//! The test only ever answers "certainly not force closure" or "don't know": it rejects when
//! it holds a direction `u` with `u · w < -margin` for every wrench `w`, so the whole hull
//! lies in an open half-space away from the origin and the full computation
//! ([`super::wrench_hull`]) must give a negative offset too. It never claims force closure.

use super::wrench_hull::{Wrench, dot, tolerance};

/// Frank–Wolfe iterations before giving up and leaving the answer to the hull. Few: most
/// certificates come early, and since the hull search stops early on open sets too
/// (`origin_depth`), more iterations cost more on force-closure sets than they save.
const ITERATIONS: usize = 8;

/// True when the origin is certainly not strictly inside the hull of `wrenches`.
pub fn certainly_not_force_closure(wrenches: &[Wrench]) -> bool {
    if wrenches.is_empty() {
        return true;
    }
    // The margin is far above the hull's own tolerance, so that a rejection here is also a
    // clear "outside" for the full computation, never a borderline disagreement.
    let margin = 1e3 * tolerance(wrenches);
    // Start at the wrench nearest the origin.
    let mut x = *wrenches
        .iter()
        .min_by(|a, b| dot(a, a).total_cmp(&dot(b, b)))
        .unwrap_or(&wrenches[0]);
    for _ in 0..ITERATIONS {
        let norm = dot(&x, &x).sqrt();
        if norm <= margin {
            return false; // the origin is (nearly) in the hull: no certificate
        }
        // Support point in direction -x.
        let (s, sx) =
            wrenches
                .iter()
                .map(|w| (w, dot(w, &x)))
                .fold(
                    (&wrenches[0], f64::INFINITY),
                    |b, c| if c.1 < b.1 { c } else { b },
                );
        // Every w has w · x ≥ s · x: when that is positive the half-space {w · x > 0}
        // holds the whole hull, and -x/|x| is the certificate.
        if sx > margin * norm {
            return true;
        }
        // Line search from x towards s on the segment, minimising |x|².
        let d: Wrench = std::array::from_fn(|i| s[i] - x[i]);
        let dd = dot(&d, &d);
        if dd <= 0.0 {
            return false;
        }
        let lambda = (-dot(&x, &d) / dd).clamp(0.0, 1.0);
        if lambda == 0.0 {
            return false; // converged without a certificate
        }
        x.iter_mut().zip(&d).for_each(|(xi, di)| *xi += lambda * di);
    }
    false
}
