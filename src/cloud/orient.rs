//! Oriented normals for a noisy cloud that came without them, to guide its final mesh.
//!
//! Not in the paper, whose clouds came from meshes. A smoothed noisy cloud still scatters its
//! points by a fraction of their spacing, and the crust's labels, which only see the Delaunay
//! balls, then take whole regions of the solid for outside: the noisy dev gripper body lost
//! 9 % of its volume to such a tunnel, and the bunny gained 7 % in webs between its parts.
//! Given oriented normals, the labelling also weighs each tetrahedron against its corners'
//! tangent planes (as for a cloud with normals), and they come out at -2.7 % and -0.9 %.
//!
//! The normals: the principal axis of least spread of each point's 16 nearest neighbours,
//! oriented consistently along a maximum spanning tree of the neighbour graph weighted by
//! how parallel the axes are (Hoppe et al., "Surface reconstruction from unorganized
//! points", 1992), over edges between axes at most 60° apart, so that an axis that a sharp
//! edge or a tip leaves undefined does not carry a flip across. Each connected patch is then
//! turned outward by a vote of its points against a first mesh of the same cloud: that mesh
//! is right over most of the surface, and a patch outvotes the few points where it is not.

use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::num::NonZero;

use kiddo::SquaredEuclidean;

use crate::geometry::{PointCloud, Real, TriMesh, Vector, kd_tree};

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

/// Normals of `cloud` oriented outward by `mesh`, a closed mesh of the same points whose
/// vertex v is point `vertex_source[v]`. A patch that no mesh vertex votes on gets zero
/// normals (no evidence either way).
pub fn oriented_normals(cloud: &PointCloud, mesh: &TriMesh, vertex_source: &[u32]) -> Vec<Vector> {
    let points = cloud.points();
    let tree = kd_tree(points);
    let k = NonZero::new(NEIGHBOURS.min(points.len())).unwrap_or(NonZero::<usize>::MIN);
    // Each point's neighbours, nearest first (itself among them): all of them give its axis,
    // the nearest LINKS its links in the graph.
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
    let axes: Vec<Vector> = nearest
        .iter()
        .map(|around| {
            let neighbours: Vec<_> = around.iter().map(|&j| points[j as usize]).collect();
            PrincipalFrame::of(&neighbours).axes[0]
        })
        .collect();
    // The symmetric neighbour graph.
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

    let vertex_normals = mesh.vertex_normals();
    let mut vote = vec![0.0; points.len()];
    for (v, &i) in vertex_source.iter().enumerate() {
        if let Some(slot) = vote.get_mut(i as usize) {
            *slot = axes[i as usize].dot(&vertex_normals[v]).signum();
        }
    }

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
            ballots[patch].0 += vote[to] * normals[to].dot(&axes[to]);
            ballots[patch].1 += vote[to].abs();
            for &j in &links[to] {
                let parallel = axes[to].dot(&axes[j as usize]).abs();
                if patch_of[j as usize] == usize::MAX && parallel >= MIN_PARALLEL {
                    heap.push(Link::new(to, j as usize, parallel));
                }
            }
        }
    }
    for (i, n) in normals.iter_mut().enumerate() {
        let (net, cast) = ballots[patch_of[i]];
        *n = match net.abs() > 0.0 && net.abs() >= MIN_MAJORITY * cast {
            true => *n * net.signum(),
            false => Vector::zeros(),
        };
    }
    normals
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
    use crate::cloud::{SmoothOptions, smooth};
    use crate::geometry::Point;
    use crate::reconstruct::{ReconstructOptions, reconstruct};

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
        let cloud = smooth(
            &PointCloud::new(points, None).unwrap(),
            &SmoothOptions::default(),
        );
        let first = reconstruct(&cloud, &ReconstructOptions::default()).unwrap();
        let normals = oriented_normals(&cloud, &first.mesh, &first.vertex_source);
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
        let turned = oriented_normals(&cloud, &inverted, &first.vertex_source);
        assert!(normals.iter().zip(&turned).all(|(a, b)| *a == -*b));
    }
}
