//! The segmentation of an object (paper section III): core, cut trials, refinement, closed
//! parts.

use rayon::prelude::*;

use super::refine::refine;
use super::{
    Core, CoreHull, Cut, FaceAdjacency, Part, SegmentOptions, Segmentation, Trial, close_part,
    core_vertices, curvature, cut, mirror_center, seen_vertices,
};
use crate::geometry::{MassProperties, Point, Real, SurfaceRays, TriMesh, convex_hull};

/// Splits the closed, outward `mesh` (with mass properties `mass`) into graspable parts.
///
/// `convexity` is the object's, as reported (its volume over the hull of the measured cloud),
/// so that the object is segmented exactly when it was called complex; objects whose
/// convexity is at least `options.complexity_threshold` come back whole, as one part.
///
/// Otherwise the centre of mass, or a point inside the solid when that is outside (see
/// [`mirror_center`]), gives two cores: the paper's, by spherical mirroring (eqs. (6)–(7)),
/// and the vertices seen from that point (see [`seen_vertices`]: mirroring under-reports a
/// flat slab such as a table's top). Each core's hull is scaled by each of the trial scales
/// about the hull's centroid and the mesh cut at each (in parallel); the cut with the least
/// sum of part hull volumes, over both cores and all scales, is kept, refined (small or flat
/// parts merged into their neighbours) and every part closed. When no trial's hull sum (or,
/// after refinement, the parts' hull sum) is below the object's hull volume, the object is
/// left whole. Degenerate cases (cores spanning no volume) also leave the object whole.
pub fn segment(
    mesh: &TriMesh,
    mass: &MassProperties,
    convexity: Real,
    options: &SegmentOptions,
) -> Segmentation {
    let whole = || {
        let faces: Vec<u32> = (0..mesh.faces.len() as u32).collect();
        Segmentation {
            parts: vec![make_part(mesh, faces)],
            part_of_face: vec![0; mesh.faces.len()],
            chosen: None,
            trials: Vec::new(),
            convexity,
            convexity_gain: 0.0,
        }
    };
    if convexity >= options.complexity_threshold {
        return whole();
    }
    // Cuts are judged against the hull of the mesh's own vertices, as the parts' hulls are.
    let object_hull = hull_volume(&mesh.vertices);
    let Ok(surface) = SurfaceRays::new(mesh) else {
        return whole();
    };
    let center = mirror_center(mesh, &surface, &mass.center_of_mass);
    let mirrored = core_vertices(&mesh.vertices, &center).unwrap_or_default();
    let seen = seen_vertices(&surface, &mesh.vertices, &center);
    // Each core as the scale at which its hull holds each face's centroid.
    let cores: Vec<(Core, Vec<Real>)> = [(Core::Mirrored, mirrored), (Core::Seen, seen)]
        .into_iter()
        .filter_map(|(core, vertices)| {
            let points: Vec<Point> = vertices
                .iter()
                .map(|&v| mesh.vertices[v as usize])
                .collect();
            let hull = CoreHull::new(&points).ok()?;
            let reach = (0..mesh.faces.len())
                .into_par_iter()
                .map(|f| hull.reach(&mesh.face_center(f)))
                .collect();
            Some((core, reach))
        })
        .collect();
    let adjacency = FaceAdjacency::new(mesh);
    // paper III-3: the trials are independent. The faces inside a core's hull only grow with
    // the scale, so two scales that hold as many faces make the same cut: it is made once.
    let mut jobs: Vec<(&[Real], Real)> = Vec::new();
    let mut trial_jobs: Vec<(Core, Real, usize)> = Vec::new();
    for (core, reach) in &cores {
        let mut last = None;
        for s in options.trial_scales() {
            let inside = reach.iter().filter(|&&r| r <= s).count();
            if last != Some(inside) {
                jobs.push((reach, s));
                last = Some(inside);
            }
            trial_jobs.push((*core, s, jobs.len() - 1));
        }
    }
    let cuts: Vec<Cut> = jobs
        .par_iter()
        .map(|&(reach, s)| cut(mesh, &adjacency, reach, s))
        .collect();
    let trials: Vec<Trial> = trial_jobs
        .iter()
        .map(|&(core, scale, job)| Trial {
            core,
            scale,
            hull_volume_sum: cuts[job].hull_volume_sum,
        })
        .collect();
    let Some((chosen, best)) = trials
        .iter()
        .zip(&trial_jobs)
        .min_by(|a, b| a.0.hull_volume_sum.total_cmp(&b.0.hull_volume_sum))
        .map(|(trial, &(_, _, job))| (trial, &cuts[job]))
    else {
        return whole();
    };
    // A cut is kept only when it beats leaving the object whole (whose one hull is the
    // object's hull); otherwise the object stays one part.
    if best.hull_volume_sum >= object_hull {
        return Segmentation { trials, ..whole() };
    }
    let groups = refine(
        mesh,
        &adjacency,
        &best.part_of_face,
        best.parts,
        mass.volume,
        options,
    );
    let mut parts: Vec<Part> = groups
        .into_par_iter()
        .map(|faces| make_part(mesh, faces))
        .collect();
    parts.sort_by(|a, b| b.volume.total_cmp(&a.volume));
    let mut part_of_face = vec![0; mesh.faces.len()];
    for (p, part) in parts.iter().enumerate() {
        for &f in &part.faces {
            part_of_face[f as usize] = p as u32;
        }
    }
    let volume: Real = parts.iter().map(|p| p.volume).sum();
    let hulls: Real = parts.iter().map(|p| p.hull_volume).sum();
    // Merging can undo the gain of the cut; a decomposition no simpler than the object is
    // dropped.
    if parts.len() < 2 || hulls >= object_hull {
        return Segmentation { trials, ..whole() };
    }
    let convexity_gain = (volume / hulls).clamp(0.0, 1.0) - convexity;
    Segmentation {
        parts,
        part_of_face,
        chosen: Some(*chosen),
        trials,
        convexity,
        convexity_gain,
    }
}

/// The closed part made of `faces` of `mesh`, measured.
fn make_part(mesh: &TriMesh, mut faces: Vec<u32>) -> Part {
    faces.sort_unstable();
    let closed = close_part(mesh, &faces);
    let (volume, center_of_mass) = MassProperties::of(&closed)
        .map_or((0.0, Point::origin()), |m| (m.volume, m.center_of_mass));
    let hull_volume = hull_volume(&closed.vertices);
    Part {
        curvature: curvature(mesh, &faces),
        convexity: if hull_volume > 0.0 {
            (volume / hull_volume).clamp(0.0, 1.0)
        } else {
            0.0
        },
        mesh: closed,
        volume,
        center_of_mass,
        hull_volume,
        faces,
    }
}

/// Volume of the convex hull of `points`, m³ (0 when they span none).
fn hull_volume(points: &[Point]) -> Real {
    convex_hull(points)
        .ok()
        .and_then(|h| MassProperties::of(&h))
        .map_or(0.0, |m| m.volume)
}
