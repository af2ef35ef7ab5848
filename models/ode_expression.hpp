// One expression of an `ode` component (models/ode_component.hpp), parsed once by muparser
// into its bytecode. Its variables are bound to doubles the component owns, so evaluating
// it is muparser's bytecode loop over them: no parse, no allocation.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cosim/core/parameter_map.hpp"

namespace mu {
class Parser;
}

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
  // error or an unknown name, with the column of the expression muparser reports.
  OdeExpression(ParameterMap& map, std::string_view key, const ExpressionNames& names);
  ~OdeExpression();
  OdeExpression(OdeExpression&&) noexcept;
  OdeExpression& operator=(OdeExpression&&) noexcept;

  // Hot path: the value at the bound variables' current values.
  double value() const;
  // True when the expression reads the variable `name`.
  bool reads(std::string_view name) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::unique_ptr<mu::Parser> parser_;
  std::vector<std::string> read_;  // the variables it reads
};

}  // namespace cosim
