#pragma once

// Forward-mode automatic differentiation to second order: a value with its gradient and Hessian in N variables.
// ceres::Jet gives first derivatives; the Lagrangian Hessian that Ipopt's Newton steps need is the second
// derivative of the transcriptions' polynomials and rational functions, which only need +, -, *, / and constants.

#include <Eigen/Core>

namespace trajan::optimise {

template <int N>
struct SecondOrder {
  double value = 0.0;
  Eigen::Matrix<double, N, 1> gradient = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, N> hessian = Eigen::Matrix<double, N, N>::Zero();

  SecondOrder() = default;
  explicit SecondOrder(double v) : value(v) {}
  // The variable number `slot` at value v.
  SecondOrder(double v, int slot) : value(v) { gradient[slot] = 1.0; }

  SecondOrder& operator+=(const SecondOrder& o) {
    value += o.value;
    gradient += o.gradient;
    hessian += o.hessian;
    return *this;
  }
};

template <int N>
SecondOrder<N> operator+(SecondOrder<N> a, const SecondOrder<N>& b) {
  return a += b;
}
template <int N>
SecondOrder<N> operator-(const SecondOrder<N>& a) {
  SecondOrder<N> r;
  r.value = -a.value;
  r.gradient = -a.gradient;
  r.hessian = -a.hessian;
  return r;
}
template <int N>
SecondOrder<N> operator-(const SecondOrder<N>& a, const SecondOrder<N>& b) {
  return a + (-b);
}
template <int N>
SecondOrder<N> operator+(SecondOrder<N> a, double c) {
  a.value += c;
  return a;
}
template <int N>
SecondOrder<N> operator-(SecondOrder<N> a, double c) {
  a.value -= c;
  return a;
}
template <int N>
SecondOrder<N> operator+(double c, const SecondOrder<N>& a) {
  return a + c;
}
template <int N>
SecondOrder<N> operator-(double c, const SecondOrder<N>& a) {
  return (-a) + c;
}
template <int N>
SecondOrder<N> operator*(SecondOrder<N> a, double c) {
  a.value *= c;
  a.gradient *= c;
  a.hessian *= c;
  return a;
}
template <int N>
SecondOrder<N> operator*(double c, const SecondOrder<N>& a) {
  return a * c;
}
template <int N>
SecondOrder<N> operator/(const SecondOrder<N>& a, double c) {
  return a * (1.0 / c);
}
// (ab)'' = a'' b + a' b'^T + b' a'^T + a b''
template <int N>
SecondOrder<N> operator*(const SecondOrder<N>& a, const SecondOrder<N>& b) {
  SecondOrder<N> r;
  r.value = a.value * b.value;
  r.gradient = a.gradient * b.value + b.gradient * a.value;
  r.hessian = a.hessian * b.value + b.hessian * a.value + a.gradient * b.gradient.transpose() +
              b.gradient * a.gradient.transpose();
  return r;
}

// 1/b: (1/b)' = -b' / b^2, (1/b)'' = 2 b' b'^T / b^3 - b'' / b^2.
template <int N>
SecondOrder<N> reciprocal(const SecondOrder<N>& b) {
  SecondOrder<N> r;
  const double inv = 1.0 / b.value;
  r.value = inv;
  r.gradient = -b.gradient * (inv * inv);
  r.hessian = 2.0 * inv * inv * inv * (b.gradient * b.gradient.transpose()) - b.hessian * (inv * inv);
  return r;
}
template <int N>
SecondOrder<N> operator/(const SecondOrder<N>& a, const SecondOrder<N>& b) {
  return a * reciprocal(b);
}

}  // namespace trajan::optimise
