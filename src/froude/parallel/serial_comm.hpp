#pragma once
// The communicator of a run on one rank: every collective is the identity.
#include "froude/parallel/comm.hpp"

namespace froude::parallel {

class SerialComm final : public Comm {
public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  double max(double v) override { return v; }
  double min(double v) override { return v; }
  void sum(std::span<double>) override {}
  std::uint64_t sum(std::uint64_t v) override { return v; }
  std::vector<Bytes> exchange(const std::vector<Bytes>& out) override { return out; }
  std::vector<Bytes> all_gather(const Bytes& mine) override { return {mine}; }
  void broadcast(Bytes&, int) override {}
  void barrier() override {}
  void abort(int) override {}
};

} // namespace froude::parallel
