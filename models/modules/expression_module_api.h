// The interface of the expression module, libcosim_expr.so (expression_module.cpp): muparser
// and the OpenMP runtime it links, loaded on the first `ode` expression
// (models/ode_expression.hpp), so that a program or a run without an `ode` component never
// loads them (issue 13's start-up: they cost every process about 0.7 ms). Plain C: the
// module has a C++ runtime of its own, and no C++ object or exception crosses it.
#pragma once

#include <stddef.h>

extern "C" {

struct CosimExpression;

// Why an expression could not be parsed.
enum CosimExpressionFailure {
  kCosimExpressionParsed = 0,
  kCosimExpressionUnknownName = 1,  // error_token() is the name, error_position() its column
  kCosimExpressionSyntax = 2,       // error_position() is -1 when muparser gives none
  kCosimExpressionList = 3,         // a comma-separated list, not one expression
};

struct CosimExpressionApi {
  // Parses `text` with variable i bound to values[i] (read at every value()) and the named
  // constants, into the bytecode that value() runs. Null only when out of memory; otherwise
  // the expression, which failure() says whether parsed.
  CosimExpression* (*parse)(const char* text, const char* const* variable_names, double* values,
                            size_t variable_count, const char* const* constant_names,
                            const double* constant_values, size_t constant_count);
  enum CosimExpressionFailure (*failure)(const CosimExpression* expression);
  // muparser's message, the token it refused and its 0-based position, for a failure.
  const char* (*error_message)(const CosimExpression* expression);
  const char* (*error_token)(const CosimExpression* expression);
  int (*error_position)(const CosimExpression* expression);
  // Non-zero when the parsed expression reads variable i.
  int (*reads)(const CosimExpression* expression, size_t variable);
  // The value at the variables' current values; NaN if muparser fails (it does not for a
  // parsed expression). The hot path: no parse, no allocation.
  double (*value)(const CosimExpression* expression);
  void (*destroy)(CosimExpression* expression);
};

// The module's one exported symbol.
const CosimExpressionApi* cosim_expression_api(void);
}
