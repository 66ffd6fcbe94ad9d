//! The shadow volume of a view: the observed surface extruded along the view rays down to the
//! table, and (with a back plane) no deeper behind it than the deepest point the view saw.

use super::table_frame::TableFrame;
use crate::geometry::{Point, RangeImage, Real, Vector};

/// The shadow's far limit: a plane perpendicular to the table, behind the observed points.
#[derive(Debug, Clone, Copy)]
pub struct BackPlane {
    /// Unit direction in the table, away from the viewer.
    pub direction: Vector,
    /// The plane's offset along `direction` from the frame's origin.
    pub offset: Real,
}

/// Points on the shadow volume's hidden boundary: where each object return's ray, continued
/// beyond it, meets the table before the back plane (when there is one) and within
/// `max_length` of the return (the shadow's floor); from the returns on the object's
/// silhouette, points along that continued ray at `spacing` up to the first of the three
/// (the shadow's walls); and a grid of `spacing` on the back plane, where the object hides
/// it (the back wall).
pub fn shadow_volume(
    object: &[Point],
    image: &RangeImage,
    frame: &TableFrame,
    spacing: Real,
    max_length: Real,
    back: Option<&BackPlane>,
) -> Vec<Point> {
    let mut out = Vec::new();
    if spacing <= 0.0 {
        return out;
    }
    for p in object {
        let Some(dir) = (p - image.origin).try_normalize(1e-12) else {
            continue;
        };
        let height = frame.local(p)[2];
        let descent = -dir.dot(&frame.normal);
        let to_table = if descent > 1e-6 {
            height / descent
        } else {
            Real::INFINITY
        };
        let to_back = back.map_or(Real::INFINITY, |back| {
            let behind = back.offset - (p - frame.origin).dot(&back.direction);
            let recedes = dir.dot(&back.direction);
            match (behind > 0.0, recedes > 1e-6) {
                (false, _) => 0.0,
                (true, true) => behind / recedes,
                (true, false) => Real::INFINITY,
            }
        });
        let length = to_table.min(to_back).min(max_length);
        if to_table <= to_back.min(max_length) {
            out.push(p + dir * to_table);
        }
        if image.on_silhouette(p) {
            let steps = (length / spacing) as usize;
            out.extend((1..steps).map(|k| p + dir * (k as Real * spacing)));
        }
    }
    if let Some(back) = back {
        out.extend(back_wall(object, image, frame, spacing, back));
    }
    out
}

/// The grid of `spacing` on the back plane, across the object's width and up to its height,
/// whose points the object hides from the view.
fn back_wall(
    object: &[Point],
    image: &RangeImage,
    frame: &TableFrame,
    spacing: Real,
    back: &BackPlane,
) -> Vec<Point> {
    let across = frame.normal.cross(&back.direction);
    let (mut lo, mut hi, mut top) = (Real::INFINITY, Real::NEG_INFINITY, 0.0);
    for p in object {
        let w = (p - frame.origin).dot(&across);
        (lo, hi) = (lo.min(w), hi.max(w));
        top = Real::max(top, frame.local(p)[2]);
    }
    if lo > hi {
        return Vec::new();
    }
    let columns = ((hi - lo) / spacing) as usize + 1;
    let rows = (top / spacing) as usize + 1;
    let foot = frame.origin + back.direction * back.offset;
    (0..columns)
        .flat_map(|i| (0..rows).map(move |j| (i, j)))
        .map(|(i, j)| {
            foot + across * (lo + (i as Real + 0.5) * spacing)
                + frame.normal * ((j as Real + 0.5) * spacing)
        })
        .filter(|q| image.hidden_by_object(q))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Plane;

    /// A 40 mm cube's front face (x = 0) and top seen from a camera 0.5 m in front of it and
    /// 0.4 m up, the table around it: its shadow, and the frame and back plane of the view.
    fn cube_view() -> (Vec<Point>, RangeImage, TableFrame, BackPlane) {
        let step = 0.002;
        let grid = |n: usize| (0..=n).map(move |i| i as Real * step);
        let front =
            grid(20).flat_map(|y| grid(19).map(move |z| Point::new(0.0, y - 0.02, z + 0.002)));
        let top = grid(15).flat_map(|x| grid(20).map(move |y| Point::new(x, y - 0.02, 0.04)));
        let object: Vec<Point> = front.chain(top).collect();
        let table: Vec<Point> = (0..150)
            .flat_map(|i| {
                (0..100)
                    .map(move |j| Point::new(i as Real * step - 0.1, j as Real * step - 0.1, 0.0))
            })
            .collect();
        let camera = Point::new(-0.5, 0.0, 0.4);
        let image = RangeImage::new(camera, &table, &object).expect("an image");
        let support = Plane::through(&Point::origin(), &Vector::z()).expect("the table");
        let frame = TableFrame::new(&support, &Point::new(0.015, 0.0, 0.02));
        let back = BackPlane {
            direction: Vector::x(),
            offset: 0.03 + step - 0.015,
        };
        (object, image, frame, back)
    }

    #[test]
    fn the_back_plane_ends_the_shadow_and_closes_it() {
        let (object, image, frame, back) = cube_view();
        let shadow = shadow_volume(&object, &image, &frame, 0.002, 1.0, Some(&back));
        assert!(!shadow.is_empty());
        assert!(shadow.iter().all(|p| p.x <= 0.032 + 1e-9 && p.z >= -1e-9));
        // The back wall: points on the plane up to about the cube's height.
        let wall: Vec<&Point> = shadow
            .iter()
            .filter(|p| (p.x - 0.032).abs() < 1e-9)
            .collect();
        let top = wall.iter().map(|p| p.z).fold(0.0, Real::max);
        assert!(
            wall.len() > 50 && top > 0.03,
            "{} wall points up to {top}",
            wall.len()
        );
    }

    #[test]
    fn without_a_back_plane_the_shadow_reaches_the_table_far_behind() {
        let (object, image, frame, _) = cube_view();
        let shadow = shadow_volume(&object, &image, &frame, 0.002, 1.0, None);
        // The ray over the top's back edge meets the table 59 mm behind it.
        let far = shadow
            .iter()
            .map(|p| p.x)
            .fold(Real::NEG_INFINITY, Real::max);
        assert!(far > 0.08, "the shadow ends at x = {far}");
        assert!(shadow.iter().all(|p| p.z >= -1e-9));
    }
}
