//! Creases put back (issue 30; `docs/method.md`, *Mesh*, "Creases put back"): a mesh through
//! samples a spacing apart cuts every sharp edge of the object with a chamfer, a strip of
//! faces from the samples on one side of the edge to those on the other. Where the samples
//! have measured normals, the edge itself is known: it is where their tangent planes meet.
//! Each mesh edge whose two ends' normals turn by more than [`CREASE_ANGLE`] is split at the
//! point of that line nearest to its midpoint, which turns the chamfer back into the two faces
//! it cut across. At a wall's concave foot, the chamfers of the 2 mm tray of
//! `tests/thin_walls.rs` filled most of the volume it had too much.

use crate::geometry::{Point, Real, TriMesh, Vector};

/// The turn between two vertices' normals beyond which the edge between them crosses a
/// crease: 45°, halfway between a flat face and a right-angled edge.
const CREASE_ANGLE: Real = std::f64::consts::FRAC_PI_4;

/// How far a vertex's normal may turn from a neighbour's for the two to lie on one flat
/// face: 20°.
const FLAT_ANGLE: Real = std::f64::consts::PI / 9.0;

/// How far from an edge's midpoint, in edge lengths, its crease point may lie. A right-angled
/// chamfer's corner lies half its length away; farther points are where the tangent planes
/// meet far from the edge, as they do across a thin wall.
const MAX_REACH: Real = 1.0;

/// Splits every edge of `mesh` that crosses a crease at its crease point, where none of the
/// four faces the split makes turns against the two it replaces. `normals` are the
/// samples' outward normals (zero where unknown), vertex v being sample `vertex_source[v]`;
/// each new vertex is listed as the sample of the edge's end nearer to it.
///
/// A split refused because it would fold a face over is often made once the edges beside it
/// are split, so the mesh's own edges that are left are passed over until a pass splits
/// none (the 2 mm tray of `tests/thin_walls.rs`: +11.9 % after one pass, +6.4 % after the
/// last). A split removes only its own edge and adds only edges that end at its crease
/// point, which run along the crease or to it and are left.
pub fn put_back(mesh: &mut TriMesh, vertex_source: &mut Vec<u32>, normals: &[Vector]) {
    let mut edges: Vec<(u32, u32)> = (mesh.faces.iter())
        .flat_map(|&[a, b, c]| [(a, b), (b, c), (c, a)])
        .filter(|&(u, w)| u < w)
        .collect();
    edges.sort_unstable();
    edges.dedup();
    let mut faces_of = mesh.vertex_faces();
    loop {
        let before = edges.len();
        edges.retain(|&(u, w)| !split_at_crease(mesh, vertex_source, &mut faces_of, normals, u, w));
        if edges.len() == before {
            return;
        }
    }
}

/// Splits the edge `u`–`w` at its crease point when it crosses a crease (see [`put_back`]),
/// keeping `faces_of`, every vertex's faces, up to date. Whether it did.
fn split_at_crease(
    mesh: &mut TriMesh,
    vertex_source: &mut Vec<u32>,
    faces_of: &mut Vec<Vec<u32>>,
    normals: &[Vector],
    u: u32,
    w: u32,
) -> bool {
    let normal_of =
        |v: u32, source: &[u32]| (normals[source[v as usize] as usize]).try_normalize(0.0);
    let (min_cos, min_flat) = (CREASE_ANGLE.cos(), FLAT_ANGLE.cos());
    let (Some(nu), Some(nw)) = (normal_of(u, vertex_source), normal_of(w, vertex_source)) else {
        return false;
    };
    if nu.dot(&nw) >= min_cos {
        return false;
    }
    let (pu, pw) = (mesh.vertices[u as usize], mesh.vertices[w as usize]);
    // A crease lies between two flat faces: each end has a neighbour beyond it, away from
    // the other end, that shares its normal. Where the normals turn from every vertex to
    // the next, the surface is round, sampled too coarsely for its curvature.
    let flat_beyond = |v: u32, nv: Vector, other: Point| {
        let pv = mesh.vertices[v as usize];
        (faces_of[v as usize].iter())
            .flat_map(|&f| mesh.faces[f as usize])
            .filter(|&n| n != v)
            .any(|n| {
                let away = (mesh.vertices[n as usize] - pv).dot(&(other - pv)) < 0.0;
                let flat = normal_of(n, vertex_source).is_some_and(|nn| nn.dot(&nv) >= min_flat);
                away && flat
            })
    };
    if !(flat_beyond(u, nu, pw) && flat_beyond(w, nw, pu)) {
        return false;
    }
    let Some(c) = crease_point(pu, nu, pw, nw) else {
        return false;
    };
    let Some([(f, x), (g, y)]) = faces_across(mesh, faces_of, u, w) else {
        return false;
    };
    // f is [u, w, x] and g is [w, u, y], up to rotation; v is the crease point. The split
    // must not fold a face over against the surface.
    let v = mesh.vertices.len() as u32;
    let split = [[u, v, x], [v, w, x]];
    let other = [[w, v, y], [v, u, y]];
    let at = |v: u32| match v as usize == mesh.vertices.len() {
        true => c,
        false => mesh.vertices[v as usize],
    };
    // The surface's direction at the edge: the two faces' unit normals summed.
    let along = mesh.face_normal(f) + mesh.face_normal(g);
    let faces_along = split.iter().chain(&other).all(|&face| {
        let [a, b, d] = face.map(at);
        (b - a).cross(&(d - a)).dot(&along) > 0.0
    });
    if !faces_along {
        return false;
    }
    mesh.vertices.push(c);
    let nearer = match (c - pu).norm() <= (c - pw).norm() {
        true => u,
        false => w,
    };
    vertex_source.push(vertex_source[nearer as usize]);
    let (f2, g2) = (mesh.faces.len() as u32, mesh.faces.len() as u32 + 1);
    mesh.faces[f] = split[0];
    mesh.faces[g] = other[0];
    mesh.faces.extend([split[1], other[1]]);
    // u keeps f and trades g for g2; w keeps g and trades f for f2; x gains f2, y gains g2.
    let mut trade = |v: u32, old: usize, new: u32| {
        let of_v = &mut faces_of[v as usize];
        of_v.retain(|&h| h != old as u32);
        of_v.push(new);
    };
    trade(u, g, g2);
    trade(w, f, f2);
    faces_of[x as usize].push(f2);
    faces_of[y as usize].push(g2);
    faces_of.push(vec![f as u32, f2, g as u32, g2]);
    true
}

/// The point nearest to the midpoint of `pu`–`pw` on the line where the planes through `pu`
/// normal to `nu` and through `pw` normal to `nw` (unit vectors) meet, if it lies within
/// [`MAX_REACH`] edge lengths of the midpoint.
fn crease_point(pu: Point, nu: Vector, pw: Point, nw: Vector) -> Option<Point> {
    let m = pu + (pw - pu) / 2.0;
    // m + a nu + b nw on both planes: [1 k; k 1] [a b]ᵀ = [nu·(pu − m), nw·(pw − m)]ᵀ.
    let k = nu.dot(&nw);
    let det = 1.0 - k * k;
    if det < 1e-6 {
        return None;
    }
    let (ru, rw) = (nu.dot(&(pu - m)), nw.dot(&(pw - m)));
    let a = (ru - k * rw) / det;
    let b = (rw - k * ru) / det;
    let c = m + nu * a + nw * b;
    ((c - m).norm() <= MAX_REACH * (pw - pu).norm()).then_some(c)
}

/// The two faces of `mesh` on the edge `u`–`w`, each with its third vertex: the one that runs
/// u → w first, the one that runs w → u second. None unless there are exactly these two.
fn faces_across(
    mesh: &TriMesh,
    faces_of: &[Vec<u32>],
    u: u32,
    w: u32,
) -> Option<[(usize, u32); 2]> {
    let (mut forward, mut backward) = (None, None);
    let mut count = 0;
    for &f in &faces_of[u as usize] {
        let face = mesh.faces[f as usize];
        let Some(i) = face.iter().position(|&v| v == u) else {
            continue;
        };
        let (next, prev) = (face[(i + 1) % 3], face[(i + 2) % 3]);
        if next == w {
            forward = Some((f as usize, prev));
            count += 1;
        } else if prev == w {
            backward = Some((f as usize, next));
            count += 1;
        }
    }
    match (count, forward, backward) {
        (2, Some(f), Some(g)) => Some([f, g]),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::MassProperties;

    /// A unit cube's corner cut by a chamfer: the solid x, y, z ∈ [0, 1] with the edge
    /// along z at x = y = 1 cut off by the plane x + y = 1.5.
    fn chamfered_cube() -> (TriMesh, Vec<Vector>) {
        let p = |x, y, z| Point::new(x, y, z);
        let vertices = vec![
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(1.0, 0.5, 0.0),
            p(0.5, 1.0, 0.0),
            p(0.0, 1.0, 0.0),
            p(0.0, 0.0, 1.0),
            p(1.0, 0.0, 1.0),
            p(1.0, 0.5, 1.0),
            p(0.5, 1.0, 1.0),
            p(0.0, 1.0, 1.0),
        ];
        let faces = vec![
            // Bottom (z = 0) and top (z = 1) pentagons, fanned from vertex 0 and 5.
            [0, 2, 1],
            [0, 3, 2],
            [0, 4, 3],
            [5, 6, 7],
            [5, 7, 8],
            [5, 8, 9],
            // x = 0, y = 0, x = 1, y = 1 and the chamfer.
            [0, 5, 9],
            [0, 9, 4],
            [0, 1, 6],
            [0, 6, 5],
            [1, 2, 7],
            [1, 7, 6],
            [3, 4, 9],
            [3, 9, 8],
            [2, 3, 8],
            [2, 8, 7],
        ];
        // The vertices on the x = 1 and y = 1 faces carry those faces' normals; 0 and 5,
        // on the axis, have none.
        let mesh = TriMesh::new(vertices, faces);
        let mut normals = vec![Vector::zeros(); mesh.vertices.len()];
        for v in [1, 2, 6, 7] {
            normals[v] = Vector::x();
        }
        for v in [3, 4, 8, 9] {
            normals[v] = Vector::y();
        }
        (mesh, normals)
    }

    #[test]
    fn a_chamfer_between_measured_faces_is_split_back_into_its_edge() {
        let (mut mesh, normals) = chamfered_cube();
        let mut source: Vec<u32> = (0..mesh.vertices.len() as u32).collect();
        let before = MassProperties::of(&mesh).unwrap().volume;
        assert!((before - (1.0 - 0.125)).abs() < 1e-9, "{before}");
        put_back(&mut mesh, &mut source, &normals);
        assert!(mesh.topology().is_closed_manifold());
        assert!(mesh.vertices.contains(&Point::new(1.0, 1.0, 0.0)));
        assert!(mesh.vertices.contains(&Point::new(1.0, 1.0, 1.0)));
        let after = MassProperties::of(&mesh).unwrap().volume;
        assert!((after - 1.0).abs() < 1e-9, "{after}");
        assert_eq!(source.len(), mesh.vertices.len());
    }

    #[test]
    fn each_split_leaves_every_vertex_with_the_faces_it_is_on() {
        let (mut mesh, normals) = chamfered_cube();
        let mut source: Vec<u32> = (0..mesh.vertices.len() as u32).collect();
        let mut faces_of = mesh.vertex_faces();
        let sorted = |lists: &[Vec<u32>]| -> Vec<Vec<u32>> {
            (lists.iter())
                .map(|l| {
                    let mut l = l.clone();
                    l.sort_unstable();
                    l
                })
                .collect()
        };
        let mut splits = 0;
        for (u, w) in [(2, 3), (7, 8), (2, 8)] {
            if split_at_crease(&mut mesh, &mut source, &mut faces_of, &normals, u, w) {
                splits += 1;
                assert_eq!(
                    sorted(&faces_of),
                    sorted(&mesh.vertex_faces()),
                    "after {u}-{w}"
                );
            }
        }
        assert_eq!(splits, 3, "splits");
    }

    #[test]
    fn planes_that_meet_far_from_the_edge_leave_it_alone() {
        // The faces of a right-angled edge, and those of a wall 2 mm thick whose faces turn
        // by 3°: their planes meet 7 edge lengths away.
        let corner = crease_point(
            Point::new(0.005, 0.0, 0.0),
            Vector::x(),
            Point::new(0.0, 0.005, 0.0),
            Vector::y(),
        );
        assert!((corner.unwrap() - Point::new(0.005, 0.005, 0.0)).norm() < 1e-12);
        let tilt = 3.0_f64.to_radians();
        let across = crease_point(
            Point::new(0.0, 0.0, 0.0),
            -Vector::x(),
            Point::new(0.002, 0.005, 0.0),
            Vector::new(tilt.cos(), tilt.sin(), 0.0),
        );
        assert_eq!(across, None);
    }
}
