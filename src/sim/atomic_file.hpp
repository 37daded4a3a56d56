#pragma once
// Whole-file writes that never leave a half-written file behind: the content goes to a
// temporary file in the same directory, is flushed to disk, and is renamed over `path`.
// On any failure the temporary is removed and std::runtime_error names the path.

#include <string>
#include <string_view>

namespace gremlins::sim {

void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace gremlins::sim
