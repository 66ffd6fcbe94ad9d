//! The nearest-descriptor index: a kiddo kd-tree over the entries' descriptors (Euclidean, as
//! [`crate::descriptor::distance`] measures), with the entries lookups need.
//!
//! Lookups share a read lock for the query itself (well under a millisecond at 100,000
//! entries, see the `experience` bench); the store's writer takes the write lock only to add
//! or remove the points of a batch that has already committed (microseconds), never while it
//! talks to the database. A lookup thus waits at most for one batch's in-memory update, and
//! sees either all of a committed batch or none of it. Candidates are `Arc`s: adapting them
//! needs no lock.
//!
//! *Key.* A kd-tree prunes poorly in 49 dimensions (with 100,000 points only a dozen levels
//! split, one coordinate each), so the tree is over a key of [`KEY`] coordinates of the
//! descriptor: the first 17 invariants (orders 0 to 6, and F₇₁) but F₁₁ (which the
//! centring makes 0), the low orders where the shape's energy is (8 coordinates prune too
//! little, measured: 1.8 ms against 0.85 ms for 16 at 100,000 entries). Distance in the key
//! is a lower bound of the full distance, so the entries within a radius in the key include
//! every entry within it in full. A lookup first takes the k nearest in the key: their full
//! distances bound the k-th nearest full distance, so the radius shrinks to that bound (or
//! the threshold); then every entry within the radius in the key is measured in full. The
//! lookup is exact.
//!
//! kiddo cannot split a bucket whose points all share one coordinate (33 equal keys): such an
//! entry is kept in a short overflow list that every lookup scans.

use std::collections::HashMap;
use std::num::NonZero;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Arc, RwLock};

use kiddo::leaf_strategies::VecOfArrays;
use kiddo::{Eytzinger, SquaredEuclidean};

use super::{DESCRIPTOR_LEN, Experience, Reliability, StoredExperience};
use crate::geometry::Real;

/// The descriptor coordinates the tree is over: F₀₀ and F₂₀ … F₇₁ (indices in the (n, l)
/// order of [`crate::descriptor::invariant_indices`]).
pub const KEY: [usize; 16] = [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16];

type Key = [Real; KEY.len()];
type Tree = kiddo::KdTree<Real, u64, Eytzinger, VecOfArrays<Real, u64, 16, 32>, 16, 32>;

/// An entry as lookups see it: its content and its current outcome counts.
#[derive(Debug)]
pub struct Indexed {
    pub id: i64,
    pub experience: Experience,
    successes: AtomicU32,
    failures: AtomicU32,
    failure_reporters: AtomicU32,
}

impl Indexed {
    fn new(stored: StoredExperience) -> Self {
        Self {
            id: stored.id,
            successes: AtomicU32::new(stored.successes),
            failures: AtomicU32::new(stored.failures),
            failure_reporters: AtomicU32::new(stored.failure_reporters),
            experience: stored.experience,
        }
    }

    fn set(&self, counts: Reliability) {
        self.successes.store(counts.successes, Ordering::Relaxed);
        self.failures.store(counts.failures, Ordering::Relaxed);
        self.failure_reporters
            .store(counts.failure_reporters, Ordering::Relaxed);
    }

    pub fn reliability(&self) -> Reliability {
        Reliability::with_reporters(
            self.successes.load(Ordering::Relaxed),
            self.failures.load(Ordering::Relaxed),
            self.failure_reporters.load(Ordering::Relaxed),
        )
    }
}

/// A lookup's result: an entry and its descriptor distance.
#[derive(Debug, Clone)]
pub struct Candidate {
    pub entry: Arc<Indexed>,
    pub distance: Real,
}

/// The tree and the entries, under the index's lock.
#[derive(Default)]
struct Inner {
    tree: Tree,
    overflow: Vec<(u64, Key)>,
    entries: HashMap<i64, Arc<Indexed>>,
}

fn key(descriptor: &[Real]) -> Option<Key> {
    (descriptor.len() == DESCRIPTOR_LEN).then(|| KEY.map(|i| descriptor[i]))
}

fn squared_distance(a: &[Real], b: &[Real]) -> Real {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

impl Inner {
    fn nearest(&self, descriptor: &[Real], k: usize, max_distance: Real) -> Vec<Candidate> {
        let (Some(query), Some(k_nonzero)) = (key(descriptor), NonZero::new(k)) else {
            return Vec::new();
        };
        let full = |item: u64| {
            let entry = self.entries.get(&(item as i64))?;
            Some((
                squared_distance(&entry.experience.descriptor, descriptor),
                entry,
            ))
        };
        // Probe: the k nearest in the key bound the k-th nearest full distance from above.
        let mut radius = max_distance * max_distance;
        let probe = self
            .tree
            .query(&query)
            .nearest_n::<SquaredEuclidean<Real>>(k_nonzero)
            .execute();
        if probe.len() == k {
            let bound = probe
                .iter()
                .filter_map(|n| full(n.item).map(|(d, _)| d))
                .fold(0.0, Real::max);
            radius = radius.min(bound);
        }
        // Every entry within that bound in full lies within it in the key.
        let in_key = self
            .tree
            .query(&query)
            .within::<SquaredEuclidean<Real>>(radius)
            .unsorted()
            .execute()
            .into_iter()
            .map(|n| n.item)
            .chain(
                self.overflow
                    .iter()
                    .filter(|(_, p)| squared_distance(p, &query) <= radius)
                    .map(|(item, _)| *item),
            );
        let mut found: Vec<(Real, &Arc<Indexed>)> = in_key
            .filter_map(full)
            .filter(|(d, _)| *d <= radius)
            .collect();
        found.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.id.cmp(&b.1.id)));
        found.truncate(k);
        found
            .into_iter()
            .map(|(d, entry)| Candidate {
                entry: entry.clone(),
                distance: d.sqrt(),
            })
            .collect()
    }

    fn insert(&mut self, stored: StoredExperience) {
        let Some(p) = key(&stored.experience.descriptor) else {
            return;
        };
        if self.entries.contains_key(&stored.id) {
            return;
        }
        let item = stored.id as u64;
        if self.tree.add(&p, item).is_err() {
            self.overflow.push((item, p));
        }
        self.entries
            .insert(stored.id, Arc::new(Indexed::new(stored)));
    }

    fn remove(&mut self, id: i64) {
        let Some(entry) = self.entries.remove(&id) else {
            return;
        };
        let item = id as u64;
        if let Some(i) = self.overflow.iter().position(|(it, _)| *it == item) {
            self.overflow.swap_remove(i);
        } else if let Some(p) = key(&entry.experience.descriptor) {
            self.tree.remove(&p, item);
        }
    }
}

/// A change the store applies after its transaction committed.
#[derive(Debug, Clone)]
pub enum Change {
    Insert(Box<StoredExperience>),
    Remove(i64),
    /// The entry's counts as they are now.
    Outcome {
        id: i64,
        reliability: Reliability,
    },
    /// The entry as the database holds it now: inserted when absent, its outcome counts set
    /// when present (what a replica reads from the shared table's change log).
    Current(Box<StoredExperience>),
}

/// The index the service shares between requests.
#[derive(Default)]
pub struct ExperienceIndex {
    inner: RwLock<Inner>,
}

impl std::fmt::Debug for ExperienceIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExperienceIndex")
            .field("entries", &self.len())
            .finish()
    }
}

impl ExperienceIndex {
    /// The index of `entries` (the whole table, at start).
    pub fn new(entries: impl IntoIterator<Item = StoredExperience>) -> Self {
        let mut inner = Inner::default();
        for e in entries {
            inner.insert(e);
        }
        Self {
            inner: RwLock::new(inner),
        }
    }

    fn read(&self) -> std::sync::RwLockReadGuard<'_, Inner> {
        self.inner
            .read()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// Entries indexed.
    pub fn len(&self) -> usize {
        self.read().entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Entry `id`, when indexed.
    pub fn get(&self, id: i64) -> Option<Arc<Indexed>> {
        self.read().entries.get(&id).cloned()
    }

    /// Up to `k` entries whose descriptors lie within `max_distance` of `descriptor`, nearest
    /// first (ties by id). Empty for a descriptor of the wrong length.
    pub fn nearest(&self, descriptor: &[Real], k: usize, max_distance: Real) -> Vec<Candidate> {
        self.read().nearest(descriptor, k, max_distance)
    }

    /// Applies committed changes (the store alone calls this).
    pub(crate) fn apply(&self, changes: Vec<Change>) {
        let mut inner = self
            .inner
            .write()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        for change in changes {
            match change {
                Change::Outcome { id, reliability } => {
                    if let Some(e) = inner.entries.get(&id) {
                        e.set(reliability);
                    }
                }
                Change::Insert(stored) => inner.insert(*stored),
                Change::Remove(id) => inner.remove(id),
                Change::Current(stored) => match inner.entries.get(&stored.id) {
                    Some(e) => e.set(Reliability::with_reporters(
                        stored.successes,
                        stored.failures,
                        stored.failure_reporters,
                    )),
                    None => inner.insert(*stored),
                },
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::grasp::Contact;
    use crate::planner::Case;

    fn stored(id: i64, descriptor: Vec<Real>) -> StoredExperience {
        let c = Contact::new(
            crate::geometry::Point::origin(),
            crate::geometry::Vector::x(),
        );
        StoredExperience {
            id,
            content_hash: String::new(),
            robot_id: None,
            created_at: String::new(),
            successes: 0,
            failures: 0,
            failure_reporters: 0,
            experience: Experience {
                descriptor,
                volume: 1.0,
                center_of_mass: [0.0; 3],
                principal_axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
                contacts: [c; 3],
                quality: 0.1,
                mu: 1.0,
                planned_as: Case::UnknownSimple,
                gripper: "barrett_bh8".into(),
            },
        }
    }

    #[test]
    fn lookups_equal_a_scan_and_equal_descriptors_do_not_break_the_tree() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut all: Vec<(i64, Vec<Real>)> = (1..=3000)
            .map(|id| {
                (
                    id,
                    (0..DESCRIPTOR_LEN)
                        .map(|_| rng.random::<Real>() * 0.05)
                        .collect(),
                )
            })
            .collect();
        // 40 copies of one descriptor: more than a bucket holds.
        let first = all[0].1.clone();
        all.extend((3001..=3040).map(|id| (id, first.clone())));
        let index = ExperienceIndex::new(all.iter().map(|(id, d)| stored(*id, d.clone())));
        assert_eq!(index.len(), all.len());
        index.apply(vec![Change::Remove(5), Change::Remove(3002)]);
        all.retain(|(id, _)| *id != 5 && *id != 3002);
        for q in 0..50 {
            let query = match q {
                0 => all[0].1.clone(),
                _ => (0..DESCRIPTOR_LEN)
                    .map(|_| rng.random::<Real>() * 0.05)
                    .collect(),
            };
            let radius = 0.11;
            let mut scan: Vec<(Real, i64)> = all
                .iter()
                .map(|(id, d)| (squared_distance(d, &query).sqrt(), *id))
                .filter(|(d, _)| *d <= radius)
                .collect();
            scan.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            scan.truncate(7);
            let found: Vec<(Real, i64)> = index
                .nearest(&query, 7, radius)
                .iter()
                .map(|c| (c.distance, c.entry.id))
                .collect();
            assert_eq!(found, scan, "query {q}");
        }
    }
}
