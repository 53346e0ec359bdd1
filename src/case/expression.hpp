// Functions of one variable written in the case file as muparser expressions:
// a wall y(x), an inlet profile u(y) or v(y).
#pragma once

#include <stdexcept>
#include <string_view>

#include "geometry/domain_spec.hpp"

namespace eisph {

// What is wrong with an expression; what() is muparser's message.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `text` as a function of the one variable `variable` ("x" or "y"). Besides
// muparser's operators (+ - * / ^, comparisons, &&, ||, c ? a : b) and
// functions (sin, cos, tan, exp, ln, log, sqrt, abs, min, max, ...), the
// constant pi and if(c, a, b) (= c != 0 ? a : b, both a and b evaluated) are
// defined. Throws ExpressionError on a syntax error or any other name.
// The result owns its parser: copies share it and stay valid, but one
// function (or its copies) must not be evaluated from two threads at once.
// A value may be NaN or inf; callers sample and check.
ScalarFunction parse_function(std::string_view text, std::string_view variable);

}  // namespace eisph
