//! The MZ executable format: the header DOS reads to load and start MAGICRAY.EXE.
//!
//! The game needs no relocations: the code finds its far data from the PSP's segment and its
//! data segment from SS, so the header is the 28 fixed bytes padded to two paragraphs, and
//! the padding holds the file's seal (`magic_rays::program_file`). The load module is the
//! load guard, the far data, the code segments' images, then the data segment's image (each
//! paragraph-aligned). CS:IP points at the guard, which checks that the data's last bytes
//! (the end marker) were loaded and jumps to the program's entry; SS points at the data, and
//! `min_alloc` adds room for the bss and the stack after the data.

use magic_rays::program_file::{END_MARKER, LOAD_GUARD_PARAGRAPHS, SEAL_AT, SEAL_LEN, seal_of};

/// Bytes of the header this tool writes: two paragraphs.
pub const HEADER_LEN: usize = 32;
/// DOS counts file length in pages of 512 bytes.
const PAGE: usize = 512;

/// The fields of an MZ header that matter to this program.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MzHeader {
    /// Bytes in the whole file.
    pub file_len: u32,
    /// Header size in paragraphs.
    pub header_paragraphs: u16,
    /// Paragraphs needed beyond the load module (bss and stack).
    pub min_alloc: u16,
    /// Paragraphs wanted beyond the load module (0xFFFF: all there is; the program shrinks it).
    pub max_alloc: u16,
    /// Initial SS, relative to the load segment.
    pub ss: u16,
    /// Initial SP.
    pub sp: u16,
    /// Initial IP.
    pub ip: u16,
    /// Initial CS, relative to the load segment.
    pub cs: u16,
}

/// Why a file is not an MZ executable this tool understands.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MzError {
    /// Shorter than a header.
    Truncated,
    /// Does not start with `MZ`.
    BadSignature,
    /// The page count and last-page length disagree with the file's length.
    LengthMismatch {
        /// What the header says.
        header: u32,
        /// What the file has.
        file: u32,
    },
}

impl MzHeader {
    /// The 32 header bytes.
    pub fn to_bytes(&self) -> [u8; HEADER_LEN] {
        let len = self.file_len as usize;
        let last_page = (len % PAGE) as u16;
        let pages = len.div_ceil(PAGE) as u16;
        let words: [u16; 14] = [
            u16::from_le_bytes(*b"MZ"),
            last_page,
            pages,
            0, // relocations
            self.header_paragraphs,
            self.min_alloc,
            self.max_alloc,
            self.ss,
            self.sp,
            0, // checksum, unused by DOS
            self.ip,
            self.cs,
            0x1C, // relocation table offset (empty)
            0,    // overlay number
        ];
        let mut bytes = [0u8; HEADER_LEN];
        for (i, word) in words.iter().enumerate() {
            bytes[i * 2..i * 2 + 2].copy_from_slice(&word.to_le_bytes());
        }
        bytes
    }

    /// Reads a header and checks it against the file's length.
    pub fn parse(file: &[u8]) -> Result<Self, MzError> {
        if file.len() < HEADER_LEN {
            return Err(MzError::Truncated);
        }
        let word = |i: usize| u16::from_le_bytes([file[i * 2], file[i * 2 + 1]]);
        if word(0) != u16::from_le_bytes(*b"MZ") {
            return Err(MzError::BadSignature);
        }
        let (last_page, pages) = (u32::from(word(1)), u32::from(word(2)));
        let header_len = if last_page == 0 {
            pages * PAGE as u32
        } else {
            (pages - 1) * PAGE as u32 + last_page
        };
        if header_len != file.len() as u32 {
            return Err(MzError::LengthMismatch {
                header: header_len,
                file: file.len() as u32,
            });
        }
        Ok(Self {
            file_len: header_len,
            header_paragraphs: word(4),
            min_alloc: word(5),
            max_alloc: word(6),
            ss: word(7),
            sp: word(8),
            ip: word(10),
            cs: word(11),
        })
    }
}

/// The near segments of a program, as linked: its code segments and its data segment.
#[derive(Clone, Copy, Debug)]
pub struct Segments<'a> {
    /// The code segments' bytes, each from offset 0: the first holds the entry point, the
    /// others follow it in memory, each at a paragraph of its own.
    pub code: &'a [&'a [u8]],
    /// The data segment's initialised bytes (rodata, data), from offset 0.
    pub data: &'a [u8],
    /// The offset of the entry point in the code segment.
    pub entry: u16,
    /// The initial stack pointer in the data segment: the top of the stack.
    pub stack_top: u16,
    /// The data segment's whole size: data, bss and stack.
    pub data_total: u32,
    /// The offset in the data segment of the end marker, the data's last four bytes.
    pub end_marker: u16,
}

/// Bytes of the load guard.
pub const GUARD_LEN: usize = LOAD_GUARD_PARAGRAPHS as usize * 16;
/// Where the far data (the pack) starts in the file: after the header and the guard.
pub const PACK_AT: usize = HEADER_LEN + GUARD_LEN;
/// Where the guard's message starts in it.
const GUARD_MESSAGE_AT: usize = 0x30;
/// What the guard prints when the end marker is missing, for DOS's AH=09h.
pub const DAMAGED_MESSAGE: &[u8] = b"MAGICRAY: the program file is damaged or cut short\r\n$";

/// The load guard: 16-bit code run first, with CS at the load module's start and SS at the
/// data segment. It checks the end marker at `SS:end_marker`, wipes it (so a cut copy later
/// loaded at the same place cannot find it) and jumps to `entry` in the code segment
/// `code_paragraph` paragraphs on, DS and ES still the PSP; without the marker it prints
/// [`DAMAGED_MESSAGE`] and exits with code 9 (`ExitCode::Damaged`).
pub fn load_guard(code_paragraph: u16, entry: u16, end_marker: u16) -> [u8; GUARD_LEN] {
    let [marker_lo, marker_hi] = end_marker.to_le_bytes();
    let [code_lo, code_hi] = code_paragraph.to_le_bytes();
    let [entry_lo, entry_hi] = entry.to_le_bytes();
    let [m0, m1, m2, m3] = END_MARKER.to_le_bytes();
    let code: [u8; 0x2E] = [
        0x66,
        0x36,
        0x81,
        0x3E,
        marker_lo,
        marker_hi,
        m0,
        m1,
        m2,
        m3, // cmp dword ss:[marker], MRND
        0x75,
        0x14, // jne damaged (0x20)
        0x66,
        0x36,
        0xC7,
        0x06,
        marker_lo,
        marker_hi,
        0,
        0,
        0,
        0, // mov dword ss:[marker], 0
        0x8C,
        0xC8, // mov ax, cs
        0x05,
        code_lo,
        code_hi, // add ax, code_paragraph
        0x50,    // push ax
        0x68,
        entry_lo,
        entry_hi, // push entry
        0xCB,     // retf
        0x0E,     // damaged: push cs
        0x1F,     // pop ds
        0xBA,
        GUARD_MESSAGE_AT as u8,
        0, // mov dx, message
        0xB4,
        0x09, // mov ah, 9
        0xCD,
        0x21, // int 21h
        0xB8,
        0x09,
        0x4C, // mov ax, 4C09h
        0xCD,
        0x21, // int 21h
    ];
    let mut guard = [0u8; GUARD_LEN];
    guard[..code.len()].copy_from_slice(&code);
    guard[GUARD_MESSAGE_AT..GUARD_MESSAGE_AT + DAMAGED_MESSAGE.len()]
        .copy_from_slice(DAMAGED_MESSAGE);
    guard
}

/// Builds the whole .EXE from the far data and the near segments, guarded and sealed.
pub fn build(far_data: &[u8], segments: &Segments<'_>) -> Vec<u8> {
    let far_len = GUARD_LEN + paragraph_len(far_data.len());
    let code_len: usize = segments
        .code
        .iter()
        .map(|code| paragraph_len(code.len()))
        .sum();
    let data_len = paragraph_len(segments.data.len());
    let file_len = HEADER_LEN + far_len + code_len + data_len;
    let code_paragraph = (far_len / 16) as u16;
    let data_paragraph = code_paragraph + (code_len / 16) as u16;
    let beyond_image = segments.data_total.saturating_sub(data_len as u32);
    let header = MzHeader {
        file_len: file_len as u32,
        header_paragraphs: (HEADER_LEN / 16) as u16,
        min_alloc: beyond_image.div_ceil(16) as u16,
        max_alloc: 0xFFFF,
        ss: data_paragraph,
        sp: segments.stack_top,
        ip: 0,
        cs: 0,
    };
    let guard = load_guard(code_paragraph, segments.entry, segments.end_marker);
    let mut file = Vec::with_capacity(file_len);
    file.extend_from_slice(&header.to_bytes());
    let parts = [guard.as_slice(), far_data]
        .into_iter()
        .chain(segments.code.iter().copied())
        .chain(std::iter::once(segments.data));
    for part in parts {
        let end = file.len() + paragraph_len(part.len());
        file.extend_from_slice(part);
        file.resize(end, 0);
    }
    seal(&mut file);
    file
}

/// Writes the seal of `file` (its sum, the seal's bytes read as zero) into its header: after
/// `build`, and again by a test that changes a file on purpose and wants only the change seen.
pub fn seal(file: &mut [u8]) {
    let seal = seal_of(file);
    file[SEAL_AT..SEAL_AT + SEAL_LEN].copy_from_slice(&seal.to_le_bytes());
}

/// `bytes` rounded up to whole paragraphs of 16.
pub const fn paragraph_len(bytes: usize) -> usize {
    bytes.div_ceil(16) * 16
}

/// Where each code segment starts, in paragraphs from the first one's start.
pub fn code_paragraphs(code: &[&[u8]]) -> Vec<u16> {
    let mut at = 0;
    code.iter()
        .map(|code| {
            let start = at;
            at += (paragraph_len(code.len()) / 16) as u16;
            start
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_round_trips_and_matches_the_length() {
        let segments = Segments {
            code: &[&[0x90; 1000]],
            data: &[5; 40],
            entry: 0,
            stack_top: 0x8000,
            data_total: 0x8000,
            end_marker: 36,
        };
        let exe = build(&[7; 100], &segments);
        let header = MzHeader::parse(&exe).unwrap();
        assert_eq!(header.file_len as usize, exe.len());
        assert_eq!(exe.len(), PACK_AT + 112 + 1008 + 48);
        assert_eq!((header.cs, header.ip), (0, 0), "the guard runs first");
        assert_eq!(exe[HEADER_LEN..PACK_AT], load_guard(8 + 7, 0, 36));
        assert_eq!(header.ss, 8 + 7 + 63, "data right after the code");
        assert_eq!(header.sp, 0x8000);
        assert_eq!(header.min_alloc, (0x8000 - 48_u32).div_ceil(16) as u16);
        assert_eq!(&exe[PACK_AT..PACK_AT + 100], &[7; 100]);
        assert_eq!(exe[PACK_AT + 112], 0x90);
        assert_eq!(exe[PACK_AT + 112 + 1008], 5);
        let seal = u32::from_le_bytes(exe[SEAL_AT..SEAL_AT + SEAL_LEN].try_into().unwrap());
        assert_eq!(seal, seal_of(&exe), "sealed");
    }

    #[test]
    fn further_code_segments_follow_the_first_at_paragraphs_of_their_own() {
        let segments = Segments {
            code: &[&[0x90; 1000], &[0xC3; 20]],
            data: &[5; 40],
            entry: 0,
            stack_top: 0x8000,
            data_total: 0x8000,
            end_marker: 36,
        };
        let exe = build(&[7; 100], &segments);
        let header = MzHeader::parse(&exe).unwrap();
        assert_eq!(code_paragraphs(segments.code), [0, 63]);
        assert_eq!(header.ss, 8 + 7 + 63 + 2, "data after both code segments");
        assert_eq!(
            exe[PACK_AT + 112 + 1008],
            0xC3,
            "the second segment at its paragraph"
        );
        assert_eq!(exe[PACK_AT + 112 + 1008 + 32], 5);
        assert_eq!(exe.len(), PACK_AT + 112 + 1008 + 32 + 48);
    }

    #[test]
    fn a_length_that_disagrees_is_refused() {
        let segments = Segments {
            code: &[&[0x90; 600]],
            data: &[],
            entry: 0,
            stack_top: 0x1000,
            data_total: 0x1000,
            end_marker: 0,
        };
        let mut exe = build(&[], &segments);
        exe.push(0);
        assert!(matches!(
            MzHeader::parse(&exe),
            Err(MzError::LengthMismatch { .. })
        ));
        assert_eq!(MzHeader::parse(b"ZM"), Err(MzError::Truncated));
        let mut bad = exe.clone();
        bad[0] = b'X';
        assert_eq!(MzHeader::parse(&bad), Err(MzError::BadSignature));
    }
}
