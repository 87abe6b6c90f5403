//! `handsynth serve` end to end: the built binary serves on a free loopback port, and its API
//! answers exactly what the same command line prints.

use crate::common;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};

use common::handsynth;

/// A running `handsynth serve`, stopped when dropped.
struct Server {
    child: Child,
    addr: String,
}

impl Server {
    fn start() -> Server {
        let mut child = Command::new(assert_cmd::cargo::cargo_bin("handsynth"))
            .args(["serve", "--addr", "127.0.0.1:0"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("the binary starts");
        let stdout = child.stdout.take().expect("piped");
        let mut line = String::new();
        BufReader::new(stdout)
            .read_line(&mut line)
            .expect("a first line");
        let addr = line
            .split("http://")
            .nth(1)
            .and_then(|rest| rest.split('/').next())
            .unwrap_or_else(|| panic!("no URL in {line:?}"))
            .to_owned();
        assert!(
            line.starts_with("handsynth: serving on http://127.0.0.1:") && line.contains("Ctrl-C"),
            "{line}"
        );
        Server { child, addr }
    }

    /// Sends one request and returns the status and the body.
    fn request(&self, method: &str, target: &str, body: &str) -> (u16, String) {
        let mut stream = TcpStream::connect(&self.addr).expect("connects");
        write!(
            stream,
            "{method} {target} HTTP/1.1\r\nHost: {}\r\nConnection: close\r\nContent-Length: {}\r\n\r\n{body}",
            self.addr,
            body.len()
        )
        .expect("sent");
        let mut response = Vec::new();
        stream.read_to_end(&mut response).expect("read");
        let text = String::from_utf8(response).expect("UTF-8");
        let (head, rest) = text.split_once("\r\n\r\n").expect("a head and a body");
        let status = head
            .split(' ')
            .nth(1)
            .and_then(|s| s.parse().ok())
            .expect("a status");
        let chunked = head
            .to_ascii_lowercase()
            .contains("transfer-encoding: chunked");
        (
            status,
            if chunked {
                unchunk(rest)
            } else {
                rest.to_owned()
            },
        )
    }

    fn get(&self, target: &str) -> (u16, String) {
        self.request("GET", target, "")
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The body of a chunked response.
fn unchunk(mut rest: &str) -> String {
    let mut out = String::new();
    while let Some((size, tail)) = rest.split_once("\r\n") {
        let n = usize::from_str_radix(size.trim(), 16).expect("a chunk size");
        if n == 0 {
            break;
        }
        out.push_str(&tail[..n]);
        rest = &tail[n + 2..];
    }
    out
}

fn stdout_of(args: &[&str]) -> String {
    let out = handsynth(args);
    assert!(out.status.success(), "{args:?}: {out:?}");
    String::from_utf8(out.stdout).expect("UTF-8")
}

fn error_of(body: &str) -> String {
    let v: serde_json::Value = serde_json::from_str(body).expect("a JSON error");
    v["error"].as_str().expect("an error message").to_owned()
}

#[test]
fn the_api_answers_what_the_command_line_prints() {
    let server = Server::start();
    for (query, args) in [
        (
            "/api/workspace?base-side=1&links=0.6,0.4&grasp-radius=0.3&phi=20",
            &[
                "workspace",
                "--base-side",
                "1",
                "--links",
                "0.6,0.4",
                "--grasp-radius",
                "0.3",
                "--phi",
                "20",
            ][..],
        ),
        (
            "/api/workspace?base-side=1&links=0.6,0.4&grasp-radius=0.3&phi=-150",
            &[
                "workspace",
                "--base-side",
                "1",
                "--links",
                "0.6,0.4",
                "--grasp-radius",
                "0.3",
                "--phi",
                "-150",
            ][..],
        ),
        (
            "/api/mobility?joints=3,6,6&contact-dof=0",
            &["mobility", "--joints", "3,6,6", "--contact-dof", "0"][..],
        ),
        (
            "/api/synthesize?planar=true&fingers=3..4",
            &["synthesize", "--planar", "--fingers", "3..4"][..],
        ),
        ("/api/contacts", &["contacts"][..]),
        (
            "/api/criteria?base-side=1&links=0.6,0.4",
            &["criteria", "--base-side", "1", "--links", "0.6,0.4"][..],
        ),
        (
            "/api/orientation?base-side=1&links=0.6,0.4&grasp-radius=0.3",
            &[
                "orientation",
                "--base-side",
                "1",
                "--links",
                "0.6,0.4",
                "--grasp-radius",
                "0.3",
            ][..],
        ),
    ] {
        let (status, body) = server.get(query);
        assert_eq!(status, 200, "{query}: {body}");
        let mut all = args.to_vec();
        all.extend(["--format", "json"]);
        assert_eq!(body, stdout_of(&all), "{query}");
    }
}

#[test]
fn the_pictures_are_what_svg_writes() {
    let server = Server::start();
    let dir = std::env::temp_dir().join(format!("handsynth-serve-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    let file = dir.join("w.svg");
    let path = file.to_str().expect("UTF-8 path");
    stdout_of(&[
        "workspace",
        "--base-side",
        "1",
        "--links",
        "0.6,0.4",
        "--grasp-radius",
        "0.3",
        "--phi",
        "20",
        "--svg",
        path,
    ]);
    let (status, body) =
        server.get("/svg/workspace?base-side=1&links=0.6,0.4&grasp-radius=0.3&phi=20");
    assert_eq!(status, 200);
    assert_eq!(body, std::fs::read_to_string(&file).expect("written"));
    let csv = dir.join("a.csv");
    stdout_of(&[
        "atlas",
        "--base-side",
        "1",
        "--grasp-radius",
        "0.3",
        "--l1",
        "0.2..1",
        "--l2",
        "0.2..1",
        "--grid",
        "5",
        "--csv",
        csv.to_str().expect("UTF-8 path"),
    ]);
    let (status, body) =
        server.get("/csv/atlas?base-side=1&grasp-radius=0.3&l1=0.2..1&l2=0.2..1&grid=5");
    assert_eq!(status, 200, "{body}");
    assert_eq!(body, std::fs::read_to_string(&csv).expect("written"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_uploaded_hand_answers_as_hand_file_does() {
    let server = Server::start();
    let hand = "[[finger]]\nbase = [0.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.0, 0.0]\n\
                [[finger]]\nbase = [1.0, 0.0]\nlinks = [0.6, 0.4]\ncontact = [0.0, 0.0]\n";
    let dir = std::env::temp_dir().join(format!("handsynth-serve-hand-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a folder");
    let file = dir.join("hand.toml");
    std::fs::write(&file, hand).expect("written");
    let expected = stdout_of(&[
        "workspace",
        "--hand",
        file.to_str().expect("UTF-8 path"),
        "--phi",
        "10",
        "--format",
        "json",
    ]);
    let (status, body) = server.request("POST", "/api/workspace?phi=10", hand);
    assert_eq!(status, 200, "{body}");
    assert_eq!(body, expected);
    let (status, body) = server.request("POST", "/api/workspace", "[[finger]]\nbase = 3\n");
    assert_eq!(status, 400, "{body}");
    let message = error_of(&body);
    assert!(message.contains("hand file 'hand.toml'"), "{message}");
    assert!(!message.contains("handsynth-web-"), "{message}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_400_with_the_command_lines_message() {
    let server = Server::start();
    let (status, body) = server.get("/api/workspace?base-side=-1&links=0.6,0.4&grasp-radius=0.3");
    assert_eq!(status, 400, "{body}");
    let message = error_of(&body);
    let cli = handsynth(&[
        "workspace",
        "--base-side=-1",
        "--links",
        "0.6,0.4",
        "--grasp-radius",
        "0.3",
    ]);
    assert_eq!(cli.status.code(), Some(2));
    let cli_line = String::from_utf8(cli.stderr).expect("UTF-8");
    assert_eq!(format!("error: {message}\n"), cli_line);
    assert!(
        message.contains("'-1'") && message.contains("--base-side"),
        "{message}"
    );

    for (query, needle) in [
        (
            "/api/workspace?phi=abc&base-side=1&links=0.6,0.4&grasp-radius=0.3",
            "'--phi'",
        ),
        (
            "/api/workspace?links=0.6&base-side=1&grasp-radius=0.3",
            "'--links'",
        ),
        ("/api/mobility?joints=3,6,6", "contact"),
        ("/api/synthesize?contact=glue", "'--contact'"),
        ("/api/nonsense", "unknown command 'nonsense'"),
        ("/api/workspace?colour=red", "unknown option 'colour'"),
        (
            "/api/atlas?base-side=1&grasp-radius=0.3&l1=0..1&l2=0..1&grid=400",
            "'--grid'",
        ),
    ] {
        let (status, body) = server.get(query);
        assert_eq!(status, 400, "{query}: {body}");
        let message = error_of(&body);
        assert!(message.contains(needle), "{query}: {message}");
    }
}

#[test]
fn the_page_is_served() {
    let server = Server::start();
    let (status, body) = server.get("/");
    assert_eq!(status, 200);
    assert!(body.contains("<title>handsynth"));
    let (status, body) = server.get("/app.js");
    assert_eq!(status, 200);
    assert!(body.contains("latestWins"));
}

/// The README's API example (`curl 'http://127.0.0.1:8080/api/…'` and the JSON block after it)
/// is what the server answers.
#[test]
fn the_readmes_api_example_is_real() {
    let readme = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"),
    )
    .expect("README.md");
    let marker = "curl 'http://127.0.0.1:8080";
    let start = readme.find(marker).expect("an API example in the README") + marker.len();
    let target = &readme[start..start + readme[start..].find('\'').expect("a closing quote")];
    let block = &readme[start..];
    let json_start = block.find("```json\n").expect("a JSON block after it") + "```json\n".len();
    let json_end = json_start + block[json_start..].find("```").expect("its end");
    let shown = &block[json_start..json_end];
    let server = Server::start();
    let (status, body) = server.get(target);
    assert_eq!(status, 200, "{target}: {body}");
    assert_eq!(body.trim_end(), shown.trim_end(), "README example {target}");
}

/// SIGINT stops the server within its shutdown grace (2 s) even with a client stalled halfway
/// through its headers: it used to wait for that client for as long as it stayed connected.
#[cfg(unix)]
#[test]
fn sigint_stops_the_server_while_a_client_is_stalled() {
    use std::time::{Duration, Instant};
    let mut server = Server::start();
    let mut stalled = TcpStream::connect(&server.addr).expect("connects");
    stalled.write_all(b"GET / HTTP/1.1\r\nHo").expect("sent");
    // Answered: the server is up, and has taken the stalled client before this one.
    let (status, _) = server.get("/api/contacts");
    assert_eq!(status, 200);
    let pid = server.child.id().to_string();
    let sent = Command::new("kill")
        .args(["-INT", &pid])
        .status()
        .expect("kill runs");
    assert!(sent.success());
    let started = Instant::now();
    while server.child.try_wait().expect("its state").is_none() {
        assert!(
            started.elapsed() < Duration::from_secs(5),
            "still serving 5 s after SIGINT"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    drop(stalled);
}
