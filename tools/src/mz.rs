//! The MZ executable format: the header DOS reads to load and start MAGICRAY.EXE.
//!
//! The game needs no relocations: the code finds its far data from the PSP's segment and its
//! data segment from SS, so the header is the 28 fixed bytes padded to two paragraphs. The
//! load module is the far data, then the code segment's image, then the data segment's image
//! (each paragraph-aligned). CS points at the code, SS at the data, and `min_alloc` adds room
//! for the bss and the stack after the data.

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
}

/// Builds the whole .EXE from the far data and the two near segments.
pub fn build(far_data: &[u8], segments: &Segments<'_>) -> Vec<u8> {
    let far_len = paragraph_len(far_data.len());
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
        ip: segments.entry,
        cs: code_paragraph,
    };
    let mut file = Vec::with_capacity(file_len);
    file.extend_from_slice(&header.to_bytes());
    let parts = std::iter::once(far_data)
        .chain(segments.code.iter().copied())
        .chain(std::iter::once(segments.data));
    for part in parts {
        let end = file.len() + paragraph_len(part.len());
        file.extend_from_slice(part);
        file.resize(end, 0);
    }
    file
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
        };
        let exe = build(&[7; 100], &segments);
        let header = MzHeader::parse(&exe).unwrap();
        assert_eq!(header.file_len as usize, exe.len());
        assert_eq!(exe.len(), 32 + 112 + 1008 + 48);
        assert_eq!(header.cs, 7, "code right after the far data");
        assert_eq!(header.ss, 7 + 63, "data right after the code");
        assert_eq!(header.sp, 0x8000);
        assert_eq!(header.min_alloc, (0x8000 - 48_u32).div_ceil(16) as u16);
        assert_eq!(&exe[32..132], &[7; 100]);
        assert_eq!(exe[32 + 112], 0x90);
        assert_eq!(exe[32 + 112 + 1008], 5);
    }

    #[test]
    fn further_code_segments_follow_the_first_at_paragraphs_of_their_own() {
        let segments = Segments {
            code: &[&[0x90; 1000], &[0xC3; 20]],
            data: &[5; 40],
            entry: 0,
            stack_top: 0x8000,
            data_total: 0x8000,
        };
        let exe = build(&[7; 100], &segments);
        let header = MzHeader::parse(&exe).unwrap();
        assert_eq!(code_paragraphs(segments.code), [0, 63]);
        assert_eq!(header.ss, 7 + 63 + 2, "data after both code segments");
        assert_eq!(
            exe[32 + 112 + 1008],
            0xC3,
            "the second segment at its paragraph"
        );
        assert_eq!(exe[32 + 112 + 1008 + 32], 5);
        assert_eq!(exe.len(), 32 + 112 + 1008 + 32 + 48);
    }

    #[test]
    fn a_length_that_disagrees_is_refused() {
        let segments = Segments {
            code: &[&[0x90; 600]],
            data: &[],
            entry: 0,
            stack_top: 0x1000,
            data_total: 0x1000,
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
