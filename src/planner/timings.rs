//! Wall-clock time per pipeline stage, reported as `timings_ms`.

use std::time::Instant;

use serde::ser::{Serialize, SerializeMap, Serializer};

/// Milliseconds per stage in the order they ran, serialised as a JSON object with `total`,
/// their sum. Stages that run side by side (the widened hull beside the mesh) each count
/// their own time, so `total` is the work done, which can exceed the wall-clock time.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Timings {
    stages: Vec<(&'static str, f64)>,
}

impl Timings {
    /// Runs `stage`, adding its time under `name` (added to an earlier entry of that name),
    /// within a tracing span of that name.
    pub fn time<T>(&mut self, name: &'static str, stage: impl FnOnce() -> T) -> T {
        let _span = tracing::debug_span!("stage", name).entered();
        let started = Instant::now();
        let result = stage();
        self.add(name, started.elapsed().as_secs_f64() * 1e3);
        result
    }

    /// Adds `ms` under `name` (to an earlier entry of that name).
    fn add(&mut self, name: &'static str, ms: f64) {
        match self.stages.iter_mut().find(|(n, _)| *n == name) {
            Some((_, total)) => *total += ms,
            None => self.stages.push((name, ms)),
        }
    }

    /// The stages and their milliseconds.
    pub fn stages(&self) -> &[(&'static str, f64)] {
        &self.stages
    }

    /// The sum over all stages, ms.
    pub fn total(&self) -> f64 {
        self.stages.iter().map(|(_, ms)| ms).sum()
    }

    /// Appends the stages of `other`.
    pub fn extend(&mut self, other: &Timings) {
        for &(name, ms) in &other.stages {
            self.add(name, ms);
        }
    }
}

impl Serialize for Timings {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.stages.len() + 1))?;
        for (name, ms) in &self.stages {
            map.serialize_entry(name, ms)?;
        }
        map.serialize_entry("total", &self.total())?;
        map.end()
    }
}
