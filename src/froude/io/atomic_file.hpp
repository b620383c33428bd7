#pragma once
// Whole-file writes that a reader never sees half done: write NAME.tmp, flush, fsync, rename.
#include <string>
#include <string_view>

namespace froude::io {

// Throws std::runtime_error naming the file (and "disk full" when that is the cause).
void write_file_atomic(const std::string& path, std::string_view content);

} // namespace froude::io
