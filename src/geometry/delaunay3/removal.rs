//! Points removed from a tetrahedralization in place.
//!
//! The tetrahedra that use a removed point make a cavity. Every tetrahedron of the remaining
//! points' Delaunay tetrahedralization inside the cavity has its corners among the cavity's
//! other vertices and an empty circumsphere, so it is a tetrahedron of their own Delaunay
//! tetrahedralization: the cavity is filled by the tetrahedra of that small tetrahedralization
//! on its side of the cavity's boundary faces, and everything outside stays. Ties (five points
//! on one sphere) may let the small tetrahedralization miss a boundary face; the removal then
//! declines and the caller rebuilds.

use std::collections::HashMap;

use super::{Delaunay3, NO_TET, Tet, morton_keys, morton_ranks, numbered, orient};
use crate::geometry::{Point, Real, point_cloud::bounding_box};

impl Delaunay3 {
    /// The tetrahedralization of the input points but `removed` (input indices), the others
    /// renumbered in their order and the enclosing vertices kept: the same as
    /// [`Delaunay3::new`] of the remaining points. `None` where the cavity cannot be filled in
    /// place: a removed point on the input's bounding box (which places the enclosing vertices
    /// and orders the points) or on its convex hull, one with a duplicate, or a tie (see the
    /// module's notes).
    pub fn without(&self, removed: &[u32]) -> Option<Delaunay3> {
        let n = self.input_len;
        let mut is_removed = vec![false; self.points.len()];
        for &v in removed {
            *is_removed
                .get_mut(v as usize)
                .filter(|_| (v as usize) < n)? = true;
        }
        let (lo, hi) = bounding_box(&self.points[..n]);
        let inside_box = |p: &Point| (0..3).all(|c| lo[c] < p[c] && p[c] < hi[c]);
        let point = |v: u32| self.points[v as usize];
        if removed.iter().any(|&v| !inside_box(&point(v))) {
            return None;
        }
        let twin = |d: &u32| removed.iter().any(|&v| v != *d && point(v) == point(*d));
        if self.duplicates.iter().any(twin) {
            return None;
        }

        let mut in_cavity = vec![false; self.tets.len()];
        let mut cavity = Vec::new();
        for (t, tet) in self.tets.iter().enumerate() {
            if tet.vertices.iter().any(|&v| is_removed[v as usize]) {
                if tet.vertices.iter().any(|&v| self.is_enclosing(v)) {
                    return None;
                }
                in_cavity[t] = true;
                cavity.push(t);
            }
        }
        // The cavity's other vertices, and their own tetrahedralization.
        let mut in_link = vec![false; self.points.len()];
        let mut link: Vec<u32> = Vec::new();
        for &t in &cavity {
            for v in self.tets[t].vertices {
                if !is_removed[v as usize] && !in_link[v as usize] {
                    in_link[v as usize] = true;
                    link.push(v);
                }
            }
        }
        let link_points: Vec<Point> = link.iter().map(|&v| point(v)).collect();
        let filling = match cavity.is_empty() {
            true => None,
            false => Some(Delaunay3::new(&link_points).ok()?),
        };
        let filling_tets = filling.as_ref().map_or(&[][..], |f| &f.tets[..]);
        if filling.as_ref().is_some_and(|f| !f.duplicates.is_empty()) {
            return None;
        }
        let corners = |s: usize| filling_tets[s].vertices.map(|v| link[v as usize]);
        let is_filling_enclosing = |s: usize| {
            let f = filling.as_ref().expect("a filling for a cavity");
            f.tets[s].vertices.iter().any(|&v| f.is_enclosing(v))
        };

        // The filling's faces by their (sorted) vertices.
        let key = |mut face: [u32; 3]| {
            face.sort_unstable();
            face
        };
        let mut faces: HashMap<[u32; 3], Vec<(usize, usize)>> = HashMap::new();
        for s in 0..filling_tets.len() {
            if is_filling_enclosing(s) {
                continue;
            }
            for j in 0..4 {
                faces
                    .entry(key(face(corners(s), j)))
                    .or_default()
                    .push((s, j));
            }
        }
        // Each boundary face of the cavity, and the filling tetrahedron on the cavity's side.
        let mut inside = vec![false; filling_tets.len()];
        let mut seam = vec![[NO_TET; 4]; filling_tets.len()];
        let mut stack = Vec::new();
        for &t in &cavity {
            let tet = self.tets[t];
            for (i, &outside) in tet.neighbors.iter().enumerate() {
                if outside == NO_TET {
                    return None;
                }
                if in_cavity[outside as usize] {
                    continue;
                }
                let on_cavity_side = |&&(s, j): &&(usize, usize)| {
                    let mut v = tet.vertices;
                    v[i] = corners(s)[j];
                    orient(&self.points, v) > 0.0
                };
                let candidates = faces.get(&key(face(tet.vertices, i)))?;
                let &(s, j) = candidates.iter().find(on_cavity_side)?;
                seam[s][j] = outside;
                if !inside[s] {
                    inside[s] = true;
                    stack.push(s);
                }
            }
        }
        // The filling tetrahedra reached from those without crossing the boundary.
        while let Some(s) = stack.pop() {
            for (&outside, &m) in seam[s].iter().zip(&filling_tets[s].neighbors) {
                if outside != NO_TET {
                    continue;
                }
                if m == NO_TET || is_filling_enclosing(m as usize) {
                    return None;
                }
                if !inside[m as usize] {
                    inside[m as usize] = true;
                    stack.push(m as usize);
                }
            }
        }
        let volume = |c: [u32; 4]| {
            let [a, b, c, d] = c.map(point);
            (b - a).dot(&(c - a).cross(&(d - a))) / 6.0
        };
        let before: Real = cavity.iter().map(|&t| volume(self.tets[t].vertices)).sum();
        let filled: Vec<usize> = (0..filling_tets.len()).filter(|&s| inside[s]).collect();
        let after: Real = filled.iter().map(|&s| volume(corners(s))).sum();
        if (after - before).abs() > 1e-9 * before.abs() {
            return None;
        }

        // The old tetrahedra keep their slots (the cavity's left empty), the filling's follow.
        let base = self.tets.len() as u32;
        let mut tets = self.tets.clone();
        tets.extend_from_slice(filling_tets);
        let mut live: Vec<u32> = (0..base).filter(|&t| !in_cavity[t as usize]).collect();
        for &s in &filled {
            let mut neighbors = filling_tets[s].neighbors.map(|m| match m {
                NO_TET => NO_TET,
                m => base + m,
            });
            for (j, &outside) in seam[s].iter().enumerate() {
                if outside == NO_TET {
                    continue;
                }
                neighbors[j] = outside;
                // The outside tetrahedron's face toward the cavity is opposite its one vertex
                // not on the shared face.
                let shared = face(corners(s), j);
                let o = &mut tets[outside as usize];
                let k = (0..4).find(|&k| !shared.contains(&o.vertices[k]))?;
                o.neighbors[k] = base + s as u32;
            }
            tets[base as usize + s] = Tet {
                vertices: corners(s),
                neighbors,
            };
            live.push(base + s as u32);
        }

        // The remaining points renumbered, and the tetrahedra numbered as `new` numbers them.
        let mut renumbered = vec![NO_TET; self.points.len()];
        let mut points = Vec::with_capacity(self.points.len());
        for (v, p) in self.points.iter().enumerate() {
            if !is_removed[v] {
                renumbered[v] = points.len() as u32;
                points.push(*p);
            }
        }
        let input_len = n - is_removed.iter().filter(|&&r| r).count();
        let duplicates = (self.duplicates.iter())
            .filter(|&&d| !is_removed[d as usize])
            .map(|&d| renumbered[d as usize])
            .collect();
        let input = &points[..input_len];
        let ranks = morton_ranks(input, &morton_keys(input));
        let live = live.into_iter().map(|t| {
            let tet = tets[t as usize];
            let vertices = tet.vertices.map(|v| renumbered[v as usize]);
            (Tet { vertices, ..tet }, t)
        });
        let tets = numbered(live, tets.len(), &ranks);
        Some(Delaunay3 {
            points,
            tets,
            duplicates,
            input_len,
        })
    }
}

/// The face of a tetrahedron with `vertices` opposite its vertex `i`.
fn face(vertices: [u32; 4], i: usize) -> [u32; 3] {
    let mut face = [0; 3];
    let others = (0..4).filter(|&k| k != i).map(|k| vertices[k]);
    for (slot, v) in face.iter_mut().zip(others) {
        *slot = v;
    }
    face
}

#[cfg(test)]
mod tests {
    use super::super::tests::random_points;
    use super::*;

    /// `points` but `removed`, in order.
    fn kept(points: &[Point], removed: &[u32]) -> Vec<Point> {
        (points.iter().enumerate())
            .filter(|(i, _)| !removed.contains(&(*i as u32)))
            .map(|(_, p)| *p)
            .collect()
    }

    #[test]
    fn removing_points_in_place_gives_the_tetrahedralization_of_the_rest() {
        // One point, two far apart, neighbours (their cavities merge), and many.
        // (Points on the convex hull or the bounding box are declined; see the next test.)
        let points = random_points(400, 11);
        let d = Delaunay3::new(&points).unwrap();
        let (lo, hi) = bounding_box(&points);
        let mut on_hull = vec![false; d.points.len()];
        for tet in d
            .tets
            .iter()
            .filter(|t| t.vertices.iter().any(|&v| d.is_enclosing(v)))
        {
            for v in tet.vertices {
                on_hull[v as usize] = true;
            }
        }
        let inner = |v: &u32| {
            let p = points.get(*v as usize);
            !on_hull[*v as usize] && p.is_some_and(|p| (0..3).all(|c| lo[c] < p[c] && p[c] < hi[c]))
        };
        let interior = d
            .tets
            .iter()
            .find(|t| t.vertices.iter().all(inner))
            .unwrap();
        let many: Vec<u32> = (0..400).step_by(7).collect();
        for removed in [
            vec![5, 6],
            vec![5, 300],
            interior.vertices[..2].to_vec(),
            many,
        ] {
            let removed: Vec<u32> = removed.into_iter().filter(inner).collect();
            assert!(!removed.is_empty());
            let rebuilt = Delaunay3::new(&kept(&points, &removed)).unwrap();
            let in_place = d.without(&removed).expect("removed in place");
            assert_eq!(in_place.points, rebuilt.points);
            assert_eq!(in_place.tets, rebuilt.tets, "{removed:?}");
            assert_eq!(in_place.input_len(), rebuilt.input_len());
        }
        assert_eq!(d.without(&[]).unwrap().tets, d.tets);
    }

    #[test]
    fn points_on_the_bounding_box_or_with_a_duplicate_are_declined() {
        let mut points = random_points(200, 12);
        let extreme = (0..200).max_by(|&i, &j| points[i].x.total_cmp(&points[j].x));
        points.push(points[17]);
        let d = Delaunay3::new(&points).unwrap();
        assert!(d.without(&[extreme.unwrap() as u32]).is_none());
        assert!(d.without(&[17]).is_none());
        assert!(d.without(&[d.input_len() as u32]).is_none());
        // The duplicate itself, never inserted, goes.
        let without_twin = d.without(&[200]).unwrap();
        assert_eq!(
            without_twin.tets,
            Delaunay3::new(&points[..200]).unwrap().tets
        );
    }
}
