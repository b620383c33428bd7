#pragma once
// A failed write of a run's output. `no_space` is set when the cause is a full disk, a quota or a
// file size limit, so the run can say so and stop with a checkpoint if one still fits.
#include <stdexcept>
#include <string>

namespace froude::io {

class OutputError : public std::runtime_error {
public:
  OutputError(const std::string& what, bool no_space) : std::runtime_error(what), no_space_(no_space) {}
  bool no_space() const { return no_space_; }

private:
  bool no_space_;
};

// Builds the error for a failed system call on `path`, from errno value `err`.
OutputError output_error(const std::string& path, const char* action, int err);

// write() of the whole buffer, retrying on EINTR and short writes; throws OutputError.
void write_all(int fd, const char* data, std::size_t size, const std::string& path);

// fsync of a folder, so a rename inside it survives a power cut.
void sync_directory(const std::string& dir);

} // namespace froude::io
