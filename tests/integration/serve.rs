//! `phong-figures serve`, tested over real TCP against the running binary on an ephemeral port.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use crate::support::phong_figures;

/// A running `phong-figures serve` (on `--port 0` unless a test says), stopped with Ctrl-C (SIGINT) when dropped.
struct Server {
    child: Option<Child>,
    /// `127.0.0.1:PORT`.
    addr: String,
}

impl Server {
    fn start(extra: &[&str]) -> Server {
        Server::spawn(&[&["--port", "0"], extra].concat())
    }

    /// `phong-figures serve ARGS`, once it has printed its address.
    fn spawn(args: &[&str]) -> Server {
        let binary = assert_cmd::cargo::cargo_bin("phong-figures");
        let mut child = Command::new(binary)
            .arg("serve")
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let mut line = String::new();
        BufReader::new(child.stdout.as_mut().unwrap())
            .read_line(&mut line)
            .unwrap();
        let addr = line
            .split("http://")
            .nth(1)
            .and_then(|rest| rest.split('/').next())
            .unwrap_or_else(|| panic!("no address in {line:?}"))
            .to_string();
        Server {
            child: Some(child),
            addr,
        }
    }

    /// Sends `raw` (a whole request) and reads the whole response.
    fn raw(&self, raw: &[u8]) -> Reply {
        let mut stream = TcpStream::connect(&self.addr).unwrap();
        stream
            .set_read_timeout(Some(Duration::from_secs(60)))
            .unwrap();
        // A refused request may be answered before all of it is sent.
        let _ = stream.write_all(raw);
        let mut bytes = Vec::new();
        let _ = stream.read_to_end(&mut bytes);
        Reply::parse(&bytes)
    }

    /// `GET target` with this server's own Host header.
    fn get(&self, target: &str) -> Reply {
        self.get_as(target, &self.addr)
    }

    fn get_as(&self, target: &str, host: &str) -> Reply {
        self.raw(format!("GET {target} HTTP/1.1\r\nHost: {host}\r\n\r\n").as_bytes())
    }

    fn stop(mut self) -> std::process::Output {
        // SIGINT, as Ctrl-C sends: the server must stop cleanly.
        let child = self.child.take().unwrap();
        unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
        child.wait_with_output().unwrap()
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(mut child) = self.child.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

#[derive(Debug)]
struct Reply {
    status: u16,
    head: String,
    body: Vec<u8>,
}

impl Reply {
    fn parse(bytes: &[u8]) -> Reply {
        let split = bytes
            .windows(4)
            .position(|w| w == b"\r\n\r\n")
            .unwrap_or_else(|| panic!("no response head in {:?}", String::from_utf8_lossy(bytes)));
        let head = String::from_utf8_lossy(&bytes[..split]).into_owned();
        let status = head.split(' ').nth(1).unwrap().parse().unwrap();
        Reply {
            status,
            head,
            body: bytes[split + 4..].to_vec(),
        }
    }

    fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).into_owned()
    }
}

/// Runs the command line `command` (as `/command` prints it) with its `-o` pointed into `dir`;
/// returns the bytes it wrote.
fn run_command(command: &str, dir: &std::path::Path, name: &str) -> Vec<u8> {
    let words: Vec<&str> = command.split_whitespace().collect();
    assert_eq!(words[0], "phong-figures", "{command}");
    let (args, output) = words[1..].split_at(words.len() - 3);
    assert_eq!(output, ["-o", "figure.png"], "{command}");
    crate::support::written_by(args, dir, name)
}

#[test]
fn the_page_its_script_and_the_parameters_load() {
    let server = Server::start(&[]);
    let page = server.get("/");
    assert_eq!(page.status, 200);
    assert!(page.head.contains("text/html"));
    // Its own files only; no other site may frame it.
    assert!(
        page.head.contains("default-src 'self'") && page.head.contains("frame-ancestors 'none'")
    );
    assert!(page.text().contains("<script src=\"/app.js\">"));
    for path in ["/app.js", "/style.css"] {
        assert_eq!(server.get(path).status, 200, "{path}");
    }
    let params = server.get("/params").text();
    for name in [
        "\"shading\"",
        "\"shininess\"",
        "\"light-dir\"",
        "\"wireframe\"",
        "\"analytic\"",
    ] {
        assert!(params.contains(name), "/params lacks {name}");
    }
    assert!(!params.contains("\"output\""));
    assert_eq!(server.get("/nothing-here").status, 404);
}

#[test]
fn render_png_is_what_the_command_it_names_writes() {
    let server = Server::start(&[]);
    let dir = tempfile::tempdir().unwrap();
    for (k, query) in [
        "size=96",
        "shading=flat&shininess=64&size=128&light-dir=-1,-1,-1",
        "shading=flat,gouraud,phong,analytic&size=80&wireframe=true",
        "object=ellipsoid&normals=vertex&size=112&vertices=200",
        "object=terrain&size=96&sun-azimuth=200",
        "specular-model=phong,blinn&shading=phong&size=64&columns=1",
    ]
    .iter()
    .enumerate()
    {
        let png = server.get(&format!("/render.png?{query}"));
        assert_eq!(png.status, 200, "{query}: {}", png.text());
        assert!(png.body.starts_with(b"\x89PNG"), "{query}");
        let command = server.get(&format!("/command?{query}")).text();
        let written = run_command(command.trim(), dir.path(), &format!("{k}.png"));
        assert!(
            written == png.body,
            "{query}: /render.png differs from `{}`",
            command.trim()
        );
        // The scene file /scene.toml gives draws the same bytes again.
        let toml = server.get(&format!("/scene.toml?{query}")).text();
        let scene = dir.path().join(format!("{k}.toml"));
        std::fs::write(&scene, &toml).unwrap();
        let subcommand = command.split_whitespace().nth(1).unwrap();
        let again = dir.path().join(format!("{k}-again.png"));
        phong_figures()
            .args([subcommand, "--scene"])
            .arg(&scene)
            .arg("-o")
            .arg(&again)
            .assert()
            .success();
        assert!(
            std::fs::read(&again).unwrap() == png.body,
            "{query}: scene.toml differs"
        );
    }
    // SVG and PDF: the bytes the command line writes, for one panel (render, overlays and all)
    // and for a comparison.
    for (query, argv) in [
        (
            "shading=flat&size=96&wireframe=true",
            vec!["render", "--shading=flat", "--size=96", "--wireframe"],
        ),
        (
            "shading=flat,phong&size=64",
            vec!["compare", "--shading=flat,phong", "--size=64"],
        ),
    ] {
        for kind in ["svg", "pdf"] {
            let reply = server.get(&format!("/render.{kind}?{query}"));
            assert_eq!(reply.status, 200, "{kind} {query}: {}", reply.text());
            let out = dir.path().join(format!("figure.{kind}"));
            phong_figures()
                .args(&argv)
                .arg("-o")
                .arg(&out)
                .assert()
                .success();
            assert!(
                std::fs::read(out).unwrap() == reply.body,
                "{kind} {query}: not the command line's bytes"
            );
        }
    }
}

#[test]
fn a_bad_parameter_gets_400_with_the_command_lines_message_and_the_server_goes_on() {
    let server = Server::start(&[]);
    let dir = tempfile::tempdir().unwrap();
    for (query, argv) in [
        ("shininess=-1", vec!["render", "--shininess=-1"]),
        ("shading=toon", vec!["render", "--shading=toon"]),
        ("light-dir=0,0,0", vec!["render", "--light-dir=0,0,0"]),
        (
            "shading=flat,phong&normal-transform=naive,correct",
            vec![
                "compare",
                "--shading=flat,phong",
                "--normal-transform=naive,correct",
            ],
        ),
    ] {
        let reply = server.get(&format!("/render.png?{query}"));
        assert_eq!(reply.status, 400, "{query}");
        let cli = phong_figures()
            .args(&argv)
            .arg("-o")
            .arg(dir.path().join("x.png"))
            .assert()
            .code(2);
        let stderr = String::from_utf8(cli.get_output().stderr.clone()).unwrap();
        // The CLI's error line (a usage error adds clap's usage footer after it).
        let error_line = stderr.lines().next().unwrap_or_default();
        assert_eq!(reply.text().trim_end(), error_line, "{query}");
        assert_eq!(reply.text().lines().count(), 1);
        assert_eq!(
            server.get("/render.png?size=64").status,
            200,
            "after {query}"
        );
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn thirty_two_concurrent_requests_all_succeed() {
    let server = Server::start(&[]);
    let replies: Vec<Reply> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..32)
            .map(|k| {
                let server = &server;
                scope.spawn(move || server.get(&format!("/render.png?size=64&shininess={}", k + 1)))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, reply) in replies.iter().enumerate() {
        assert_eq!(reply.status, 200, "request {k}: {}", reply.text());
        assert!(reply.body.starts_with(b"\x89PNG"));
    }
    // Different shininess, different pictures: each got its own.
    assert_ne!(replies[0].body, replies[31].body);
}

#[test]
fn malformed_oversized_and_foreign_requests_are_refused_and_the_server_survives() {
    let server = Server::start(&["--max-size", "256", "--max-vertices", "1000"]);
    let host = server.addr.clone();
    let cases: Vec<(Vec<u8>, u16)> = vec![
        (b"NOT HTTP AT ALL\r\n\r\n".to_vec(), 400),
        (b"GET / HTTP/1.1\r\nHost\r\n\r\n".to_vec(), 400),
        // A head that never ends.
        (
            [b"GET / HTTP/1.1\r\nX: ".to_vec(), vec![b'a'; 40_000]].concat(),
            431,
        ),
        (
            format!(
                "GET /render.png?{} HTTP/1.1\r\nHost: {host}\r\n\r\n",
                "a".repeat(9000)
            )
            .into_bytes(),
            414,
        ),
        (
            format!("POST /render.png HTTP/1.1\r\nHost: {host}\r\nContent-Length: 5\r\n\r\nhello")
                .into_bytes(),
            405,
        ),
        (
            format!("GET / HTTP/1.1\r\nHost: {host}\r\nContent-Length: 5\r\n\r\nhello")
                .into_bytes(),
            413,
        ),
        (b"GET / HTTP/1.1\r\n\r\n".to_vec(), 403),
    ];
    for (raw, status) in cases {
        let reply = server.raw(&raw);
        assert_eq!(
            reply.status,
            status,
            "{:?}",
            String::from_utf8_lossy(&raw[..raw.len().min(60)])
        );
        assert_eq!(server.get("/").status, 200);
    }
    // Another site's page cannot drive it: its requests carry that site's host name.
    let port = host.rsplit(':').next().unwrap();
    for foreign in [
        format!("evil.example:{port}"),
        "127.0.0.1:1".to_string(),
        "localhost".to_string(),
    ] {
        let reply = server.get_as("/render.png", &foreign);
        assert_eq!(reply.status, 403, "{foreign}");
        assert!(reply.text().contains(&foreign), "{}", reply.text());
    }
    assert_eq!(
        server
            .get_as("/params", &format!("localhost:{port}"))
            .status,
        200
    );
    // No files, no process flags; the limits given on the command line.
    for (query, names) in [
        ("scene=/etc/passwd", "'scene'"),
        ("output=/tmp/x.png", "'output'"),
        ("print-scene=true", "'print-scene'"),
        ("size=512", "--max-size"),
        ("vertices=2000&size=64", "--max-vertices"),
        (
            "shading=flat,flat,flat,flat,flat,flat,flat,flat,flat&size=64",
            "at most 8 panels",
        ),
        (
            "light=area:pos=2,2,3:normal=-1,-1,-1:size=1,1&area-samples=4096&size=128",
            "--area-samples",
        ),
    ] {
        let reply = server.get(&format!("/render.png?{query}"));
        assert_eq!(reply.status, 400, "{query}");
        assert!(reply.text().contains(names), "{query}: {}", reply.text());
    }
    assert_eq!(server.get("/render.png?size=256").status, 200);
}

#[test]
fn ctrl_c_stops_the_server_cleanly() {
    let server = Server::start(&[]);
    assert_eq!(server.get("/params").status, 200);
    let output = server.stop();
    assert!(output.status.success(), "{:?}", output.status);
    assert!(String::from_utf8_lossy(&output.stdout).contains("Stopped."));
}

/// The page in headless Chromium (`tests/browser/live_page.mjs`, driven by playwright-core):
/// controls built from /params, the shininess slider changes the picture, a burst of changes
/// draws at most two frames, dragging puts the highlight under the pointer (in one panel and in
/// the third of three), the command and
/// scene are those of the picture, the PNG download is the picture's bytes. Skipped with a
/// loud message when Chromium, node or `npm ci` is missing, except in CI (`CI=true`), where
/// that fails.
#[test]
fn the_page_works_in_a_real_browser() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/browser");
    let chromium = std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    let node = Command::new("node").arg("--version").output();
    let mut missing = Vec::new();
    if !std::path::Path::new(&chromium).exists() {
        missing.push(format!("{chromium} (apt-get install -y chromium)"));
    }
    if !node.is_ok_and(|o| o.status.success()) {
        missing.push("node (apt-get install -y nodejs npm)".into());
    }
    if !dir.join("node_modules/playwright-core").exists() {
        missing.push("playwright-core (npm ci in tests/browser)".into());
    }
    if !missing.is_empty() {
        let missing = missing.join(", ");
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "the browser test cannot run in CI: missing {missing}"
        );
        eprintln!("\n*** SKIPPED the browser test: missing {missing} ***\n");
        return;
    }
    let server = Server::start(&[]);
    let out = Command::new("node")
        .arg("live_page.mjs")
        .current_dir(&dir)
        .env("SERVE_URL", format!("http://{}/", server.addr))
        .env("CHROMIUM", &chromium)
        .env("CHANGES", "8")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "browser test failed:\n{stdout}\n{stderr}"
    );
    assert!(stdout.contains("slider_to_screen_ms"), "{stdout}");
    eprintln!("browser test: {stdout}");
}

#[test]
fn without_port_it_listens_on_a_free_port_when_8080_is_taken_and_a_named_port_is_refused() {
    // 8080 held here; if another program holds it already, it is taken all the same.
    let _held = std::net::TcpListener::bind("127.0.0.1:8080");
    let server = Server::spawn(&[]);
    assert!(!server.addr.ends_with(":8080"), "{}", server.addr);
    assert_eq!(server.get("/").status, 200);
    let output = server.stop();
    assert!(output.status.success(), "{output:?}");

    let named = phong_figures()
        .args(["serve", "--port", "8080"])
        .output()
        .unwrap();
    assert_eq!(named.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&named.stderr);
    assert!(
        stderr.contains("--port") && stderr.contains("8080") && stderr.lines().count() == 1,
        "{stderr}"
    );
}
