//! DOS services through INT 21h: files, memory blocks, the DOS version, vectors, exit.
//!
//! Each function wraps one DOS call. Buffers are near: their 32-bit Rust addresses are below
//! 64 KiB, so the low 16 bits are the offset DOS wants in DS:DX (DS is the near segment).

use core::arch::asm;

/// The oldest DOS this program runs on (for AH=4Ah and AH=48h as used here).
pub const MIN_DOS_MAJOR: u8 = 3;

/// A DOS error code (the value in AX when DOS sets the carry flag).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DosError(pub u16);

/// Calls INT 21h with AX, BX, CX, DX and DS:DX, returning AX, or the error in AX when DOS
/// sets the carry flag.
///
/// # Safety
/// The caller must pass a DOS function whose buffers (through DS:DX) are valid for it.
unsafe fn call(ax: u16, bx: u16, cx: u16, dx: u16) -> Result<u16, DosError> {
    let result: u16;
    let carry: u32;
    // SAFETY: INT 21h with DS = the near segment; the caller vouches for the function and its
    // buffers. DOS preserves the registers not listed as outputs except those we clobber.
    unsafe {
        asm!(
            "int 0x21",
            "sbb {carry:e}, {carry:e}",
            carry = out(reg) carry,
            inout("ax") ax => result,
            inout("bx") bx => _,
            inout("cx") cx => _,
            inout("dx") dx => _,
        );
    }
    if carry != 0 {
        Err(DosError(result))
    } else {
        Ok(result)
    }
}

/// The low 16 bits of a near pointer: its offset in DS.
fn near_offset<T: ?Sized>(pointer: *const T) -> u16 {
    pointer as *const u8 as usize as u16
}

/// Writes `bytes` to a file handle (1 is standard output, 2 standard error).
pub fn write(handle: u16, bytes: &[u8]) -> Result<u16, DosError> {
    let len = u16::try_from(bytes.len()).unwrap_or(u16::MAX);
    // SAFETY: AH=40h reads `len` bytes at DS:DX, which is `bytes`.
    unsafe { call(0x4000, handle, len, near_offset(bytes.as_ptr())) }
}

/// Creates (or truncates) the file named by the NUL-terminated `name` and returns its handle.
pub fn create(name: &[u8]) -> Result<u16, DosError> {
    if name.last() != Some(&0) {
        return Err(DosError(2));
    }
    // SAFETY: AH=3Ch reads the ASCIIZ name at DS:DX, which ends in NUL inside `name`.
    unsafe { call(0x3C00, 0, 0, near_offset(name.as_ptr())) }
}

/// Opens the existing file named by the NUL-terminated `name` for reading (AH=3Dh, AL=0)
/// and returns its handle; error 2 means there is no such file.
pub fn open_read(name: &[u8]) -> Result<u16, DosError> {
    if name.last() != Some(&0) {
        return Err(DosError(2));
    }
    // SAFETY: AH=3Dh reads the ASCIIZ name at DS:DX, which ends in NUL inside `name`.
    unsafe { call(0x3D00, 0, 0, near_offset(name.as_ptr())) }
}

/// Reads up to `out.len()` bytes from a file handle (AH=3Fh); returns how many (0 at the end).
pub fn read(handle: u16, out: &mut [u8]) -> Result<u16, DosError> {
    let len = u16::try_from(out.len()).unwrap_or(u16::MAX);
    // SAFETY: AH=3Fh writes at most `len` bytes at DS:DX, which is `out`.
    unsafe { call(0x3F00, handle, len, near_offset(out.as_ptr())) }
}

/// Moves a file's position to `offset` from its start, or from its end with `from_end`
/// (AH=42h), and returns the new position: `seek(h, 0, true)` is the file's length.
pub fn seek(handle: u16, offset: u32, from_end: bool) -> Result<u32, DosError> {
    let (low, high): (u16, u16);
    let carry: u32;
    // SAFETY: AH=42h takes the handle in BX and the offset in CX:DX and returns the position
    // in DX:AX; no buffers.
    unsafe {
        asm!(
            "int 0x21",
            "sbb {carry:e}, {carry:e}",
            carry = out(reg) carry,
            inout("ax") 0x4200u16 | (u16::from(from_end) * 2) => low,
            in("bx") handle,
            in("cx") (offset >> 16) as u16,
            inout("dx") offset as u16 => high,
        );
    }
    if carry != 0 {
        Err(DosError(low))
    } else {
        Ok(u32::from(high) << 16 | u32::from(low))
    }
}

/// Closes a file handle.
pub fn close(handle: u16) -> Result<(), DosError> {
    // SAFETY: AH=3Eh takes only the handle in BX.
    unsafe { call(0x3E00, handle, 0, 0) }.map(|_| ())
}

/// Deletes the file named by the NUL-terminated `name` (AH=41h); error 2 means there was none.
pub fn delete(name: &[u8]) -> Result<(), DosError> {
    if name.last() != Some(&0) {
        return Err(DosError(2));
    }
    // SAFETY: AH=41h reads the ASCIIZ name at DS:DX, which ends in NUL inside `name`.
    unsafe { call(0x4100, 0, 0, near_offset(name.as_ptr())) }.map(|_| ())
}

/// Renames the file `from` to `to` (AH=56h, both NUL-terminated); fails if `to` exists.
pub fn rename(from: &[u8], to: &[u8]) -> Result<(), DosError> {
    if from.last() != Some(&0) || to.last() != Some(&0) {
        return Err(DosError(2));
    }
    let ax: u16;
    let carry: u8;
    // SAFETY: AH=56h reads the ASCIIZ names at DS:DX and ES:DI (ES = DS, the near segment),
    // which end in NUL inside `from` and `to`.
    unsafe {
        asm!(
            "int 0x21",
            "setc {carry}",
            carry = out(reg_byte) carry,
            inout("ax") 0x5600u16 => ax,
            in("dx") near_offset(from.as_ptr()),
            in("di") near_offset(to.as_ptr()),
        );
    }
    if carry != 0 {
        Err(DosError(ax))
    } else {
        Ok(())
    }
}

/// DOS's "file not found".
pub const FILE_NOT_FOUND: DosError = DosError(2);

/// The error reported for a write that wrote less than asked (a full disk): "write fault".
pub const SHORT_WRITE: DosError = DosError(0x1D);

/// The open [`AtomicFile`]: its handle (0: none) and its temporary name. One is enough: an
/// image has one file open at a time (the main image's recording is committed before its
/// state is written; a screenshot during play is written by the cold image, which has its own
/// copy of this); a second one open at once would not be deleted on the way out.
struct Pending {
    handle: u16,
    name: [u8; 64],
}

/// Plain memory, not atomics (whose byte-by-byte copies cost the code segment bytes): only
/// the program's one flow of control touches it, never an interrupt handler, and each use
/// is a short borrow ([`pending`]) that ends before the next.
static mut PENDING: Pending = Pending {
    handle: 0,
    name: [0; 64],
};

/// The open file's record, for one short use.
fn pending() -> &'static mut Pending {
    let place = &raw mut PENDING;
    // SAFETY: see `PENDING`: a DOS program has one flow of control, no interrupt handler
    // touches `PENDING`, and every caller drops the borrow before another is made.
    unsafe { &mut *place }
}

/// Closes and deletes the temporary file of an [`AtomicFile`] still open: called on the way
/// out ([`super::exit::exit`], and the cold image's panic), so that a panic or a failure
/// while a file is being written leaves no temporary file behind.
pub fn abandon_pending() {
    let open = pending();
    if open.handle != 0 {
        let _ = close(open.handle);
        let _ = delete(&open.name);
        open.handle = 0;
    }
}

/// A file written whole or not at all: the bytes go to a temporary name beside the target
/// (the target's last character turned into `$`, or `~` if it is one), and only
/// [`AtomicFile::commit`] puts the file in the target's place, deleting the old one first
/// (a rename onto an existing name fails). A failed write deletes the temporary file, so a
/// full disk never leaves a partial file under either name; one still open on the way out
/// is deleted too ([`abandon_pending`]).
pub struct AtomicFile {
    handle: u16,
    target: [u8; 64],
    temporary: [u8; 64],
}

impl AtomicFile {
    /// Creates the temporary file for the NUL-terminated `target` (at most 64 bytes).
    pub fn create(target: &[u8]) -> Result<Self, DosError> {
        let mut file = Self {
            handle: 0,
            target: [0; 64],
            temporary: [0; 64],
        };
        let len = target.len();
        if !(2..=64).contains(&len) {
            return Err(DosError(2));
        }
        file.target[..len].copy_from_slice(target);
        file.temporary = file.target;
        let last = &mut file.temporary[len - 2];
        *last = if *last == b'$' { b'~' } else { b'$' };
        file.handle = create(&file.temporary[..len])?;
        let open = pending();
        if open.handle == 0 {
            open.handle = file.handle;
            open.name = file.temporary;
        }
        Ok(file)
    }

    /// Takes the file off the record [`abandon_pending`] deletes.
    fn settled(&self) {
        let open = pending();
        if open.handle == self.handle {
            open.handle = 0;
        }
    }

    /// Writes `bytes`; a write DOS refuses or cuts short deletes the temporary file.
    pub fn write(&self, bytes: &[u8]) -> Result<(), DosError> {
        match write(self.handle, bytes) {
            Ok(written) if usize::from(written) == bytes.len() => Ok(()),
            result => {
                self.abandon();
                Err(result.err().unwrap_or(SHORT_WRITE))
            }
        }
    }

    /// Closes the file and renames it over the target; if that fails, the temporary file
    /// is deleted and the target is as it was, or gone.
    pub fn commit(self) -> Result<(), DosError> {
        self.settled();
        let result = close(self.handle)
            .and_then(|()| match delete(&self.target) {
                Ok(()) | Err(FILE_NOT_FOUND) => Ok(()),
                Err(error) => Err(error),
            })
            .and_then(|()| rename(&self.temporary, &self.target));
        if result.is_err() {
            let _ = delete(&self.temporary);
        }
        result
    }

    /// Closes and deletes the temporary file.
    fn abandon(&self) {
        self.settled();
        let _ = close(self.handle);
        let _ = delete(&self.temporary);
    }
}

#[cfg(feature = "cold")]
/// Writes a whole file `name` (NUL-terminated) as an [`AtomicFile`].
pub fn write_file(name: &[u8], bytes: &[u8]) -> Result<(), DosError> {
    let file = AtomicFile::create(name)?;
    file.write(bytes)?;
    file.commit()
}

/// The DOS version as (major, minor).
pub fn version() -> (u8, u8) {
    // SAFETY: AH=30h only returns the version in AX (BX and CX are clobbered).
    let ax = unsafe { call(0x3000, 0, 0, 0) }.unwrap_or(0);
    (ax as u8, (ax >> 8) as u8)
}

/// Resizes the memory block at `segment` to `paragraphs` (AH=4Ah).
///
/// # Safety
/// `segment` must be a block this program owns (its PSP), and nothing the program uses may
/// lie past the new size.
pub unsafe fn resize_block(segment: u16, paragraphs: u16) -> Result<(), DosError> {
    let ax: u16;
    let carry: u8;
    // SAFETY: AH=4Ah takes the block in ES; ES is saved and restored around the call, so
    // compiled code sees ES = DS again afterwards.
    unsafe {
        asm!(
            "push es",
            "mov es, {segment:x}",
            "int 0x21",
            "setc {carry}",
            "pop es",
            segment = in(reg) segment,
            carry = out(reg_byte) carry,
            inout("ax") 0x4A00u16 => ax,
            inout("bx") paragraphs => _,
        );
    }
    if carry != 0 {
        Err(DosError(ax))
    } else {
        Ok(())
    }
}

/// Allocates `paragraphs` of conventional memory and returns the block's segment (AH=48h).
pub fn allocate(paragraphs: u16) -> Result<u16, DosError> {
    // SAFETY: AH=48h takes the size in BX and returns a segment in AX; no buffers.
    unsafe { call(0x4800, paragraphs, 0, 0) }
}

/// An interrupt vector as (segment, offset), read with AH=35h.
pub fn vector(number: u8) -> (u16, u16) {
    let segment: u16;
    let offset: u16;
    // SAFETY: AH=35h returns the vector in ES:BX; ES is read and put back before the block ends.
    unsafe {
        asm!(
            "push es",
            "int 0x21",
            "mov {segment:x}, es",
            "pop es",
            segment = out(reg) segment,
            inout("ax") 0x3500u16 | u16::from(number) => _,
            out("bx") offset,
        );
    }
    (segment, offset)
}

/// Ends the program with `code` (AH=4Ch). Everything hooked must have been put back.
pub fn terminate(code: u8) -> ! {
    // SAFETY: AH=4Ch returns to DOS and never comes back.
    unsafe { asm!("int 0x21", in("ax") 0x4C00u16 | u16::from(code), options(noreturn)) }
}

/// Sets an interrupt vector to `offset` in the code segment (AH=25h with DS = CS).
///
/// # Safety
/// `offset` must be the entry of an interrupt handler in the code segment that keeps every
/// register and ends with IRET (or chains to the old handler); the caller must put the old
/// vector back before the program ends.
pub unsafe fn set_vector_in_code(number: u8, offset: u16) {
    // SAFETY: DS is pointed at the code segment only for the call and restored before the
    // block ends; the caller vouches for the handler.
    unsafe {
        asm!(
            "push ds",
            "push cs",
            "pop ds",
            "int 0x21",
            "pop ds",
            in("ax") 0x2500u16 | u16::from(number),
            in("dx") offset,
        );
    }
}

/// Sets an interrupt vector to `segment:offset` (AH=25h with DS = `segment`).
///
/// # Safety
/// `segment:offset` must be a handler that was there before (a vector read with [`vector`]),
/// being put back.
pub unsafe fn set_vector_far(number: u8, segment: u16, offset: u16) {
    // SAFETY: DS is set to the handler's segment only for the call and restored before the
    // block ends; the caller vouches that the handler is the one that was there before.
    unsafe {
        asm!(
            "push ds",
            "mov ds, {segment:x}",
            "int 0x21",
            "pop ds",
            segment = in(reg) segment,
            in("ax") 0x2500u16 | u16::from(number),
            in("dx") offset,
        );
    }
}
