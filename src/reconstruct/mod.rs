//! Mesh building (paper section II-C; docs/method.md, *Mesh*): a closed, outward-oriented
//! 2-manifold triangle mesh interpolating the points, from a labelling of the Delaunay tetrahedra
//! into inside and outside in the manner of the Power Crust and Robust Crust.
//!
//! The steps, one file each:
//! 1. `shield.rs`: points on a sphere around the cloud, so every sample's Voronoi cell is
//!    bounded and the tetrahedra that touch the shield are known to be outside;
//! 2. `circumspheres.rs`: the Voronoi vertices (circumcentres) and their balls;
//! 3. `poles.rs`: each sample's two poles, the farthest Voronoi vertices on either side;
//! 4. `labelling.rs`: inside/outside labels grown greedily from the shield, by how deeply the
//!    balls of neighbouring tetrahedra intersect (and by the normals, when the cloud has them,
//!    and the space the cameras saw empty, `free_space.rs`, when it is a scene's completion);
//! 5. `manifold.rs`: relabelling until the inside is one solid whose boundary is a 2-manifold;
//! 6. `boundary.rs`: the faces between inside and outside, oriented outward;
//! 7. [`confidence`]: the fraction of points the mesh represents;
//! 8. [`unbias`]: a noisy cloud's mesh moved onto its points, which its smoothing left
//!    a little outside it;
//! 9. [`supported_area`]: the fraction of the mesh's area near a measured point, which
//!    bounds the confidence from the other side.
//!
//! Walls thinner than the sampling are meshed inflated and then moved back onto their points
//! ([`Tetrahedralization::inflated`], `thin_solid.rs`), and get back the sharp edges that
//! the faces between their samples cut off ([`Tetrahedralization::with_creases`],
//! `creases.rs`).

mod boundary;
mod circumspheres;
mod confidence;
mod creases;
mod free_space;
mod labelling;
mod manifold;
mod poles;
mod shield;
mod supported_area;
mod thin_solid;
mod unbias;

use std::time::Instant;

use crate::geometry::{Delaunay3, DelaunayError, Point, PointCloud, TriMesh, Vector};

pub use confidence::confidence;
pub use free_space::FreeSpace;
pub use supported_area::{SUPPORT_REACH, supported_area};
pub use unbias::{UnbiasOptions, unbias};

/// Parameters of the reconstruction; the defaults are the paper's, but the guide's weight,
/// which is ours.
#[derive(Debug, Clone, PartialEq)]
pub struct ReconstructOptions {
    /// Meshes that represent fewer than this fraction of the points are rejected
    /// (paper II-C: 90 %).
    pub min_confidence: f64,
    /// A point counts as represented when it is within this fraction of the bounding-box
    /// diagonal from the mesh (docs/method.md, *Mesh*: 1 %).
    pub confidence_tolerance: f64,
    /// Number of shield points around the cloud (default 256).
    pub shield_points: usize,
    /// How far a guide's vote outweighs the balls' evidence in the labelling (which is at
    /// most 1 a face). The default, 100, is for normals on a noise-free cloud: their tangent
    /// planes then decide every tetrahedron they agree on by more than 1 %, and the balls only
    /// the doubtful ones. Where a wall is thinner than the sampling, balls reach through it and
    /// outvoted the normals: at weight 1 the 800-point shape sorter and servo horn swelled by
    /// 10–15 %, tetrahedra bridging their walls and holes labelled inside. Guides that are
    /// wrong about as often as the balls get [`DOUBTFUL_GUIDE_WEIGHT`].
    pub guide_weight: f64,
    /// Meshes with more than this fraction of their area unsupported by the points are
    /// rejected ([`supported_area`]; default 0.15). A scene's completion sets 1: the faces
    /// across what no camera saw are reported by the observed fraction instead.
    pub max_unsupported_area: f64,
    /// Whether a cloud with measured normals that show walls thinner than the sampling is
    /// also meshed as thin solids ([`Tetrahedralization::inflated`]; default true). A
    /// scene's completion sets false: its normals were estimated on one side of what the
    /// cameras saw, and with thin solids the two-view completions' median volume error went
    /// from 5.6 % to 10.0 %.
    pub thin_solids: bool,
    /// Whether a thin-solid mesh gets back the sharp edges that the faces between its
    /// samples cut off ([`Tetrahedralization::with_creases`]; default true). A sparse
    /// cloud's rough mesh sets false: it is interpolated along normals that a crease's
    /// vertices do not have.
    pub creases: bool,
    /// Space the cameras saw empty, when the cloud is a scene's completion: the tetrahedra
    /// there are outside ([`FreeSpace`]). Default none.
    pub free_space: Option<FreeSpace>,
}

/// [`ReconstructOptions::guide_weight`] for the normals of a noisy cloud, whose tetrahedra
/// are as noisy as its points (at 100, the walls of the noisy servo horn swelled by up to
/// 27 %), and for normals estimated on a sparse cloud, which the interpolation copies onto
/// every point it adds (at 10, the 1,500-point rescans of the servo horn swelled by up to
/// 14 % instead of 9 %).
pub const DOUBTFUL_GUIDE_WEIGHT: f64 = 1.0;

impl Default for ReconstructOptions {
    fn default() -> Self {
        Self {
            min_confidence: 0.90,
            confidence_tolerance: 0.01,
            shield_points: 256,
            guide_weight: 100.0,
            max_unsupported_area: 0.15,
            thin_solids: true,
            creases: true,
            free_space: None,
        }
    }
}

/// A reconstructed surface.
#[derive(Debug, Clone)]
pub struct Reconstruction {
    /// Closed, 2-manifold, outward-oriented.
    pub mesh: TriMesh,
    /// For each mesh vertex, the index of the cloud point it is.
    pub vertex_source: Vec<u32>,
    /// Fraction of the cloud's points on the mesh (as vertices or within the tolerance).
    pub confidence: f64,
    /// Milliseconds spent in the tetrahedralization (with its balls and poles) and in the
    /// labelling and the rest.
    pub delaunay_ms: f64,
    pub labelling_ms: f64,
}

/// Why no acceptable mesh could be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReconstructError {
    #[error("too few distinct points to build a mesh ({0}); at least 4 are needed")]
    TooFewPoints(usize),
    #[error("all points lie in one plane: a flat cloud encloses no volume")]
    Coplanar,
    #[error("no closed surface could be found in the points")]
    NoSurface,
    #[error(
        "mesh confidence {confidence:.3} is below the minimum {minimum:.2}: the points do not describe a closed surface well enough"
    )]
    LowConfidence { confidence: f64, minimum: f64 },
    #[error(
        "{:.0} % of the mesh's area lies far from every point (at most {:.0} %): a thin wall may be closed over the hollow beside it",
        100.0 * (1.0 - supported),
        100.0 * max_unsupported
    )]
    Unsupported {
        supported: f64,
        max_unsupported: f64,
    },
}

/// Builds a closed mesh through the points of `cloud` (paper II-C), guided by its normals
/// when it has them.
pub fn reconstruct(
    cloud: &PointCloud,
    options: &ReconstructOptions,
) -> Result<Reconstruction, ReconstructError> {
    Tetrahedralization::new(cloud.points(), options)?.surface(cloud.normals(), options)
}

/// Steps 1–3, which depend on the points alone: the Delaunay tetrahedralization of the
/// samples and their shield, its balls, and the samples' poles. One tetrahedralization can be
/// labelled under several guides.
pub struct Tetrahedralization {
    delaunay: Delaunay3,
    spheres: Vec<circumspheres::Ball>,
    poles: Vec<Option<poles::Poles>>,
    n_samples: usize,
    /// Where the samples were measured, when they were tetrahedralized inflated.
    measured: Option<Vec<Point>>,
    /// The samples' measured outward normals, when they have them: their meshes get their
    /// creases back (`creases.rs`).
    normals: Option<Vec<Vector>>,
    delaunay_ms: f64,
}

impl Tetrahedralization {
    pub fn new(samples: &[Point], options: &ReconstructOptions) -> Result<Self, ReconstructError> {
        let started = Instant::now();
        let shield = shield::shield(samples, options.shield_points);
        let mut points = samples.to_vec();
        points.extend_from_slice(&shield);
        let delaunay = tetrahedralized(&points, samples.len())?;
        Ok(Self::of(delaunay, samples.len(), started))
    }

    /// This tetrahedralization, its samples given their measured outward `normals`: its
    /// meshes get back the sharp edges that the faces between the samples cut off
    /// (`creases.rs`).
    pub fn with_creases(self, normals: &[Vector]) -> Self {
        Self {
            normals: Some(normals.to_vec()),
            ..self
        }
    }

    /// The tetrahedralization of the samples each moved `offset` metres along its outward
    /// normal in `normals`, whose meshes are moved back onto the samples (`thin_solid.rs`): a
    /// wall up to 2 × `offset` thinner than the labelling resolves is meshed as a solid of
    /// its own thickness.
    pub fn inflated(
        samples: &[Point],
        normals: &[Vector],
        offset: f64,
        options: &ReconstructOptions,
    ) -> Result<Self, ReconstructError> {
        let inflated = thin_solid::inflated(samples, normals, offset);
        let mut tetrahedra = Self::new(&inflated, options)?;
        tetrahedra.measured = Some(samples.to_vec());
        Ok(tetrahedra)
    }

    /// The tetrahedralization of the samples but `removed` (indices among them; the others
    /// keep their order) within the same shield: the cavity the removed samples leave is
    /// filled in place ([`Delaunay3::without`]), or, where it cannot be, all is rebuilt.
    pub fn without(&self, removed: &[u32]) -> Result<Self, ReconstructError> {
        let started = Instant::now();
        let mut is_removed = vec![false; self.n_samples];
        for &i in removed {
            if let Some(r) = is_removed.get_mut(i as usize) {
                *r = true;
            }
        }
        let removed: Vec<u32> = (0..self.n_samples as u32)
            .filter(|&i| is_removed[i as usize])
            .collect();
        let n_samples = self.n_samples - removed.len();
        let delaunay = match self.delaunay.without(&removed) {
            Some(delaunay) => delaunay,
            None => {
                let input = &self.delaunay.points[..self.delaunay.input_len()];
                let kept: Vec<Point> = (input.iter().enumerate())
                    .filter(|&(i, _)| !is_removed.get(i).is_some_and(|&r| r))
                    .map(|(_, p)| *p)
                    .collect();
                tetrahedralized(&kept, n_samples)?
            }
        };
        Ok(Self {
            measured: (self.measured.as_deref()).map(|all| kept(all, &is_removed)),
            normals: (self.normals.as_deref()).map(|all| kept(all, &is_removed)),
            ..Self::of(delaunay, n_samples, started)
        })
    }

    /// The balls and poles of `delaunay`, whose first `n_samples` points are the samples.
    fn of(delaunay: Delaunay3, n_samples: usize, started: Instant) -> Self {
        let spheres = circumspheres::circumspheres(&delaunay);
        let poles = poles::poles(&delaunay, &spheres, n_samples);
        Self {
            delaunay,
            spheres,
            poles,
            n_samples,
            measured: None,
            normals: None,
            delaunay_ms: started.elapsed().as_secs_f64() * 1e3,
        }
    }

    /// Steps 4–7: the mesh, guided by `guide`, outward directions one per sample (the cloud's
    /// normals), where a zero vector gives no guidance at that sample (an estimated normal
    /// that could not be oriented).
    pub fn surface(
        &self,
        guide: Option<&[Vector]>,
        options: &ReconstructOptions,
    ) -> Result<Reconstruction, ReconstructError> {
        let started = Instant::now();
        let (delaunay, n_samples) = (&self.delaunay, self.n_samples);
        let is_sample = |v: u32| (v as usize) < n_samples;
        let free = (options.free_space.as_ref())
            .map(|free| free_space::free_tetrahedra(delaunay, n_samples, free));
        let mut labels = labelling::label(
            delaunay,
            &self.spheres,
            &self.poles,
            n_samples,
            guide,
            options.guide_weight,
            free.as_deref(),
        );
        manifold::make_manifold(delaunay, &mut labels, is_sample);
        let (mut mesh, mut vertex_source) = boundary::boundary_mesh(delaunay, &labels);
        if mesh.faces.is_empty() {
            return Err(ReconstructError::NoSurface);
        }
        let samples = match &self.measured {
            Some(measured) => {
                thin_solid::deflate(&mut mesh, &mut vertex_source, measured);
                measured
            }
            None => &delaunay.points[..n_samples],
        };
        if let Some(normals) = &self.normals {
            creases::put_back(&mut mesh, &mut vertex_source, normals);
        }
        let confidence = confidence(&mesh, &vertex_source, samples, options.confidence_tolerance);
        let labelling_ms = started.elapsed().as_secs_f64() * 1e3;
        if confidence < options.min_confidence {
            return Err(ReconstructError::LowConfidence {
                confidence,
                minimum: options.min_confidence,
            });
        }
        Ok(Reconstruction {
            mesh,
            vertex_source,
            confidence,
            delaunay_ms: self.delaunay_ms,
            labelling_ms,
        })
    }
}

/// The items of `all` whose flags in `is_removed` are false.
fn kept<T: Copy>(all: &[T], is_removed: &[bool]) -> Vec<T> {
    (all.iter().zip(is_removed))
        .filter(|&(_, &removed)| !removed)
        .map(|(x, _)| *x)
        .collect()
}

/// The Delaunay tetrahedralization of `points`, the first `n_samples` of them samples.
fn tetrahedralized(points: &[Point], n_samples: usize) -> Result<Delaunay3, ReconstructError> {
    Delaunay3::new(points).map_err(|e| match e {
        DelaunayError::TooFewPoints => ReconstructError::TooFewPoints(n_samples),
        DelaunayError::Coplanar => ReconstructError::Coplanar,
    })
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_distr::{Distribution, UnitSphere};

    use super::*;
    use crate::geometry::MassProperties;

    /// `n` points on the unit sphere, their radii 1 ± 1 % in a fixed pattern.
    fn rough_sphere(n: usize, seed: u64) -> Vec<Point> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|i| {
                let [x, y, z]: [f64; 3] = UnitSphere.sample(&mut rng);
                Point::new(x, y, z) * (1.0 + 0.02 * ((i * 37 % 11) as f64 / 10.0 - 0.5))
            })
            .collect()
    }

    #[test]
    fn a_zero_guide_labels_as_no_guide() {
        // A rough sphere, whose slivers the labelling has to decide.
        let points = rough_sphere(2000, 4);
        let options = ReconstructOptions {
            min_confidence: 0.0,
            ..Default::default()
        };
        let tetrahedra = Tetrahedralization::new(&points, &options).unwrap();
        let unguided = tetrahedra.surface(None, &options).unwrap();
        let zeros = vec![Vector::zeros(); points.len()];
        let zero_guide = tetrahedra.surface(Some(&zeros), &options).unwrap();
        assert_eq!(unguided.mesh.faces, zero_guide.mesh.faces);
    }

    #[test]
    fn samples_removed_in_place_mesh_as_if_never_there() {
        // Points removed from within the samples' bounding box leave the shield as it was, so
        // a tetrahedralization built anew from the others is the oracle. A rough sphere.
        let points = rough_sphere(1500, 5);
        let options = ReconstructOptions::default();
        let tetrahedra = Tetrahedralization::new(&points, &options).unwrap();
        let removed = [3, 4, 500, 501, 1499];
        let kept: Vec<Point> = (points.iter().enumerate())
            .filter(|(i, _)| !removed.contains(&(*i as u32)))
            .map(|(_, p)| *p)
            .collect();
        let oracle = Tetrahedralization::new(&kept, &options).unwrap();
        assert!(tetrahedra.delaunay.without(&removed).is_some(), "in place");
        let in_place = tetrahedra.without(&removed).unwrap();
        assert_eq!(in_place.delaunay.tets, oracle.delaunay.tets);
        let (a, b) = (
            in_place.surface(None, &options).unwrap(),
            oracle.surface(None, &options).unwrap(),
        );
        assert_eq!(
            (a.mesh.faces, a.vertex_source),
            (b.mesh.faces, b.vertex_source)
        );
    }

    #[test]
    fn two_separate_solids_are_both_kept() {
        // Spheres of radius 1 and 0.7, 3 apart, sampled with normals.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let (mut points, mut normals) = (Vec::new(), Vec::new());
        for (centre, radius, n) in [(0.0, 1.0, 1500), (3.0, 0.7, 750)] {
            for _ in 0..n {
                let [x, y, z]: [f64; 3] = UnitSphere.sample(&mut rng);
                let normal = Vector::new(x, y, z);
                points.push(Point::new(centre, 0.0, 0.0) + normal * radius);
                normals.push(normal);
            }
        }
        let cloud = PointCloud::new(points, Some(normals)).unwrap();
        let built = reconstruct(&cloud, &ReconstructOptions::default()).unwrap();
        assert!(built.mesh.topology().is_closed_manifold());
        let volume = MassProperties::of(&built.mesh).unwrap().volume;
        let truth = 4.0 / 3.0 * std::f64::consts::PI * (1.0 + 0.7_f64.powi(3));
        assert!(
            (volume / truth - 1.0).abs() < 0.05,
            "{volume} against {truth}"
        );
        assert!(built.confidence > 0.99);
    }

    #[test]
    fn measured_normals_outweighing_the_balls_keep_a_thin_plate() {
        // A plate under a third of the sampling thick (800 points, 0.07 apart, on a
        // 1 × 1 × 0.02 plate): balls reach through it.
        let plate = TriMesh::cuboid(Point::origin(), Point::new(1.0, 1.0, 0.02));
        let truth = MassProperties::of(&plate).unwrap().volume;
        let cloud = crate::geometry::surface_sample(&plate, 800, 0).unwrap();
        let error = |guide_weight| {
            let options = ReconstructOptions {
                guide_weight,
                ..Default::default()
            };
            let built = reconstruct(&cloud, &options).unwrap();
            assert!(built.mesh.topology().is_closed_manifold());
            MassProperties::of(&built.mesh).unwrap().volume / truth - 1.0
        };
        let (doubtful, trusted) = (error(DOUBTFUL_GUIDE_WEIGHT), error(100.0));
        // Here -6.8 % and -5.2 % (on eight samples, -5.4 to -7.4 % and -3.3 to -5.2 %: what
        // is left is the chords along the rims).
        assert!(trusted.abs() < 0.06, "{trusted:+.4}");
        assert!(
            trusted.abs() < doubtful.abs() - 0.01,
            "{trusted:+.4} {doubtful:+.4}"
        );
    }
}
