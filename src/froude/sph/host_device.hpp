#pragma once
// FROUDE_HD marks the small pure physics functions that both the CPU loops and (later) CUDA
// kernels call, so each formula is written once.
#if defined(__CUDACC__)
#define FROUDE_HD __host__ __device__ inline
#else
#define FROUDE_HD inline
#endif
