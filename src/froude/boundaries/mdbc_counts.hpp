#pragma once
// What mDBC's correction found at the ghost nodes of one pass (boundaries/mdbc.hpp), apart from
// the correction itself so that a simulation's header can show it without the CPU loops.
#include <cstdint>

namespace froude {

struct MdbcCounts {
  std::uint64_t first_order = 0; // ghosts with the corrected value
  std::uint64_t shepard = 0;     // ghosts with a near-singular matrix: Shepard's value
  std::uint64_t dry = 0;         // ghosts outside the fluid (or particles with no interface)
  std::uint64_t dry_in_fluid = 0; // of those, particles moving with the fluid around them
};

} // namespace froude
