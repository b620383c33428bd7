// The interaction loops compiled for the avx2 instruction set (see interactions_impl.hpp).
#define FROUDE_ISA_NS isa_avx2
#include "froude/backends/cpu/interactions_impl.hpp"
