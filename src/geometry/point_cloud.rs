//! A validated point cloud: finite, non-empty, optionally with one unit normal per point.

use super::{Point, Real, Vector};

/// Why a set of raw points is not a usable [`PointCloud`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CloudError {
    /// No points at all, or none left after dropping non-finite ones.
    #[error("the cloud is empty ({dropped} non-finite points dropped)")]
    Empty { dropped: usize },
    /// `normals` was given but does not have one entry per point.
    #[error("{normals} normals given for {points} points")]
    NormalCountMismatch { points: usize, normals: usize },
}

/// The largest fraction of a cloud's finite points whose unusable normals drop them rather than
/// all the normals (see [`PointCloud::new`]).
pub const MAX_UNUSABLE_NORMALS: Real = 0.1;

/// What to tell the user of a cloud whose normals were discarded (see
/// [`PointCloud::discarded_normals`]).
pub const DISCARDED_NORMALS: &str = "the normals are ignored: over 10 % of them are NaN or zero";

/// A cloud of finite points in metres, in the sensor's (or world) frame.
///
/// Built once at the edge by [`PointCloud::new`]; inner stages can rely on every coordinate
/// being finite, the cloud being non-empty, and `normals` (when present) being finite unit
/// vectors, one per point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointCloud {
    points: Vec<Point>,
    normals: Option<Vec<Vector>>,
    /// How many raw points were dropped because a coordinate was NaN or infinite.
    dropped_non_finite: usize,
    /// Whether the input had normals, discarded for too many unusable ones.
    discarded_normals: bool,
}

impl PointCloud {
    /// Validates raw points (and optional normals, one per point).
    ///
    /// Points with a non-finite coordinate are dropped and counted (organised clouds from
    /// depth cameras mark missing returns with NaN). A normal that is non-finite or of zero
    /// length marks a point its estimator could not fit (PCL's normal estimation gives NaN
    /// where a point has too few neighbours): while such points are at most
    /// `MAX_UNUSABLE_NORMALS` (10 %) of the finite ones they are dropped too, and counted with
    /// them, and the others keep their normals; beyond that the normals are discarded and
    /// every finite point kept, as a partial set of normals is of no use to later stages.
    pub fn new(
        raw_points: Vec<Point>,
        raw_normals: Option<Vec<Vector>>,
    ) -> Result<Self, CloudError> {
        if let Some(normals) = &raw_normals
            && normals.len() != raw_points.len()
        {
            return Err(CloudError::NormalCountMismatch {
                points: raw_points.len(),
                normals: normals.len(),
            });
        }
        let finite = |p: &Point| p.iter().all(|c| c.is_finite());
        let unit = |n: &Vector| {
            let length = n.norm();
            (length.is_finite() && length > 1e-12).then(|| n / length)
        };
        let raw_len = raw_points.len();
        let finite_len = raw_points.iter().filter(|p| finite(p)).count();
        let given_normals = raw_normals.is_some();
        let raw_normals = raw_normals.filter(|normals| {
            let unusable = (raw_points.iter().zip(normals))
                .filter(|(p, n)| finite(p) && unit(n).is_none())
                .count();
            unusable as Real <= MAX_UNUSABLE_NORMALS * finite_len as Real
        });
        let mut points = Vec::with_capacity(finite_len);
        let mut normals = raw_normals.as_ref().map(|_| Vec::with_capacity(finite_len));
        for (i, p) in raw_points.into_iter().enumerate() {
            if !finite(&p) {
                continue;
            }
            match (normals.as_mut(), raw_normals.as_ref()) {
                (Some(kept), Some(raw)) => {
                    if let Some(n) = unit(&raw[i]) {
                        points.push(p);
                        kept.push(n);
                    }
                }
                _ => points.push(p),
            }
        }
        let dropped_non_finite = raw_len - points.len();
        if points.is_empty() {
            return Err(CloudError::Empty {
                dropped: dropped_non_finite,
            });
        }
        Ok(Self {
            discarded_normals: given_normals && normals.is_none(),
            points,
            normals,
            dropped_non_finite,
        })
    }

    /// The points, metres.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Outward unit normals, one per point, when the input had them.
    pub fn normals(&self) -> Option<&[Vector]> {
        self.normals.as_deref()
    }

    /// Number of points (never zero).
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Always false: a `PointCloud` is never empty. Present for clippy's `len_without_is_empty`.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// How many input points were dropped for a non-finite coordinate (or, in a cloud with
    /// normals, an unusable normal).
    pub fn dropped_non_finite(&self) -> usize {
        self.dropped_non_finite
    }

    /// Whether the input gave normals that were discarded, more than `MAX_UNUSABLE_NORMALS`
    /// (10 %) of them NaN or zero.
    pub fn discarded_normals(&self) -> bool {
        self.discarded_normals
    }

    /// A cloud of the points (and normals) at `indices`, in that order.
    ///
    /// # Panics
    /// When `indices` is empty or an index is out of range: callers select from `0..len()`.
    pub fn select(&self, indices: &[usize]) -> Self {
        assert!(!indices.is_empty(), "select needs at least one index");
        Self {
            points: indices.iter().map(|&i| self.points[i]).collect(),
            normals: self
                .normals
                .as_ref()
                .map(|n| indices.iter().map(|&i| n[i]).collect()),
            dropped_non_finite: self.dropped_non_finite,
            discarded_normals: self.discarded_normals,
        }
    }

    /// The same cloud with every normal turned around.
    pub fn with_normals_flipped(mut self) -> Self {
        for n in self.normals.iter_mut().flatten() {
            *n = -*n;
        }
        self
    }

    /// The same cloud without its normals.
    pub fn without_normals(mut self) -> Self {
        self.normals = None;
        self
    }

    /// The diagonal of the axis-aligned bounding box, metres.
    pub fn bounding_box_diagonal(&self) -> Real {
        let (lo, hi) = bounding_box(&self.points);
        (hi - lo).norm()
    }
}

/// The axis-aligned bounding box of a non-empty slice of points: (min, max).
pub fn bounding_box(points: &[Point]) -> (Point, Point) {
    let mut lo = points[0];
    let mut hi = points[0];
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_points_are_dropped_and_counted() {
        let raw = vec![
            Point::new(0.0, 0.0, 0.0),
            Point::new(Real::NAN, 0.0, 0.0),
            Point::new(1.0, Real::INFINITY, 0.0),
            Point::new(1.0, 1.0, 1.0),
        ];
        let cloud = PointCloud::new(raw, None).unwrap();
        assert_eq!(cloud.len(), 2);
        assert_eq!(cloud.dropped_non_finite(), 2);
    }

    #[test]
    fn an_all_nan_cloud_is_empty() {
        let raw = vec![Point::new(Real::NAN, 0.0, 0.0); 3];
        assert_eq!(
            PointCloud::new(raw, None),
            Err(CloudError::Empty { dropped: 3 })
        );
    }

    #[test]
    fn a_few_unusable_normals_drop_their_points_and_many_drop_the_normals() {
        let points: Vec<Point> = (0..20).map(|i| Point::new(i as Real, 0.0, 0.0)).collect();
        let up = Vector::new(0.0, 0.0, 1.0);
        let mut normals = vec![up; 20];
        normals[3] = Vector::new(Real::NAN, Real::NAN, Real::NAN);
        normals[7] = Vector::zeros();
        let few = PointCloud::new(points.clone(), Some(normals.clone())).unwrap();
        assert_eq!((few.len(), few.dropped_non_finite()), (18, 2));
        assert_eq!(few.normals().unwrap(), &[up; 18][..]);
        assert!(!few.points().contains(&points[3]) && !few.points().contains(&points[7]));
        normals[11] = Vector::zeros();
        let many = PointCloud::new(points, Some(normals)).unwrap();
        assert_eq!((many.len(), many.dropped_non_finite()), (20, 0));
        assert!(many.normals().is_none() && many.discarded_normals());
        assert!(!few.discarded_normals());
    }

    #[test]
    fn normals_follow_their_points_and_are_normalised() {
        let raw = vec![Point::new(Real::NAN, 0.0, 0.0), Point::new(1.0, 0.0, 0.0)];
        let normals = vec![Vector::new(1.0, 0.0, 0.0), Vector::new(0.0, 0.0, 2.0)];
        let cloud = PointCloud::new(raw, Some(normals)).unwrap();
        assert_eq!(cloud.normals().unwrap(), &[Vector::new(0.0, 0.0, 1.0)]);
    }
}
