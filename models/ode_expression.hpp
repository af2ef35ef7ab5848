// One expression of an `ode` component (models/ode_component.hpp), parsed once by muparser
// into its bytecode. Its variables are bound to doubles the component owns, so evaluating
// it is muparser's bytecode loop over them: no parse, no allocation. muparser is in the
// module libcosim_expr.so (models/modules/expression_module_api.h), loaded by the first
// expression.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cosim/core/parameter_map.hpp"

struct CosimExpression;
struct CosimExpressionApi;

namespace cosim {

// What an expression may read: variables (bound by address) and named constants.
struct ExpressionNames {
  std::vector<std::string> variables;  // variables[i] reads values[i]
  double* values = nullptr;            // stable for the expression's life
  std::vector<std::pair<std::string, double>> constants;
};

class OdeExpression {
 public:
  // Parses map[key]'s text. Throws InputError through map.fail(key, ...) for a syntax
  // error or an unknown name, with the column of the expression muparser reports, and when
  // the expression module cannot be loaded.
  OdeExpression(ParameterMap& map, std::string_view key, const ExpressionNames& names);
  OdeExpression(OdeExpression&&) noexcept = default;
  OdeExpression& operator=(OdeExpression&&) noexcept = default;

  // Hot path: the value at the bound variables' current values.
  double value() const;
  // True when the expression reads the variable `name`.
  bool reads(std::string_view name) const;
  const std::string& text() const { return text_; }

 private:
  struct Release {
    void operator()(CosimExpression* expression) const;
  };
  std::string text_;
  const CosimExpressionApi* api_;
  std::unique_ptr<CosimExpression, Release> parsed_;
  std::vector<std::string> read_;  // the variables it reads
};

}  // namespace cosim
