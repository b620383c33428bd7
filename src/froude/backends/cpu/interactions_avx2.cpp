// The interaction loops and the ghost moments compiled for the avx2 instruction set (see interactions_impl.hpp).
#define FROUDE_ISA_NS isa_avx2
#include "froude/backends/cpu/interactions_impl.hpp"
#include "froude/backends/cpu/ghost_moments_impl.hpp"
