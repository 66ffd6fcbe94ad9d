//! The completion's parameters, each with its default.

use crate::geometry::Real;

/// Parameters of [`complete`](super::complete); `Default` gives the values of `docs/method.md`,
/// section "Completion of the unseen side".
#[derive(Debug, Clone, PartialEq)]
pub struct CompletionOptions {
    /// Neighbours of each point in the local plane fits that measure the noise (default 12).
    pub noise_neighbours: usize,
    /// Neighbours of each point in the plane fit it is projected on, each view on its own
    /// (default 20).
    pub smoothing_neighbours: usize,
    /// A point farther than this many noise deviations plus one spacing from its neighbours'
    /// plane is a flying pixel, dropped (default 4).
    pub outlier_noise: Real,
    /// A point is seen to be free when it lies nearer the sensor than every return around its
    /// pixel by this many noise deviations … (default 3)
    pub free_margin_noise: Real,
    /// … plus this many point spacings (default 1).
    pub free_margin_spacing: Real,
    /// Mirror planes are searched within this angle of the table's principal axes of the
    /// object's points, degrees (default 20).
    pub angle_range_deg: Real,
    /// The coarse search's angle step, degrees (default 10); refined to a quarter of it.
    pub angle_step_deg: Real,
    /// Offsets of the mirror plane tried across the object's extent (default 24); refined.
    pub offsets: usize,
    /// Observed points (a deterministic subset) each hypothesis is scored on (default 300).
    pub score_points: usize,
    /// A mirror plane is consistent when at most this fraction of the mirrored points lands in
    /// space a view saw to be free (default 0.03).
    pub max_violation: Real,
    /// Evidence for a mirror plane: at least this fraction of the mirrored points lands on an
    /// observed point after moving (default 0.08).
    pub min_overlap: Real,
    /// A mirrored point lands on an observed one within this many noise deviations … (default 2)
    pub overlap_noise: Real,
    /// … plus this many spacings (default 1).
    pub overlap_spacing: Real,
    /// Completed points nearer than this many spacings to an observed point are left out: the
    /// surface is measured there (default 1.5).
    pub keep_spacing: Real,
    /// Points lower than this many noise deviations plus `footprint_spacing` spacings above the
    /// table outline the object's footprint, which is filled with points on the table
    /// (default 3) …
    pub footprint_noise: Real,
    /// … (default 2).
    pub footprint_spacing: Real,
    /// Fewer object points than this are no object (default 20).
    pub min_points: usize,
    /// A view's object points beyond this many are cut to a random subset of as many
    /// (default 10,000, the analysis's own limit).
    pub max_view_points: usize,
    /// A horizontal section is round when a circle fits its measured points (before
    /// smoothing) within this many noise deviations RMS (default 1.75) …
    pub round_noise: Real,
    /// … and the mirror plane moves to the round sections' centres by at most this fraction of
    /// the points' depth along its normal (default 0.15).
    pub max_round_shift: Real,
    /// One view's shadow volume ends at the plane perpendicular to the table one spacing
    /// behind the observed point farthest from the viewer (default true); without it, at the
    /// table.
    pub shadow_back_plane: bool,
}

impl Default for CompletionOptions {
    fn default() -> Self {
        Self {
            noise_neighbours: 12,
            smoothing_neighbours: 20,
            outlier_noise: 4.0,
            free_margin_noise: 3.0,
            free_margin_spacing: 1.0,
            angle_range_deg: 20.0,
            angle_step_deg: 10.0,
            offsets: 24,
            score_points: 300,
            max_violation: 0.03,
            min_overlap: 0.08,
            overlap_noise: 2.0,
            overlap_spacing: 1.0,
            keep_spacing: 1.5,
            footprint_noise: 3.0,
            footprint_spacing: 2.0,
            min_points: 20,
            max_view_points: 10_000,
            round_noise: 1.75,
            max_round_shift: 0.15,
            shadow_back_plane: true,
        }
    }
}
