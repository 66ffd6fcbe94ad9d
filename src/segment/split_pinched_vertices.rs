//! Splitting the vertices where a closed mesh pinches (two fans of faces meeting at one
//! vertex), so that a closed part is also 2-manifold.

use crate::geometry::TriMesh;

/// Gives every extra fan of faces around a vertex its own copy of the vertex (same position).
///
/// A part cut from an object can touch itself at a single vertex (two wedges of faces meeting
/// there); its caps then close each wedge separately and the vertex has two fans. Copying the
/// vertex per fan leaves the geometry, and so the volume, unchanged.
pub fn split_pinched_vertices(mesh: &TriMesh) -> TriMesh {
    let n = mesh.vertices.len();
    // Corners (face, k) around each vertex.
    let mut corners: Vec<Vec<(u32, u8)>> = vec![Vec::new(); n];
    for (f, t) in mesh.faces.iter().enumerate() {
        for k in 0..3 {
            corners[t[k] as usize].push((f as u32, k as u8));
        }
    }
    let mut vertices = mesh.vertices.clone();
    let mut faces = mesh.faces.clone();
    for (v, around) in corners.iter().enumerate() {
        if around.len() < 3 {
            continue;
        }
        // Union the corners that share an edge at v (the faces' other vertices), by a
        // flood fill over "shares a neighbour vertex".
        let others = |&(f, k): &(u32, u8)| {
            let t = mesh.faces[f as usize];
            [t[(k as usize + 1) % 3], t[(k as usize + 2) % 3]]
        };
        let mut fan = vec![usize::MAX; around.len()];
        let mut fans = 0;
        for seed in 0..around.len() {
            if fan[seed] != usize::MAX {
                continue;
            }
            fan[seed] = fans;
            let mut stack = vec![seed];
            while let Some(i) = stack.pop() {
                let oi = others(&around[i]);
                for j in 0..around.len() {
                    if fan[j] == usize::MAX && others(&around[j]).iter().any(|u| oi.contains(u)) {
                        fan[j] = fans;
                        stack.push(j);
                    }
                }
            }
            fans += 1;
        }
        for extra in 1..fans {
            vertices.push(mesh.vertices[v]);
            let copy = (vertices.len() - 1) as u32;
            for (i, &(f, k)) in around.iter().enumerate() {
                if fan[i] == extra {
                    faces[f as usize][k as usize] = copy;
                }
            }
        }
    }
    TriMesh::new(vertices, faces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Point;

    #[test]
    fn two_tetrahedra_touching_at_a_tip_get_a_vertex_each() {
        let p = Point::new;
        let vertices = vec![
            p(0., 0., 0.),
            p(1., 0., 0.),
            p(0., 1., 0.),
            p(0., 0., 1.),
            p(-1., 0., 0.),
            p(0., -1., 0.),
            p(0., 0., -1.),
        ];
        let tet = |a: u32, b: u32, c: u32, d: u32| [[a, c, b], [a, b, d], [a, d, c], [b, c, d]];
        let mut faces: Vec<[u32; 3]> = tet(0, 1, 2, 3).to_vec();
        faces.extend(tet(0, 4, 6, 5)); // the mirror image through the origin: also outward
        let mesh = TriMesh::new(vertices, faces);
        assert_eq!(mesh.topology().non_manifold_vertices, 1);
        let split = split_pinched_vertices(&mesh);
        assert!(
            split.topology().is_closed_manifold(),
            "{:?}",
            split.topology()
        );
        assert_eq!(split.vertices.len(), 8);
    }
}
