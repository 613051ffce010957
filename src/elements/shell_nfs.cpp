// NFS flat shell stiffness and stress resultants: membrane + plate on the mean
// plane, then rotation to global axes with the rigid-link correction
// (docs/theory/shell.md §5).
#include "guideway/elements/shell_nfs.hpp"

#include <stdexcept>

#include "guideway/elements/shell_frame.hpp"
#include "guideway/elements/shell_membrane.hpp"
#include "guideway/elements/shell_plate.hpp"

namespace guideway {

namespace {

// Positions of the membrane (u, v, theta_z) and plate (w, theta_x, theta_y) DOF
// in a node's local DOF (u, v, w, theta_x, theta_y, theta_z).
constexpr int kMembraneDof[3] = {0, 1, 5};
constexpr int kPlateDof[3] = {2, 3, 4};

void check_properties(const Material& material, double thickness) {
  if (!(thickness > 0)) throw std::invalid_argument("shell element: thickness must be positive");
  if (!(material.E > 0) || !(material.nu > -1 && material.nu < 0.5))
    throw std::invalid_argument("shell element: material '" + material.name +
                                "' needs E > 0 and -1 < nu < 0.5");
}

void scatter(const Eigen::MatrixXd& part, const int (&dofs)[3], Eigen::MatrixXd& K) {
  const int n = static_cast<int>(part.rows()) / 3;
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 3; ++i)
      for (int b = 0; b < n; ++b)
        for (int j = 0; j < 3; ++j)
          K(6 * a + dofs[i], 6 * b + dofs[j]) += part(3 * a + i, 3 * b + j);
}

Eigen::VectorXd gather(const Eigen::VectorXd& local, const int (&dofs)[3]) {
  const int n = static_cast<int>(local.size()) / 6;
  Eigen::VectorXd part(3 * n);
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < 3; ++i) part(3 * a + i) = local(6 * a + dofs[i]);
  return part;
}

}  // namespace

Eigen::MatrixXd shell_nfs_stiffness(const std::vector<Eigen::Vector3d>& node_xyz,
                                    const Material& material, double thickness) {
  check_properties(material, thickness);
  const ShellFrame frame = shell_frame(node_xyz);
  const int n = static_cast<int>(node_xyz.size());
  // seed §4.2: membrane and bending are independent on the flat element.
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6 * n, 6 * n);
  scatter(membrane_stiffness(frame.xy, material, thickness).K, kMembraneDof, K);
  scatter(plate_stiffness(frame.xy, material, thickness), kPlateDof, K);
  const Eigen::MatrixXd T = shell_transformation(frame);
  return T.transpose() * K * T;
}

ShellResultants shell_nfs_resultants(const std::vector<Eigen::Vector3d>& node_xyz,
                                     const Material& material, double thickness,
                                     const Eigen::VectorXd& element_displacements) {
  check_properties(material, thickness);
  const ShellFrame frame = shell_frame(node_xyz);
  const int n = static_cast<int>(node_xyz.size());
  if (element_displacements.size() != 6 * n)
    throw std::invalid_argument("shell resultants: expected " + std::to_string(6 * n) +
                                " element displacements");
  const Eigen::VectorXd local = shell_transformation(frame) * element_displacements;
  const Eigen::VectorXd membrane_dof = gather(local, kMembraneDof);
  const Eigen::VectorXd plate_dof = gather(local, kPlateDof);
  const Condensed membrane = membrane_stiffness(frame.xy, material, thickness);

  auto at = [&](double xi, double eta) {
    // The 5-node functions have a kink along xi = 0: take the mean of both sides there.
    const bool kink = n == 5 && xi == 0.0;
    ShellResultantsAt r;
    for (int side : {-1, 1}) {
      const double share = kink ? 0.5 : (side == 1 ? 1.0 : 0.0);
      if (share == 0.0) continue;
      const PlateResultants p =
          plate_resultants(frame.xy, material, thickness, plate_dof, xi, eta, side);
      r.N += share *
             membrane_forces(frame.xy, material, thickness, membrane, membrane_dof, xi, eta, side);
      r.M += share * p.M;
      r.Q += share * p.Q;
    }
    return r;
  };
  ShellResultants result;
  result.axes = frame.axes;
  result.centre = at(0, 0);
  for (int a = 0; a < n; ++a) {
    const Eigen::Vector2d p = shell_node_natural(n, a);
    result.nodes.push_back(at(p.x(), p.y()));
  }
  return result;
}

}  // namespace guideway
