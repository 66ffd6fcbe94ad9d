//! How curved a patch of surface is: the measure behind "flat parts are not graspable"
//! (paper III-4).

use crate::geometry::{Real, TriMesh, Vector};

/// The curvature of the surface made of `faces` of `mesh`: 1 − ‖Σ aᵢ nᵢ‖ / Σ aᵢ over the faces'
/// areas aᵢ and unit normals nᵢ.
///
/// It is 0 for a planar patch (all normals alike) and grows as the normals spread: about 0.36
/// for half a cylinder's side, 1 for a closed surface, whose area-weighted normals cancel. It
/// needs no neighbourhoods, so it is the same for any tessellation of the same surface. Used on
/// a part's own faces (not its caps): a part cut off a flat region has curvature near 0.
/// Returns 0 for faces of no area.
pub fn curvature(mesh: &TriMesh, faces: &[u32]) -> Real {
    let (sum, area) = faces.iter().fold((Vector::zeros(), 0.0), |(s, a), &f| {
        let n = mesh.face_normal_scaled(f as usize); // length = twice the area
        (s + n, a + n.norm())
    });
    if area > 0.0 {
        1.0 - sum.norm() / area
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::super::close_part::tests::cube;
    use super::*;

    #[test]
    fn a_planar_patch_is_flat_and_a_closed_surface_is_curved() {
        let cube = cube();
        assert!(curvature(&cube, &[2, 3]).abs() < 1e-12);
        assert!((curvature(&cube, &(0..12).collect::<Vec<_>>()) - 1.0).abs() < 1e-12);
        // Two faces at right angles: 1 − √2/2.
        let c = curvature(&cube, &[2, 3, 4, 5]);
        assert!((c - (1.0 - 0.5_f64.sqrt())).abs() < 1e-12, "{c}");
    }
}
