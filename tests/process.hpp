#pragma once
// Running the froude binary from tests: in the foreground, or in the background to be signalled
// (SIGTERM, SIGKILL) mid-run; stderr is captured, stdout discarded.
#include <string>
#include <vector>

#include <sys/types.h>

namespace froude::test {

struct ProcessResult {
  int exit_code = -1; // -1 if killed by a signal
  int signal = 0;     // the signal that ended it, or 0
  std::string err;    // what it wrote to stderr
};

class Process {
public:
  // Starts `args` (args[0] is the program); file_size_limit > 0 sets RLIMIT_FSIZE in the child
  // (bytes), which makes writes past it fail like a full disk.
  explicit Process(const std::vector<std::string>& args, long file_size_limit = 0);
  ~Process();
  void signal(int sig);
  bool running(); // false once it has ended (then wait() returns at once)
  ProcessResult wait();

private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool ended_ = false;
  std::string err_file_;
};

inline ProcessResult run_process(const std::vector<std::string>& args, long file_size_limit = 0) {
  return Process(args, file_size_limit).wait();
}

// The whole content of a file ("" if missing).
std::string read_file(const std::string& path);

} // namespace froude::test
