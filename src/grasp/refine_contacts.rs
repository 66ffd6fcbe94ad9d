//! Local improvement of a sampled triplet on the surface (issue 30): Algorithm 1 stays the
//! sampler; the best triplets it finds are then climbed, one contact at a time, while eps_L1
//! rises.
//!
//! *Pattern search.* Each contact in turn is moved by a step s along eight directions of its
//! tangent plane and put back on the surface (the nearest point of the part); the move that
//! raises eps_L1 most is kept. When no move of any contact helps, s is halved, down to
//! `min_step`. A move is refused onto a face that a finger may not touch (a cap, a long face:
//! see [`ContactSurface`]) or whose normal turns more than `max_turn` from the contact's
//! (the nearest point across a thin wall lies on the other face). Each trial is one eps_L1 of
//! three contacts, so the cost is bounded by `max_trials`.
//!
//! eps never falls: the answer is the triplet given when nothing improves it.

use super::contact::Contact;
use super::contact_surface::ContactSurface;
use super::eps_l1::{Quality, tangent_basis};
use crate::geometry::{Real, SurfaceRays, Vector};

/// Parameters of [`refine_contacts`]; steps are fractions of the contacts' spread (the
/// largest distance of a contact from their centroid).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RefineOptions {
    /// First step, as a fraction of the spread. Default 0.15.
    pub first_step: Real,
    /// Smallest step, as a fraction of the spread. Default 0.01.
    pub min_step: Real,
    /// Largest turn of a contact's normal in one move, radians. Default 60°.
    pub max_turn: Real,
    /// eps_L1 evaluations at most. Default 240 (about 5 ms on a 2,000-vertex part).
    pub max_trials: usize,
}

impl Default for RefineOptions {
    fn default() -> Self {
        Self {
            first_step: 0.15,
            min_step: 0.01,
            max_turn: 60f64.to_radians(),
            max_trials: 240,
        }
    }
}

/// Contacts after [`refine_contacts`].
#[derive(Debug, Clone, PartialEq)]
pub struct Refined {
    pub contacts: Vec<Contact>,
    pub quality: Quality,
    /// eps_L1 evaluations spent.
    pub trials: usize,
    /// The contacts the climb went through, with their qualities: the start, then the
    /// contacts after each sweep that moved one, the last being `contacts`.
    pub path: Vec<(Vec<Contact>, Quality)>,
}

/// Climbs `contacts` (a force-closure set of quality `quality` on the part whose rays and
/// touchable faces are `rays` and `surface`) by pattern search, each trial scored by
/// `quality_of` (eps_L1 with the search's centre of mass, ρ, μ and contact model).
pub fn refine_contacts(
    contacts: &[Contact],
    quality: Quality,
    rays: &SurfaceRays,
    surface: &ContactSurface,
    quality_of: &dyn Fn(&[Contact]) -> Quality,
    options: &RefineOptions,
) -> Refined {
    let mut best = Refined {
        contacts: contacts.to_vec(),
        quality,
        trials: 0,
        path: vec![(contacts.to_vec(), quality)],
    };
    if !quality.force_closure {
        return best;
    }
    // Steps are fractions of the contacts' spread about their centroid (ρ of the object is
    // not known here; the spread is of the same order and scales with the grasp).
    let centroid =
        contacts.iter().map(|c| c.position.coords).sum::<Vector>() / contacts.len() as Real;
    let spread = contacts
        .iter()
        .map(|c| (c.position.coords - centroid).norm())
        .fold(0.0, Real::max);
    let min_turn_cos = options.max_turn.cos();
    let mut step = options.first_step * spread;
    let min_step = options.min_step * spread;
    let mut trial = best.contacts.clone();
    while step >= min_step && step > 0.0 && best.trials < options.max_trials {
        let mut improved = false;
        for i in 0..best.contacts.len() {
            let current = best.contacts[i];
            let (t1, t2) = tangent_basis(&current.normal);
            let mut move_to: Option<(Contact, Quality)> = None;
            for k in 0..8 {
                if best.trials >= options.max_trials {
                    break;
                }
                let angle = std::f64::consts::TAU * k as Real / 8.0;
                let target = current.position + step * (angle.cos() * t1 + angle.sin() * t2);
                let (position, face) = rays.nearest(&target);
                let normal = rays.normal(face);
                if !surface.touchable(face) || normal.dot(&current.normal) < min_turn_cos {
                    continue;
                }
                trial.copy_from_slice(&best.contacts);
                trial[i] = Contact::new(position, normal);
                best.trials += 1;
                let q = quality_of(&trial);
                let to_beat = move_to.map_or(best.quality.eps, |(_, q)| q.eps);
                if q.force_closure && q.eps > to_beat {
                    move_to = Some((trial[i], q));
                }
            }
            if let Some((contact, q)) = move_to {
                best.contacts[i] = contact;
                best.quality = q;
                improved = true;
            }
        }
        match improved {
            true => best.path.push((best.contacts.clone(), best.quality)),
            false => step /= 2.0,
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Point, TriMesh};
    use crate::grasp::score_contacts;

    fn eps(contacts: &[Contact]) -> Quality {
        score_contacts(contacts, &Point::origin(), 1.0, 1.0).expect("valid contacts")
    }

    /// A UV sphere of radius 1 about the origin.
    fn sphere() -> TriMesh {
        let (rings, segments) = (24, 48);
        let mut vertices = vec![Point::new(0.0, 0.0, 1.0)];
        for r in 1..rings {
            let theta = std::f64::consts::PI * r as Real / rings as Real;
            for s in 0..segments {
                let phi = std::f64::consts::TAU * s as Real / segments as Real;
                vertices.push(Point::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                ));
            }
        }
        vertices.push(Point::new(0.0, 0.0, -1.0));
        let south = vertices.len() as u32 - 1;
        let at = |r: u32, s: u32| 1 + (r - 1) * segments + s % segments;
        let mut faces = Vec::new();
        for s in 0..segments {
            faces.push([0, at(1, s), at(1, s + 1)]);
            faces.push([south, at(rings - 1, s + 1), at(rings - 1, s)]);
        }
        for r in 1..rings - 1 {
            for s in 0..segments {
                faces.push([at(r, s), at(r + 1, s), at(r + 1, s + 1)]);
                faces.push([at(r, s), at(r + 1, s + 1), at(r, s + 1)]);
            }
        }
        TriMesh::new(vertices, faces)
    }

    fn on_sphere(rays: &SurfaceRays, direction: Vector) -> Contact {
        let (p, f) = rays.nearest(&Point::from(direction.normalize() * 1.5));
        Contact::new(p, rays.normal(f))
    }

    #[test]
    fn a_t_shaped_triplet_on_a_ball_climbs_towards_the_equilateral_one() {
        // Algorithm 1's rays through the centre give T-shaped triplets on round objects: two
        // antipodal fingers and a thumb at 90° from both. The best triplet on a ball has its
        // contacts 120° apart on a great circle.
        let mesh = sphere();
        let rays = SurfaceRays::new(&mesh).expect("rays");
        let surface = &ContactSurface::of_parts(&[&mesh], &mesh)[0];
        let t_shape = [
            on_sphere(&rays, Vector::new(0.0, 1.0, 0.1)),
            on_sphere(&rays, Vector::new(1.0, 0.0, 0.1)),
            on_sphere(&rays, Vector::new(-1.0, 0.0, 0.1)),
        ];
        let start = eps(&t_shape);
        assert!(start.force_closure);
        let refined = refine_contacts(
            &t_shape,
            start,
            &rays,
            surface,
            &eps,
            &RefineOptions::default(),
        );
        let equilateral: Vec<Contact> = (0..3)
            .map(|k| {
                let a = std::f64::consts::TAU * k as Real / 3.0;
                on_sphere(&rays, Vector::new(a.cos(), a.sin(), 0.0))
            })
            .collect();
        let best = eps(&equilateral);
        assert!(
            refined.quality.eps > start.eps * 1.2,
            "{start:?} -> {refined:?}"
        );
        assert!(
            refined.quality.eps > 0.9 * best.eps,
            "{} of the equilateral {}",
            refined.quality.eps,
            best.eps
        );
        assert!(refined.trials <= RefineOptions::default().max_trials);
        // Every contact is still on the surface, with the surface's normal there.
        for contact in &refined.contacts {
            assert!(rays.distance(&contact.position) < 1e-9);
            assert!((contact.normal.norm() - 1.0).abs() < 1e-9);
        }
        let again = eps(&refined.contacts);
        assert_eq!(
            again, refined.quality,
            "the quality reported is the contacts'"
        );
        // The path climbs from the start to the end, each state scored as it is.
        let (first, last) = (&refined.path[0], &refined.path[refined.path.len() - 1]);
        assert_eq!((&first.0[..], first.1), (&t_shape[..], start));
        assert_eq!((&last.0, last.1), (&refined.contacts, refined.quality));
        for pair in refined.path.windows(2) {
            assert!(pair[1].1.eps > pair[0].1.eps);
            assert_eq!(eps(&pair[1].0), pair[1].1);
        }
    }

    #[test]
    fn a_triplet_without_force_closure_is_left_as_it_is() {
        let mesh = sphere();
        let rays = SurfaceRays::new(&mesh).expect("rays");
        let surface = &ContactSurface::of_parts(&[&mesh], &mesh)[0];
        let side = on_sphere(&rays, Vector::x());
        let refined = refine_contacts(
            &[side; 3],
            Quality::NONE,
            &rays,
            surface,
            &eps,
            &RefineOptions::default(),
        );
        assert_eq!(refined.contacts, vec![side; 3]);
        assert_eq!(refined.trials, 0);
    }
}
