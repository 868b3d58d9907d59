//! Reading a map file from disk, bounded: at most [`MAX_MAP_BYTES`] of it (a map of 64x64
//! cells is a few kilobytes, a Tiled map some tens), so that a huge or endless file is
//! refused at once instead of filling memory; as UTF-8 text with a leading byte-order mark
//! (which some editors write) skipped, so that it cannot turn a map's first line into
//! something else.

use std::io::Read;
use std::path::Path;

/// The most bytes a map file (text, Tiled, or a Tiled map's tileset) may have: 1 MiB.
pub const MAX_MAP_BYTES: u64 = 1 << 20;

/// The UTF-8 byte-order mark, as a character.
const BYTE_ORDER_MARK: char = '\u{feff}';

/// Reads at most `limit` bytes from `source`; refuses a source with more, having read only
/// one byte past the limit.
pub fn read_at_most(source: impl Read, limit: u64) -> std::io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    source.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(std::io::Error::other(format!(
            "the file is larger than {limit} bytes, the most a map may be"
        )));
    }
    Ok(bytes)
}

/// The file at `path`, at most [`MAX_MAP_BYTES`] of it (see [`read_at_most`]).
pub fn read_bytes(path: &Path) -> std::io::Result<Vec<u8>> {
    read_at_most(std::fs::File::open(path)?, MAX_MAP_BYTES)
}

/// The text of the map file at `path`: at most [`MAX_MAP_BYTES`], UTF-8, without its
/// byte-order mark if it has one. The error says why, without the file's name.
pub fn read_text(path: &Path) -> Result<String, String> {
    let bytes = read_bytes(path).map_err(|error| format!("cannot read: {error}"))?;
    let text = String::from_utf8(bytes)
        .map_err(|_| "cannot read: the file is not UTF-8 text".to_owned())?;
    Ok(match text.strip_prefix(BYTE_ORDER_MARK) {
        Some(rest) => rest.to_owned(),
        None => text,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_endless_source_is_refused_after_one_byte_past_the_limit() {
        let mut source = std::io::repeat(b'?').take(u64::MAX);
        let error = read_at_most(&mut source, 1024).unwrap_err();
        assert_eq!(
            error.to_string(),
            "the file is larger than 1024 bytes, the most a map may be"
        );
        assert_eq!(source.limit(), u64::MAX - 1025, "read one byte past it");
        assert_eq!(read_at_most(&b"1111"[..], 4).unwrap(), b"1111");
    }
}
