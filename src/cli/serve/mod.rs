//! `phong-figures serve`: a live page on a local web server.
//!
//! Every picture the page shows is made by the command line's own code: the query is turned
//! into the argv of `phong-figures render` or `compare` ([`query`]), parsed by the same clap
//! parser and drawn through the same `configure`/`plan` functions ([`figure`]), so
//! `/render.png` gives the bytes the command `/command` prints would write.
//!
//! The HTTP layer is `httparse` over `std::net` rather than a server crate: `tiny_http` 0.12
//! (the obvious small synchronous server) reads a request line of any length into memory and
//! spawns a thread per connection (its issue #56), while this server reads at most
//! [`http::MAX_HEAD`] bytes per request on a fixed pool of [`WORKERS`] threads.

mod figure;
mod http;
mod params;
mod query;
mod routes;

use std::io::Write;
use std::net::{IpAddr, SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, mpsc};

use clap::Args;
use phong_figures::Error;

/// Connections served at once; more wait in a queue of [`QUEUE`], beyond that get 503.
pub const WORKERS: usize = 8;
/// Connections accepted but not yet served.
const QUEUE: usize = 64;

/// `phong-figures serve`.
#[derive(Args, Debug, Clone)]
pub struct ServeArgs {
    /// The TCP port (0: any free port; the address is printed) [default: 8080, or a free port
    /// when 8080 is taken]
    #[arg(long)]
    pub port: Option<u16>,
    /// The address to listen on; requests must name it (or localhost) in their Host header.
    #[arg(long, value_name = "ADDR", default_value = "127.0.0.1")]
    pub bind: IpAddr,
    /// Open the page in the default browser, if there is one.
    #[arg(long)]
    pub open: bool,
    /// The largest panel side a request may ask for, in pixels.
    #[arg(long, default_value_t = 2048)]
    pub max_size: u32,
    /// The most mesh vertices a request may ask for.
    #[arg(long, default_value_t = 102_400)]
    pub max_vertices: u32,
}

/// What every request is checked against.
#[derive(Clone, Debug)]
pub struct Limits {
    /// `--max-size`.
    pub max_size: u32,
    /// `--max-vertices`.
    pub max_vertices: u32,
    /// The `Host` header values accepted (`127.0.0.1:8080`, `localhost:8080`).
    pub hosts: Vec<String>,
}

/// The port `serve` listens on when `--port` is not given.
const DEFAULT_PORT: u16 = 8080;

/// Binds, prints the address, serves until Ctrl-C.
pub fn run(args: &ServeArgs) -> Result<(), Error> {
    let listener = listen(args.bind, args.port)?;
    let addr = listener
        .local_addr()
        .map_err(|e| Error::Encode(e.to_string()))?;
    let limits = Limits {
        max_size: args.max_size,
        max_vertices: args.max_vertices,
        hosts: hosts(addr),
    };
    let url = format!("http://{}/", http_host(addr));
    println!("Serving the live page on {url} (Ctrl-C stops)");
    std::io::stdout().flush().ok();
    if args.open {
        open_browser(&url);
    }
    let stop = Arc::new(AtomicBool::new(false));
    let wake = if addr.ip().is_unspecified() {
        SocketAddr::new(IpAddr::from([127, 0, 0, 1]), addr.port())
    } else {
        addr
    };
    let on_signal = Arc::clone(&stop);
    let stop_serving = move || {
        on_signal.store(true, Ordering::SeqCst);
        // Wakes the accept loop so it sees the flag.
        let _ = TcpStream::connect(wake);
    };
    if super::ON_INTERRUPT.set(Box::new(stop_serving)).is_err() {
        unreachable!("invariant broken: one serve per process");
    }
    serve(listener, limits, &stop);
    println!("Stopped.");
    Ok(())
}

/// Listens on `port` at `bind`. Without `--port`, on [`DEFAULT_PORT`], or on any free port when
/// another program has that one (a lecturer who did not ask for a port does not care which);
/// a port the user named is taken or refused.
fn listen(bind: IpAddr, port: Option<u16>) -> Result<TcpListener, Error> {
    let refused = |port: u16, e: std::io::Error| {
        Error::invalid("port", port, format!("cannot listen on {bind}:{port}: {e}"))
    };
    match port {
        Some(port) => TcpListener::bind((bind, port)).map_err(|e| refused(port, e)),
        None => match TcpListener::bind((bind, DEFAULT_PORT)) {
            Err(e) if e.kind() == std::io::ErrorKind::AddrInUse => {
                eprintln!("Port {DEFAULT_PORT} is in use; listening on a free port instead.");
                TcpListener::bind((bind, 0)).map_err(|e| refused(0, e))
            }
            bound => bound.map_err(|e| refused(DEFAULT_PORT, e)),
        },
    }
}

/// Accepts connections and hands them to the workers until `stop` is set.
fn serve(listener: TcpListener, limits: Limits, stop: &AtomicBool) {
    // The renders share one pool of `--threads` workers, as the command line's do.
    let pool = Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(rayon::current_num_threads())
            .build()
            .expect("invariant broken: a pool the size of the current one builds"),
    );
    let (send, receive) = mpsc::sync_channel::<TcpStream>(QUEUE);
    let receive = Arc::new(Mutex::new(receive));
    let limits = Arc::new(limits);
    let workers: Vec<_> = (0..WORKERS)
        .map(|_| {
            let (receive, limits, pool) = (receive.clone(), limits.clone(), pool.clone());
            std::thread::spawn(move || {
                loop {
                    let next = receive.lock().map(|r| r.recv());
                    let Ok(Ok(stream)) = next else { break };
                    pool.install(|| routes::handle(stream, &limits));
                }
            })
        })
        .collect();
    for stream in listener.incoming() {
        if stop.load(Ordering::SeqCst) {
            break;
        }
        let Ok(stream) = stream else { continue };
        if let Err(mpsc::TrySendError::Full(stream)) = send.try_send(stream) {
            http::busy(stream);
        }
    }
    drop(send);
    for worker in workers {
        let _ = worker.join();
    }
}

/// `addr` as a URL's host:port (`127.0.0.1:8080`, `[::1]:8080`).
fn http_host(addr: SocketAddr) -> String {
    if addr.ip().is_unspecified() {
        format!("localhost:{}", addr.port())
    } else {
        addr.to_string()
    }
}

/// The Host headers that name this server: its own address, and localhost when it listens on
/// the loopback (or every) interface. A page from elsewhere that makes the browser send a
/// request here carries its own host name, so it is refused (DNS rebinding).
fn hosts(addr: SocketAddr) -> Vec<String> {
    let port = addr.port();
    let mut hosts = Vec::new();
    if !addr.ip().is_unspecified() {
        hosts.push(addr.to_string());
    }
    if addr.ip().is_loopback() || addr.ip().is_unspecified() {
        for host in ["localhost", "127.0.0.1", "[::1]"] {
            let host = format!("{host}:{port}");
            if !hosts.contains(&host) {
                hosts.push(host);
            }
        }
    }
    hosts
}

/// Starts the platform's opener on `url`; says so if there is none.
fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else if cfg!(windows) {
        "explorer"
    } else {
        "xdg-open"
    };
    let started = std::process::Command::new(opener)
        .arg(url)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn();
    if started.is_err() {
        eprintln!("No browser opener ({opener}) found; open {url} yourself.");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hosts_name_the_bound_address_and_localhost_only_on_loopback() {
        let local: SocketAddr = "127.0.0.1:8080".parse().unwrap();
        assert_eq!(
            hosts(local),
            ["127.0.0.1:8080", "localhost:8080", "[::1]:8080"]
        );
        let lan: SocketAddr = "192.168.1.5:9000".parse().unwrap();
        assert_eq!(hosts(lan), ["192.168.1.5:9000"]);
    }
}
