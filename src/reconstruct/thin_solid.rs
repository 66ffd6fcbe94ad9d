//! Thin walls as thin solids (issue 30; `docs/method.md`, *Mesh*, "Thin walls as thin
//! solids"): the samples
//! moved outward along their normals before the tetrahedralization, so that a wall thinner
//! than the sampling is meshed as one thicker than it, and the mesh's vertices moved back onto
//! the samples afterwards, so that the wall keeps the thickness its points measure.
//!
//! The labelling cannot tell a wall whose faces are closer than about a spacing from the space
//! beside it: balls reach through it. Inflated, both faces of such a wall lie farther apart
//! than the reach, and the labelling sees a solid. Moving each vertex back to its sample
//! takes the thickness away again: the faces on either side of the wall keep their triangles,
//! now as far apart as the points are.
//!
//! Where the inflated surface folds into a concave corner, a few samples end up inside it (6
//! of the 2,000 on the 2 mm tray of `tests/thin_walls.rs`); they are put back into the mesh
//! by splitting the face nearest to each ([`deflate`]).

use std::num::NonZero;

use kiddo::SquaredEuclidean;
use parry3d_f64::math::Vector as PVector;
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::Triangle;

use crate::geometry::{Point, Real, TriMesh, Vector, kd_tree};

/// How many of a sample's nearest mesh vertices offer their faces for it to be put back in.
const NEAREST_VERTICES: NonZero<usize> = NonZero::new(8).unwrap();

/// The samples, each moved `offset` metres along its outward normal.
pub fn inflated(samples: &[Point], normals: &[Vector], offset: Real) -> Vec<Point> {
    (samples.iter().zip(normals))
        .map(|(p, n)| p + n * offset)
        .collect()
}

/// Moves every vertex of `mesh` (built on inflated samples) back onto its sample in
/// `samples`, then puts each sample that is no vertex into the face nearest to it whose
/// splitting at the sample turns none of the three new faces against the old one (samples
/// without such a face stay out). `vertex_source` gets the samples put in.
pub fn deflate(mesh: &mut TriMesh, vertex_source: &mut Vec<u32>, samples: &[Point]) {
    for (v, &s) in mesh.vertices.iter_mut().zip(vertex_source.iter()) {
        *v = samples[s as usize];
    }
    if mesh.vertices.is_empty() {
        return;
    }
    let mut is_vertex = vec![false; samples.len()];
    for &s in vertex_source.iter() {
        is_vertex[s as usize] = true;
    }
    let tree = kd_tree(&mesh.vertices);
    let mut faces_of = mesh.vertex_faces();
    // The samples deepest in the cut-off corners first: they carve the corner out, and the
    // shallower ones then refine the faces that carving made.
    let mut left: Vec<(Real, usize)> = (0..samples.len())
        .filter(|&i| !is_vertex[i])
        .map(|i| {
            let p = samples[i];
            let nearest = (tree.query(&[p.x, p.y, p.z]))
                .nearest_one::<SquaredEuclidean<f64>>()
                .execute();
            (nearest.distance, i)
        })
        .collect();
    left.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (_, i) in left {
        let p = samples[i];
        let near = (tree.query(&[p.x, p.y, p.z]))
            .nearest_n::<SquaredEuclidean<f64>>(NEAREST_VERTICES)
            .execute();
        let mut candidates: Vec<u32> = (near.iter())
            .flat_map(|m| faces_of[m.item as usize].iter().copied())
            .collect();
        candidates.sort_unstable();
        candidates.dedup();
        let best = (candidates.into_iter())
            .filter(|&f| splits_cleanly(mesh, f as usize, &p))
            .map(|f| (distance_to_triangle(&mesh.triangle(f as usize), &p), f))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let Some((_, f)) = best else { continue };
        let [a, b, c] = mesh.faces[f as usize];
        let v = mesh.vertices.len() as u32;
        mesh.vertices.push(p);
        vertex_source.push(i as u32);
        let (f1, f2) = (mesh.faces.len() as u32, mesh.faces.len() as u32 + 1);
        mesh.faces[f as usize] = [a, b, v];
        mesh.faces.extend([[b, c, v], [c, a, v]]);
        faces_of.push(vec![f, f1, f2]);
        faces_of[a as usize].push(f2);
        faces_of[b as usize].push(f1);
        let of_c = &mut faces_of[c as usize];
        of_c.retain(|&g| g != f);
        of_c.extend([f1, f2]);
    }
}

/// Whether splitting face `f` of `mesh` at `p` gives three faces that all face the way it
/// does: `p` lies over the face's inside, not beyond one of its edges.
fn splits_cleanly(mesh: &TriMesh, f: usize, p: &Point) -> bool {
    let [a, b, c] = mesh.triangle(f);
    let normal = (b - a).cross(&(c - a));
    [(a, b), (b, c), (c, a)]
        .iter()
        .all(|(u, w)| (w - u).cross(&(p - u)).dot(&normal) > 0.0)
}

/// The distance from `p` to the triangle `[a, b, c]`.
fn distance_to_triangle([a, b, c]: &[Point; 3], p: &Point) -> Real {
    let at = |q: &Point| PVector::new(q.x, q.y, q.z);
    Triangle::new(at(a), at(b), at(c)).distance_to_local_point(at(p), true)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sample_over_a_face_splits_it_in_three_and_one_beyond_its_edges_stays_out() {
        let mut mesh = TriMesh::unit_tetrahedron();
        let mut source = vec![0, 1, 2, 3];
        let mut samples = mesh.vertices.clone();
        // Over the inside of the face x + y + z = 1, a little inside the solid; and far
        // beyond every edge of the faces its nearest vertices have.
        samples.push(Point::new(0.3, 0.3, 0.3));
        samples.push(Point::new(5.0, 5.0, -5.0));
        deflate(&mut mesh, &mut source, &samples);
        assert_eq!(source, vec![0, 1, 2, 3, 4]);
        assert_eq!(mesh.faces.len(), 6);
        assert!(mesh.topology().is_closed_manifold());
        let volume = crate::geometry::MassProperties::of(&mesh).unwrap().volume;
        // The tetrahedron's 1/6 less the one on the face's corners and the new vertex.
        assert!((volume - (1.0 / 6.0 - 0.1 / 6.0)).abs() < 1e-9, "{volume}");
    }

    #[test]
    fn vertices_move_back_onto_their_samples() {
        let mut mesh = TriMesh::unit_tetrahedron();
        let normals = mesh.vertex_normals();
        let samples = mesh.vertices.clone();
        mesh.vertices = inflated(&samples, &normals, 0.5);
        let mut source = vec![0, 1, 2, 3];
        deflate(&mut mesh, &mut source, &samples);
        assert_eq!(mesh.vertices, samples);
    }
}
