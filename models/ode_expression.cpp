#include "models/ode_expression.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <new>
#include <optional>
#include <string>

#include "cosim/core/name_suggestion.hpp"
#include "cosim/core/text.hpp"
#include "models/modules/expression_module_api.h"

namespace cosim {

namespace {

constexpr const char* kModule = "libcosim_expr.so";

// The expression module, loaded by the first expression and never closed. Found first as the
// loader finds a library (a program built on the installed package has its lib/cosim in its
// run path, cmake/cosimConfig.cmake.in; LD_LIBRARY_PATH may name another folder), else
// where this build put it. Null, with the loader's reasons, when it cannot be loaded.
struct LoadedModule {
  const CosimExpressionApi* api = nullptr;
  std::string failure;
};

const LoadedModule& expression_module() {
  static const LoadedModule loaded = [] {
    LoadedModule m;
    void* module = nullptr;
    for (const char* place : {kModule, COSIM_EXPR_MODULE}) {
      // RTLD_LOCAL: muparser and its C++ runtime resolve nobody else's symbols.
      module = dlopen(place, RTLD_NOW | RTLD_LOCAL);
      if (module != nullptr) break;
      m.failure += std::string(m.failure.empty() ? "" : "; ") + dlerror();
    }
    if (module == nullptr) return m;
    using Entry = const CosimExpressionApi* (*)();
    if (const auto entry = reinterpret_cast<Entry>(dlsym(module, "cosim_expression_api"))) {
      m.api = entry();
    } else {
      m.failure = std::string(kModule) + " has no cosim_expression_api";
    }
    return m;
  }();
  return loaded;
}

// muparser's message without its " found at position N" or " at position N" (0-based),
// which the error gives as the 1-based column instead.
std::string without_position(std::string message, int position) {
  for (const std::string tail : {" found at position ", " at position "}) {
    const std::string text = tail + std::to_string(position);
    if (const auto at = message.find(text); at != std::string::npos) {
      message.erase(at, text.size());
      break;
    }
  }
  return message;
}

}  // namespace

void OdeExpression::Release::operator()(CosimExpression* expression) const {
  expression_module().api->destroy(expression);
}

OdeExpression::OdeExpression(ParameterMap& map, std::string_view key, const ExpressionNames& names)
    : text_(map.string(key)), api_(expression_module().api) {
  if (api_ == nullptr) {
    map.fail(key, "'" + text_ + "': the ode component's expressions need the module " + kModule +
                      " (muparser), which cannot be loaded: " + expression_module().failure);
  }
  std::vector<const char*> variables, constants;
  std::vector<double> constant_values;
  for (const std::string& v : names.variables) variables.push_back(v.c_str());
  for (const auto& [name, value] : names.constants) {
    constants.push_back(name.c_str());
    constant_values.push_back(value);
  }
  parsed_.reset(api_->parse(text_.c_str(), variables.data(), names.values, variables.size(),
                            constants.data(), constant_values.data(), constants.size()));
  if (!parsed_) throw std::bad_alloc();
  const int position = api_->error_position(parsed_.get());
  const std::string column = "column " + std::to_string(position + 1);
  const std::string message = api_->error_message(parsed_.get());
  switch (api_->failure(parsed_.get())) {
    case kCosimExpressionParsed:
      break;
    case kCosimExpressionUnknownName: {
      const std::string token = api_->error_token(parsed_.get());
      std::vector<std::string> known = names.variables;
      for (const auto& constant : names.constants) known.push_back(constant.first);
      const std::optional<std::string> meant = likely_meant(token, known);
      map.fail(key, "'" + text_ + "': unknown name '" + token + "' at " + column + " (" +
                        (meant ? "did you mean '" + *meant + "'?" : "names: " + joined(known)) +
                        ")");
    }
    case kCosimExpressionSyntax:
      if (position < 0) map.fail(key, "'" + text_ + "': " + message);
      map.fail(key, "'" + text_ + "': syntax error at " + column + ": " +
                        without_position(message, position));
    case kCosimExpressionList:
      map.fail(key, "'" + text_ + "': one expression, not a comma-separated list");
  }
  for (std::size_t i = 0; i < names.variables.size(); ++i) {
    if (api_->reads(parsed_.get(), i) != 0) read_.push_back(names.variables[i]);
  }
}

double OdeExpression::value() const { return api_->value(parsed_.get()); }

bool OdeExpression::reads(std::string_view name) const {
  return std::find(read_.begin(), read_.end(), name) != read_.end();
}

}  // namespace cosim
