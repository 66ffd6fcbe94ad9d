//! Who a request speaks for, once authenticated.

use super::{Scope, Scopes};

/// The validated caller a handler is given.
#[derive(Debug, Clone, PartialEq)]
pub struct Principal {
    /// The key; `None` when auth is off.
    pub key_id: Option<i64>,
    pub scopes: Scopes,
    /// The robot the key is bound to, when it is.
    pub bound_robot: Option<String>,
    /// The robot id stamped on what the request stores: the key's robot, or else the
    /// request's `X-Robot-Id`.
    pub robot_id: Option<String>,
}

/// Whose failure report it is, for the rule that passes an entry over (docs/method.md,
/// "Trust").
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Reporter {
    /// `robot:ID` for a key bound to a robot, `key:ID` for an unbound key, `open` (or
    /// `open:ROBOT`) with auth off.
    pub identity: String,
    /// An admin's (or, with auth off, anyone's) failure alone passes an entry over.
    pub admin: bool,
}

impl Principal {
    /// The caller when auth is off: every scope, the robot it says it is.
    pub fn open(robot_id: Option<String>) -> Self {
        Self {
            key_id: None,
            scopes: Scopes::all(),
            bound_robot: None,
            robot_id,
        }
    }

    pub fn reporter(&self) -> Reporter {
        let identity = match (&self.bound_robot, self.key_id, &self.robot_id) {
            (Some(robot), _, _) => format!("robot:{robot}"),
            (None, Some(key), _) => format!("key:{key}"),
            (None, None, Some(robot)) => format!("open:{robot}"),
            (None, None, None) => "open".to_string(),
        };
        Reporter {
            identity,
            admin: self.key_id.is_none() || self.scopes.contains(Scope::Admin),
        }
    }
}
