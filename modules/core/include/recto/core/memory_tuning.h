#pragma once
/// Process-wide allocator settings for Recto's executables.
///
/// Sparse factorizations, meshes and images allocate and free blocks of megabytes many times
/// per second while a user edits. glibc returns such blocks to the kernel at every free (mmap
/// above a threshold that adapts only up to 32 MB, heap trimming above 128 KB of free top), so
/// the next solve faults every page in again; on virtual machines a page fault costs several
/// microseconds, and the faults cost as much as the arithmetic (measured with bench_param on
/// this project's 2-core VM: LSCM of a 50k-triangle sheet 0.20 s → 0.065 s, harmonic fields
/// 0.07 s → 0.03 s). keepFreedMemoryForReuse() keeps freed blocks of up to 32 MB in the heap
/// and up to 256 MB of free heap before trimming: the price is a resident size up to that much
/// above the live data after a peak.
namespace recto {

/// Call once, first thing in main(), before threads start. No effect outside glibc.
void keepFreedMemoryForReuse();

}  // namespace recto
