// The moving part of seed Eq. 10 at one instant: for every contact of every
// train, where it is, whether it is on the structure (then it couples through
// the interpolation row n), its roughness G, stiffness k and static force.
// From these follow K_p(t) = sum k n^T n, K_c(t) = -sum k n^T a, and the loads
// P_b = sum (-F_s - k G) n^T, P_v = sum k G a^T (derivation in
// docs/theory/interaction.md). A damped spring (c != 0) also carries the
// roughness rate dG/dt for the Newmark terms of its dashpot (§3.1 there).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "guideway/analysis/line_locator.hpp"
#include "guideway/analysis/moving_train.hpp"
#include "guideway/analysis/sparse_row.hpp"
#include "guideway/analysis/structure_block.hpp"
#include "guideway/track/spectral_profile.hpp"

namespace guideway {

// Roughness of one line as a function of station (global X); empty = smooth.
// The slopes dG/dX feed the roughness rate of damped springs; a profile given
// by its values alone is differentiated by a central difference with step
// kRoughnessSlopeStep.
struct LineRoughness {
  std::function<double(double)> vertical;
  std::function<double(double)> lateral;
  std::function<double(double)> vertical_slope;
  std::function<double(double)> lateral_slope;
  // The harmonics of a spectral profile (Eq. 3), for the approach's steady
  // state (approach_steady_state.hpp); empty for a measured one.
  std::shared_ptr<const SpectralProfile> vertical_spectrum;
  std::shared_ptr<const SpectralProfile> lateral_spectrum;
};

// m; far below the shortest roughness wavelength the program resolves (0.5 m
// and more, docs/theory/roughness.md), where the O(h^2) error of the central
// difference is below 1e-5 relative.
inline constexpr double kRoughnessSlopeStep = 1e-3;

// Where trains run: for each track the left and right line (as seen by a
// train running +X) and the station range of the track.
struct TrackLines {
  int left_line = 0;
  int right_line = 0;
  double start_x = 0;
  double end_x = 0;
};

// The tracks of the model on these lines (one per Model::tracks entry), each
// spanning the stations of both its lines.
std::vector<TrackLines> track_lines(const Model& model, const std::vector<LineLocator>& lines);

struct ActiveSpring {
  SparseRow structure_row;  // in the structure block's coordinates; empty off the structure
  int train = 0;
  int vehicle_offset = 0;                   // first DOF of the train in the stacked vehicle vector
  const VehicleRow* vehicle_row = nullptr;  // train-frame row (may be empty)
  double sign = 1.0;  // global axis = sign * train axis (-1: lateral of a -X train)
  double stiffness = 0;
  double damping = 0;         // c, N s/m (the dashpot beside the spring)
  double roughness = 0;       // G at the contact, m
  double roughness_rate = 0;  // dG/dt = dG/dX dX/dt, m/s (only for c != 0)
  double static_force = 0;    // along the global axis, N
  // An EMS magnet's history force in this step (ems_contact_states.hpp):
  // the part of its controller's force that the step's gap does not set,
  // on the vehicle along the global axis (0 for a plain spring).
  double controller_force = 0;
  double station = 0;  // m
  int line = 0;        // the line it rides
  int direction = 2;   // global axis: 0 X, 1 Y, 2 Z

  // a . q_v for the stacked vehicle vector, with the sign applied.
  double vehicle_displacement(const Eigen::VectorXd& q_v) const;
  // r = a q_v - n q_b - G (the spring's stretch)
  double stretch(const Eigen::VectorXd& q_b, const Eigen::VectorXd& q_v) const;
  // r' = a q'_v - n q'_b - G' (the spring's stretch rate at the station)
  double stretch_rate(const Eigen::VectorXd& v_b, const Eigen::VectorXd& v_v) const;
  // Force of the guideway on the vehicle along the global axis: F_s - k r
  // (+ the controller's history force of an EMS magnet).
  double contact_force(const Eigen::VectorXd& q_b, const Eigen::VectorXd& q_v) const;
  // With the dashpot: F_s - k r - c r' (= the above when c = 0).
  double contact_force(const Eigen::VectorXd& q_b, const Eigen::VectorXd& q_v,
                       const Eigen::VectorXd& v_b, const Eigen::VectorXd& v_v) const;
};

// h = a1 q + a4 q' + a5 q'' of a block's state, the velocity history of a
// Newmark step (q'_new = a1 q_new - h), formed only along the rows that read
// it: a dashpot's row touches a few DOF of the structure's thousands.
struct VelocityHistory {
  const Eigen::VectorXd& q;
  const Eigen::VectorXd& v;
  const Eigen::VectorXd& a;
  double a1, a4, a5;
  double along(const SparseRow& row) const {
    double sum = 0;
    for (std::size_t e = 0; e < row.index.size(); ++e) {
      const int i = row.index[e];
      sum += row.value[e] * (a1 * q(i) + a4 * v(i) + a5 * a(i));
    }
    return sum;
  }
};

class SpringCollector {
 public:
  SpringCollector(const StructureBlock& block, const std::vector<LineLocator>& lines,
                  const std::vector<TrackLines>& tracks,
                  const std::vector<LineRoughness>& roughness, const std::vector<TrainRun>& trains);
  // All contacts at time t (one ActiveSpring per contact, same order each call).
  void collect(double t, std::vector<ActiveSpring>& springs) const;
  // P_b, P_v of Eq. 10 for these springs, with the EMS magnets' history
  // forces f as loads on both sides (+f on the vehicle, -f on the guideway).
  void loads(const std::vector<ActiveSpring>& springs, Eigen::VectorXd& P_b,
             Eigen::VectorXd& P_v) const;
  // The dashpots' Newmark terms on the right-hand sides r_b, r_v of a step,
  // h_b, h_v being the velocity history a1 q + a4 q' + a5 q'' (q'_new =
  // a1 q_new - h): r_v += c (G' - n h_b) a^T and r_b += c (n h_b - a h_v -
  // G') n^T. Their a1 c share of the matrix goes in with the stiffness
  // (k + a1 c) and in C_v (c a^T a) - docs/theory/interaction.md §3.1.
  void add_damping_terms(const std::vector<ActiveSpring>& springs, const VelocityHistory& h_b,
                         const Eigen::VectorXd& h_v, Eigen::VectorXd& r_b,
                         Eigen::VectorXd& r_v) const;
  int vehicle_dof_count() const { return vehicle_dofs_; }
  const std::vector<int>& vehicle_offsets() const { return offsets_; }

 private:
  const StructureBlock& block_;
  const std::vector<LineLocator>& lines_;
  const std::vector<TrackLines>& tracks_;
  const std::vector<LineRoughness>& roughness_;
  const std::vector<TrainRun>& trains_;
  std::vector<int> offsets_;
  int vehicle_dofs_ = 0;
};

}  // namespace guideway
