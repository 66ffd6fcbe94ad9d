//! The clusters an occlusion alone keeps apart from the target: a camera looking over a
//! duck's head does not see the back behind it, and the back comes out as a cluster of its
//! own, its footprint beside the body's rather than over it. Two objects that stand apart
//! have table between them, which some camera saw. `docs/method.md`, section "Scenes:
//! support plane, clusters and table-safe grasps", *One object, several clusters*.

use crate::geometry::{Plane, Point, RangeImage, Real, kd_tree, nearest_within};

/// How far a cluster may lie from the target, and how the table between them is probed.
#[derive(Debug, Clone, Copy)]
pub struct OcclusionGap {
    /// The largest gap bridged, metres: the least distance between the two clusters.
    pub max_gap: Real,
    /// Distance between the probes, metres.
    pub step: Real,
    /// How far beyond a probe a view must have seen the table to have seen the probe free,
    /// metres; the probes stand twice as high over the table.
    pub margin: Real,
}

/// Merges into `target` (indices into `points`) every cluster of `others` within
/// `gap.max_gap` of it where no view of `images` saw the table between them: probes every
/// `gap.step` along the segment joining the two clusters' nearest points, dropped to twice
/// `gap.margin` over `table`, none seen free. Repeats until none merges; returns the
/// target's indices and the remaining clusters, in their order. Without images nothing
/// merges: without a viewpoint, nothing was seen free.
pub fn merge_across_occlusions(
    points: &[Point],
    mut target: Vec<usize>,
    mut others: Vec<Vec<usize>>,
    images: &[RangeImage],
    table: &Plane,
    gap: &OcclusionGap,
) -> (Vec<usize>, Vec<Vec<usize>>) {
    if images.is_empty() || gap.step.is_nan() || gap.step <= 0.0 {
        return (target, others);
    }
    let on_table = |p: &Point| *p - table.normal() * (table.signed_distance(p) - 2.0 * gap.margin);
    loop {
        let members: Vec<Point> = target.iter().map(|&i| points[i]).collect();
        let tree = kd_tree(&members);
        let table_hidden = |cluster: &[usize]| {
            let nearest = (cluster.iter())
                .filter_map(|&i| {
                    let q = points[i];
                    nearest_within(&tree, &q, gap.max_gap * gap.max_gap).map(|d2| (d2, q))
                })
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let Some((_, q)) = nearest else {
                return false;
            };
            let (a, b) = (on_table(&nearest_point(&members, &q)), on_table(&q));
            let probes = ((b - a).norm() / gap.step).ceil().max(1.0) as usize;
            (0..=probes).all(|k| {
                let at = a + (b - a) * (k as Real / probes as Real);
                !(images.iter()).any(|image| image.sees_through(&at, gap.margin))
            })
        };
        match others.iter().position(|cluster| table_hidden(cluster)) {
            Some(k) => target.extend(others.remove(k)),
            None => return (target, others),
        }
    }
}

/// The point of `points` nearest `q` (`points` is not empty).
fn nearest_point(points: &[Point], q: &Point) -> Point {
    (points.iter().copied())
        .min_by(|a, b| (a - q).norm_squared().total_cmp(&(b - q).norm_squared()))
        .unwrap_or(*q)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A camera over the origin looking down, the table z = 0 on a 1 mm grid, and what
    /// stands on it on the same grid of rays: each ray's first hit of the boxes given as
    /// (lo, hi) corners, else the table.
    fn view(eye: Point, boxes: &[([Real; 3], [Real; 3])]) -> (Vec<Point>, Vec<usize>) {
        let (mut returns, mut on_box) = (Vec::new(), Vec::new());
        for i in -80..=80 {
            for j in -80..=80 {
                let table = Point::new(i as Real * 0.001, j as Real * 0.001, 0.0);
                let d = (table - eye).normalize();
                let hit = (boxes.iter().enumerate())
                    .filter_map(|(b, (lo, hi))| ray_box(&eye, &d, lo, hi).map(|t| (t, b)))
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                match hit {
                    Some((t, b)) => {
                        returns.push(eye + d * t);
                        on_box.push(b);
                    }
                    None => {
                        returns.push(table);
                        on_box.push(usize::MAX);
                    }
                }
            }
        }
        (returns, on_box)
    }

    fn ray_box(
        o: &Point,
        d: &crate::geometry::Vector,
        lo: &[Real; 3],
        hi: &[Real; 3],
    ) -> Option<Real> {
        let (mut near, mut far) = (0.0, Real::INFINITY);
        for k in 0..3 {
            let (a, b) = ((lo[k] - o[k]) / d[k], (hi[k] - o[k]) / d[k]);
            near = Real::max(near, a.min(b));
            far = Real::min(far, a.max(b));
        }
        (near <= far).then_some(near)
    }

    fn merged(boxes: &[([Real; 3], [Real; 3])], eye: Point) -> usize {
        let (returns, on_box) = view(eye, boxes);
        let cluster =
            |b: usize| -> Vec<usize> { (0..returns.len()).filter(|&i| on_box[i] == b).collect() };
        let object: Vec<Point> = (returns.iter().zip(&on_box))
            .filter(|(_, b)| **b != usize::MAX)
            .map(|(p, _)| *p)
            .collect();
        let image = RangeImage::new(eye, &returns, &object).expect("an image");
        let gap = OcclusionGap {
            max_gap: 0.03,
            step: 0.001,
            margin: 0.003,
        };
        let others = (1..boxes.len()).map(cluster).collect();
        let table = Plane::through(&Point::origin(), &crate::geometry::Vector::z()).unwrap();
        let (target, _) =
            merge_across_occlusions(&returns, cluster(0), others, &[image], &table, &gap);
        target.len() - cluster(0).len()
    }

    #[test]
    fn a_piece_hidden_behind_the_target_joins_it_and_a_box_beside_it_does_not() {
        let eye = Point::new(-0.3, 0.0, 0.3);
        // A tall box and, behind it from the camera, a lower one 15 mm away, the table
        // between them in the tall one's shadow: nothing says they stand apart.
        let tall = ([-0.02, -0.02, 0.0], [0.0, 0.02, 0.06]);
        let behind = ([0.015, -0.02, 0.0], [0.04, 0.02, 0.05]);
        assert!(merged(&[tall, behind], eye) > 0);
        // The same low box beside the tall one, across the camera's line of sight: the
        // table between them was seen.
        let beside = ([-0.02, 0.035, 0.0], [0.0, 0.06, 0.05]);
        assert_eq!(merged(&[tall, beside], eye), 0);
    }
}
