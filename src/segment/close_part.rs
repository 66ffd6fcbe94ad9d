//! Closing a part (paper III: "each part is closed again before use"): the part's faces of
//! the closed object mesh plus a cap over every boundary loop left by the cut.

use std::collections::HashMap;

use super::split_pinched_vertices;
use crate::geometry::{Point, Real, TriMesh, Vector};

/// The closed mesh of the part made of `faces` of the closed, outward `mesh`.
///
/// Every loop of boundary edges (edges whose opposite face is not in the part) is capped by a
/// fan from the loop's vertex centroid, wound against the loop so that the cap faces outward
/// with the part. The neighbouring part across the same loop gets the same fan wound the other
/// way, so the caps cancel and the parts' volumes add up to the object's.
///
/// Loops are traced by turning about each boundary vertex through the part's own faces, so a
/// part touching itself at a vertex gives two loops there, not one crossing itself; a loop that
/// still visits a vertex twice is split there into simple loops. Vertices are renumbered in
/// order of first use; the cap centres follow them. A vertex where the closed part still
/// pinches is then split (see [`split_pinched_vertices`]).
pub fn close_part(mesh: &TriMesh, faces: &[u32]) -> TriMesh {
    // Directed edge (a, b) of the part -> the face that holds it, and the third corner.
    let mut owner: HashMap<(u32, u32), u32> = HashMap::with_capacity(faces.len() * 3);
    for &f in faces {
        let t = mesh.faces[f as usize];
        for k in 0..3 {
            owner.insert((t[k], t[(k + 1) % 3]), t[(k + 2) % 3]);
        }
    }
    let mut boundary: Vec<(u32, u32)> = owner
        .keys()
        .filter(|&&(a, b)| !owner.contains_key(&(b, a)))
        .copied()
        .collect();
    boundary.sort_unstable(); // deterministic loops, whatever the hash order
    let mut visited: HashMap<(u32, u32), bool> = boundary.iter().map(|&e| (e, false)).collect();

    let mut loops: Vec<Vec<u32>> = Vec::new();
    for &start in &boundary {
        if visited[&start] {
            continue;
        }
        let mut sequence = Vec::new();
        let mut edge = start;
        loop {
            visited.insert(edge, true);
            sequence.push(edge.0);
            match next_boundary_edge(&owner, edge) {
                Some(next) if !visited[&next] => edge = next,
                _ => break,
            }
        }
        loops.extend(split_at_repeats(&sequence));
    }

    // Renumber the part's vertices, then append one centre per loop.
    let mut index: HashMap<u32, u32> = HashMap::new();
    let mut vertices: Vec<Point> = Vec::new();
    let mut local = |v: u32, vertices: &mut Vec<Point>| {
        *index.entry(v).or_insert_with(|| {
            vertices.push(mesh.vertices[v as usize]);
            (vertices.len() - 1) as u32
        })
    };
    let mut out_faces: Vec<[u32; 3]> = Vec::with_capacity(faces.len() + boundary.len());
    for &f in faces {
        let t = mesh.faces[f as usize];
        out_faces.push(t.map(|v| local(v, &mut vertices)));
    }
    for l in &loops {
        let centre = l.iter().fold(Vector::zeros(), |s, &v| {
            s + mesh.vertices[v as usize].coords
        }) / l.len() as Real;
        vertices.push(Point::from(centre));
        let c = (vertices.len() - 1) as u32;
        for i in 0..l.len() {
            // The part holds a → b on this loop; the cap holds b → a.
            let a = local(l[i], &mut vertices);
            let b = local(l[(i + 1) % l.len()], &mut vertices);
            out_faces.push([b, a, c]);
        }
    }
    split_pinched_vertices(&TriMesh::new(vertices, out_faces))
}

/// The boundary edge leaving `b` after the boundary edge `a → b`, found by turning about `b`
/// through the part's faces: the edge b → w of the face holding a → b, and while w → b is in
/// the part, the edge leaving b in the face holding w → b.
fn next_boundary_edge(owner: &HashMap<(u32, u32), u32>, (a, b): (u32, u32)) -> Option<(u32, u32)> {
    let mut w = *owner.get(&(a, b))?; // face (a, b, w) holds b → w
    for _ in 0..owner.len() {
        match owner.get(&(w, b)) {
            None => return Some((b, w)),
            Some(&x) => w = x, // face (w, b, x) holds b → x
        }
    }
    None
}

/// Splits a closed vertex sequence into loops that visit each vertex once.
fn split_at_repeats(sequence: &[u32]) -> Vec<Vec<u32>> {
    let mut loops = Vec::new();
    let mut stack: Vec<u32> = Vec::with_capacity(sequence.len());
    for &v in sequence {
        if let Some(at) = stack.iter().rposition(|&u| u == v) {
            let sub: Vec<u32> = stack.drain(at..).collect();
            if sub.len() >= 3 {
                loops.push(sub);
            }
        }
        stack.push(v);
    }
    if stack.len() >= 3 {
        loops.push(stack);
    }
    loops
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::geometry::MassProperties;

    /// The unit cube [0, 1]³ with outward faces; faces 2 and 3 are its top (z = 1).
    pub(in crate::segment) fn cube() -> TriMesh {
        TriMesh::cuboid(Point::new(0.0, 0.0, 0.0), Point::new(1.0, 1.0, 1.0))
    }

    #[test]
    fn both_sides_of_a_cut_are_closed_and_their_volumes_add_up() {
        let cube = cube();
        let top = close_part(&cube, &[2, 3]);
        let rest = close_part(
            &cube,
            &(0..12).filter(|f| ![2, 3].contains(f)).collect::<Vec<_>>(),
        );
        assert!(top.topology().is_closed_manifold());
        assert!(rest.topology().is_closed_manifold());
        assert_eq!(top.faces.len(), 2 + 4, "the top quad and a 4-triangle cap");
        let volume = MassProperties::of(&rest).expect("a solid").volume;
        assert!((volume - 1.0).abs() < 1e-12, "{volume}");
    }

    #[test]
    fn a_whole_closed_mesh_needs_no_cap() {
        let cube = cube();
        let closed = close_part(&cube, &(0..12).collect::<Vec<_>>());
        assert_eq!(closed.faces.len(), 12);
        assert_eq!(closed.vertices.len(), 8);
    }
}
