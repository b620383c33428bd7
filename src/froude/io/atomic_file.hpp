#pragma once
// Whole-file writes that a reader never sees half done: write NAME.tmp, fsync, rename, fsync the
// folder. A failure removes the temporary file and throws io::OutputError naming the file.
#include <string>
#include <string_view>

namespace froude::io {

void write_file_atomic(const std::string& path, std::string_view content);

} // namespace froude::io
