//! The convex hull of a cloud with outward normals, widened by the samples' tangent planes
//! (paper II-D's hull, corrected for the sampling).
//!
//! The hull of surface samples lies inside the object's true hull: its facets cut off every
//! corner, edge and curved cap between the samples, by 2–4 % of the volume at 2,000 samples on
//! the dev set's shapes made of convex pieces. The normals carry what the samples miss. The
//! true hull's vertices are points of the surface, and where the surface is locally convex
//! the tangent planes `n · (x − p) ≤ 0` of the samples near a point bound the solid there:
//! the points where they meet lie on the surface where flat faces meet (exactly the corner or
//! the edge, as on the dev meshes, whose normals are piecewise constant), or just outside it on
//! a smooth cap (the circumscribed polytope, whose excess in 2-D is about half the inscribed
//! polygon's deficit). Those meeting points are added to the plain hull: the result is the
//! hull of the samples and of the added points, so it always contains the plain hull.
//!
//! **Why local support.** A plane that supports the whole cloud is only found on the faces of
//! the true hull. But where the true hull touches the surface at a single vertex or along an
//! edge (the tips and ridges of shapes made of convex pieces, a bunny's ear, which carry most
//! of the missing volume: only 89 of the bunny's 202 hull vertices have a tangent plane that
//! supports every sample), the faces around are not on the hull, their planes cut other parts
//! of the object, yet near that vertex they bound the solid and meet at it. So a plane counts
//! where no sample near the point in question is in front of it; planes that support every
//! sample bound the solid everywhere.
//!
//! At each vertex `v` of the plain hull (a sample), with its
//! [`NormalHullOptions::check_neighbours`] nearest samples:
//! - **Meeting points**, on `v`'s own plane, with the distinct planes of the
//!   [`NormalHullOptions::neighbours`] nearest samples (the samples of one face repeat a
//!   plane): the point where `v`'s plane meets two others (a corner), when each normal is at
//!   least [`NormalHullOptions::min_normal_angle`] from the plane of the other two, and the
//!   point nearest the two samples' midpoint of the line where it meets one other (an edge, or
//!   a cylinder's side, where three planes meet in no point).
//! - **Checks.** A point `q` is kept only when
//!   - it is within [`NormalHullOptions::max_reach`] local spacings of each sample whose plane
//!     it is on, and in front of a facet of the plain hull at `v`;
//!   - it is behind every plane of the neighbourhood that bounds the solid at `q` (no sample
//!     of the neighbourhood within the reach of `q` is in front of it) and behind the planes
//!     of `v`'s neighbours on the hull that support every sample (found by a walk up the
//!     hull's vertex graph: a linear function's local maximum on a convex polytope is its
//!     maximum; on a ruled surface, a cylinder's side, they are nearer in angle than the
//!     nearest samples): a vertex of the local intersection, not a meeting point that another
//!     plane cuts away;
//!   - the planes it is on bound the solid at `q` too, or at least
//!     [`NormalHullOptions::concurrent_planes`] distinct planes of the neighbourhood pass
//!     through it: planes in general position meet three at a time, so such a point is a
//!     vertex of a polyhedral surface, on the solid whatever the shape around it (a cupped ear
//!     tip, whose faces' planes have the cup in front of them).
//!
//! So the facets that bridge a concavity (a mug's opening, the gap between a bunny's ears, two
//! parts far apart), which the true hull keeps flat, are never pushed out: a point is only
//! added within a bounded distance of the samples whose planes meet there, where the planes
//! of the samples around bound the solid, and in front of the plain hull.
//!
//! The local spacing at `v` is the mean distance to its
//! [`NormalHullOptions::spacing_neighbours`] nearest samples (about `1/√ρ` for `ρ` samples per
//! m²). A point `x` is in front of the plane of sample `p` when `n · (x − p)` exceeds
//! [`NormalHullOptions::support_tolerance`] spacings plus
//! [`NormalHullOptions::normal_tolerance`] times `|x − p|`: the rounding of the coordinates and
//! of the normals. Every length is relative to the spacing, so the result does not depend on
//! the cloud's scale or density.
//!
//! Cost: one kd-tree over the samples, then per hull vertex one nearest-neighbour query and
//! O(neighbours² × check neighbours) arithmetic, then the hull of the plain hull's vertices
//! and the added points; nothing is quadratic in the cloud.

use std::collections::HashSet;
use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;

use super::{Point, PointCloud, Real, TriMesh, Vector, bounding_box, convex_hull, kd_tree};

/// Parameters of the normal-aided hull.
#[derive(Debug, Clone, PartialEq)]
pub struct NormalHullOptions {
    /// Samples nearest a hull vertex, itself included, whose tangent planes are met there
    /// (default 8: enough to hold the faces of a corner near it; on the dev set more find the
    /// same corners and add to the excess on smooth caps).
    pub neighbours: usize,
    /// Samples nearest a hull vertex whose tangent planes a point found there must be behind
    /// (default 16, at most 64: they reach about as far as the points found).
    pub check_neighbours: usize,
    /// The nearest samples (the vertex's own excluded) whose mean distance is the local
    /// spacing (default 6).
    pub spacing_neighbours: usize,
    /// A point is in front of a tangent plane beyond this many local spacings (default 0.01:
    /// above the 10 µm rounding of the dev clouds' coordinates at their spacings of 2–6 mm)…
    pub support_tolerance: Real,
    /// …plus this many times its distance from the plane's sample (default 0.001: ten times
    /// the rounding of 4-decimal normals).
    pub normal_tolerance: Real,
    /// Normals closer than this angle, radians, give one plane, and planes meet in a point
    /// only when each normal is this far from the plane of the other two (default 0.01: a
    /// hundred times the rounding of 4-decimal normals).
    pub min_normal_angle: Real,
    /// A point is found only within this many local spacings of the samples whose planes
    /// meet there, and a plane bounds the solid at a point when no sample this near the point
    /// is in front of it (default 2.5: a vertex of the true hull that the samples miss is
    /// within about two spacings of them).
    pub max_reach: Real,
    /// Where at least this many distinct planes meet, the point is a vertex of the surface
    /// (default 5: planes in general position meet three at a time; four would do for exact
    /// planes, five keeps out the near-coincidences of a finely tessellated smooth surface).
    pub concurrent_planes: usize,
}

impl Default for NormalHullOptions {
    fn default() -> Self {
        Self {
            neighbours: 8,
            check_neighbours: 16,
            spacing_neighbours: 6,
            support_tolerance: 0.01,
            normal_tolerance: 0.001,
            min_normal_angle: 0.01,
            max_reach: 2.5,
            concurrent_planes: 5,
        }
    }
}

/// The hull of `cloud`'s points widened by their tangent planes; `hull` and `sources` (the
/// sample at each hull vertex) are `convex_hull_with_sources(cloud.points())`, which the
/// caller has already. Without normals, or when no tangent plane adds anything, the result is
/// `hull` itself.
pub fn normal_hull(
    cloud: &PointCloud,
    hull: &TriMesh,
    sources: &[u32],
    options: &NormalHullOptions,
) -> TriMesh {
    let Some(normals) = cloud.normals() else {
        return hull.clone();
    };
    if hull.vertices.is_empty() {
        return hull.clone();
    }
    // The checks keep one bit per sample of a neighbourhood in a u64.
    let wanted = options
        .neighbours
        .max(options.check_neighbours)
        .clamp(2, 64);
    let Some(k) = NonZero::new(wanted.min(cloud.len())) else {
        return hull.clone();
    };
    let samples = Samples {
        points: cloud.points(),
        normals,
        options,
    };
    let star = Star::of(hull);
    let tree = kd_tree(cloud.points());
    let locals: Vec<Option<Local>> = sources
        .par_iter()
        .enumerate()
        .map(|(v, &sample)| {
            Local::at(
                v,
                sample as usize,
                &samples,
                &tree,
                k,
                &star,
                &hull.vertices,
            )
        })
        .collect();
    let found: Vec<Point> = (0..hull.vertices.len())
        .into_par_iter()
        .flat_map_iter(|v| corners_at(v, &locals, &samples, &star))
        .collect();
    // A corner is found from each of its faces' samples: keep one of each (to far below the
    // coordinates' rounding), so that the final hull has no more points than it needs.
    let (lo, hi) = bounding_box(&hull.vertices);
    let cell = 1e-9 * (hi - lo).norm();
    let mut seen = HashSet::with_capacity(found.len());
    let mut points = hull.vertices.clone();
    points.extend(found.into_iter().filter(|q| {
        let key = q.coords.map(|c| (c / cell).round() as i64);
        seen.insert([key.x, key.y, key.z])
    }));
    if points.len() == hull.vertices.len() {
        return hull.clone();
    }
    // The extra points are outside the plain hull, so the new one spans at least its volume.
    // A corner lies on three faces' planes with all their samples: the hull's exact
    // orientation tests keep such coplanar points from breaking it.
    convex_hull(&points).unwrap_or_else(|_| hull.clone())
}

/// The samples with their normals, and when a point is in front of a sample's plane.
struct Samples<'a> {
    points: &'a [Point],
    normals: &'a [Vector],
    options: &'a NormalHullOptions,
}

impl Samples<'_> {
    /// `n · (x − p)` for sample `j`, and the tolerance on it at `spacing`.
    fn height(&self, j: usize, x: &Point, spacing: Real) -> (Real, Real) {
        let offset = x - self.points[j];
        let floor = self.options.support_tolerance * spacing;
        let height = self.normals[j].dot(&offset);
        // The distance term only matters past the floor: no square root for most tests.
        let tolerance = match height.abs() > floor {
            true => floor + self.options.normal_tolerance * offset.norm(),
            false => floor,
        };
        (height, tolerance)
    }

    /// Whether `x` is in front of sample `j`'s tangent plane beyond the tolerance.
    fn in_front(&self, j: usize, x: &Point, spacing: Real) -> bool {
        let (height, tolerance) = self.height(j, x, spacing);
        height > tolerance
    }

    /// Whether `x` is on sample `j`'s tangent plane, within the tolerance.
    fn on_plane(&self, j: usize, x: &Point, spacing: Real) -> bool {
        let (height, tolerance) = self.height(j, x, spacing);
        height.abs() <= tolerance
    }
}

/// The plain hull's vertex stars, flattened: for vertex `v`, entries
/// `offsets[v]..offsets[v + 1]` give each face at `v` by its outward unit normal and the
/// vertex after `v` in it (on a closed hull, every neighbour of `v` once).
struct Star {
    offsets: Vec<usize>,
    next: Vec<u32>,
    normals: Vec<Vector>,
}

impl Star {
    fn of(hull: &TriMesh) -> Self {
        let mut offsets = vec![0; hull.vertices.len() + 1];
        for face in &hull.faces {
            for &v in face {
                offsets[v as usize + 1] += 1;
            }
        }
        for v in 0..hull.vertices.len() {
            offsets[v + 1] += offsets[v];
        }
        let mut fill = offsets.clone();
        let mut next = vec![0; offsets[hull.vertices.len()]];
        let mut normals = vec![Vector::zeros(); next.len()];
        for (f, face) in hull.faces.iter().enumerate() {
            let normal = hull.face_normal(f);
            for k in 0..3 {
                let v = face[k] as usize;
                next[fill[v]] = face[(k + 1) % 3];
                normals[fill[v]] = normal;
                fill[v] += 1;
            }
        }
        Self {
            offsets,
            next,
            normals,
        }
    }

    fn ring(&self, v: usize) -> &[u32] {
        &self.next[self.offsets[v]..self.offsets[v + 1]]
    }

    fn face_normals(&self, v: usize) -> &[Vector] {
        &self.normals[self.offsets[v]..self.offsets[v + 1]]
    }
}

/// A hull vertex's sample and its neighbourhood.
struct Local {
    sample: usize,
    /// The nearest samples, nearest first (the vertex's own, or a duplicate of it).
    around: Vec<usize>,
    /// The local spacing, metres.
    spacing: Real,
    /// Whether the sample's tangent plane supports every sample, not only those around, so
    /// that it bounds the solid anywhere.
    supports_all: bool,
}

impl Local {
    fn at(
        v: usize,
        sample: usize,
        samples: &Samples,
        tree: &ImmutableKdTree<f64, 3>,
        k: NonZero<usize>,
        star: &Star,
        vertices: &[Point],
    ) -> Option<Self> {
        let p = samples.points[sample];
        let nearest = tree
            .query(&[p.x, p.y, p.z])
            .nearest_n::<SquaredEuclidean<f64>>(k)
            .execute();
        let others = nearest.len().saturating_sub(1).max(1);
        let close = samples.options.spacing_neighbours.clamp(1, others);
        let spacing = nearest
            .iter()
            .skip(1)
            .take(close)
            .map(|n| n.distance.sqrt())
            .sum::<Real>()
            / close as Real;
        if spacing.is_nan() || spacing <= 0.0 {
            return None; // a lone sample
        }
        // A walk up the hull's vertex graph towards the vertex farthest in front of the plane
        // (a linear function's local maximum on a convex polytope is its maximum), stopped
        // at the first vertex in front.
        let normal = samples.normals[sample];
        let height = |u: usize| normal.dot(&(vertices[u] - vertices[v]));
        let (mut at, mut top) = (v, 0.0);
        let supports_all = loop {
            let up = star
                .ring(at)
                .iter()
                .map(|&u| (u as usize, height(u as usize)))
                .max_by(|a, b| a.1.total_cmp(&b.1));
            match up {
                Some((u, h)) if h > top => {
                    if samples.in_front(sample, &vertices[u], spacing) {
                        break false;
                    }
                    (at, top) = (u, h);
                }
                _ => break true,
            }
        };
        Some(Self {
            sample,
            around: nearest.iter().map(|n| n.item as usize).collect(),
            spacing,
            supports_all,
        })
    }
}

/// The meeting points of tangent planes around hull vertex `v` that pass the checks of the
/// module's doc.
fn corners_at(v: usize, locals: &[Option<Local>], samples: &Samples, star: &Star) -> Vec<Point> {
    let Some(Local {
        sample: i,
        around,
        spacing,
        ..
    }) = &locals[v]
    else {
        return Vec::new();
    };
    let (i, spacing) = (*i, *spacing);
    let (points, normals, options) = (samples.points, samples.normals, samples.options);
    let Some(own) = around.iter().position(|&j| j == i) else {
        return Vec::new();
    };
    let in_front = |j: usize, x: &Point| samples.in_front(j, x, spacing);
    // Bit m of `ahead[a]`: sample around[m] is in front of around[a]'s plane; each row is
    // found when first needed.
    let mut ahead = [None; 64];
    let mut ahead_of = |a: usize| {
        *ahead[a].get_or_insert_with(|| {
            let j = around[a];
            around
                .iter()
                .enumerate()
                .filter(|&(_, &m)| in_front(j, &points[m]))
                .fold(0, |bits, (m, _)| bits | 1 << m)
        })
    };
    // One sample per plane (the samples of one face repeat it), `v`'s own first.
    let min_sin = options.min_normal_angle.sin();
    let same_plane = |j: usize, o: usize| {
        normals[j].dot(&normals[o]) > 0.0
            && normals[j].cross(&normals[o]).norm_squared() < min_sin * min_sin
            && samples.on_plane(o, &points[j], spacing)
            && samples.on_plane(j, &points[o], spacing)
    };
    let mut planes: Vec<usize> = vec![own];
    for (a, &j) in around.iter().enumerate() {
        if !planes.iter().any(|&b| same_plane(j, around[b])) {
            planes.push(a);
        }
    }
    // Points are met on the planes of the nearest samples; all count for the concurrency.
    let met = 1 + planes[1..].partition_point(|&a| a < options.neighbours);
    let (p, n) = (points[i], normals[i]);
    // Candidates: the point and the indices into `around` of the planes it was met on.
    let mut meeting: Vec<(Point, [usize; 3])> = Vec::with_capacity(met * met / 2);
    for (k, &a) in planes[..met].iter().enumerate().skip(1) {
        let (j, nj) = (around[a], normals[around[a]]);
        let cross = n.cross(&nj);
        let sin2 = cross.norm_squared();
        if sin2 >= min_sin * min_sin {
            // The point of the line where the two planes meet nearest the samples' midpoint
            // m: m + α n + β nj with n · (x − p) = 0 and nj · (x − pj) = 0.
            let m = Point::from((p.coords + points[j].coords) / 2.0);
            let (ri, rj, cos) = (n.dot(&(p - m)), nj.dot(&(points[j] - m)), n.dot(&nj));
            let (alpha, beta) = ((ri - cos * rj) / sin2, (rj - cos * ri) / sin2);
            meeting.push((m + n * alpha + nj * beta, [own, a, a]));
        }
        for &b in &planes[k + 1..met] {
            let (l, nl) = (around[b], normals[around[b]]);
            let (jl, li) = (nj.cross(&nl), nl.cross(&n));
            let det = n.dot(&jl);
            // Each normal's distance from the plane of the other two is |det| / |cross|.
            let widest = jl.norm_squared().max(li.norm_squared()).max(sin2).sqrt();
            if widest > 0.0 && det.abs() >= min_sin * widest {
                let (dj, dl) = (nj.dot(&(points[j] - p)), nl.dot(&(points[l] - p)));
                meeting.push((p + (li * dj + cross * dl) / det, [own, a, b]));
            }
        }
    }
    // The planes of the hull's neighbours that support every sample bound the solid here too:
    // on a ruled surface (a cylinder's side) they are nearer in angle than the nearest samples.
    let ring: Vec<usize> = star
        .ring(v)
        .iter()
        .filter_map(|&u| locals[u as usize].as_ref())
        .filter(|local| local.supports_all)
        .map(|local| local.sample)
        .collect();
    let faces = star.face_normals(v);
    let reach2 = (options.max_reach * spacing).powi(2);
    let floor = options.support_tolerance * spacing;
    let mut keep = |q: &Point, through: &[usize; 3]| {
        let within = |a: &usize| (q - points[around[*a]]).norm_squared() <= reach2;
        if !through.iter().all(within) || !faces.iter().any(|m| m.dot(&(q - p)) > floor) {
            return false;
        }
        // A plane bounds the solid at q when no sample within reach of q is in front of it.
        let mut near: Option<u64> = None;
        let mut bounds = |a: usize| {
            let near = *near.get_or_insert_with(|| {
                (0..around.len())
                    .filter(within)
                    .fold(0, |bits, m| bits | 1 << m)
            });
            ahead_of(a) & near == 0
        };
        // Nearest samples first: they are the likeliest to cut q away.
        if (0..around.len()).any(|a| in_front(around[a], q) && bounds(a))
            || ring.iter().any(|&m| in_front(m, q))
        {
            return false;
        }
        through.iter().all(|&a| bounds(a))
            || planes
                .iter()
                .filter(|&&a| samples.on_plane(around[a], q, spacing))
                .count()
                >= options.concurrent_planes
    };
    meeting
        .into_iter()
        .filter(|(q, through)| keep(q, through))
        .map(|(q, _)| q)
        .collect()
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use nalgebra::{Rotation3, Unit};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::geometry::{MassProperties, convex_hull_with_sources, surface_sample};

    fn volume(mesh: &TriMesh) -> Real {
        MassProperties::of(mesh).map_or(0.0, |m| m.volume)
    }

    /// The plain and the normal-aided hull volumes of `cloud`, relative to `truth`, minus 1.
    fn errors(cloud: &PointCloud, truth: Real) -> (Real, Real) {
        let (hull, sources) = convex_hull_with_sources(cloud.points()).unwrap();
        let aided = normal_hull(cloud, &hull, &sources, &NormalHullOptions::default());
        (volume(&hull) / truth - 1.0, volume(&aided) / truth - 1.0)
    }

    fn unit_cube() -> TriMesh {
        TriMesh::cuboid(Point::new(0.0, 0.0, 0.0), Point::new(1.0, 1.0, 1.0))
    }

    /// `n` points uniform on the sphere of radius `r` about the origin, with their normals.
    fn sphere(n: usize, r: Real, seed: u64) -> PointCloud {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let normals: Vec<Vector> = (0..n)
            .map(|_| {
                let z: Real = rng.random_range(-1.0..1.0);
                let phi: Real = rng.random_range(0.0..2.0 * PI);
                let s = (1.0 - z * z).sqrt();
                Vector::new(s * phi.cos(), s * phi.sin(), z)
            })
            .collect();
        let points = normals.iter().map(|n| Point::from(n * r)).collect();
        PointCloud::new(points, Some(normals)).unwrap()
    }

    /// `n` points uniform on the closed cylinder of radius `r` and height `h` on the z axis.
    fn cylinder(n: usize, r: Real, h: Real, seed: u64) -> PointCloud {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let side = 2.0 * PI * r * h;
        let cap = PI * r * r;
        let (mut points, mut normals) = (Vec::new(), Vec::new());
        for _ in 0..n {
            let phi: Real = rng.random_range(0.0..2.0 * PI);
            let (c, s) = (phi.cos(), phi.sin());
            let pick: Real = rng.random_range(0.0..side + 2.0 * cap);
            if pick < side {
                points.push(Point::new(r * c, r * s, rng.random_range(0.0..h)));
                normals.push(Vector::new(c, s, 0.0));
            } else {
                let rho = r * rng.random::<Real>().sqrt();
                let top = pick > side + cap;
                points.push(Point::new(rho * c, rho * s, if top { h } else { 0.0 }));
                normals.push(Vector::new(0.0, 0.0, if top { 1.0 } else { -1.0 }));
            }
        }
        PointCloud::new(points, Some(normals)).unwrap()
    }

    /// The prism of height `h` over the L made of the unit squares at (0, 0), (1, 0) and
    /// (0, 1), outward.
    fn l_prism(h: Real) -> TriMesh {
        let outline = [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ];
        let mut vertices: Vec<Point> = outline
            .iter()
            .map(|&(x, y)| Point::new(x, y, 0.0))
            .collect();
        vertices.extend(outline.iter().map(|&(x, y)| Point::new(x, y, h)));
        // A fan from the reflex corner (1, 1) covers the L.
        let mut faces = Vec::new();
        for (i, j) in [(4, 5), (5, 0), (0, 1), (1, 2)] {
            faces.push([3, j, i]);
            faces.push([9, i + 6, j + 6]);
        }
        for i in 0..6 {
            let j = (i + 1) % 6;
            faces.push([i, j, j + 6]);
            faces.push([i, j + 6, i + 6]);
        }
        TriMesh::new(vertices, faces)
    }

    /// A unit cube and, `gap` further along x, a box of height `height`: one mesh of two bodies.
    fn two_boxes(gap: Real, height: Real) -> TriMesh {
        let mut mesh = unit_cube();
        let far = TriMesh::cuboid(
            Point::new(1.0 + gap, 0.0, 0.0),
            Point::new(2.0 + gap, 1.0, height),
        );
        mesh.faces
            .extend(far.faces.iter().map(|f| f.map(|v| v + 8)));
        mesh.vertices.extend(far.vertices);
        mesh
    }

    /// The cloud with every point mapped by `f` and every normal turned by `rotation`.
    fn moved(
        cloud: &PointCloud,
        f: impl Fn(&Point) -> Point,
        rotation: &Rotation3<Real>,
    ) -> PointCloud {
        let normals = cloud.normals().unwrap().iter().map(|n| rotation * n);
        PointCloud::new(
            cloud.points().iter().map(f).collect(),
            Some(normals.collect()),
        )
        .unwrap()
    }

    #[test]
    fn a_sampled_cube_has_its_true_hull() {
        let cloud = surface_sample(&unit_cube(), 2_000, 3).unwrap();
        let (plain, aided) = errors(&cloud, 1.0);
        eprintln!("cube: plain hull {plain:+.5}, normal-aided {aided:+.5}");
        assert!(aided.abs() <= 0.002, "{aided}");
        assert!(aided.abs() < plain.abs() / 10.0, "{aided} vs {plain}");
    }

    #[test]
    fn a_cube_rounded_like_the_dev_clouds_still_has_its_true_hull() {
        // 5-decimal coordinates and 4-decimal normals, on a 0.1 m cube turned off the axes.
        let turn =
            Rotation3::from_axis_angle(&Unit::new_normalize(Vector::new(1.0, 2.0, 3.0)), 0.7);
        let round = |x: Real, digits: i32| (x * 10f64.powi(digits)).round() / 10f64.powi(digits);
        let sampled = surface_sample(&unit_cube(), 2_000, 4).unwrap();
        let points = sampled
            .points()
            .iter()
            .map(|p| (turn * (p * 0.1)).map(|c| round(c, 5)))
            .collect();
        let normals = sampled
            .normals()
            .unwrap()
            .iter()
            .map(|n| (turn * n).map(|c| round(c, 4)))
            .collect();
        let cloud = PointCloud::new(points, Some(normals)).unwrap();
        let (plain, aided) = errors(&cloud, 0.001);
        eprintln!("rounded cube: plain hull {plain:+.5}, normal-aided {aided:+.5}");
        assert!(aided.abs() <= 0.002, "{aided}");
        assert!(aided.abs() < plain.abs(), "{aided} vs {plain}");
    }

    #[test]
    fn smooth_caps_come_closer_than_the_plain_hull() {
        let r = 0.05;
        let cases = [
            ("sphere", sphere(2_000, r, 5), 4.0 / 3.0 * PI * r.powi(3)),
            ("cylinder", cylinder(2_000, r, 0.1, 6), PI * r * r * 0.1),
        ];
        for (name, cloud, truth) in cases {
            let (plain, aided) = errors(&cloud, truth);
            eprintln!("{name}: plain hull {plain:+.5}, normal-aided {aided:+.5}");
            assert!(plain < 0.0, "{name}: {plain}");
            assert!(aided.abs() < plain.abs(), "{name}: {aided} vs {plain}");
        }
    }

    #[test]
    fn the_hulls_of_non_convex_solids_are_not_pushed_past_the_truth() {
        // The bound: the excess of the circumscribed estimate on a smooth cap.
        let (_, smooth) = errors(&sphere(2_000, 1.0, 5), 4.0 / 3.0 * PI);
        let cases = [
            ("L prism", l_prism(0.5)),
            ("two cubes", two_boxes(2.0, 1.0)),
            ("a cube and a low box", two_boxes(2.0, 0.4)),
        ];
        for (name, mesh) in cases {
            let truth = volume(&convex_hull(&mesh.vertices).unwrap());
            let cloud = surface_sample(&mesh, 2_000, 7).unwrap();
            let (plain, aided) = errors(&cloud, truth);
            eprintln!("{name}: plain hull {plain:+.5}, normal-aided {aided:+.5}");
            assert!(aided >= plain, "{name}");
            assert!(
                aided <= smooth,
                "{name}: {aided} over the truth (smooth cap {smooth})"
            );
        }
    }

    #[test]
    fn the_widening_follows_rotations_and_scales() {
        let cloud = surface_sample(&two_boxes(1.0, 0.4), 1_000, 9).unwrap();
        let truth = volume(&convex_hull(&two_boxes(1.0, 0.4).vertices).unwrap());
        let (_, reference) = errors(&cloud, truth);
        let turn = Rotation3::from_euler_angles(0.3, -1.1, 2.0);
        for scale in [1e-3, 1.0, 1e3] {
            let shift = Vector::new(1.0, -2.0, 0.5) * scale;
            let turned = moved(&cloud, |p| turn * (p * scale) + shift, &turn);
            let (_, aided) = errors(&turned, truth * scale.powi(3));
            eprintln!("scale {scale}: normal-aided {aided:+.6}, at scale 1 {reference:+.6}");
            assert!(
                (aided - reference).abs() < 1e-6,
                "scale {scale}: {aided} vs {reference}"
            );
        }
    }

    #[test]
    fn without_normals_the_hull_is_the_plain_one() {
        let sampled = surface_sample(&unit_cube(), 500, 2).unwrap();
        let cloud = PointCloud::new(sampled.points().to_vec(), None).unwrap();
        let (hull, sources) = convex_hull_with_sources(cloud.points()).unwrap();
        assert_eq!(
            normal_hull(&cloud, &hull, &sources, &NormalHullOptions::default()),
            hull
        );
    }
}
