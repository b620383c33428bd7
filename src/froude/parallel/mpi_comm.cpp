// The MPI communicator (built only with FROUDE_MPI): MPI_COMM_WORLD, doubles and byte buffers.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdexcept>

#include "froude/parallel/comm.hpp"
#include "froude/parallel/serial_comm.hpp"

namespace froude::parallel {
namespace {

using Clock = std::chrono::steady_clock;

// Adds the time spent in one communication call to the stats.
class Timed {
public:
  explicit Timed(CommStats& s) : s_(s), t0_(Clock::now()) {}
  ~Timed() { s_.seconds += std::chrono::duration<double>(Clock::now() - t0_).count(); }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

private:
  CommStats& s_;
  Clock::time_point t0_;
};

class MpiComm final : public Comm {
public:
  MpiComm() {
    int ready = 0;
    MPI_Initialized(&ready);
    if (!ready) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided); // OpenMP threads never call MPI
      owns_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiComm() override {
    int done = 0;
    MPI_Finalized(&done);
    if (owns_ && !done) MPI_Finalize();
  }
  MpiComm(const MpiComm&) = delete;
  MpiComm& operator=(const MpiComm&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  double max(double v) override { return reduce(v, MPI_MAX); }
  double min(double v) override { return reduce(v, MPI_MIN); }
  void sum(std::span<double> v) override {
    Timed t(stats_);
    ++stats_.collectives;
    MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  }
  std::uint64_t sum(std::uint64_t v) override {
    Timed t(stats_);
    ++stats_.collectives;
    unsigned long long x = v, y = 0;
    MPI_Allreduce(&x, &y, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    return std::uint64_t(y);
  }

  std::vector<Bytes> exchange(const std::vector<Bytes>& out) override {
    Timed t(stats_);
    if (int(out.size()) != size_) throw std::invalid_argument("exchange: one buffer per rank expected");
    // The sizes first (one all-to-all of integers), then only the non-empty buffers move.
    std::vector<long long> send_n(np()), recv_n(np());
    for (int r = 0; r < size_; ++r) send_n[std::size_t(r)] = r == rank_ ? 0 : (long long)out[std::size_t(r)].size();
    MPI_Alltoall(send_n.data(), 1, MPI_LONG_LONG, recv_n.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
    std::vector<Bytes> in(np());
    std::vector<MPI_Request> req;
    // MPI counts are int: a buffer over kChunk bytes (a resume that moves a whole run) goes in pieces.
    constexpr long long kChunk = 1LL << 30;
    for (int r = 0; r < size_; ++r) {
      const long long n = recv_n[std::size_t(r)];
      if (r == rank_ || n == 0) continue;
      in[std::size_t(r)].resize(std::size_t(n));
      for (long long at = 0; at < n; at += kChunk) {
        req.emplace_back();
        MPI_Irecv(in[std::size_t(r)].data() + at, int(std::min(kChunk, n - at)), MPI_BYTE, r, 7, MPI_COMM_WORLD,
                  &req.back());
      }
    }
    for (int r = 0; r < size_; ++r) {
      const long long n = send_n[std::size_t(r)];
      if (n == 0) continue;
      for (long long at = 0; at < n; at += kChunk) {
        req.emplace_back();
        MPI_Isend(out[std::size_t(r)].data() + at, int(std::min(kChunk, n - at)), MPI_BYTE, r, 7, MPI_COMM_WORLD,
                  &req.back());
      }
      ++stats_.messages;
      stats_.bytes += std::uint64_t(n);
    }
    MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE);
    in[std::size_t(rank_)] = out[std::size_t(rank_)];
    return in;
  }

  std::vector<Bytes> all_gather(const Bytes& mine) override {
    Timed t(stats_);
    ++stats_.collectives;
    long long n = (long long)mine.size();
    std::vector<long long> counts(np());
    MPI_Allgather(&n, 1, MPI_LONG_LONG, counts.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
    std::vector<int> c(np()), d(np());
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      c[std::size_t(r)] = int(counts[std::size_t(r)]);
      d[std::size_t(r)] = int(total);
      total += counts[std::size_t(r)];
    }
    // Used for small things (body loads per cell, created particles' keys, tests' gathers).
    if (total > (1LL << 31) - 1) throw std::runtime_error("all_gather: more than 2 GB in all");
    Bytes all(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), int(n), MPI_BYTE, all.data(), c.data(), d.data(), MPI_BYTE, MPI_COMM_WORLD);
    std::vector<Bytes> out(np());
    for (int r = 0; r < size_; ++r)
      out[std::size_t(r)].assign(all.begin() + d[std::size_t(r)], all.begin() + d[std::size_t(r)] + c[std::size_t(r)]);
    return out;
  }

  void broadcast(Bytes& buf, int root) override {
    Timed t(stats_);
    ++stats_.collectives;
    long long n = (long long)buf.size();
    MPI_Bcast(&n, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD);
    buf.resize(std::size_t(n));
    MPI_Bcast(buf.data(), int(n), MPI_BYTE, root, MPI_COMM_WORLD);
  }

  void barrier() override {
    Timed t(stats_);
    MPI_Barrier(MPI_COMM_WORLD);
  }

  void abort(int code) override { MPI_Abort(MPI_COMM_WORLD, code); }

private:
  std::size_t np() const { return static_cast<std::size_t>(size_); }
  double reduce(double v, MPI_Op op) {
    Timed t(stats_);
    ++stats_.collectives;
    double out = 0;
    MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, op, MPI_COMM_WORLD);
    return out;
  }
  int rank_ = 0, size_ = 1;
  bool owns_ = false;
};

} // namespace

bool built_with_mpi() { return true; }

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

std::unique_ptr<Comm> make_world_comm() {
  if (!launched_by_mpi()) return std::make_unique<SerialComm>();
  return std::make_unique<MpiComm>();
}

} // namespace froude::parallel
