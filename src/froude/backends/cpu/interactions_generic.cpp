// The interaction loops compiled for the generic instruction set (see interactions_impl.hpp).
#define FROUDE_ISA_NS isa_generic
#include "froude/backends/cpu/interactions_impl.hpp"
