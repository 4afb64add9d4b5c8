//! Just enough HTTP/1.1: read one bounded request head, write one response, close.
//!
//! One request per connection (`Connection: close`): the page asks for one picture at a time,
//! and a connection that cannot be kept open cannot be kept busy either.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::Duration;

/// The most bytes of request line and headers read; a longer head gets 431.
pub const MAX_HEAD: usize = 16 * 1024;
/// The longest request target (path and query); a longer one gets 414.
pub const MAX_URL: usize = 8 * 1024;
/// How long a client may take to send its request, or to take the response.
const TIMEOUT: Duration = Duration::from_secs(10);

/// A request as this server needs it.
#[derive(Debug)]
pub struct Request {
    /// `GET` or `HEAD`.
    pub method: String,
    /// The path and query, as sent.
    pub target: String,
    /// The `Host` header, if any.
    pub host: Option<String>,
}

/// A response to write.
#[derive(Debug)]
pub struct Response {
    pub status: u16,
    pub content_type: &'static str,
    pub body: Vec<u8>,
    /// Further headers (`X-Render-Ms`).
    pub headers: Vec<(&'static str, String)>,
}

impl Response {
    /// `status` with a one-line text message.
    pub fn text(status: u16, message: impl Into<String>) -> Response {
        let mut body = message.into().into_bytes();
        body.push(b'\n');
        Response::bytes(status, "text/plain; charset=utf-8", body)
    }

    /// `status` with `body` of type `content_type`.
    pub fn bytes(status: u16, content_type: &'static str, body: Vec<u8>) -> Response {
        Response {
            status,
            content_type,
            body,
            headers: Vec::new(),
        }
    }
}

/// Reads one request head from `stream`: at most [`MAX_HEAD`] bytes, GET or HEAD, no body.
/// An `Err` is the response that refuses it.
pub fn read_request(stream: &mut TcpStream) -> Result<Request, Response> {
    stream.set_read_timeout(Some(TIMEOUT)).ok();
    stream.set_write_timeout(Some(TIMEOUT)).ok();
    let mut buf = vec![0u8; MAX_HEAD];
    let mut filled = 0;
    loop {
        let n = match stream.read(&mut buf[filled..]) {
            Ok(0) | Err(_) => return Err(Response::text(400, "error: incomplete request")),
            Ok(n) => n,
        };
        filled += n;
        let mut headers = [httparse::EMPTY_HEADER; 64];
        let mut parsed = httparse::Request::new(&mut headers);
        match parsed.parse(&buf[..filled]) {
            Ok(httparse::Status::Complete(_)) => return check(&parsed),
            Ok(httparse::Status::Partial) if filled == MAX_HEAD => {
                let message = format!("error: request head over {MAX_HEAD} bytes");
                return Err(Response::text(431, message));
            }
            Ok(httparse::Status::Partial) => {}
            Err(httparse::Error::TooManyHeaders) => {
                return Err(Response::text(431, "error: more than 64 headers"));
            }
            Err(e) => {
                return Err(Response::text(
                    400,
                    format!("error: malformed request: {e}"),
                ));
            }
        }
    }
}

/// Refuses what this server does not take: other methods, long URLs, bodies.
fn check(parsed: &httparse::Request) -> Result<Request, Response> {
    let method = parsed.method.unwrap_or_default().to_string();
    let target = parsed.path.unwrap_or_default().to_string();
    if method != "GET" && method != "HEAD" {
        let mut refusal =
            Response::text(405, format!("error: method {method} not allowed; GET only"));
        refusal.headers.push(("Allow", "GET, HEAD".into()));
        return Err(refusal);
    }
    if target.len() > MAX_URL {
        let message = format!("error: URL of {} bytes; at most {MAX_URL}", target.len());
        return Err(Response::text(414, message));
    }
    let header = |name: &str| {
        parsed
            .headers
            .iter()
            .find(|h| h.name.eq_ignore_ascii_case(name))
            .map(|h| String::from_utf8_lossy(h.value).trim().to_string())
    };
    let has_body =
        header("transfer-encoding").is_some() || header("content-length").is_some_and(|l| l != "0");
    if has_body {
        return Err(Response::text(413, "error: requests here have no body"));
    }
    Ok(Request {
        method,
        target,
        host: header("host"),
    })
}

/// Writes `response` (without its body for HEAD) and closes.
pub fn write_response(mut stream: TcpStream, response: &Response, head_only: bool) {
    let reason = match response.status {
        200 => "OK",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        413 => "Content Too Large",
        414 => "URI Too Long",
        431 => "Request Header Fields Too Large",
        503 => "Service Unavailable",
        _ => "Error",
    };
    let mut head = format!(
        "HTTP/1.1 {} {reason}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n",
        response.status,
        response.content_type,
        response.body.len()
    );
    // The page loads only its own files and cannot be framed by another site.
    head.push_str(
        "Content-Security-Policy: default-src 'self'; img-src 'self' blob:; frame-ancestors 'none'\r\n",
    );
    for (name, value) in &response.headers {
        head.push_str(&format!("{name}: {value}\r\n"));
    }
    head.push_str("\r\n");
    let _ = stream.write_all(head.as_bytes());
    if !head_only {
        let _ = stream.write_all(&response.body);
    }
    let _ = stream.flush();
    // Reads what the client may still send (for a second at most), so that closing with
    // unread bytes does not reset the connection before the client has read the response.
    let _ = stream.shutdown(std::net::Shutdown::Write);
    let deadline = std::time::Instant::now() + Duration::from_secs(1);
    let mut scratch = [0u8; 4096];
    while let Some(left) = deadline.checked_duration_since(std::time::Instant::now()) {
        stream
            .set_read_timeout(Some(left.max(Duration::from_millis(1))))
            .ok();
        match stream.read(&mut scratch) {
            Ok(0) | Err(_) => break,
            Ok(_) => {}
        }
    }
}

/// Turns a connection away when every worker is busy and the queue is full.
pub fn busy(mut stream: TcpStream) {
    stream.set_write_timeout(Some(Duration::from_secs(1))).ok();
    let body = "error: the server is busy; try again\n";
    let _ = write!(
        stream,
        "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain\r\nContent-Length: {}\r\nRetry-After: 1\r\nConnection: close\r\n\r\n{body}",
        body.len()
    );
}
