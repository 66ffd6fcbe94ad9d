//! A unit vector perpendicular to a given one, always the same for the same input: the
//! table's frame, a range image's axes and the hands' frames start from it.

use super::Vector;

/// A unit vector perpendicular to the unit vector `v`: `v × x` normalised, or `v × y` when
/// `v` lies within 26° of the x axis (|v · x| ≥ 0.9), where `v × x` is short.
pub fn perpendicular(v: &Vector) -> Vector {
    let helper = match v.x.abs() < 0.9 {
        true => Vector::x(),
        false => Vector::y(),
    };
    v.cross(&helper).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_perpendicular_of_a_unit_vector_is_a_unit_vector_across_it() {
        for v in [
            Vector::x(),
            Vector::y(),
            Vector::z(),
            Vector::new(0.9, 0.1, -0.3),
        ] {
            let v = v.normalize();
            let p = perpendicular(&v);
            assert!((p.norm() - 1.0).abs() < 1e-12, "{v}: |{p}|");
            assert!(p.dot(&v).abs() < 1e-12, "{v}: {p}");
        }
    }
}
