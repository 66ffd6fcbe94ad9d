//! Object analysis: from a cloud to a closed mesh and its measures (docs/method.md, *Input and
//! random reduction* to *Hull, convexity and mass properties*).

use serde::Serialize;

use super::{Cancel, PlanError, Timings};
use crate::cloud::{
    DecimateOptions, DenoiseOptions, Faces, InterpolateOptions, Normals, OutwardHint, PointAxes,
    SmoothOptions, Smoothed, THIN_WALL_QUERIES, THIN_WALL_REACH, THIN_WALL_WARNING, decimate,
    decimation, decimation_radius, denoise, interpolate, is_coarsely_quantized, is_noisy,
    long_face_vertices, outward_normals, random_reduction, smooth, smooth_at_spacing,
    thin_wall_fraction,
};
use crate::completion::Completion;
use crate::descriptor::{Descriptor, DescriptorOptions, describe};
use crate::geometry::{
    MassProperties, NormalHullOptions, Point, PointCloud, Real, TriMesh, Vector, convex_hull,
    convex_hull_with_sources, normal_hull, point_spacing,
};
use crate::reconstruct::{
    DOUBTFUL_GUIDE_WEIGHT, ReconstructError, ReconstructOptions, Reconstruction, SUPPORT_REACH,
    Tetrahedralization, UnbiasOptions, confidence, supported_area, unbias,
};
use crate::segment::{SegmentOptions, Segmentation, segment};

/// Parameters of the analysis; every default is the paper's.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyzeOptions {
    /// Seed of every random choice, so that the same request gives the same answer.
    pub seed: u64,
    /// Clouds larger than this are randomly reduced first (default 10,000; paper VI).
    pub max_points: usize,
    /// Clouds with fewer points, after cleaning, are rejected (default 20).
    pub min_points: usize,
    pub denoise: DenoiseOptions,
    pub smooth: SmoothOptions,
    pub decimate: DecimateOptions,
    pub interpolate: InterpolateOptions,
    pub reconstruct: ReconstructOptions,
    /// A noisy cloud's mesh moved onto its measured points (default: see the type).
    pub unbias: UnbiasOptions,
    /// The cloud's hull widened by its normals, when it has them (default: see the type).
    pub hull: NormalHullOptions,
    /// Segmentation of complex objects (paper III; default: the paper's parameters).
    pub segment: SegmentOptions,
    /// Compute the shape descriptor with these options (default: not computed).
    pub descriptor: Option<DescriptorOptions>,
    /// Which way the surface faces where the cloud's origin tells, for the estimated
    /// normals the first mesh leaves undecided (default: none; a scene's completion gives
    /// one).
    pub outward: Option<OutwardHint>,
}

impl Default for AnalyzeOptions {
    fn default() -> Self {
        Self {
            seed: 0,
            max_points: 10_000,
            min_points: 20,
            denoise: DenoiseOptions::default(),
            smooth: SmoothOptions::default(),
            decimate: DecimateOptions::default(),
            interpolate: InterpolateOptions::default(),
            reconstruct: ReconstructOptions::default(),
            unbias: UnbiasOptions::default(),
            hull: NormalHullOptions::default(),
            segment: SegmentOptions::default(),
            descriptor: None,
            outward: None,
        }
    }
}

impl AnalyzeOptions {
    /// These options for the cloud of `completion`, a scene's: its mesh spans what no camera
    /// saw, and the scene's observed fraction says how much, so its unsupported faces are
    /// reported, not refused; its normals are no measure of thin walls; what the cameras
    /// saw empty stays outside it; and its estimated normals that the first mesh leaves
    /// undecided face the way the completion tells.
    pub fn for_completion(&self, completion: &Completion) -> Self {
        let mut options = self.clone();
        options.reconstruct.max_unsupported_area = 1.0;
        options.reconstruct.thin_solids = false;
        options.reconstruct.free_space = completion.free_space.clone();
        options.outward = completion.outward.clone();
        options
    }
}

/// The measures of the object, as the `object` of the HTTP contract.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectReport {
    /// m³.
    pub volume: Real,
    /// Metres, in the cloud's frame.
    pub center_of_mass: [Real; 3],
    /// Unit axes (rows) sorted by ascending principal moment, right-handed.
    pub principal_axes: [[Real; 3]; 3],
    /// m².
    pub surface_area: Real,
    /// Volume of the object's convex hull, m³: the cloud's hull widened by the samples' tangent
    /// planes when the cloud has normals, the mesh's for a noisy cloud.
    pub hull_volume: Real,
    /// volume / hull_volume, in [0, 1] (eq. (2)).
    pub convexity: Real,
    /// Fraction of the points the mesh represents.
    pub mesh_confidence: Real,
    /// Fraction of the mesh's area within a few point spacings of a point (meshes with
    /// more than 15 % unsupported are refused, but a scene's completed ones).
    pub supported_area: Real,
    /// For a cloud with normals: the fraction of its points that face an opposite face within
    /// 1.5 sample spacings, on walls thinner than the mesh can resolve.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub thin_wall_points: Option<Real>,
    /// What the measures rest on that may be wrong (walls thinner than the sampling).
    pub warnings: Vec<String>,
    /// Graspable parts (1 for objects with convexity ≥ 0.85 and for known objects, which are
    /// not segmented).
    pub parts: usize,
    /// Convexity of the decomposition minus that of the object (0 when not segmented).
    pub convexity_gain: Real,
    /// Points received, including the non-finite ones dropped.
    pub points_in: usize,
    /// Points the mesh was built from.
    pub points_used: usize,
    /// What was made of the cloud's normals: used as `given`, `flipped` (given facing
    /// inward), or `estimated` (none given, or of mixed signs and ignored).
    pub normals: Normals,
    /// A scene's object only: what completed its unseen side (`none`, `symmetry`,
    /// `extrusion`, `views`). Absent for a whole object.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub completion: Option<&'static str>,
    /// A scene's object only: the fraction of the mesh's area within the measured points'
    /// noise of a measured point. Absent for a whole object.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub observed_fraction: Option<Real>,
}

/// Everything the analysis found; later stages take the mesh and mass properties from here.
#[derive(Debug, Clone)]
pub struct Analysis {
    pub object: ObjectReport,
    pub mesh: TriMesh,
    pub mass: MassProperties,
    /// The object's parts (one part, the whole, for simple objects); `None` when the object
    /// was not segmented (a known object, paper Table I).
    pub segmentation: Option<Segmentation>,
    /// The 3-D Zernike descriptor, when the options asked for it.
    pub descriptor: Option<Descriptor>,
    pub timings: Timings,
}

/// Analyses one object's cloud: reduction, denoising, decimation or interpolation, the mesh,
/// its measures, the descriptor when asked for, and the segmentation.
pub fn analyze(
    cloud: &PointCloud,
    options: &AnalyzeOptions,
    cancel: &Cancel,
) -> Result<Analysis, PlanError> {
    let mut analysis = analyze_shape(cloud, options, cancel)?;
    cancel.check()?;
    segment_analysis(&mut analysis, &options.segment);
    Ok(analysis)
}

/// Segments an analysed object (paper III) and reports its parts.
pub fn segment_analysis(analysis: &mut Analysis, options: &SegmentOptions) {
    let (mesh, mass) = (&analysis.mesh, &analysis.mass);
    let convexity = analysis.object.convexity;
    let segmentation = analysis
        .timings
        .time("segment", || segment(mesh, mass, convexity, options));
    analysis.object.parts = segmentation.parts.len().max(1);
    analysis.object.convexity_gain = segmentation.convexity_gain;
    analysis.segmentation = Some(segmentation);
}

/// [`analyze`] without the segmentation: what every case of Table I needs, the known one
/// included.
pub fn analyze_shape(
    cloud: &PointCloud,
    options: &AnalyzeOptions,
    cancel: &Cancel,
) -> Result<Analysis, PlanError> {
    let mut timings = Timings::default();
    let points_in = cloud.len() + cloud.dropped_non_finite();
    let reduced = timings.time("reduce", || {
        random_reduction(cloud, options.max_points, options.seed)
    });
    let (clean, _) = timings.time("denoise", || denoise(&reduced, &options.denoise));
    if clean.len() < options.min_points {
        return Err(PlanError::TooFewPoints {
            found: clean.len(),
            needed: options.min_points,
        });
    }
    cancel.check()?;
    let (hull, sources) = timings
        .time("hull", || convex_hull_with_sources(clean.points()))
        .map_err(|_| PlanError::Coplanar)?;
    let hull_area = hull.surface_area();
    // Normals turned outward, or dropped when their signs are mixed, before anything trusts
    // them.
    let (clean, normals) = timings.time("denoise", || outward_normals(clean, &hull, &sources));
    if normals != Normals::Given && cloud.normals().is_some() {
        tracing::warn!(?normals, "the cloud's normals do not face outward");
    }
    // A cloud whose coordinates lie on a coarse grid is smoothed as a noisy one.
    let noisy = timings.time("denoise", || {
        is_noisy(&clean, &options.smooth)
            || is_coarsely_quantized(&clean, hull_area, &options.decimate, &options.smooth)
    });
    // Paper II-D: the hull of the cloud, every cleaned point rather than the decimated ones,
    // so that extremities the decimation thinned still count, widened by the samples' tangent
    // planes where the cloud has normals (the hull of samples cuts off every corner and cap
    // between them); but in a noisy cloud the extreme points are the noise, and the mesh's
    // own hull is the better measure. The widening only measures the object, so it runs on
    // the other core while the mesh is built.
    let ((widened, hull_timings), built) = rayon::join(
        || {
            let mut hull_timings = Timings::default();
            let widened = (!noisy && clean.normals().is_some()).then(|| {
                hull_timings.time("hull", || {
                    normal_hull(&clean, &hull, &sources, &options.hull)
                })
            });
            (widened, hull_timings)
        },
        || {
            let mut mesh_timings = Timings::default();
            let built = build_mesh(&clean, noisy, hull_area, options, cancel, &mut mesh_timings);
            (built, mesh_timings)
        },
    );
    let (built, mesh_timings) = built;
    timings.extend(&hull_timings);
    timings.extend(&mesh_timings);
    let Built {
        samples,
        mesh,
        confidence: mesh_confidence,
        supported,
        thin_walls,
    } = built?;
    cancel.check()?;

    let mass = timings.time("measure", || MassProperties::of(&mesh));
    let mass = mass.ok_or(PlanError::Mesh(ReconstructError::NoSurface))?;
    let hull = match noisy {
        true => timings
            .time("measure", || convex_hull(&mesh.vertices))
            .unwrap_or(hull),
        false => widened.unwrap_or(hull),
    };
    let hull_volume = MassProperties::of(&hull)
        .map_or(mass.volume, |h| h.volume)
        .max(mass.volume);
    let object = ObjectReport {
        volume: mass.volume,
        center_of_mass: mass.center_of_mass.coords.into(),
        principal_axes: mass.principal_axes.map(|a| a.into()),
        surface_area: mesh.surface_area(),
        hull_volume,
        convexity: (mass.volume / hull_volume).clamp(0.0, 1.0),
        mesh_confidence,
        supported_area: supported,
        thin_wall_points: thin_walls.as_ref().map(|t| t.fraction),
        parts: 1,
        convexity_gain: 0.0,
        points_in,
        points_used: samples.len(),
        normals,
        completion: None,
        observed_fraction: None,
        warnings: thin_walls.iter().filter_map(ThinWalls::warning).collect(),
    };
    cancel.check()?;
    let descriptor = match &options.descriptor {
        Some(descriptor_options) => Some(
            timings
                .time("descriptor", || describe(&mesh, descriptor_options))
                .map_err(|_| PlanError::Mesh(ReconstructError::NoSurface))?,
        ),
        None => None,
    };
    Ok(Analysis {
        object,
        mesh,
        mass,
        segmentation: None,
        descriptor,
        timings,
    })
}

/// What [`build_mesh`] made: the samples the mesh was built on, the mesh, and its confidence.
struct Built {
    samples: PointCloud,
    mesh: TriMesh,
    confidence: Real,
    /// The fraction of the mesh's area its points support.
    supported: Real,
    /// For a cloud with normals, its points on walls thinner than the sampling.
    thin_walls: Option<ThinWalls>,
}

/// The points that face an opposite face within `reach` metres (a few sample spacings).
struct ThinWalls {
    fraction: Real,
    reach: Real,
}

impl ThinWalls {
    /// What the answer says when enough points lie on thin walls.
    fn warning(&self) -> Option<String> {
        (self.fraction >= THIN_WALL_WARNING).then(|| {
            format!(
                "{:.0} % of the points lie on walls thinner than {:.1} mm, finer than the \
                 mesh can resolve: it may fill or erode them, and the volume be tens of \
                 percent off",
                100.0 * self.fraction,
                1e3 * self.reach
            )
        })
    }
}

/// Steps 4–6 on the cleaned cloud: decimation to n ± 5 % with eq. (1) on `hull_area`, the
/// area of the cloud's hull (after meshing and interpolating a sparse cloud, paper II-B2),
/// the smoothing of a noisy cloud, the mesh (labelled twice for a cloud without normals: the
/// second time guided by normals oriented against the first, see [`guided_mesh`]; so is a
/// sparse cloud's first mesh), its re-closing without long-face spikes, and a noisy cloud's
/// mesh moved onto the cleaned points, which its smoothing left a little outside it
/// ([`unbias`]).
///
/// A `noisy` cloud (told by the cleaned cloud, at its own density) is smoothed where it is
/// meshed: after the decimation (or before the sparse cloud's first mesh), at the density the
/// mesh sees. Smoothing 10,000 points and then decimating them left meshes that lost most of
/// their volume (a noisy 10,000-point sphere: -85 %), where the same points decimated and then
/// smoothed give -0.2 %. But a cloud with three times the points it is decimated to or more
/// has its samples smoothed on all of them, so that their neighbourhoods are narrower than its
/// thin walls, and on more of them where its noise is heavy for the samples' spacing
/// ([`smooth_at_spacing`]); they are oriented by their tangent planes too
/// ([`Faces::SmoothedDensely`]). The faces of thin walls that the smoothing finds guide the
/// orientation of the mesh's normals (see [`faces`]).
fn build_mesh(
    clean: &PointCloud,
    noisy: bool,
    hull_area: Real,
    options: &AnalyzeOptions,
    cancel: &Cancel,
    timings: &mut Timings,
) -> Result<Built, PlanError> {
    let target = options.decimate.target as Real;
    let sparse = (clean.len() as Real) < target * (1.0 - options.decimate.tolerance);
    let smoothed = |cloud: &PointCloud, timings: &mut Timings| match noisy {
        true => timings.time("denoise", || smooth(cloud, &options.smooth)),
        false => Smoothed::unchanged(cloud.clone()),
    };
    // The normals outweigh the balls in the labelling when the cloud is free of noise and
    // they were measured, or estimated on the decimated cloud; estimated on a sparse cloud
    // (which the interpolated points' normals then follow) they weigh as much as the balls.
    let trusted = !noisy && (clean.normals().is_some() || !sparse);
    let mesh_options = match trusted {
        true => options.reconstruct.clone(),
        false => ReconstructOptions {
            guide_weight: DOUBTFUL_GUIDE_WEIGHT,
            ..options.reconstruct.clone()
        },
    };
    let (samples, measured, densely) = if sparse {
        // Paper II-B2: mesh the sparse cloud, subdivide its triangles, then decimate.
        let measured = smoothed(clean, timings);
        // The rough mesh is interpolated along its vertices' normals, which a crease's
        // vertices lack: with its creases put back, the sparse random_946 swelled by 11.5 %
        // (docs/method.md, *Mesh*, "Creases put back").
        let rough_options = ReconstructOptions {
            min_confidence: 0.0,
            creases: false,
            ..mesh_options.clone()
        };
        let faces = faces(&measured, noisy);
        let Guided {
            mesh: rough, guide, ..
        } = guided_mesh(
            &measured.cloud,
            faces,
            &rough_options,
            options.outward.as_ref(),
            timings,
        )?;
        cancel.check()?;
        let dense = timings.time("interpolate", || {
            // The rough mesh's vertices are measured points: their own normals (measured or
            // estimated), else the mesh's.
            let mesh_normals = rough.mesh.vertex_normals();
            let normals: Vec<_> = (rough.vertex_source.iter().zip(&mesh_normals))
                .map(|(&i, &own)| {
                    let measured = guide
                        .as_ref()
                        .and_then(|g| g[i as usize].try_normalize(0.0));
                    measured.unwrap_or(own)
                })
                .collect();
            interpolate(&rough.mesh, Some(&normals), &options.interpolate)
        });
        let dense = dense.ok_or(PlanError::TooFewPoints {
            found: clean.len(),
            needed: options.min_points,
        })?;
        let samples = timings.time("decimate", || {
            decimate(&dense, hull_area, !noisy, &options.decimate)
        });
        // The samples keep the noise the measured points were smoothed for.
        let samples = Smoothed {
            noise: measured.noise,
            ..Smoothed::unchanged(samples)
        };
        (samples, Some(measured.cloud), false)
    } else {
        let kept = timings.time("decimate", || {
            decimation(clean, hull_area, !noisy, &options.decimate)
        });
        // A noisy cloud much denser than its samples is smoothed on all its points.
        let densely =
            noisy && clean.len() as Real >= options.smooth.min_density_gain * kept.len() as Real;
        let samples = match densely {
            true => timings.time("denoise", || {
                let spacing = decimation_radius(hull_area, &options.decimate);
                smooth_at_spacing(clean, &kept, spacing, &options.smooth)
            }),
            false => smoothed(&clean.select(&kept), timings),
        };
        (samples, None, densely)
    };
    cancel.check()?;
    let faces = match densely {
        true => Faces::SmoothedDensely {
            axes: &samples.axes,
            noise: samples.noise,
        },
        false => faces(&samples, noisy),
    };

    let Guided {
        mesh: mut built,
        mut guide,
        tetrahedra,
    } = guided_mesh(
        &samples.cloud,
        faces,
        &mesh_options,
        options.outward.as_ref(),
        timings,
    )?;
    let noise = samples.noise;
    let samples = samples.cloud;
    // Paper II-A: points that only long faces reach are residual noise; drop them and re-close.
    let spikes = long_face_vertices(&built.mesh);
    let samples = if spikes.is_empty() {
        samples
    } else {
        let mut drop = vec![false; samples.len()];
        for &v in &spikes {
            drop[built.vertex_source[v as usize] as usize] = true;
        }
        let keep: Vec<usize> = (0..samples.len()).filter(|&i| !drop[i]).collect();
        let dropped: Vec<u32> = (0..samples.len() as u32)
            .filter(|&i| drop[i as usize])
            .collect();
        let kept = samples.select(&keep);
        guide = guide.map(|g| keep.iter().map(|&i| g[i]).collect());
        // The same tetrahedra without the dropped points, within the same shield.
        built = timings.time("mesh", || {
            let tetrahedra = tetrahedra.without(&dropped)?;
            tetrahedra.surface(guide.as_deref(), &mesh_options)
        })?;
        kept
    };
    let Reconstruction {
        mut mesh,
        confidence: mut mesh_confidence,
        ..
    } = built;
    if let Some(measured) = measured {
        // The interpolated points lie on the rough mesh by construction: judge the final mesh
        // by the points that were measured.
        mesh_confidence = timings.time("mesh", || {
            confidence(
                &mesh,
                &[],
                measured.points(),
                mesh_options.confidence_tolerance,
            )
        });
        if mesh_confidence < mesh_options.min_confidence {
            return Err(PlanError::Mesh(ReconstructError::LowConfidence {
                confidence: mesh_confidence,
                minimum: mesh_options.min_confidence,
            }));
        }
    }
    if noisy {
        let offset = timings.time("mesh", || {
            unbias(&mut mesh, clean.points(), noise, &options.unbias)
        });
        tracing::debug!(offset, noise, "the noisy mesh moved onto its points");
    }
    // The mesh must follow its points both ways: the confidence asks that every point lie
    // near a face, this that every face lie near a point (issue 30: a wall closed over a
    // hollow passes the first).
    let spacing = timings.time("mesh", || {
        point_spacing(clean.points()).max(point_spacing(samples.points()))
    });
    let supported = timings.time("mesh", || {
        supported_area(&mesh, clean.points(), SUPPORT_REACH * spacing)
    });
    let max_unsupported = mesh_options.max_unsupported_area;
    if 1.0 - supported > max_unsupported {
        return Err(PlanError::Mesh(ReconstructError::Unsupported {
            supported,
            max_unsupported,
        }));
    }
    // Walls thinner than the samples' spacing, which neither measure above sees; told by
    // the measured normals only (estimated ones face the way the mesh does).
    let thin_walls = clean.normals().map(|normals| {
        let reach = THIN_WALL_REACH * spacing;
        let fraction = timings.time("mesh", || {
            thin_wall_fraction(clean.points(), normals, reach, THIN_WALL_QUERIES)
        });
        ThinWalls { fraction, reach }
    });
    Ok(Built {
        samples,
        mesh,
        confidence: mesh_confidence,
        supported,
        thin_walls,
    })
}

/// What tells the faces of `smoothed`'s thin walls apart: in a clean cloud its tangent planes,
/// in a `noisy` one the smoothing.
fn faces(smoothed: &Smoothed, noisy: bool) -> Faces<'_> {
    match noisy {
        true => Faces::Smoothed(&smoothed.walls),
        false => Faces::TangentPlanes,
    }
}

/// Orientations again by the guided mesh, at most, of a densely smoothed noisy cloud's
/// normals (each round about 12 ms on 2,000 samples). On noisy 10,000-point copies of the dev
/// objects, three draws of three copies of each (ten of the three thin-walled ones): with 0,
/// 2, 4 and 8 rounds, 17, 4, 3 and 2 of the other objects' 243 copies outside 6 %, and 1, 2,
/// 2 and 2 of the thin ones' 90 (smoothed among the samples instead: 2 and 50).
const REORIENTATIONS: usize = 4;

/// The normals have settled when at most this fraction of them turn in a round (the same
/// copies, 4 rounds: 3 and 2 outside, as when the rounds go on until none turns; the noisy
/// bench duck then takes two rounds, not three).
const SETTLED: Real = 0.01;

/// What [`guided_mesh`] made: the mesh, its guide, and the tetrahedra it labelled.
struct Guided {
    mesh: Reconstruction,
    guide: Option<Vec<Vector>>,
    tetrahedra: Tetrahedralization,
}

/// `cloud`'s mesh and its guide: the mesh guided by the cloud's normals when it has them;
/// else a first mesh, normals estimated and oriented by it and by the `outward` hint (zero
/// where they could not be, see
/// [`oriented_normals`](crate::cloud::oriented_normals)), and the same tetrahedra labelled
/// again, guided by them, unless every normal was oriented and agrees with the first mesh,
/// which is then kept (a densely smoothed noisy cloud's normals are then oriented again by the
/// guided mesh, see [`REORIENTATIONS`]); with the tetrahedra, for a re-closing.
fn guided_mesh(
    cloud: &PointCloud,
    faces: Faces,
    options: &ReconstructOptions,
    outward: Option<&OutwardHint>,
    timings: &mut Timings,
) -> Result<Guided, PlanError> {
    if let Some(normals) = cloud.normals() {
        return timings.time("mesh", || {
            guided_by_normals(cloud.points(), normals, options)
        });
    }
    let tetrahedra = timings.time("mesh", || Tetrahedralization::new(cloud.points(), options))?;
    let first_options = ReconstructOptions {
        min_confidence: 0.0,
        ..options.clone()
    };
    // The points' axes need no mesh: they are found while the first mesh is made.
    let (first, axes) = timings.time("mesh", || {
        rayon::join(
            || tetrahedra.surface(None, &first_options),
            || {
                let axes = PointAxes::new(cloud, faces);
                match outward {
                    Some(hint) => axes.hinted(hint),
                    None => axes,
                }
            },
        )
    });
    let first = first?;
    let mut normals = timings.time("mesh", || axes.oriented(&first.mesh, &first.vertex_source));
    let vertex_normals = first.mesh.vertex_normals();
    let confirmed = normals.iter().all(|n| *n != Vector::zeros())
        && (first.vertex_source.iter().zip(&vertex_normals))
            .all(|(&i, m)| normals[i as usize].dot(m) >= 0.0);
    let mut mesh = match confirmed && first.confidence >= options.min_confidence {
        true => first,
        false => timings.time("mesh", || tetrahedra.surface(Some(&normals), options))?,
    };
    // A densely smoothed noisy cloud's first mesh is often wrong over whole regions (a tunnel,
    // a web), and so are its votes there, which the orientation follows locally: the guided
    // mesh has set most of them right, and orients the normals again, until they settle.
    if let Faces::SmoothedDensely { .. } = faces {
        for _ in 0..REORIENTATIONS {
            let again = timings.time("mesh", || axes.oriented(&mesh.mesh, &mesh.vertex_source));
            let turned = again.iter().zip(&normals).filter(|(a, b)| a != b).count();
            if turned as Real <= SETTLED * normals.len() as Real {
                break;
            }
            normals = again;
            mesh = timings.time("mesh", || tetrahedra.surface(Some(&normals), options))?;
        }
    }
    Ok(Guided {
        mesh,
        guide: Some(normals),
        tetrahedra,
    })
}

/// The mesh of `points` guided by their outward `normals`. When enough of them lie on walls
/// thinner than the thin-wall reach ([`THIN_WALL_WARNING`]) and the options ask for thin
/// solids ([`ReconstructOptions::thin_solids`]), they are meshed a second time
/// inflated by half the reach, as thin solids ([`Tetrahedralization::inflated`]) with their
/// creases put back ([`ReconstructOptions::creases`]), and the mesh
/// that encloses less volume is kept: both pass through the points, and where a wall is too
/// thin for the labelling, its mesh bridges the space beside the wall. Inflated, a concave
/// corner's faces reach farther across it: kept always, the 800-point servo horn swelled by
/// 11.5 % instead of 9.1 %.
fn guided_by_normals(
    points: &[Point],
    normals: &[Vector],
    options: &ReconstructOptions,
) -> Result<Guided, PlanError> {
    let meshed = |tetrahedra: Result<Tetrahedralization, ReconstructError>| {
        let tetrahedra = tetrahedra?;
        let mesh = tetrahedra.surface(Some(normals), options)?;
        let volume = MassProperties::of(&mesh.mesh).map_or(Real::INFINITY, |m| m.volume);
        Ok::<_, ReconstructError>((volume, mesh, tetrahedra))
    };
    // The thin-wall reach, where thin solids are asked for and the walls are thin.
    let thin_reach = (options.thin_solids)
        .then(|| THIN_WALL_REACH * point_spacing(points))
        .filter(|&reach| {
            thin_wall_fraction(points, normals, reach, THIN_WALL_QUERIES) >= THIN_WALL_WARNING
        });
    let (plain, solid) = rayon::join(
        || meshed(Tetrahedralization::new(points, options)),
        || {
            thin_reach.map(|reach| {
                let offset = reach / 2.0;
                let inflated = Tetrahedralization::inflated(points, normals, offset, options);
                meshed(inflated.map(|t| match options.creases {
                    true => t.with_creases(normals),
                    false => t,
                }))
            })
        },
    );
    let (_, mesh, tetrahedra) = match (plain, solid) {
        (Ok(plain), Some(Ok(solid))) if solid.0 < plain.0 => solid,
        (Ok(plain), _) => plain,
        (Err(_), Some(Ok(solid))) => solid,
        (Err(e), _) => return Err(e.into()),
    };
    Ok(Guided {
        mesh,
        guide: Some(normals.to_vec()),
        tetrahedra,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cloud::testing::jittered;
    use crate::geometry::{Point, surface_sample};

    #[test]
    fn dense_noisy_plates_keep_their_volume() {
        // 0.1 × 0.1 plates 4, 6 and 8 noise deviations thick, 10,000 noisy samples each: the
        // 2,000 samples are smoothed on all of them and oriented by their planes. Here -1.2,
        // -2.5 and -1.2 % (-1.5, -2.7 and -1.9 % before the mesh was moved onto the points);
        // smoothed among the samples, +15.4, +3.0 and 0.0 %.
        let sigma = 0.0005;
        for deviations in [4.0, 6.0, 8.0] {
            let thickness = deviations * sigma;
            let plate = TriMesh::cuboid(Point::origin(), Point::new(0.1, 0.1, thickness));
            let sampled = surface_sample(&plate, 10_000, 0).unwrap();
            let points = jittered(sampled.points(), sigma, 10);
            let cloud = PointCloud::new(points, None).unwrap();
            let analysis = analyze(&cloud, &AnalyzeOptions::default(), &Cancel::new()).unwrap();
            let error = analysis.object.volume / (0.01 * thickness) - 1.0;
            eprintln!("{deviations} σ: {error:+.4}");
            assert!(error.abs() < 0.05, "{deviations} σ: {error:+.3}");
        }
    }
}
