#include "assembly/plugin_parameters.hpp"

#include <algorithm>
#include <cmath>

namespace cosim {

namespace {

nlohmann::json to_json(const ParameterNode& node) {
  switch (node.kind()) {
    case ParameterNode::Kind::null:
      return nullptr;
    case ParameterNode::Kind::scalar: {
      // JSON has no infinity or NaN: .inf stays the text it was.
      const std::optional<double> number = node.number();
      if (number && std::isfinite(*number)) return *number;
      return node.text();
    }
    case ParameterNode::Kind::list: {
      nlohmann::json list = nlohmann::json::array();
      for (const ParameterNode& item : node) list.push_back(to_json(item));
      return list;
    }
    case ParameterNode::Kind::map:
      break;
  }
  nlohmann::json map = nlohmann::json::object();
  for (std::size_t i = 0; i < node.size(); ++i) map[node.key(i)] = to_json(node[i]);
  return map;
}

}  // namespace

nlohmann::json plugin_parameters(ParameterMap& p,
                                 std::initializer_list<std::string_view> host_keys) {
  nlohmann::json parameters = to_json(p.root());
  for (const std::string_view key : host_keys) parameters.erase(std::string(key));
  p.keys();  // marks them all as known
  return parameters;
}

std::string json_text(const nlohmann::json& parameters) {
  return parameters.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace cosim
