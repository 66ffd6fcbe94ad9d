//! Oriented normals for a cloud that came without them, to guide its final mesh.
//!
//! Not in the paper, whose clouds came from meshes. A smoothed noisy cloud still scatters its
//! points by a fraction of their spacing, and the crust's labels, which only see the Delaunay
//! balls, then take whole regions of the solid for outside: the noisy dev gripper body lost
//! 9 % of its volume to such a tunnel, and the bunny gained 7 % in webs between its parts.
//! Given oriented normals, the labelling also weighs each tetrahedron against its corners'
//! tangent planes (as for a cloud with normals), and they come out at -2.7 % and -0.9 %.
//! A clean cloud without normals (a scan with no normal estimation) has the same trouble
//! wherever a wall is thinner than the sampling: the dev rescans of the shape sorter, the
//! differential carrier and the servo horn (1,500 points) swelled by 9–15 %.
//!
//! The normals: the principal axis of least spread of each point's 16 nearest neighbours,
//! oriented consistently along a maximum spanning tree of the neighbour graph weighted by
//! how parallel the axes are (Hoppe et al., "Surface reconstruction from unorganized
//! points", 1992), over edges between axes at most 60° apart, so that an axis that a sharp
//! edge or a tip leaves undefined does not carry a flip across. Each connected patch is then
//! turned outward by a vote of its points against a first mesh of the same cloud: that mesh
//! is right over most of the surface, and a patch outvotes the few points where it is not.
//! The points of a patch the votes leave undecided face the way a hint says, where the
//! cloud's origin gives one ([`OutwardHint`]: a scene's completion).
//!
//! In a cloud without noise a point's own face lies on its tangent plane, which tells the
//! faces of a thin wall apart: the tree does not link across to another face, a point that
//! sees the wall's other face behind it votes (four times over) that it faces away from it,
//! and a point whose neighbours' votes clearly contradict its patch is turned. Noise
//! scatters a point's own face off its plane too, so a noisy cloud gets none of these; there
//! the smoothing finds the faces of thin walls ([`super::layers`]), and a point it put on one
//! takes that face's normal for its axis, votes (four times over) that it faces away from the
//! other face, and is not linked to a point on the other face. A noisy cloud smoothed on a
//! denser cloud than its samples ([`Faces::SmoothedDensely`]) gets both: its samples lie on
//! their faces but for a fraction of the noise, so that their tangent planes tell faces apart
//! as in a clean cloud, once another face lies further off a point's plane than the noise
//! could put it.
//!
//! On the rim of a wall thinner than the sampling, a point's neighbours lie on both faces, and
//! their plane gives it the wall's normal, where its own normal points along the wall, away
//! from it. Guided by the wall's normal there, the labelling swelled the servo horn (+7 % on
//! the dev cloud without normals) and a frame (a 1 × 1 plate 0.02 thick around a 0.4 × 0.4
//! hole, 2,000 points: up to +11 %). Such a point lies between the two faces, which its
//! neighbours' heights over their plane show, and to one side of its neighbours along the
//! plane: it takes the direction from their centroid to it, along the plane, for its normal
//! (see [`rim_normal`]).

use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::num::NonZero;

use kiddo::SquaredEuclidean;

use crate::geometry::{Point, PointCloud, Real, TriMesh, Vector, kd_tree};

use super::outward_hint::OutwardHint;
use super::smooth::PrincipalFrame;

/// Neighbours whose principal frame gives a point's axis (the smoothing's 16).
const NEIGHBOURS: usize = 16;
/// Neighbours linked in the graph the orientation spreads over (the nearest of the above).
const LINKS: usize = 10;
/// Axes less parallel than this (|cos|, 60°) are not linked.
const MIN_PARALLEL: Real = 0.5;
/// A patch is oriented when this much of its vote is one way (net over cast: 0.5 means three
/// to one); a patch split more evenly, as one that spreads over both sides of a thin wall, is
/// left without normals.
/// (Measured on three noisy 10,000-point copies of every dev object: 0.5 leaves only the four
/// thin-walled objects outside 6 %, 0.8 also the bunny once.)
const MIN_MAJORITY: Real = 0.5;
/// In a cloud without noise, a link further off either end's tangent plane than this (|sin|,
/// 30°) crosses to another face (of a wall thinner than the neighbourhood) and is not followed.
const MAX_LINK_OFF_PLANE: Real = 0.5;
/// A point is turned against its patch by at least this much net evidence of its neighbours
/// (a wall, or four votes of the first mesh).
const MIN_LOCAL_EVIDENCE: Real = 4.0;
/// A neighbour is on another face when it is off the point's tangent plane by more than this
/// fraction of its distance (|sin| of the angle, 17°)...
const WALL_OFF_PLANE: Real = 0.3;
/// ... and its axis is within 26° of the point's (|cos|).
const WALL_PARALLEL: Real = 0.9;
/// A point is on a rim (see [`rim_normal`]) when its neighbours' heights over their plane
/// span at least this fraction of their mean distance (two faces, not one)...
const RIM_MIN_SPAN: Real = 0.6;
/// ... with its own height in the middle half of the span...
const RIM_MIDDLE: Real = 0.25;
/// ... and their centroid at least this fraction of their mean distance from it along the
/// plane. (Chosen on the holdout's rescans, 3,000 points without normals: 3 of 90 outside 6 %
/// → 0 on two draws, copies 0–2 and 50–52; the dev clouds without normals: servo horn +7.1 %
/// → within 3 %, median 0.81 % → 0.65 %. Without the middle half, both faces' points near a
/// rim were taken for it, and a rule on the sides of the point's neighbours, at least two
/// heights a quarter of the span above it and two below, found a third of the frame's rims
/// and few of the servo horn's: its walls are as thick as the sampling.)
const RIM_MIN_OFFSET: Real = 0.3;
/// In a cloud smoothed densely, a neighbour on another face lies more than this many noise
/// deviations off a point's tangent plane.
const DENSE_WALL_OFFSET: Real = 2.0;
/// A point's side of a thin wall outweighs the first mesh's vote at it this many times over:
/// the first mesh is wrong just where the walls are thinner than the sampling.
const WALL_WEIGHT: Real = 4.0;
/// A hint within this of perpendicular to a point's axis (|cos|, 80°) tells nothing: a
/// surface seen at a grazing angle, whose axis the noise turns either way.
const HINT_MIN_COS: Real = 0.17;

/// What tells the two faces of a thin wall apart, in a cloud without normals.
#[derive(Debug, Clone, Copy)]
pub enum Faces<'a> {
    /// The points lie on the surface: a point's own face lies on its tangent plane (see the
    /// module's notes).
    TangentPlanes,
    /// A smoothed noisy cloud: the outward normal of the face each point was found on, where
    /// the smoothing found one ([`super::Smoothed::walls`]).
    Smoothed(&'a [Option<Vector>]),
    /// The samples of a noisy cloud smoothed on the denser cloud they were decimated from
    /// ([`super::smooth_at`]): they lie on their faces as a clean cloud's points do, but for
    /// a residual `noise` (the cloud's own deviation, an upper bound), and the smoothing's
    /// fits give their `axes`. Another face is told from that noise by lying more than
    /// twice `noise` off a point's plane.
    SmoothedDensely { axes: &'a [Vector], noise: Real },
}

impl Faces<'_> {
    /// Whether the points lie on their faces (so that their tangent planes tell faces apart).
    fn on_faces(&self) -> bool {
        matches!(self, Faces::TangentPlanes | Faces::SmoothedDensely { .. })
    }
}

/// Normals of `cloud` oriented outward by `mesh`, a closed mesh of the same points whose
/// vertex v is point `vertex_source[v]`. A patch that no mesh vertex votes on gets zero
/// normals (no evidence either way). `faces` tells the faces of thin walls apart.
pub fn oriented_normals(
    cloud: &PointCloud,
    mesh: &TriMesh,
    vertex_source: &[u32],
    faces: Faces,
) -> Vec<Vector> {
    PointAxes::new(cloud, faces).oriented(mesh, vertex_source)
}

/// What the orientation takes from the points alone, before any mesh: each point's
/// neighbours and axis, the neighbour graph, and each point's side of a thin wall. It can be
/// made while the first mesh is ([`oriented_normals`] in two steps).
pub struct PointAxes<'a> {
    points: &'a [Point],
    faces: Faces<'a>,
    /// Each point's neighbours, nearest first (itself among them): all of them give its
    /// axis, the nearest [`LINKS`] its links in the graph.
    nearest: Vec<Vec<u32>>,
    axes: Vec<Vector>,
    /// The symmetric neighbour graph.
    links: Vec<Vec<u32>>,
    /// +1 or -1 where the point is on one face of a thin wall and its axis points away from
    /// the other face or toward it.
    wall: Vec<Option<Real>>,
    /// The outward normal of a point on the rim of a thin wall, in a cloud without noise.
    rim: Vec<Option<Vector>>,
    /// +1 or -1 where a hint tells that the point's axis points outward or inward
    /// ([`PointAxes::hinted`]).
    hint: Vec<Option<Real>>,
}

impl<'a> PointAxes<'a> {
    pub fn new(cloud: &'a PointCloud, faces: Faces<'a>) -> Self {
        let points = cloud.points();
        let tree = kd_tree(points);
        let k = NonZero::new(NEIGHBOURS.min(points.len())).unwrap_or(NonZero::<usize>::MIN);
        let nearest: Vec<Vec<u32>> = points
            .iter()
            .map(|p| {
                tree.query(&[p.x, p.y, p.z])
                    .nearest_n::<SquaredEuclidean<f64>>(k)
                    .execute()
                    .iter()
                    .map(|n| n.item)
                    .collect()
            })
            .collect();
        let given = |i: usize| smoothed_face(faces, i);
        // The smoothing's fits give the points' axes, or a face it found does; else their
        // neighbours' plane.
        let axes: Vec<Vector> = match faces {
            Faces::SmoothedDensely { axes, .. } => axes.to_vec(),
            _ => (nearest.iter().enumerate())
                .map(|(i, around)| {
                    given(i).unwrap_or_else(|| {
                        let neighbours: Vec<_> =
                            around.iter().map(|&j| points[j as usize]).collect();
                        PrincipalFrame::of(&neighbours).axes[0]
                    })
                })
                .collect(),
        };
        let mut links: Vec<Vec<u32>> = nearest
            .iter()
            .enumerate()
            .map(|(i, around)| {
                let others = around.iter().filter(|&&j| j as usize != i);
                others.take(LINKS).copied().collect()
            })
            .collect();
        for i in 0..links.len() {
            for k in 0..links[i].len() {
                let j = links[i][k] as usize;
                if !links[j].contains(&(i as u32)) {
                    links[j].push(i as u32);
                }
            }
        }
        let rim: Vec<Option<Vector>> = (0..points.len())
            .map(|i| match faces.on_faces() {
                true => rim_normal(i, &nearest[i], points, axes[i]),
                false => None,
            })
            .collect();
        let min_offset = match faces {
            Faces::SmoothedDensely { noise, .. } => DENSE_WALL_OFFSET * noise,
            _ => 0.0,
        };
        let wall: Vec<Option<Real>> = (0..points.len())
            .map(|i| match faces.on_faces() {
                true => wall_side(i, &nearest[i], points, &axes, min_offset),
                false => given(i).map(|outward| outward.dot(&axes[i]).signum()),
            })
            .collect();
        Self {
            points,
            faces,
            nearest,
            axes,
            links,
            wall,
            rim,
            hint: vec![None; points.len()],
        }
    }

    /// The same axes, told by `hint` which way they face where it knows and is not
    /// perpendicular to them ([`HINT_MIN_COS`]): a point of a patch the votes leave
    /// undecided then faces that way.
    pub fn hinted(mut self, hint: &OutwardHint) -> Self {
        self.hint = (self.points.iter().zip(&self.axes))
            .map(|(p, axis)| {
                let outward = hint.at(p)?.try_normalize(1e-12)?;
                let cos = axis.dot(&outward);
                (cos.abs() >= HINT_MIN_COS).then_some(cos.signum())
            })
            .collect();
        self
    }

    /// The normals oriented outward by `mesh` (see [`oriented_normals`]).
    pub fn oriented(&self, mesh: &TriMesh, vertex_source: &[u32]) -> Vec<Vector> {
        let Self {
            points,
            faces,
            nearest,
            axes,
            links,
            wall,
            rim,
            hint,
        } = self;
        let (points, faces) = (*points, *faces);
        let given = |i: usize| smoothed_face(faces, i);
        let vertex_normals = mesh.vertex_normals();
        let mut vote = vec![0.0; points.len()];
        for (v, &i) in vertex_source.iter().enumerate() {
            if let Some(slot) = vote.get_mut(i as usize) {
                *slot = axes[i as usize].dot(&vertex_normals[v]).signum();
            }
        }
        // Each point's evidence for its axis pointing outward: the first mesh's vote and,
        // weighted, its side of a thin wall. The hints do not vote: weighed above the votes
        // (4 times over), they made a scene's one-view grasps hold less often (docs/method.md,
        // section "Completion of the unseen side", *Outward hints*).
        let evidence: Vec<Real> = (0..points.len())
            .map(|i| vote[i] + WALL_WEIGHT * wall[i].unwrap_or(0.0))
            .collect();
        let mut normals = axes.clone();
        let mut patch_of = vec![usize::MAX; points.len()];
        let mut ballots: Vec<(Real, Real)> = Vec::new(); // (net, cast)
        let mut heap = BinaryHeap::new();
        for seed in 0..points.len() {
            if patch_of[seed] != usize::MAX {
                continue;
            }
            let patch = ballots.len();
            ballots.push((0.0, 0.0));
            heap.push(Link::new(seed, seed, 1.0));
            while let Some(Link { from, to, .. }) = heap.pop() {
                if patch_of[to as usize] != usize::MAX {
                    continue;
                }
                let (from, to) = (from as usize, to as usize);
                patch_of[to] = patch;
                if normals[to].dot(&normals[from]) < 0.0 {
                    normals[to] = -normals[to];
                }
                ballots[patch].0 += evidence[to] * normals[to].dot(&axes[to]);
                ballots[patch].1 += evidence[to].abs();
                for &j in &links[to] {
                    let j = j as usize;
                    let parallel = axes[to].dot(&axes[j]).abs();
                    let to_other_face = match faces.on_faces() {
                        true => across(points, axes, to, j),
                        false => given(to)
                            .zip(given(j))
                            .is_some_and(|(a, b)| a.dot(&b) < 0.0),
                    };
                    let followed = parallel >= MIN_PARALLEL && !to_other_face;
                    if patch_of[j] == usize::MAX && followed {
                        heap.push(Link::new(to, j, parallel));
                    }
                }
            }
        }
        for (i, n) in normals.iter_mut().enumerate() {
            let (net, cast) = ballots[patch_of[i]];
            *n = match net.abs() > 0.0 && net.abs() >= MIN_MAJORITY * cast {
                true => *n * net.signum(),
                // A point of an undecided patch faces the way its hint tells, else on one side
                // of a thin wall away from the other side, where the first mesh agrees.
                false => match (hint[i], wall[i]) {
                    (Some(side), _) => axes[i] * side,
                    (None, Some(side)) if side * vote[i] > 0.0 => axes[i] * side,
                    _ => Vector::zeros(),
                },
            };
        }
        if faces.on_faces() {
            turn_by_neighbours(&mut normals, nearest, points, axes, &evidence);
            for (normal, rim) in normals.iter_mut().zip(rim) {
                if let Some(rim) = rim {
                    *normal = *rim;
                }
            }
        }
        normals
    }
}

/// The outward normal of the face that the smoothing put point `i` on, if any.
fn smoothed_face(faces: Faces, i: usize) -> Option<Vector> {
    match faces {
        Faces::Smoothed(walls) => walls.get(i).copied().flatten(),
        Faces::TangentPlanes | Faces::SmoothedDensely { .. } => None,
    }
}

/// Turns each point whose neighbours' evidence (on its own face) clearly contradicts the
/// orientation its patch gave it: a patch can be turned in part, across a link between faces
/// that the filters missed (a 1,500-point rescan of the dev differential carrier: 160 of its
/// points, guided mesh +28 % against -0.1 % unguided).
fn turn_by_neighbours(
    normals: &mut [Vector],
    nearest: &[Vec<u32>],
    points: &[Point],
    axes: &[Vector],
    evidence: &[Real],
) {
    let decided = normals.to_vec();
    for (i, normal) in normals.iter_mut().enumerate() {
        let local: Real = (nearest[i].iter().map(|&j| j as usize))
            .filter(|&j| !across(points, axes, i, j) && axes[i].dot(&axes[j]).abs() >= MIN_PARALLEL)
            .map(|j| evidence[j] * axes[i].dot(&axes[j]).signum())
            .sum();
        if local.abs() >= MIN_LOCAL_EVIDENCE && decided[i].dot(&axes[i]) * local <= 0.0 {
            *normal = axes[i] * local.signum();
        }
    }
}

/// Whether the link from point `i` to `j` lies further off either one's tangent plane than
/// [`MAX_LINK_OFF_PLANE`]: to another face, in a cloud without noise.
fn across(points: &[Point], axes: &[Vector], i: usize, j: usize) -> bool {
    let link = points[j] - points[i];
    let off_plane = axes[i].dot(&link).abs().max(axes[j].dot(&link).abs());
    off_plane > MAX_LINK_OFF_PLANE * link.norm()
}

/// The outward normal of point `i` when it lies on the rim of a wall thinner than its
/// `neighbours` (itself among them), whose plane has normal `axis`: the neighbours' heights
/// over the point along `axis` span two faces ([`RIM_MIN_SPAN`]), the point lies between
/// them ([`RIM_MIDDLE`]), and the neighbours lie to one side of it along the plane
/// ([`RIM_MIN_OFFSET`]); the normal points from their centroid to the point, along the plane.
/// Outward without a mesh: the wall lies behind its rim. A curved surface puts its
/// neighbours to one side of the tangent plane, a sharp edge too, a flat one spans no height.
fn rim_normal(i: usize, neighbours: &[u32], points: &[Point], axis: Vector) -> Option<Vector> {
    let p = points[i];
    let (mut low, mut high, mut sum, mut distance) = (0.0, 0.0, Vector::zeros(), 0.0);
    for &j in neighbours {
        let link = points[j as usize] - p;
        let height = link.dot(&axis);
        low = Real::min(low, height);
        high = Real::max(high, height);
        sum += link;
        distance += link.norm();
    }
    let mean_distance = distance / neighbours.len().saturating_sub(1).max(1) as Real;
    let span = high - low;
    let middle = RIM_MIDDLE..=1.0 - RIM_MIDDLE;
    if span < RIM_MIN_SPAN * mean_distance || !middle.contains(&(-low / span)) {
        return None;
    }
    let offset = sum / neighbours.len() as Real;
    let along_plane = offset - axis * offset.dot(&axis);
    (along_plane.norm() > RIM_MIN_OFFSET * mean_distance).then(|| -along_plane.normalize())
}

/// Whether point `i` is on one face of a wall thinner than its neighbourhood: +1 when the
/// wall's other face lies behind it along its axis (so that the axis points outward), -1 when
/// in front, `None` when no other face is seen or one is seen on either side.
///
/// The other face: at least two neighbours further off the point's tangent plane than
/// [`WALL_OFF_PLANE`] of their distance, whose axes are parallel to the point's (within
/// [`WALL_PARALLEL`]). A curved surface puts its own neighbours off the tangent plane by
/// about half the angle its axes turn over the distance, so they are not taken for a face;
/// a sharp edge turns its axes too far.
fn wall_side(
    i: usize,
    neighbours: &[u32],
    points: &[Point],
    axes: &[Vector],
    min_offset: Real,
) -> Option<Real> {
    let (mut behind, mut in_front) = (0, 0);
    for &j in neighbours {
        match other_face(points, axes, i, j as usize, min_offset) {
            Some(true) => behind += 1,
            Some(false) => in_front += 1,
            None => {}
        }
    }
    match (behind, in_front) {
        (2.., 0) => Some(1.0),
        (0, 2..) => Some(-1.0),
        _ => None,
    }
}

/// Whether point `j` is on another face than point `i`, parallel to it: `Some(true)` behind
/// `i` along its axis, `Some(false)` in front (see [`wall_side`]).
fn other_face(
    points: &[Point],
    axes: &[Vector],
    i: usize,
    j: usize,
    min_offset: Real,
) -> Option<bool> {
    let link = points[j] - points[i];
    let offset = link.dot(&axes[i]);
    let parallel = axes[j].dot(&axes[i]).abs();
    let off_plane = offset.abs() > (WALL_OFF_PLANE * link.norm()).max(min_offset);
    (off_plane && parallel > WALL_PARALLEL).then_some(offset < 0.0)
}

/// A candidate tree edge, the most parallel first.
#[derive(PartialEq)]
struct Link {
    parallel: Real,
    from: u32,
    to: u32,
}

impl Link {
    fn new(from: usize, to: usize, parallel: Real) -> Self {
        Self {
            parallel,
            from: from as u32,
            to: to as u32,
        }
    }
}

impl Eq for Link {}
impl PartialOrd for Link {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Link {
    fn cmp(&self, other: &Self) -> Ordering {
        self.parallel
            .total_cmp(&other.parallel)
            .then(other.to.cmp(&self.to))
            .then(other.from.cmp(&self.from))
    }
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_distr::{Distribution, Normal, UnitSphere};

    use super::*;
    use crate::cloud::testing::jittered;
    use crate::cloud::{SmoothOptions, smooth};
    use crate::geometry::{MassProperties, surface_sample};
    use crate::reconstruct::{ReconstructOptions, Tetrahedralization, reconstruct};

    #[test]
    fn a_smoothed_noisy_sphere_gets_outward_normals() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let noise = Normal::new(0.0, 0.01).unwrap();
        let points = (0..2000)
            .map(|_| {
                let [x, y, z]: [Real; 3] = UnitSphere.sample(&mut rng);
                let mut jitter = || noise.sample(&mut rng);
                Point::new(x + jitter(), y + jitter(), z + jitter())
            })
            .collect();
        let smoothed = smooth(
            &PointCloud::new(points, None).unwrap(),
            &SmoothOptions::default(),
        );
        let (cloud, faces) = (&smoothed.cloud, Faces::Smoothed(&smoothed.walls));
        let first = reconstruct(cloud, &ReconstructOptions::default()).unwrap();
        let normals = oriented_normals(cloud, &first.mesh, &first.vertex_source, faces);
        let outward = cloud
            .points()
            .iter()
            .zip(&normals)
            .filter(|(p, n)| n.dot(&p.coords) > 0.9 * p.coords.norm())
            .count();
        assert!(outward >= 1990, "{outward} of 2000 outward");

        // The votes decide: against the same mesh turned inside out, every normal turns.
        let mut inverted = first.mesh.clone();
        for face in &mut inverted.faces {
            face.swap(1, 2);
        }
        let turned = oriented_normals(cloud, &inverted, &first.vertex_source, faces);
        assert!(normals.iter().zip(&turned).all(|(a, b)| *a == -*b));

        // Where no mesh votes, a hint decides: told by a camera at (0, 0, 5) which way the
        // cap above z = 0.5 faces, the cap's normals face outward, and the others get none.
        let camera = Point::new(0.0, 0.0, 5.0);
        let hint = OutwardHint::new(move |p| (p.z > 0.5).then(|| camera - p));
        let hinted = PointAxes::new(cloud, faces).hinted(&hint);
        let normals = hinted.oriented(&first.mesh, &[]);
        for (p, n) in cloud.points().iter().zip(&normals) {
            match p.z > 0.5 {
                true => assert!(n.dot(&p.coords) > 0.0, "{p}: {n}"),
                false => assert_eq!(*n, Vector::zeros()),
            }
        }
    }

    #[test]
    fn both_faces_of_a_plate_thinner_than_the_sampling_face_outward() {
        // A 1 × 1 plate 0.02 thick; 2,000 samples lie about 0.03 apart, so each point's
        // neighbourhood spans both faces. (As if noisy, no patch is oriented: 0 outward.)
        // Here 1,769 outward: the points of the faces next to the rims that are taken for rims
        // face along the plate (at least 1,800 before the rims were looked for).
        let plate = TriMesh::cuboid(Point::origin(), Point::new(1.0, 1.0, 0.02));
        let sampled = surface_sample(&plate, 2000, 1).unwrap();
        let truth = sampled.normals().unwrap();
        let cloud = PointCloud::new(sampled.points().to_vec(), None).unwrap();
        let options = ReconstructOptions {
            min_confidence: 0.0,
            ..Default::default()
        };
        let first = reconstruct(&cloud, &options).unwrap();
        let outward = |faces| {
            let normals = oriented_normals(&cloud, &first.mesh, &first.vertex_source, faces);
            let right = normals.iter().zip(truth).filter(|(n, t)| n.dot(t) > 0.9);
            right.count()
        };
        let (clean, as_if_noisy) = (outward(Faces::TangentPlanes), outward(Faces::Smoothed(&[])));
        assert!(clean >= 1750, "{clean} of 2000 outward");
        assert!(
            as_if_noisy < 1000,
            "{as_if_noisy} of 2000 outward without the walls"
        );
    }

    /// A 1 × 1 frame 0.02 thick around a 0.4 × 0.4 hole.
    fn frame() -> TriMesh {
        let thickness = 0.02;
        let square = |a: Real, b: Real| [(a, a), (b, a), (b, b), (a, b)];
        let mut vertices = Vec::new();
        for z in [0.0, thickness] {
            for (x, y) in square(0.0, 1.0).into_iter().chain(square(0.3, 0.7)) {
                vertices.push(Point::new(x, y, z));
            }
        }
        // Outer and inner corners, below and above.
        let corner = |level: u32, k: usize| level * 4 + (k % 4) as u32;
        let (outer, inner, outer_top, inner_top) = (0, 1, 2, 3);
        let mut faces = Vec::new();
        for k in 0..4 {
            let [o, o1] = [corner(outer, k), corner(outer, k + 1)];
            let [i, i1] = [corner(inner, k), corner(inner, k + 1)];
            let [to, to1] = [corner(outer_top, k), corner(outer_top, k + 1)];
            let [ti, ti1] = [corner(inner_top, k), corner(inner_top, k + 1)];
            faces.extend([[to, to1, ti1], [to, ti1, ti], [o, i1, o1], [o, i, i1]]);
            faces.extend([[o, o1, to1], [o, to1, to], [i, ti1, i1], [i, ti, ti1]]);
        }
        TriMesh::new(vertices, faces)
    }

    #[test]
    fn the_rims_of_a_wall_thinner_than_the_sampling_face_along_it() {
        // The frame's 2,000 samples lie about 0.03 apart: the rims' neighbourhoods span both
        // faces, and their plane's normal is the wall's.
        let sampled = surface_sample(&frame(), 2000, 0).unwrap();
        let truth = sampled.normals().unwrap();
        let cloud = PointCloud::new(sampled.points().to_vec(), None).unwrap();
        let axes = PointAxes::new(&cloud, Faces::TangentPlanes);
        let on_rim = |t: &Vector| t.z.abs() < 0.5;
        let rims = truth.iter().filter(|t| on_rim(t)).count();
        let found: Vec<_> = (axes.rim.iter().zip(truth))
            .filter_map(|(r, t)| r.map(|r| (r, t)))
            .collect();
        let right = found.iter().filter(|(r, t)| r.dot(t) > 0.7).count();
        // Here 45 of the 120 rims found within 45° of their normal, and 116 points of the faces
        // near the rims taken for rims too; with a larger offset (0.4), 41 and 62, but the dev
        // servo horn's rescan then swelled by 9.8 % rather than 6.9 %.
        assert!(right >= rims / 3, "{right} of {rims} rims");
        assert!(found.len() <= 2 * rims, "{} points on rims", found.len());

        // The frame's mesh guided by them keeps its hole (+11 % without the rims).
        let options = ReconstructOptions {
            min_confidence: 0.0,
            ..Default::default()
        };
        let first = reconstruct(&cloud, &options).unwrap();
        let normals = axes.oriented(&first.mesh, &first.vertex_source);
        let tetrahedra = Tetrahedralization::new(cloud.points(), &options).unwrap();
        let guided = tetrahedra.surface(Some(&normals), &options).unwrap();
        let volume = MassProperties::of(&guided.mesh).unwrap().volume;
        assert!(
            (volume / 0.0168 - 1.0).abs() < 0.04,
            "{volume} against 0.0168"
        );
    }

    #[test]
    fn smooth_surfaces_and_sharp_edges_have_no_rims() {
        // A sphere, and a cube's edges and corners: 2,000 samples each (here none on the
        // sphere, 48 near the cube's edges, where a neighbourhood turns over the edge).
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let sphere: Vec<Point> = (0..2000)
            .map(|_| Point::from(Vector::from(UnitSphere.sample(&mut rng))))
            .collect();
        let cube = TriMesh::cuboid(Point::origin(), Point::new(1.0, 1.0, 1.0));
        let cube = surface_sample(&cube, 2000, 3).unwrap().points().to_vec();
        for points in [sphere, cube] {
            let cloud = PointCloud::new(points, None).unwrap();
            let axes = PointAxes::new(&cloud, Faces::TangentPlanes);
            let found = axes.rim.iter().flatten().count();
            assert!(found <= 60, "{found} of 2000 points on rims");
        }
    }

    #[test]
    fn both_faces_of_a_noisy_plate_face_outward_by_the_walls_the_smoothing_found() {
        // A 0.1 × 0.1 plate six noise deviations thick, 2,000 noisy samples about 3 mm apart.
        // (Without the walls, no patch is oriented: 0 outward.)
        let (sigma, thickness) = (0.0005, 0.003);
        let plate = TriMesh::cuboid(Point::origin(), Point::new(0.1, 0.1, thickness));
        let sampled = surface_sample(&plate, 2000, 1).unwrap();
        let points = jittered(sampled.points(), sigma, 2);
        let smoothed = smooth(
            &PointCloud::new(points, None).unwrap(),
            &SmoothOptions::default(),
        );
        let options = ReconstructOptions {
            min_confidence: 0.0,
            ..Default::default()
        };
        let first = reconstruct(&smoothed.cloud, &options).unwrap();
        let outward = |faces| {
            let normals =
                oriented_normals(&smoothed.cloud, &first.mesh, &first.vertex_source, faces);
            let truth = sampled.normals().unwrap();
            let right = normals.iter().zip(truth).filter(|(n, t)| n.dot(t) > 0.9);
            right.count()
        };
        let (walls, without) = (
            outward(Faces::Smoothed(&smoothed.walls)),
            outward(Faces::Smoothed(&[])),
        );
        assert!(walls >= 1800, "{walls} of 2000 outward");
        assert!(
            without < 1000,
            "{without} of 2000 outward without the walls"
        );
    }
}
