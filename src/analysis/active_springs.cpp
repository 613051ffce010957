#include "guideway/analysis/active_springs.hpp"

#include <algorithm>

namespace guideway {

std::vector<TrackLines> track_lines(const Model& model, const std::vector<LineLocator>& lines) {
  std::vector<TrackLines> tracks;
  for (const Track& track : model.tracks) {
    const LineLocator& left = lines.at(track.left_line);
    const LineLocator& right = lines.at(track.right_line);
    tracks.push_back({track.left_line, track.right_line, std::min(left.start_x(), right.start_x()),
                      std::max(left.end_x(), right.end_x())});
  }
  return tracks;
}

namespace {

// v.segment(offset, row.size()) += factor * row, over the row's nonzeros.
void scatter_vehicle(const VehicleRow& row, int offset, double factor, Eigen::VectorXd& v) {
  for (VehicleRow::InnerIterator it(row); it; ++it) v(offset + it.index()) += factor * it.value();
}

}  // namespace

double ActiveSpring::vehicle_displacement(const Eigen::VectorXd& q_v) const {
  if (!vehicle_row || vehicle_row->size() == 0) return 0.0;
  double sum = 0;
  for (VehicleRow::InnerIterator it(*vehicle_row); it; ++it)
    sum += it.value() * q_v(vehicle_offset + it.index());
  return sign * sum;
}

double ActiveSpring::stretch(const Eigen::VectorXd& q_b, const Eigen::VectorXd& q_v) const {
  return vehicle_displacement(q_v) - structure_row.dot(q_b) - roughness;
}

double ActiveSpring::stretch_rate(const Eigen::VectorXd& v_b, const Eigen::VectorXd& v_v) const {
  return vehicle_displacement(v_v) - structure_row.dot(v_b) - roughness_rate;
}

double ActiveSpring::contact_force(const Eigen::VectorXd& q_b, const Eigen::VectorXd& q_v) const {
  return static_force + controller_force - stiffness * stretch(q_b, q_v);
}

double ActiveSpring::contact_force(const Eigen::VectorXd& q_b, const Eigen::VectorXd& q_v,
                                   const Eigen::VectorXd& v_b, const Eigen::VectorXd& v_v) const {
  const double spring = contact_force(q_b, q_v);
  return damping == 0.0 ? spring : spring - damping * stretch_rate(v_b, v_v);
}

namespace {

// dG/dX at x: the profile's own slope, else a central difference.
double roughness_slope(const std::function<double(double)>& value,
                       const std::function<double(double)>& slope, double x) {
  if (slope) return slope(x);
  if (!value) return 0.0;
  const double h = kRoughnessSlopeStep;
  return (value(x + h) - value(x - h)) / (2 * h);
}

}  // namespace

SpringCollector::SpringCollector(const StructureBlock& block, const std::vector<LineLocator>& lines,
                                 const std::vector<TrackLines>& tracks,
                                 const std::vector<LineRoughness>& roughness,
                                 const std::vector<TrainRun>& trains)
    : block_(block), lines_(lines), tracks_(tracks), roughness_(roughness), trains_(trains) {
  for (const TrainRun& run : trains_) {
    offsets_.push_back(vehicle_dofs_);
    vehicle_dofs_ += run.train.dof_count();
  }
}

void SpringCollector::collect(double t, std::vector<ActiveSpring>& springs) const {
  springs.clear();
  for (std::size_t r = 0; r < trains_.size(); ++r) {
    const TrainRun& run = trains_[r];
    const TrackLines& track = tracks_.at(run.track);
    const double arrival = run.direction > 0 ? track.start_x : track.end_x;
    const double front_x = run.train.front_x();
    for (const Contact& contact : run.train.contacts) {
      ActiveSpring spring;
      spring.train = static_cast<int>(r);
      spring.vehicle_offset = offsets_[r];
      spring.vehicle_row = &contact.row;
      spring.stiffness = contact.stiffness;
      spring.station = run.station(contact, arrival, t, front_x);
      // Train-left is +Y for a train running +X, -Y for one running -X.
      const bool on_left_line = (contact.side > 0) == (run.direction > 0);
      const int line = on_left_line ? track.left_line : track.right_line;
      spring.line = line;
      spring.direction = contact.direction;
      const bool lateral = contact.direction == 1;
      // Train axes x (forward) and y (left) turn round with the train; z does not.
      spring.sign = contact.direction == 2 ? 1.0 : run.direction;
      spring.static_force = spring.sign * contact.static_force;
      const LineRoughness& profile = roughness_.at(line);
      const auto& g = lateral ? profile.lateral : profile.vertical;
      spring.roughness = g && contact.direction != 0 ? g(spring.station) : 0.0;
      spring.damping = contact.damping;
      // An EMS magnet's controller reads the gap rate even without a dashpot.
      if ((contact.damping != 0.0 || contact.controller) && contact.direction != 0) {
        // The contact moves along X at dX/dt = direction V: G' = dG/dX dX/dt.
        const double slope = roughness_slope(
            g, lateral ? profile.lateral_slope : profile.vertical_slope, spring.station);
        spring.roughness_rate = slope * run.direction * run.speed_mps;
      }
      spring.structure_row =
          block_.project(lines_.at(line).displacement_row(spring.station, contact.direction));
      springs.push_back(std::move(spring));
    }
  }
}

void SpringCollector::loads(const std::vector<ActiveSpring>& springs, Eigen::VectorXd& P_b,
                            Eigen::VectorXd& P_v) const {
  P_b.setZero(block_.size());
  P_v.setZero(vehicle_dofs_);
  for (const ActiveSpring& s : springs) {
    // The vehicle presses on the guideway with -F_s; roughness stretches the spring.
    s.structure_row.scatter(-s.static_force - s.controller_force - s.stiffness * s.roughness, P_b);
    if (s.vehicle_row && s.vehicle_row->size() > 0 &&
        (s.stiffness != 0.0 || s.controller_force != 0.0))
      scatter_vehicle(*s.vehicle_row, s.vehicle_offset,
                      (s.stiffness * s.roughness + s.controller_force) * s.sign, P_v);
  }
}

void SpringCollector::add_damping_terms(const std::vector<ActiveSpring>& springs,
                                        const VelocityHistory& h_b, const Eigen::VectorXd& h_v,
                                        Eigen::VectorXd& r_b, Eigen::VectorXd& r_v) const {
  for (const ActiveSpring& s : springs) {
    if (s.damping == 0.0) continue;
    const double structure_history = h_b.along(s.structure_row);  // n h_b (0 off the structure)
    // Vehicle side: -c a^T n q'_b + c a^T G' moved to the right-hand side.
    if (s.vehicle_row && s.vehicle_row->size() > 0)
      scatter_vehicle(*s.vehicle_row, s.vehicle_offset,
                      s.damping * (s.roughness_rate - structure_history) * s.sign, r_v);
    // Structure side: -c n^T (a q'_v - n q'_b - G').
    if (!s.structure_row.empty())
      s.structure_row.scatter(
          s.damping * (structure_history - s.vehicle_displacement(h_v) - s.roughness_rate), r_b);
  }
}

}  // namespace guideway
