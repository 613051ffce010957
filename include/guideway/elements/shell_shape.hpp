// Interpolation on the flat shell element's parent square: the bilinear 4-node
// functions, Gupta's 5-node transition functions (one mid-side node on edge
// 1-2), the quadratic bubbles of the boundary segments (for the drilling
// membrane and the plate's rotation enrichment), the Wilson non-conforming
// modes corrected by the direct modification method, and the quadrature rules.
// Everything here works in the element's flat local (x, y) plane.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace guideway {

// Evaluated interpolation at one point (xi, eta) of the parent square.
struct ShellShape {
  Eigen::VectorXd N;                            // nodal functions, one per node
  Eigen::Matrix<double, 2, Eigen::Dynamic> dN;  // d/dxi (row 0) and d/deta (row 1)
  Eigen::VectorXd P;                            // segment bubbles, one per boundary segment
  Eigen::Matrix<double, 2, Eigen::Dynamic> dP;  // their natural derivatives
};

// A boundary segment between two consecutive boundary nodes, counter-clockwise.
using ShellSegment = std::array<int, 2>;

// Segments of a 4-node element: 1-2, 2-3, 3-4, 4-1; of a 5-node element
// (mid-side node 5 on edge 1-2): 1-5, 5-2, 2-3, 3-4, 4-1 (zero-based indices).
std::vector<ShellSegment> shell_segments(int node_count);

// Natural coordinates of node a (the 5-node element's mid-side node sits at (0, -1)).
Eigen::Vector2d shell_node_natural(int node_count, int a);

// Interpolation at (xi, eta). The 5-node functions contain |xi|; `side` (-1 or
// +1) says which one-sided derivative to take where xi == 0.
ShellShape shell_shape(int node_count, double xi, double eta, int side = 1);

// Gauss points on the parent square: order x order for the 4-node element; the
// same on each half xi < 0 and xi > 0 for the 5-node element, whose functions
// have a kink along xi = 0 (Gupta 1978; Choi & Park variable-node elements).
// order 2 or 3.
struct ParentPoint {
  double xi = 0;
  double eta = 0;
  double weight = 0;  // parent-square weight (without the Jacobian)
};
std::vector<ParentPoint> shell_quadrature(int node_count, int order);

// Isoparametric Jacobian J = [x_xi y_xi; x_eta y_eta] from the flat nodal coordinates.
Eigen::Matrix2d shell_jacobian(const ShellShape& shape, const std::vector<Eigen::Vector2d>& xy);

// Natural derivatives of Wilson's non-conforming modes phi_1 = 1 - xi^2 and
// phi_2 = 1 - eta^2: column k holds (d phi_k/dxi, d phi_k/deta).
Eigen::Matrix2d wilson_mode_natural_derivatives(double xi, double eta);

// Direct modification of the non-conforming modes (Choi et al. 2001): the
// element-average of their Cartesian derivatives, which is subtracted at every
// point so that the integral of every non-conforming strain over the element
// vanishes and constant-strain states are passed exactly.
Eigen::Matrix2d wilson_mode_mean_gradient(const std::vector<Eigen::Vector2d>& xy);

// Corrected Cartesian derivatives at (xi, eta): column k holds
// (d phi_k/dx, d phi_k/dy) minus the element mean.
Eigen::Matrix2d wilson_mode_gradient(const Eigen::Matrix2d& jacobian, double xi, double eta,
                                     const Eigen::Matrix2d& mean_gradient);

// Symmetric-gradient operator of a 2-vector field enriched with the two modes
// per component, parameters ordered (a_x1, a_x2, a_y1, a_y2): rows
// (d/dx of x-part, d/dy of y-part, d/dy of x-part + d/dx of y-part), from the
// corrected gradients of wilson_mode_gradient.
Eigen::Matrix<double, 3, 4> wilson_strain_operator(const Eigen::Matrix2d& mode_gradient);

// Static condensation of internal (non-conforming) parameters a:
//   [Kcc Kca; Kac Kaa] [d; a] = [f; 0]  ->  K = Kcc - Kca Kaa^-1 Kac,  a = R d.
struct Condensed {
  Eigen::MatrixXd K;        // condensed stiffness on the nodal DOF
  Eigen::MatrixXd recover;  // R: internal parameters from nodal DOF
};
Condensed condense_internal(const Eigen::MatrixXd& Kcc, const Eigen::MatrixXd& Kca,
                            const Eigen::MatrixXd& Kaa);

}  // namespace guideway
