//! What a key may do: the five scopes and a set of them.

use std::fmt;

/// One permission (docs/method.md, "Trust": the scopes table).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Scope {
    /// `POST /v1/analyze`, `POST /v1/grasp?learn=false`.
    Plan,
    /// `POST /v1/grasp` storing what it planned.
    Learn,
    /// `POST /v1/experiences/{id}/outcome`.
    Report,
    /// Listing, reading and exporting entries; `/metrics`.
    Read,
    /// Deleting and importing entries, `GET /v1/audit`; grants every other scope too.
    Admin,
}

impl Scope {
    pub const ALL: [Scope; 5] = [
        Self::Plan,
        Self::Learn,
        Self::Report,
        Self::Read,
        Self::Admin,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Self::Plan => "plan",
            Self::Learn => "learn",
            Self::Report => "report",
            Self::Read => "read",
            Self::Admin => "admin",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }
}

impl fmt::Display for Scope {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A scope name that is not one of the five.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown scope '{0}': expected a comma list of plan, learn, report, read, admin")]
pub struct UnknownScope(pub String);

/// A set of scopes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Scopes(u8);

impl Scopes {
    /// Every scope (the caller when auth is off).
    pub fn all() -> Self {
        Self(Scope::ALL.iter().fold(0, |bits, s| bits | s.bit()))
    }

    /// Parses a comma list (`plan,read`); empty items are refused, repeats are harmless.
    pub fn parse(list: &str) -> Result<Self, UnknownScope> {
        list.split(',')
            .map(str::trim)
            .try_fold(Self(0), |set, name| {
                Scope::from_name(name)
                    .map(|s| Self(set.0 | s.bit()))
                    .ok_or_else(|| UnknownScope(name.to_string()))
            })
    }

    /// Whether the set holds `scope` itself.
    pub fn contains(self, scope: Scope) -> bool {
        self.0 & scope.bit() != 0
    }

    /// Whether a caller with this set may do what `scope` permits (admin may do everything).
    pub fn allow(self, scope: Scope) -> bool {
        self.contains(scope) || self.contains(Scope::Admin)
    }

    pub fn iter(self) -> impl Iterator<Item = Scope> {
        Scope::ALL.into_iter().filter(move |&s| self.contains(s))
    }

    pub fn names(self) -> Vec<&'static str> {
        self.iter().map(Scope::name).collect()
    }

    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
}

impl fmt::Display for Scopes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.names().join(","))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_comma_list_parses_and_prints_in_canonical_order() {
        let scopes = Scopes::parse("read, plan,read").unwrap();
        assert_eq!(scopes.to_string(), "plan,read");
        assert!(scopes.allow(Scope::Plan) && !scopes.allow(Scope::Learn));
    }

    #[test]
    fn unknown_and_empty_scope_names_are_refused() {
        assert_eq!(
            Scopes::parse("plan,write").unwrap_err(),
            UnknownScope("write".into())
        );
        assert!(Scopes::parse("").is_err());
        assert!(Scopes::parse("plan,,read").is_err());
    }

    #[test]
    fn admin_allows_every_scope() {
        let admin = Scopes::parse("admin").unwrap();
        assert!(Scope::ALL.into_iter().all(|s| admin.allow(s)));
    }
}
