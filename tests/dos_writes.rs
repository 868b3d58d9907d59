//! Files written on a full disk, a `/record` name DOS refuses, and the breaks kept out.
//!
//! `/record` plays until a key ends the level, so its runs are in DOSBox-X, which can press
//! Esc: a demo with no free cluster for its bytes, and a demo that fits the last free
//! cluster with no room left for `STATE.TXT` after it.
//!
//! A full disk is a FAT12 floppy image mounted as D: (DOSBox 0.74's `mount -freesize` only
//! changes the free space DOS reports; writes to a folder never run out), with every cluster
//! but a few marked bad. The program runs from C: with D: as its current drive; whatever it
//! writes must fail with exit code 8 and leave no file, whole or partial, under any name.
//! DOSBox 0.74 claims to have written a file's first bytes when the disk has no cluster at
//! all left for them, so the reports smaller than a cluster meet a root directory that is
//! full instead (every entry an empty file), and creating them fails.

mod common;

use common::built;
use magic_rays_tools::dosbox::{self, Outcome, Run, scratch_dir};
use magic_rays_tools::dosbox_x::{KeyAction, KeyEvent, Request, glfw};
use magic_rays_tools::packer;

/// Bytes in a sector of the image.
const SECTOR: usize = 512;
/// The 360 KiB floppy: sectors in all, in the FAT, in the root directory, and clusters.
const SECTORS: usize = 720;
const FAT_SECTORS: usize = 2;
const ROOT_SECTORS: usize = 7;
const CLUSTERS: usize = 354;

/// Root directory entries of the image.
const ROOT_ENTRIES: usize = ROOT_SECTORS * SECTOR / 32;

/// Where a disk runs out.
#[derive(Clone, Copy)]
enum Full {
    /// All clusters but this many (of 1 KiB) are bad.
    FreeKib(usize),
    /// One cluster free, but the root directory is full of empty files.
    RootDirectory,
}

/// The name of the `n`th empty file of a full root directory.
fn filler_name(n: usize) -> String {
    format!("FILL{n:04}TXT")
}

/// A 360 KiB FAT12 floppy image that is full as `full` says.
fn nearly_full_floppy(full: Full) -> Vec<u8> {
    let free = match full {
        Full::FreeKib(free) => free,
        Full::RootDirectory => 1,
    };
    let mut image = vec![0u8; SECTORS * SECTOR];
    let boot = &mut image[..SECTOR];
    boot[..3].copy_from_slice(&[0xEB, 0x3C, 0x90]);
    boot[3..11].copy_from_slice(b"MAGICRAY");
    let bpb: [(usize, u16); 8] = [
        (11, SECTOR as u16),
        (14, 1),   // reserved sectors
        (17, 112), // root entries
        (19, SECTORS as u16),
        (22, FAT_SECTORS as u16),
        (24, 9), // sectors a track
        (26, 2), // heads
        (28, 0), // hidden sectors
    ];
    for (offset, value) in bpb {
        boot[offset..offset + 2].copy_from_slice(&value.to_le_bytes());
    }
    boot[13] = 2; // sectors a cluster
    boot[16] = 2; // FATs
    boot[21] = 0xFD; // media: 360 KiB
    boot[510..].copy_from_slice(&[0x55, 0xAA]);
    let mut fat = vec![0u8; FAT_SECTORS * SECTOR];
    let mut set = |cluster: usize, value: u16| {
        let at = cluster * 3 / 2;
        let pair = u16::from_le_bytes([fat[at], fat[at + 1]]);
        let pair = if cluster.is_multiple_of(2) {
            pair & 0xF000 | value
        } else {
            pair & 0x000F | value << 4
        };
        fat[at..at + 2].copy_from_slice(&pair.to_le_bytes());
    };
    set(0, 0xFFD);
    set(1, 0xFFF);
    for cluster in 2 + free..2 + CLUSTERS {
        set(cluster, 0xFF7);
    }
    for copy in 0..2 {
        let start = SECTOR * (1 + copy * FAT_SECTORS);
        image[start..start + fat.len()].copy_from_slice(&fat);
    }
    if let Full::RootDirectory = full {
        let start = SECTOR * (1 + 2 * FAT_SECTORS);
        for n in 0..ROOT_ENTRIES {
            let entry = &mut image[start + n * 32..start + n * 32 + 32];
            entry[..11].copy_from_slice(filler_name(n).as_bytes());
            entry[11] = 0x20; // archive
        }
    }
    image
}

/// The names in the image's root directory (deleted entries left out).
fn root_names(image: &[u8]) -> Vec<String> {
    let start = SECTOR * (1 + 2 * FAT_SECTORS);
    image[start..start + ROOT_SECTORS * SECTOR]
        .chunks(32)
        .take_while(|entry| entry[0] != 0)
        .filter(|entry| entry[0] != 0xE5)
        .map(|entry| String::from_utf8_lossy(&entry[..11]).into_owned())
        .collect()
}

/// Runs MAGICRAY.EXE (from C:) with `args` on a floppy full as `full` says as D:, the
/// current drive, with `files` on C:; returns the names left in D:'s root directory (the
/// fillers of a full one left out).
fn run_on_full_disk(args: &str, full: Full, files: &[(&str, Vec<u8>)]) -> (Outcome, Vec<String>) {
    let mut run = Run::new("C:\\MAGICRAY.EXE", Vec::new(), args);
    run.files = vec![
        ("MAGICRAY.EXE".into(), built().bytes.clone()),
        ("FULL.IMG".into(), nearly_full_floppy(full)),
    ];
    run.files.extend(
        files
            .iter()
            .map(|(name, bytes)| (name.to_string(), bytes.clone())),
    );
    run.before = vec![
        "IMGMOUNT D C:\\FULL.IMG -t floppy >C:\\MOUNT.TXT".into(),
        "D:".into(),
    ];
    // DOSBox writes the image through a buffered file and keeps its last sector in the buffer
    // until the disk is used again (IMGMOUNT -u does not close the file): the native DOSBox
    // flushes it as it exits, but the emulators in Node hand over C:'s files while they still
    // run. Listing D: makes the buffer go to the image first.
    run.after = vec![
        "DIR D:\\ >NUL".into(),
        "C:".into(),
        "IMGMOUNT -u D >NUL".into(),
    ];
    run.timeout = std::time::Duration::from_secs(120);
    let outcome = dosbox::run(&run).unwrap_or_else(|e| panic!("the run of `{args}` failed {e}"));
    let image = outcome
        .files
        .get("FULL.IMG")
        .unwrap_or_else(|| panic!("the image is gone"));
    let fillers: Vec<String> = (0..ROOT_ENTRIES).map(filler_name).collect();
    let names = root_names(image)
        .into_iter()
        .filter(|name| !fillers.contains(name))
        .collect();
    (outcome, names)
}

/// A run that must fail to write: exit code 8, its message, and nothing left on D:.
fn assert_refused(args: &str, full: Full, files: &[(&str, Vec<u8>)]) {
    let (outcome, names) = run_on_full_disk(args, full, files);
    let mount = outcome
        .files
        .get("MOUNT.TXT")
        .map(|b| String::from_utf8_lossy(b).into_owned());
    assert_eq!(
        outcome.exit_code, 8,
        "`{args}`: {}; mount: {mount:?}; files on D: {names:?}",
        outcome.stdout
    );
    assert!(
        outcome.stdout.contains("MAGICRAY: cannot"),
        "`{args}`: {}",
        outcome.stdout
    );
    assert!(names.is_empty(), "`{args}` left {names:?} on the full disk");
}

fn level_one_demo() -> Vec<u8> {
    std::fs::read(packer::assets_dir().join("demos/level1.dem")).unwrap()
}

#[test]
fn the_floppy_image_has_room_for_what_fits_and_keeps_it() {
    // The harness itself: a run that writes little on 4 KiB free writes its file whole.
    let (outcome, names) = run_on_full_disk("/probe", Full::FreeKib(4), &[]);
    assert_eq!(outcome.exit_code, 0, "{}", outcome.stdout);
    assert_eq!(names, vec!["PROBE   TXT".to_string()]);
}

#[test]
fn play_txt_on_a_full_disk_fails_with_code_8_and_leaves_no_file() {
    assert_refused(
        "/play C:\\LEVEL1.DEM /nosound",
        Full::FreeKib(1),
        &[("LEVEL1.DEM", level_one_demo())],
    );
}

#[test]
fn timedemo_txt_on_a_full_disk_fails_with_code_8_and_leaves_no_file() {
    assert_refused(
        "/timedemo C:\\LEVEL1.DEM /nosound",
        Full::FreeKib(1),
        &[("LEVEL1.DEM", level_one_demo())],
    );
}

#[test]
fn a_screenshot_on_a_full_disk_fails_with_code_8_and_leaves_no_file() {
    assert_refused("/shot /nosound", Full::FreeKib(4), &[]);
}

#[test]
fn selftest_probe_and_bench_reports_on_a_full_disk_fail_with_code_8_and_leave_no_file() {
    assert_refused("/selftest", Full::FreeKib(1), &[]);
    assert_refused("/probe", Full::RootDirectory, &[]);
    assert_refused("/bench", Full::RootDirectory, &[]);
}

#[test]
fn a_recording_dos_cannot_create_is_refused_before_play() {
    // Without a keyboard nothing would end a level: a run that plays times out.
    let outcome = common::run_game("/record NODIR\\RUN.DEM /nosound", &[]);
    assert_eq!(outcome.exit_code, 8, "{}", outcome.stdout);
    assert!(
        outcome.stdout.contains("cannot create the recording"),
        "{}",
        outcome.stdout
    );
}

/// `/record RUN.DEM` in DOSBox-X on a floppy full as `full` says as D:, the current drive,
/// Esc pressed `esc_at_ms` after the start: the exit code, what the game printed (and the
/// console) and the names left on D: (the fillers of a full directory left out).
fn record_on_full_disk(full: Full, esc_at_ms: u32) -> (u8, String, Vec<String>) {
    let dir = scratch_dir("record_full").unwrap();
    std::fs::write(dir.join("MAGICRAY.EXE"), &built().bytes).unwrap();
    std::fs::write(
        dir.join("GO.BAT"),
        "IMGMOUNT D C:\\FULL.IMG -t floppy\r\nD:\r\n\
         C:\\MAGICRAY.EXE /record RUN.DEM /nosound >C:\\OUT.TXT\r\n\
         IF ERRORLEVEL 9 GOTO OTHER\r\nIF ERRORLEVEL 8 GOTO EIGHT\r\n\
         :OTHER\r\nECHO other >C:\\RC.TXT\r\nGOTO END\r\n\
         :EIGHT\r\nECHO 8 >C:\\RC.TXT\r\n:END\r\nDIR D:\\ >NUL\r\nC:\r\nIMGMOUNT -u D\r\n",
    )
    .unwrap();
    let mut request = Request::new(&dir, "CALL GO.BAT");
    request.timeout = std::time::Duration::from_millis(u64::from(esc_at_ms) + 45_000);
    request.keys = vec![KeyEvent {
        at_ms: esc_at_ms,
        key: glfw::ESCAPE,
        action: KeyAction::Press,
    }];
    // Each run from the same nearly full floppy (a crash of the emulator runs once more).
    let outcome = common::run_dosbox_x(&request, || {
        std::fs::write(dir.join("FULL.IMG"), nearly_full_floppy(full)).unwrap();
    });
    let read = |name: &str| std::fs::read(dir.join(name)).unwrap_or_default();
    let code = String::from_utf8_lossy(&read("RC.TXT")).trim().to_string();
    // The batch file writes 8 for exit code 8 and `other` for anything else (DOSBox-X's
    // shell truncates a redirection's file even when its IF is false, hence the GOTOs).
    let exit_code = code.parse().unwrap_or(255);
    let printed = format!(
        "printed {:?}; the console: {}",
        String::from_utf8_lossy(&read("OUT.TXT")),
        outcome.stdout
    );
    let image = read("FULL.IMG");
    let fillers: Vec<String> = (0..ROOT_ENTRIES).map(filler_name).collect();
    let names = root_names(&image)
        .into_iter()
        .filter(|name| !fillers.contains(name))
        .collect();
    assert!(!image.is_empty(), "the image came back: {}", outcome.stdout);
    let _ = std::fs::remove_dir_all(&dir);
    (exit_code, printed, names)
}

#[test]
fn a_recording_with_no_room_for_its_bytes_fails_with_code_8_and_leaves_no_file() {
    // No free cluster at all: the demo's file is created, and its first write comes back
    // short (DOSBox-X counts it right; the play time does not matter, so neither does the
    // host's load).
    let (exit_code, printed, names) = record_on_full_disk(Full::FreeKib(0), 6_000);
    assert_eq!(exit_code, 8, "{printed}");
    assert!(printed.contains("cannot write the recording"), "{printed}");
    assert!(names.is_empty(), "left {names:?} on the full disk");
}

#[test]
fn a_state_with_no_room_after_its_recording_fails_with_code_8_and_leaves_no_state_file() {
    // Four seconds of play or so (at most 420 tics): the demo fits the one free KiB;
    // STATE.TXT finds no room.
    let (exit_code, printed, names) = record_on_full_disk(Full::FreeKib(1), 6_000);
    assert_eq!(exit_code, 8, "{printed}");
    assert!(printed.contains("cannot write a report file"), "{printed}");
    assert_eq!(
        names,
        vec!["RUN     DEM".to_string()],
        "the demo, whole, and nothing else"
    );
}
