//! The normals a cloud came with, checked against its convex hull before they are trusted.
//!
//! Not in the paper, whose normals came from meshes. Tools differ: PCL's normal estimation
//! turns every normal toward a viewpoint (the sensor, or the frame's origin, which may lie
//! inside the object), and a normal fitted to a point's neighbours has no sign at all. The
//! labelling trusts normals a hundred times over its balls, so inward normals turned the dev
//! objects inside out (mesh confidence 0.005–0.82, refused), and normals of random sign left
//! them refused or wrong (the bunny -21 %, the servo horn +267 %).
//!
//! At a vertex of the hull, the surface's outward normal points out of the hull. There the
//! dev clouds' normals agree with the hull's vertex normals at 98–100 % of the vertices for
//! the full clouds and 83–100 % for the single views (a view's hull closes it across its
//! silhouette), reversed ones at 0–2 %, and ones of random sign at 44–59 %.

use serde::Serialize;

use crate::geometry::{PointCloud, Real, TriMesh};

/// Normals that agree with the hull at at least this fraction of its vertices face outward;
/// at most 1 minus it, inward; in between, they have no consistent sign.
const MIN_AGREEMENT: Real = 0.7;

/// What the analysis made of a cloud's normals.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Normals {
    /// Used as given: they face outward.
    Given,
    /// Given facing inward, and turned.
    Flipped,
    /// None were given, or those given had no consistent sign (or were NaN or zero too
    /// often) and were ignored: the analysis estimated its own.
    Estimated,
}

/// `cloud` with its normals facing outward, judged at the vertices of its convex `hull`
/// (`sources` the cloud's index of each hull vertex): kept, turned, or dropped when they face
/// either way (see the module's notes); and what was done.
pub fn outward_normals(
    cloud: PointCloud,
    hull: &TriMesh,
    sources: &[u32],
) -> (PointCloud, Normals) {
    let Some(normals) = cloud.normals() else {
        return (cloud, Normals::Estimated);
    };
    let hull_normals = hull.vertex_normals();
    let agreeing = (sources.iter().zip(&hull_normals))
        .filter(|&(&i, outward)| normals[i as usize].dot(outward) > 0.0)
        .count();
    let agreement = agreeing as Real / sources.len().max(1) as Real;
    if agreement >= MIN_AGREEMENT {
        (cloud, Normals::Given)
    } else if agreement <= 1.0 - MIN_AGREEMENT {
        (cloud.with_normals_flipped(), Normals::Flipped)
    } else {
        (cloud.without_normals(), Normals::Estimated)
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::geometry::{Point, Vector, convex_hull_with_sources};

    /// 500 points on the unit sphere, each with the normal `normal(i, outward)`.
    fn sphere(normal: impl Fn(usize, Vector) -> Vector) -> PointCloud {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let points: Vec<Point> = (0..500)
            .map(|_| {
                let v = Vector::new(rng.random(), rng.random(), rng.random()).add_scalar(-0.5);
                Point::from(v.normalize())
            })
            .collect();
        let normals = (points.iter().enumerate())
            .map(|(i, p)| normal(i, p.coords))
            .collect();
        PointCloud::new(points, Some(normals)).unwrap()
    }

    fn checked(cloud: PointCloud) -> (PointCloud, Normals) {
        let (hull, sources) = convex_hull_with_sources(cloud.points()).unwrap();
        outward_normals(cloud, &hull, &sources)
    }

    #[test]
    fn outward_normals_are_kept() {
        let cloud = sphere(|_, outward| outward);
        let (checked, what) = checked(cloud.clone());
        assert_eq!(what, Normals::Given);
        assert_eq!(checked, cloud);
    }

    #[test]
    fn inward_normals_are_turned() {
        let (checked, what) = checked(sphere(|_, outward| -outward));
        assert_eq!(what, Normals::Flipped);
        let normals = checked.normals().unwrap();
        assert!((checked.points().iter().zip(normals)).all(|(p, n)| p.coords.dot(n) > 0.99));
    }

    #[test]
    fn normals_of_mixed_signs_are_dropped() {
        let (checked, what) = checked(sphere(|i, outward| outward * [1.0, -1.0][i % 2]));
        assert_eq!(what, Normals::Estimated);
        assert!(checked.normals().is_none());
        assert_eq!(checked.len(), 500);
    }
}
