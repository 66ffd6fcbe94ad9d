//! Use case of `POST /v1/analyze`: a cloud's bytes in, the object's analysis out; nothing
//! stored.

use crate::descriptor::DescriptorOptions;
use crate::io::CloudFormat;
use crate::planner::{Analysis, AnalyzeOptions, Cancel, analyze};

use super::{Admission, Include, Service, ServiceError, read_body};

/// What `POST /v1/analyze` asks for, validated.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AnalyzeRequest {
    /// Seed of the random choices (reduction of clouds over 10,000 points…). Default 0.
    pub seed: u64,
    /// What the answer adds.
    pub include: Include,
}

impl Service {
    /// Parses `body` as a cloud in `format` and analyses it, both on a worker of the pool
    /// (`admission`, taken before the body was read) within the request's deadline.
    pub async fn analyze_object(
        &self,
        admission: Admission,
        body: bytes::Bytes,
        format: CloudFormat,
        request: &AnalyzeRequest,
    ) -> Result<Analysis, ServiceError> {
        let options = AnalyzeOptions {
            seed: request.seed,
            descriptor: request.include.descriptor.then(DescriptorOptions::default),
            ..AnalyzeOptions::default()
        };
        let job = move |cancel: &Cancel| -> Result<Analysis, ServiceError> {
            let cloud = read_body(body, format)?;
            Ok(analyze(&cloud, &options, cancel)?)
        };
        let analysis = admission.run(job).await??;
        for (stage, ms) in analysis.timings.stages() {
            self.metrics.record_stage(stage, *ms);
        }
        Ok(analysis)
    }
}
