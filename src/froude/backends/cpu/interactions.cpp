#include "froude/backends/cpu/interactions.hpp"

#include "froude/backends/cpu/ghost_moments.hpp"

#include <cstdlib>
#include <string>

namespace froude::cpu {

// One copy of the loops per instruction set; see interactions_impl.hpp.
namespace isa_generic { InteractionStats compute_interactions(const PhysicsParams&, const InteractionInput&, const InteractionOutput&); }
namespace isa_avx2 { InteractionStats compute_interactions(const PhysicsParams&, const InteractionInput&, const InteractionOutput&); }
namespace isa_avx512 { InteractionStats compute_interactions(const PhysicsParams&, const InteractionInput&, const InteractionOutput&); }
namespace isa_generic { void compute_ghost_moments(const PhysicsParams&, const GhostInput&, sph::KernelMoments*); }
namespace isa_avx2 { void compute_ghost_moments(const PhysicsParams&, const GhostInput&, sph::KernelMoments*); }
namespace isa_avx512 { void compute_ghost_moments(const PhysicsParams&, const GhostInput&, sph::KernelMoments*); }

Isa detect_isa() {
  // FROUDE_ISA=generic|avx2|avx512 caps the choice (benchmarks compare the paths with it).
  const char* cap = std::getenv("FROUDE_ISA");
  const std::string c = cap ? cap : "";
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                      __builtin_cpu_supports("avx512vl");
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (c == "generic") return Isa::generic;
  if (avx512 && c != "avx2") return Isa::avx512;
  if (avx2) return Isa::avx2;
  return Isa::generic;
}

const char* isa_name(Isa isa) {
  switch (isa) {
  case Isa::avx512: return "avx512";
  case Isa::avx2: return "avx2";
  default: return "generic";
  }
}

InteractionStats compute_interactions(Isa isa, const PhysicsParams& prm, const InteractionInput& in,
                                      const InteractionOutput& out) {
  switch (isa) {
  case Isa::avx512: return isa_avx512::compute_interactions(prm, in, out);
  case Isa::avx2: return isa_avx2::compute_interactions(prm, in, out);
  default: return isa_generic::compute_interactions(prm, in, out);
  }
}

void compute_ghost_moments(Isa isa, const PhysicsParams& prm, const GhostInput& in, sph::KernelMoments* out) {
  switch (isa) {
  case Isa::avx512: return isa_avx512::compute_ghost_moments(prm, in, out);
  case Isa::avx2: return isa_avx2::compute_ghost_moments(prm, in, out);
  default: return isa_generic::compute_ghost_moments(prm, in, out);
  }
}

} // namespace froude::cpu
