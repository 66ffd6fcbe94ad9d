//! A simple solid model of the BarrettHand BH8 at a [`BarrettPose`], checked against the object
//! mesh for collision with parry (docs/method.md, *Barrett hand*: "a colliding configuration is not
//! returned as feasible").
//!
//! Dimensions. The link lengths are the Denavit–Hartenberg constants of the BH8-series
//! User's Manual (Barrett Technology, document D3000, section 9.5 "Kinematics"):
//! Aw = 25 mm (palm centre to a finger's base axis), A1 = 50 mm (base axis to the knuckle),
//! A2 = 70 mm (proximal link), A3 = 50 mm (distal link, to the fingertip). The palm's depth
//! and radius are the 280 series' (the BH8-282 is one): see [`DW`] and [`PALM_RADIUS`]. The
//! link radius is not a D-H constant; it is our estimate of the outline (fingers about 25 mm
//! wide), on the large side, so that "collision-free" errs towards caution.
//!
//! Checked against public descriptions of the BH8-282 (each constant's own comment says
//! what agrees): Barrett's ROS description as kept by Robotnik
//! (`barrett_hand_common/barrett_hand_description/urdf/bh282.urdf.xacro`) and OpenRAVE's
//! `src/robots/barretthand.kinbody.xml`. Aw, A1 and A2 agree with both; A3, the link
//! radius and the palm's depth are not given by either as numbers (the distal link, the
//! finger and the palm are meshes there); the palm radius agrees with OpenRAVE's former
//! cylinder. Dw as used here (the palm's depth behind its surface) is longer than the
//! xacro's palm, whose knuckle axes lie 59.1 mm above its base: the model errs large.
//!
//! Model. Palm: a cylinder of radius [`PALM_RADIUS`] from the palm surface back Dw along
//! −z. Each finger lies in the plane through the palm axis and its contact: knuckle at
//! Aw + A1 from the palm centre on the palm surface, towards the contact's azimuth; a
//! two-link planar chain (A2, A3) whose tip stops [`FINGERTIP_CLEARANCE`] plus the link
//! radius off the contact along the contact's outward normal (the fingertip touches, it does
//! not dig in), elbow on the side away from the palm axis (the fingers close inwards). When
//! the tip is out of reach the links point straight at it. Links are capsules. The palm
//! frame is the one of [`super::barrett`].
//!
//! This is not the BH8's exact inverse kinematics (its coupled proximal/distal joints,
//! Algorithm 2's remark); it decides whether the hand's volume is clear of the object.

use parry3d_f64::math::{Pose, Rotation, Vector as PVector};
use parry3d_f64::query::intersection_test;
use parry3d_f64::shape::{Capsule, Cylinder};

use super::barrett::{BarrettPose, barrett_pose};
use super::contact::Contact;
use super::grasp_plan::HandConfig;
use super::options::HandKind;
use crate::geometry::{Crossing, SurfaceRays};
use crate::geometry::{Point, Real, Vector, perpendicular};

/// Aw: palm centre to a finger's base (spread) axis, metres (BH8 manual, D-H table).
/// Agrees: bh282.urdf.xacro puts `bh_j11_joint`/`bh_j21_joint` at x = ∓0.025 m; OpenRAVE
/// puts Finger0-0/Finger1-0 at y = ∓0.025 m.
pub const AW: Real = 0.025;
/// A1: base axis to the knuckle (proximal joint), metres. Agrees: `bh_j12_joint` at
/// 0.05 m along the knuckle link (xacro); Finger0-1 at 0.05 m (OpenRAVE).
pub const A1: Real = 0.050;
/// A2: proximal link length, metres. Agrees: `bh_j13_joint` at (0.069936, 0.003) m from
/// the proximal joint (xacro), 70.0 mm long and 2.46° off the link's axis (the manual's
/// Φ2); 0.07 m (OpenRAVE).
pub const A2: Real = 0.070;
/// A3: distal link length, metres. The xacro and OpenRAVE give the distal link only as a
/// mesh; public forward-kinematics code written from Barrett's support wiki (page
/// "Hand/280/KinematicsJointRangesConversionFactors") uses the same 50 mm, with Aw, A1 and
/// A2 as here.
pub const A3: Real = 0.050;
/// Dw: wrist frame to the knuckle axes, used as the palm body's depth behind the palm
/// surface, metres. 76 mm for the 280 series (BH8-280/282): the D-H table of Barrett's
/// support wiki (page "Hand/280/KinematicsJointRangesConversionFactors"), as the
/// wiki-derived forward-kinematics code gives it. (The 84 mm of manual D3000 is the
/// BH8-262's.) The xacro's knuckle axes lie 0.0252 + 0.0339 = 59.1 mm above its palm base,
/// so as a depth behind the palm surface this errs large.
pub const DW: Real = 0.076;
/// Palm body radius, metres: the palm cylinder of the BH8-280 URDF (radius 0.045 m).
/// OpenRAVE's former palm cylinder (0.05 m, commented out in barretthand.kinbody.xml) was
/// larger.
pub const PALM_RADIUS: Real = 0.045;
/// Finger link capsule radius, metres (estimate: links about 25 mm wide). Not checked:
/// no public description gives the finger's width as a number.
pub const LINK_RADIUS: Real = 0.0125;
/// Gap left between a fingertip capsule and its contact, metres.
pub const FINGERTIP_CLEARANCE: Real = 0.001;

/// The hand's solids at one pose.
#[derive(Debug, Clone, PartialEq)]
pub struct HandSolids {
    /// Palm cylinder: centre of its top (the palm surface) and its axis (approach).
    pub palm_surface: Point,
    pub approach: Vector,
    /// Per finger (thumb first): knuckle, elbow, fingertip centres.
    pub fingers: [[Point; 3]; 3],
    /// Whether each fingertip is within the links' reach.
    pub reachable: [bool; 3],
}

/// Places the model at `pose` for `contacts` (thumb first).
pub fn hand_solids(pose: &BarrettPose, contacts: &[Contact; 3]) -> HandSolids {
    let z = pose.approach;
    let palm = pose.position;
    let mut fingers = [[palm; 3]; 3];
    let mut reachable = [false; 3];
    for (j, c) in contacts.iter().enumerate() {
        let tip = c.position + c.normal * (LINK_RADIUS + FINGERTIP_CLEARANCE);
        // Radial direction of the finger's plane: the tip's azimuth about the palm axis.
        let rel = tip - palm;
        let radial = (rel - z * rel.dot(&z))
            .try_normalize(1e-12)
            .unwrap_or_else(|| perpendicular(&z));
        let knuckle = palm + radial * (AW + A1);
        // Planar coordinates (along radial, along z) of the tip relative to the knuckle.
        let to_tip = tip - knuckle;
        let (u, h) = (to_tip.dot(&radial), to_tip.dot(&z));
        let dist = (u * u + h * h).sqrt();
        let elbow = if dist >= A2 + A3 || dist <= (A2 - A3).abs() || dist == 0.0 {
            knuckle + to_tip * (A2 / dist.max(1e-12))
        } else {
            // Law of cosines; of the two elbows take the one farther from the palm axis.
            let along = (A2 * A2 - A3 * A3 + dist * dist) / (2.0 * dist);
            let off = (A2 * A2 - along * along).max(0.0).sqrt();
            let (eu, eh) = (u / dist, h / dist);
            let (nu, nh) = (eh, -eu); // perpendicular in the finger plane
            let sign = if nu >= 0.0 { 1.0 } else { -1.0 };
            let pu = along * eu + sign * off * nu;
            let ph = along * eh + sign * off * nh;
            knuckle + radial * pu + z * ph
        };
        reachable[j] = dist <= A2 + A3;
        fingers[j] = [knuckle, elbow, tip];
    }
    HandSolids {
        palm_surface: palm,
        approach: z,
        fingers,
        reachable,
    }
}

fn pv(p: &Point) -> PVector {
    PVector::new(p.x, p.y, p.z)
}

/// The Barrett configuration of a triplet (Algorithm 2) and whether it is collision-free:
/// the palm outside the object and no solid of the hand model intersecting it. `None` for a
/// collinear triplet.
pub fn barrett_config(
    contacts: &[Contact; 3],
    object: &SurfaceRays,
    scratch: &mut Vec<Crossing>,
) -> Option<HandConfig> {
    let pose = barrett_pose(contacts, object, scratch)?;
    let solids = hand_solids(&pose, contacts);
    let free = pose.palm_clearance > 0.0 && !collides(&solids, object, scratch);
    let q = pose.orientation.into_inner();
    Some(HandConfig {
        kind: HandKind::Barrett,
        position: pose.position.coords.into(),
        orientation: [q.w, q.i, q.j, q.k],
        spread: Some(pose.spread),
        extension: Some(pose.extension),
        collision_free: free,
    })
}

/// Whether any solid of the hand intersects the object (surfaces touching, or a solid
/// entirely inside it).
pub fn collides(solids: &HandSolids, object: &SurfaceRays, scratch: &mut Vec<Crossing>) -> bool {
    let mesh = object.parry_mesh();
    let identity = Pose::IDENTITY;
    let hit = |pose: &Pose, shape: &dyn parry3d_f64::shape::Shape| {
        // An unsupported pair would be a parry bug; count it as a collision, never as free.
        intersection_test(pose, shape, &identity, mesh).map_or(true, |i| i.intersecting)
    };
    // Palm: parry's cylinder is along its local y axis, centred; shift it back by Dw/2.
    let centre = solids.palm_surface - solids.approach * (DW / 2.0);
    let rotation = Rotation::from_rotation_arc(PVector::Y, pv(&Point::from(solids.approach)));
    let palm_pose = Pose::from_parts(pv(&centre), rotation);
    if hit(&palm_pose, &Cylinder::new(DW / 2.0, PALM_RADIUS)) || object.contains(&centre, scratch) {
        return true;
    }
    for [knuckle, elbow, tip] in &solids.fingers {
        for (a, b) in [(knuckle, elbow), (elbow, tip)] {
            let capsule = Capsule::new(pv(a), pv(b), LINK_RADIUS);
            if hit(&identity, &capsule) {
                return true;
            }
            let mid = Point::from((a.coords + b.coords) / 2.0);
            if object.contains(&mid, scratch) {
                return true;
            }
        }
    }
    false
}
