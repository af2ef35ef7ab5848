#include "models/ode_expression.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>

#include "cosim/core/name_suggestion.hpp"
#include "cosim/core/text.hpp"

namespace cosim {

namespace {

// muparser has x^y but no pow(x, y); the scenario format promises both.
double power(double base, double exponent) { return std::pow(base, exponent); }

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

OdeExpression::OdeExpression(ParameterMap& map, std::string_view key, const ExpressionNames& names)
    : text_(map.string(key)), parser_(std::make_unique<mu::Parser>()) {
  try {
    parser_->DefineFun("pow", power);
    for (const auto& [name, value] : names.constants) parser_->DefineConst(name, value);
    for (std::size_t i = 0; i < names.variables.size(); ++i) {
      parser_->DefineVar(names.variables[i], names.values + i);
    }
    parser_->SetExpr(text_);
    // Before the first Eval: GetUsedVar() leaves the parser to parse again on its next
    // Eval, which then builds the bytecode that every later Eval runs.
    for (const auto& used : parser_->GetUsedVar()) read_.push_back(used.first);
    parser_->Eval();
  } catch (const mu::Parser::exception_type& e) {
    const std::string column = "column " + std::to_string(e.GetPos() + 1);
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN) {
      std::vector<std::string> known = names.variables;
      for (const auto& constant : names.constants) known.push_back(constant.first);
      const std::optional<std::string> meant = likely_meant(e.GetToken(), known);
      map.fail(key, "'" + text_ + "': unknown name '" + e.GetToken() + "' at " + column + " (" +
                        (meant ? "did you mean '" + *meant + "'?" : "names: " + joined(known)) +
                        ")");
    }
    if (e.GetPos() < 0) map.fail(key, "'" + text_ + "': " + e.GetMsg());  // no position
    map.fail(key, "'" + text_ + "': syntax error at " + column + ": " +
                      without_position(e.GetMsg(), e.GetPos()));
  }
  if (parser_->GetNumResults() != 1) {
    map.fail(key, "'" + text_ + "': one expression, not a comma-separated list");
  }
}

OdeExpression::~OdeExpression() = default;
OdeExpression::OdeExpression(OdeExpression&&) noexcept = default;
OdeExpression& OdeExpression::operator=(OdeExpression&&) noexcept = default;

double OdeExpression::value() const { return parser_->Eval(); }

bool OdeExpression::reads(std::string_view name) const {
  return std::find(read_.begin(), read_.end(), name) != read_.end();
}

}  // namespace cosim
