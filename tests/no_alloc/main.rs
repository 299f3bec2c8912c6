//! Every kernel allocates nothing: a counting global allocator (per thread,
//! so parallel tests do not disturb each other) wraps the system allocator
//! and each kernel call is checked to make zero allocations.
//! One file per domain; add each new kernel to its domain's file.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Asserts that `f` makes no allocation.
macro_rules! assert_no_alloc {
    ($name:expr, $body:expr) => {
        assert_eq!($crate::allocations(|| $body), 0, "{} allocated", $name)
    };
}

mod atmosphere;
mod disk;
mod emission;
mod fourier;
mod radiation;
mod special;

struct Counting;

thread_local! {
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        COUNT.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Runs `f` and returns how many allocations it made on this thread.
pub fn allocations<R>(f: impl FnOnce() -> R) -> usize {
    let before = COUNT.with(|c| c.get());
    std::hint::black_box(f());
    COUNT.with(|c| c.get()) - before
}

#[test]
fn the_counter_counts() {
    assert!(allocations(|| vec![1.0f64; 8]) >= 1);
}
