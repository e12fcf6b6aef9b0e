#pragma once
// Keeps the memory a process frees for its next allocations. glibc maps big
// blocks (from 128 KB, rising with what was freed) with mmap and returns them
// on free, and trims the heap's top beyond 2x that: the next buffer of the
// same size is fresh memory again, and on this project's VMs the first write
// to each fresh 4 KB page costs ~10-15 us (a hypervisor exit). brdf-render's
// convolution planning reads back 1 MB probe images, uploads texel tables and
// sorts sample lists one after another: re-faulting them was ~0.08 s of its
// ~0.22 s of planning CPU (64-face cube, lambert, --level auto).
namespace ibl {

// Blocks under 32 MB come from the heap, and the heap is not trimmed below
// 1 GB of free space at its top (the memory stays the process's until it exits).
void keepFreedMemory();

}  // namespace ibl
