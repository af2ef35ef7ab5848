#include "cosim/core/parameter_node.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <utility>

namespace cosim {

ParameterNode ParameterNode::null(int line) {
  ParameterNode n;
  n.line_ = line;
  return n;
}

ParameterNode ParameterNode::scalar(std::string text, int line) {
  ParameterNode n;
  n.kind_ = Kind::scalar;
  n.text_ = std::move(text);
  n.line_ = line;
  return n;
}

ParameterNode ParameterNode::list(int line) {
  ParameterNode n;
  n.kind_ = Kind::list;
  n.line_ = line;
  return n;
}

ParameterNode ParameterNode::map(int line) {
  ParameterNode n;
  n.kind_ = Kind::map;
  n.line_ = line;
  return n;
}

// As yaml-cpp's convert<double> reads a scalar, so that a scenario means the same number
// whichever layer reads it: a stream read of the whole text, else YAML's .inf and .nan.
std::optional<double> ParameterNode::number() const {
  if (!is_scalar()) return std::nullopt;
  std::istringstream stream(text_);
  stream.unsetf(std::ios::dec);
  double value = 0.0;
  if ((stream >> std::noskipws >> value) && (stream >> std::ws).eof()) return value;
  for (const char* inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}) {
    if (text_ == inf) return std::numeric_limits<double>::infinity();
  }
  for (const char* inf : {"-.inf", "-.Inf", "-.INF"}) {
    if (text_ == inf) return -std::numeric_limits<double>::infinity();
  }
  for (const char* nan : {".nan", ".NaN", ".NAN"}) {
    if (text_ == nan) return std::numeric_limits<double>::quiet_NaN();
  }
  return std::nullopt;
}

const ParameterNode* ParameterNode::find(std::string_view key) const {
  const auto it = std::find(keys_.begin(), keys_.end(), key);
  if (!is_map() || it == keys_.end()) return nullptr;
  return &items_[static_cast<std::size_t>(it - keys_.begin())];
}

ParameterNode* ParameterNode::find(std::string_view key) {
  return const_cast<ParameterNode*>(std::as_const(*this).find(key));
}

void ParameterNode::push_back(ParameterNode item) {
  kind_ = Kind::list;
  items_.push_back(std::move(item));
}

void ParameterNode::insert(std::string key, int key_line, ParameterNode value) {
  kind_ = Kind::map;
  keys_.push_back(std::move(key));
  key_lines_.push_back(key_line);
  items_.push_back(std::move(value));
}

std::string parameter_location(const std::string& file, int line) {
  if (line <= 0) return file + " (--set)";
  return file + ":" + std::to_string(line);
}

std::string parameter_location(const std::string& file, const ParameterNode& node) {
  const std::string location = parameter_location(file, node.line());
  return node.line() > 0 && node.changed_by_override() ? location + " (changed by --set)"
                                                       : location;
}

}  // namespace cosim
