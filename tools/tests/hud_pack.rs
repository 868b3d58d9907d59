//! The `HUD ` section: the default pack carries the font, icons and colours exactly as the
//! art generator made them, and a malformed section is refused.

use magic_rays::hash::fnv1a;
use magic_rays::hud::HUD_LEN;
use magic_rays::hud::{HudArt, ICON_TRANSPARENT, Icon};
use magic_rays::pack::{Pack, PackError, TAG_HUD, VERSION};
use magic_rays_tools::art::font;
use magic_rays_tools::packer;

#[test]
fn the_default_pack_has_the_generated_font_icons_and_colours() {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert_eq!(pack.section(TAG_HUD).unwrap().len, HUD_LEN);
    assert_eq!(HUD_LEN, 96 * 8 + 14 * 256 + 16);
    let mut art = HudArt::new();
    pack.load_hud(&mut art).unwrap();
    assert_eq!(art.font, font::glyph_rows());
    assert_eq!(art.colours, font::hud_colours());
    let sheet = font::icon_sheet();
    for icon in Icon::ALL {
        let (left, top) = font::icon_origin(icon);
        for (i, &pixel) in art.icons[icon as usize].iter().enumerate() {
            let drawn = sheet
                .get(left + (i % 16) as i32, top + (i / 16) as i32)
                .unwrap();
            let expected = if drawn == font::BACKGROUND {
                ICON_TRANSPARENT
            } else {
                drawn
            };
            assert_eq!(pixel, expected, "{icon:?} pixel {i}");
        }
    }
}

/// A pack holding one `HUD ` section of `section` bytes.
fn pack_with_hud(section: &[u8]) -> Vec<u8> {
    let mut pack = Vec::new();
    pack.extend(b"MRAY");
    pack.extend(VERSION.to_le_bytes());
    pack.extend(1u16.to_le_bytes());
    let total = 32 + section.len() as u32;
    pack.extend(total.to_le_bytes());
    pack.extend(0u32.to_le_bytes());
    pack.extend(TAG_HUD);
    pack.extend(32u32.to_le_bytes());
    pack.extend((section.len() as u32).to_le_bytes());
    pack.extend([0; 4]);
    pack.extend(section);
    let checksum = fnv1a(&pack[16..]);
    pack[12..16].copy_from_slice(&checksum.to_le_bytes());
    pack
}

fn default_section() -> Vec<u8> {
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let section = pack.section(TAG_HUD).unwrap();
    let mut out = vec![0; section.len as usize];
    pack.read_section(section, 0, &mut out).unwrap();
    out
}

fn load(section: &[u8]) -> Result<HudArt, PackError> {
    let bytes = pack_with_hud(section);
    let pack = Pack::open(bytes.as_slice()).unwrap();
    let mut art = HudArt::new();
    pack.load_hud(&mut art).map(|()| art)
}

#[test]
fn malformed_hud_sections_are_refused() {
    let good = default_section();
    assert!(load(&good).is_ok());
    let bad = Err(PackError::BadSection(TAG_HUD));
    // Too short, too long.
    assert_eq!(load(&good[..good.len() - 1]), bad);
    let mut longer = good.clone();
    longer.push(0);
    assert_eq!(load(&longer), bad);
    // A glyph pixel right of the fifth column.
    let mut wide = good.clone();
    wide[8 * (b'A' - 32) as usize] |= 0x04;
    assert_eq!(load(&wide), bad);
    // A reserved colour byte set.
    let mut colours = good.clone();
    *colours.last_mut().unwrap() = 1;
    assert_eq!(load(&colours), bad);
    // No section at all.
    let bytes = packer::default_pack_bytes().unwrap();
    let pack = Pack::open(bytes.as_slice()).unwrap();
    assert!(pack.load_hud(&mut HudArt::new()).is_ok());
    let empty = pack_with_hud(&[]);
    let empty_pack = Pack::open(empty.as_slice()).unwrap();
    assert_eq!(
        empty_pack.load_hud(&mut HudArt::new()),
        Err(PackError::BadSection(TAG_HUD))
    );
}
