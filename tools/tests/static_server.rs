//! The static server of `tools web --serve`: over a real socket on 127.0.0.1, it serves a
//! folder's files with the types a browser needs (`application/wasm`), a folder's
//! `index.html`, and nothing outside the folder, however the path is spelt.

mod common;

use std::net::SocketAddr;

use magic_rays_tools::static_server::StaticServer;

/// Sends one request and returns the whole response as text (bodies here are ASCII).
fn request(address: SocketAddr, method: &str, path: &str) -> String {
    String::from_utf8_lossy(&common::http_request(address, method, path)).into_owned()
}

fn header<'a>(response: &'a str, name: &str) -> Option<&'a str> {
    response
        .split("\r\n\r\n")
        .next()?
        .lines()
        .find_map(|line| line.strip_prefix(&format!("{name}: ")))
}

#[test]
fn serves_the_folder_with_browser_types_and_nothing_outside_it() {
    let dir = common::scratch("static-server");
    let site = dir.join("site");
    std::fs::create_dir_all(site.join("emulators")).unwrap();
    std::fs::write(site.join("index.html"), "<p>page</p>").unwrap();
    std::fs::write(site.join("emulators/core.wasm"), b"\0asm").unwrap();
    std::fs::write(dir.join("secret.txt"), "outside").unwrap();
    let server = StaticServer::bind(&site, 0).unwrap();
    let address = server.address().unwrap();
    assert!(address.ip().is_loopback(), "{address}");
    server.spawn();

    let page = request(address, "GET", "/?selftest");
    assert!(page.starts_with("HTTP/1.1 200 OK\r\n"), "{page}");
    assert_eq!(
        header(&page, "Content-Type"),
        Some("text/html; charset=utf-8")
    );
    assert!(page.ends_with("<p>page</p>"), "{page}");

    let wasm = request(address, "GET", "/emulators/core.wasm");
    assert_eq!(header(&wasm, "Content-Type"), Some("application/wasm"));
    assert_eq!(header(&wasm, "Content-Length"), Some("4"));

    let head = request(address, "HEAD", "/emulators/core.wasm");
    assert_eq!(header(&head, "Content-Length"), Some("4"));
    assert!(head.ends_with("\r\n\r\n"), "HEAD sends no body: {head:?}");

    for outside in [
        "/../secret.txt",
        "/%2e%2e/secret.txt",
        "/emulators/..%2F..%2Fsecret.txt",
        "/..\\secret.txt",
        "/missing.js",
    ] {
        let response = request(address, "GET", outside);
        assert!(
            response.starts_with("HTTP/1.1 404 Not Found\r\n"),
            "{outside}: {response}"
        );
        assert!(!response.contains("outside"), "{outside}: {response}");
    }
    let post = request(address, "POST", "/index.html");
    assert!(post.starts_with("HTTP/1.1 405 "), "{post}");
}
