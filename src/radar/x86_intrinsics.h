#pragma once

// The x86 SIMD intrinsics of the radar's kernels, which pick their instruction set at run time
// (__attribute__((target(...))) on each kernel): VW_X86_INTRINSICS is defined where they exist.
#if defined(__GNUC__) && defined(__x86_64__)
// GCC 12 takes the AVX-512 intrinsics' undefined pass-through operands for uninitialised reads
// (as "maybe" or, once inlined into a loop, as certain).
#if !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#include <immintrin.h>
#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#define VW_X86_INTRINSICS 1
#endif
