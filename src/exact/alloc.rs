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
