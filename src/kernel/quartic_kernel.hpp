// The 2-D quartic (M5 B-spline) kernel with support 2.5 h (paper, eq. 9).
//   W(r, h) = alpha_d w(q),  q = r/h,  alpha_d = 96 / (1199 pi h^2)
//   w(q) = (2.5-q)^4 - 5 (1.5-q)^4 + 10 (0.5-q)^4   0   <= q < 0.5
//        = (2.5-q)^4 - 5 (1.5-q)^4                  0.5 <= q < 1.5
//        = (2.5-q)^4                                1.5 <= q < 2.5
//        = 0                                        q >= 2.5
#pragma once

namespace eisph {

class QuarticKernel {
 public:
  static constexpr double support_factor = 2.5;  // W = 0 for r >= 2.5 h

  explicit QuarticKernel(double h);

  double h() const { return h_; }
  double support_radius() const { return support_factor * h_; }
  // W(r)
  double value(double r) const;
  // dW/dr (<= 0); grad_a W_ab = dW/dr(r_ab) (x_a - x_b) / r_ab
  double derivative(double r) const;

 private:
  double h_;
  double alpha_;  // 96 / (1199 pi h^2)
};

}  // namespace eisph
