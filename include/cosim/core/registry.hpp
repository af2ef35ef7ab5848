// Types found by name (component types, controller types): a registry maps a type name to
// the factory that builds it. The built-in types are added the same way as a program's own
// or a plugin's, so the engine has no list of types written into it. Lookups of an unknown
// name say which names are known. A registry is filled before scenarios are assembled and
// only read while they are, so runs on several threads may share it.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/core/error.hpp"

namespace cosim {

template <typename Factory>
class Registry {
 public:
  // `what` names the kind of type in messages: "component type".
  explicit Registry(std::string what) : what_(std::move(what)) {}

  // Throws Error when the name is already taken: a second registration of a name is a
  // mistake of the program, not a way to replace a type.
  void add(std::string name, Factory factory) {
    if (name.empty()) throw Error(what_ + ": a type needs a name");
    if (factories_.count(name) != 0) throw Error(what_ + " '" + name + "' is registered twice");
    factories_.emplace(std::move(name), std::move(factory));
  }

  // The factory of `name`, or nullptr.
  const Factory* find(std::string_view name) const {
    const auto it = factories_.find(name);
    return it == factories_.end() ? nullptr : &it->second;
  }

  // The registered names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : factories_) out.push_back(entry.first);
    return out;
  }

  const std::string& what() const { return what_; }

 private:
  std::string what_;
  std::map<std::string, Factory, std::less<>> factories_;
};

}  // namespace cosim
