#include "core/yaml_documents.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <sstream>

namespace omtscan {

namespace {

// Remembers where a document's first node is; nothing else is kept.
class FirstNode : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> mark;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& m) {
    if (!mark) mark = m;
  }
};

}  // namespace

std::optional<TextPosition> second_yaml_document(const std::string& text) {
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    FirstNode first, second;
    if (!parser.HandleNextDocument(first)) return std::nullopt;
    if (!parser.HandleNextDocument(second) || !second.mark) return std::nullopt;
    if (second.mark->is_null()) return TextPosition{};
    return TextPosition{second.mark->line + 1, second.mark->column + 1};
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace omtscan
