//! The C ABI of `respect` as a static and a shared library (`librespect.a`,
//! `librespect.so`). All entry points live in the core crate's `src/ffi/`;
//! this crate only links them into C artefacts.
//!
//! Without the `std` feature the library is `#![no_std]` and provides the
//! panic handler itself (the kernels contain no reachable panic; the handler
//! aborts through an infinite loop rather than unwinding into C).
#![cfg_attr(not(feature = "std"), no_std)]

pub use respect_core::ffi::*;

#[cfg(not(feature = "std"))]
#[panic_handler]
fn panic(_info: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}

/// The precompiled `core` is built for unwinding and its unwind tables name
/// this personality routine; with `panic = "abort"` (profile `nostd`) it is
/// never called. Only the no_std C library defines it.
#[cfg(not(feature = "std"))]
#[no_mangle]
pub extern "C" fn rust_eh_personality() {}
