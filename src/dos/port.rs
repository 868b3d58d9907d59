//! Typed x86 port I/O: `Port<u8>` for the VGA, PIC, PIT and keyboard controller, and
//! `Port<u16>` for the VGA's index/data pairs, which take the index and the value in one write.

use core::arch::asm;
use core::marker::PhantomData;

/// A value that can be moved through an I/O port.
pub trait PortValue: Copy {
    /// Reads a value from `port`.
    ///
    /// # Safety
    /// Reading a port can have side effects on the device behind it (the keyboard
    /// controller's buffer, the VGA attribute flip-flop); the caller must want them.
    unsafe fn read_from(port: u16) -> Self;

    /// Writes a value to `port`.
    ///
    /// # Safety
    /// Writing a port reprograms hardware; the caller must know what the device does with it.
    unsafe fn write_to(port: u16, value: Self);
}

impl PortValue for u8 {
    unsafe fn read_from(port: u16) -> Self {
        let value: u8;
        // SAFETY: `in al, dx` only reads the port; the caller accepts its side effects.
        unsafe {
            asm!("in al, dx", out("al") value, in("dx") port, options(nomem, nostack, preserves_flags))
        };
        value
    }

    unsafe fn write_to(port: u16, value: Self) {
        // SAFETY: `out dx, al` only writes the port; the caller knows the device.
        unsafe {
            asm!("out dx, al", in("dx") port, in("al") value, options(nomem, nostack, preserves_flags))
        };
    }
}

impl PortValue for u16 {
    unsafe fn read_from(port: u16) -> Self {
        let value: u16;
        // SAFETY: `in ax, dx` only reads the port pair; the caller accepts its side effects.
        unsafe {
            asm!("in ax, dx", out("ax") value, in("dx") port, options(nomem, nostack, preserves_flags))
        };
        value
    }

    unsafe fn write_to(port: u16, value: Self) {
        // SAFETY: `out dx, ax` writes the low byte to `port` and the high byte to `port + 1`;
        // the caller knows the device.
        unsafe {
            asm!("out dx, ax", in("dx") port, in("ax") value, options(nomem, nostack, preserves_flags))
        };
    }
}

/// An I/O port carrying values of type `T`.
pub struct Port<T: PortValue> {
    number: u16,
    value: PhantomData<T>,
}

impl<T: PortValue> Port<T> {
    /// The port with this number.
    pub const fn new(number: u16) -> Self {
        Self {
            number,
            value: PhantomData,
        }
    }

    /// Reads the port.
    ///
    /// # Safety
    /// See [`PortValue::read_from`].
    pub unsafe fn read(&self) -> T {
        // SAFETY: forwarded to the caller.
        unsafe { T::read_from(self.number) }
    }

    /// Writes the port.
    ///
    /// # Safety
    /// See [`PortValue::write_to`].
    pub unsafe fn write(&self, value: T) {
        // SAFETY: forwarded to the caller.
        unsafe { T::write_to(self.number, value) }
    }
}
