#include "assembly/yaml_document.hpp"

#include <yaml-cpp/yaml.h>

#include "cosim/core/error.hpp"

namespace cosim {

namespace {

int line_of(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

ParameterNode to_parameters(const YAML::Node& n, const std::string& file) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return ParameterNode::scalar(n.Scalar(), line_of(n));
    case YAML::NodeType::Sequence: {
      ParameterNode list = ParameterNode::list(line_of(n));
      for (const YAML::Node& item : n) list.push_back(to_parameters(item, file));
      return list;
    }
    case YAML::NodeType::Map: {
      ParameterNode map = ParameterNode::map(line_of(n));
      for (const auto& kv : n) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
        if (!kv.first.IsScalar()) {
          throw InputError(parameter_location(file, line_of(kv.first)) +
                           ": a key must be a name, not a list or a mapping");
        }
        if (map.find(key) != nullptr) {
          throw InputError(parameter_location(file, line_of(kv.first)) + ": key '" + key +
                           "' is written twice in the same mapping");
        }
        map.insert(key, line_of(kv.first), to_parameters(kv.second, file));
      }
      return map;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return ParameterNode::null(line_of(n));
}

template <typename Load>
ParameterNode load(const std::string& file, Load yaml) {
  YAML::Node root;
  try {
    root = yaml();
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": cannot open the scenario file");
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  return to_parameters(root, file);
}

}  // namespace

ParameterNode load_yaml_file(const std::string& file) {
  return load(file, [&] { return YAML::LoadFile(file); });
}

ParameterNode parse_yaml_text(const std::string& text, const std::string& file) {
  return load(file, [&] { return YAML::Load(text); });
}

}  // namespace cosim
