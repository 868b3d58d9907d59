//! `cargo play` on a machine without DOSBox: the real `tools play`, started with a PATH that
//! has no `dosbox` (every folder holding one replaced by a copy without it), builds the web
//! page, prints the address it serves it at on 127.0.0.1, and serves from there the page, the
//! player's DOSBox core and the game's bundle, which holds the EXE the build just wrote, set
//! to a 386DX-40's speed. `--no-browser` keeps it from opening a browser; `--port 0` has it
//! take any free port.

mod common;

use std::io::{BufRead, BufReader};
use std::net::SocketAddr;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

use magic_rays_tools::exe;

/// The longest the build (and an npm install of tools/web, on a fresh clone) may take.
const STARTUP: Duration = Duration::from_secs(600);

/// Kills the server when the test ends, passed or failed.
struct Server(Child);

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// A response's status line and body (the head ends at the first empty line).
fn split_response(response: &[u8]) -> (String, &[u8]) {
    let end = response
        .windows(4)
        .position(|window| window == b"\r\n\r\n")
        .expect("a response head");
    let head = String::from_utf8_lossy(&response[..end]).into_owned();
    (head, &response[end + 4..])
}

/// The stored (uncompressed) file `name` of a zip, read from its local headers in order.
fn stored_file<'a>(zip: &'a [u8], name: &str) -> Option<&'a [u8]> {
    let u16_at = |at: usize| usize::from(u16::from_le_bytes([zip[at], zip[at + 1]]));
    let u32_at = |at: usize| u32::from_le_bytes(zip[at..at + 4].try_into().unwrap()) as usize;
    let mut at = 0;
    while zip.get(at..at + 4) == Some(b"PK\x03\x04") {
        let size = u32_at(at + 18);
        let name_len = u16_at(at + 26);
        let data = at + 30 + name_len + u16_at(at + 28);
        if &zip[at + 30..at + 30 + name_len] == name.as_bytes() {
            assert_eq!(u16_at(at + 8), 0, "{name} is stored, not compressed");
            return Some(&zip[data..data + size]);
        }
        at = data + size;
    }
    None
}

#[test]
fn play_without_dosbox_serves_the_page_and_its_bundle_at_the_address_it_prints() {
    let scratch = common::scratch("play-without-dosbox");
    let path = common::path_without("dosbox", &scratch);
    let mut child = Command::new(env!("CARGO_BIN_EXE_tools"))
        .args(["play", "--no-browser", "--port", "0"])
        .env("PATH", &path)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .spawn()
        .expect("the tools binary starts");
    let stdout = child.stdout.take().unwrap();
    let _server = Server(child);

    let (lines, printed) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if lines.send(line).is_err() {
                break;
            }
        }
    });
    let mut seen = Vec::new();
    let address: SocketAddr = loop {
        let line = printed
            .recv_timeout(STARTUP)
            .unwrap_or_else(|_| panic!("no address within {STARTUP:?}; it printed {seen:#?}"));
        if let Some(rest) = line.strip_prefix("serving the game at http://") {
            let address = rest.split('/').next().unwrap();
            break address.parse().expect("an address and port");
        }
        seen.push(line);
    };
    assert!(address.ip().is_loopback(), "{address}");
    assert!(
        seen.iter()
            .any(|line| line.contains("DOSBox is not on PATH")),
        "it says why it plays in the browser: {seen:#?}"
    );

    let page = common::http_request(address, "GET", "/");
    let (head, body) = split_response(&page);
    assert!(head.starts_with("HTTP/1.1 200 OK"), "{head}");
    let html = String::from_utf8_lossy(body);
    for wanted in ["js-dos/js-dos.js", "page.js"] {
        assert!(html.contains(wanted), "the page loads {wanted}: {html}");
    }

    let core = common::http_request(address, "GET", "/js-dos/emulators/wdosbox.wasm");
    let (head, body) = split_response(&core);
    assert!(head.contains("Content-Type: application/wasm"), "{head}");
    assert_eq!(&body[..4], b"\0asm", "the DOSBox core is WebAssembly");

    let bundle = common::http_request(address, "GET", "/magicray.jsdos");
    let (head, zip) = split_response(&bundle);
    assert!(head.starts_with("HTTP/1.1 200 OK"), "{head}");
    let built = std::fs::read(exe::exe_path()).expect("the EXE the build wrote");
    assert_eq!(
        stored_file(zip, "MAGICRAY.EXE"),
        Some(&built[..]),
        "the bundle holds the EXE just built"
    );
    let conf = stored_file(zip, ".jsdos/dosbox.conf").expect("the bundle's dosbox.conf");
    let conf = String::from_utf8_lossy(conf);
    assert!(conf.contains("cycles=fixed 8000"), "{conf}");
}
