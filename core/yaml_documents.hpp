// Whether a YAML text holds more than one document ('---'): a reader that takes the first would
// silently ignore the rest. yaml-cpp's LoadAll never returns on some malformed inputs (",\n\0",
// found by fuzz_config), so the documents are counted with its event parser, at most two.
#pragma once

#include <optional>
#include <string>

namespace omtscan {

struct TextPosition {
  int line = 0;    // 1-based
  int column = 0;  // 1-based
};

/// Where the second document of `text` starts, or nothing when it has at most one (or does not
/// parse: the caller's own load reports that).
std::optional<TextPosition> second_yaml_document(const std::string& text);

}  // namespace omtscan
