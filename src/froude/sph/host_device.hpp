#pragma once
// FROUDE_HD marks the small pure physics functions that both the CPU loops and (later) CUDA
// kernels call, so each formula is written once.
#if defined(__CUDACC__)
#define FROUDE_HD __host__ __device__ inline
// Inlined wherever it is called: the CPU's SIMD lane loops vectorise only what is inlined early.
#define FROUDE_HD_INLINE __host__ __device__ __forceinline__
#else
#define FROUDE_HD inline
#define FROUDE_HD_INLINE [[gnu::always_inline]] inline
#endif
