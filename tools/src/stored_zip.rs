//! A zip archive written by hand, its files stored (not compressed): what a js-dos bundle
//! (`.jsdos`) is.
//!
//! The layout is the plain one of PKWARE's APPNOTE: for each file a local header and its
//! bytes, then the central directory (one entry a file, pointing back at its local header),
//! then the end-of-central-directory record. Method 0 (stored), no data descriptors, no
//! zip64: every size and offset must fit in 32 bits and there are at most 65,535 files,
//! which a bundle of one program is far from. Times are the DOS epoch (1980-01-01 00:00),
//! so the same files always give the same bytes.

/// "PK\x03\x04": a local file header.
const LOCAL_HEADER: u32 = 0x0403_4b50;
/// "PK\x01\x02": a central directory entry.
const CENTRAL_ENTRY: u32 = 0x0201_4b50;
/// "PK\x05\x06": the end of the central directory.
const END_OF_DIRECTORY: u32 = 0x0605_4b50;
/// Version 2.0, the first with folders; enough to extract stored files.
const VERSION_NEEDED: u16 = 20;
/// Bit 11 of the flags: the names are UTF-8.
const UTF8_NAMES: u16 = 1 << 11;
/// 1980-01-01 in the DOS date format (day 1, month 1, year 0).
const DOS_EPOCH_DATE: u16 = (1 << 5) | 1;

/// A zip archive being assembled in memory.
#[derive(Debug, Default)]
pub struct StoredZip {
    bytes: Vec<u8>,
    directory: Vec<u8>,
    files: u16,
}

impl StoredZip {
    /// An empty archive.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a file; `name` uses `/` between folders (`.jsdos/dosbox.conf`).
    pub fn add(&mut self, name: &str, contents: &[u8]) -> Result<(), String> {
        let name_len = u16::try_from(name.len())
            .map_err(|_| format!("the zip entry name {name:?} is too long"))?;
        let size = u32::try_from(contents.len())
            .map_err(|_| format!("{name} is too big for a zip without zip64"))?;
        let offset = u32::try_from(self.bytes.len())
            .map_err(|_| "the zip is too big for a zip without zip64".to_owned())?;
        self.files = self
            .files
            .checked_add(1)
            .ok_or("too many files for a zip without zip64")?;
        let crc = crc32fast::hash(contents);

        let local = &mut self.bytes;
        put32(local, LOCAL_HEADER);
        put_common_fields(local, crc, size, name_len);
        put16(local, 0); // extra field length
        local.extend_from_slice(name.as_bytes());
        local.extend_from_slice(contents);

        let central = &mut self.directory;
        put32(central, CENTRAL_ENTRY);
        put16(central, VERSION_NEEDED); // version made by: MS-DOS, 2.0
        put_common_fields(central, crc, size, name_len);
        put16(central, 0); // extra field length
        put16(central, 0); // comment length
        put16(central, 0); // disk number
        put16(central, 0); // internal attributes
        put32(central, 0); // external attributes
        put32(central, offset);
        central.extend_from_slice(name.as_bytes());
        Ok(())
    }

    /// The finished archive.
    pub fn finish(self) -> Result<Vec<u8>, String> {
        let Self {
            mut bytes,
            directory,
            files,
        } = self;
        let too_big = || "the zip is too big for a zip without zip64".to_owned();
        let directory_offset = u32::try_from(bytes.len()).map_err(|_| too_big())?;
        let directory_len = u32::try_from(directory.len()).map_err(|_| too_big())?;
        bytes.extend_from_slice(&directory);
        put32(&mut bytes, END_OF_DIRECTORY);
        put16(&mut bytes, 0); // this disk
        put16(&mut bytes, 0); // the disk where the directory starts
        put16(&mut bytes, files); // entries on this disk
        put16(&mut bytes, files); // entries in all
        put32(&mut bytes, directory_len);
        put32(&mut bytes, directory_offset);
        put16(&mut bytes, 0); // comment length
        Ok(bytes)
    }
}

/// The fields a local header and a central entry share, from "version needed" to the name's
/// length.
fn put_common_fields(out: &mut Vec<u8>, crc: u32, size: u32, name_len: u16) {
    put16(out, VERSION_NEEDED);
    put16(out, UTF8_NAMES);
    put16(out, 0); // method: stored
    put16(out, 0); // time: 00:00:00
    put16(out, DOS_EPOCH_DATE);
    put32(out, crc);
    put32(out, size); // compressed size
    put32(out, size); // uncompressed size
    put16(out, name_len);
}

fn put16(out: &mut Vec<u8>, value: u16) {
    out.extend_from_slice(&value.to_le_bytes());
}

fn put32(out: &mut Vec<u8>, value: u32) {
    out.extend_from_slice(&value.to_le_bytes());
}
