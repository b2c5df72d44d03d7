#pragma once
// Allocator setting for pcdd's programs (pcddFoam, pcdd-liggghts). glibc hands blocks above
// its mmap threshold (128 KiB by default, adapted upwards only slowly) back to the OS on free
// and maps fresh zeroed pages on the next allocation, and trims the heap top. A coupled run
// allocates and frees its per-step particle buffers every coupling step, so it paid page
// faults for them every step: ≈ 35 % of pcddFoam's CPU in the coupled riser
// (bench/coupled/README.md). Keeping freed memory in the process removes that; the results
// are unchanged (only where memory comes from). No effect with other C libraries.
namespace pcdd {

void keep_freed_memory();

}  // namespace pcdd
