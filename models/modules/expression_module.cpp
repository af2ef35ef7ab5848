// libcosim_expr.so: the `ode` component's expressions parsed and run by muparser behind the
// C interface of expression_module_api.h. Every muparser exception is caught here.
#include <muParser.h>

#include <cmath>
#include <exception>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "models/modules/expression_module_api.h"

struct CosimExpression {
  mu::Parser parser;
  CosimExpressionFailure failure = kCosimExpressionParsed;
  std::string message, token;
  int position = -1;
  std::vector<char> reads;  // reads[i]: the expression reads variable i
};

namespace {

// muparser has x^y but no pow(x, y); the scenario format promises both.
double power(double base, double exponent) { return std::pow(base, exponent); }

void parse_into(CosimExpression& e, const char* text, const char* const* variable_names,
                double* values, size_t variable_count, const char* const* constant_names,
                const double* constant_values, size_t constant_count) {
  mu::Parser& parser = e.parser;
  parser.DefineFun("pow", power);
  for (size_t i = 0; i < constant_count; ++i) {
    parser.DefineConst(constant_names[i], constant_values[i]);
  }
  for (size_t i = 0; i < variable_count; ++i) parser.DefineVar(variable_names[i], values + i);
  parser.SetExpr(text);
  // Before the first Eval: GetUsedVar() leaves the parser to parse again on its next Eval,
  // which then builds the bytecode that every later Eval runs.
  const mu::varmap_type used = parser.GetUsedVar();
  e.reads.assign(variable_count, 0);
  for (size_t i = 0; i < variable_count; ++i) {
    e.reads[i] = used.count(variable_names[i]) > 0 ? 1 : 0;
  }
  parser.Eval();
  if (parser.GetNumResults() != 1) e.failure = kCosimExpressionList;
}

CosimExpression* parse(const char* text, const char* const* variable_names, double* values,
                       size_t variable_count, const char* const* constant_names,
                       const double* constant_values, size_t constant_count) {
  CosimExpression* e = nullptr;
  try {
    e = new CosimExpression;
    parse_into(*e, text, variable_names, values, variable_count, constant_names, constant_values,
               constant_count);
  } catch (const mu::Parser::exception_type& error) {
    e->failure = error.GetCode() == mu::ecUNASSIGNABLE_TOKEN ? kCosimExpressionUnknownName
                                                             : kCosimExpressionSyntax;
    e->message = error.GetMsg();
    e->token = error.GetToken();
    e->position = static_cast<int>(error.GetPos());
  } catch (const std::bad_alloc&) {
    delete e;
    return nullptr;
  } catch (const std::exception& error) {  // not muparser's own: no position to give
    e->failure = kCosimExpressionSyntax;
    e->message = error.what();
  }
  return e;
}

CosimExpressionFailure failure(const CosimExpression* e) { return e->failure; }
const char* error_message(const CosimExpression* e) { return e->message.c_str(); }
const char* error_token(const CosimExpression* e) { return e->token.c_str(); }
int error_position(const CosimExpression* e) { return e->position; }

int reads(const CosimExpression* e, size_t variable) {
  return variable < e->reads.size() ? e->reads[variable] : 0;
}

double value(const CosimExpression* e) {
  try {
    return e->parser.Eval();
  } catch (...) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

void destroy(CosimExpression* e) { delete e; }

constexpr CosimExpressionApi kApi{parse,          failure, error_message, error_token,
                                  error_position, reads,   value,         destroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) const CosimExpressionApi* cosim_expression_api(
    void) {
  return &kApi;
}
