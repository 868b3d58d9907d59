//! `tools web`: the game in a web page, played in the browser through the js-dos player.
//!
//! [`build_site`] writes a folder a static web server can serve as it is (`target/web/`):
//! - the page (`index.html`, `page.js`, `page.css` from `tools/web/`), which starts the player on
//!   the play bundle, or on the self-test bundle when its address ends in `?selftest`;
//! - the player: the files of the npm package `js-dos` (pinned in `tools/web/package-lock.json`,
//!   installed with `npm ci --prefix tools/web` when it is missing, [`crate::npm`]) that the
//!   page loads, and only those: the player itself, its DOSBox core and its zip library;
//! - two bundles (`.jsdos`, stored zips of `MAGICRAY.EXE` and `.jsdos/dosbox.conf`):
//!   `magicray.jsdos` starts the game at a 386DX-40's speed with the PC speaker on,
//!   `selftest.jsdos` runs `MAGICRAY /selftest` as fast as the emulator goes;
//! - the licences of what it ships (`licences/`: js-dos is GPL-2.0, and where its source is),
//!   and the README, which the page's help links to.
//!
//! The page asks no other server for anything: the player's `pathPrefix` is the page's own
//! copy. `tools web --serve [PORT]` then serves the folder on 127.0.0.1
//! ([`crate::static_server`]); `tools play` on a machine without DOSBox builds it, serves it
//! and opens it in the user's browser ([`play_in_browser`]).

use std::fmt;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::exe::{self, project_root};
use crate::npm;
use crate::static_server::StaticServer;
use crate::stored_zip::StoredZip;

/// The play bundle's name in the site.
pub const PLAY_BUNDLE: &str = "magicray.jsdos";
/// The self-test bundle's name in the site.
pub const SELFTEST_BUNDLE: &str = "selftest.jsdos";
/// The page's own files, in `tools/web/`.
const PAGE_FILES: [&str; 3] = ["index.html", "page.js", "page.css"];
/// The files of the js-dos package the page loads, relative to its `dist/`; they go to
/// `js-dos/` in the site. The DOSBox-X core (8 MB) and the networking and file-explorer
/// parts are left out: the page uses none of them.
const PLAYER_FILES: [&str; 7] = [
    "js-dos.js",
    "js-dos.css",
    "emulators/emulators.js",
    "emulators/wdosbox.js",
    "emulators/wdosbox.wasm",
    "emulators/wlibzip.js",
    "emulators/wlibzip.wasm",
];
/// The port `tools web --serve` and `tools play` serve on unless told otherwise (the
/// `--serve` flag spells it out too).
pub const DEFAULT_PORT: u16 = 8000;
/// The name the EXE has in the bundles.
const EXE_NAME: &str = "MAGICRAY.EXE";

/// The arguments of `tools web`.
#[derive(Debug, clap::Args)]
pub struct WebArgs {
    /// After building, serve target/web on 127.0.0.1:PORT (8000 when no PORT is given)
    #[arg(long, value_name = "PORT", num_args = 0..=1, default_missing_value = "8000")]
    pub serve: Option<u16>,
}

/// Which program a bundle runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bundle {
    /// The game, for a player: a 386DX-40's speed, the PC speaker on.
    Play,
    /// `MAGICRAY /selftest` as fast as the emulator goes; it writes `SELFTEST.TXT`.
    SelfTest,
}

impl Bundle {
    /// The bundle's file name in the site.
    pub fn file_name(self) -> &'static str {
        match self {
            Bundle::Play => PLAY_BUNDLE,
            Bundle::SelfTest => SELFTEST_BUNDLE,
        }
    }

    /// The bundle's `.jsdos/dosbox.conf`.
    ///
    /// The normal core with `cycles=fixed 8000` runs the game as DOSBox 0.74 does at the
    /// bench's setting (docs/speed.md: 70 fps over the bench path), so a player sees the
    /// speed the game was measured at; without a `cycles` line the emulator would run
    /// 3000 cycles, less than half of that. The self-test measures nothing and runs at
    /// `max`.
    pub fn dosbox_conf(self) -> String {
        let (cycles, command) = match self {
            Bundle::Play => ("fixed 8000", "MAGICRAY"),
            Bundle::SelfTest => ("max", "MAGICRAY /selftest"),
        };
        format!(
            "# Magic Rays in js-dos: {what}.\n\
             [cpu]\ncore=normal\ncputype=386\ncycles={cycles}\n\
             [mixer]\nnosound=false\n\
             [speaker]\npcspeaker=true\n\
             [autoexec]\n@echo off\nmount c .\nc:\n{command}\n",
            what = match self {
                Bundle::Play => "the game at a 386DX-40's speed, the PC speaker on",
                Bundle::SelfTest => "the self-test, as fast as the emulator goes",
            },
        )
    }

    /// The bundle: a stored zip of the EXE and the conf.
    pub fn zip(self, exe: &[u8]) -> Result<Vec<u8>, String> {
        let mut zip = StoredZip::new();
        zip.add(EXE_NAME, exe)?;
        zip.add(".jsdos/dosbox.conf", self.dosbox_conf().as_bytes())?;
        zip.finish()
    }
}

/// The folder of the page's sources and its npm package (`tools/web/`).
pub fn web_dir() -> PathBuf {
    project_root().join("tools/web")
}

/// Where `tools web` writes the site.
pub fn site_dir() -> PathBuf {
    project_root().join("target/web")
}

/// The npm package's `dist/` folder, installed from the lockfile first if it is missing.
pub fn js_dos_dist() -> Result<PathBuf, String> {
    npm::ensure_installed(&web_dir())?;
    let dist = web_dir().join("node_modules/js-dos/dist");
    if dist.join("js-dos.js").is_file() {
        Ok(dist)
    } else {
        Err(format!(
            "the npm package js-dos is not installed in {}: run `npm ci --prefix tools/web`",
            web_dir().display()
        ))
    }
}

/// The size of a written site.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SiteSize {
    /// How many files.
    pub files: usize,
    /// Their bytes.
    pub bytes: u64,
    /// Their bytes gzipped one by one, as a server compressing them would send them.
    pub gzipped: u64,
}

impl fmt::Display for SiteSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} files, {} bytes ({:.1} MB; {} bytes gzipped, {:.1} MB)",
            self.files,
            self.bytes,
            self.bytes as f64 / 1e6,
            self.gzipped,
            self.gzipped as f64 / 1e6
        )
    }
}

/// Writes the site for `exe` into `out` (emptied first) and returns its size.
pub fn build_site(exe: &[u8], out: &Path) -> Result<SiteSize, String> {
    let dist = js_dos_dist()?;
    if out.exists() {
        std::fs::remove_dir_all(out)
            .map_err(|error| format!("cannot empty {}: {error}", out.display()))?;
    }
    let web = web_dir();
    let mut site = Site::new(out);
    for name in PAGE_FILES {
        site.copy(&web.join(name), name)?;
    }
    for name in PLAYER_FILES {
        site.copy(&dist.join(name), &format!("js-dos/{name}"))?;
    }
    for bundle in [Bundle::Play, Bundle::SelfTest] {
        site.write(bundle.file_name(), &bundle.zip(exe)?)?;
    }
    site.copy(&project_root().join("README.md"), "README.md")?;
    site.copy(&web.join("licences/README.md"), "licences/README.md")?;
    site.copy(
        &web.join("licences/GPL-2.0.txt"),
        "licences/js-dos-GPL-2.0.txt",
    )?;
    site.copy(
        &project_root().join("tools/assets/LICENSE-ART.md"),
        "licences/LICENSE-ART.md",
    )?;
    for (package, licence) in bundled_library_licences(&web.join("node_modules"))? {
        site.copy(&licence, &format!("licences/npm/{package}.txt"))?;
    }
    Ok(site.size)
}

/// The licence file of every npm package installed beside js-dos (its dependencies, which
/// its `js-dos.js` bundles), named by package (`@reduxjs/toolkit` as `reduxjs-toolkit`).
/// Type declarations (`@types/...`) ship no code and are left out.
fn bundled_library_licences(modules: &Path) -> Result<Vec<(String, PathBuf)>, String> {
    let mut packages = Vec::new();
    for entry in read_dir(modules)? {
        let name = file_name(&entry);
        if name.starts_with('.') || name == "js-dos" || name == "@types" {
            continue;
        }
        if let Some(scope) = name.strip_prefix('@') {
            for scoped in read_dir(&entry)? {
                packages.push((format!("{scope}-{}", file_name(&scoped)), scoped));
            }
        } else {
            packages.push((name, entry));
        }
    }
    let mut licences = Vec::new();
    for (package, folder) in packages {
        let licence = read_dir(&folder)?
            .into_iter()
            .find(|file| file_name(file).to_ascii_lowercase().starts_with("licen"))
            .ok_or_else(|| {
                format!(
                    "the npm package in {} has no licence file",
                    folder.display()
                )
            })?;
        licences.push((package, licence));
    }
    licences.sort();
    Ok(licences)
}

/// A folder's entries, sorted.
fn read_dir(folder: &Path) -> Result<Vec<PathBuf>, String> {
    let mut entries = std::fs::read_dir(folder)
        .and_then(|entries| {
            entries
                .map(|entry| entry.map(|entry| entry.path()))
                .collect::<Result<Vec<_>, _>>()
        })
        .map_err(|error| format!("cannot list {}: {error}", folder.display()))?;
    entries.sort();
    Ok(entries)
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|name| name.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The site being written, and its size so far.
struct Site {
    root: PathBuf,
    size: SiteSize,
}

impl Site {
    fn new(root: &Path) -> Self {
        Self {
            root: root.to_path_buf(),
            size: SiteSize {
                files: 0,
                bytes: 0,
                gzipped: 0,
            },
        }
    }

    fn copy(&mut self, from: &Path, to: &str) -> Result<(), String> {
        let bytes = std::fs::read(from)
            .map_err(|error| format!("cannot read {}: {error}", from.display()))?;
        self.write(to, &bytes)
    }

    fn write(&mut self, to: &str, bytes: &[u8]) -> Result<(), String> {
        let path = self.root.join(to);
        if let Some(folder) = path.parent() {
            std::fs::create_dir_all(folder)
                .map_err(|error| format!("cannot create {}: {error}", folder.display()))?;
        }
        std::fs::write(&path, bytes)
            .map_err(|error| format!("cannot write {}: {error}", path.display()))?;
        self.size.files += 1;
        self.size.bytes += bytes.len() as u64;
        self.size.gzipped += gzipped_len(bytes)?;
        Ok(())
    }
}

/// The length of `bytes` gzipped at the default level.
fn gzipped_len(bytes: &[u8]) -> Result<u64, String> {
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    encoder
        .write_all(bytes)
        .and_then(|()| encoder.finish())
        .map(|gzipped| gzipped.len() as u64)
        .map_err(|error| format!("gzip: {error}"))
}

/// `tools web`: build the EXE and the site, print its size, and serve it if asked.
pub fn cli(args: WebArgs) -> Result<(), String> {
    let built = exe::build_exe()?;
    let out = site_dir();
    let size = build_site(&built.bytes, &out)?;
    println!("{}\nwrote {}: {size}", built.sizes, out.display());
    if let Some(port) = args.serve {
        serve(StaticServer::bind(&out, port)?, false)?;
    }
    Ok(())
}

/// `tools play` without DOSBox: builds the site for `exe`, serves it on 127.0.0.1:`port`
/// (any free port when [`DEFAULT_PORT`] is taken; 0 asks for one), prints the address, and
/// opens it in the user's browser when `open` is set. Serves until the process ends.
pub fn play_in_browser(exe: &[u8], port: u16, open: bool) -> Result<(), String> {
    let out = site_dir();
    let size = build_site(exe, &out)?;
    println!("wrote {}: {size}", out.display());
    let server = match StaticServer::bind(&out, port) {
        Err(_) if port == DEFAULT_PORT => StaticServer::bind(&out, 0)?,
        bound => bound?,
    };
    serve(server, open)
}

/// Prints the server's address (the line `tools play`'s test reads), opens it in the
/// browser when asked, and answers requests.
fn serve(server: StaticServer, open: bool) -> Result<(), String> {
    let url = format!("http://{}/", server.address()?);
    println!("serving the game at {url} (Ctrl-C stops)");
    if open {
        match open_in_browser(&url) {
            Ok(opener) => println!("asked {opener} to open it in your browser"),
            Err(why) => println!("open {url} in a browser ({why})"),
        }
    }
    server.run()
}

/// Asks the desktop to open `url` in the user's browser: `open` on macOS, `start` on
/// Windows, `xdg-open` elsewhere, and there only with a display (on a text console it may
/// start a text-mode browser in this very terminal). Returns the command asked; a failure
/// it reports later is printed then.
fn open_in_browser(url: &str) -> Result<&'static str, String> {
    let (opener, args): (&'static str, Vec<&str>) = if cfg!(target_os = "macos") {
        ("open", vec![url])
    } else if cfg!(windows) {
        ("cmd", vec!["/C", "start", "", url])
    } else if std::env::var_os("DISPLAY").is_some() || std::env::var_os("WAYLAND_DISPLAY").is_some()
    {
        ("xdg-open", vec![url])
    } else {
        return Err("no display to open a browser on".to_owned());
    };
    let mut child = Command::new(opener)
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|error| format!("cannot run {opener}: {error}"))?;
    // Some openers return at once, some only when the browser closes: wait on a thread.
    let url = url.to_owned();
    std::thread::spawn(move || {
        if let Ok(status) = child.wait()
            && !status.success()
        {
            println!("{opener} failed ({status}): open {url} in a browser");
        }
    });
    Ok(opener)
}
