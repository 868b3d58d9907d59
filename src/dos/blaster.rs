//! The Sound Blaster's digitised effects in play (the main image): an effect's sound copied
//! into the DMA buffer and played once by the DSP, the interrupt handler that acknowledges
//! its end, and everything put back on the way out.
//!
//! The menus segment finds the card and sets it up ([`segments::find_effects`]: the DMA
//! buffer allocated inside one 64 KiB page, the DSP's speaker on, [`blaster_isr`] at the
//! IRQ's vector and the IRQ unmasked) and hands back a [`BlasterPlay`], which [`keep`]
//! keeps. [`play`] then starts a sound: the DSP's transfer halted and the DMA channel masked
//! (a new effect cuts off the one playing), the sound's bytes copied from the pack, the DMA
//! controller programmed for one transfer (mode 0x48 + channel, the address, its page, the
//! count) and unmasked, and the DSP told the rate and the length (command 0x14). Nothing
//! waits but the DSP's write-ready polls, a few microseconds each, so an effect never stalls
//! a frame. [`release`], from every way out ([`super::exit::restore`]), halts the DSP, turns
//! its speaker off, masks the channel, puts the PIC's mask bit and the vector back.
//!
//! [`segments::find_effects`]: super::segments::find_effects

use core::arch::global_asm;
use core::cell::UnsafeCell;
use core::sync::atomic::{AtomicU8, AtomicU16, Ordering};

use magic_rays::digitised::{ENTRY_LEN, Sound, entry_offset, time_constant};
use magic_rays::sound::Effect;
use magic_rays::sound_cards::BlasterPlay;
use magic_rays::sound_cards::{
    DMA_CLEAR_FLIP_FLOP, DMA_MASK, DMA_MASK_ON, DMA_MODE, DMA_MODE_PLAY, DSP_HALT_DMA,
    DSP_PLAY_8_BIT, DSP_READ_STATUS, DSP_SPEAKER_OFF, DSP_TIME_CONSTANT, DSP_WRITE, PIC_1, PIC_2,
    dma_address_port, dma_page_port, irq_vector,
};

use super::far::FarBlock;
use super::int21;
use super::port::Port;

/// Reads of the DSP's write port before a byte is given up on (it takes one within a few
/// microseconds; one that stays busy is not waited for).
const DSP_PATIENCE: u16 = 1000;

/// The port [`blaster_isr`] reads to acknowledge the DSP's interrupt (base + 0xE).
#[unsafe(no_mangle)]
static BLASTER_ACK_PORT: AtomicU16 = AtomicU16::new(0);
/// Non-zero when the IRQ comes through the second PIC, which needs its own end of
/// interrupt.
#[unsafe(no_mangle)]
static BLASTER_SECOND_PIC: AtomicU8 = AtomicU8::new(0);

/// The card set up and the pack its sounds are in, while play has them.
struct PlayCell(UnsafeCell<Option<(BlasterPlay, FarBlock)>>);

// SAFETY: only the main flow of control touches the cell (the handler reads the two atomics
// above), and it is single-threaded.
unsafe impl Sync for PlayCell {}

static PLAY: PlayCell = PlayCell(UnsafeCell::new(None));

// The handler: the DSP acknowledged by reading its status port, then the end of interrupt
// to the second PIC (for IRQs 8..16) and the first.
global_asm!(
    ".section .text.blaster_isr, \"ax\"",
    ".globl blaster_isr",
    "blaster_isr:",
    "pushw %ax",
    "pushw %dx",
    "pushw %ds",
    "movw %cs:isr_data_segment, %ax",
    "movw %ax, %ds",
    "movw BLASTER_ACK_PORT, %dx",
    "inb %dx, %al",
    "movb ${eoi}, %al",
    "cmpb $0, BLASTER_SECOND_PIC",
    "je 2f",
    "outb %al, ${pic_2}",
    "2:",
    "outb %al, ${pic_1}",
    "popw %ds",
    "popw %dx",
    "popw %ax",
    "iret",
    eoi = const magic_rays::sound_cards::PIC_END_OF_INTERRUPT,
    pic_1 = const PIC_1,
    pic_2 = const PIC_2,
    options(att_syntax),
);

unsafe extern "C" {
    fn blaster_isr();
}

/// The handler's offset in this code segment, for the cold segment to install.
pub fn handler_offset() -> u16 {
    blaster_isr as *const () as usize as u16
}

/// Keeps the card the cold segment set up, whose sounds are in `pack`'s far memory.
pub fn keep(play: BlasterPlay, pack: FarBlock) {
    BLASTER_ACK_PORT.store(play.base + DSP_READ_STATUS, Ordering::Relaxed);
    BLASTER_SECOND_PIC.store(u8::from(play.irq >= 8), Ordering::Relaxed);
    // SAFETY: the main flow of control alone touches the cell (see `PlayCell`).
    unsafe { *PLAY.0.get() = Some((play, pack)) };
}

/// The card kept, if any.
fn kept() -> Option<(BlasterPlay, FarBlock)> {
    // SAFETY: the main flow of control alone touches the cell (see `PlayCell`).
    unsafe { *PLAY.0.get() }
}

/// Whether a Sound Blaster plays the effects.
pub fn playing_effects() -> bool {
    kept().is_some()
}

/// Writes `value` to port `port`.
fn out(port: u16, value: u8) {
    // SAFETY: the callers' ports are the DSP's, the 8-bit DMA controller's and the PIC's,
    // each written as its programming sequence says.
    unsafe { Port::<u8>::new(port).write(value) };
}

/// Gives the DSP at `base` a byte, once it takes one (it is not waited for longer than
/// [`DSP_PATIENCE`] reads).
#[inline(never)]
fn dsp_write(base: u16, value: u8) {
    let write = Port::<u8>::new(base + DSP_WRITE);
    for _ in 0..DSP_PATIENCE {
        // SAFETY: bit 7 of the write port reads 0 when the DSP takes a byte.
        if unsafe { write.read() } & 0x80 == 0 {
            out(base + DSP_WRITE, value);
            return;
        }
    }
}

/// Stops the DSP's transfer and masks the DMA channel.
fn halt(play: &BlasterPlay) {
    dsp_write(play.base, DSP_HALT_DMA);
    out(DMA_MASK, DMA_MASK_ON | play.dma);
}

/// Plays `effect`'s sound from its start, cutting off the one playing; does nothing
/// without a card kept.
pub fn play(effect: Effect) {
    let Some((play, pack)) = kept() else {
        return;
    };
    let mut entry = [0u8; ENTRY_LEN as usize];
    if pack
        .copy_out(play.digitised_at + entry_offset(effect), &mut entry)
        .is_err()
    {
        return;
    }
    let sound = Sound::from_entry(&entry, play.digitised_at);
    halt(&play);
    // SAFETY: the DMA buffer is this program's block, room for the longest sound (the cold
    // segment checked every sound's length against it), and the pack does not overlap it.
    if unsafe { pack.copy_to_segment(sound.offset, sound.len, play.buffer) }.is_err() {
        return;
    }
    let physical = u32::from(play.buffer) << 4;
    let [count_low, count_high] = (sound.len - 1).to_le_bytes();
    let address = dma_address_port(play.dma);
    out(DMA_CLEAR_FLIP_FLOP, 0);
    out(DMA_MODE, DMA_MODE_PLAY | play.dma);
    out(address, physical as u8);
    out(address, (physical >> 8) as u8);
    out(dma_page_port(play.dma), (physical >> 16) as u8);
    out(address + 1, count_low);
    out(address + 1, count_high);
    out(DMA_MASK, play.dma);
    for byte in [
        DSP_TIME_CONSTANT,
        time_constant(sound.rate),
        DSP_PLAY_8_BIT,
        count_low,
        count_high,
    ] {
        dsp_write(play.base, byte);
    }
}

/// Silences the card: its transfer halted (the next [`play`] starts one again).
pub fn silence() {
    if let Some((play, _)) = kept() {
        halt(&play);
    }
}

/// Puts back everything the set-up changed: the DSP halted and its speaker off, the DMA
/// channel masked, the IRQ's mask bit as it was and its old vector. Safe to call more than
/// once, and without a card.
pub fn release() {
    let Some((play, _)) = kept() else {
        return;
    };
    halt(&play);
    dsp_write(play.base, DSP_SPEAKER_OFF);
    let mask = if play.irq < 8 { PIC_1 } else { PIC_2 } + 1;
    let bit = 1 << (play.irq & 7);
    // SAFETY: the PIC's mask register read, and written back with only this IRQ's bit as it
    // was before the set-up.
    let before = unsafe { Port::<u8>::new(mask).read() };
    out(
        mask,
        if play.was_masked {
            before | bit
        } else {
            before & !bit
        },
    );
    let (segment, offset) = play.old_vector;
    // SAFETY: the vector the set-up read, put back; the IRQ is masked again or its card
    // silent, and the handler is no longer needed.
    unsafe { int21::set_vector_far(irq_vector(play.irq), segment, offset) };
    // SAFETY: the main flow of control alone touches the cell (see `PlayCell`).
    unsafe { *PLAY.0.get() = None };
}
