//! The distance from the origin to the nearest facet of the convex hull of a small set of
//! points in 6-D wrench space (the Grasp Wrench Space of paper section IV-A, the quantity
//! eps_L1 of SPEC.md step 12).
//!
//! A Quickhull (Barber, Dobkin & Huhdanpaa 1996, the paper's ref. [17]) written for what the
//! grasp scorer needs: at most [`MAX_POINTS`] points (5 contacts × 8 cone edges = 40), `f64`,
//! simplicial facets, outside sets as bit masks, a reusable workspace so that scoring a
//! triplet allocates nothing after warm-up. Qhull itself measured 1.1 ms for 24 points; this
//! takes a few tens of microseconds.
//!
//! Friction cones make the input degenerate on purpose: the 8 wrenches of one contact lie in
//! one 2-D affine plane (they are a linear image of a planar octagon), so hull facets are
//! often not simplices and many simplicial facets share a hyperplane. That is harmless here:
//! a point within `tol` of a facet's hyperplane is treated as on it (not visible), so a
//! non-simplicial facet is kept as several coplanar simplices with the same hyperplane, and
//! the minimum over hyperplanes — the only thing asked for — is unchanged.

use std::cell::RefCell;

/// Dimension of wrench space (3 force + 3 torque components).
pub const DIM: usize = 6;
/// The most points [`origin_facet_distance`] accepts (outside sets are `u64` masks).
pub const MAX_POINTS: usize = 64;

/// A point of wrench space.
pub type Wrench = [f64; DIM];

/// What the hull says about the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HullDistance {
    /// The hull is full-dimensional; `min_offset` is the smallest signed distance of the
    /// origin below a facet hyperplane (positive: the origin is inside), `facets` how many
    /// simplicial facets the hull has.
    Full { min_offset: f64, facets: usize },
    /// The points span less than 6 dimensions (for example two point contacts): no
    /// interior, no force closure.
    Flat,
    /// Rounding produced a degenerate facet; the caller may retry with jittered input.
    /// Never seen on friction-cone input in the tests, kept so nothing panics.
    NumericalFailure,
}

#[derive(Debug, Clone)]
struct Facet {
    vertices: [u8; DIM],
    /// Unit outward normal.
    normal: Wrench,
    /// `normal · x = offset` on the facet, `< offset` inside.
    offset: f64,
    /// `neighbours[k]` shares the ridge opposite `vertices[k]`.
    neighbours: [u32; DIM],
    /// Points strictly above this facet and assigned to it.
    outside: u64,
    /// The farthest of them and its distance (meaningful when `outside != 0`).
    furthest: (u8, f64),
    alive: bool,
    visited: u32,
}

impl Facet {
    /// A live facet with no outside points assigned yet.
    fn new(vertices: [u8; DIM], normal: Wrench, offset: f64, neighbours: [u32; DIM]) -> Self {
        Self {
            vertices,
            normal,
            offset,
            neighbours,
            outside: 0,
            furthest: (0, 0.0),
            alive: true,
            visited: 0,
        }
    }
}

/// Reusable buffers: one per thread, so scoring in parallel needs no locking.
#[derive(Default)]
struct Workspace {
    facets: Vec<Facet>,
    visible: Vec<u32>,
    stack: Vec<u32>,
    /// Facets that were given outside points, to grow from (stale entries are skipped).
    pending: Vec<u32>,
    horizon: Vec<(u32, usize)>,
    new_facets: Vec<u32>,
    /// Open-addressing table matching ridges through the apex: (stamp, key, facet, slot).
    ridge_table: Vec<(u32, u64, u32, u8)>,
    ridge_stamp: u32,
    epoch: u32,
}

/// Smallest size of the ridge table (a power of two; it grows to stay at most half full).
const RIDGE_TABLE: usize = 1024;

thread_local! {
    static WORKSPACE: RefCell<Workspace> = RefCell::new(Workspace::default());
}

fn dot(a: &Wrench, b: &Wrench) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}

fn sub(a: &Wrench, b: &Wrench) -> Wrench {
    std::array::from_fn(|i| a[i] - b[i])
}

/// The distance tolerance for `points`: below it a point counts as on a hyperplane. Scaled
/// with the data so that the answer does not depend on units (torques are divided by ρ, so
/// wrenches are O(1) for any object size, but μ scales the tangential part).
pub fn tolerance(points: &[Wrench]) -> f64 {
    let scale = points.iter().flatten().fold(0.0f64, |m, c| m.max(c.abs()));
    1e-11 * scale.max(f64::MIN_POSITIVE)
}

/// The unit normal of the hyperplane through six points (any sign) and its offset, or `None`
/// when they are affinely dependent beyond `tol`.
fn hyperplane(points: &[Wrench], vertices: &[u8; DIM], tol: f64) -> Option<(Wrench, f64)> {
    let base = &points[vertices[0] as usize];
    let mut m = [[0.0; DIM]; DIM - 1];
    for (row, &v) in m.iter_mut().zip(&vertices[1..]) {
        *row = sub(&points[v as usize], base);
    }
    // Gaussian elimination with full pivoting on the 5 × 6 matrix of edge vectors; the
    // column left without a pivot is the free variable of the null vector.
    let mut cols: [usize; DIM] = [0, 1, 2, 3, 4, 5];
    for step in 0..DIM - 1 {
        let (mut pr, mut pc, mut best) = (step, step, 0.0);
        for (r, row) in m.iter().enumerate().skip(step) {
            for c in step..DIM {
                let a = row[cols[c]].abs();
                if a > best {
                    (pr, pc, best) = (r, c, a);
                }
            }
        }
        if best <= tol {
            return None;
        }
        m.swap(step, pr);
        cols.swap(step, pc);
        let pivot_col = cols[step];
        let pivot = m[step][pivot_col];
        let pivot_row = m[step];
        for row in m.iter_mut().skip(step + 1) {
            let factor = row[pivot_col] / pivot;
            if factor != 0.0 {
                for c in 0..DIM {
                    row[c] -= factor * pivot_row[c];
                }
            }
        }
    }
    let mut n = [0.0; DIM];
    n[cols[DIM - 1]] = 1.0;
    for step in (0..DIM - 1).rev() {
        let row = &m[step];
        let mut s = 0.0;
        for &c in &cols[step + 1..] {
            s += row[c] * n[c];
        }
        n[cols[step]] = -s / row[cols[step]];
    }
    let len = dot(&n, &n).sqrt();
    if !(len.is_finite() && len > 0.0) {
        return None;
    }
    n.iter_mut().for_each(|c| *c /= len);
    // The mean over the vertices is a slightly better offset than any single one.
    let offset = vertices
        .iter()
        .map(|&v| dot(&n, &points[v as usize]))
        .sum::<f64>()
        / DIM as f64;
    Some((n, offset))
}

/// The smallest distance from the origin to a facet hyperplane of the convex hull of
/// `points` (at most [`MAX_POINTS`], any number ≥ 1), signed: positive when the origin lies
/// inside every facet's half-space.
///
/// # Panics
/// When more than [`MAX_POINTS`] points are given (callers pass at most 40).
pub fn origin_facet_distance(points: &[Wrench]) -> HullDistance {
    assert!(points.len() <= MAX_POINTS, "at most {MAX_POINTS} points");
    WORKSPACE.with(|ws| quickhull(points, &mut ws.borrow_mut()))
}

/// Seven affinely independent points, chosen greedily (each farthest from the span of the
/// previous ones), or `None` when the points span fewer than six dimensions.
fn initial_simplex(points: &[Wrench], tol: f64) -> Option<[u8; DIM + 1]> {
    let mut chosen = [0u8; DIM + 1];
    // Start from the two points farthest apart along the first point's farthest direction.
    let far = |from: &Wrench| {
        (0..points.len())
            .map(|i| (i, dot(&sub(&points[i], from), &sub(&points[i], from))))
            .fold((0, -1.0), |b, c| if c.1 > b.1 { c } else { b })
            .0
    };
    let a = far(&points[0]);
    let b = far(&points[a]);
    chosen[0] = a as u8;
    chosen[1] = b as u8;
    let origin = points[a];
    let mut basis: Vec<Wrench> = Vec::with_capacity(DIM);
    let add = |basis: &mut Vec<Wrench>, v: Wrench| -> f64 {
        let mut r = v;
        for _ in 0..2 {
            // Twice for numerical orthogonality (classical Gram–Schmidt, reorthogonalised).
            for q in basis.iter() {
                let d = dot(&r, q);
                r.iter_mut().zip(q).for_each(|(x, y)| *x -= d * y);
            }
        }
        let len = dot(&r, &r).sqrt();
        if len > tol {
            basis.push(r.map(|x| x / len));
        }
        len
    };
    if add(&mut basis, sub(&points[b], &origin)) <= tol {
        return None;
    }
    for slot in chosen.iter_mut().skip(2) {
        let residual = |p: &Wrench| {
            let mut r = sub(p, &origin);
            for q in &basis {
                let d = dot(&r, q);
                r.iter_mut().zip(q).for_each(|(x, y)| *x -= d * y);
            }
            dot(&r, &r)
        };
        let (best, _) = (0..points.len())
            .map(|i| (i, residual(&points[i])))
            .fold((0, -1.0), |b, c| if c.1 > b.1 { c } else { b });
        if add(&mut basis, sub(&points[best], &origin)) <= tol {
            return None;
        }
        *slot = best as u8;
    }
    Some(chosen)
}

fn quickhull(points: &[Wrench], ws: &mut Workspace) -> HullDistance {
    if points.len() < DIM + 1 {
        return HullDistance::Flat;
    }
    let tol = tolerance(points);
    let Some(simplex) = initial_simplex(points, tol) else {
        return HullDistance::Flat;
    };
    let mut interior = [0.0; DIM];
    for &v in &simplex {
        interior
            .iter_mut()
            .zip(&points[v as usize])
            .for_each(|(c, p)| *c += p / (DIM + 1) as f64);
    }

    ws.facets.clear();
    // Facet i omits simplex vertex i; the facet across the ridge opposite a vertex v (of
    // facet i) is the one omitting v.
    for omit in 0..=DIM {
        let mut vertices = [0u8; DIM];
        let mut neighbours = [0u32; DIM];
        let mut k = 0;
        for (j, &v) in simplex.iter().enumerate() {
            if j != omit {
                vertices[k] = v;
                neighbours[k] = j as u32;
                k += 1;
            }
        }
        let Some((mut normal, mut offset)) = hyperplane(points, &vertices, tol) else {
            return HullDistance::Flat;
        };
        if dot(&normal, &interior) > offset {
            normal.iter_mut().for_each(|c| *c = -*c);
            offset = -offset;
        }
        ws.facets
            .push(Facet::new(vertices, normal, offset, neighbours));
    }

    // Outside sets: each point goes to a facet it is above.
    let in_simplex = simplex.iter().fold(0u64, |m, &v| m | 1 << v);
    let all: u64 = if points.len() == 64 {
        u64::MAX
    } else {
        (1u64 << points.len()) - 1
    };
    ws.pending.clear();
    assign(
        points,
        &mut ws.facets,
        &mut ws.pending,
        all & !in_simplex,
        &(0..=DIM as u32).collect::<Vec<_>>(),
        tol,
    );

    // Each step inserts one point for good, so there are at most `points.len()` steps; the
    // cap turns any bookkeeping bug into a typed failure instead of a hang.
    for _ in 0..=points.len() {
        // Quickhull: take a live facet with a non-empty outside set and grow the hull to its
        // farthest point (farthest-first keeps new facets well shaped).
        let mut pick = None;
        while let Some(fi) = ws.pending.pop() {
            let f = &ws.facets[fi as usize];
            if f.alive && f.outside != 0 {
                pick = Some((fi, f.furthest.0 as usize));
                break;
            }
        }
        let Some((start, apex)) = pick else {
            return finish(points, ws, &interior, tol);
        };
        let apex_point = points[apex];

        // Visible facets: a connected region grown from `start` (connectivity guards against
        // rounding splitting the region).
        ws.epoch += 1;
        let epoch = ws.epoch;
        ws.visible.clear();
        ws.stack.clear();
        ws.stack.push(start);
        ws.facets[start as usize].visited = epoch;
        ws.horizon.clear();
        while let Some(fi) = ws.stack.pop() {
            ws.visible.push(fi);
            let neighbours = ws.facets[fi as usize].neighbours;
            for (k, &ni) in neighbours.iter().enumerate() {
                let n = &ws.facets[ni as usize];
                if n.visited == epoch {
                    continue;
                }
                if dot(&n.normal, &apex_point) - n.offset > tol {
                    ws.facets[ni as usize].visited = epoch;
                    ws.stack.push(ni);
                } else {
                    ws.horizon.push((fi, k));
                }
            }
        }
        // A horizon entry may name a facet that later turned out visible through another
        // path; those are not horizon ridges.
        let visible_mark = epoch;
        let mut orphaned = 0u64;
        for &fi in &ws.visible {
            orphaned |= ws.facets[fi as usize].outside;
        }
        orphaned &= !(1u64 << apex);

        ws.new_facets.clear();
        // At most half full, so that probing always ends (five ridges per new facet).
        let needed = (10 * ws.horizon.len()).next_power_of_two().max(RIDGE_TABLE);
        if ws.ridge_table.len() < needed {
            ws.ridge_table = vec![(0, 0, 0, 0); needed];
            ws.ridge_stamp = 0;
        }
        ws.ridge_stamp = ws.ridge_stamp.wrapping_add(1);
        if ws.ridge_stamp == 0 {
            ws.ridge_table.iter_mut().for_each(|e| e.0 = 0);
            ws.ridge_stamp = 1;
        }
        let stamp = ws.ridge_stamp;
        let horizon = std::mem::take(&mut ws.horizon);
        for &(fi, k) in &horizon {
            let f = &ws.facets[fi as usize];
            let across = f.neighbours[k];
            if ws.facets[across as usize].visited == visible_mark {
                continue;
            }
            let mut vertices = f.vertices;
            vertices[k] = apex as u8;
            let derived = cone_facet_plane(
                points,
                &vertices,
                &f.normal,
                &ws.facets[across as usize].normal,
                k,
                tol,
            );
            let Some((mut normal, mut offset)) =
                derived.or_else(|| hyperplane(points, &vertices, tol))
            else {
                ws.horizon = horizon;
                return HullDistance::NumericalFailure;
            };
            if dot(&normal, &interior) > offset {
                normal.iter_mut().for_each(|c| *c = -*c);
                offset = -offset;
            }
            let id = ws.facets.len() as u32;
            let mut neighbours = [u32::MAX; DIM];
            neighbours[k] = across;
            // The facet across the horizon now borders the new facet instead of `fi`.
            let other = &mut ws.facets[across as usize];
            if let Some(slot) = other.neighbours.iter().position(|&x| x == fi) {
                other.neighbours[slot] = id;
            }
            ws.facets
                .push(Facet::new(vertices, normal, offset, neighbours));
            ws.new_facets.push(id);
            // Ridges through the apex: the new facet minus one of its other vertices. Two new
            // facets sharing one are neighbours; the key is the ridge's vertex set as a mask.
            let mask = vertices.iter().fold(0u64, |m, &v| m | 1 << v);
            for (j, &dropped) in vertices.iter().enumerate() {
                if j == k {
                    continue;
                }
                let key = mask & !(1u64 << dropped);
                let table_mask = ws.ridge_table.len() - 1;
                let mut h = (key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) as usize & table_mask;
                loop {
                    let entry = ws.ridge_table[h];
                    if entry.0 != stamp {
                        ws.ridge_table[h] = (stamp, key, id, j as u8);
                        break;
                    }
                    if entry.1 == key {
                        let (other, other_slot) = (entry.2, entry.3 as usize);
                        ws.facets[id as usize].neighbours[j] = other;
                        ws.facets[other as usize].neighbours[other_slot] = id;
                        // Leave the entry: a third facet on one ridge is caught below.
                        break;
                    }
                    h = (h + 1) & table_mask;
                }
            }
        }
        ws.horizon = horizon;
        if ws
            .new_facets
            .iter()
            .any(|&f| ws.facets[f as usize].neighbours.contains(&u32::MAX))
        {
            return HullDistance::NumericalFailure;
        }
        for &fi in &ws.visible {
            ws.facets[fi as usize].alive = false;
            ws.facets[fi as usize].outside = 0;
        }
        let new_facets = std::mem::take(&mut ws.new_facets);
        assign(
            points,
            &mut ws.facets,
            &mut ws.pending,
            orphaned,
            &new_facets,
            tol,
        );
        ws.new_facets = new_facets;
    }

    HullDistance::NumericalFailure
}

/// The answer from a finished hull.
fn finish(points: &[Wrench], ws: &Workspace, interior: &Wrench, tol: f64) -> HullDistance {
    // Hyperplanes derived from their neighbours' carry a little rounding: recompute from
    // the vertices those that could be the nearest, and take the minimum of those.
    let mut approx_min = f64::INFINITY;
    let mut facets = 0;
    for f in ws.facets.iter().filter(|f| f.alive) {
        approx_min = approx_min.min(f.offset);
        facets += 1;
    }
    let mut min_offset = f64::INFINITY;
    for f in ws
        .facets
        .iter()
        .filter(|f| f.alive && f.offset <= approx_min + RECHECK_BAND * (1.0 + approx_min.abs()))
    {
        let offset = match hyperplane(points, &f.vertices, tol) {
            Some((mut normal, mut offset)) => {
                if dot(&normal, interior) > offset {
                    normal.iter_mut().for_each(|c| *c = -*c);
                    offset = -offset;
                }
                offset
            }
            None => f.offset,
        };
        min_offset = min_offset.min(offset);
    }
    HullDistance::Full { min_offset, facets }
}

/// Facets whose derived offset is this close to the smallest are recomputed exactly.
const RECHECK_BAND: f64 = 1e-6;

/// The hyperplane of a new facet (a horizon ridge plus the apex) from the two facets that
/// met at the ridge: the ridge's directions are orthogonal to both of their normals `nf`
/// and `ng`, so the new normal lies in span(nf, ng) and is orthogonal to apex − ridge:
/// n ∝ (ng · d) nf − (nf · d) ng. A few dozen flops instead of an elimination. `None` when
/// the two normals are (nearly) parallel (a flat ridge between coplanar facets) or the
/// result does not fit apex and ridge to `tol / 8`; the caller then eliminates. Drift is
/// bounded: the facets that decide eps are recomputed from their vertices at the end.
fn cone_facet_plane(
    points: &[Wrench],
    vertices: &[u8; DIM],
    nf: &Wrench,
    ng: &Wrench,
    apex_slot: usize,
    tol: f64,
) -> Option<(Wrench, f64)> {
    let cos = dot(nf, ng);
    if 1.0 - cos.abs() < 1e-6 {
        return None;
    }
    let apex = &points[vertices[apex_slot] as usize];
    let on_ridge = &points[vertices[(apex_slot + 1) % DIM] as usize];
    let d = sub(apex, on_ridge);
    let (a, b) = (dot(ng, &d), dot(nf, &d));
    let mut n: Wrench = std::array::from_fn(|i| a * nf[i] - b * ng[i]);
    let len = dot(&n, &n).sqrt();
    if !(len.is_finite() && len > 0.0) {
        return None;
    }
    n.iter_mut().for_each(|c| *c /= len);
    // The apex and the ridge are on the plane by construction; their two offsets differ only
    // by rounding in n, which this checks against `tol / 8`.
    let (at_apex, at_ridge) = (dot(&n, apex), dot(&n, on_ridge));
    if (at_apex - at_ridge).abs() > tol / 8.0 {
        return None;
    }
    Some((n, 0.5 * (at_apex + at_ridge)))
}

/// Gives each point of `mask` to the first facet of `candidates` it lies above; points
/// above none (inside or on the hull) are dropped for good.
fn assign(
    points: &[Wrench],
    facets: &mut [Facet],
    pending: &mut Vec<u32>,
    mask: u64,
    candidates: &[u32],
    tol: f64,
) {
    let mut bits = mask;
    while bits != 0 {
        let p = bits.trailing_zeros() as usize;
        bits &= bits - 1;
        // Any facet the point is above will do (Quickhull's rule); the first keeps it cheap.
        let mut best: Option<(u32, f64)> = None;
        for &fi in candidates {
            let f = &facets[fi as usize];
            let d = dot(&f.normal, &points[p]) - f.offset;
            if d > tol {
                best = Some((fi, d));
                break;
            }
        }
        if let Some((fi, d)) = best {
            let f = &mut facets[fi as usize];
            if f.outside == 0 {
                pending.push(fi);
                f.furthest = (p as u8, d);
            } else if d > f.furthest.1 {
                f.furthest = (p as u8, d);
            }
            f.outside |= 1 << p;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cross_polytope(scale: f64) -> Vec<Wrench> {
        let mut points = Vec::new();
        for i in 0..DIM {
            for s in [-1.0, 1.0] {
                let mut p = [0.0; DIM];
                p[i] = s * scale;
                points.push(p);
            }
        }
        points
    }

    #[test]
    fn the_cross_polytope_has_64_facets_at_distance_one_over_root_six() {
        let HullDistance::Full { min_offset, facets } = origin_facet_distance(&cross_polytope(2.0))
        else {
            panic!("not full-dimensional");
        };
        assert_eq!(facets, 64);
        assert!((min_offset - 2.0 / 6f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn the_hypercube_is_triangulated_and_its_facets_are_at_half_the_side() {
        let points: Vec<Wrench> = (0..64)
            .map(|b: u32| std::array::from_fn(|i| if b >> i & 1 == 1 { 0.5 } else { -0.5 }))
            .collect();
        let HullDistance::Full { min_offset, .. } = origin_facet_distance(&points) else {
            panic!("not full-dimensional");
        };
        assert!((min_offset - 0.5).abs() < 1e-12);
    }

    #[test]
    fn points_in_a_hyperplane_are_flat() {
        let points: Vec<Wrench> = (0..20)
            .map(|i| {
                [
                    i as f64,
                    (i * i) as f64,
                    1.0,
                    (i % 3) as f64,
                    (i % 5) as f64,
                    0.0,
                ]
            })
            .collect();
        assert_eq!(origin_facet_distance(&points), HullDistance::Flat);
    }

    #[test]
    fn an_origin_outside_gives_a_negative_offset() {
        let points: Vec<Wrench> = cross_polytope(1.0)
            .into_iter()
            .map(|mut p| {
                p[0] += 3.0;
                p
            })
            .collect();
        let HullDistance::Full { min_offset, .. } = origin_facet_distance(&points) else {
            panic!()
        };
        assert!(min_offset < 0.0);
    }
}
