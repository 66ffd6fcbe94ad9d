//! One entry of the experience table: what it holds, its content hash, and the checks an
//! imported entry must pass.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::geometry::Real;
use crate::grasp::Contact;
use crate::gripper::BARRETT_BH8;
use crate::planner::Case;

/// Values in a descriptor: the 49 invariants of order 12 (docs/method.md, *Descriptor*).
pub const DESCRIPTOR_LEN: usize = 49;

/// What the table keeps of one planned grasp (paper VI: D(O), T(O), Q(O)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Experience {
    /// The object's 3-D Zernike descriptor, [`DESCRIPTOR_LEN`] values.
    pub descriptor: Vec<Real>,
    /// m³.
    pub volume: Real,
    /// Metres, in the frame of the cloud the grasp was planned on.
    pub center_of_mass: [Real; 3],
    /// Rows, unit and right-handed, ascending principal moment.
    pub principal_axes: [[Real; 3]; 3],
    /// The triplet (finger 0 = thumb) in the object's normalised frame: positions in units of
    /// volume^⅓ from the centre of mass along the principal axes, unit normals on the same
    /// axes.
    pub contacts: [Contact; 3],
    /// eps_L1 of the triplet on the object it was planned on.
    pub quality: Real,
    /// The friction coefficient the quality was computed with.
    pub mu: Real,
    /// How the grasp was found: `unknown_simple` or `unknown_complex`.
    pub planned_as: Case,
    /// The gripper the grasp was planned for; entries exported before grippers existed
    /// import as `barrett_bh8`.
    #[serde(default = "barrett_bh8")]
    pub gripper: String,
}

fn barrett_bh8() -> String {
    BARRETT_BH8.to_string()
}

/// An entry as stored: its content and what the table adds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StoredExperience {
    pub id: i64,
    /// SHA-256 of the content (see [`Experience::content_hash`]), lowercase hex.
    pub content_hash: String,
    /// The `X-Robot-Id` of the request that stored it.
    pub robot_id: Option<String>,
    /// RFC 3339, UTC.
    pub created_at: String,
    pub successes: u32,
    pub failures: u32,
    /// Distinct reporters of the failures, at most 2 (an admin's failure counts 2).
    #[serde(default)]
    pub failure_reporters: u32,
    #[serde(flatten)]
    pub experience: Experience,
}

/// Why an entry cannot be stored.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EntryError {
    #[error("descriptor has {found} values, expected {DESCRIPTOR_LEN}")]
    DescriptorLength { found: usize },
    #[error("{field} is not finite")]
    NotFinite { field: &'static str },
    #[error("volume must be positive, got {0}")]
    Volume(Real),
    #[error("principal_axes must be unit, orthogonal and right-handed")]
    Axes,
    #[error("contact {0} has no unit normal")]
    Normal(usize),
    #[error("quality must be >= 0 and mu >= 0")]
    Range,
    #[error("planned_as must be unknown_simple or unknown_complex")]
    PlannedAs,
    #[error("gripper must be 1 to 64 visible ASCII characters")]
    Gripper,
}

impl Experience {
    /// SHA-256 of the content, lowercase hex: every number's IEEE-754 bits (little endian)
    /// in field order, then the case name, then (for a gripper other than `barrett_bh8`, so
    /// that an entry from before grippers keeps its hash) `/` and the gripper's name. Equal
    /// content gives equal hashes on every machine,
    /// and a number printed by the export and read back by the import keeps its bits, so the
    /// same entry imported twice is recognised.
    pub fn content_hash(&self) -> String {
        let mut hasher = Sha256::new();
        let mut put = |x: Real| hasher.update(x.to_bits().to_le_bytes());
        self.descriptor.iter().for_each(|&x| put(x));
        put(self.volume);
        self.center_of_mass.iter().for_each(|&x| put(x));
        self.principal_axes.iter().flatten().for_each(|&x| put(x));
        for c in &self.contacts {
            c.position
                .iter()
                .chain(c.normal.iter())
                .for_each(|&x| put(x));
        }
        put(self.quality);
        put(self.mu);
        hasher.update(self.planned_as.name().as_bytes());
        if self.gripper != BARRETT_BH8 {
            hasher.update(b"/");
            hasher.update(self.gripper.as_bytes());
        }
        hasher
            .finalize()
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }

    /// Checks what a stored entry must satisfy (the table's writer calls it for every insert).
    pub fn validate(&self) -> Result<(), EntryError> {
        if self.descriptor.len() != DESCRIPTOR_LEN {
            return Err(EntryError::DescriptorLength {
                found: self.descriptor.len(),
            });
        }
        let finite = |field, values: &[Real]| {
            values
                .iter()
                .all(|x| x.is_finite())
                .then_some(())
                .ok_or(EntryError::NotFinite { field })
        };
        let contacts: Vec<Real> = self
            .contacts
            .iter()
            .flat_map(|c| c.position.iter().chain(c.normal.iter()).copied())
            .collect();
        finite("descriptor", &self.descriptor)?;
        finite("center_of_mass", &self.center_of_mass)?;
        finite("principal_axes", self.principal_axes.as_flattened())?;
        finite("contacts", &contacts)?;
        finite(
            "quality, mu and volume",
            &[self.quality, self.mu, self.volume],
        )?;
        if self.volume <= 0.0 {
            return Err(EntryError::Volume(self.volume));
        }
        let frame = super::ShapeFrame::new(self.center_of_mass, self.principal_axes, self.volume);
        let orthonormal = (frame.axes * frame.axes.transpose() - nalgebra::Matrix3::identity())
            .abs()
            .max()
            < 1e-6;
        if !orthonormal || frame.axes.determinant() < 0.0 {
            return Err(EntryError::Axes);
        }
        if let Some(i) = self
            .contacts
            .iter()
            .position(|c| (c.normal.norm() - 1.0).abs() > 1e-6)
        {
            return Err(EntryError::Normal(i));
        }
        if self.quality < 0.0 || self.mu < 0.0 {
            return Err(EntryError::Range);
        }
        if self.planned_as == Case::Known {
            return Err(EntryError::PlannedAs);
        }
        let visible = self.gripper.bytes().all(|b| b.is_ascii_graphic());
        if !(1..=64).contains(&self.gripper.len()) || !visible {
            return Err(EntryError::Gripper);
        }
        Ok(())
    }
}
