//! HUD tests: text drawn with the pack's font matches pictures written out by hand, the
//! status bar keeps to its rows and shows what it is given, the frame-rate counter counts,
//! and a golden frame (view, status bar, message) is kept as a PNG with its hash.
//!
//! Re-bless after a deliberate change: `MAGIC_RAYS_BLESS=1 cargo test --test core_hud --
//! --nocapture`, look at `tests/golden/hud_*.png`, paste the printed hashes below.

mod golden_check;

use magic_rays::hud::{
    self, AMMO_PANEL, FACE_PANEL, FPS_PANEL, FrameRate, GLYPH_ADVANCE, HEALTH_PANEL, HudArt,
    ICON_SIDE, ICON_TRANSPARENT, Icon, KEYS_PANEL, LEVEL_PANEL, LIVES_PANEL, PANEL_BOTTOM,
    PANEL_TOP, Panel, SCORE_PANEL, STATUS_TOP, Status, WEAPON_PANEL,
};
use magic_rays::map::Map;
use magic_rays::mock_vga::MockVga;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::raycast::NoObstacles;
use magic_rays::render::automap::{self, Seen};
use magic_rays::scenes::{self, SCENES};
use magic_rays::screen::{HEIGHT, WIDTH};
use magic_rays_tools::art::font;
use magic_rays_tools::{packer, preview};

/// FNV-1a of each golden HUD frame's 64000 pixels.
const GOLDEN: &[(&str, u32)] = &[("hud_status", 0xc3437b64), ("hud_automap", 0xb3bd6076)];

fn default_pack() -> Vec<u8> {
    packer::default_pack_bytes().expect("the default pack builds")
}

fn hud_art(pack: &Pack<&[u8]>) -> HudArt {
    let mut art = HudArt::new();
    pack.load_hud(&mut art)
        .expect("the default pack has HUD art");
    art
}

fn vga(colour: u8) -> Box<MockVga> {
    let mut vga = Box::new(MockVga::new());
    vga.fill(colour);
    vga
}

/// Rows `y0..y1`, columns `x0..x1` as text: `#` where the pixel is `ink`, `.` elsewhere.
fn picture(vga: &MockVga, x0: u16, x1: u16, y0: u16, y1: u16, ink: u8) -> Vec<String> {
    (y0..y1)
        .map(|y| {
            (x0..x1)
                .map(|x| if vga.pixel(x, y) == ink { '#' } else { '.' })
                .collect()
        })
        .collect()
}

#[test]
fn text_is_drawn_as_the_letters_look() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    let mut screen = vga(0);
    let end = hud::draw_text(&mut *screen, &art, 1, 1, b"Hi 7", 9, 1);
    assert_eq!(end, 1 + 4 * i32::from(GLYPH_ADVANCE));
    // Drawn by hand: an H, an i, a space and a 7, each 5 wide with a blank column after.
    let expected = [
        ".........................",
        ".#...#...#.........#####.",
        ".#...#.................#.",
        ".#...#..##............#..",
        ".#####...#...........#...",
        ".#...#...#..........#....",
        ".#...#...#..........#....",
        ".#...#..###.........#....",
        ".........................",
    ];
    assert_eq!(picture(&screen, 0, 25, 0, 9, 9), expected);
}

#[test]
fn every_glyph_matches_its_design_at_both_scales() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    for (number, pattern) in font::GLYPHS.iter().enumerate() {
        let character = 32 + number as u8;
        for scale in [1u16, 2] {
            let mut screen = vga(0);
            hud::draw_text(&mut *screen, &art, 10, 20, &[character], 7, scale);
            for (row, cells) in pattern.split(' ').enumerate() {
                for (column, cell) in cells.bytes().enumerate() {
                    for (dx, dy) in [(0, 0), (scale - 1, scale - 1)] {
                        let x = 10 + column as u16 * scale + dx;
                        let y = 20 + row as u16 * scale + dy;
                        let drawn = screen.pixel(x, y) == 7;
                        assert_eq!(
                            drawn,
                            cell == b'#',
                            "char {character} scale {scale} ({column}, {row})"
                        );
                    }
                }
            }
            // Nothing else is drawn: the count of pixels is the pattern's, times scale squared.
            let set = screen.pixels.iter().filter(|&&p| p == 7).count();
            let cells = pattern.bytes().filter(|&c| c == b'#').count();
            assert_eq!(set, cells * usize::from(scale * scale), "char {character}");
        }
    }
}

#[test]
fn characters_outside_the_font_draw_as_a_question_mark() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    assert_eq!(art.glyph(200), art.glyph(b'?'));
    assert_eq!(art.glyph(10), art.glyph(b'?'));
    assert_ne!(art.glyph(b'A'), art.glyph(b'?'));
}

#[test]
fn text_is_clipped_at_the_frame_edges() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    // The mock VGA panics on a pixel outside the frame.
    let mut screen = vga(0);
    hud::draw_text(&mut *screen, &art, 315, 195, b"WWWW", 5, 2);
    hud::draw_text(&mut *screen, &art, -7, -3, b"MM", 5, 1);
    assert!(screen.pixels.contains(&5));
}

#[test]
fn decimals_are_padded_and_exact() {
    let mut buffer = [0u8; 10];
    assert_eq!(hud::decimal(0, 1, &mut buffer), b"0");
    assert_eq!(hud::decimal(1200, 6, &mut buffer), b"001200");
    assert_eq!(hud::decimal(987_654, 3, &mut buffer), b"987654");
    assert_eq!(hud::decimal(u32::MAX, 0, &mut buffer), b"4294967295");
    assert_eq!(hud::decimal(5, 20, &mut buffer), b"0000000005");
}

fn status() -> Status {
    Status {
        level: 3,
        score: 12_345,
        lives: 2,
        health: 76,
        ammo: 37,
        weapon: 2,
        gold_key: true,
        silver_key: false,
        fps: None,
    }
}

#[test]
fn the_status_bar_sets_every_pixel_of_its_rows_and_no_other() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    let frames = [0x5a, 0xa5].map(|background| {
        let mut screen = vga(background);
        hud::draw_status_bar(&mut *screen, &status(), &art);
        screen
    });
    let top = usize::from(STATUS_TOP) * WIDTH;
    assert!(
        frames[0].pixels[top..] == frames[1].pixels[top..],
        "bar pixels left unset"
    );
    assert!(
        frames[0].pixels[..top].iter().all(|&p| p == 0x5a),
        "the bar drew in the view"
    );
}

/// The pixels of a rectangle of the frame.
fn region(vga: &MockVga, x0: u16, x1: u16, y0: u16, y1: u16) -> Vec<u8> {
    (y0..y1)
        .flat_map(|y| (x0..x1).map(move |x| vga.pixel(x, y)))
        .collect()
}

/// The panels, left to right, as the bar lays them out.
const PANELS: [(&str, Panel); 8] = [
    ("level", LEVEL_PANEL),
    ("score", SCORE_PANEL),
    ("lives", LIVES_PANEL),
    ("face", FACE_PANEL),
    ("health", HEALTH_PANEL),
    ("ammo", AMMO_PANEL),
    ("weapon", WEAPON_PANEL),
    ("keys", KEYS_PANEL),
];

#[test]
fn the_panels_lie_left_to_right_inside_the_bar_without_overlapping() {
    let mut last_end = 0;
    for (name, panel) in PANELS {
        assert!(panel.x0 > last_end, "{name} overlaps the panel before");
        assert!(panel.x1 > panel.x0, "{name}");
        last_end = panel.x1;
    }
    assert!(last_end < WIDTH as u16);
    // The magnified icons fill the inside of their panels' recessed edges.
    for panel in [FACE_PANEL, WEAPON_PANEL] {
        assert_eq!(panel.x1 - panel.x0 - 2, 2 * ICON_SIDE);
    }
    assert_eq!(PANEL_BOTTOM - PANEL_TOP - 2, 2 * ICON_SIDE);
    assert_eq!(FPS_PANEL, LEVEL_PANEL);
}

#[test]
fn the_bar_shows_what_it_is_given() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    let draw = |status: &Status| {
        let mut screen = vga(0);
        hud::draw_status_bar(&mut *screen, status, &art);
        screen
    };
    let base = draw(&status());
    // Each field changes the bar, and only inside its own panels.
    let variants: [(&[&str], Status); 14] = [
        (
            &["level"],
            Status {
                level: 4,
                ..status()
            },
        ),
        (
            &["score"],
            Status {
                score: 12_346,
                ..status()
            },
        ),
        (
            &["lives"],
            Status {
                lives: 3,
                ..status()
            },
        ),
        // 76 and 75 are in the same band of faces, 50 is not.
        (
            &["health"],
            Status {
                health: 75,
                ..status()
            },
        ),
        (
            &["health", "face"],
            Status {
                health: 50,
                ..status()
            },
        ),
        (
            &["health", "face"],
            Status {
                health: 0,
                ..status()
            },
        ),
        (
            &["ammo"],
            Status {
                ammo: 36,
                ..status()
            },
        ),
        (
            &["weapon"],
            Status {
                weapon: 0,
                ..status()
            },
        ),
        (
            &["weapon"],
            Status {
                weapon: 1,
                ..status()
            },
        ),
        (
            &["weapon"],
            Status {
                weapon: 3,
                ..status()
            },
        ),
        (
            &["keys"],
            Status {
                silver_key: true,
                ..status()
            },
        ),
        (
            &["keys"],
            Status {
                gold_key: false,
                ..status()
            },
        ),
        // The frame rate takes the level's panel.
        (
            &["level"],
            Status {
                fps: Some(70),
                ..status()
            },
        ),
        (
            &["level"],
            Status {
                fps: Some(7),
                ..status()
            },
        ),
    ];
    for (changed_panels, variant) in variants {
        let changed = draw(&variant);
        for (name, panel) in PANELS {
            let same = region(&base, panel.x0, panel.x1, STATUS_TOP, HEIGHT as u16)
                == region(&changed, panel.x0, panel.x1, STATUS_TOP, HEIGHT as u16);
            assert_eq!(same, !changed_panels.contains(&name), "{variant:?}: {name}");
        }
    }
    // Counts beyond what the bar shows show as its largest.
    assert!(
        draw(&Status {
            ammo: 200,
            lives: 120,
            ..status()
        })
        .pixels
            == draw(&Status {
                ammo: 99,
                lives: 99,
                ..status()
            })
            .pixels
    );
    assert!(
        draw(&Status {
            weapon: 9,
            ..status()
        })
        .pixels
            == draw(&Status {
                weapon: 3,
                ..status()
            })
            .pixels
    );
    // A held key shows its icon at its size: the icon's opaque pixels appear where it is
    // drawn, the gold key above the silver.
    let icon = &art.icons[Icon::GoldKey as usize];
    let (left, top) = (KEYS_PANEL.x0 + 2, PANEL_TOP + 1);
    for (i, &colour) in icon.iter().enumerate() {
        if colour != ICON_TRANSPARENT {
            let (x, y) = (left + (i % 16) as u16, top + (i / 16) as u16);
            assert_eq!(base.pixel(x, y), colour);
        }
    }
    // The face and the weapon are drawn at twice their size: each icon pixel is a 2x2
    // block, transparent ones leaving the panel's colour.
    for (panel, icon) in [
        (FACE_PANEL, Icon::face(76)),
        (WEAPON_PANEL, Icon::MachineGun),
    ] {
        let pixels = &art.icons[icon as usize];
        for (i, &colour) in pixels.iter().enumerate() {
            let (x, y) = (
                panel.x0 + 1 + 2 * (i % 16) as u16,
                PANEL_TOP + 1 + 2 * (i / 16) as u16,
            );
            let expected = if colour == ICON_TRANSPARENT {
                art.colours.panel
            } else {
                colour
            };
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                assert_eq!(base.pixel(x + dx, y + dy), expected, "{icon:?} pixel {i}");
            }
        }
    }
}

#[test]
fn the_face_follows_health_in_seven_bands_and_dies_at_zero() {
    assert_eq!(Icon::face(0), Icon::FaceDead);
    assert_eq!(Icon::face(100), Icon::FaceUnhurt);
    assert_eq!(Icon::face(255), Icon::FaceUnhurt);
    assert_eq!(Icon::face(1), Icon::FaceNearDeath);
    // Every band is used, in order, as health falls; each about 14 points wide.
    let mut bands = Vec::new();
    for health in (1..=100u8).rev() {
        let face = Icon::face(health);
        let band = Icon::FACES.iter().position(|&f| f == face).unwrap();
        if bands.last().is_none_or(|&(last, _)| last != band) {
            bands.push((band, health));
        }
    }
    let starts: Vec<(usize, u8)> = bands;
    assert_eq!(
        starts,
        [
            (0, 100),
            (1, 85),
            (2, 71),
            (3, 57),
            (4, 42),
            (5, 28),
            (6, 14)
        ]
    );
    assert_eq!(Icon::weapon(0), Icon::Knife);
    assert_eq!(Icon::weapon(2), Icon::MachineGun);
}

#[test]
fn draw_fps_redraws_only_its_panel() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    let mut whole = vga(0);
    hud::draw_status_bar(
        &mut *whole,
        &Status {
            fps: Some(61),
            ..status()
        },
        &art,
    );
    let mut updated = vga(0);
    hud::draw_status_bar(
        &mut *updated,
        &Status {
            fps: Some(12),
            ..status()
        },
        &art,
    );
    hud::draw_fps(&mut *updated, Some(61), &art);
    assert!(whole.pixels == updated.pixels);
}

#[test]
fn the_message_is_centred_near_the_top() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    let mut screen = vga(0x5a);
    hud::draw_message(&mut *screen, &art, b"saved SHOT0001.BMP");
    let message = art.colours.message;
    let columns: Vec<u16> = (0..WIDTH as u16)
        .filter(|&x| (0..20).any(|y| screen.pixel(x, y) == message))
        .collect();
    let (first, last) = (columns[0], *columns.last().unwrap());
    // 18 characters are 18 * 6 - 1 = 107 pixels wide, centred: 106 to 212.
    assert_eq!(first, (320 - 107) / 2);
    assert!(last < first + 107);
    assert!(WIDTH as u16 - 1 - last >= first - 1);
    assert!((hud::MESSAGE_Y..hud::MESSAGE_Y + 8).all(|y| y < 20));
}

#[test]
fn the_frame_rate_is_measured_once_a_second() {
    let mut counter = FrameRate::new();
    assert_eq!(counter.rate(), None);
    // 35 frames of 2 tics each: 70 tics, one second, at the 70th tic.
    for frame in 0..35 {
        let changed = counter.frame(2, 70);
        assert_eq!(changed, frame == 34);
    }
    assert_eq!(counter.rate(), Some(35));
    // 20 frames taking 80 tics in all (4 each): 20 * 70 / 80 = 17.5, rounded to 18.
    for _ in 0..20 {
        counter.frame(4, 70);
    }
    assert_eq!(counter.rate(), Some(18));
    // The same rate again is not a change.
    for frame in 0..20 {
        assert!(!counter.frame(4, 70) || frame != 19);
    }
    assert_eq!(counter.rate(), Some(18));
}

#[test]
fn hud_frames_match_their_golden_pictures() {
    let bytes = default_pack();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let art = hud_art(&pack);
    let textures = PackTextures::new(&pack).unwrap();
    let palette = preview::pack_palette(&pack).unwrap();
    let mut bench = Map::empty(1, 1).unwrap();
    pack.load_bench_map(&mut bench).unwrap();
    let mut map = Map::empty(1, 1).unwrap();

    let mut status_frame = vga(0);
    status_frame.palette = palette;
    let scene = SCENES
        .iter()
        .find(|scene| scene.name == "bench_corridor")
        .unwrap();
    scenes::render_scene(
        scene,
        &bench,
        &mut map,
        &mut *status_frame,
        &pack,
        &textures,
        &art,
    );
    hud::draw_status_bar(&mut *status_frame, &status(), &art);
    hud::draw_message(&mut *status_frame, &art, b"saved SHOT0001.BMP");

    let mut map_frame = vga(0);
    map_frame.palette = palette;
    let mut seen = Seen::new();
    let mut last_camera = None;
    for frame in (0..128).step_by(8) {
        let (x, y, angle) = pack.bench_camera(frame).unwrap();
        let camera = magic_rays::camera::Camera::new(
            magic_rays::fixed::Fixed(x),
            magic_rays::fixed::Fixed(y),
            angle,
        );
        seen.mark_from_view(&bench, &NoObstacles, &camera);
        last_camera = Some(camera);
    }
    let camera = last_camera.unwrap();
    automap::draw_automap(
        &mut *map_frame,
        &bench,
        &seen,
        &camera,
        &art.colours,
        |x, y| (x, y) == (12, 12),
    );
    hud::draw_status_bar(
        &mut *map_frame,
        &Status {
            fps: Some(35),
            ..status()
        },
        &art,
    );

    let mut failures = Vec::new();
    for (name, frame) in [("hud_status", &status_frame), ("hud_automap", &map_frame)] {
        if let Err(failure) = golden_check::check(name, frame, GOLDEN) {
            failures.push(failure);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
