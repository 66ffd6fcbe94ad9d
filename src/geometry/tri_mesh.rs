//! A triangle mesh and its topology checks (closed, 2-manifold, consistently oriented).

use std::collections::HashMap;

use super::{Point, Real, Vector};

/// A triangle mesh: vertices in metres and faces as counter-clockwise vertex triples
/// (seen from outside, so the right-hand normal points outward).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TriMesh {
    pub vertices: Vec<Point>,
    pub faces: Vec<[u32; 3]>,
}

/// What [`TriMesh::topology`] found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeshTopology {
    /// Undirected edges used by exactly one face.
    pub boundary_edges: usize,
    /// Undirected edges used by more than two faces.
    pub non_manifold_edges: usize,
    /// Edges whose two faces traverse them in the same direction (inconsistent winding).
    pub misoriented_edges: usize,
    /// Vertices whose incident faces form more than one fan.
    pub non_manifold_vertices: usize,
    /// Faces with a repeated vertex index.
    pub degenerate_faces: usize,
}

impl MeshTopology {
    /// Closed, 2-manifold and consistently oriented.
    pub fn is_closed_manifold(&self) -> bool {
        *self
            == Self {
                boundary_edges: 0,
                non_manifold_edges: 0,
                misoriented_edges: 0,
                non_manifold_vertices: 0,
                degenerate_faces: 0,
            }
    }
}

impl TriMesh {
    pub fn new(vertices: Vec<Point>, faces: Vec<[u32; 3]>) -> Self {
        Self { vertices, faces }
    }

    /// The tetrahedron on the origin and the three unit points of the axes, outward (a
    /// fixture of the unit tests).
    #[cfg(test)]
    pub(crate) fn unit_tetrahedron() -> Self {
        Self::new(
            vec![
                Point::new(0.0, 0.0, 0.0),
                Point::new(1.0, 0.0, 0.0),
                Point::new(0.0, 1.0, 0.0),
                Point::new(0.0, 0.0, 1.0),
            ],
            vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        )
    }

    /// The axis-aligned box from `min` to `max`, 8 vertices and 12 outward faces: vertex
    /// `i` has the `max` coordinate on x for i in {1, 2, 5, 6}, on y for {2, 3, 6, 7}, on z
    /// for {4..8}; faces 0–1 are the bottom (z = min), 2–3 the top, then y = min, y = max,
    /// x = max, x = min.
    pub fn cuboid(min: Point, max: Point) -> Self {
        let corner = |x: bool, y: bool, z: bool| {
            Point::new(
                if x { max.x } else { min.x },
                if y { max.y } else { min.y },
                if z { max.z } else { min.z },
            )
        };
        let vertices = [false, true]
            .iter()
            .flat_map(|&z| {
                [(false, false), (true, false), (true, true), (false, true)]
                    .map(|(x, y)| corner(x, y, z))
            })
            .collect();
        let faces = vec![
            [0, 2, 1],
            [0, 3, 2],
            [4, 5, 6],
            [4, 6, 7],
            [0, 1, 5],
            [0, 5, 4],
            [2, 3, 7],
            [2, 7, 6],
            [1, 2, 6],
            [1, 6, 5],
            [0, 4, 7],
            [0, 7, 3],
        ];
        Self { vertices, faces }
    }

    /// The three corners of face `f`.
    pub fn triangle(&self, f: usize) -> [Point; 3] {
        self.faces[f].map(|v| self.vertices[v as usize])
    }

    /// The area-weighted normal of face `f` (length = twice the area), outward for a
    /// correctly wound face.
    pub fn face_normal_scaled(&self, f: usize) -> Vector {
        let [a, b, c] = self.triangle(f);
        (b - a).cross(&(c - a))
    }

    /// The outward unit normal of face `f` (zero for a degenerate face).
    pub fn face_normal(&self, f: usize) -> Vector {
        self.face_normal_scaled(f)
            .try_normalize(0.0)
            .unwrap_or_else(Vector::zeros)
    }

    /// Each vertex's unit normal: the sum of its faces' area-weighted normals (zero where they
    /// cancel).
    pub fn vertex_normals(&self) -> Vec<Vector> {
        let mut normals = vec![Vector::zeros(); self.vertices.len()];
        for (f, face) in self.faces.iter().enumerate() {
            let n = self.face_normal_scaled(f);
            for &v in face {
                normals[v as usize] += n;
            }
        }
        normals
            .into_iter()
            .map(|n| n.try_normalize(0.0).unwrap_or_default())
            .collect()
    }

    /// Each vertex's faces, by index.
    pub fn vertex_faces(&self) -> Vec<Vec<u32>> {
        let mut faces_of = vec![Vec::new(); self.vertices.len()];
        for (f, face) in self.faces.iter().enumerate() {
            for &v in face {
                faces_of[v as usize].push(f as u32);
            }
        }
        faces_of
    }

    /// The centroid of face `f`.
    pub fn face_center(&self, f: usize) -> Point {
        let [a, b, c] = self.triangle(f);
        Point::from((a.coords + b.coords + c.coords) / 3.0)
    }

    /// Total surface area, m².
    pub fn surface_area(&self) -> Real {
        (0..self.faces.len())
            .map(|f| 0.5 * self.face_normal_scaled(f).norm())
            .sum()
    }

    /// The perimeter of face `f`, metres.
    pub fn face_perimeter(&self, f: usize) -> Real {
        let [a, b, c] = self.triangle(f);
        (b - a).norm() + (c - b).norm() + (a - c).norm()
    }

    /// The diagonal of the axis-aligned bounding box of the vertices (0 for an empty mesh).
    pub fn bounding_box_diagonal(&self) -> Real {
        if self.vertices.is_empty() {
            return 0.0;
        }
        let (lo, hi) = super::point_cloud::bounding_box(&self.vertices);
        (hi - lo).norm()
    }

    /// Counts the topological defects: a mesh with none is closed (each edge in exactly two
    /// faces), 2-manifold (each vertex's faces form a single fan) and consistently wound.
    pub fn topology(&self) -> MeshTopology {
        // Directed edge (a, b) -> number of faces that traverse it from a to b.
        let mut directed: HashMap<(u32, u32), u32> = HashMap::with_capacity(self.faces.len() * 3);
        let mut degenerate_faces = 0;
        for &[a, b, c] in &self.faces {
            if a == b || b == c || c == a {
                degenerate_faces += 1;
                continue;
            }
            for e in [(a, b), (b, c), (c, a)] {
                *directed.entry(e).or_default() += 1;
            }
        }
        let (mut boundary_edges, mut non_manifold_edges, mut misoriented_edges) = (0, 0, 0);
        for (&(a, b), &forward) in &directed {
            let backward = directed.get(&(b, a)).copied().unwrap_or(0);
            // Visit each undirected edge once, from its smaller end.
            if a > b && backward > 0 {
                continue;
            }
            match (forward + backward, forward == backward) {
                (1, _) => boundary_edges += 1,
                (2, true) => {}
                (2, false) => misoriented_edges += 1,
                _ => non_manifold_edges += 1,
            }
        }
        MeshTopology {
            boundary_edges,
            non_manifold_edges,
            misoriented_edges,
            non_manifold_vertices: self.count_non_manifold_vertices(),
            degenerate_faces,
        }
    }

    /// Vertices whose incident faces, linked through shared edges at that vertex, form more
    /// than one connected fan (two cones touching at their tips, for example).
    fn count_non_manifold_vertices(&self) -> usize {
        // For each vertex, the link edges (b, c) of its incident faces (a, b, c).
        let mut link: Vec<Vec<(u32, u32)>> = vec![Vec::new(); self.vertices.len()];
        for &[a, b, c] in &self.faces {
            if a == b || b == c || c == a {
                continue;
            }
            link[a as usize].push((b, c));
            link[b as usize].push((c, a));
            link[c as usize].push((a, b));
        }
        link.iter()
            .filter(|edges| link_components(edges) > 1)
            .count()
    }
}

/// The number of connected components of a vertex link given as a list of edges.
fn link_components(edges: &[(u32, u32)]) -> usize {
    if edges.is_empty() {
        return 0;
    }
    // Tiny union-find over the link's vertices.
    let mut ids: Vec<u32> = edges.iter().flat_map(|&(a, b)| [a, b]).collect();
    ids.sort_unstable();
    ids.dedup();
    let index = |v: u32| ids.binary_search(&v).unwrap_or_default();
    let mut parent: Vec<usize> = (0..ids.len()).collect();
    fn find(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut components = ids.len();
    for &(a, b) in edges {
        let (ra, rb) = (find(&mut parent, index(a)), find(&mut parent, index(b)));
        if ra != rb {
            parent[ra] = rb;
            components -= 1;
        }
    }
    components
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tetrahedron_is_closed_and_manifold() {
        assert!(TriMesh::unit_tetrahedron().topology().is_closed_manifold());
    }

    #[test]
    fn a_missing_face_leaves_three_boundary_edges() {
        let mut mesh = TriMesh::unit_tetrahedron();
        mesh.faces.pop();
        assert_eq!(mesh.topology().boundary_edges, 3);
    }

    #[test]
    fn a_flipped_face_is_misoriented() {
        let mut mesh = TriMesh::unit_tetrahedron();
        mesh.faces[3] = [1, 3, 2];
        assert_eq!(mesh.topology().misoriented_edges, 3);
    }

    #[test]
    fn two_tetrahedra_sharing_a_vertex_are_not_manifold() {
        let mut mesh = TriMesh::unit_tetrahedron();
        let offset = Vector::new(-1.0, -1.0, -1.0);
        let base = mesh.vertices.len() as u32;
        mesh.vertices.extend(
            TriMesh::unit_tetrahedron().vertices[1..]
                .iter()
                .map(|p| p + offset),
        );
        // Share vertex 0 with the first tetrahedron: the copies of vertices 1, 2, 3 follow.
        let map = |v: u32| if v == 0 { 0 } else { base + v - 1 };
        let copy: Vec<[u32; 3]> = TriMesh::unit_tetrahedron()
            .faces
            .iter()
            .map(|f| f.map(map))
            .collect();
        mesh.faces.extend(copy);
        let topology = mesh.topology();
        assert_eq!(topology.non_manifold_vertices, 1);
        assert_eq!(topology.boundary_edges, 0);
    }
}
