//! Node and the project's locked npm packages, installed with `npm ci` the first time they
//! are needed.
//!
//! Two folders hold a `package.json` and the `package-lock.json` that pins it: `tests/node`
//! (the Node harnesses: `emulators`, which carries DOSBox and DOSBox-X in WebAssembly, and
//! `puppeteer-core`) and `tools/web` (the js-dos player the web page ships). A fresh clone
//! has neither `node_modules`; whatever needs one calls [`ensure_installed`], which runs
//! `npm ci` in that folder when a dependency of its `package.json` is missing, and says so on
//! stderr ([`crate::progress::notice`], which `cargo test` shows too). A lock file beside the
//! package (`.npm-ci.lock`, held with [`std::fs::File::lock`]) makes threads and processes
//! that ask at once wait for one install. [`node`] finds Node and checks its version, so a
//! machine without it fails saying what to install.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::Instant;

use crate::progress::notice;

/// The oldest Node the harnesses run on (`engines` in tests/node/package.json).
pub const OLDEST_NODE: u32 = 20;
/// What to install where Node is missing or too old.
pub const INSTALL_NODE: &str = "install Node.js 20 or later with npm (Debian: `apt-get install nodejs npm`; \
     elsewhere: https://nodejs.org)";
/// The lock file an install holds, in the package's folder.
const LOCK_FILE: &str = ".npm-ci.lock";

/// The first file named `program` (with the platform's executable suffix) in a PATH folder.
pub fn find_on_path(program: &str) -> Option<PathBuf> {
    let name = format!("{program}{}", std::env::consts::EXE_SUFFIX);
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|folder| folder.join(&name))
        .find(|candidate| candidate.is_file())
}

/// Node on PATH, checked once a process to be [`OLDEST_NODE`] or later, and its version.
pub fn node() -> Result<&'static (PathBuf, String), String> {
    static NODE: OnceLock<Result<(PathBuf, String), String>> = OnceLock::new();
    NODE.get_or_init(find_node).as_ref().map_err(Clone::clone)
}

fn find_node() -> Result<(PathBuf, String), String> {
    let node = find_on_path("node").ok_or_else(|| {
        format!("`node` is not on PATH: the emulators run in Node; {INSTALL_NODE}")
    })?;
    let output = Command::new(&node)
        .arg("--version")
        .output()
        .map_err(|error| format!("cannot run {}: {error}", node.display()))?;
    let version = String::from_utf8_lossy(&output.stdout).trim().to_owned();
    let major = version
        .strip_prefix('v')
        .and_then(|rest| rest.split('.').next())
        .and_then(|major| major.parse::<u32>().ok())
        .ok_or_else(|| format!("{} --version printed {version:?}", node.display()))?;
    if major < OLDEST_NODE {
        return Err(format!(
            "{} is Node {version}, older than {OLDEST_NODE}: {INSTALL_NODE}",
            node.display()
        ));
    }
    Ok((node, version))
}

/// The dependencies named in `folder`'s `package.json` that its `node_modules` lacks.
fn missing_dependencies(folder: &Path) -> Result<Vec<String>, String> {
    let manifest = folder.join("package.json");
    let text = std::fs::read_to_string(&manifest)
        .map_err(|error| format!("cannot read {}: {error}", manifest.display()))?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .map_err(|error| format!("{} is not JSON: {error}", manifest.display()))?;
    let dependencies = json["dependencies"]
        .as_object()
        .ok_or_else(|| format!("{} has no dependencies", manifest.display()))?;
    Ok(dependencies
        .keys()
        .filter(|name| {
            !folder
                .join("node_modules")
                .join(name.as_str())
                .join("package.json")
                .is_file()
        })
        .cloned()
        .collect())
}

/// Installs `folder`'s locked npm packages with `npm ci` unless all its dependencies are
/// there already. npm's own output goes to stderr.
pub fn ensure_installed(folder: &Path) -> Result<(), String> {
    if missing_dependencies(folder)?.is_empty() {
        return Ok(());
    }
    node()?;
    let lock_path = folder.join(LOCK_FILE);
    let lock = File::create(&lock_path)
        .map_err(|error| format!("cannot create {}: {error}", lock_path.display()))?;
    lock.lock()
        .map_err(|error| format!("cannot lock {}: {error}", lock_path.display()))?;
    // Another thread or process may have installed them while this one waited.
    let missing = missing_dependencies(folder)?;
    if missing.is_empty() {
        return Ok(());
    }
    let npm = find_on_path("npm")
        .ok_or_else(|| format!("`npm` is not on PATH (Node is, without npm): {INSTALL_NODE}"))?;
    let shown = shown_path(folder);
    notice(&format!(
        "npm: {shown}/node_modules lacks {}: installing the locked packages \
         (npm ci --prefix {shown})",
        missing.join(", ")
    ));
    let started = Instant::now();
    let status = Command::new(&npm)
        .args(["ci", "--no-audit", "--no-fund", "--prefix"])
        .arg(folder)
        .stdin(Stdio::null())
        .stdout(std::io::stderr())
        .status()
        .map_err(|error| format!("cannot run {}: {error}", npm.display()))?;
    if !status.success() {
        return Err(format!(
            "`npm ci --prefix {shown}` failed ({status}); npm needs the registry \
             (registry.npmjs.org) or its cache for the packages of {shown}/package-lock.json"
        ));
    }
    let still_missing = missing_dependencies(folder)?;
    if !still_missing.is_empty() {
        return Err(format!(
            "`npm ci --prefix {shown}` left out {}",
            still_missing.join(", ")
        ));
    }
    notice(&format!(
        "npm: installed {shown}/node_modules in {:.1} s",
        started.elapsed().as_secs_f64()
    ));
    Ok(())
}

/// `folder` relative to the project's root when it is inside it (`tests/node`).
fn shown_path(folder: &Path) -> String {
    let root = crate::exe::project_root();
    let folder = folder
        .canonicalize()
        .unwrap_or_else(|_| folder.to_path_buf());
    let root = root.canonicalize().unwrap_or(root);
    folder
        .strip_prefix(&root)
        .unwrap_or(&folder)
        .display()
        .to_string()
}
