//! The MZ executable format: the header DOS reads to load and start MAGICRAY.EXE.
//!
//! The game needs no relocations: the near code finds its far data from the PSP's segment,
//! so the header is the 28 fixed bytes padded to two paragraphs. The load module is the far
//! data (paragraph-aligned) followed by the near image; CS and SS point at the near image,
//! and `min_alloc` adds room for the bss and the stack after it.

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

/// Builds the whole .EXE from the far data and the near image.
///
/// `near_image` starts at offset 0 of the near segment; `entry` is the offset of `_start`,
/// `stack_top` the initial SP, and `near_total` the whole near segment's size (image, bss,
/// stack), from which `min_alloc` follows.
pub fn build(
    far_data: &[u8],
    near_image: &[u8],
    entry: u16,
    stack_top: u16,
    near_total: u32,
) -> Vec<u8> {
    let far_len = far_data.len().div_ceil(16) * 16;
    let near_image_len = near_image.len().div_ceil(16) * 16;
    let file_len = HEADER_LEN + far_len + near_image_len;
    let near_paragraph = (far_len / 16) as u16;
    let beyond_image = near_total.saturating_sub(near_image_len as u32);
    let header = MzHeader {
        file_len: file_len as u32,
        header_paragraphs: (HEADER_LEN / 16) as u16,
        min_alloc: beyond_image.div_ceil(16) as u16,
        max_alloc: 0xFFFF,
        ss: near_paragraph,
        sp: stack_top,
        ip: entry,
        cs: near_paragraph,
    };
    let mut file = Vec::with_capacity(file_len);
    file.extend_from_slice(&header.to_bytes());
    file.extend_from_slice(far_data);
    file.resize(HEADER_LEN + far_len, 0);
    file.extend_from_slice(near_image);
    file.resize(file_len, 0);
    file
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_round_trips_and_matches_the_length() {
        let exe = build(&[7; 100], &[0x90; 1000], 0, 0x8000, 0x8000);
        let header = MzHeader::parse(&exe).unwrap();
        assert_eq!(header.file_len as usize, exe.len());
        assert_eq!(exe.len(), 32 + 112 + 1008);
        assert_eq!(header.cs, 7);
        assert_eq!(header.ss, 7);
        assert_eq!(header.sp, 0x8000);
        assert_eq!(header.min_alloc, (0x8000 - 1008_u32).div_ceil(16) as u16);
        assert_eq!(&exe[32..132], &[7; 100]);
        assert_eq!(exe[32 + 112], 0x90);
    }

    #[test]
    fn a_length_that_disagrees_is_refused() {
        let mut exe = build(&[], &[0x90; 600], 0, 0x1000, 0x1000);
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
