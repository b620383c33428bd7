// A build without MPI: every run is one rank.
#include "froude/parallel/comm.hpp"
#include "froude/parallel/serial_comm.hpp"

namespace froude::parallel {

bool built_with_mpi() { return false; }
bool launched_by_mpi() { return false; }
std::unique_ptr<Comm> make_world_comm() { return std::make_unique<SerialComm>(); }

} // namespace froude::parallel
