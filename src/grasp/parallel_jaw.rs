//! A parallel-jaw gripper on an antipodal pair (docs/method.md, "Grippers and soft
//! contacts"): where the hand goes, and whether it fits.
//!
//! *Hand frame.* Origin `position` = the centre of the palm surface; z = the approach (from
//! the palm towards the object); y = the closing direction, from finger 1's contact to
//! finger 2's; x = y × z. The pads' centres lie at depth `palm_depth − finger_depth / 2`
//! along z. The contacts lie on the pads' faces: at their centres, or moved by (a, b)
//! along (x, z), as far as the contact patch of radius r still fits on the face (|a| ≤
//! finger_width / 2 − r, |b| ≤ finger_depth / 2 − r; see `pad_offsets`): position = m −
//! x a − z (palm_depth − finger_depth / 2 + b), m the pair's midpoint.
//!
//! *Approach.* Every direction perpendicular to the closing axis that moves the hand into
//! the object, in steps of [`APPROACH_STEP`] (22.5°), the first whose hand fits: straight
//! in from outside (along the direction from m to the centre of mass c, made perpendicular
//! to the closing axis), then turned about the closing axis by ±22.5°, ±45°, ±67.5° and
//! ±90° — the whole half circle of directions with approach · (c − m) ≥ 0; at each, the
//! contacts at the pads' centres first, then moved on the faces. (The other half
//! would move the hand away from the object's middle as it closes in: the answer promises
//! an approach into the object, so those are not tried.)
//!
//! *Fit.* The opening (the pair's distance) must lie within the jaws' range with the
//! clearance on each side; then no box of [`jaw_boxes`] may meet the object: each closed
//! finger's outline ([`CLEARANCE`] outside its contact: the pad fits flat against the
//! surface and the finger reaches the contact), the palm box behind the palm surface, and
//! the open fingers and the palm swept along the approach from the pre-grasp standoff to
//! the grasp (the hand can come in).

use nalgebra::Rotation3;

use super::contact::Contact;
use super::grasp_plan::HandConfig;
pub use super::jaw_boxes::CLEARANCE;
use super::jaw_boxes::{HandFrame, jaw_boxes};
use super::jaw_geometry::JawGeometry;
use super::options::HandKind;
use crate::geometry::{Crossing, SurfaceRays};
use crate::geometry::{Point, Real, Vector, perpendicular};

/// Approach directions tried about the closing axis: 0, ±1, ±2, ±3, ±4 steps (to ±90°).
pub const APPROACHES: usize = 9;
/// Angle between two approaches tried, radians (22.5°).
pub const APPROACH_STEP: Real = std::f64::consts::PI / 8.0;

/// The parallel-jaw configuration for `pair` (`[f1, f2]`), or `None` when the pair is
/// degenerate or its width is outside the jaws' opening. A hand fits when it is clear of
/// the object and `admits` its frame (in a scene: clear of the table and the other
/// objects, [`super::Workspace::admits_jaws_at`]). The configuration says
/// `collision_free: false` when no approach fits.
pub fn parallel_config(
    pair: &[Contact; 2],
    jaw: &JawGeometry,
    center_of_mass: &Point,
    pre_grasp_distance: Real,
    object: &SurfaceRays,
    admits: impl Fn(&HandFrame) -> bool,
    scratch: &mut Vec<Crossing>,
) -> Option<HandConfig> {
    let [f1, f2] = [pair[0].position, pair[1].position];
    let span = f2 - f1;
    let width = span.norm();
    let fits =
        width > 0.0 && width >= jaw.opening_min && width + 2.0 * CLEARANCE <= jaw.opening_max;
    if !fits {
        return None;
    }
    let y = span / width;
    let mid = Point::from((f1.coords + f2.coords) / 2.0);
    let outward = mid - center_of_mass;
    let base = (outward - y * outward.dot(&y))
        .try_normalize(1e-12)
        .unwrap_or_else(|| perpendicular(&y));
    let offsets = pad_offsets(jaw);
    let mut first = None;
    for k in approach_order() {
        let angle = APPROACH_STEP * k as Real;
        let turn = Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(y), angle);
        // The hand comes from outside (along `base`) towards the object.
        let z = -(turn * base);
        for &offset in &offsets {
            let frame = place(&mid, &y, &z, width, offset, jaw);
            let free =
                admits(&frame) && !collides(&frame, jaw, pre_grasp_distance, object, scratch);
            let config = hand(&frame, free);
            if free {
                return Some(config);
            }
            first.get_or_insert(config);
        }
    }
    first
}

/// Where on the pads' faces the contacts may lie, (across, along the approach) from the
/// pads' centres: the centre first, then the farthest the contact patch still fits on the
/// face (a patch of radius r at least r inside each edge), on each side and at each corner.
fn pad_offsets(jaw: &JawGeometry) -> Vec<[Real; 2]> {
    let across = (jaw.finger_width / 2.0 - jaw.pad_radius).max(0.0);
    let along = (jaw.finger_depth / 2.0 - jaw.pad_radius).max(0.0);
    let all = [
        [0.0, 0.0],
        [0.0, along],
        [0.0, -along],
        [across, 0.0],
        [-across, 0.0],
        [across, along],
        [-across, along],
        [across, -along],
        [-across, -along],
    ];
    // Each once (without room across or along, several coincide).
    let mut offsets: Vec<[Real; 2]> = Vec::with_capacity(all.len());
    for o in all {
        if !offsets.contains(&o) {
            offsets.push(o);
        }
    }
    offsets
}

/// 0, 1, −1, 2, −2, 3, −3, 4, −4: the turns tried, in steps of [`APPROACH_STEP`].
fn approach_order() -> impl Iterator<Item = i32> {
    (0..APPROACHES as i32).map(|i| {
        let step = (i + 1) / 2;
        if i % 2 == 1 { step } else { -step }
    })
}

/// The hand frame with the contacts `offset` (across, along the approach) from the pads'
/// centres.
fn place(
    mid: &Point,
    y: &Vector,
    z: &Vector,
    width: Real,
    offset: [Real; 2],
    jaw: &JawGeometry,
) -> HandFrame {
    let x = y.cross(z);
    let [across, along] = offset;
    HandFrame {
        position: mid - x * across - z * (jaw.palm_depth - jaw.finger_depth / 2.0 + along),
        x,
        y: *y,
        z: *z,
        width,
    }
}

/// The configuration the answer reports for the hand at `frame`.
fn hand(frame: &HandFrame, collision_free: bool) -> HandConfig {
    let q = frame.rotation().into_inner();
    HandConfig {
        kind: HandKind::Parallel,
        position: frame.position.coords.into(),
        orientation: [q.w, q.i, q.j, q.k],
        spread: None,
        extension: None,
        collision_free,
    }
}

/// Whether any box of the hand at `frame` meets the object.
fn collides(
    frame: &HandFrame,
    jaw: &JawGeometry,
    pre_grasp_distance: Real,
    object: &SurfaceRays,
    scratch: &mut Vec<Crossing>,
) -> bool {
    let mesh = object.parry_mesh();
    jaw_boxes(frame, jaw, pre_grasp_distance)
        .iter()
        .any(|b| b.meets_surface(mesh) || object.contains(&b.centre, scratch))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_approaches_are_tried_nearest_the_outside_first_and_each_once() {
        let order: Vec<i32> = approach_order().collect();
        assert_eq!(order, vec![0, 1, -1, 2, -2, 3, -3, 4, -4]);
    }

    #[test]
    fn contacts_move_on_the_pads_only_as_far_as_the_patch_still_fits() {
        let jaw = JawGeometry::default();
        let offsets = pad_offsets(&jaw);
        assert_eq!(offsets[0], [0.0, 0.0], "the centre first");
        assert_eq!(offsets.len(), 9);
        for [a, b] in offsets {
            assert!(a.abs() + jaw.pad_radius <= jaw.finger_width / 2.0 + 1e-12);
            assert!(b.abs() + jaw.pad_radius <= jaw.finger_depth / 2.0 + 1e-12);
        }
        let square = JawGeometry {
            finger_width: 0.01,
            finger_depth: 0.01,
            ..jaw
        };
        assert_eq!(
            pad_offsets(&square),
            vec![[0.0, 0.0]],
            "no room: the centre only"
        );
    }
}
