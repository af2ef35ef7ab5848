#include "assembly/yaml_document.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "cosim/core/error.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

// Where the YAML text came from: the file, whose lines every node keeps, or a --set
// assignment, which has no line ("FILE (--set): ASSIGNMENT").
struct Source {
  const std::string& file;
  const std::string* assignment = nullptr;

  int line(const YAML::Mark& mark) const {
    return assignment != nullptr || mark.is_null() ? 0 : mark.line + 1;
  }
  // "FILE:LINE", or "FILE (--set): ASSIGNMENT".
  std::string at(int file_line) const {
    if (assignment != nullptr) return parameter_location(file, 0) + ": " + *assignment;
    return parameter_location(file, file_line);
  }
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& reason) const {
    throw InputError(at(line(mark)) + ": " + reason);
  }
};

// The 1-based line of a byte offset of the text.
int line_at(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

// yaml-cpp reads a quoted scalar whose closing quote is missing up to the end of the text,
// swallowing every key after it, so that the error it leads to names a key that is there
// ("duration: missing"). A quoted scalar must have its closing quote in the text.
bool quote_closed(const std::string& text, std::size_t open) {
  const char quote = text[open];
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // an escaped character, \" included
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is a quote inside a single-quoted scalar
      } else {
        return true;
      }
    }
  }
  return false;
}

// Builds the ParameterNode tree from yaml-cpp's parse events, counting every value before it
// is stored. Not through yaml-cpp's own node graph: that costs some 400 bytes a value before
// anything could be counted, and its aliases share the node they name, so a tree copied from
// it grows with every alias of an alias (nine a level, a few levels deep, is gigabytes) and
// never ends for an alias inside the value it names.
class TreeBuilder final : public YAML::EventHandler {
 public:
  TreeBuilder(const std::string& text, const Source& source, const ResourceLimits& limits)
      : text_(text), source_(source), limits_(limits) {}

  // The document; nullopt when the text holds none (empty, or only comments).
  std::optional<ParameterNode>& document() { return document_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    count(mark, 1);
    complete(ParameterNode::null(source_.line(mark)), mark, anchor, 1, 0);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    const auto at = static_cast<std::size_t>(mark.pos);
    const bool quoted = tag == "!" && at < text_.size() && (text_[at] == '"' || text_[at] == '\'');
    if (quoted && !quote_closed(text_, at)) {
      source_.fail(mark, std::string("not valid YAML: the quote ") + text_[at] +
                             " opened here is never closed");
    }
    count(mark, 1);
    complete(ParameterNode::scalar(value, source_.line(mark)), mark, anchor, 1, 0);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto named = anchored_.find(anchor);
    if (named == anchored_.end()) {
      source_.fail(mark, "an alias refers to the value it is part of (anchored at line " +
                             std::to_string(open_anchor_line(anchor)) +
                             "): the value would be endless");
    }
    const Anchored& a = named->second;
    count(mark, a.values);
    if (stack_.size() + a.height > static_cast<std::size_t>(kMaxNestingDepth)) too_deep(mark);
    complete(a.node, mark, YAML::NullAnchor, a.values, a.height);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(ParameterNode::list(source_.line(mark)), mark, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(ParameterNode::map(source_.line(mark)), mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  // A list or mapping whose items are being read.
  struct Open {
    ParameterNode node;
    YAML::Mark mark;
    YAML::anchor_t anchor;
    std::size_t values_before;       // the document's values before this one
    std::size_t height = 1;          // levels of lists and mappings, this one included
    std::optional<std::string> key;  // a mapping's key waiting for its value
    int key_line = 0;
    std::set<std::string, std::less<>> keys;  // a mapping's keys so far
  };
  // A value with an anchor, complete, for the aliases that name it.
  struct Anchored {
    ParameterNode node;
    std::size_t values;
    std::size_t height;
  };

  void count(const YAML::Mark& mark, std::size_t values) {
    values_ += values;
    if (const auto why = limits_.excess(Limit::yaml_values, static_cast<double>(values_),
                                        "values in the document, its aliases expanded, so far")) {
      source_.fail(mark, *why);
    }
  }

  [[noreturn]] void too_deep(const YAML::Mark& mark) const {
    source_.fail(mark, "lists and mappings nested deeper than " + std::to_string(kMaxNestingDepth) +
                           " levels");
  }

  void open(ParameterNode node, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (!stack_.empty() && stack_.back().node.is_map() && !stack_.back().key) {
      source_.fail(mark, "a key must be a name, not a list or a mapping");
    }
    count(mark, 1);
    if (stack_.size() >= static_cast<std::size_t>(kMaxNestingDepth)) too_deep(mark);
    stack_.push_back({std::move(node), mark, anchor, values_ - 1, 1, std::nullopt, 0, {}});
  }

  void close() {
    Open done = std::move(stack_.back());
    stack_.pop_back();
    complete(std::move(done.node), done.mark, done.anchor, values_ - done.values_before,
             done.height);
  }

  // A value read whole: a key or a value of the mapping being read, an item of the list, or
  // the document.
  void complete(ParameterNode node, const YAML::Mark& mark, YAML::anchor_t anchor,
                std::size_t values, std::size_t height) {
    if (anchor != YAML::NullAnchor) anchored_[anchor] = {node, values, height};
    if (stack_.empty()) {
      document_ = std::move(node);
      return;
    }
    Open& parent = stack_.back();
    parent.height = std::max(parent.height, height + 1);
    if (parent.node.is_list()) {
      parent.node.push_back(std::move(node));
    } else if (!parent.key) {
      if (!node.is_scalar()) source_.fail(mark, "a key must be a name, not a list or a mapping");
      if (!parent.keys.insert(node.text()).second) {
        source_.fail(mark, "key '" + node.text() + "' is written twice in the same mapping");
      }
      if (parent.keys.size() > kMaxMappingKeys) {
        source_.fail(mark, "more than " + std::to_string(kMaxMappingKeys) + " keys in one mapping");
      }
      parent.key = node.text();
      parent.key_line = source_.line(mark);
    } else {
      parent.node.insert(*parent.key, parent.key_line, std::move(node));
      parent.key.reset();
    }
  }

  int open_anchor_line(YAML::anchor_t anchor) const {
    for (const Open& o : stack_) {
      if (o.anchor == anchor) return source_.line(o.mark);
    }
    return 0;
  }

  const std::string& text_;
  const Source& source_;
  const ResourceLimits& limits_;
  std::vector<Open> stack_;
  std::map<YAML::anchor_t, Anchored> anchored_;
  std::optional<ParameterNode> document_;
  std::size_t values_ = 0;
};

// Where each document starts, and nothing else (check_syntax below).
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark& at) override { marks.push_back(at); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The pass that finds yaml-cpp's syntax errors and a second document, building nothing:
// run only when the one pass that builds the tree refused a value (a malformed text gives
// events that would otherwise be refused for what they seem to say) or met a second
// document, so that a valid scenario is parsed once. Throws what it finds.
void check_syntax(const std::string& text, const Source& source) {
  std::istringstream in(text);
  YAML::Parser syntax(in);
  DocumentStarts documents;
  // Two documents are enough to refuse the text. yaml-cpp reports a text that starts
  // with a ',' (after comments) as endless empty documents at that same place.
  while (documents.marks.size() < 2 && syntax.HandleNextDocument(documents)) {
  }
  if (documents.marks.size() > 1) {
    if (documents.marks[1].pos == documents.marks[0].pos) {
      source.fail(documents.marks[1], "not valid YAML: nothing can be read from here on");
    }
    source.fail(documents.marks[1], "a second YAML document: a scenario is one document");
  }
}

ParameterNode parse(const std::string& text, const Source& source, const ResourceLimits& limits) {
  if (const std::optional<std::size_t> bad = invalid_utf8_at(text)) {
    throw InputError(source.at(line_at(text, *bad)) +
                     ": not valid UTF-8 (a scenario is UTF-8 text; byte " + std::to_string(*bad) +
                     " is not)");
  }
  TreeBuilder builder(text, source, limits);
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    try {
      parser.HandleNextDocument(builder);
    } catch (const InputError&) {
      check_syntax(text, source);  // a syntax error behind the refused value is the one to say
      throw;
    }
    DocumentStarts next;
    if (parser.HandleNextDocument(next)) check_syntax(text, source);  // says which it is
  } catch (const YAML::DeepRecursion& e) {
    source.fail(e.mark, "lists and mappings nested deeper than " +
                            std::to_string(kMaxNestingDepth) + " levels");
  } catch (const YAML::ParserException& e) {
    source.fail(e.mark, "not valid YAML: " + e.msg);
  }
  if (!builder.document()) {
    throw InputError(source.file +
                     ": the file is empty (a scenario is a YAML mapping: name, duration, "
                     "plant, ...)");
  }
  return std::move(*builder.document());
}

// Read here rather than by yaml-cpp, which opens a folder as if it were a file and then
// fails with a stream error that names neither the file nor the reason. At most the limit
// is read: a file that never ends (/dev/zero, a pipe) is refused like a large one.
std::string file_text(const std::string& file, const ResourceLimits& limits) {
  const auto fail = [&](const std::string& reason) {
    throw InputError(file + ": cannot read the scenario file: " + reason);
  };
  const auto refuse_size = [&](double bytes, const char* what) {
    if (const auto why = limits.excess(Limit::file_bytes, bytes, what)) {
      throw InputError(file + ": the scenario file is too large: " + *why);
    }
  };
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) fail("it is a folder");
  if (std::filesystem::is_regular_file(file, ec)) {
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec) refuse_size(static_cast<double>(size), "its size in bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(std::strerror(errno));
  const auto most = static_cast<std::size_t>(limits.value(Limit::file_bytes));
  std::string text;
  std::vector<char> chunk(64 * 1024);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > most) refuse_size(static_cast<double>(text.size()), "bytes read so far");
  }
  if (in.bad()) fail(std::strerror(errno));
  return text;
}

}  // namespace

ParameterNode load_yaml_file(const std::string& file, const ResourceLimits& limits) {
  return parse_yaml_text(file_text(file, limits), file, limits);
}

ParameterNode parse_yaml_text(const std::string& text, const std::string& file,
                              const ResourceLimits& limits) {
  return parse(text, Source{file}, limits);
}

ParameterNode parse_yaml_value(const std::string& text, const std::string& file,
                               const std::string& assignment, const ResourceLimits& limits) {
  return parse(text, Source{file, &assignment}, limits);
}

}  // namespace cosim
