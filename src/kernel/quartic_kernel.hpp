// The quartic (M5 B-spline) kernel with support 2.5 h (paper, eq. 9), in
// d = 2 dimensions (the paper's) or 1 or 3.
//   W(r, h) = alpha_d w(q),  q = r/h
//   w(q) = (2.5-q)^4 - 5 (1.5-q)^4 + 10 (0.5-q)^4   0   <= q < 0.5
//        = (2.5-q)^4 - 5 (1.5-q)^4                  0.5 <= q < 1.5
//        = (2.5-q)^4                                1.5 <= q < 2.5
//        = 0                                        q >= 2.5
// alpha_d makes the integral of W over R^d one. With
// int_0^a s^4 (a - s)^k ds = a^(5+k) 4! k! / (5+k)!:
//   d = 1  2 int w dq       = 2 (2.5^5 - 5 1.5^5 + 10 0.5^5) / 5 = 24,        alpha_1 = 1 / (24 h)
//   d = 2  2 pi int w q dq   = 2 pi (2.5^6 - 5 1.5^6 + 10 0.5^6) / 30,
//                            = 1199 pi / 96,                                 alpha_2 = 96 / (1199 pi h^2)
//   d = 3  4 pi int w q^2 dq = 4 pi (2.5^7 - 5 1.5^7 + 10 0.5^7) / 105 = 20 pi, alpha_3 = 1 / (20 pi h^3)
#pragma once

namespace eisph {

class QuarticKernel {
 public:
  static constexpr double support_factor = 2.5;  // W = 0 for r >= 2.5 h

  // dimension: 1, 2 or 3.
  explicit QuarticKernel(double h, int dimension = 2);

  double h() const { return h_; }
  int dimension() const { return dimension_; }
  double support_radius() const { return support_factor * h_; }
  // W(r)
  double value(double r) const {
    const double q = r / h_;
    if (q >= 2.5) return 0.0;
    double w = pow4(2.5 - q);
    if (q < 1.5) w -= 5.0 * pow4(1.5 - q);
    if (q < 0.5) w += 10.0 * pow4(0.5 - q);
    return alpha_ * w;
  }
  // W(r) and dW/dr(r) together (the same values as value() and derivative())
  struct ValueAndDerivative {
    double value, derivative;
  };
  ValueAndDerivative value_and_derivative(double r) const {
    const double q = r / h_;
    if (q >= 2.5) return {0.0, 0.0};
    double w = pow4(2.5 - q), dw = -4.0 * pow3(2.5 - q);
    if (q < 1.5) w -= 5.0 * pow4(1.5 - q), dw += 20.0 * pow3(1.5 - q);
    if (q < 0.5) w += 10.0 * pow4(0.5 - q), dw -= 40.0 * pow3(0.5 - q);
    return {alpha_ * w, alpha_ * dw / h_};
  }
  // dW/dr (<= 0); grad_a W_ab = dW/dr(r_ab) (x_a - x_b) / r_ab
  double derivative(double r) const {
    const double q = r / h_;
    if (q >= 2.5) return 0.0;
    double dw = -4.0 * pow3(2.5 - q);
    if (q < 1.5) dw += 20.0 * pow3(1.5 - q);
    if (q < 0.5) dw -= 40.0 * pow3(0.5 - q);
    return alpha_ * dw / h_;
  }

 private:
  static double pow3(double s) { return s * s * s; }
  static double pow4(double s) { return s * s * s * s; }

  double h_;
  int dimension_;
  double alpha_;  // alpha_d
};

}  // namespace eisph
