// The body force F(x, y, t) per unit mass of the momentum equation: two
// numbers (gravity, a pressure-gradient surrogate driving a channel), or two
// muparser expressions of x, y and t (manufactured solutions, oscillating
// forcing). Plain values, below the case file: the case reader makes them
// (fluid.body_force), the solvers evaluate them at their particles.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace eisph {

struct ParticleSet;

// What is wrong with a space-time expression; what() is muparser's message.
class SpaceTimeExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// f(x, y, t): a constant, or a muparser expression of x, y, t (and the
// constant pi, if(c, a, b) as in case/expression.hpp).
class SpaceTimeFunction {
 public:
  SpaceTimeFunction() = default;  // the constant 0
  explicit SpaceTimeFunction(double value) : constant_(value) {}
  // Throws SpaceTimeExpressionError on a syntax error or a name other than
  // x, y, t, pi and muparser's functions. An expression that uses none of
  // x, y, t is a constant (its value, once).
  static SpaceTimeFunction parse(std::string_view text);

  double operator()(double x, double y, double t) const;
  bool is_constant() const { return !expression_; }   // a number, or an expression without x, y, t
  bool depends_on_time() const { return uses_t_; }
  double constant() const { return constant_; }        // the value when is_constant()
  const std::string& text() const { return text_; }    // the expression as written ("" for a number)

 private:
  struct Parsed;                         // the parser and its variables (muparser binds them by address)
  std::shared_ptr<Parsed> expression_;   // copies share it: not for two threads at once
  double constant_ = 0;
  bool uses_t_ = false;
  std::string text_;
};

// F = (fx, fy).
class BodyForce {
 public:
  BodyForce() = default;  // none
  BodyForce(double fx, double fy) : x_(fx), y_(fy) {}
  BodyForce(SpaceTimeFunction fx, SpaceTimeFunction fy) : x_(std::move(fx)), y_(std::move(fy)) {}

  const SpaceTimeFunction& x() const { return x_; }
  const SpaceTimeFunction& y() const { return y_; }
  // Both components numbers (or expressions without x, y, t).
  bool is_constant() const { return x_.is_constant() && y_.is_constant(); }
  bool is_zero() const { return is_constant() && x_.constant() == 0 && y_.constant() == 0; }
  bool depends_on_time() const { return x_.depends_on_time() || y_.depends_on_time(); }
  // Fills fx, fy (resized to the particle count) with F at every particle at time t.
  void evaluate(const ParticleSet& particles, double t, Eigen::VectorXd& fx, Eigen::VectorXd& fy) const;
  // "[0, -9.81]" or "[\"sin(pi*x)\", \"0\"]", for logs and messages.
  std::string describe() const;

 private:
  SpaceTimeFunction x_, y_;
};

}  // namespace eisph
