//! A view's returns binned by direction from its sensor: the nearest range seen along each
//! pixel-sized cone, which tells the space a point lies in as free (seen through), occupied
//! or hidden.

use kiddo::{ImmutableKdTree, SquaredEuclidean};

use crate::geometry::{Point, Real, Vector, perpendicular};

/// What the nearest return of a bin is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinLabel {
    Empty,
    /// The table, another object, background.
    Other,
    /// The target object.
    Object,
}

/// The returns of one view on a square grid of directions (gnomonic coordinates about the
/// direction of the object seen from the sensor, a pinhole camera's own image up to a
/// projective map), each bin holding its nearest range.
#[derive(Debug, Clone)]
pub struct RangeImage {
    pub origin: Point,
    axes: [Vector; 3],
    /// Bin size in gnomonic units (tangent of the angle off the axis).
    pitch: Real,
    corner: [Real; 2],
    width: usize,
    height: usize,
    ranges: Vec<Real>,
    labels: Vec<BinLabel>,
}

/// The image is capped at this many bins; a wider view gets coarser bins.
const MAX_BINS: usize = 4_000_000;
/// At most this many object returns (every n-th) measure the pixel pitch.
const PITCH_SAMPLES: usize = 1500;

impl RangeImage {
    /// The image of `returns` and `object` (the target's returns, usually among `returns`)
    /// seen from `origin`; `None` when no object point lies in front of the sensor.
    pub fn new(origin: Point, returns: &[Point], object: &[Point]) -> Option<Self> {
        let centroid = object.iter().fold(Vector::zeros(), |c, p| {
            c + (p - origin) / object.len() as Real
        });
        let axis = centroid.try_normalize(1e-12)?;
        let e1 = perpendicular(&axis);
        let e2 = axis.cross(&e1);
        let mut image = Self {
            origin,
            axes: [e1, e2, axis],
            pitch: 1.0,
            corner: [0.0; 2],
            width: 0,
            height: 0,
            ranges: Vec::new(),
            labels: Vec::new(),
        };
        let object_coords: Vec<[Real; 2]> =
            object.iter().filter_map(|p| image.gnomonic(p)).collect();
        if object_coords.len() < 2 {
            return None;
        }
        image.pitch = pixel_pitch(&object_coords)?;
        let all: Vec<[Real; 2]> = returns.iter().filter_map(|p| image.gnomonic(p)).collect();
        let (mut lo, mut hi) = ([Real::INFINITY; 2], [Real::NEG_INFINITY; 2]);
        for c in all.iter().chain(&object_coords) {
            for k in 0..2 {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        let bins = |pitch: Real| {
            (
                ((hi[0] - lo[0]) / pitch) as usize + 3,
                ((hi[1] - lo[1]) / pitch) as usize + 3,
            )
        };
        loop {
            let (width, height) = bins(image.pitch);
            if width.saturating_mul(height) <= MAX_BINS {
                (image.width, image.height) = (width, height);
                break;
            }
            image.pitch *= 2.0;
        }
        image.corner = [lo[0] - image.pitch, lo[1] - image.pitch];
        image.ranges = vec![Real::INFINITY; image.width * image.height];
        image.labels = vec![BinLabel::Empty; image.width * image.height];
        for (points, label) in [(returns, BinLabel::Other), (object, BinLabel::Object)] {
            for p in points {
                let Some((bin, range)) = image.bin(p) else {
                    continue;
                };
                // An object return that is also among the returns keeps the bin as the
                // object's: the same range.
                if range < image.ranges[bin]
                    || (label == BinLabel::Object && range <= image.ranges[bin])
                {
                    image.ranges[bin] = range;
                    image.labels[bin] = label;
                }
            }
        }
        Some(image)
    }

    /// Gnomonic coordinates of `p`, `None` behind or beside the sensor.
    fn gnomonic(&self, p: &Point) -> Option<[Real; 2]> {
        let d = p - self.origin;
        let depth = d.dot(&self.axes[2]);
        (depth > 1e-9).then(|| [d.dot(&self.axes[0]) / depth, d.dot(&self.axes[1]) / depth])
    }

    /// The bin index `p` falls in and its range from the sensor.
    fn bin(&self, p: &Point) -> Option<(usize, Real)> {
        let (i, j) = self.cell(p)?;
        Some((j * self.width + i, (p - self.origin).norm()))
    }

    fn cell(&self, p: &Point) -> Option<(usize, usize)> {
        let [a, b] = self.gnomonic(p)?;
        let i = ((a - self.corner[0]) / self.pitch).floor();
        let j = ((b - self.corner[1]) / self.pitch).floor();
        let inside = i >= 0.0 && j >= 0.0 && i < self.width as Real && j < self.height as Real;
        inside.then_some((i as usize, j as usize))
    }

    /// Whether the view saw through `p`: its bin holds a return, and `p` lies nearer the
    /// sensor than every return of the bin and its eight neighbours by more than `margin`
    /// (the neighbours keep depth edges from carving).
    pub fn sees_through(&self, p: &Point, margin: Real) -> bool {
        let Some((i, j)) = self.cell(p) else {
            return false;
        };
        if self.ranges[j * self.width + i].is_infinite() {
            return false;
        }
        let range = (p - self.origin).norm();
        let nearest = self.nearest_around(i, j);
        range < nearest - margin
    }

    fn nearest_around(&self, i: usize, j: usize) -> Real {
        let mut nearest = Real::INFINITY;
        for jj in j.saturating_sub(1)..(j + 2).min(self.height) {
            for ii in i.saturating_sub(1)..(i + 2).min(self.width) {
                nearest = nearest.min(self.ranges[jj * self.width + ii]);
            }
        }
        nearest
    }

    /// Whether `p` lies behind the target object in this view: its bin's nearest return is
    /// the object's and nearer the sensor than `p`.
    pub fn hidden_by_object(&self, p: &Point) -> bool {
        let Some((bin, range)) = self.bin(p) else {
            return false;
        };
        self.labels[bin] == BinLabel::Object && self.ranges[bin] < range
    }

    /// Whether the bin of `p` is the object's and one of its eight neighbours is not: `p`
    /// lies on the object's silhouette in this view.
    pub fn on_silhouette(&self, p: &Point) -> bool {
        let Some((i, j)) = self.cell(p) else {
            return false;
        };
        if self.labels[j * self.width + i] != BinLabel::Object {
            return false;
        }
        let range = self.ranges[j * self.width + i];
        for jj in j.saturating_sub(1)..(j + 2).min(self.height) {
            for ii in i.saturating_sub(1)..(i + 2).min(self.width) {
                let bin = jj * self.width + ii;
                // Beside an empty bin (a missing return) the silhouette is not known; beside
                // something farther it is one.
                if self.labels[bin] == BinLabel::Other && self.ranges[bin] > range {
                    return true;
                }
            }
        }
        false
    }
}

/// The median distance between neighbouring object returns in gnomonic coordinates: the
/// sensor's pixel pitch.
fn pixel_pitch(coords: &[[Real; 2]]) -> Option<Real> {
    let stride = coords.len().div_ceil(PITCH_SAMPLES);
    let tree: ImmutableKdTree<f64, 2> = ImmutableKdTree::new_from_slice(coords).ok()?;
    let two = std::num::NonZero::<usize>::new(2)?;
    let mut nearest: Vec<Real> = coords
        .iter()
        .step_by(stride)
        .filter_map(|c| {
            let found = tree
                .query(c)
                .nearest_n::<SquaredEuclidean<f64>>(two)
                .execute();
            found.get(1).map(|n| n.distance.sqrt())
        })
        .filter(|d| *d > 0.0)
        .collect();
    if nearest.is_empty() {
        return None;
    }
    let middle = nearest.len() / 2;
    let (_, m, _) = nearest.select_nth_unstable_by(middle, Real::total_cmp);
    Some(*m)
}
