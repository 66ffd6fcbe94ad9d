//! The centre of the spherical mirroring: the centre of mass, or a point inside the solid
//! when the centre of mass lies outside it.

use crate::geometry::{Point, Real, SurfaceRays, TriMesh};

/// The point about which the vertices of the closed, outward `mesh` (prepared for rays as
/// `surface`) are mirrored (eq. (6)).
///
/// The paper mirrors about the centre of mass c(O). Mirroring about a point reveals the surface
/// *seen* from that point, which is what makes the core: from inside the main body one sees
/// the body's walls while the protrusions hide behind their own roots. When c(O) is outside the
/// solid (an L, a table, a thin-walled mug: it lies in the air between the limbs), the surface
/// seen from it is the limbs' inner faces, not a core. In that case the centre is moved into
/// the solid: to the middle of its thickness under the surface point q nearest c(O), i.e.
/// half-way from q to where the ray from c(O) through q leaves the solid.
/// When c(O) is inside the solid (the common case) it is returned unchanged.
pub fn mirror_center(mesh: &TriMesh, surface: &SurfaceRays, center_of_mass: &Point) -> Point {
    let mut scratch = Vec::new();
    if surface.contains(center_of_mass, &mut scratch) {
        return *center_of_mass;
    }
    let (q, face) = surface.nearest(center_of_mass);
    // Into the solid along c(O) → q: the face normal where q is inside a face, and a
    // direction of the normal cone, the same whichever face holds q, where q is an edge or a
    // corner.
    let Some(inward) = (q - center_of_mass).try_normalize(0.0) else {
        return *center_of_mass;
    };
    // Start the ray a hair inside so that it does not hit the face it starts on.
    let eps = 1e-9 * mesh.bounding_box_diagonal();
    let origin = q + inward * eps;
    scratch.clear();
    surface.crossings(&origin, &inward, &mut scratch);
    let exit = scratch
        .iter()
        .filter(|c| c.face != face)
        .map(|c| c.t)
        .fold(Real::INFINITY, Real::min);
    if exit.is_finite() {
        origin + inward * (exit / 2.0)
    } else {
        *center_of_mass
    }
}

#[cfg(test)]
mod tests {
    use super::super::close_part::tests::cube;
    use super::*;

    #[test]
    fn a_centre_inside_stays_and_one_outside_moves_into_the_solid() {
        let cube = cube();
        let surface = SurfaceRays::new(&cube).unwrap();
        let inside = Point::new(0.3, 0.6, 0.5);
        assert_eq!(mirror_center(&cube, &surface, &inside), inside);
        // Below the bottom face: to the middle of the thickness above its nearest point.
        let moved = mirror_center(&cube, &surface, &Point::new(0.3, 0.6, -0.2));
        assert!((moved - Point::new(0.3, 0.6, 0.5)).norm() < 1e-6, "{moved}");
    }

    #[test]
    fn beyond_a_corner_the_ray_does_not_depend_on_which_face_holds_it() {
        // The nearest point is the corner (0, 0, 0), shared by six faces: the ray runs from
        // c(O) through it to the opposite corner, and the centre is the cube's.
        let cube = cube();
        let surface = SurfaceRays::new(&cube).unwrap();
        let moved = mirror_center(&cube, &surface, &Point::new(-0.2, -0.2, -0.2));
        assert!((moved - Point::new(0.5, 0.5, 0.5)).norm() < 1e-6, "{moved}");
    }
}
