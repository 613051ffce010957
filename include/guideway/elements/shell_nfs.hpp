// Non-conforming flat shell (NFS) elements of the deck (seed §4.2; Choi et al.
// 2001): 4-node quadrilateral, and the 5-node variable-node element with one
// mid-side node for mesh transitions. Six DOF per node (ux uy uz rx ry rz,
// global axes) including the drilling rotation; membrane (with condensed
// non-conforming modes) and plate bending (DKMQ) are formed independently on
// the element's mean plane, and rigid links join the flat element to warped
// nodes.
//
// Node order: 4 corners in cyclic order (the local normal e3 follows by the
// right-hand rule), or 4 corners followed by the mid-side node, which lies on
// the edge from the 1st to the 2nd corner. Formulation: docs/theory/shell.md.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "guideway/elements/mass_kind.hpp"
#include "guideway/structure/model.hpp"

namespace guideway {

// Element stiffness (6n x 6n, global frame).
Eigen::MatrixXd shell_nfs_stiffness(const std::vector<Eigen::Vector3d>& node_xyz,
                                    const Material& material, double thickness);

// Element mass (6n x 6n, global frame). Consistent: from the element's own
// membrane (Allman) and plate fields, with rotary inertia rho t^3/12 for the
// bending rotations. Lumped: HRZ (Hinton, Rock & Zienkiewicz 1976) on the
// translations, scaled to the element's mass exactly, no rotational inertia (seed §4.2).
Eigen::MatrixXd shell_nfs_mass(const std::vector<Eigen::Vector3d>& node_xyz,
                               const Material& material, double thickness, MassKind kind);

// Stress resultants at one point, in the element's local frame
// (x along edge 1-2 projected on the mean plane, z the mean normal):
// N = integral of sigma over the thickness, M = integral of sigma z, Q = integral of tau_{.z}.
struct ShellResultantsAt {
  Eigen::Vector3d N{0, 0, 0};  // N_x, N_y, N_xy, N/m
  Eigen::Vector3d M{0, 0, 0};  // M_x, M_y, M_xy, N*m/m
  Eigen::Vector2d Q{0, 0};     // Q_x, Q_y, N/m
};

struct ShellResultants {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // rows: local x, y, z in global axes
  ShellResultantsAt centre;
  std::vector<ShellResultantsAt> nodes;  // evaluated at each node, in node order
};

// Resultants from the element's global nodal displacements (6 per node).
ShellResultants shell_nfs_resultants(const std::vector<Eigen::Vector3d>& node_xyz,
                                     const Material& material, double thickness,
                                     const Eigen::VectorXd& element_displacements);

}  // namespace guideway
