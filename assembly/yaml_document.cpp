#include "assembly/yaml_document.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

// Where the YAML text came from: the file, whose lines every node keeps, or a --set
// assignment, which has no line ("FILE (--set): ASSIGNMENT").
struct Source {
  const std::string& file;
  const std::string* assignment = nullptr;

  int line(const YAML::Node& n) const {
    return assignment != nullptr || n.Mark().is_null() ? 0 : n.Mark().line + 1;
  }
  // "FILE:LINE", or "FILE (--set): ASSIGNMENT".
  std::string at(int file_line) const {
    if (assignment != nullptr) return parameter_location(file, 0) + ": " + *assignment;
    return parameter_location(file, file_line);
  }
};

ParameterNode to_parameters(const YAML::Node& n, const Source& source) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return ParameterNode::scalar(n.Scalar(), source.line(n));
    case YAML::NodeType::Sequence: {
      ParameterNode list = ParameterNode::list(source.line(n));
      for (const YAML::Node& item : n) list.push_back(to_parameters(item, source));
      return list;
    }
    case YAML::NodeType::Map: {
      ParameterNode map = ParameterNode::map(source.line(n));
      for (const auto& kv : n) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
        if (!kv.first.IsScalar()) {
          throw InputError(source.at(source.line(kv.first)) +
                           ": a key must be a name, not a list or a mapping");
        }
        if (map.find(key) != nullptr) {
          throw InputError(source.at(source.line(kv.first)) + ": key '" + key +
                           "' is written twice in the same mapping");
        }
        map.insert(key, source.line(kv.first), to_parameters(kv.second, source));
      }
      return map;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return ParameterNode::null(source.line(n));
}

ParameterNode parse(const std::string& text, const Source& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source.at(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  return to_parameters(root, source);
}

// Read here rather than by yaml-cpp, which opens a folder as if it were a file and then
// fails with a stream error that names neither the file nor the reason.
std::string file_text(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(file + ": cannot read the scenario file: it is a folder");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot read the scenario file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file + ": cannot read the scenario file: " + std::strerror(errno));
  return text.str();
}

}  // namespace

ParameterNode load_yaml_file(const std::string& file) {
  return parse_yaml_text(file_text(file), file);
}

ParameterNode parse_yaml_text(const std::string& text, const std::string& file) {
  return parse(text, Source{file});
}

ParameterNode parse_yaml_value(const std::string& text, const std::string& file,
                               const std::string& assignment) {
  return parse(text, Source{file, &assignment});
}

}  // namespace cosim
