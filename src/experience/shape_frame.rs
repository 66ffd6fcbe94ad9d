//! The normalised frame of an object (paper IV-B): origin at the centre of mass, axes the
//! principal axes of inertia, unit of length volume^⅓. A triplet stored in one object's frame
//! is carried to another object by reading it back in the other's frame, which resizes and
//! reorients it with the object.

use nalgebra::Matrix3;

use crate::geometry::{MassProperties, Point, Real, Vector};
use crate::grasp::Contact;

/// The principal axes are defined up to sign. The four sign choices that keep a right-handed
/// frame (the axes are stored right-handed): none, or two of the three axes flipped.
pub const AXIS_SIGNS: [[Real; 3]; 4] = [
    [1.0, 1.0, 1.0],
    [1.0, -1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
];

/// Two principal moments closer than this (relative to the larger) leave the order of their
/// axes to the sampling: a rescan may swap them.
pub const MOMENT_TIE: Real = 0.15;

/// An object's normalised frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeFrame {
    /// Centre of mass, metres.
    pub center: Point,
    /// Rows: the principal axes (unit, right-handed), ascending principal moment.
    pub axes: Matrix3<Real>,
    /// volume^⅓, metres.
    pub scale: Real,
}

impl ShapeFrame {
    pub fn new(center_of_mass: [Real; 3], principal_axes: [[Real; 3]; 3], volume: Real) -> Self {
        let rows = principal_axes.map(|a| Vector::from(a).transpose());
        Self {
            center: Point::from(center_of_mass),
            axes: Matrix3::from_rows(&rows),
            scale: volume.cbrt(),
        }
    }

    pub fn of(mass: &MassProperties) -> Self {
        Self::new(
            mass.center_of_mass.coords.into(),
            mass.principal_axes.map(Into::into),
            mass.volume,
        )
    }

    /// The same frame with its axes multiplied by `signs` (one of [`AXIS_SIGNS`]).
    pub fn with_signs(&self, signs: [Real; 3]) -> Self {
        let mut axes = self.axes;
        for (mut row, s) in axes.row_iter_mut().zip(signs) {
            row *= s;
        }
        Self { axes, ..*self }
    }

    /// Every right-handed reading of this frame that its principal moments allow: the four
    /// sign choices of [`AXIS_SIGNS`], and, where two moments tie within [`MOMENT_TIE`], the
    /// frames with those axes swapped (one axis negated to stay right-handed). The frame
    /// itself comes first.
    pub fn readings(&self, moments: [Real; 3]) -> Vec<Self> {
        let tie = |a: usize, b: usize| {
            (moments[a] - moments[b]).abs() <= MOMENT_TIE * moments[a].abs().max(moments[b].abs())
        };
        const ORDERS: [[usize; 3]; 6] = [
            [0, 1, 2],
            [1, 0, 2],
            [0, 2, 1],
            [2, 1, 0],
            [1, 2, 0],
            [2, 0, 1],
        ];
        let mut frames = Vec::new();
        for order in ORDERS {
            // Every axis goes to one it ties with (or stays).
            if !(0..3).all(|i| order[i] == i || tie(i, order[i])) {
                continue;
            }
            let mut axes = self.axes;
            for (i, &from) in order.iter().enumerate() {
                axes.set_row(i, &self.axes.row(from));
            }
            if axes.determinant() < 0.0 {
                axes.set_row(2, &(-axes.row(2)));
            }
            let permuted = Self { axes, ..*self };
            frames.extend(AXIS_SIGNS.map(|signs| permuted.with_signs(signs)));
        }
        frames
    }

    /// The same frame turned by `angle` (radians) about its own axis `axis`.
    pub fn turned(&self, axis: usize, angle: Real) -> Self {
        let about = Vector::ith(axis, 1.0);
        let turn =
            nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(about), angle);
        Self {
            axes: turn.matrix() * self.axes,
            ..*self
        }
    }

    /// A contact of the object, in this frame (dimensionless position, unit normal).
    pub fn to_local(&self, contact: &Contact) -> Contact {
        Contact::new(
            Point::from(self.axes * (contact.position - self.center) / self.scale),
            self.axes * contact.normal,
        )
    }

    /// A contact given in this frame, in the object's (the cloud's) frame.
    pub fn to_world(&self, contact: &Contact) -> Contact {
        Contact::new(
            self.center + self.axes.transpose() * contact.position.coords * self.scale,
            self.axes.transpose() * contact.normal,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_contact_goes_to_the_frame_and_back() {
        let axes = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let frame = ShapeFrame::new([1.0, 2.0, 3.0], axes, 8.0);
        let c = Contact::new(Point::new(1.5, 2.0, 5.0), Vector::new(0.0, 0.6, 0.8));
        let local = frame.to_local(&c);
        // (0.5, 0, 2) in the cloud frame: z-axis first, scale 2.
        assert!((local.position - Point::new(1.0, 0.25, 0.0)).norm() < 1e-12);
        let back = frame.to_world(&local);
        assert!((back.position - c.position).norm() < 1e-12);
        assert!((back.normal - c.normal).norm() < 1e-12);
    }

    #[test]
    fn tied_moments_add_the_swapped_readings() {
        let frame = ShapeFrame::new(
            [0.0; 3],
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            1.0,
        );
        assert_eq!(frame.readings([1.0, 2.0, 4.0]).len(), 4);
        assert_eq!(frame.readings([1.0, 1.1, 4.0]).len(), 8);
        assert_eq!(frame.readings([1.0, 1.0, 1.0]).len(), 24);
        for f in frame.readings([1.0, 1.0, 1.0]) {
            assert!((f.axes.determinant() - 1.0).abs() < 1e-12);
        }
        assert_eq!(frame.readings([1.0, 2.0, 4.0])[0], frame);
    }

    #[test]
    fn every_sign_choice_keeps_the_frame_right_handed() {
        let frame = ShapeFrame::new(
            [0.0; 3],
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            1.0,
        );
        for signs in AXIS_SIGNS {
            assert!((frame.with_signs(signs).axes.determinant() - 1.0).abs() < 1e-12);
        }
    }
}
