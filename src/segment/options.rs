//! Options of the segmentation, with the paper's values as defaults.

use crate::geometry::Real;

/// How [`segment`](super::segment) splits an object.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentOptions {
    /// Objects whose convexity (volume / hull volume) is at least this are simple and left
    /// whole (paper III: 0.85).
    pub complexity_threshold: Real,
    /// Number of cut trials, core-hull scales evenly spread over
    /// `[min_scale, max_scale]` (paper III-3: 10).
    pub scales: usize,
    /// Smallest scale of the core hull (paper III-3: 1).
    pub min_scale: Real,
    /// Largest scale of the core hull (paper III-3: 2).
    pub max_scale: Real,
    /// A part is graspable only when its volume exceeds this fraction of the object's
    /// (paper III-4: 1/100).
    pub min_part_fraction: Real,
    /// A part is graspable only when the [`curvature`](super::curvature) of its own surface
    /// (its faces of the object mesh, not the caps) is at least this; below it the part is
    /// flat (paper III-4: "having some curvature"). Default 0.1.
    pub min_curvature: Real,
}

impl Default for SegmentOptions {
    fn default() -> Self {
        Self {
            complexity_threshold: 0.85,
            scales: 10,
            min_scale: 1.0,
            max_scale: 2.0,
            min_part_fraction: 0.01,
            min_curvature: 0.1,
        }
    }
}

impl SegmentOptions {
    /// The trial scales: `scales` values evenly spread over `[min_scale, max_scale]`, both ends
    /// included (one value, `min_scale`, when `scales` is 1).
    pub fn trial_scales(&self) -> Vec<Real> {
        let n = self.scales.max(1);
        if n == 1 {
            return vec![self.min_scale];
        }
        (0..n)
            .map(|i| {
                self.min_scale + (self.max_scale - self.min_scale) * i as Real / (n - 1) as Real
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_trials_are_ten_scales_from_one_to_two() {
        let scales = SegmentOptions::default().trial_scales();
        assert_eq!(scales.len(), 10);
        assert_eq!(scales[0], 1.0);
        assert!((scales[9] - 2.0).abs() < 1e-15);
        assert!(
            scales
                .windows(2)
                .all(|w| (w[1] - w[0] - 1.0 / 9.0).abs() < 1e-12)
        );
    }
}
