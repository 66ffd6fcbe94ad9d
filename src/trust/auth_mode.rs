//! `--auth on|off|auto`.

use std::net::SocketAddr;

use serde::Deserialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum AuthMode {
    On,
    Off,
    /// On unless the server listens on a loopback address only.
    #[default]
    Auto,
}

impl AuthMode {
    /// Whether requests must carry a key when the server listens on `listen`.
    pub fn required(self, listen: SocketAddr) -> bool {
        match self {
            Self::On => true,
            Self::Off => false,
            Self::Auto => !listen.ip().is_loopback(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_is_on_off_loopback_only() {
        let at = |s: &str| s.parse::<SocketAddr>().unwrap();
        assert!(!AuthMode::Auto.required(at("127.0.0.1:8080")));
        assert!(!AuthMode::Auto.required(at("[::1]:8080")));
        assert!(AuthMode::Auto.required(at("0.0.0.0:8080")));
        assert!(AuthMode::Auto.required(at("192.168.1.4:8080")));
        assert!(AuthMode::On.required(at("127.0.0.1:8080")));
    }
}
