// Atomic file output: write to a temporary file beside the target, flush, then rename, so that a
// reader never sees a half-written result and an interrupted run leaves no file claiming success.
#pragma once

#include <filesystem>
#include <string_view>

namespace omtscan {

/// Writes `content` to `path` atomically; creates parent folders. Throws Error on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace omtscan
