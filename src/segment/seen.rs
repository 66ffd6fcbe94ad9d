//! The vertices seen from the mirroring centre: the view that spherical mirroring
//! approximates, taken by rays.

use rayon::prelude::*;

use crate::geometry::{Point, SurfaceRays};

/// Indices (ascending) of the vertices of the closed surface `surface` (with vertices
/// `vertices`) seen from `center`, a point inside the solid: the segment from the centre to
/// the vertex crosses the surface nowhere before the vertex.
///
/// Spherical mirroring (eqs. (6)–(7)) is the hidden-point-removal operator (Katz, Tal and
/// Basri, 2007) at its smallest sphere. Where the walls around the centre are curved it finds
/// the vertices seen from there; of a flat slab seen from its middle it keeps only a disc of
/// radius about √(r·t) (r the mirroring radius, t the thickness), though all of the slab is in
/// view. A table's top is such a slab: its mirrored core, even scaled by 2, reaches neither
/// the rim nor the legs, and the rim keeps the legs in one piece. The seen vertices are the
/// second core of the cut trials (see [`segment`](super::segment)).
pub fn seen_vertices(surface: &SurfaceRays, vertices: &[Point], center: &Point) -> Vec<u32> {
    (0..vertices.len() as u32)
        .into_par_iter()
        .filter(|&v| !surface.blocked(center, &vertices[v as usize]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::close_part::tests::cube;
    use super::*;
    use crate::geometry::TriMesh;

    #[test]
    fn from_inside_a_cube_every_corner_is_seen() {
        let cube = cube();
        let surface = SurfaceRays::new(&cube).unwrap();
        let seen = seen_vertices(&surface, &cube.vertices, &Point::new(0.3, 0.6, 0.5));
        assert_eq!(seen, (0..cube.vertices.len() as u32).collect::<Vec<_>>());
    }

    #[test]
    fn a_wall_hides_what_is_behind_it() {
        // Two unit cubes side by side, x in [0, 1] and [2, 3], as one closed surface: from
        // inside the first, none of the second's corners is seen.
        let mut two = cube();
        let second = TriMesh::cuboid(Point::new(2.0, 0.0, 0.0), Point::new(3.0, 1.0, 1.0));
        let offset = two.vertices.len() as u32;
        two.vertices.extend(&second.vertices);
        two.faces
            .extend(second.faces.iter().map(|f| f.map(|v| v + offset)));
        let surface = SurfaceRays::new(&two).unwrap();
        let seen = seen_vertices(&surface, &two.vertices, &Point::new(0.5, 0.5, 0.5));
        assert_eq!(seen, (0..offset).collect::<Vec<_>>());
    }
}
