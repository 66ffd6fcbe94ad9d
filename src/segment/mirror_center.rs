//! The centre of the spherical mirroring: the centre of mass, or a point inside the solid
//! when the centre of mass lies outside it.

use crate::geometry::{Point, Real, TriMesh, Vector};

/// The point about which the vertices of the closed, outward `mesh` are mirrored (eq. (6)).
///
/// The paper mirrors about the centre of mass c(O). Mirroring about a point reveals the surface
/// *seen* from that point, which is what makes the core: from inside the main body one sees
/// the body's walls while the protrusions hide behind their own roots. When c(O) is outside the
/// solid (an L, a table, a thin-walled mug: it lies in the air between the limbs), the surface
/// seen from it is the limbs' inner faces, not a core. In that case the centre is moved into
/// the solid: to the middle of its thickness under the surface point nearest c(O), i.e. from
/// that point q with outward normal n, half-way along −n to where a ray leaves the solid.
/// When c(O) is inside the solid (the common case) it is returned unchanged.
///
/// One query per object, so the faces are scanned linearly (O(faces)).
pub fn mirror_center(mesh: &TriMesh, center_of_mass: &Point) -> Point {
    if mesh.faces.is_empty() || contains(mesh, center_of_mass) {
        return *center_of_mass;
    }
    let Some((face, q)) = (0..mesh.faces.len())
        .map(|f| {
            let [a, b, c] = mesh.triangle(f);
            (f, closest_point_on_triangle(center_of_mass, &a, &b, &c))
        })
        .min_by(|(_, p), (_, q)| {
            (p - center_of_mass)
                .norm_squared()
                .total_cmp(&(q - center_of_mass).norm_squared())
        })
    else {
        return *center_of_mass;
    };
    let inward = -mesh.face_normal(face);
    if inward.norm() == 0.0 {
        return *center_of_mass;
    }
    // Start the ray a hair inside so that it does not hit the face it starts on.
    let eps = 1e-9 * mesh.bounding_box_diagonal();
    let origin = q + inward * eps;
    let exit = (0..mesh.faces.len())
        .filter(|&f| f != face)
        .filter_map(|f| {
            let [a, b, c] = mesh.triangle(f);
            ray_triangle(&origin, &inward, &a, &b, &c)
        })
        .fold(Real::INFINITY, Real::min);
    if exit.is_finite() {
        origin + inward * (exit / 2.0)
    } else {
        *center_of_mass
    }
}

/// Whether `p` is inside the closed mesh: the parity of a ray's crossings (the ray's direction
/// is fixed and skewed to all axes, so that it meets edges and vertices of axis-aligned meshes
/// with probability zero).
fn contains(mesh: &TriMesh, p: &Point) -> bool {
    let dir = Vector::new(0.5377, 0.6091, 0.5829).normalize();
    let crossings = (0..mesh.faces.len())
        .filter(|&f| {
            let [a, b, c] = mesh.triangle(f);
            ray_triangle(p, &dir, &a, &b, &c).is_some()
        })
        .count();
    crossings % 2 == 1
}

/// Distance t > 0 along the unit `dir` from `origin` to triangle (a, b, c), if the ray meets
/// it (Möller–Trumbore).
fn ray_triangle(origin: &Point, dir: &Vector, a: &Point, b: &Point, c: &Point) -> Option<Real> {
    let e1 = b - a;
    let e2 = c - a;
    let h = dir.cross(&e2);
    let det = e1.dot(&h);
    if det.abs() < 1e-300 {
        return None;
    }
    let s = origin - a;
    let u = s.dot(&h) / det;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(&e1);
    let v = dir.dot(&q) / det;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(&q) / det;
    (t > 0.0).then_some(t)
}

/// The point of triangle (a, b, c) closest to `p` (Ericson, Real-Time Collision Detection,
/// 5.1.5).
fn closest_point_on_triangle(p: &Point, a: &Point, b: &Point, c: &Point) -> Point {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(&ap);
    let d2 = ac.dot(&ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = p - b;
    let d3 = ab.dot(&bp);
    let d4 = ac.dot(&bp);
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let d5 = ab.dot(&cp);
    let d6 = ac.dot(&cp);
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

#[cfg(test)]
mod tests {
    use super::super::close_part::tests::cube;
    use super::*;

    #[test]
    fn a_centre_inside_stays_and_one_outside_moves_into_the_solid() {
        let cube = cube();
        let inside = Point::new(0.3, 0.6, 0.5);
        assert_eq!(mirror_center(&cube, &inside), inside);
        // Below the bottom face: to the middle of the thickness above its nearest point.
        let moved = mirror_center(&cube, &Point::new(0.3, 0.6, -0.2));
        assert!((moved - Point::new(0.3, 0.6, 0.5)).norm() < 1e-6, "{moved}");
    }
}
