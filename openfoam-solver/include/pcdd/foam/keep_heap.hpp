// Keep freed memory in the process's heap (glibc malloc settings), for solvers that allocate
// and free the same temporaries every time step.
//
// Why: a gas step of pcddFoam creates and frees dozens of field temporaries (OpenFOAM's tmp
// fields: a 1600-cell tensor field is 115 kB) and per-particle lists of ~200 kB. With glibc's
// defaults a free block above the mmap threshold is unmapped at once, and a free top of the
// heap above 128 kB is given back with brk; the next step maps it again and the kernel
// zero-fills every page on first touch (what that costs: bench/openfoam/README.md). Allocations
// and their contents are unchanged: no number computed differs.
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pcdd::foam {

inline void keep_heap() {
#if defined(__GLIBC__)
  // Up to 256 MB of free heap kept; blocks up to 16 MB from the heap rather than mmap (fixed
  // values also stop glibc's dynamic threshold from moving).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
#endif
}

}  // namespace pcdd::foam
