//! The play loop: input, update, draw, present, until Esc.
//!
//! One frame, as data: the keyboard ring is decoded into the table of keys held, the table
//! becomes [`Controls`], the tics since the last frame come from the timer, the core updates
//! the game and its world (doors, push-walls, pickups, enemies) and draws them into the back
//! buffer, and the buffer is shown in the next vertical retrace. With `/record FILE` the controls of every tic are kept in a far block and written
//! out at the end, with the final state in `STATE.TXT`, so the host can replay the run.

use core::fmt::Write;

use magic_rays::controls::{Controls, KeyTable, ScancodeDecoder};
use magic_rays::game::Game;
use magic_rays::map::Map;
use magic_rays::pack::{Pack, PackTextures};
use magic_rays::render;
use magic_rays::world::{Art, World};

use super::app::{fail, pack_failure};
use super::exit::{self, ExitCode};
use super::far::FarBlock;
use super::text::TextBuffer;
use super::vga::{self, BackBuffer};
use super::{int21, keyboard, stack, timer};

/// Paragraphs asked of DOS for a recording: 64 KiB, one byte a tic, over 15 minutes.
const RECORDING_PARAGRAPHS: u16 = 0x1000;

/// The input of every tic, kept in far memory while playing.
struct Recording {
    block: FarBlock,
    tics: u32,
}

impl Recording {
    fn allocate() -> Option<Self> {
        let segment = int21::allocate(RECORDING_PARAGRAPHS).ok()?;
        // SAFETY: DOS just gave this program the block at `segment`.
        let block = unsafe { FarBlock::new(segment, u32::from(RECORDING_PARAGRAPHS) * 16) };
        Some(Self { block, tics: 0 })
    }

    /// Appends `tics` tics of `controls`; what does not fit is dropped (and the file is cut).
    fn push(&mut self, controls: &Controls, tics: u32) {
        let run = [controls.to_byte(); 64];
        let mut left = tics;
        while left > 0 {
            let n = left.min(run.len() as u32);
            if self.block.copy_in(self.tics, &run[..n as usize]).is_err() {
                return;
            }
            self.tics += n;
            left -= n;
        }
    }

    /// Writes the recorded bytes to the file `name` (NUL-terminated).
    fn write(&self, name: &[u8]) -> Result<(), int21::DosError> {
        let handle = int21::create(name)?;
        let mut chunk = [0u8; 512];
        let mut offset = 0;
        let mut result = Ok(());
        while offset < self.tics && result.is_ok() {
            let n = (self.tics - offset).min(chunk.len() as u32) as usize;
            let _ = self.block.copy_out(offset, &mut chunk[..n]);
            result = int21::write(handle, &chunk[..n]).map(|_| ());
            offset += n as u32;
        }
        int21::close(handle)?;
        result
    }
}

/// Copies `name` into `out` with a closing NUL, for DOS.
fn asciiz<'a>(name: &[u8], out: &'a mut [u8; 64]) -> &'a [u8] {
    let n = name.len().min(out.len() - 1);
    out[..n].copy_from_slice(&name[..n]);
    out[n] = 0;
    &out[..=n]
}

/// Plays level `level` (1-based) until Esc; `record` names the file for the input, if any.
pub fn run(pack: &Pack<FarBlock>, level: u8, record: Option<&[u8]>) -> ! {
    let textures = PackTextures::new(pack).unwrap_or_else(|e| pack_failure(e));
    let mut palette = [0u8; 768];
    pack.palette(&mut palette)
        .unwrap_or_else(|e| pack_failure(e));
    if u16::from(level) > pack.level_count() {
        fail(ExitCode::Usage, "there is no such level in the pack");
    }
    let mut map = Map::empty(1, 1).unwrap_or_else(|_| fail(ExitCode::BadPack, "no map"));
    let info = pack
        .load_level(u16::from(level) - 1, &mut map)
        .unwrap_or_else(|e| pack_failure(e));
    let mut world = World::new(Art::from_pack(pack).unwrap_or_else(|e| pack_failure(e)));
    world
        .load(pack, u16::from(level) - 1, info.thing_count)
        .unwrap_or_else(|e| pack_failure(e));
    let mut frame = BackBuffer::allocate()
        .unwrap_or_else(|_| fail(ExitCode::NoMemory, "not enough memory for the frame"));
    let mut recording = record.map(|_| {
        Recording::allocate()
            .unwrap_or_else(|| fail(ExitCode::NoMemory, "not enough memory to record"))
    });

    let mut game = Game::new(map.start);
    let mut decoder = ScancodeDecoder::new();
    let mut keys = KeyTable::new();
    exit::enter_mode_13h();
    vga::set_palette(&palette);
    keyboard::hook();
    timer::hook();
    let mut last_tics = timer::tics();
    loop {
        while let Some(byte) = keyboard::next_byte() {
            if let Some(event) = decoder.feed(byte) {
                keys.apply(event);
            }
        }
        let controls = Controls::from_keys(&keys);
        if controls.quit {
            break;
        }
        let now = timer::tics();
        let elapsed = now.wrapping_sub(last_tics);
        last_tics = now;
        world.update(&mut game, &mut map, &controls, elapsed);
        if let Some(recording) = recording.as_mut() {
            recording.push(&controls, elapsed);
        }
        render::draw_world(&mut frame, &map, &world, &game.player.camera(), &textures);
        frame.present();
        stack::check();
    }
    exit::restore();
    if let (Some(recording), Some(name)) = (recording, record) {
        let mut state = TextBuffer::<128>::new();
        let player = game.player;
        let _ = writeln!(
            state,
            "level={level}\nx={}\ny={}\nangle={}\ntics={}",
            player.x.0, player.y.0, player.angle, game.tics
        );
        let mut buffer = [0u8; 64];
        let written = recording.write(asciiz(name, &mut buffer)).is_ok()
            && int21::write_file(b"STATE.TXT\0", state.as_bytes()).is_ok();
        if !written {
            fail(ExitCode::WriteFailed, "cannot write the recording");
        }
    }
    exit::exit(ExitCode::Ok)
}
