//! Compound solids for the segmentation tests (issue 3): point clouds with normals sampled on
//! unions of spheres, boxes, cylinders and tori, the points inside another primitive dropped.
use graspd::geometry::{Point, PointCloud, Real, Vector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A solid primitive that can be sampled on its surface and asked whether it holds a point.
#[derive(Debug, Clone, Copy)]
pub enum Primitive {
    Sphere {
        center: Point,
        radius: Real,
    },
    Box {
        min: Point,
        max: Point,
    },
    /// A solid cylinder from `a` to `b`.
    Cylinder {
        a: Point,
        b: Point,
        radius: Real,
    },
    /// A solid torus about `center` with unit `axis`.
    Torus {
        center: Point,
        axis: Vector,
        major: Real,
        minor: Real,
    },
}

use Primitive::*;

fn frame(axis: &Vector) -> (Vector, Vector) {
    let helper = if axis.x.abs() < 0.9 {
        Vector::x()
    } else {
        Vector::y()
    };
    let u = axis.cross(&helper).normalize();
    (u, axis.cross(&u))
}

impl Primitive {
    pub fn area(&self) -> Real {
        use std::f64::consts::PI;
        match *self {
            Sphere { radius, .. } => 4.0 * PI * radius * radius,
            Box { min, max } => {
                let e = max - min;
                2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
            }
            Cylinder { a, b, radius } => {
                2.0 * PI * radius * (b - a).norm() + 2.0 * PI * radius * radius
            }
            Torus { major, minor, .. } => 4.0 * PI * PI * major * minor,
        }
    }

    /// Strictly inside, by a margin of 1e-7 m.
    pub fn contains(&self, p: &Point) -> bool {
        const M: Real = 1e-7;
        match *self {
            Sphere { center, radius } => (p - center).norm() < radius - M,
            Box { min, max } => (0..3).all(|i| p[i] > min[i] + M && p[i] < max[i] - M),
            Cylinder { a, b, radius } => {
                let axis = b - a;
                let t = (p - a).dot(&axis) / axis.norm_squared();
                let radial = (p - a) - axis * t;
                let l = axis.norm();
                t * l > M && t * l < l - M && radial.norm() < radius - M
            }
            Torus {
                center,
                axis,
                major,
                minor,
            } => {
                let q = p - center;
                let h = q.dot(&axis);
                let rho = (q - axis * h).norm();
                ((rho - major).powi(2) + h * h).sqrt() < minor - M
            }
        }
    }

    /// One uniform surface sample and its outward normal.
    pub fn sample(&self, rng: &mut ChaCha8Rng) -> (Point, Vector) {
        use std::f64::consts::TAU;
        match *self {
            Sphere { center, radius } => {
                let z: Real = rng.random_range(-1.0..1.0);
                let phi: Real = rng.random_range(0.0..TAU);
                let s = (1.0 - z * z).sqrt();
                let n = Vector::new(s * phi.cos(), s * phi.sin(), z);
                (center + n * radius, n)
            }
            Box { min, max } => {
                let e = max - min;
                let areas = [
                    e.y * e.z,
                    e.y * e.z,
                    e.x * e.z,
                    e.x * e.z,
                    e.x * e.y,
                    e.x * e.y,
                ];
                let mut pick = rng.random_range(0.0..areas.iter().sum::<Real>());
                let mut face = 0;
                while pick > areas[face] && face < 5 {
                    pick -= areas[face];
                    face += 1;
                }
                let axis = face / 2;
                let mut p = Point::new(
                    rng.random_range(min.x..max.x),
                    rng.random_range(min.y..max.y),
                    rng.random_range(min.z..max.z),
                );
                let mut n = Vector::zeros();
                if face % 2 == 0 {
                    p[axis] = min[axis];
                    n[axis] = -1.0;
                } else {
                    p[axis] = max[axis];
                    n[axis] = 1.0;
                }
                (p, n)
            }
            Cylinder { a, b, radius } => {
                let axis = b - a;
                let l = axis.norm();
                let w = axis / l;
                let (u, v) = frame(&w);
                let side = 2.0 * std::f64::consts::PI * radius * l;
                let cap = std::f64::consts::PI * radius * radius;
                let pick = rng.random_range(0.0..side + 2.0 * cap);
                let phi: Real = rng.random_range(0.0..TAU);
                let radial = u * phi.cos() + v * phi.sin();
                if pick < side {
                    let t: Real = rng.random_range(0.0..l);
                    (a + w * t + radial * radius, radial)
                } else {
                    let rr = radius * rng.random::<Real>().sqrt();
                    if pick < side + cap {
                        (a + radial * rr, -w)
                    } else {
                        (b + radial * rr, w)
                    }
                }
            }
            Torus {
                center,
                axis,
                major,
                minor,
            } => {
                let (u, v) = frame(&axis);
                loop {
                    let theta: Real = rng.random_range(0.0..TAU);
                    let phi: Real = rng.random_range(0.0..TAU);
                    // Accept with probability proportional to the area element.
                    if rng.random::<Real>() * (major + minor) > major + minor * phi.cos() {
                        continue;
                    }
                    let radial = u * theta.cos() + v * theta.sin();
                    let n = radial * phi.cos() + axis * phi.sin();
                    return (center + radial * major + n * minor, n);
                }
            }
        }
    }
}

/// A compound solid: its name, its primitives and the number of parts it should split into.
pub struct Solid {
    pub name: &'static str,
    pub primitives: Vec<Primitive>,
    pub expected_parts: usize,
}

impl Solid {
    /// About `n` points with normals on the surface of the union, seeded.
    pub fn cloud(&self, n: usize, seed: u64) -> PointCloud {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let total: Real = self.primitives.iter().map(|p| p.area()).sum();
        let (mut points, mut normals) = (Vec::new(), Vec::new());
        for (i, prim) in self.primitives.iter().enumerate() {
            let k = (n as Real * prim.area() / total).round() as usize;
            for _ in 0..k {
                let (p, nn) = prim.sample(&mut rng);
                let hidden = self
                    .primitives
                    .iter()
                    .enumerate()
                    .any(|(j, q)| j != i && q.contains(&p));
                if !hidden {
                    points.push(p);
                    normals.push(nn);
                }
            }
        }
        PointCloud::new(points, Some(normals)).expect("a finite cloud")
    }
}

fn p(x: Real, y: Real, z: Real) -> Point {
    Point::new(x, y, z)
}

/// The six compound solids of issue 3, about 0.2 m across.
pub fn compound_solids() -> Vec<Solid> {
    let leg = |x: Real, y: Real| Box {
        min: p(x - 0.01, y - 0.01, 0.0),
        max: p(x + 0.01, y + 0.01, 0.1),
    };
    vec![
        Solid {
            name: "dumbbell",
            primitives: vec![
                Sphere {
                    center: p(-0.08, 0.0, 0.0),
                    radius: 0.04,
                },
                Sphere {
                    center: p(0.08, 0.0, 0.0),
                    radius: 0.04,
                },
                Cylinder {
                    a: p(-0.08, 0.0, 0.0),
                    b: p(0.08, 0.0, 0.0),
                    radius: 0.012,
                },
            ],
            expected_parts: 3,
        },
        Solid {
            name: "L",
            primitives: vec![
                Box {
                    min: p(0.0, 0.0, 0.0),
                    max: p(0.16, 0.04, 0.04),
                },
                Box {
                    min: p(0.0, 0.0, 0.0),
                    max: p(0.04, 0.16, 0.04),
                },
            ],
            expected_parts: 2,
        },
        Solid {
            name: "T",
            primitives: vec![
                Box {
                    min: p(-0.1, 0.12, 0.0),
                    max: p(0.1, 0.16, 0.04),
                },
                Box {
                    min: p(-0.02, 0.0, 0.0),
                    max: p(0.02, 0.12, 0.04),
                },
            ],
            expected_parts: 3,
        },
        Solid {
            name: "mug",
            primitives: vec![
                Cylinder {
                    a: p(0.0, 0.0, 0.0),
                    b: p(0.0, 0.0, 0.1),
                    radius: 0.03,
                },
                Torus {
                    center: p(0.065, 0.0, 0.05),
                    axis: Vector::y(),
                    major: 0.045,
                    minor: 0.008,
                },
            ],
            expected_parts: 2,
        },
        Solid {
            name: "hammer",
            primitives: vec![
                Cylinder {
                    a: p(0.0, 0.0, 0.0),
                    b: p(0.0, 0.0, 0.25),
                    radius: 0.012,
                },
                Box {
                    min: p(-0.06, -0.02, 0.22),
                    max: p(0.06, 0.02, 0.27),
                },
            ],
            expected_parts: 2,
        },
        Solid {
            name: "table",
            primitives: vec![
                Box {
                    min: p(-0.1, -0.07, 0.1),
                    max: p(0.1, 0.07, 0.12),
                },
                leg(-0.08, -0.05),
                leg(0.08, -0.05),
                leg(-0.08, 0.05),
                leg(0.08, 0.05),
            ],
            expected_parts: 5,
        },
    ]
}

/// Convex primitives that must never be split.
pub fn convex_solids() -> Vec<Solid> {
    vec![
        Solid {
            name: "sphere",
            primitives: vec![Sphere {
                center: p(0.0, 0.0, 0.0),
                radius: 0.05,
            }],
            expected_parts: 1,
        },
        Solid {
            name: "box",
            primitives: vec![Box {
                min: p(0.0, 0.0, 0.0),
                max: p(0.12, 0.08, 0.05),
            }],
            expected_parts: 1,
        },
        Solid {
            name: "cylinder",
            primitives: vec![Cylinder {
                a: p(0.0, 0.0, 0.0),
                b: p(0.0, 0.0, 0.15),
                radius: 0.03,
            }],
            expected_parts: 1,
        },
    ]
}
