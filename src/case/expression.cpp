// muparser behind a ScalarFunction.
#include "case/expression.hpp"

#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include <muParser.h>

namespace eisph {
namespace {

double if_then_else(double condition, double then_value, double else_value) {
  return condition != 0.0 ? then_value : else_value;
}

// The parser and the variable it reads: muparser binds variables by address,
// so both live together in one heap object that every copy shares.
struct ParsedExpression {
  double variable = 0.0;
  mu::Parser parser;
};

}  // namespace

ScalarFunction parse_function(std::string_view text, std::string_view variable) {
  auto expression = std::make_shared<ParsedExpression>();
  try {
    mu::Parser& parser = expression->parser;
    parser.DefineConst("pi", std::numbers::pi);
    parser.DefineFun("if", if_then_else);
    parser.DefineVar(std::string(variable), &expression->variable);
    parser.SetExpr(std::string(text));
    static_cast<void>(parser.Eval());  // muparser parses on the first evaluation
  } catch (const mu::Parser::exception_type& error) {
    throw ExpressionError(error.GetMsg());
  }
  return [expression](double value) {
    expression->variable = value;
    try {
      return expression->parser.Eval();
    } catch (const mu::Parser::exception_type&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  };
}

}  // namespace eisph
