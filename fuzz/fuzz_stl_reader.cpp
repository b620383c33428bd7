// libFuzzer target: the STL reader and the mesh checks (see fuzz_inputs.hpp). Run by
// tools/fuzz.sh.
#include <cstddef>
#include <cstdint>

#include "froude/io/input_error.hpp"
#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    froude::fuzz::stl_input({reinterpret_cast<const char*>(data), size});
  } catch (const froude::InputError&) {
  }
  return 0;
}
