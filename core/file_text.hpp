// Reading a whole input file, with the one set of messages every reader gives for a path that is
// not a readable file (missing, a directory, unreadable), so that no reader says "cannot parse"
// of a folder or "unable to read" of a readable file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace omtscan {

/// The bytes of `file`. Throws InputError naming the file: "<what> not found", "is a directory, not
/// a <what>", "cannot open <what>", "cannot read <what>".
std::string read_file_text(const std::filesystem::path& file, std::string_view what);

}  // namespace omtscan
