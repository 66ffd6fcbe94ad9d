//! The faces of a part that a finger may touch.
//!
//! Two kinds of face are not the object's measured surface:
//! - the **caps** that close a segmentation part over its cuts (paper III): they lie inside
//!   the object, where no finger can reach;
//! - **long faces** (perimeter over twice the object mesh's mean, the paper's criterion of
//!   section II-A): they span a gap that no sample supports, so the surface there is the
//!   crust's guess. On the dev bunny such a face lies 1.2 % of the diagonal off the true
//!   surface, where the samples themselves lie on it.
//!
//! Finger 1 is drawn among the faces that remain, and a triplet whose other fingers land on
//! a face that does not is rejected (Algorithm 1 draws again in the next sample).

use std::collections::HashSet;

use crate::geometry::{Point, Real, TriMesh};

/// Faces longer than this many times the object mesh's mean perimeter are not touched.
pub const LONG_FACE_FACTOR: Real = 2.0;

/// Which faces of one part carry contacts.
#[derive(Debug, Clone)]
pub struct ContactSurface {
    /// Per face of the part: may a finger touch it.
    touchable: Vec<bool>,
    /// The touchable faces, in order: finger 1 is drawn uniformly among them.
    faces: Vec<u32>,
}

impl ContactSurface {
    /// The faces of each of `parts`, closed parts of `object` (or `object` itself), that lie
    /// on the object's surface and are not long.
    ///
    /// A face lies on the object's surface when its three corners are vertices of `object`:
    /// a part keeps the object's vertices (bit for bit) and adds one centre per cap.
    pub fn of_parts(parts: &[&TriMesh], object: &TriMesh) -> Vec<Self> {
        let longest = LONG_FACE_FACTOR * mean_perimeter(object);
        let whole = |part: &TriMesh| std::ptr::eq(part, object);
        let corners: HashSet<[u64; 3]> = match parts.iter().all(|p| whole(p)) {
            true => HashSet::new(),
            false => object.vertices.iter().map(bits).collect(),
        };
        let surface = |part: &TriMesh| {
            let touchable: Vec<bool> = (0..part.faces.len())
                .map(|f| {
                    let on_object = whole(part)
                        || part.faces[f]
                            .iter()
                            .all(|&v| corners.contains(&bits(&part.vertices[v as usize])));
                    on_object && part.face_perimeter(f) <= longest
                })
                .collect();
            let faces = (0..part.faces.len() as u32)
                .filter(|&f| touchable[f as usize])
                .collect();
            Self { touchable, faces }
        };
        parts.iter().map(|p| surface(p)).collect()
    }

    /// May a finger touch face `f`?
    pub fn touchable(&self, f: u32) -> bool {
        self.touchable.get(f as usize).copied().unwrap_or(false)
    }

    /// The touchable faces.
    pub fn faces(&self) -> &[u32] {
        &self.faces
    }
}

fn bits(p: &Point) -> [u64; 3] {
    [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]
}

fn mean_perimeter(mesh: &TriMesh) -> Real {
    match mesh.faces.len() {
        0 => 0.0,
        n => (0..n).map(|f| mesh.face_perimeter(f)).sum::<Real>() / n as Real,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::segment::close_part;

    #[test]
    fn a_cut_part_keeps_its_own_faces_and_not_its_cap() {
        // A 2 × 1 × 1 box of two unit cubes' worth of faces, cut at x = 1: the left part's cap
        // closes the cut from a centre that is no vertex of the box.
        let object = TriMesh::cuboid(Point::new(0.0, 0.0, 0.0), Point::new(2.0, 1.0, 1.0));
        let left: Vec<u32> = (0..object.faces.len() as u32)
            .filter(|&f| object.face_center(f as usize).x < 1.0)
            .collect();
        let part = close_part(&object, &left);
        let surface = &ContactSurface::of_parts(&[&part], &object)[0];
        assert!(part.faces.len() > left.len(), "the part has a cap");
        let caps = (0..part.faces.len() as u32).filter(|&f| !surface.touchable(f));
        assert_eq!(caps.count(), part.faces.len() - left.len());
    }

    #[test]
    fn a_long_face_is_not_touched() {
        // A fan of thin slivers and one face over twice their mean perimeter.
        let mut vertices = vec![Point::new(0.0, 0.0, 0.0)];
        let mut faces = Vec::new();
        for k in 0..10 {
            let x = k as Real * 0.1;
            vertices.push(Point::new(x, 1.0, 0.0));
            vertices.push(Point::new(x + 0.1, 1.0, 0.0));
            faces.push([0, 2 * k + 1, 2 * k + 2]);
        }
        vertices.push(Point::new(30.0, 0.0, 0.0));
        vertices.push(Point::new(30.0, 30.0, 0.0));
        faces.push([0, 21, 22]);
        let mesh = TriMesh::new(vertices, faces);
        let surface = &ContactSurface::of_parts(&[&mesh], &mesh)[0];
        assert_eq!(surface.faces(), &(0..10).collect::<Vec<u32>>()[..]);
        assert!(!surface.touchable(10));
    }
}
