//! The pack: the game's data (palette, shade table, textures, levels) in one checked blob.
//!
//! The tools write it; this module is the only reader, used by the DOS program (over far
//! memory) and by the tools' round-trip tests (over a byte slice), so the two cannot
//! disagree. The layout, little-endian throughout:
//!
//! ```text
//! 0   magic        b"MRAY"
//! 4   version      u16 (VERSION)
//! 6   sections     u16, at most MAX_SECTIONS
//! 8   total_len    u32: bytes in the whole pack, header included
//! 12  checksum     u32: FNV-1a of bytes 16..total_len
//! 16  table        sections x { tag [u8; 4], offset u32, len u32 }
//! ..  section data, each starting on a 16-byte boundary
//! ```

use crate::hash::Fnv1a;

/// The first four bytes of every pack.
pub const MAGIC: [u8; 4] = *b"MRAY";
/// The pack format version this build reads.
pub const VERSION: u16 = 1;
/// Bytes before the section table.
pub const HEADER_LEN: u32 = 16;
/// Bytes of one section table entry.
pub const ENTRY_LEN: u32 = 12;
/// The most sections a pack may have.
pub const MAX_SECTIONS: usize = 16;

/// Bytes that can be read at an offset: a slice on the host, far memory in DOS.
pub trait ByteSource {
    /// How many bytes there are.
    fn len(&self) -> u32;

    /// Whether there are no bytes.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Copies `out.len()` bytes from `offset`. Callers stay inside `len`; an implementation
    /// that is asked for bytes past the end fills them with zeros rather than wrapping.
    fn read(&self, offset: u32, out: &mut [u8]);
}

impl ByteSource for [u8] {
    fn len(&self) -> u32 {
        u32::try_from(<[u8]>::len(self)).unwrap_or(u32::MAX)
    }

    fn read(&self, offset: u32, out: &mut [u8]) {
        let start = (offset as usize).min(<[u8]>::len(self));
        let available = &self[start..];
        let n = available.len().min(out.len());
        out[..n].copy_from_slice(&available[..n]);
        out[n..].fill(0);
    }
}

/// Why a pack was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PackError {
    /// Shorter than its header or than the length it claims.
    Truncated,
    /// The first four bytes are not [`MAGIC`].
    BadMagic,
    /// Written by a different version of the format.
    BadVersion(u16),
    /// The checksum over the data does not match the header.
    BadChecksum {
        /// What the header says.
        expected: u32,
        /// What the data hashes to.
        found: u32,
    },
    /// The section table is malformed: too many sections, or one outside the pack.
    BadSectionTable,
    /// A section the game needs is missing.
    MissingSection([u8; 4]),
    /// A section's contents are malformed.
    BadSection([u8; 4]),
}

impl PackError {
    /// A one-line explanation for a player or a level designer.
    pub const fn message(&self) -> &'static str {
        match self {
            Self::Truncated => "the pack is truncated",
            Self::BadMagic => "the data is not a Magic Rays pack (bad magic)",
            Self::BadVersion(_) => "the pack was made for another version of the game",
            Self::BadChecksum { .. } => "the pack is corrupt (checksum mismatch)",
            Self::BadSectionTable => "the pack's section table is corrupt",
            Self::MissingSection(_) => "the pack lacks a section the game needs",
            Self::BadSection(_) => "a section of the pack is malformed",
        }
    }
}

/// One entry of the section table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Section {
    /// Four-byte name, such as `b"WALL"`.
    pub tag: [u8; 4],
    /// Offset of its data from the start of the pack.
    pub offset: u32,
    /// Length of its data in bytes.
    pub len: u32,
}

/// A pack whose header, section table and checksum have been checked.
pub struct Pack<S: ByteSource + ?Sized> {
    sections: [Section; MAX_SECTIONS],
    section_count: usize,
    total_len: u32,
    checksum: u32,
    source: S,
}

/// Reads a little-endian `u32` at `offset` of `bytes`.
pub fn read_u32(bytes: &[u8], offset: usize) -> u32 {
    u32::from_le_bytes([
        bytes[offset],
        bytes[offset + 1],
        bytes[offset + 2],
        bytes[offset + 3],
    ])
}

/// Reads a little-endian `u16` at `offset` of `bytes`.
pub fn read_u16(bytes: &[u8], offset: usize) -> u16 {
    u16::from_le_bytes([bytes[offset], bytes[offset + 1]])
}

/// The checksum of a pack's data: FNV-1a of bytes `HEADER_LEN..total_len`, read in chunks.
pub fn checksum_of<S: ByteSource + ?Sized>(source: &S, total_len: u32) -> u32 {
    let mut hasher = Fnv1a::new();
    let mut chunk = [0u8; 256];
    let mut offset = HEADER_LEN;
    while offset < total_len {
        let n = (total_len - offset).min(chunk.len() as u32);
        source.read(offset, &mut chunk[..n as usize]);
        hasher.update(&chunk[..n as usize]);
        offset += n;
    }
    hasher.finish()
}

impl<S: ByteSource> Pack<S> {
    /// Checks magic, version, length, section table and checksum, in that order.
    pub fn open(source: S) -> Result<Self, PackError> {
        let mut header = [0u8; HEADER_LEN as usize];
        if source.len() < HEADER_LEN {
            return Err(PackError::Truncated);
        }
        source.read(0, &mut header);
        if header[0..4] != MAGIC {
            return Err(PackError::BadMagic);
        }
        let version = read_u16(&header, 4);
        if version != VERSION {
            return Err(PackError::BadVersion(version));
        }
        let section_count = usize::from(read_u16(&header, 6));
        let total_len = read_u32(&header, 8);
        let expected = read_u32(&header, 12);
        if total_len < HEADER_LEN || source.len() < total_len {
            return Err(PackError::Truncated);
        }
        if section_count > MAX_SECTIONS
            || HEADER_LEN + section_count as u32 * ENTRY_LEN > total_len
        {
            return Err(PackError::BadSectionTable);
        }
        let found = checksum_of(&source, total_len);
        if found != expected {
            return Err(PackError::BadChecksum { expected, found });
        }
        let mut sections = [Section::default(); MAX_SECTIONS];
        for (i, section) in sections.iter_mut().take(section_count).enumerate() {
            let mut entry = [0u8; ENTRY_LEN as usize];
            source.read(HEADER_LEN + i as u32 * ENTRY_LEN, &mut entry);
            let tag = [entry[0], entry[1], entry[2], entry[3]];
            let offset = read_u32(&entry, 4);
            let len = read_u32(&entry, 8);
            if offset.checked_add(len).is_none_or(|end| end > total_len) {
                return Err(PackError::BadSectionTable);
            }
            *section = Section { tag, offset, len };
        }
        Ok(Self {
            sections,
            section_count,
            total_len,
            checksum: expected,
            source,
        })
    }
}

impl<S: ByteSource + ?Sized> Pack<S> {
    /// Bytes in the whole pack.
    pub const fn total_len(&self) -> u32 {
        self.total_len
    }

    /// The checksum from the header, which `open` has verified.
    pub const fn checksum(&self) -> u32 {
        self.checksum
    }

    /// The section table.
    pub fn sections(&self) -> &[Section] {
        &self.sections[..self.section_count]
    }

    /// The section named `tag`.
    pub fn section(&self, tag: [u8; 4]) -> Result<Section, PackError> {
        self.sections()
            .iter()
            .copied()
            .find(|section| section.tag == tag)
            .ok_or(PackError::MissingSection(tag))
    }

    /// Copies bytes of a section, from `offset` within it; refuses reads past its end.
    pub fn read_section(
        &self,
        section: Section,
        offset: u32,
        out: &mut [u8],
    ) -> Result<(), PackError> {
        let end = offset.checked_add(out.len() as u32);
        if end.is_none_or(|end| end > section.len) {
            return Err(PackError::BadSection(section.tag));
        }
        self.source.read(section.offset + offset, out);
        Ok(())
    }

    /// The bytes underneath.
    pub fn source(&self) -> &S {
        &self.source
    }
}
