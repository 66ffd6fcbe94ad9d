//! 3-D Delaunay tetrahedralization by incremental insertion (Bowyer–Watson), with Shewchuk's
//! adaptive exact predicates (`robust`) so that near-degenerate input never breaks topology.
//!
//! Points are inserted in a biased randomised order, Morton (Z-order) sorted within each
//! round, and located by a visibility walk from the last tetrahedron created, which makes each
//! insertion touch only a few tetrahedra. Four far vertices of an enclosing tetrahedron are
//! added first; every tetrahedron that uses one of them is reported as such, so callers can
//! treat them as the outside. The tetrahedra come out numbered by their vertices' places along
//! the Morton curve: everything built on them (the labelling's and the manifold repair's
//! choices between equals) then depends on the points alone, not on the order in which they
//! were inserted or listed, and nearby tetrahedra have nearby numbers.

use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;
use robust::{Coord3D, insphere, orient3d};

use super::{Point, Real, Vector};

mod removal;

/// Marks a missing neighbour (a face of the enclosing tetrahedron).
pub const NO_TET: u32 = u32::MAX;

/// One tetrahedron: vertices with positive orientation, and the neighbour opposite each one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tet {
    /// Vertex indices into [`Delaunay3::points`], with `orient3d(v0, v1, v2, v3) > 0`.
    pub vertices: [u32; 4],
    /// `neighbors[i]` shares the face opposite `vertices[i]` ([`NO_TET`] on the outer boundary).
    pub neighbors: [u32; 4],
}

/// A Delaunay tetrahedralization of a point set plus four enclosing vertices.
#[derive(Debug, Clone)]
pub struct Delaunay3 {
    /// The input points, in input order, followed by the four enclosing vertices.
    pub points: Vec<Point>,
    /// The live tetrahedra (no tombstones).
    pub tets: Vec<Tet>,
    /// Input points that were not inserted because they coincide with an earlier one.
    pub duplicates: Vec<u32>,
    input_len: usize,
}

/// Why a tetrahedralization could not be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DelaunayError {
    #[error("fewer than 4 distinct points")]
    TooFewPoints,
    #[error("all points lie in one plane")]
    Coplanar,
}

impl Delaunay3 {
    /// Tetrahedralizes `points` (finite coordinates).
    pub fn new(points: &[Point]) -> Result<Self, DelaunayError> {
        if points.len() < 4 {
            return Err(DelaunayError::TooFewPoints);
        }
        let keys = morton_keys(points);
        Self::inserted_in(
            points,
            &insertion_order(&keys),
            &morton_ranks(points, &keys),
        )
    }

    /// Tetrahedralizes `points`, inserted in `order`, the tetrahedra numbered by `ranks`.
    fn inserted_in(
        points: &[Point],
        order: &[usize],
        ranks: &[u32],
    ) -> Result<Self, DelaunayError> {
        let mut builder = Builder::new(points);
        for &i in order {
            builder.insert(i as u32);
        }
        builder.finish(ranks)
    }

    /// The number of input points (the enclosing vertices follow them in `points`).
    pub fn input_len(&self) -> usize {
        self.input_len
    }

    /// Whether vertex `v` is one of the four enclosing vertices.
    pub fn is_enclosing(&self, v: u32) -> bool {
        v as usize >= self.input_len
    }

    /// The corners of tetrahedron `t`.
    pub fn corners(&self, t: usize) -> [Point; 4] {
        self.tets[t].vertices.map(|v| self.points[v as usize])
    }

    /// The centroid of tetrahedron `t`.
    pub fn centroid(&self, t: usize) -> Point {
        let corners = self.corners(t);
        Point::from(corners.iter().fold(Vector::zeros(), |s, p| s + p.coords) / 4.0)
    }
}

/// `p` as the exact predicates take it.
pub(super) fn coord(p: &Point) -> Coord3D<Real> {
    Coord3D {
        x: p.x,
        y: p.y,
        z: p.z,
    }
}

/// The orientation (exact, `orient3d`) of the tetrahedron on `points` `v`: positive when its
/// vertices are in positive order.
fn orient(points: &[Point], v: [u32; 4]) -> Real {
    let p = |i: usize| coord(&points[v[i] as usize]);
    orient3d(p(0), p(1), p(2), p(3))
}

/// The Morton (Z-order) key of each point, quantised on a 2^10 grid over the bounding box.
fn morton_keys(points: &[Point]) -> Vec<u32> {
    let (lo, hi) = super::point_cloud::bounding_box(points);
    let extent = (hi - lo).max().max(Real::MIN_POSITIVE);
    let spread = |x: u32| {
        // Spread the low 10 bits of x to every third bit.
        let mut x = x & 0x3ff;
        x = (x | (x << 16)) & 0x0300_00ff;
        x = (x | (x << 8)) & 0x0300_f00f;
        x = (x | (x << 4)) & 0x030c_30c3;
        (x | (x << 2)) & 0x0924_9249
    };
    points
        .iter()
        .map(|p| {
            let q = (p - lo) / extent * 1023.0;
            spread(q.x as u32) | (spread(q.y as u32) << 1) | (spread(q.z as u32) << 2)
        })
        .collect()
}

/// Each point's place along the Morton curve, points in one grid cell ordered by their
/// coordinates: the same for the same points in any order, and close for nearby points.
/// The four enclosing vertices come last.
fn morton_ranks(points: &[Point], keys: &[u32]) -> Vec<u32> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_unstable_by(|&i, &j| {
        let coordinates = |k: usize| [points[k].x, points[k].y, points[k].z];
        keys[i].cmp(&keys[j]).then_with(|| {
            let (a, b) = (coordinates(i), coordinates(j));
            (0..3)
                .map(|c| a[c].total_cmp(&b[c]))
                .find(|o| o.is_ne())
                .unwrap_or(std::cmp::Ordering::Equal)
        })
    });
    let mut ranks = vec![0; points.len() + 4];
    for (rank, &i) in order.iter().enumerate() {
        ranks[i] = rank as u32;
    }
    for k in 0..4 {
        ranks[points.len() + k] = (points.len() + k) as u32;
    }
    ranks
}

/// Rounds of a biased randomised insertion order smaller than this are merged into the first.
const FIRST_ROUND: usize = 64;

/// The insertion order: a biased randomised insertion order (Amenta, Choi and Rote, 2003).
/// The points are shuffled (with a fixed seed) and split into rounds that double in size, the
/// last holding half of them; each round is in Morton order (`keys`), for locality. Every
/// round lands in tetrahedra that the earlier ones, spread over the whole object, have
/// already made small: a single Morton sweep along a surface keeps inserting beyond the
/// frontier of what is built, where the tetrahedra are long and every insertion destroys many
/// (the duck's 2,000 samples: 29 tetrahedra destroyed per insertion → 18, 12.5 → 8.5 ms).
fn insertion_order(keys: &[u32]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..keys.len()).collect();
    order.shuffle(&mut ChaCha8Rng::seed_from_u64(0));
    let mut end = order.len();
    while end > 0 {
        let start = if end > FIRST_ROUND { end / 2 } else { 0 };
        order[start..end].sort_by_key(|&i| keys[i]);
        end = start;
    }
    order
}

/// `tet` with its vertices in ascending order of `ranks`, but for an odd permutation, which
/// would reverse its orientation, the last two swapped; each neighbour stays opposite its
/// vertex.
fn canonical(tet: Tet, ranks: &[u32]) -> Tet {
    let mut local = [0, 1, 2, 3];
    local.sort_unstable_by_key(|&i| ranks[tet.vertices[i] as usize]);
    let inversions = (0..4)
        .flat_map(|i| (i + 1..4).map(move |j| (i, j)))
        .filter(|&(i, j)| local[i] > local[j])
        .count();
    if inversions % 2 == 1 {
        local.swap(2, 3);
    }
    Tet {
        vertices: local.map(|i| tet.vertices[i]),
        neighbors: local.map(|i| tet.neighbors[i]),
    }
}

/// The `live` tetrahedra, each with its slot among `slots` (their neighbours given by slot),
/// numbered in the order of their vertices' `ranks`, each with its vertices in that order (see
/// [`canonical`]), their neighbours renumbered.
fn numbered(live: impl Iterator<Item = (Tet, u32)>, slots: usize, ranks: &[u32]) -> Vec<Tet> {
    let mut live: Vec<(Tet, u32)> = live.map(|(tet, t)| (canonical(tet, ranks), t)).collect();
    live.sort_unstable_by_key(|(tet, _)| {
        let [a, b, c, d] = tet.vertices.map(|v| u128::from(ranks[v as usize]));
        a << 96 | b << 64 | c << 32 | d
    });
    let mut index = vec![NO_TET; slots];
    for (new, &(_, old)) in live.iter().enumerate() {
        index[old as usize] = new as u32;
    }
    let mut tets: Vec<Tet> = live.into_iter().map(|(tet, _)| tet).collect();
    for tet in &mut tets {
        for n in &mut tet.neighbors {
            if *n != NO_TET {
                *n = index[*n as usize];
            }
        }
    }
    tets
}

/// `OTHER_TWO[i][j]`: the two local vertex indices of a tetrahedron other than `i` and `j`.
const OTHER_TWO: [[[usize; 2]; 4]; 4] = {
    let mut table = [[[0; 2]; 4]; 4];
    let mut i = 0;
    while i < 4 {
        let mut j = 0;
        while j < 4 {
            let (mut e, mut k) = (0, 0);
            while k < 4 {
                if k != i && k != j && e < 2 {
                    table[i][j][e] = k;
                    e += 1;
                }
                k += 1;
            }
            j += 1;
        }
        i += 1;
    }
    table
};

struct Builder {
    points: Vec<Point>,
    tets: Vec<Tet>,
    alive: Vec<bool>,
    free: Vec<u32>,
    input_len: usize,
    last: u32,
    duplicates: Vec<u32>,
    // Scratch space reused by every insertion.
    cavity: Vec<u32>,
    in_cavity: Vec<bool>,
    /// The insertion (counted from 1) for which a tetrahedron was last tested and left out of
    /// the cavity, and for which that test found the point exactly on its circumsphere.
    round: u32,
    tested: Vec<u32>,
    tie: Vec<u32>,
    /// Cavity boundary faces: the cavity tetrahedron (a copy: its slot is reused), its id,
    /// and the local index of the face.
    boundary: Vec<(Tet, u32, usize)>,
    /// New faces through the inserted point, by the boundary edge they contain: lists of
    /// (smaller end, larger end, tetrahedron, face, next entry) headed per smaller end.
    edges: Vec<(u32, u32, u32, usize, u32)>,
    edge_head: Vec<u32>,
    walk_state: u64,
}

impl Builder {
    fn new(input: &[Point]) -> Self {
        let (lo, hi) = super::point_cloud::bounding_box(input);
        let center = Point::from((lo.coords + hi.coords) / 2.0);
        // A tetrahedron far enough that it never competes with the input's own circumspheres
        // near the object; exact predicates keep the far coordinates harmless.
        let r = (hi - lo).norm().max(1e-9) * 1e3;
        let mut points = input.to_vec();
        points.push(center + r * nalgebra::Vector3::new(1.0, 1.0, 1.0));
        points.push(center + r * nalgebra::Vector3::new(1.0, -1.0, -1.0));
        points.push(center + r * nalgebra::Vector3::new(-1.0, 1.0, -1.0));
        points.push(center + r * nalgebra::Vector3::new(-1.0, -1.0, 1.0));
        let n = input.len() as u32;
        let mut vertices = [n, n + 1, n + 2, n + 3];
        if orient3d(
            coord(&points[vertices[0] as usize]),
            coord(&points[vertices[1] as usize]),
            coord(&points[vertices[2] as usize]),
            coord(&points[vertices[3] as usize]),
        ) < 0.0
        {
            vertices.swap(0, 1);
        }
        Self {
            points,
            tets: vec![Tet {
                vertices,
                neighbors: [NO_TET; 4],
            }],
            alive: vec![true],
            free: Vec::new(),
            input_len: input.len(),
            last: 0,
            duplicates: Vec::new(),
            cavity: Vec::new(),
            in_cavity: vec![false],
            round: 0,
            tested: vec![0],
            tie: vec![0],
            boundary: Vec::new(),
            edges: Vec::new(),
            edge_head: vec![NO_TET; input.len() + 4],
            walk_state: 0x9e37_79b9_7f4a_7c15,
        }
    }

    fn orient(&self, v: [u32; 4]) -> Real {
        orient(&self.points, v)
    }

    /// Finds a tetrahedron containing point `p` (closed), by a stochastic visibility walk.
    fn locate(&mut self, p: u32) -> u32 {
        let mut t = self.last;
        loop {
            let tet = self.tets[t as usize];
            // Start at a pseudo-random face so that the walk cannot cycle.
            self.walk_state ^= self.walk_state << 13;
            self.walk_state ^= self.walk_state >> 7;
            self.walk_state ^= self.walk_state << 17;
            let start = (self.walk_state % 4) as usize;
            let mut moved = false;
            for k in 0..4 {
                let i = (start + k) % 4;
                let mut v = tet.vertices;
                v[i] = p;
                if self.orient(v) < 0.0 && tet.neighbors[i] != NO_TET {
                    t = tet.neighbors[i];
                    moved = true;
                    break;
                }
            }
            if !moved {
                return t;
            }
        }
    }

    fn in_sphere(&self, t: u32, p: u32) -> Real {
        let v = self.tets[t as usize].vertices;
        let c = |i: u32| coord(&self.points[i as usize]);
        insphere(c(v[0]), c(v[1]), c(v[2]), c(v[3]), c(p))
    }

    fn insert(&mut self, p: u32) {
        let start = self.locate(p);
        let pp = self.points[p as usize];
        if self.tets[start as usize]
            .vertices
            .iter()
            .any(|&v| self.points[v as usize] == pp)
        {
            self.duplicates.push(p);
            return;
        }
        // The cavity: every tetrahedron whose circumsphere strictly contains p, grown from the
        // one that contains it (they form a connected, star-shaped region).
        self.round += 1;
        let round = self.round;
        self.cavity.clear();
        self.cavity.push(start);
        self.in_cavity[start as usize] = true;
        let mut next = 0;
        while next < self.cavity.len() {
            let t = self.cavity[next];
            next += 1;
            for n in self.tets[t as usize].neighbors {
                if n == NO_TET || self.in_cavity[n as usize] || self.tested[n as usize] == round {
                    continue;
                }
                let s = self.in_sphere(n, p);
                if s > 0.0 {
                    self.in_cavity[n as usize] = true;
                    self.cavity.push(n);
                } else {
                    self.tested[n as usize] = round;
                    if s == 0.0 {
                        self.tie[n as usize] = round;
                    }
                }
            }
        }
        // A boundary face between a cavity tetrahedron A and an outside one B: p is inside A's
        // circumsphere and, when B's test was strictly negative, strictly outside B's, so p is
        // strictly on A's side of the radical plane of the two spheres, which is the plane of
        // the shared face: the new tetrahedron is positive. Only with ties (p on B's sphere, or
        // B added below untested) may the face be coplanar with p: grow the cavity over such
        // faces until every new tetrahedron has positive volume.
        loop {
            self.boundary.clear();
            let mut grown = false;
            for k in 0..self.cavity.len() {
                let t = self.cavity[k];
                let tet = self.tets[t as usize];
                for i in 0..4 {
                    let n = tet.neighbors[i];
                    if n != NO_TET && self.in_cavity[n as usize] {
                        continue;
                    }
                    let certain = n == NO_TET
                        || (self.tested[n as usize] == round && self.tie[n as usize] != round);
                    let mut v = tet.vertices;
                    v[i] = p;
                    if !certain && self.orient(v) <= 0.0 {
                        self.in_cavity[n as usize] = true;
                        self.cavity.push(n);
                        grown = true;
                    } else {
                        self.boundary.push((tet, t, i));
                    }
                }
            }
            if !grown {
                break;
            }
        }
        // Replace the cavity by the cone from p over its boundary.
        for &t in &self.cavity {
            self.in_cavity[t as usize] = false;
            self.alive[t as usize] = false;
        }
        self.free.extend(self.cavity.iter().copied());
        self.edges.clear();
        let boundary = std::mem::take(&mut self.boundary);
        for &(old, _, i) in &boundary {
            let mut vertices = old.vertices;
            vertices[i] = p;
            let outside = old.neighbors[i];
            let mut neighbors = [NO_TET; 4];
            neighbors[i] = outside;
            let new = self.allocate(Tet {
                vertices,
                neighbors,
            });
            if outside != NO_TET {
                // The outside tetrahedron's face towards the cavity is opposite its one vertex
                // not on the shared face (found by vertex, since cavity slots are being reused).
                let u = &mut self.tets[outside as usize];
                if let Some(j) = (0..4).find(|&j| !vertices.contains(&u.vertices[j])) {
                    u.neighbors[j] = new;
                }
            }
            // Faces through p are opposite the other three vertices; they are paired below by
            // the edge of the boundary face they contain.
            for (j, &[k, l]) in OTHER_TWO[i].iter().enumerate() {
                if j == i {
                    continue;
                }
                let (a, b) = (vertices[k], vertices[l]);
                self.pair_through_edge([a.min(b), a.max(b)], new, j);
            }
            self.last = new;
        }
        for &(a, _, _, _, _) in &self.edges {
            self.edge_head[a as usize] = NO_TET;
        }
        self.boundary = boundary;
    }

    /// Links the new tetrahedron `t`'s face `j` (through the inserted point and `edge`) with
    /// the other new face through `edge`, or records it until that one comes: the cavity's
    /// boundary is a triangulated sphere, so every edge is in exactly two of its faces.
    fn pair_through_edge(&mut self, edge: [u32; 2], t: u32, j: usize) {
        let [a, b] = edge;
        let mut entry = self.edge_head[a as usize];
        while entry != NO_TET {
            let (_, other_end, u, i, next) = self.edges[entry as usize];
            if other_end == b {
                self.tets[t as usize].neighbors[j] = u;
                self.tets[u as usize].neighbors[i] = t;
                return;
            }
            entry = next;
        }
        self.edges.push((a, b, t, j, self.edge_head[a as usize]));
        self.edge_head[a as usize] = (self.edges.len() - 1) as u32;
    }

    fn allocate(&mut self, tet: Tet) -> u32 {
        if let Some(t) = self.free.pop() {
            self.tets[t as usize] = tet;
            self.alive[t as usize] = true;
            t
        } else {
            self.tets.push(tet);
            self.alive.push(true);
            self.in_cavity.push(false);
            self.tested.push(0);
            self.tie.push(0);
            (self.tets.len() - 1) as u32
        }
    }

    /// The tetrahedralization, its live tetrahedra numbered in the order of their vertices'
    /// `ranks`, each with its vertices in ascending order of rank (but for the last two when
    /// that would turn it inside out): the result then depends on the points alone, not on the
    /// order of insertion.
    fn finish(self, ranks: &[u32]) -> Result<Delaunay3, DelaunayError> {
        let live = (self.tets.iter().enumerate())
            .filter(|&(t, _)| self.alive[t])
            .map(|(t, tet)| (*tet, t as u32));
        let tets = numbered(live, self.tets.len(), ranks);
        let input_len = self.input_len;
        let distinct = input_len - self.duplicates.len();
        if distinct < 4 {
            return Err(DelaunayError::TooFewPoints);
        }
        let has_interior = tets
            .iter()
            .any(|t| t.vertices.iter().all(|&v| (v as usize) < input_len));
        if !has_interior {
            return Err(DelaunayError::Coplanar);
        }
        Ok(Delaunay3 {
            points: self.points,
            tets,
            duplicates: self.duplicates,
            input_len,
        })
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// `n` points uniform in the unit cube (a fixture of the geometry tests).
    pub(in crate::geometry) fn random_points(n: usize, seed: u64) -> Vec<Point> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| Point::new(rng.random(), rng.random(), rng.random()))
            .collect()
    }

    /// Every tetrahedron is positively oriented, neighbours are mutual, and no input point is
    /// strictly inside any circumsphere.
    fn assert_delaunay(d: &Delaunay3) {
        let c = |p: &Point| coord(p);
        for (t, tet) in d.tets.iter().enumerate() {
            let [a, b, cc, e] = d.corners(t);
            assert!(
                orient3d(c(&a), c(&b), c(&cc), c(&e)) > 0.0,
                "tet {t} not positive"
            );
            for (i, &n) in tet.neighbors.iter().enumerate() {
                if n == NO_TET {
                    assert!(
                        tet.vertices
                            .iter()
                            .enumerate()
                            .all(|(k, &v)| k == i || d.is_enclosing(v))
                    );
                    continue;
                }
                let back = d.tets[n as usize]
                    .neighbors
                    .iter()
                    .position(|&x| x as usize == t);
                assert!(back.is_some(), "neighbour of {t} not mutual");
                let shared = tet.vertices.iter().enumerate().filter(|&(k, _)| k != i);
                for (_, v) in shared {
                    assert!(d.tets[n as usize].vertices.contains(v));
                }
            }
            for (p, point) in d.points[..d.input_len()].iter().enumerate() {
                if tet.vertices.contains(&(p as u32)) || d.duplicates.contains(&(p as u32)) {
                    continue;
                }
                assert!(
                    insphere(c(&a), c(&b), c(&cc), c(&e), c(point)) <= 0.0,
                    "point {p} inside tet {t}"
                );
            }
        }
    }

    #[test]
    fn random_points_are_tetrahedralized_delaunay() {
        let d = Delaunay3::new(&random_points(300, 7)).unwrap();
        assert_delaunay(&d);
        // Euler: the volume of all tetrahedra is the volume of the enclosing tetrahedron.
        assert!(d.tets.len() > 300);
    }

    #[test]
    fn the_tetrahedra_do_not_depend_on_the_insertion_order() {
        let points = random_points(500, 3);
        let ranks = morton_ranks(&points, &morton_keys(&points));
        let shuffled = Delaunay3::new(&points).unwrap();
        let forwards: Vec<usize> = (0..500).collect();
        let backwards: Vec<usize> = (0..500).rev().collect();
        let in_input_order = Delaunay3::inserted_in(&points, &forwards, &ranks).unwrap();
        let reversed = Delaunay3::inserted_in(&points, &backwards, &ranks).unwrap();
        assert_eq!(shuffled.tets, in_input_order.tets);
        assert_eq!(shuffled.tets, reversed.tets);
    }

    #[test]
    fn the_same_points_listed_in_another_order_give_the_same_tetrahedra() {
        let points = random_points(500, 4);
        let listed: Vec<usize> = (0..500).map(|i| (i * 7 + 3) % 500).collect();
        let relisted: Vec<Point> = listed.iter().map(|&i| points[i]).collect();
        let d = Delaunay3::new(&points).unwrap();
        let e = Delaunay3::new(&relisted).unwrap();
        // Vertex v of `e` is point listed[v] of `d` (the enclosing vertices stay last).
        let back = |v: u32| match listed.get(v as usize) {
            Some(&i) => i as u32,
            None => v,
        };
        let mapped: Vec<Tet> = e
            .tets
            .iter()
            .map(|t| Tet {
                vertices: t.vertices.map(back),
                neighbors: t.neighbors,
            })
            .collect();
        assert_eq!(d.tets, mapped);
    }

    #[test]
    fn a_grid_with_many_cospherical_points_is_handled() {
        let mut points = Vec::new();
        for i in 0..5 {
            for j in 0..5 {
                for k in 0..5 {
                    points.push(Point::new(i as Real, j as Real, k as Real));
                }
            }
        }
        let d = Delaunay3::new(&points).unwrap();
        assert_delaunay(&d);
    }

    #[test]
    fn duplicates_are_skipped_and_reported() {
        let mut points = random_points(50, 1);
        points.push(points[3]);
        points.push(points[3]);
        let d = Delaunay3::new(&points).unwrap();
        assert_eq!(d.duplicates.len(), 2);
        assert_delaunay(&d);
    }

    #[test]
    fn coplanar_and_tiny_inputs_are_errors() {
        let flat: Vec<Point> = (0..20)
            .map(|i| Point::new(i as Real, (i * i % 7) as Real, 0.0))
            .collect();
        assert_eq!(Delaunay3::new(&flat).unwrap_err(), DelaunayError::Coplanar);
        assert_eq!(
            Delaunay3::new(&flat[..3]).unwrap_err(),
            DelaunayError::TooFewPoints
        );
        let same = vec![Point::new(1.0, 2.0, 3.0); 10];
        assert_eq!(
            Delaunay3::new(&same).unwrap_err(),
            DelaunayError::TooFewPoints
        );
    }

    #[test]
    fn qhull_agrees_wherever_its_tetrahedra_are_exactly_delaunay() {
        // qhull (Quickhull on the lifted points) is the reference: the tetrahedra that use no
        // enclosing vertex must be its tetrahedra, but for the few near-ties that qhull
        // resolves with a tolerance, where its choice fails the exact empty-sphere test.
        let points = random_points(500, 3);
        let d = Delaunay3::new(&points).unwrap();
        let mut ours: Vec<[u32; 4]> = d
            .tets
            .iter()
            .filter(|t| t.vertices.iter().all(|&v| !d.is_enclosing(v)))
            .map(|t| {
                let mut v = t.vertices;
                v.sort_unstable();
                v
            })
            .collect();
        ours.sort_unstable();
        let qh = qhull_enhanced::Qh::new_delaunay(points.iter().map(|p| [p.x, p.y, p.z])).unwrap();
        let mut theirs: Vec<[u32; 4]> = qh
            .simplices()
            .filter(|f| !f.upper_delaunay())
            .map(|f| {
                let mut v = [0u32; 4];
                for (k, vertex) in f.vertices().unwrap().iter().enumerate().take(4) {
                    v[k] = vertex.index(&qh).unwrap() as u32;
                }
                v.sort_unstable();
                v
            })
            .collect();
        theirs.sort_unstable();
        let missing: Vec<_> = ours
            .iter()
            .filter(|t| theirs.binary_search(t).is_err())
            .collect();
        // Where the two differ, qhull's tetrahedra violate the empty-sphere rule under exact
        // arithmetic (its facet merging resolves near-ties with a tolerance), and ours do not.
        let c = |i: u32| coord(&points[i as usize]);
        let violates = |t: &[u32; 4]| {
            let mut t = *t;
            if orient3d(c(t[0]), c(t[1]), c(t[2]), c(t[3])) < 0.0 {
                t.swap(0, 1);
            }
            (0..points.len() as u32)
                .filter(|p| !t.contains(p))
                .any(|p| insphere(c(t[0]), c(t[1]), c(t[2]), c(t[3]), c(p)) > 0.0)
        };
        let extra: Vec<_> = theirs
            .iter()
            .filter(|t| ours.binary_search(t).is_err())
            .collect();
        assert!(
            missing.iter().all(|t| !violates(t)),
            "a tetrahedron of ours is not Delaunay"
        );
        assert!(
            extra.iter().all(|t| violates(t)),
            "qhull has a Delaunay tetrahedron we lack"
        );
        assert!(
            extra.len() * 50 < theirs.len(),
            "{} of {} differ",
            extra.len(),
            theirs.len()
        );
    }
}
