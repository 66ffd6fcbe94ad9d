//! `graspd healthcheck`: `GET /healthz` on a running server, exit 0 on a 200. Lets the Docker
//! image check itself without curl.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::Duration;

use clap::Args;

/// Flags of `graspd healthcheck`.
#[derive(Debug, Args)]
pub struct HealthcheckArgs {
    /// Address of the server
    #[arg(long, env = "GRASPD_LISTEN", default_value = "127.0.0.1:8080")]
    listen: SocketAddr,
    /// Give up after this many milliseconds
    #[arg(long, default_value_t = 2000)]
    timeout_ms: u64,
}

/// One HTTP/1.0 request over a plain socket: no client library in the binary for this.
pub fn run(args: HealthcheckArgs) -> Result<(), String> {
    let timeout = Duration::from_millis(args.timeout_ms);
    let mut address = args.listen;
    if address.ip().is_unspecified() {
        // A server on 0.0.0.0 (the container) answers on loopback.
        address.set_ip(std::net::Ipv4Addr::LOCALHOST.into());
    }
    let fail = |e: std::io::Error| format!("healthcheck of {address}: {e}");
    let mut stream = TcpStream::connect_timeout(&address, timeout).map_err(fail)?;
    stream.set_read_timeout(Some(timeout)).map_err(fail)?;
    stream.set_write_timeout(Some(timeout)).map_err(fail)?;
    write!(stream, "GET /healthz HTTP/1.0\r\nHost: {address}\r\n\r\n").map_err(fail)?;
    let mut response = String::new();
    stream.read_to_string(&mut response).map_err(fail)?;
    let status = response.lines().next().unwrap_or("");
    if status.split_whitespace().nth(1) == Some("200") {
        Ok(())
    } else {
        Err(format!("healthcheck of {address}: answered '{status}'"))
    }
}
