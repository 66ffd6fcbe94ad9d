//! Volume, centre of mass and principal axes of the solid bounded by a closed mesh, from
//! signed tetrahedra (paper section III-1, eqs. (3)–(5)), assuming uniform density.

use nalgebra::{Matrix3, SymmetricEigen};

use super::{Point, Real, TriMesh, Vector};

/// Mass properties of a solid of unit density.
#[derive(Debug, Clone, PartialEq)]
pub struct MassProperties {
    /// Volume, m³ (positive for an outward-wound closed mesh).
    pub volume: Real,
    /// Centre of mass, metres, in the mesh frame.
    pub center_of_mass: Point,
    /// Inertia tensor about the centre of mass at density 1, m⁵.
    pub inertia: Matrix3<Real>,
    /// Principal moments at density 1, ascending, m⁵.
    pub principal_moments: [Real; 3],
    /// Principal axes as unit vectors matching `principal_moments`; right-handed
    /// (`axes[2] = axes[0] × axes[1]`), each of the first two with its largest-magnitude
    /// component positive (the convention of the ground truth in `tests/data/index.json`).
    pub principal_axes: [Vector; 3],
}

impl MassProperties {
    /// Computes the mass properties of the solid bounded by `mesh`.
    ///
    /// Each face and a reference point `p` span a tetrahedron with signed volume (eq. (4))
    /// and centroid (eq. (3)); their volume-weighted mean is the centre of mass (eq. (5)).
    /// The reference point may be any point: the paper's "random point inside" only keeps the
    /// terms small, so the vertex centroid is used, which also keeps rounding low.
    /// Returns `None` when the enclosed volume is not positive (an open or inverted mesh).
    pub fn of(mesh: &TriMesh) -> Option<Self> {
        if mesh.vertices.is_empty() {
            return None;
        }
        let p = mesh
            .vertices
            .iter()
            .fold(Vector::zeros(), |s, v| s + v.coords)
            / mesh.vertices.len() as Real;
        let mut volume = 0.0;
        let mut first = Vector::zeros(); // ∫ x dV about p
        let mut second = Matrix3::zeros(); // ∫ x xᵀ dV about p
        for f in 0..mesh.faces.len() {
            let [a, b, c] = mesh.triangle(f).map(|v| v.coords - p);
            let v = a.dot(&b.cross(&c)) / 6.0; // eq. (4)
            volume += v;
            first += v * (a + b + c) / 4.0; // eq. (3), with p at the origin
            // Covariance of a tetrahedron with one vertex at the origin:
            // ∫ x xᵀ = V/20 · (Σ vᵢvᵢᵀ + (Σ vᵢ)(Σ vᵢ)ᵀ).
            let s = a + b + c;
            second += v / 20.0
                * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
        }
        if !(volume.is_finite() && volume > 0.0) {
            return None;
        }
        let com_offset = first / volume; // eq. (5)
        let covariance = second - volume * com_offset * com_offset.transpose();
        let inertia = Matrix3::identity() * covariance.trace() - covariance;
        let (principal_moments, principal_axes) = principal_axes(&inertia);
        Some(Self {
            volume,
            center_of_mass: Point::from(p + com_offset),
            inertia,
            principal_moments,
            principal_axes,
        })
    }
}

/// Eigen-decomposes a symmetric 3×3 tensor into ascending eigenvalues and canonical axes.
pub fn principal_axes(tensor: &Matrix3<Real>) -> ([Real; 3], [Vector; 3]) {
    let eigen = SymmetricEigen::new(*tensor);
    let mut order = [0, 1, 2];
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let moments = order.map(|i| eigen.eigenvalues[i]);
    let canonical = |v: Vector| {
        let largest = v
            .iter()
            .copied()
            .fold(0.0, |m: Real, c| if c.abs() > m.abs() { c } else { m });
        if largest < 0.0 { -v } else { v }
    };
    let x = canonical(eigen.eigenvectors.column(order[0]).into_owned());
    let y = canonical(eigen.eigenvectors.column(order[1]).into_owned());
    (moments, [x, y, x.cross(&y)])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An axis-aligned box [0, a] × [0, b] × [0, c], outward winding.
    fn cuboid(a: Real, b: Real, c: Real) -> TriMesh {
        TriMesh::cuboid(Point::origin(), Point::new(a, b, c))
    }

    #[test]
    fn a_box_has_the_textbook_volume_centre_and_inertia() {
        let (a, b, c) = (0.3, 0.2, 0.1);
        let mass = MassProperties::of(&cuboid(a, b, c)).unwrap();
        let m = a * b * c;
        assert!((mass.volume - m).abs() < 1e-15);
        assert!((mass.center_of_mass - Point::new(a / 2.0, b / 2.0, c / 2.0)).norm() < 1e-15);
        let expected = [
            m * (b * b + c * c) / 12.0,
            m * (a * a + c * c) / 12.0,
            m * (a * a + b * b) / 12.0,
        ];
        for (got, want) in mass.principal_moments.iter().zip(expected) {
            assert!((got - want).abs() < 1e-12 * want, "{got} vs {want}");
        }
        // The smallest moment is about the longest side (x), the largest about z.
        assert!((mass.principal_axes[0] - Vector::x()).norm() < 1e-9);
        assert!((mass.principal_axes[2] - Vector::z()).norm() < 1e-9);
    }

    #[test]
    fn an_inverted_mesh_has_no_mass_properties() {
        let mut mesh = cuboid(1.0, 1.0, 1.0);
        for f in &mut mesh.faces {
            f.swap(1, 2);
        }
        assert!(MassProperties::of(&mesh).is_none());
    }
}
