//! Where a hand may go in a scene: contacts a fingertip radius above the support plane, the
//! hand model clear of the plane and of the other objects, and which contacts lie on measured
//! (observed) surface. `docs/method.md`, section "Scenes: support plane, clusters and
//! table-safe grasps".

use kiddo::{ImmutableKdTree, SquaredEuclidean};

use super::barrett::BarrettPose;
use super::contact::Contact;
use super::grasp_plan::HandConfig;
use super::hand_model::{DW, LINK_RADIUS, PALM_RADIUS, hand_solids};
use super::jaw_boxes::{HandFrame, jaw_boxes};
use super::jaw_geometry::JawGeometry;
use super::options::{GraspOptions, HandKind};
use crate::geometry::{Plane, Point, Real, Vector, kd_tree};

/// Options of a [`Workspace`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkspaceOptions {
    /// A fingertip pad's radius, metres: every contact at least this far above the plane, and
    /// the fingertip's end of the distal link too. Default 0.005 (the pad radius of the
    /// grippers' soft contacts).
    pub fingertip_radius: Real,
    /// The jaws a parallel hand is checked with. Default the Franka Hand's; a search sets
    /// its own ([`Workspace::for_grasp`]).
    pub jaw: JawGeometry,
    /// How far back along the approach a parallel hand starts, metres: its boxes are swept
    /// from there to the grasp. Default 0.10, as [`GraspOptions::pre_grasp_distance`].
    pub pre_grasp_distance: Real,
}

impl Default for WorkspaceOptions {
    fn default() -> Self {
        Self {
            fingertip_radius: 0.005,
            jaw: JawGeometry::default(),
            pre_grasp_distance: 0.10,
        }
    }
}

/// The measured points of the object, how near a contact must be to one to be supported,
/// and the viewpoints they were measured from.
#[derive(Debug)]
struct Observed {
    tree: ImmutableKdTree<f64, 3>,
    tolerance: Real,
    viewpoints: Vec<Point>,
}

impl Observed {
    /// The distance from `p` to the nearest measured point.
    fn distance(&self, p: &Point) -> Real {
        let nearest = (self.tree.query(&[p.x, p.y, p.z]))
            .nearest_one::<SquaredEuclidean<f64>>()
            .execute();
        nearest.distance.sqrt()
    }

    /// Whether a measured point lies within the tolerance of `p`.
    fn near(&self, p: &Point) -> bool {
        self.distance(p) <= self.tolerance
    }
}

/// What constrains a grasp besides the object: nothing for a whole object
/// ([`Workspace::default`]).
#[derive(Debug, Default)]
pub struct Workspace {
    plane: Option<Plane>,
    obstacles: Vec<Point>,
    /// The obstacles' points for lookups around a parallel hand's boxes.
    obstacle_tree: Option<ImmutableKdTree<f64, 3>>,
    observed: Option<Observed>,
    options: WorkspaceOptions,
}

impl Workspace {
    /// A scene's workspace: the support `plane` (normal toward the object), the other
    /// clusters' points, and the object's measured points (a contact within `tolerance` of
    /// one is observed).
    pub fn new(
        plane: Option<Plane>,
        obstacles: Vec<Point>,
        measured: &[Point],
        tolerance: Real,
        options: WorkspaceOptions,
    ) -> Self {
        let observed = (!measured.is_empty()).then(|| Observed {
            tree: kd_tree(measured),
            tolerance,
            viewpoints: Vec::new(),
        });
        let obstacle_tree = (!obstacles.is_empty()).then(|| kd_tree(&obstacles));
        Self {
            plane,
            obstacles,
            obstacle_tree,
            observed,
            options,
        }
    }

    /// The workspace whose measured points were seen from `viewpoints`: a contact is then
    /// observed only when its surface also faces one of them. Near a silhouette, the unseen
    /// side's surface lies within the tolerance of the points of the rim; a camera sees no
    /// surface that faces away from it.
    pub fn seen_from(mut self, viewpoints: Vec<Point>) -> Self {
        if let Some(observed) = self.observed.as_mut() {
            observed.viewpoints = viewpoints;
        }
        self
    }

    /// The workspace with the jaws and standoff of the search `grasp` configures.
    pub fn for_grasp(mut self, grasp: &GraspOptions) -> Self {
        self.options.jaw = grasp.jaw;
        self.options.pre_grasp_distance = grasp.pre_grasp_distance;
        self
    }

    /// Whether the workspace constrains anything.
    pub fn is_free(&self) -> bool {
        self.plane.is_none() && self.obstacles.is_empty() && self.observed.is_none()
    }

    /// Whether each contact is supported by the measurements (all true without measured
    /// points): within the tolerance of a measured point, so that the completion does not
    /// place it.
    pub fn supported(&self, contacts: &[Contact]) -> Vec<bool> {
        contacts
            .iter()
            .map(|c| self.observed.as_ref().is_none_or(|o| o.near(&c.position)))
            .collect()
    }

    /// Contacts the measurements do not support: on surface the completion placed. The
    /// search prefers grasps with fewer (docs/method.md, "Scenes: support plane, clusters
    /// and table-safe grasps").
    pub fn unsupported(&self, contacts: &[Contact]) -> usize {
        self.supported(contacts).iter().filter(|s| !**s).count()
    }

    /// How much a grasp relies on the completion: its contacts on completed surface
    /// ([`Self::unsupported`]), then how far the completion reaches to place them. The reach
    /// is 0 when every contact is supported, else 1 + how far beyond the tolerance the
    /// farthest one lies from the measured points, in whole tolerances: the farther a contact
    /// lies from what was measured, the likelier the completion misplaced it
    /// (docs/method.md, "Scenes: support plane, clusters and table-safe grasps"). The search
    /// prefers the least.
    pub fn reliance(&self, contacts: &[Contact]) -> (usize, usize) {
        let Some(observed) = &self.observed else {
            return (0, 0);
        };
        let beyond = (contacts.iter())
            .map(|c| observed.distance(&c.position) - observed.tolerance)
            .filter(|&beyond| beyond > 0.0);
        beyond.fold((0, 0), |(count, reach), beyond| {
            (
                count + 1,
                reach.max(1 + (beyond / observed.tolerance) as usize),
            )
        })
    }

    /// Whether each contact lies on observed surface (all true without measured points):
    /// supported and, when the viewpoints are known, facing one of them.
    pub fn observed(&self, contacts: &[Contact]) -> Vec<bool> {
        let supported = self.supported(contacts);
        let Some(observed) = &self.observed else {
            return supported;
        };
        let faces_a_viewpoint = |c: &Contact| {
            observed.viewpoints.is_empty()
                || (observed.viewpoints.iter()).any(|v| c.normal.dot(&(v - c.position)) > 0.0)
        };
        (contacts.iter().zip(supported))
            .map(|(c, near)| near && faces_a_viewpoint(c))
            .collect()
    }

    /// Whether the grasp can be executed here: every contact a fingertip radius above the
    /// plane, and the hand (when configured) clear of the plane and the obstacles.
    pub fn admits(&self, contacts: &[Contact], hand: Option<&HandConfig>) -> bool {
        let tip = self.options.fingertip_radius;
        if let Some(plane) = &self.plane
            && contacts
                .iter()
                .any(|c| plane.signed_distance(&c.position) < tip)
        {
            return false;
        }
        let Some(hand) = hand else {
            return true;
        };
        let triplet: &[Contact; 3] = match (hand.kind, contacts.try_into()) {
            (HandKind::Barrett, Ok(triplet)) => triplet,
            _ => return self.admits_jaws(contacts, hand),
        };
        let solids = hand_solids(&BarrettPose::of(hand), triplet);
        let axis = solids.approach;
        let palm_back = solids.palm_surface - axis * DW;
        if let Some(plane) = &self.plane {
            // The palm cylinder's lowest point: each end disc's centre less its radius along
            // the plane's normal projected on the disc.
            let tilt = (1.0 - axis.dot(&plane.normal()).powi(2)).max(0.0).sqrt();
            let lowest = plane
                .signed_distance(&solids.palm_surface)
                .min(plane.signed_distance(&palm_back))
                - PALM_RADIUS * tilt;
            if lowest < 0.0 {
                return false;
            }
            for [knuckle, elbow, end] in &solids.fingers {
                let links = [knuckle, elbow].map(|p| plane.signed_distance(p) - LINK_RADIUS);
                if links.iter().any(|d| *d < 0.0) || plane.signed_distance(end) < tip {
                    return false;
                }
            }
        }
        let clear = |p: &Point| {
            let in_palm = {
                let along = (p - palm_back).dot(&axis);
                let radial = ((p - palm_back) - axis * along).norm();
                (0.0..=DW).contains(&along) && radial <= PALM_RADIUS
            };
            let in_links = solids.fingers.iter().any(|[k, e, t]| {
                segment_distance(p, k, e) <= LINK_RADIUS || segment_distance(p, e, t) <= LINK_RADIUS
            });
            !in_palm && !in_links
        };
        self.obstacles.iter().all(clear)
    }
}

impl Workspace {
    /// A parallel gripper's check of a reported configuration: see [`Self::admits_jaws_at`].
    fn admits_jaws(&self, contacts: &[Contact], hand: &HandConfig) -> bool {
        let [first, second] = contacts else {
            return false;
        };
        self.admits_jaws_at(&HandFrame::of(hand, &first.position, &second.position))
    }

    /// Whether a parallel hand at `frame` can be here: every box of the hand ([`jaw_boxes`]:
    /// the closed fingers and the palm at the grasp, the open fingers and the palm swept back
    /// along the approach to the pre-grasp standoff) above the plane, and no obstacle point
    /// inside one. The search asks it of every approach it tries.
    pub fn admits_jaws_at(&self, frame: &HandFrame) -> bool {
        if self.plane.is_none() && self.obstacle_tree.is_none() {
            return true;
        }
        let boxes = jaw_boxes(frame, &self.options.jaw, self.options.pre_grasp_distance);
        if let Some(plane) = &self.plane
            && (boxes.iter().flat_map(|b| b.corners()))
                .any(|corner| plane.signed_distance(&corner) < 0.0)
        {
            return false;
        }
        let Some(tree) = &self.obstacle_tree else {
            return true;
        };
        // The obstacle points within each box's circumscribed sphere, then inside the box.
        !boxes.iter().any(|b| {
            let c = b.centre;
            let reach = Vector::from(b.half_extents).norm_squared();
            tree.query(&[c.x, c.y, c.z])
                .within::<SquaredEuclidean<f64>>(reach)
                .unsorted()
                .execute()
                .iter()
                .any(|near| b.contains(&self.obstacles[near.item as usize]))
        })
    }
}

/// Distance from `p` to the segment `a`–`b`.
fn segment_distance(p: &Point, a: &Point, b: &Point) -> Real {
    let ab = b - a;
    let l2 = ab.norm_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(&ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn contacts_at(z: Real) -> [Contact; 3] {
        [0.0, 2.1, 4.2].map(|a: Real| {
            let n = Vector::new(a.cos(), a.sin(), 0.0);
            Contact::new(Point::new(0.03 * n.x, 0.03 * n.y, z), n)
        })
    }

    #[test]
    fn contacts_closer_to_the_table_than_a_fingertip_are_refused() {
        let table = Plane::from_coefficients([0.0, 0.0, 1.0, 0.0]);
        let workspace = Workspace::new(table, Vec::new(), &[], 0.0, WorkspaceOptions::default());
        assert!(!workspace.admits(&contacts_at(0.003), None));
        assert!(workspace.admits(&contacts_at(0.02), None));
        assert!(Workspace::default().admits(&contacts_at(-1.0), None));
    }

    /// A Franka Hand closing along y on two contacts 40 mm apart at height `z`, approaching
    /// along `approach` (horizontal or straight down), and its configuration.
    fn jaws_at(z: Real, approach: Vector) -> ([Contact; 2], HandConfig) {
        let y = Vector::y();
        let contacts =
            [-1.0, 1.0].map(|side: Real| Contact::new(Point::new(0.0, 0.02 * side, z), y * -side));
        let jaw = JawGeometry::default();
        let x = y.cross(&approach);
        let palm = Point::new(0.0, 0.0, z) - approach * (jaw.palm_depth - jaw.finger_depth / 2.0);
        let frame = HandFrame {
            position: palm,
            x,
            y,
            z: approach,
            width: 0.04,
        };
        let q = frame.rotation().into_inner();
        let hand = HandConfig {
            kind: HandKind::Parallel,
            position: palm.coords.into(),
            orientation: [q.w, q.i, q.j, q.k],
            spread: None,
            extension: None,
            collision_free: true,
        };
        (contacts, hand)
    }

    #[test]
    fn parallel_jaws_whose_palm_or_fingers_reach_below_the_table_are_refused() {
        let table = Plane::from_coefficients([0.0, 0.0, 1.0, 0.0]);
        let workspace = Workspace::new(table, Vec::new(), &[], 0.0, WorkspaceOptions::default());
        // From the side 10 mm up, the palm centre is above the table but the palm's lower
        // half (31.6 mm) is not; 60 mm up, everything is.
        let (contacts, hand) = jaws_at(0.01, Vector::x());
        assert!(hand.position[2] > 0.005);
        assert!(!workspace.admits(&contacts, Some(&hand)));
        let (contacts, hand) = jaws_at(0.06, Vector::x());
        assert!(workspace.admits(&contacts, Some(&hand)));
        // From above, the pads reach half their length (9.25 mm) below the contacts: 6 mm
        // up is too low for them and 30 mm is not.
        let (contacts, hand) = jaws_at(0.006, -Vector::z());
        assert!(!workspace.admits(&contacts, Some(&hand)));
        let (contacts, hand) = jaws_at(0.03, -Vector::z());
        assert!(workspace.admits(&contacts, Some(&hand)));
    }

    #[test]
    fn an_obstacle_in_the_jaws_approach_path_refuses_them() {
        let (contacts, hand) = jaws_at(0.06, Vector::x());
        let free = Workspace::new(None, Vec::new(), &[], 0.0, WorkspaceOptions::default());
        assert!(free.admits(&contacts, Some(&hand)));
        // A point on the approach, behind the palm at the pre-grasp standoff.
        let behind = Point::from(hand.position) - Vector::x() * 0.12;
        let blocked = Workspace::new(None, vec![behind], &[], 0.0, WorkspaceOptions::default());
        assert!(!blocked.admits(&contacts, Some(&hand)));
        // One well beside it does not.
        let beside = Point::new(0.0, 0.5, 0.06);
        let clear = Workspace::new(None, vec![beside], &[], 0.0, WorkspaceOptions::default());
        assert!(clear.admits(&contacts, Some(&hand)));
    }

    #[test]
    fn a_contact_far_from_every_measured_point_is_neither_supported_nor_observed() {
        let measured = [Point::new(0.03, 0.0, 0.05)];
        let workspace = Workspace::new(
            None,
            Vec::new(),
            &measured,
            0.002,
            WorkspaceOptions::default(),
        );
        assert_eq!(workspace.observed(&contacts_at(0.05)), [true, false, false]);
        assert_eq!(workspace.unsupported(&contacts_at(0.05)), 2);
    }

    #[test]
    fn the_reach_counts_tolerances_beyond_the_first_to_the_farthest_contact() {
        let measured = [Point::origin()];
        let workspace = Workspace::new(None, Vec::new(), &measured, 0.002, Default::default());
        let at = |x: Real| Contact::new(Point::new(x, 0.0, 0.0), Vector::x());
        assert_eq!(workspace.reliance(&[at(0.0015), at(-0.001)]), (0, 0));
        assert_eq!(workspace.reliance(&[at(0.0015), at(0.0025)]), (1, 1));
        assert_eq!(workspace.reliance(&[at(0.0045), at(0.0075)]), (2, 3));
        assert_eq!(Workspace::default().reliance(&[at(0.0075)]), (0, 0));
    }

    #[test]
    fn a_contact_facing_away_from_every_viewpoint_is_supported_but_not_observed() {
        // Both contacts lie on measured points; a camera on +x sees only the one facing +x.
        let [toward, away] = [1.0, -1.0]
            .map(|side: Real| Contact::new(Point::new(0.03 * side, 0.0, 0.05), Vector::x() * side));
        let measured = [toward.position, away.position];
        let workspace = Workspace::new(None, Vec::new(), &measured, 0.002, Default::default());
        assert_eq!(workspace.observed(&[toward, away]), [true, true]);
        let workspace = workspace.seen_from(vec![Point::new(0.5, 0.0, 0.3)]);
        assert_eq!(workspace.observed(&[toward, away]), [true, false]);
        assert_eq!(workspace.unsupported(&[toward, away]), 0);
    }
}
