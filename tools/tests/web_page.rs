//! The game in the browser: the site `tools web` writes, served by the tools' static server
//! on a free port of 127.0.0.1 and played in headless Chromium by
//! `tests/node/play-in-browser.mjs` (npm `puppeteer-core` driving Debian's
//! `/usr/bin/chromium`, a fresh profile). The script reports what it saw; this test judges:
//! the title shows in a 4:3 area that scales with the window (and fills the screen after the
//! fullscreen button), Enter starts level 1, held keys walk and turn, Tab shows the automap, F11
//! and F12 reach the game, the keys the browser would take are kept from it, `?selftest`
//! passes with the host core's scene hashes, and no request leaves 127.0.0.1. A passing run
//! saves the page's screenshot as `tests/screenshots/browser.png` for the README.
//!
//! It needs Node and a Chromium-family browser (Debian's `chromium`, or Chrome): without
//! them it fails saying what to install. The npm packages (js-dos in tools/web,
//! puppeteer-core in tests/node) install themselves from their lockfiles when missing.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use magic_rays::screen::{HEIGHT, WIDTH};
use magic_rays_tools::exe::{self, project_root};
use magic_rays_tools::static_server::StaticServer;
use magic_rays_tools::{dosbox_x, npm, scene_hashes, web};
use serde_json::Value;

/// The browsers the script can drive, looked for on PATH in this order.
const CHROMIUM_NAMES: [&str; 4] = [
    "chromium",
    "chromium-browser",
    "google-chrome",
    "google-chrome-stable",
];
/// What the script may take, Chromium's start and both pages included.
const SCRIPT_TIMEOUT_MS: u64 = 100_000;
/// The most colours the automap's view can hold: its background, walls, floors, doors and
/// the player's marker (src/render/automap.rs).
const AUTOMAP_COLOURS: u64 = 5;

/// The script and the browser it drives, once the npm packages are installed; or a failure
/// that says what to install.
fn check_prerequisites() -> (PathBuf, PathBuf) {
    let chromium = CHROMIUM_NAMES
        .iter()
        .find_map(|name| npm::find_on_path(name))
        .unwrap_or_else(|| {
            panic!(
                "none of {CHROMIUM_NAMES:?} is on PATH: the browser test needs Chromium \
                 (`apt-get install chromium`) or Chrome"
            )
        });
    let harness = dosbox_x::harness_dir();
    npm::ensure_installed(&harness).unwrap_or_else(|error| panic!("{error}"));
    web::js_dos_dist().unwrap_or_else(|error| panic!("{error}"));
    (harness.join("play-in-browser.mjs"), chromium)
}

/// Each scene's hash on the host core, from the pack the EXE carries.
fn host_scene_hashes(pack_bytes: &[u8]) -> BTreeMap<String, u32> {
    scene_hashes::host_scene_hashes(pack_bytes)
        .expect("the built pack renders its scenes")
        .into_iter()
        .map(|(name, hash)| (name.to_owned(), hash))
        .collect()
}

/// The `scene NAME hash=HEX` lines of SELFTEST.TXT, and its `result=` value.
fn parse_selftest(text: &str) -> (BTreeMap<String, u32>, Option<&str>) {
    let mut scenes = BTreeMap::new();
    let mut result = None;
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix("scene ") {
            let (name, hash) = rest.split_once(" hash=").expect("scene NAME hash=HEX");
            let hash = u32::from_str_radix(hash, 16).expect("a hex hash");
            scenes.insert(name.to_owned(), hash);
        } else if let Some(value) = line.strip_prefix("result=") {
            result = Some(value);
        }
    }
    (scenes, result)
}

/// A number in the script's report.
fn number(value: &Value) -> f64 {
    value
        .as_f64()
        .unwrap_or_else(|| panic!("not a number: {value}"))
}

/// Checks that the player's canvas is a 4:3 area inside the window, its pixels scaled
/// crisply, and returns its width.
fn assert_four_by_three(layout: &Value) -> f64 {
    let canvas = &layout["canvas"];
    let (width, height) = (number(&canvas["width"]), number(&canvas["height"]));
    assert!(
        (width * 3.0 - height * 4.0).abs() <= 4.0,
        "the game is not 4:3: {layout}"
    );
    let window = &layout["window"];
    assert!(
        width <= number(&window["width"]) && height <= number(&window["height"]),
        "the game does not fit the window: {layout}"
    );
    assert_eq!(layout["imageRendering"], "pixelated", "{layout}");
    width
}

/// A frame summary's field as a number.
fn field(frame: &Value, name: &str) -> u64 {
    frame[name]
        .as_u64()
        .unwrap_or_else(|| panic!("frame summary without {name}: {frame}"))
}

#[test]
fn the_page_plays_the_game_in_headless_chromium() {
    let (script, chromium) = check_prerequisites();
    let built = exe::build_exe().unwrap_or_else(|error| panic!("cannot build the EXE: {error}"));
    let scratch = Path::new(env!("CARGO_TARGET_TMPDIR")).join("web-page");
    let _ = std::fs::remove_dir_all(&scratch); // an earlier run's, if any
    let site = scratch.join("site");
    let profile = scratch.join("profile");
    let screenshot = scratch.join("browser.png");
    std::fs::create_dir_all(&profile).unwrap();
    web::build_site(&built.bytes, &site).unwrap_or_else(|error| panic!("{error}"));
    let server = StaticServer::bind(&site, 0).unwrap_or_else(|error| panic!("{error}"));
    let address = server.address().unwrap();
    server.spawn();

    let (node, _) = npm::node().unwrap_or_else(|error| panic!("{error}"));
    let output = Command::new(node)
        .arg(&script)
        .args(["--url", &format!("http://{address}/")])
        .arg("--chromium")
        .arg(&chromium)
        .arg("--profile")
        .arg(&profile)
        .arg("--screenshot")
        .arg(&screenshot)
        .args(["--timeout-ms", &SCRIPT_TIMEOUT_MS.to_string()])
        .output()
        .unwrap_or_else(|error| panic!("cannot start {}: {error}", node.display()));
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "the browser script failed ({})\n{stderr}",
        output.status
    );
    let json = stdout
        .lines()
        .find_map(|line| line.strip_prefix("@@magic-rays-browser "))
        .unwrap_or_else(|| panic!("the browser script printed no result\n{stdout}\n{stderr}"));
    let seen: Value = serde_json::from_str(json).expect("the result is JSON");
    let frames = &seen["frames"];
    let hash = |name: &str| field(&frames[name], "hash");
    let view_colours = |name: &str| field(&frames[name], "viewColours");

    // The title: the game in mode 13h, not a blank screen.
    let title = &frames["title"];
    assert_eq!(
        (field(title, "width"), field(title, "height")),
        (WIDTH as u64, HEIGHT as u64),
        "{title}"
    );
    assert!(field(title, "colours") > 1, "a blank title: {title}");
    // The game's area: 4:3, as wide as the page allows, smaller in a smaller window, and
    // the whole screen (still 4:3) after the fullscreen button.
    let layouts = &seen["layouts"];
    let large = assert_four_by_three(&layouts["large"]);
    let small = assert_four_by_three(&layouts["small"]);
    assert_eq!(
        large,
        number(&layouts["large"]["window"]["width"]),
        "{layouts}"
    );
    assert!(
        small < large,
        "the game does not scale with the window: {layouts}"
    );
    let fullscreen = &seen["fullscreen"];
    assert_eq!(fullscreen["element"], "screen", "{fullscreen}");
    let full_width = assert_four_by_three(&fullscreen["layout"]);
    assert_eq!(
        full_width,
        number(&fullscreen["layout"]["window"]["width"]),
        "{fullscreen}"
    );

    // Enter: level 1's view once its name has gone, a rendered scene of many shades.
    assert_ne!(hash("level"), hash("title"), "Enter changed nothing");
    assert!(view_colours("still") > 2 * AUTOMAP_COLOURS, "{frames}");
    // With no key held the frame stays; held keys move and turn the view.
    assert_eq!(
        hash("still"),
        hash("stillAgain"),
        "the view moves by itself"
    );
    assert_ne!(hash("walked"), hash("stillAgain"), "Up held: no step");
    assert_ne!(hash("turned"), hash("walked"), "Left held: no turn");
    // Tab held: the automap's few flat colours over the view; released: the view again.
    assert!(
        view_colours("automap") <= AUTOMAP_COLOURS,
        "Tab held but no automap: {frames}"
    );
    assert_eq!(
        hash("afterAutomap"),
        hash("turned"),
        "the view after the automap"
    );
    // F11: the frame-rate counter; F12: a screenshot file in the emulator's C:.
    assert_ne!(
        hash("frameRate"),
        hash("afterAutomap"),
        "F11 did not reach the game"
    );
    let files: Vec<&str> = seen["filesAfterF12"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        files
            .iter()
            .any(|name| name.starts_with("SHOT") && name.ends_with(".BMP")),
        "F12 saved no SHOTnnnn.BMP: {files:?}"
    );
    // The keys the browser would take for itself were kept from it.
    for key in ["Tab", "F11", "F12", "ControlLeft"] {
        let kept = seen["keysSeen"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|event| event["code"] == key)
            .map(|event| event["prevented"].as_bool() == Some(true))
            .collect::<Vec<_>>();
        assert!(
            !kept.is_empty() && kept.iter().all(|&prevented| prevented),
            "{key} reached the browser: {}",
            seen["keysSeen"]
        );
    }

    // /selftest in the page: a pass, and every scene as the host core renders it.
    let report = seen["selftest"].as_str().expect("SELFTEST.TXT's text");
    let (scenes, result) = parse_selftest(report);
    assert_eq!(result, Some("pass"), "{report}");
    assert_eq!(scenes, host_scene_hashes(&built.pack), "{report}");

    // Every request stayed on 127.0.0.1, and the requests were seen at all.
    assert_eq!(
        seen["outside"],
        Value::Array(Vec::new()),
        "requests left 127.0.0.1"
    );
    let requests = seen["requests"].to_string();
    for wanted in [
        web::PLAY_BUNDLE,
        web::SELFTEST_BUNDLE,
        "wdosbox.wasm",
        "wlibzip.wasm",
    ] {
        assert!(
            requests.contains(wanted),
            "no request for {wanted}: {requests}"
        );
    }
    assert_eq!(
        seen["pageErrors"],
        Value::Array(Vec::new()),
        "errors in the page"
    );

    let readme_picture = project_root().join("tests/screenshots/browser.png");
    std::fs::copy(&screenshot, &readme_picture).expect("save the screenshot for the README");
    eprintln!(
        "the browser part took {} ms; the page's screenshot is {}",
        seen["elapsedMs"],
        readme_picture.display()
    );
}
