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
//! kiddo cannot split a bucket whose points all share one coordinate (33 equal descriptors):
//! such an entry is kept in a short overflow list that every lookup scans.

use std::collections::HashMap;
use std::num::NonZero;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Arc, RwLock};

use kiddo::leaf_strategies::VecOfArrays;
use kiddo::{Eytzinger, SquaredEuclidean};

use super::{DESCRIPTOR_LEN, Experience, Reliability, StoredExperience};
use crate::geometry::Real;

type Point = [Real; DESCRIPTOR_LEN];
type Tree = kiddo::KdTree<
    Real,
    u64,
    Eytzinger,
    VecOfArrays<Real, u64, DESCRIPTOR_LEN, 32>,
    DESCRIPTOR_LEN,
    32,
>;

/// An entry as lookups see it: its content and its current outcome counts.
#[derive(Debug)]
pub struct Indexed {
    pub id: i64,
    pub experience: Experience,
    successes: AtomicU32,
    failures: AtomicU32,
}

impl Indexed {
    fn new(stored: StoredExperience) -> Self {
        Self {
            id: stored.id,
            successes: AtomicU32::new(stored.successes),
            failures: AtomicU32::new(stored.failures),
            experience: stored.experience,
        }
    }

    pub fn reliability(&self) -> Reliability {
        Reliability::new(
            self.successes.load(Ordering::Relaxed),
            self.failures.load(Ordering::Relaxed),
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
    overflow: Vec<(u64, Point)>,
    entries: HashMap<i64, Arc<Indexed>>,
}

fn point(descriptor: &[Real]) -> Option<Point> {
    descriptor.try_into().ok()
}

impl Inner {
    fn nearest(&self, query: &Point, k: NonZero<usize>, max_distance: Real) -> Vec<Candidate> {
        let radius = max_distance * max_distance;
        let mut found: Vec<(Real, u64)> = self
            .tree
            .query(query)
            .nearest_n::<SquaredEuclidean<Real>>(k)
            .within(radius)
            .execute()
            .into_iter()
            .map(|n| (n.distance, n.item))
            .collect();
        for (item, p) in &self.overflow {
            let d: Real = p.iter().zip(query).map(|(a, b)| (a - b) * (a - b)).sum();
            if d <= radius {
                found.push((d, *item));
            }
        }
        found.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        found.truncate(k.get());
        found
            .into_iter()
            .filter_map(|(d, item)| {
                let entry = self.entries.get(&(item as i64))?.clone();
                Some(Candidate {
                    entry,
                    distance: d.sqrt(),
                })
            })
            .collect()
    }

    fn insert(&mut self, stored: StoredExperience) {
        let Some(p) = point(&stored.experience.descriptor) else {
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
        } else if let Some(p) = point(&entry.experience.descriptor) {
            self.tree.remove(&p, item);
        }
    }
}

/// A change the writer applies after its transaction committed.
#[derive(Debug, Clone)]
pub enum Change {
    Insert(StoredExperience),
    Remove(i64),
    Outcome { id: i64, success: bool },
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
        match (point(descriptor), NonZero::new(k)) {
            (Some(query), Some(k)) => self.read().nearest(&query, k, max_distance),
            _ => Vec::new(),
        }
    }

    /// Applies committed changes (the store's writer alone calls this).
    pub(crate) fn apply(&self, changes: Vec<Change>) {
        let mut inner = self
            .inner
            .write()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        for change in changes {
            match change {
                Change::Outcome { id, success } => {
                    if let Some(e) = inner.entries.get(&id) {
                        let counter = if success { &e.successes } else { &e.failures };
                        counter.fetch_add(1, Ordering::Relaxed);
                    }
                }
                Change::Insert(stored) => inner.insert(stored),
                Change::Remove(id) => inner.remove(id),
            }
        }
    }
}
