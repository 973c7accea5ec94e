// Where a command writes, checked before it does any work: a result computed for a place it cannot
// be written to is lost, and a file written over an input or over a file of another kind is worse.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace omtscan {

/// Makes `dir` a writable folder (creating it and its parents) or throws InputError naming it and
/// why: an empty path, a regular file, a path under a regular file, a folder the user cannot write.
/// `option` names where the path came from ("--out").
void prepare_output_dir(const std::filesystem::path& dir, const std::string& option);

/// The same for a file a command will write: its folder is prepared, and it must not be a folder,
/// one of the command's `inputs`, or an existing file whose extension is not one of `extensions`
/// (lower case with the dot, e.g. ".png"; empty: any).
void check_output_file(const std::filesystem::path& file, const std::string& option,
                       const std::vector<std::string>& extensions,
                       const std::vector<std::filesystem::path>& inputs = {});

}  // namespace omtscan
