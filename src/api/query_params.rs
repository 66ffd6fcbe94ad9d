//! The query parameters of the planning routes, parsed into validated requests; a parameter
//! that is unknown, repeated or out of range is a 422 that names it.

use std::collections::BTreeMap;
use std::str::FromStr;

use axum::extract::Query;
use axum::http::Uri;
use axum::http::request::Parts;

use super::{ApiError, PlanningQuery};
use crate::geometry::{Plane, Point};
use crate::grasp::{ContactModel, HandKind, MAX_CANDIDATES, StopRule};
use crate::service::{
    AnalyzeRequest, ExperiencePage, GraspRequest, Include, MAX_AUDIT_PAGE, MAX_PAGE, SceneQuery,
};
use crate::trust::Principal;

/// The parameters of a query by name, each at most once, each one the route knows.
struct Params(BTreeMap<String, String>);

impl Params {
    fn parse(uri: &Uri, known: &[&str]) -> Result<Self, ApiError> {
        let Query(pairs) = Query::<Vec<(String, String)>>::try_from_uri(uri)
            .map_err(|e| ApiError::parameter("query", format!("malformed query string: {e}")))?;
        let mut params = BTreeMap::new();
        for (name, value) in pairs {
            if !known.contains(&name.as_str()) {
                return Err(ApiError::parameter(
                    name,
                    format!("unknown parameter; this route takes {}", known.join(", ")),
                ));
            }
            if params.contains_key(&name) {
                return Err(ApiError::parameter(name, "given more than once"));
            }
            params.insert(name, value);
        }
        Ok(Self(params))
    }

    /// The parameter parsed as `T`, when given.
    fn parsed<T: FromStr>(&self, name: &str, expected: &str) -> Result<Option<T>, ApiError> {
        self.0
            .get(name)
            .map(|v| {
                v.trim().parse::<T>().map_err(|_| {
                    ApiError::parameter(name, format!("expected {expected}, got '{v}'"))
                })
            })
            .transpose()
    }

    /// A number that must pass `valid`.
    fn number(
        &self,
        name: &str,
        default: f64,
        valid: fn(f64) -> bool,
        expected: &str,
    ) -> Result<f64, ApiError> {
        match self.parsed::<f64>(name, expected)? {
            None => Ok(default),
            Some(x) if valid(x) => Ok(x),
            Some(_) => Err(ApiError::parameter(
                name,
                format!("expected {expected}, got '{}'", self.0[name]),
            )),
        }
    }

    /// An integer from 1 to `max`.
    fn count(&self, name: &str, default: usize, max: usize) -> Result<usize, ApiError> {
        let expected = format!("an integer from 1 to {max}");
        match self.parsed::<usize>(name, &expected)?.unwrap_or(default) {
            n if (1..=max).contains(&n) => Ok(n),
            n => Err(ApiError::parameter(
                name,
                format!("expected {expected}, got {n}"),
            )),
        }
    }

    /// One of the `named` values, by its name; `default` when not given.
    fn choice<T: Copy>(&self, name: &str, default: T, named: &[(&str, T)]) -> Result<T, ApiError> {
        let Some(given) = self.0.get(name) else {
            return Ok(default);
        };
        if let Some(&(_, value)) = named.iter().find(|(n, _)| n == given) {
            return Ok(value);
        }
        let names: Vec<&str> = named.iter().map(|(n, _)| *n).collect();
        let expected = match names.split_last() {
            Some((last, [])) => last.to_string(),
            Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            None => String::new(),
        };
        Err(ApiError::parameter(
            name,
            format!("expected {expected}, got '{given}'"),
        ))
    }

    fn boolean(&self, name: &str, default: bool) -> Result<bool, ApiError> {
        match self.0.get(name).map(|v| v.trim().to_ascii_lowercase()) {
            None => Ok(default),
            Some(v) if v == "true" || v == "1" => Ok(true),
            Some(v) if v == "false" || v == "0" => Ok(false),
            Some(_) => Err(ApiError::parameter(
                name,
                format!("expected true or false, got '{}'", self.0[name]),
            )),
        }
    }

    /// `count` finite numbers separated by commas, when given.
    fn numbers<const N: usize>(
        &self,
        name: &str,
        what: &str,
    ) -> Result<Option<[f64; N]>, ApiError> {
        let Some(text) = self.0.get(name) else {
            return Ok(None);
        };
        let values: Option<Vec<f64>> = text
            .split(',')
            .map(|v| v.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        values
            .and_then(|v| <[f64; N]>::try_from(v).ok())
            .map(Some)
            .ok_or_else(|| {
                ApiError::parameter(
                    name,
                    format!(
                        "expected {N} finite numbers separated by commas ({what}), got '{text}'"
                    ),
                )
            })
    }

    /// `viewpoint=x,y,z`, `plane=a,b,c,d` (a nonzero normal toward the object) and
    /// `target=x,y,z`.
    fn scene(&self) -> Result<SceneQuery, ApiError> {
        let plane = match self.numbers::<4>("plane", "a,b,c,d")? {
            Some(coefficients) => {
                Some(Plane::from_coefficients(coefficients).ok_or_else(|| {
                    ApiError::parameter("plane", "the normal (a, b, c) of a,b,c,d is zero")
                })?)
            }
            None => None,
        };
        Ok(SceneQuery {
            viewpoint: self.numbers::<3>("viewpoint", "x,y,z")?.map(Point::from),
            plane,
            target: self.numbers::<3>("target", "x,y,z")?.map(Point::from),
        })
    }

    /// `include=mesh,parts,descriptor` (any subset, any order), and `moveit` and
    /// `hand_solids` where the route answers with grasps.
    fn include(&self, grasps: bool) -> Result<Include, ApiError> {
        let mut flags = Include::default();
        let Some(list) = self.0.get("include") else {
            return Ok(flags);
        };
        for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            match item {
                "mesh" => flags.mesh = true,
                "parts" => flags.parts = true,
                "descriptor" => flags.descriptor = true,
                "moveit" if grasps => flags.moveit = true,
                "hand_solids" if grasps => flags.hand_solids = true,
                other => {
                    let items = match grasps {
                        true => "mesh, parts, descriptor, moveit, hand_solids",
                        false => "mesh, parts, descriptor",
                    };
                    return Err(ApiError::parameter(
                        "include",
                        format!("unknown item '{other}'; expected a comma list of {items}"),
                    ));
                }
            }
        }
        Ok(flags)
    }
}

/// The validated query of `POST /v1/analyze`.
#[derive(Debug, Clone)]
pub struct AnalyzeQuery(pub AnalyzeRequest);

impl PlanningQuery for AnalyzeQuery {
    fn from_parts(parts: &Parts) -> Result<Self, ApiError> {
        let params = Params::parse(
            &parts.uri,
            &["seed", "include", "viewpoint", "plane", "target"],
        )?;
        Ok(Self(AnalyzeRequest {
            seed: params
                .parsed("seed", "an integer from 0 to 2^64-1")?
                .unwrap_or(0),
            include: params.include(false)?,
            scene: params.scene()?,
        }))
    }
}

/// Most samples one request may ask for: 250× the paper's N, a few seconds of search at
/// about 25 µs a scored triplet (the deadline bounds it either way).
pub const MAX_SAMPLES: usize = 100_000;

/// The validated query of `POST /v1/grasp`.
#[derive(Debug, Clone)]
pub struct GraspQuery(pub GraspRequest);

impl PlanningQuery for GraspQuery {
    fn from_parts(parts: &Parts) -> Result<Self, ApiError> {
        let params = Params::parse(
            &parts.uri,
            &[
                "hand",
                "mu",
                "samples",
                "threshold",
                "stop",
                "seed",
                "learn",
                "include",
                "gripper",
                "contact",
                "candidates",
                "frame_id",
                "viewpoint",
                "plane",
                "target",
            ],
        )?;
        let defaults = GraspRequest::default();
        let hand = params.choice(
            "hand",
            defaults.hand,
            &[
                ("barrett", Some(HandKind::Barrett)),
                ("parallel", Some(HandKind::Parallel)),
                ("none", Some(HandKind::None)),
            ],
        )?;
        let contact = params.choice(
            "contact",
            defaults.contact,
            &[("point", ContactModel::Point), ("soft", ContactModel::Soft)],
        )?;
        let stop = params.choice(
            "stop",
            defaults.stop,
            &[
                ("samples", StopRule::Samples),
                ("threshold", StopRule::Threshold),
            ],
        )?;
        let gripper = match params.0.get("gripper") {
            Some(name) if name.trim().is_empty() => {
                return Err(ApiError::parameter("gripper", "expected a gripper name"));
            }
            name => name.map(|n| n.trim().to_string()),
        };
        let frame_id = match params.0.get("frame_id") {
            None => defaults.frame_id.clone(),
            Some(f) if (1..=256).contains(&f.len()) && f.bytes().all(|b| b.is_ascii_graphic()) => {
                f.clone()
            }
            Some(_) => {
                return Err(ApiError::parameter(
                    "frame_id",
                    "expected 1 to 256 visible ASCII characters",
                ));
            }
        };
        let samples = params.count("samples", defaults.samples, MAX_SAMPLES)?;
        Ok(Self(GraspRequest {
            hand,
            gripper,
            contact,
            candidates: params.count("candidates", defaults.candidates, MAX_CANDIDATES)?,
            frame_id,
            mu: params.number(
                "mu",
                defaults.mu,
                |x| x.is_finite() && x >= 0.0,
                "a finite number >= 0",
            )?,
            samples,
            threshold: params.number(
                "threshold",
                defaults.threshold,
                |x| x >= 0.0,
                "a number >= 0 (inf never stops early)",
            )?,
            stop,
            seed: params
                .parsed("seed", "an integer from 0 to 2^64-1")?
                .unwrap_or(defaults.seed),
            learn: params.boolean("learn", defaults.learn)?,
            robot_id: stamped_robot_id(parts)?,
            include: params.include(true)?,
            scene: params.scene()?,
        }))
    }
}

/// The robot id to stamp on what the request stores: the authenticated caller's (its key's
/// robot, or its checked `X-Robot-Id`), else the header's.
fn stamped_robot_id(parts: &Parts) -> Result<Option<String>, ApiError> {
    match parts.extensions.get::<Principal>() {
        Some(caller) => Ok(caller.robot_id.clone()),
        None => robot_id(parts),
    }
}

/// The `X-Robot-Id` header: 1 to 128 visible ASCII characters, when given.
pub fn robot_id(parts: &Parts) -> Result<Option<String>, ApiError> {
    let Some(value) = parts.headers.get("x-robot-id") else {
        return Ok(None);
    };
    let text = value.to_str().unwrap_or("").trim();
    let valid = (1..=128).contains(&text.len()) && text.bytes().all(|b| b.is_ascii_graphic());
    match valid {
        true => Ok(Some(text.to_string())),
        false => Err(ApiError::parameter(
            "X-Robot-Id",
            "expected 1 to 128 visible ASCII characters",
        )),
    }
}

/// The validated query of `GET /v1/experiences`.
pub fn experience_page(uri: &Uri) -> Result<ExperiencePage, ApiError> {
    let params = Params::parse(uri, &["limit", "after", "robot_id"])?;
    let defaults = ExperiencePage::default();
    Ok(ExperiencePage {
        limit: params.count("limit", defaults.limit, MAX_PAGE)?,
        after: params.parsed("after", "an entry id (integer)")?,
        robot_id: params.0.get("robot_id").cloned(),
    })
}

/// The validated query of `GET /v1/audit`: `limit` (1..=1000, default 100) and `after`.
pub fn audit_page(uri: &Uri) -> Result<(Option<i64>, usize), ApiError> {
    let params = Params::parse(uri, &["limit", "after"])?;
    let after = params.parsed::<i64>("after", "an event id (integer >= 0)")?;
    if after.is_some_and(|a| a < 0) {
        return Err(ApiError::parameter(
            "after",
            "expected an event id (integer >= 0)",
        ));
    }
    Ok((after, params.count("limit", 100, MAX_AUDIT_PAGE)?))
}

/// Whether a `POST /v1/grasp` query asks to store what is planned (`learn`, default true);
/// a value that is not a boolean counts as storing (the handler refuses it with a 422).
pub fn grasp_learns(uri: &Uri) -> bool {
    let Ok(Query(pairs)) = Query::<Vec<(String, String)>>::try_from_uri(uri) else {
        return true;
    };
    !pairs.iter().any(|(name, value)| {
        let value = value.trim().to_ascii_lowercase();
        name == "learn" && (value == "false" || value == "0")
    })
}
