//! Memory for big numbers. GMP and MPFR allocate a block for every
//! integer, rational and float they make, and a kernel that builds a few
//! dozen of them per node spends a quarter of its time in glibc's malloc
//! and free. [`use_mimalloc_for_gmp`] hands GMP (and MPFR, which uses
//! GMP's functions) to mimalloc; the `sadr` binary also makes mimalloc
//! Rust's global allocator. Numbers are not changed: only where their
//! limbs live.

use gmp_mpfr_sys::gmp;
use libmimalloc_sys::{mi_free, mi_malloc, mi_realloc};
use std::ffi::c_void;

/// GMP's contract: an allocation never fails (its default aborts too).
fn non_null(p: *mut c_void) -> *mut c_void {
    if p.is_null() {
        eprintln!("sadr: out of memory");
        std::process::abort();
    }
    p
}

extern "C" fn gmp_alloc(size: usize) -> *mut c_void {
    // SAFETY: mi_malloc has no preconditions.
    non_null(unsafe { mi_malloc(size) })
}

unsafe extern "C" fn gmp_realloc(p: *mut c_void, _old: usize, new: usize) -> *mut c_void {
    // SAFETY: GMP passes a block it got from gmp_alloc / gmp_realloc.
    non_null(unsafe { mi_realloc(p, new) })
}

unsafe extern "C" fn gmp_free(p: *mut c_void, _size: usize) {
    // SAFETY: as for gmp_realloc.
    unsafe { mi_free(p) }
}

/// Route GMP's and MPFR's allocations to mimalloc.
///
/// # Safety
/// Call it before the process makes its first big number (first thing
/// in `main`): a block malloc gave must not reach mi_free. Later calls
/// are harmless only if nothing was allocated in between; call it once.
pub unsafe fn use_mimalloc_for_gmp() {
    // SAFETY: the caller guarantees no GMP block is live yet.
    unsafe { gmp::set_memory_functions(Some(gmp_alloc), Some(gmp_realloc), Some(gmp_free)) }
}

/// Rust's global allocator, on mimalloc: `mi_malloc` itself whenever it
/// meets the layout, as the standard library's `System` allocator uses
/// plain `malloc` (alignment at most 16, the guaranteed alignment of a
/// block of at least 16 bytes, `MI_MAX_ALIGN_SIZE`, and not above the
/// size); `mi_malloc_aligned` otherwise. The `mimalloc` crate calls the
/// aligned entry for every layout, whose fast path serves only blocks up
/// to 1 KiB: a node's curve list is several.
pub struct Allocator;

/// Whether plain `mi_malloc` meets the layout's alignment.
fn plain(size: usize, align: usize) -> bool {
    align <= 16 && align <= size
}

/// A new block for `layout` (zeroed if asked) from the cheapest mimalloc
/// entry that meets it.
#[inline]
fn block(layout: std::alloc::Layout, zeroed: bool) -> *mut u8 {
    use libmimalloc_sys::{mi_malloc_aligned, mi_zalloc, mi_zalloc_aligned};
    let (size, align) = (layout.size(), layout.align());
    // SAFETY: mimalloc's allocation functions have no preconditions.
    let p = unsafe {
        match (plain(size, align), zeroed) {
            (true, false) => mi_malloc(size),
            (true, true) => mi_zalloc(size),
            (false, false) => mi_malloc_aligned(size, align),
            (false, true) => mi_zalloc_aligned(size, align),
        }
    };
    p as *mut u8
}

// SAFETY: every block comes from mimalloc with at least the layout's
// alignment (`plain`, else the aligned entry points), and is freed or
// resized by mimalloc.
unsafe impl std::alloc::GlobalAlloc for Allocator {
    #[inline]
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        block(layout, false)
    }

    #[inline]
    unsafe fn alloc_zeroed(&self, layout: std::alloc::Layout) -> *mut u8 {
        block(layout, true)
    }

    #[inline]
    unsafe fn dealloc(&self, ptr: *mut u8, _layout: std::alloc::Layout) {
        // SAFETY: the caller passes a block this allocator gave.
        unsafe { mi_free(ptr as *mut c_void) }
    }

    #[inline]
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, new: usize) -> *mut u8 {
        // SAFETY: the caller passes a block this allocator gave, with its
        // layout; the new block keeps the alignment by the same rule.
        unsafe {
            if plain(new, layout.align()) {
                mi_realloc(ptr as *mut c_void, new) as *mut u8
            } else {
                libmimalloc_sys::mi_realloc_aligned(ptr as *mut c_void, new, layout.align())
                    as *mut u8
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::alloc::{GlobalAlloc, Layout};

    /// Every layout gets a block with its alignment, zeroed when asked,
    /// and a resized block keeps both the alignment and the contents.
    #[test]
    fn blocks_have_their_layouts_alignment_and_keep_their_contents() {
        for align in [1, 2, 4, 8, 16, 32, 64, 4096] {
            for size in [1, 7, 8, 9, 15, 16, 17, 24, 100, 1000, 1025, 5000, 100_000] {
                let layout = Layout::from_size_align(size, align).unwrap();
                // SAFETY: non-zero sizes; every block is freed by the same
                // allocator with its layout.
                unsafe {
                    let p = Allocator.alloc(layout);
                    assert!(
                        !p.is_null() && (p as usize).is_multiple_of(align),
                        "{size} {align}"
                    );
                    std::ptr::write_bytes(p, 0xAB, size);
                    let q = Allocator.realloc(p, layout, 2 * size + 3);
                    assert!(
                        !q.is_null() && (q as usize).is_multiple_of(align),
                        "{size} {align}"
                    );
                    assert!((0..size).all(|i| *q.add(i) == 0xAB));
                    let grown = Layout::from_size_align(2 * size + 3, align).unwrap();
                    Allocator.dealloc(q, grown);
                    let z = Allocator.alloc_zeroed(layout);
                    assert!(!z.is_null() && (z as usize).is_multiple_of(align));
                    assert!((0..size).all(|i| *z.add(i) == 0));
                    Allocator.dealloc(z, layout);
                }
            }
        }
    }
}
