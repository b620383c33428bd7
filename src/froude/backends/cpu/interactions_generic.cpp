// The interaction loops and the ghost moments compiled for the generic instruction set (see interactions_impl.hpp).
#define FROUDE_ISA_NS isa_generic
#include "froude/backends/cpu/interactions_impl.hpp"
#include "froude/backends/cpu/ghost_moments_impl.hpp"
