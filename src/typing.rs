//! A name being typed: a saved game's slot name in the menu, or a high score's name.
//!
//! Both are [`SlotName`]s (up to [`NAME_LEN`] printable ASCII characters), typed the same
//! way, so one editor serves both: [`NameEntry::press`] takes a key press as the platform
//! decoded it (the key's [`crate::controls::KeyTable`] index and the character it types,
//! [`crate::controls::typed_character`]) and says whether the name is done, given up, or
//! still being typed.

use crate::controls::{extended, scancode};
use crate::save::{NAME_LEN, SlotName, is_printable};

/// What one key press did to a [`NameEntry`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Typing {
    /// Still typing (a character added or rubbed out, or a key that types nothing).
    Editing,
    /// Enter: the name is done.
    Done,
    /// Esc: the name is given up.
    Cancelled,
}

/// A name being typed, with room for [`NAME_LEN`] characters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NameEntry {
    name: SlotName,
}

impl Default for NameEntry {
    fn default() -> Self {
        Self::new()
    }
}

impl NameEntry {
    /// An empty name.
    pub const fn new() -> Self {
        Self {
            name: SlotName::EMPTY,
        }
    }

    /// Starts from `name` (a slot's old name, to be typed over).
    pub const fn from_name(name: SlotName) -> Self {
        Self { name }
    }

    /// Takes one key press: Enter (either) finishes, Esc gives up, Backspace rubs out the
    /// last character, and a printable `character` (0 for none) is added while there is
    /// room; anything else is ignored.
    pub fn press(&mut self, index: u8, character: u8) -> Typing {
        match index {
            scancode::ENTER => return Typing::Done,
            index if index == extended(scancode::ENTER) => return Typing::Done,
            scancode::ESC => return Typing::Cancelled,
            scancode::BACKSPACE => {
                let len = self.name.as_bytes().len().saturating_sub(1);
                self.set(len, None);
            }
            _ if is_printable(character) && self.name.as_bytes().len() < NAME_LEN => {
                self.set(self.name.as_bytes().len(), Some(character));
            }
            _ => {}
        }
        Typing::Editing
    }

    /// Keeps the first `len` characters, then `character` if given.
    fn set(&mut self, len: usize, character: Option<u8>) {
        let mut bytes = [0u8; NAME_LEN];
        bytes[..len].copy_from_slice(&self.name.as_bytes()[..len]);
        let mut end = len;
        if let Some(character) = character {
            bytes[end] = character;
            end += 1;
        }
        // Every byte came from a valid name or passed `is_printable`, within NAME_LEN.
        if let Some(name) = SlotName::new(&bytes[..end]) {
            self.name = name;
        }
    }

    /// The name typed so far.
    pub const fn name(&self) -> SlotName {
        self.name
    }
}
