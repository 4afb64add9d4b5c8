//! The HTTP interface: which path answers what.
//!
//! | path | answer |
//! |---|---|
//! | `/` | the page (`web/index.html`), `/app.js`, `/style.css` |
//! | `/render.png?QUERY` | the PNG `phong-figures …` writes for the query |
//! | `/render.svg?QUERY` | the SVG `render`/`compare -o FIGURE.svg` writes |
//! | `/render.pdf?QUERY` | the PDF `render`/`compare -o FIGURE.pdf` writes |
//! | `/scene.toml?QUERY` | the scene file `--print-scene` prints |
//! | `/command?QUERY` | the command line that writes the same PNG |
//! | `/params` | every parameter, as JSON |

use std::net::TcpStream;
use std::time::Instant;

use super::http::{self, Request, Response};
use phong_figures::output::Format;

use super::{Limits, figure, params, query};

const INDEX: &str = include_str!("../../../web/index.html");
const APP: &str = include_str!("../../../web/app.js");
const STYLE: &str = include_str!("../../../web/style.css");

/// Reads one request from `stream`, answers it, closes.
pub fn handle(mut stream: TcpStream, limits: &Limits) {
    let (response, head_only) = match http::read_request(&mut stream) {
        Ok(request) => (answer(&request, limits), request.method == "HEAD"),
        Err(refusal) => (refusal, false),
    };
    http::write_response(stream, &response, head_only);
}

/// The response to a well-formed request.
fn answer(request: &Request, limits: &Limits) -> Response {
    let host = request.host.as_deref().unwrap_or("");
    if !limits.hosts.iter().any(|h| h.eq_ignore_ascii_case(host)) {
        let expected = limits.hosts.first().map_or("", String::as_str);
        return Response::text(
            403,
            format!("error: Host '{host}' is not this server's address ({expected})"),
        );
    }
    let (path, query) = request
        .target
        .split_once('?')
        .unwrap_or((&request.target, ""));
    let text = |body: &str, kind| Response::bytes(200, kind, body.as_bytes().to_vec());
    match path {
        "/" | "/index.html" => text(INDEX, "text/html; charset=utf-8"),
        "/app.js" => text(APP, "text/javascript; charset=utf-8"),
        "/style.css" => text(STYLE, "text/css; charset=utf-8"),
        "/params" => text(&params::json(limits), "application/json"),
        "/render.png" | "/render.svg" | "/render.pdf" | "/scene.toml" | "/command" => {
            figure_answer(path, query, limits)
        }
        _ => Response::text(404, format!("error: no page {path}; see / for the page")),
    }
}

/// The figure endpoints: 400 with the command line's message for a bad query.
fn figure_answer(path: &str, query: &str, limits: &Limits) -> Response {
    let start = Instant::now();
    let made = query::parse(query).and_then(|invocation| {
        if path == "/command" {
            let output = "figure.png";
            // Planned too, so a command is only shown for a figure that can be drawn.
            figure::plan(&invocation, limits)?;
            let mut line = invocation.command_line(output).into_bytes();
            line.push(b'\n');
            return Ok((line, "text/plain; charset=utf-8", String::new()));
        }
        let planned = figure::plan(&invocation, limits)?;
        let layout = figure::layout_header(&planned);
        Ok(match path {
            "/render.png" => (figure::still(&planned, Format::Png)?, "image/png", layout),
            "/render.svg" => (
                figure::still(&planned, Format::Svg)?,
                "image/svg+xml",
                layout,
            ),
            "/render.pdf" => (
                figure::still(&planned, Format::Pdf)?,
                "application/pdf",
                layout,
            ),
            _ => (
                figure::scene_toml(&planned)?.into_bytes(),
                "text/plain; charset=utf-8",
                layout,
            ),
        })
    });
    match made {
        Ok((body, kind, layout)) => {
            let mut response = Response::bytes(200, kind, body);
            let ms = start.elapsed().as_secs_f64() * 1e3;
            response.headers.push(("X-Render-Ms", format!("{ms:.1}")));
            if !layout.is_empty() {
                response.headers.push(("X-Panels", layout));
            }
            response
        }
        Err(message) => Response::text(400, message),
    }
}
