//! `--tls-cert FILE --tls-key FILE`: the server speaks HTTPS (rustls) with this certificate
//! chain and private key, both PEM.

use std::path::PathBuf;

use axum_server::tls_rustls::RustlsConfig;

/// The certificate chain and key files of an HTTPS listener.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TlsFiles {
    /// PEM certificate chain, the server's certificate first.
    pub cert: PathBuf,
    /// PEM private key (PKCS#8, PKCS#1 or SEC1).
    pub key: PathBuf,
}

impl TlsFiles {
    /// Reads and checks both files (a key that does not match the certificate is refused
    /// here, at start, not at the first handshake).
    pub async fn load(&self) -> Result<RustlsConfig, std::io::Error> {
        RustlsConfig::from_pem_file(&self.cert, &self.key).await
    }
}
