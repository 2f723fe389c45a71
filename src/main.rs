// mimalloc for Rust's allocations and for GMP's (`exact::alloc`): the
// kernel makes many small big numbers.
#[global_allocator]
static GLOBAL: sadr::exact::alloc::Allocator = sadr::exact::alloc::Allocator;

fn main() {
    // SAFETY: first thing in the process, before any big number exists.
    unsafe { sadr::exact::alloc::use_mimalloc_for_gmp() };
    std::process::exit(sadr::cli::main());
}
