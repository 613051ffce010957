// Newmark-beta time integration constants (Newmark 1959; Bathe, "Finite
// Element Procedures", 2nd ed., §9.2.4, Table 9.3). The seed (§5) uses the
// average-acceleration rule gamma = 1/2, beta = 1/4, unconditionally stable and
// without numerical damping.
#pragma once

#include <stdexcept>

#include <Eigen/Core>

namespace guideway {

struct NewmarkBeta {
  double dt = 0;
  double gamma = 0.5;
  double beta = 0.25;

  // Effective stiffness K_eff = K + a0 M + a1 C (Bathe Table 9.3).
  double a0() const { return 1.0 / (beta * dt * dt); }
  double a1() const { return gamma / (beta * dt); }
  // Predictor terms of the effective load:
  //   M (a0 u + a2 v + a3 a) + C (a1 u + a4 v + a5 a)
  double a2() const { return 1.0 / (beta * dt); }
  double a3() const { return 1.0 / (2.0 * beta) - 1.0; }
  double a4() const { return gamma / beta - 1.0; }
  double a5() const { return dt / 2.0 * (gamma / beta - 2.0); }
  // Corrector: a_new = a0 (u_new - u) - a2 v - a3 a;  v_new = v + a6 a + a7 a_new.
  double a6() const { return dt * (1.0 - gamma); }
  double a7() const { return gamma * dt; }

  static NewmarkBeta average_acceleration(double time_step) {
    if (!(time_step > 0)) throw std::invalid_argument("Newmark: the time step must be positive");
    return NewmarkBeta{time_step, 0.5, 0.25};
  }
};

// The corrector in place, one pass over the four vectors (they are the
// structure's, and each pass streams them through the processor's cache):
//   a <- a0 (u_new - u) - a2 v - a3 a,  v <- v + a6 a_old + a7 a,  u <- u_new.
inline void newmark_correct(const NewmarkBeta& newmark, const Eigen::VectorXd& u_new,
                            Eigen::VectorXd& u, Eigen::VectorXd& v, Eigen::VectorXd& a) {
  const double a0 = newmark.a0(), a2 = newmark.a2(), a3 = newmark.a3();
  const double a6 = newmark.a6(), a7 = newmark.a7();
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const double a_new = a0 * (u_new[i] - u[i]) - a2 * v[i] - a3 * a[i];
    v[i] += a6 * a[i] + a7 * a_new;
    a[i] = a_new;
    u[i] = u_new[i];
  }
}

}  // namespace guideway
