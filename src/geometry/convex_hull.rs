//! The convex hull of a point set (paper II-D): Quickhull (Barber, Dobkin & Huhdanpaa, 1996)
//! with Shewchuk's exact orientation test (`robust`) deciding every "is this point above that
//! face", so that coplanar samples (box faces, coordinates rounded to a grid) never break it.
//!
//! Each face keeps the points strictly above it that no earlier face took (its outside set).
//! The farthest point of a face's set is added next: the faces it sees are removed, the hole
//! is closed by a cone of new faces from the point to the horizon, and the removed faces'
//! points are handed to the new faces they are above, or dropped as inside. (A point above a
//! removed face and outside the new hull is always above one of the new faces: the segment
//! from the removed face to it leaves the hull through the cone, never through an old face.)
//! A point is kept as a candidate only when it is above a face by more than the rounding
//! error of the face's plane; coplanar samples of a flat side are taken as on the hull. So
//! the hull's vertices are extreme points, its faces a triangulation of its facets, and every
//! input point is inside it or within about 1e-13 of the coordinates' magnitude of its
//! boundary. Which faces a new point sees is decided exactly, so the horizon is always one
//! simple loop and the hull stays closed and convex.
//!
//! parry's Quickhull is the reference the tests hold this one to; it is several times slower
//! on the 10,000-point clouds of a request (it allocates per face and per point).

use robust::orient3d;

use super::delaunay3::coord;
use super::{Point, Real, TriMesh, Vector};

/// Why a hull could not be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum HullError {
    #[error("the points span no volume (fewer than 4, or all in one plane)")]
    Flat,
}

/// The convex hull of `points` as a closed, outward-wound mesh of its extreme points.
pub fn convex_hull(points: &[Point]) -> Result<TriMesh, HullError> {
    convex_hull_with_sources(points).map(|(mesh, _)| mesh)
}

/// [`convex_hull`], with the index in `points` of each hull vertex (where points repeat, one
/// of them).
pub fn convex_hull_with_sources(points: &[Point]) -> Result<(TriMesh, Vec<u32>), HullError> {
    if points.len() < 4
        || points
            .iter()
            .any(|p| !p.coords.iter().all(|x| x.is_finite()))
    {
        return Err(HullError::Flat);
    }
    let simplex = initial_simplex(points).ok_or(HullError::Flat)?;
    let mut hull = Quickhull::new(points, simplex);
    hull.run();
    let (mesh, sources) = hull.into_mesh();
    // A hull too thin to measure (all but exactly flat input) is as good as flat. Its volume
    // is summed about one of its vertices, not the origin: far from the origin (a robot's
    // world frame), the terms about the origin cancel to rounding noise.
    let diagonal = mesh.bounding_box_diagonal();
    let o = mesh.vertices[0];
    let volume: Real = (0..mesh.faces.len())
        .map(|f| {
            let [a, b, c] = mesh.triangle(f).map(|v| v - o);
            a.dot(&b.cross(&c)) / 6.0
        })
        .sum();
    let thick = volume > 1e-9 * diagonal.powi(3); // false for NaN too
    if !thick {
        return Err(HullError::Flat);
    }
    Ok((mesh, sources))
}

/// Whether `p` is strictly above the plane of the triangle `a, b, c`, on the side its normal
/// (b − a) × (c − a) points to: exact.
fn above(a: &Point, b: &Point, c: &Point, p: &Point) -> bool {
    orient3d(coord(a), coord(b), coord(c), coord(p)) < 0.0
}

/// A face's plane in floating point, to decide the clear cases fast: `normal` · p − `offset`
/// is (b − a) × (c − a) · (p − a) within `tolerance`, which bounds its rounding error
/// (about 40 ε |b − a| |c − a| M for coordinates of magnitude at most M, with a margin).
#[derive(Debug, Clone, Copy)]
struct Plane {
    normal: Vector,
    offset: Real,
    tolerance: Real,
}

impl Plane {
    fn new(a: &Point, b: &Point, c: &Point, magnitude: Real) -> Self {
        let normal = (b - a).cross(&(c - a));
        Self {
            normal,
            offset: normal.dot(&a.coords),
            tolerance: 3e-14 * (b - a).norm() * (c - a).norm() * magnitude,
        }
    }

    /// The (unnormalised) height of `p` above the plane.
    fn height(&self, p: &Point) -> Real {
        self.normal.dot(&p.coords) - self.offset
    }
}

/// Four points spanning a tetrahedron, wound so that the fourth is below the first three's
/// face: the extremes along the widest axis, the point farthest from their line, the point
/// farthest from the plane of the three. None when the points are collinear or coplanar.
fn initial_simplex(points: &[Point]) -> Option<[u32; 4]> {
    let (lo, hi) = super::bounding_box(points);
    let axis = (hi - lo).imax();
    let (mut i0, mut i1) = (0, 0);
    for (i, p) in points.iter().enumerate() {
        if p[axis] < points[i0][axis] {
            i0 = i;
        }
        if p[axis] > points[i1][axis] {
            i1 = i;
        }
    }
    let (a, b) = (points[i0], points[i1]);
    if a == b {
        return None;
    }
    let line = b - a;
    let i2 = (0..points.len()).max_by(|&i, &j| {
        let di = line.cross(&(points[i] - a)).norm_squared();
        let dj = line.cross(&(points[j] - a)).norm_squared();
        di.total_cmp(&dj)
    })?;
    let c = points[i2];
    if line.cross(&(c - a)).norm_squared() == 0.0 {
        return None;
    }
    let normal = line.cross(&(c - a));
    let i3 = (0..points.len()).max_by(|&i, &j| {
        let hi = normal.dot(&(points[i] - a)).abs();
        let hj = normal.dot(&(points[j] - a)).abs();
        hi.total_cmp(&hj)
    })?;
    let o = orient3d(coord(&a), coord(&b), coord(&c), coord(&points[i3]));
    if o == 0.0 {
        return None;
    }
    let [i0, i1, i2, i3] = [i0, i1, i2, i3].map(|i| i as u32);
    // The fourth below the face (a, b, c) means orient3d > 0.
    Some(if o > 0.0 {
        [i0, i1, i2, i3]
    } else {
        [i0, i2, i1, i3]
    })
}

const NONE: u32 = u32::MAX;

/// A triangle of the hull under construction.
#[derive(Debug, Clone)]
struct Face {
    /// Corners, counterclockwise seen from outside.
    v: [u32; 3],
    plane: Plane,
    /// `nb[i]`: the face across the edge from `v[i]` to `v[(i + 1) % 3]`.
    nb: [u32; 3],
    /// Points strictly above this face that no other face holds.
    outside: Vec<u32>,
    /// The farthest of them (by the unnormalised plane distance) and its distance.
    far: u32,
    far_distance: Real,
    alive: bool,
    /// The insertion at which this face was found visible.
    seen: u32,
}

struct Quickhull<'a> {
    points: &'a [Point],
    /// The largest coordinate magnitude, for the planes' error bounds.
    magnitude: Real,
    faces: Vec<Face>,
    /// Faces that may hold outside points, in no order (dead and empty ones are skipped).
    pending: Vec<u32>,
    insertion: u32,
    // Scratch space of one insertion.
    visible: Vec<u32>,
    horizon: Vec<(u32, u32, u32)>,
    created: Vec<u32>,
    orphans: Vec<u32>,
    /// The new face whose horizon edge starts (ends) at a vertex.
    starts_at: Vec<u32>,
    ends_at: Vec<u32>,
    spare: Vec<Vec<u32>>,
}

impl<'a> Quickhull<'a> {
    fn new(points: &'a [Point], [a, b, c, d]: [u32; 4]) -> Self {
        let magnitude = points.iter().map(|p| p.coords.amax()).fold(0.0, Real::max);
        let mut hull = Self {
            points,
            magnitude,
            faces: Vec::new(),
            pending: Vec::new(),
            insertion: 0,
            visible: Vec::new(),
            horizon: Vec::new(),
            created: Vec::new(),
            orphans: Vec::new(),
            starts_at: vec![NONE; points.len()],
            ends_at: vec![NONE; points.len()],
            spare: Vec::new(),
        };
        // d is below (a, b, c): the outward faces of the tetrahedron.
        for v in [[a, b, c], [a, c, d], [c, b, d], [b, a, d]] {
            hull.add_face(v);
        }
        hull.link_simplex();
        let all: Vec<u32> = (0..points.len() as u32)
            .filter(|&i| ![a, b, c, d].contains(&i))
            .collect();
        let faces: Vec<u32> = (0..4).collect();
        hull.assign(&all, &faces);
        hull.pending.extend(0..4);
        hull
    }

    fn add_face(&mut self, v: [u32; 3]) -> u32 {
        let outside = self.spare.pop().unwrap_or_default();
        let [a, b, c] = v.map(|i| &self.points[i as usize]);
        let plane = Plane::new(a, b, c, self.magnitude);
        self.faces.push(Face {
            v,
            plane,
            nb: [NONE; 3],
            outside,
            far: NONE,
            far_distance: 0.0,
            alive: true,
            seen: 0,
        });
        (self.faces.len() - 1) as u32
    }

    /// Links the simplex's faces across their shared edges.
    fn link_simplex(&mut self) {
        for f in 0..4 {
            for i in 0..3 {
                let (x, y) = (self.faces[f].v[i], self.faces[f].v[(i + 1) % 3]);
                let g = (0..4)
                    .find(|&g| g != f && (0..3).any(|j| edge(&self.faces[g], j) == (y, x)))
                    .expect("a closed tetrahedron");
                self.faces[f].nb[i] = g as u32;
            }
        }
    }

    /// Whether `p` is strictly above face `f`: by its plane when clear, else exactly.
    fn is_above(&self, f: u32, p: &Point) -> bool {
        let face = &self.faces[f as usize];
        let height = face.plane.height(p);
        if height.abs() > face.plane.tolerance {
            return height > 0.0;
        }
        let [a, b, c] = face.v.map(|v| &self.points[v as usize]);
        above(a, b, c, p)
    }

    /// Whether `p` is above face `f` by more than the plane's rounding error. Points that
    /// lie on a face's plane within it (coplanar samples of a flat side, where the exact
    /// test would take its slow stages for every one) are taken as on the hull.
    fn is_clearly_above(&self, f: u32, p: &Point) -> bool {
        let plane = &self.faces[f as usize].plane;
        plane.height(p) > plane.tolerance
    }

    /// Gives each of `candidates` to the first of `faces` it is clearly above; the others
    /// are inside the hull, or on it within rounding, and dropped.
    fn assign(&mut self, candidates: &[u32], faces: &[u32]) {
        for &q in candidates {
            let p = &self.points[q as usize];
            for &f in faces {
                if self.is_clearly_above(f, p) {
                    let distance = self.faces[f as usize].plane.height(p);
                    let face = &mut self.faces[f as usize];
                    if face.far == NONE || distance > face.far_distance {
                        face.far = q;
                        face.far_distance = distance;
                    }
                    face.outside.push(q);
                    break;
                }
            }
        }
    }

    fn run(&mut self) {
        while let Some(f) = self.pending.pop() {
            let face = &self.faces[f as usize];
            if !face.alive || face.far == NONE {
                continue;
            }
            let p = face.far;
            self.add_point(f, p);
        }
    }

    /// Adds the point `p`, strictly above face `start`, to the hull.
    fn add_point(&mut self, start: u32, p: u32) {
        self.insertion += 1;
        let stamp = self.insertion;
        let point = self.points[p as usize];
        // The faces p sees (a connected patch) and the horizon edges around them, each as
        // (from, to, the face beyond) in the removed face's winding.
        self.visible.clear();
        self.horizon.clear();
        self.visible.push(start);
        self.faces[start as usize].seen = stamp;
        let mut next = 0;
        while next < self.visible.len() {
            let f = self.visible[next];
            next += 1;
            for i in 0..3 {
                let g = self.faces[f as usize].nb[i];
                if self.faces[g as usize].seen == stamp {
                    continue;
                }
                if self.is_above(g, &point) {
                    self.faces[g as usize].seen = stamp;
                    self.visible.push(g);
                } else {
                    let (x, y) = edge(&self.faces[f as usize], i);
                    self.horizon.push((x, y, g));
                }
            }
        }
        // The cone from p over the horizon.
        let horizon = std::mem::take(&mut self.horizon);
        self.created.clear();
        for &(x, y, beyond) in &horizon {
            let f = self.add_face([x, y, p]);
            self.faces[f as usize].nb[0] = beyond;
            let back = (0..3)
                .find(|&j| edge(&self.faces[beyond as usize], j) == (y, x))
                .expect("the horizon edge in the face beyond");
            self.faces[beyond as usize].nb[back] = f;
            self.starts_at[x as usize] = f;
            self.ends_at[y as usize] = f;
            self.created.push(f);
        }
        for &f in &self.created {
            let [x, y, _] = self.faces[f as usize].v;
            // Edge (y, p) borders the new face starting at y; edge (p, x) the one ending at x.
            self.faces[f as usize].nb[1] = self.starts_at[y as usize];
            self.faces[f as usize].nb[2] = self.ends_at[x as usize];
        }
        for &(x, y, _) in &horizon {
            self.starts_at[x as usize] = NONE;
            self.ends_at[y as usize] = NONE;
        }
        self.horizon = horizon;
        // The removed faces' points go to the new faces.
        self.orphans.clear();
        for k in 0..self.visible.len() {
            let f = self.visible[k] as usize;
            self.faces[f].alive = false;
            let mut outside = std::mem::take(&mut self.faces[f].outside);
            self.orphans
                .extend(outside.iter().copied().filter(|&q| q != p));
            outside.clear();
            self.spare.push(outside);
        }
        let orphans = std::mem::take(&mut self.orphans);
        let created = std::mem::take(&mut self.created);
        self.assign(&orphans, &created);
        self.pending.extend(
            created
                .iter()
                .copied()
                .filter(|&f| self.faces[f as usize].far != NONE),
        );
        self.orphans = orphans;
        self.created = created;
    }

    /// The live faces as a mesh of the points they use, and the input index of each vertex.
    fn into_mesh(self) -> (TriMesh, Vec<u32>) {
        let mut index = vec![NONE; self.points.len()];
        let mut sources = Vec::new();
        let mut faces = Vec::new();
        for face in self.faces.iter().filter(|f| f.alive) {
            faces.push(face.v.map(|v| {
                if index[v as usize] == NONE {
                    index[v as usize] = sources.len() as u32;
                    sources.push(v);
                }
                index[v as usize]
            }));
        }
        let vertices = sources.iter().map(|&v| self.points[v as usize]).collect();
        (TriMesh::new(vertices, faces), sources)
    }
}

/// The directed edge `i` of `face`.
fn edge(face: &Face, i: usize) -> (u32, u32) {
    (face.v[i], face.v[(i + 1) % 3])
}

#[cfg(test)]
mod tests {
    use super::super::delaunay3::tests::random_points;
    use super::*;
    use crate::geometry::MassProperties;
    use rand::{Rng, SeedableRng};

    fn parry_hull_volume(points: &[Point]) -> Real {
        let input: Vec<parry3d_f64::math::Vector> = points
            .iter()
            .map(|p| parry3d_f64::math::Vector::new(p.x, p.y, p.z))
            .collect();
        let (vertices, faces) = parry3d_f64::transformation::try_convex_hull(&input).unwrap();
        let mesh = TriMesh::new(
            vertices.iter().map(|v| Point::new(v.x, v.y, v.z)).collect(),
            faces,
        );
        MassProperties::of(&mesh).unwrap().volume
    }

    /// Closed, outward, and every input point inside, but for rounding (no farther above any
    /// face's plane than 1e-12 of the coordinates' magnitude).
    fn assert_hull(points: &[Point], hull: &TriMesh) {
        assert!(hull.topology().is_closed_manifold());
        let magnitude = points.iter().map(|p| p.coords.amax()).fold(0.0, Real::max);
        for f in 0..hull.faces.len() {
            let [a, b, c] = hull.triangle(f);
            let n = (b - a).cross(&(c - a)).normalize();
            for p in points {
                assert!(
                    n.dot(&(p - a)) <= 1e-12 * magnitude,
                    "a point above hull face {f}"
                );
            }
        }
        assert!(MassProperties::of(hull).unwrap().volume > 0.0);
    }

    #[test]
    fn random_clouds_match_parry() {
        for seed in 0..20 {
            let points = random_points(50 + 100 * seed as usize, seed);
            let hull = convex_hull(&points).unwrap();
            assert_hull(&points, &hull);
            let ours = MassProperties::of(&hull).unwrap().volume;
            let theirs = parry_hull_volume(&points);
            assert!(
                (ours - theirs).abs() <= 1e-12 * theirs,
                "{ours} vs {theirs}"
            );
        }
    }

    #[test]
    fn points_on_a_sphere_are_all_vertices() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let points: Vec<Point> = (0..500)
            .map(|_| {
                let v = nalgebra::Vector3::new(
                    rng.random::<Real>() - 0.5,
                    rng.random::<Real>() - 0.5,
                    rng.random::<Real>() - 0.5,
                );
                Point::from(v.normalize())
            })
            .collect();
        let hull = convex_hull(&points).unwrap();
        assert_hull(&points, &hull);
        assert_eq!(hull.vertices.len(), 500);
        assert_eq!(hull.faces.len(), 2 * 500 - 4);
    }

    #[test]
    fn a_grid_with_coplanar_and_duplicate_points_is_the_cube() {
        let mut points = Vec::new();
        for i in 0..6 {
            for j in 0..6 {
                for k in 0..6 {
                    points.push(Point::new(i as Real, j as Real, k as Real) * 0.2);
                }
            }
        }
        points.extend(points.clone());
        let hull = convex_hull(&points).unwrap();
        assert_hull(&points, &hull);
        assert!((MassProperties::of(&hull).unwrap().volume - 1.0).abs() < 1e-12);
        assert_eq!(hull.vertices.len(), 8, "only the corners are extreme");
    }

    #[test]
    fn a_cloud_far_from_the_origin_has_the_same_hull() {
        // A robot's world frame can put an object kilometres from the origin. Summed about the
        // origin, the hull's volume (which tells a flat hull) was rounding noise there, of
        // either sign, and the hull was taken for flat half the time (the dev duck's 2,000
        // points moved 10⁴ to 10⁵ m: flat; 10³ or 10⁶ m: not). Objects of 10 cm:
        for seed in 7..11 {
            let points: Vec<Point> = (random_points(500, seed).iter())
                .map(|p| Point::from(p.coords * 0.1))
                .collect();
            let near = MassProperties::of(&convex_hull(&points).unwrap())
                .unwrap()
                .volume;
            for shift in [1e4, 3e4, 1e5, 3e5, 1e6, 5e6] {
                let far: Vec<Point> = (points.iter())
                    .map(|p| p + Vector::new(shift, -2.0 * shift, 0.3 * shift))
                    .collect();
                let hull = convex_hull(&far).unwrap();
                assert_hull(&far, &hull);
                let volume = MassProperties::of(&hull).unwrap().volume;
                assert!(
                    (volume - near).abs() < 1e-6 * near,
                    "{volume} vs {near} at {shift}"
                );
            }
        }
    }

    #[test]
    fn flat_collinear_and_tiny_inputs_are_flat() {
        let flat: Vec<Point> = (0..20)
            .map(|i| Point::new(i as Real, (i * i % 7) as Real, 0.0))
            .collect();
        assert_eq!(convex_hull(&flat).unwrap_err(), HullError::Flat);
        let line: Vec<Point> = (0..20).map(|i| Point::new(i as Real, 0.0, 0.0)).collect();
        assert_eq!(convex_hull(&line).unwrap_err(), HullError::Flat);
        assert_eq!(convex_hull(&flat[..3]).unwrap_err(), HullError::Flat);
        let same = vec![Point::new(1.0, 2.0, 3.0); 10];
        assert_eq!(convex_hull(&same).unwrap_err(), HullError::Flat);
        let mut nan = random_points(10, 1);
        nan[4].x = Real::NAN;
        assert_eq!(convex_hull(&nan).unwrap_err(), HullError::Flat);
    }
}
