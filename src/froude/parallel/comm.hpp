#pragma once
// The ranks of a partitioned run and the few collective operations froude needs, behind a small
// interface of our own: the solver and the run control never include MPI. make_world_comm() gives
// MPI's world when the process was started by mpirun (and froude was built with MPI), else a
// communicator of one rank.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

namespace froude::parallel {

using Bytes = std::vector<std::byte>;

// What a rank sent and how long it waited on the others (for summary.json and the benchmarks).
struct CommStats {
  std::uint64_t messages = 0;   // point-to-point messages sent (non-empty buffers)
  std::uint64_t bytes = 0;      // their payload
  std::uint64_t collectives = 0;
  double seconds = 0;           // wall time inside communication calls
};

class Comm {
public:
  virtual ~Comm() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual double max(double v) = 0;
  virtual double min(double v) = 0;
  virtual void sum(std::span<double> v) = 0;        // element-wise over ranks, in place
  virtual std::uint64_t sum(std::uint64_t v) = 0;
  // out[r] goes to rank r (an empty buffer sends nothing); returns what every rank sent here.
  // Non-blocking sends and receives, completed before it returns.
  virtual std::vector<Bytes> exchange(const std::vector<Bytes>& out) = 0;
  // Every rank's buffer, on every rank.
  virtual std::vector<Bytes> all_gather(const Bytes& mine) = 0;
  // Root's buffer, on every rank.
  virtual void broadcast(Bytes& buf, int root) = 0;
  virtual void barrier() = 0;
  // Ends every rank's process with `code` (a rank that failed alone: the others would wait on it
  // for ever). Returns only on one rank.
  virtual void abort(int code) = 0;
  const CommStats& stats() const { return stats_; }

protected:
  CommStats stats_;
};

// True when this process was started by an MPI launcher (mpirun, srun) with MPI in the build.
bool launched_by_mpi();
// The world: MPI's when launched_by_mpi(), else one rank. MPI is initialised on the first call and
// finalised when the returned object goes.
std::unique_ptr<Comm> make_world_comm();
bool built_with_mpi();

// Appends and reads plain values to and from byte buffers (the messages between ranks).
template <class T>
void put(Bytes& b, const T& v) {
  const std::size_t at = b.size();
  b.resize(at + sizeof(T));
  std::memcpy(b.data() + at, &v, sizeof(T));
}
template <class T>
T get(const Bytes& b, std::size_t& at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

} // namespace froude::parallel
