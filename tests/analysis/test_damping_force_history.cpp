// DampingForceHistory carries C q, C q', C q'' from each step's solve instead
// of multiplying by C. Reference: the same Newmark steps (Bathe, Finite
// Element Procedures, Table 9.3) with the effective load's damping part formed
// by the product with C, on a structure of 40 DOF with Rayleigh damping and
// discrete dashpots, coupled to a one-DOF vehicle through a spring whose
// structure row moves every step. The states must agree to round-off over
// 2000 steps (measured: 7e-14 of the peak displacement, 1e-14 of the peak
// acceleration), and the carried load with the product at the end (8e-16).
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "guideway/analysis/damping_force_history.hpp"

namespace guideway {
namespace {

struct Coupled {
  StructureBlock block;
  Eigen::MatrixXd K_hat;  // structure's step matrix
  double vehicle_mass = 2.0e3, spring = 4.0e7;
};

Coupled make_structure(const NewmarkBeta& newmark) {
  const int n = 40;
  Coupled c;
  std::vector<Eigen::Triplet<double>> k, m, d;
  for (int i = 0; i < n; ++i) {
    k.emplace_back(i, i, 2.0e8);
    if (i + 1 < n) {
      k.emplace_back(i, i + 1, -1.0e8);
      k.emplace_back(i + 1, i, -1.0e8);
    }
    m.emplace_back(i, i, 50.0 + i);
  }
  // Two discrete dashpots to ground and one between DOF 10 and 20.
  d.emplace_back(3, 3, 2.0e4);
  d.emplace_back(30, 30, 5.0e4);
  for (auto [a, b, s] : {std::tuple{10, 20, 1.0e4}}) {
    d.emplace_back(a, a, s);
    d.emplace_back(b, b, s);
    d.emplace_back(a, b, -s);
    d.emplace_back(b, a, -s);
  }
  auto sparse = [n](const std::vector<Eigen::Triplet<double>>& t) {
    SparseMatrix A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
  };
  StructureBlock& b = c.block;
  b.K = sparse(k);
  b.M = sparse(m);
  b.C_other = sparse(d);
  b.c_mass = 0.8;
  b.c_stiffness = 2.0e-4;
  b.C = b.c_mass * b.M + b.c_stiffness * b.K + b.C_other;
  c.K_hat = Eigen::MatrixXd(b.K + newmark.a0() * b.M + newmark.a1() * b.C);
  return c;
}

// The spring's structure row at step s: linear interpolation between two
// DOF as a point moves along the chain.
SparseRow row_at(long s) {
  const double position = 5.0 + 0.01 * static_cast<double>(s);
  const int left = static_cast<int>(position);
  const double xi = position - left;
  SparseRow row;
  row.add(left, 1.0 - xi);
  row.add(left + 1, xi);
  return row;
}

TEST(DampingForceHistory, CarriedDampingForcesEqualTheProductsWithC) {
  const NewmarkBeta newmark = NewmarkBeta::average_acceleration(1e-3);
  const Coupled c = make_structure(newmark);
  const StructureBlock& block = c.block;
  const int n = block.size();
  const VehicleRow magnet_row = vehicle_row(Eigen::RowVectorXd::Ones(1));

  struct State {
    Eigen::VectorXd q, v, a, qv, vv, av;
  };
  const auto zero = [](int size) { return Eigen::VectorXd::Zero(size); };
  State carried{zero(n), zero(n), zero(n), zero(1), zero(1), zero(1)};
  State product = carried;
  DampingForceHistory history(block, newmark);
  history.start(carried.q, carried.v, carried.a);

  std::mt19937_64 random(7);
  std::normal_distribution<double> roughness(0.0, 1e-3);
  const auto advance = [&](State& x, const Eigen::VectorXd& qb, const Eigen::VectorXd& qv) {
    const auto update = [&](Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a,
                            const Eigen::VectorXd& q_new) {
      const Eigen::VectorXd a_new =
          newmark.a0() * (q_new - q) - newmark.a2() * v - newmark.a3() * a;
      v += newmark.a6() * a + newmark.a7() * a_new;
      a = a_new;
      q = q_new;
    };
    update(x.q, x.v, x.a, qb);
    update(x.qv, x.vv, x.av, qv);
  };
  for (long step = 1; step <= 2000; ++step) {
    ActiveSpring spring;
    spring.structure_row = row_at(step);
    spring.vehicle_row = &magnet_row;
    spring.stiffness = c.spring;
    const double G = roughness(random);
    // The coupled step system, dense: structure, then the vehicle's DOF.
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 1, n + 1);
    A.topLeftCorner(n, n) = c.K_hat;
    A(n, n) = newmark.a0() * c.vehicle_mass + c.spring;
    for (std::size_t e = 0; e < spring.structure_row.index.size(); ++e) {
      const int i = spring.structure_row.index[e];
      for (std::size_t f = 0; f < spring.structure_row.index.size(); ++f)
        A(i, spring.structure_row.index[f]) +=
            c.spring * spring.structure_row.value[e] * spring.structure_row.value[f];
      A(i, n) -= c.spring * spring.structure_row.value[e];
      A(n, i) -= c.spring * spring.structure_row.value[e];
    }
    for (State* x : {&carried, &product}) {
      Eigen::VectorXd r_b =
          block.M * (newmark.a0() * x->q + newmark.a2() * x->v + newmark.a3() * x->a);
      for (std::size_t e = 0; e < spring.structure_row.index.size(); ++e)
        r_b(spring.structure_row.index[e]) -= c.spring * G * spring.structure_row.value[e];
      r_b(n / 2) += 1.0e4 * std::sin(0.05 * static_cast<double>(step));
      if (x == &carried)
        history.add_effective_load(r_b);
      else
        r_b += block.C * (newmark.a1() * x->q + newmark.a4() * x->v + newmark.a5() * x->a);
      const double r_v = c.vehicle_mass * (newmark.a0() * x->qv(0) + newmark.a2() * x->vv(0) +
                                           newmark.a3() * x->av(0)) +
                         c.spring * G;
      Eigen::VectorXd rhs(n + 1);
      rhs << r_b, r_v;
      const Eigen::VectorXd solution = A.ldlt().solve(rhs);
      const Eigen::VectorXd x_b = solution.head(n), x_v = solution.tail(1);
      advance(*x, x_b, x_v);
      if (x == &carried) {
        // K^_b x_b by the springs' forces, against the product itself.
        Eigen::VectorXd rho;
        structure_step_load({spring}, r_b, x_b, x_v, rho);
        ASSERT_LE((rho - c.K_hat * x_b).norm(), 1e-11 * (c.K_hat * x_b).norm()) << step;
        history.advance(rho, x->q, x->v, x->a);
      }
    }
  }
  const double scale = product.q.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e-6);
  EXPECT_LE((carried.q - product.q).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LE((carried.a - product.a).cwiseAbs().maxCoeff(), 1e-12 * product.a.cwiseAbs().maxCoeff());
  Eigen::VectorXd load = Eigen::VectorXd::Zero(n);
  history.add_effective_load(load);
  const Eigen::VectorXd expected =
      block.C * (newmark.a1() * carried.q + newmark.a4() * carried.v + newmark.a5() * carried.a);
  EXPECT_LE((load - expected).norm(), 1e-12 * expected.norm());
}

}  // namespace
}  // namespace guideway
