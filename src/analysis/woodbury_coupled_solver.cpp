// The `direct` strategy. With U = [n_i] (structure rows of the springs on the
// structure), B = [sign_i a_i^T] (their vehicle rows) and D = diag(k_i), the
// step system is
//   (K^_b + U D U^T) x_b - U D B^T x_v = r_b,   -B D U^T x_b + K^_v x_v = r_v.
// Eliminating x_v (Schur complement on the vehicle) leaves
//   (K^_b + U E U^T) x_b = r_b + U c,   E = D - D B^T K^_v^-1 B D,  c = D B^T K^_v^-1 r_v,
// solved by the Woodbury identity with the small matrix G = U^T K^_b^-1 U:
//   w = (I + E G)^-1 E (U^T y0 + G c),  x_b = y0 + K^_b^-1 U (c - w),  y0 = K^_b^-1 r_b,
//   x_v = K^_v^-1 (r_v + B D U^T x_b).
// One solve with K^_b's factor P^T L L^T P per step, split in its halves:
// z = L^-1 P r_b, then x_b = P^T L^-T (z + W (c - w)) with W = L^-1 P U, and
// U^T y0 = W^T z, G = W^T W. The columns w_d = L^-1 P e_d of the DOF the
// springs touch are sparse (the elimination tree's path from d to the root,
// SparseCholesky::solve_lower_units) and kept in a cache with the entries
// (K^_b^-1)_ab = w_a . w_b between them; those between the DOF touched at a
// step are gathered in one dense matrix carried from step to step, so a step
// costs the solve pair plus work on the touched DOF only. K^_v is sparse (a chain of cars) and
// factored sparse; K^_v^-1 a_i of a contact is kept while the contact stays on the structure, so
// the vehicle costs one solve with its factor per step whatever the number of cars.
#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "guideway/analysis/coupled_solver.hpp"
#include "guideway/solvers/sparse_cholesky.hpp"

namespace guideway {

namespace {

// The cached columns w_d of the touched DOF and the flexibility entries
// between them. A slot holds one DOF; a full cache drops the DOF touched
// longest ago (the trains have left them behind).
class FlexibilityCache {
 public:
  // Room for `capacity` slots from the start, at most kMaxSlots: growing the
  // entries' matrix would copy it.
  void reset(int size, int capacity) {
    slot_of_.assign(size, -1);
    slots_.clear();
    capacity = std::min(capacity, kMaxSlots);
    F_.resize(capacity, capacity);
    known_.setZero(capacity, capacity);
  }

  // Marks `dof` in use at `step`; false if it is not cached.
  bool use(int dof, long step) {
    const int s = slot_of_[dof];
    if (s >= 0) slots_[s].last_used = step;
    return s >= 0;
  }

  // Caches the DOF `missing`, in use at `step`, their columns solved in one
  // pass along their paths (a train's magnets reach a node's DOF together).
  // Their entries with the other cached DOF are computed on first use.
  void add(const std::vector<int>& missing, long step, const SparseCholesky& factor) {
    std::vector<SparseCholesky::LowerColumn> columns = factor.solve_lower_units(missing);
    for (std::size_t i = 0; i < missing.size(); ++i) {
      const int s = free_slot(step);
      slots_[s] = {missing[i], std::move(columns[i]), step};
      slot_of_[missing[i]] = s;
      known_.col(s).setZero();
      known_.row(s).setZero();
    }
  }

  int slot(int dof) const { return slot_of_[dof]; }

  // (K^_b^-1)_ab for two cached slots, computed once per pair. Read from
  // column a: a row of entries is formed with a fixed, the other slots
  // running down one column instead of across megabytes.
  double entry(int a, int b) {
    if (!known_(b, a)) {
      F_(a, b) = F_(b, a) = slots_[a].column.dot(slots_[b].column);
      known_(a, b) = known_(b, a) = 1;
    }
    return F_(b, a);
  }

  const SparseCholesky::LowerColumn& column(int slot) const { return slots_[slot].column; }
  int dof(int slot) const { return slots_[slot].dof; }

 private:
  struct Slot {
    int dof = -1;
    SparseCholesky::LowerColumn column;
    long last_used = -1;
  };

  // A free slot; else, up to kMaxSlots, a new one; else the one used longest
  // ago, unless every slot is in use at this step (then the cache grows).
  int free_slot(long step) {
    for (std::size_t s = 0; s < slots_.size(); ++s)
      if (slots_[s].dof < 0) return static_cast<int>(s);
    int oldest = -1;
    if (static_cast<int>(slots_.size()) >= kMaxSlots)
      for (std::size_t s = 0; s < slots_.size(); ++s)
        if (slots_[s].last_used < step &&
            (oldest < 0 || slots_[s].last_used < slots_[oldest].last_used))
          oldest = static_cast<int>(s);
    if (oldest >= 0) {
      slot_of_[slots_[oldest].dof] = -1;
      slots_[oldest] = {};
      return oldest;
    }
    const int s = static_cast<int>(slots_.size());
    slots_.emplace_back();
    if (s >= F_.rows()) {
      const int capacity = std::max(64, 2 * static_cast<int>(F_.rows()));
      F_.conservativeResize(capacity, capacity);
      known_.conservativeResize(capacity, capacity);
      known_.rightCols(capacity - s).setZero();
      known_.bottomRows(capacity - s).setZero();
    }
    return s;
  }

  static constexpr int kMaxSlots = 2048;  // 32 MiB of entries
  std::vector<int> slot_of_;              // DOF -> slot, -1 when not cached
  std::vector<Slot> slots_;
  Eigen::MatrixXd F_;
  Eigen::Matrix<unsigned char, Eigen::Dynamic, Eigen::Dynamic> known_;
};

// F = (K^_b^-1)_TT between the DOF T touched at this step, as one compact
// dense matrix. Between steps the trains move by a fraction of an element,
// so T changes by a few DOF: the entries between DOF touched at the
// previous step are copied over, and only the new DOF's rows are looked up
// in the cache. Compact, F stays in the processor's cache during the step;
// the cache's entries, indexed by slot, are scattered over megabytes.
class TouchedFlexibility {
 public:
  void reset(int size) {
    previous_of_dof_.assign(size, -1);
    dofs_.clear();
    F_.resize(0, 0);
  }

  // F over `slots` (this step's touched DOF, in the solver's order).
  const Eigen::MatrixXd& update(const std::vector<int>& slots, FlexibilityCache& cache) {
    const int n = static_cast<int>(slots.size());
    previous_.resize(n);
    for (int a = 0; a < n; ++a) previous_[a] = previous_of_dof_[cache.dof(slots[a])];
    next_.resize(n, n);
    for (int b = 0; b < n; ++b)
      if (previous_[b] >= 0)
        for (int a = 0; a <= b; ++a)
          if (previous_[a] >= 0) next_(a, b) = next_(b, a) = F_(previous_[a], previous_[b]);
    // A DOF that enters T (new, or touched again after a while) brings its
    // row: each pair with another entering DOF once. By partner, so that a
    // partner's column is read once for all the entering ones, which stay
    // in the processor's cache.
    entering_.clear();
    for (int e = 0; e < n; ++e)
      if (previous_[e] < 0) entering_.push_back(e);
    for (int b = 0; b < n; ++b)
      for (int e : entering_)
        if (previous_[b] >= 0 || b >= e)
          next_(e, b) = next_(b, e) = cache.entry(slots[e], slots[b]);
    for (int dof : dofs_) previous_of_dof_[dof] = -1;
    dofs_.resize(n);
    for (int a = 0; a < n; ++a) {
      dofs_[a] = cache.dof(slots[a]);
      previous_of_dof_[dofs_[a]] = a;
    }
    F_.swap(next_);  // both keep their storage from step to step
    return F_;
  }

 private:
  std::vector<int> previous_of_dof_;  // DOF -> its index in F_, -1 if not touched
  std::vector<int> dofs_;             // F_'s DOF
  Eigen::MatrixXd F_;
  std::vector<int> previous_;  // per DOF touched now: its index in F_, -1 if new
  std::vector<int> entering_;  // the DOF touched now and not at the previous step
  Eigen::MatrixXd next_;       // F being formed
};

class WoodburyCoupledSolver final : public CoupledSolver {
 public:
  WoodburyCoupledSolver(std::vector<int> reachable, std::shared_ptr<SharedStructureFactor> shared,
                        SharedStructureFactor::Source source)
      : shared_(shared ? std::move(shared) : std::make_shared<SharedStructureFactor>()),
        source_(source) {
    reachable_count_ = static_cast<int>(reachable.size());
    for (int dof : reachable) reachable_max_ = std::max(reachable_max_, dof);
    reachable_.assign(reachable_max_ + 1, false);
    for (int dof : reachable) reachable_[dof] = true;
  }

  std::string name() const override { return "direct"; }

  void prepare(const StructureBlock& block, const SparseMatrix& vehicle_effective,
               double mass_factor, double damping_factor) override {
    if (source_.rows != block.size())
      throw std::logic_error("direct: the shared factor's source is of another block");
    source_.mass_factor = mass_factor;
    source_.damping_factor = damping_factor;
    factor_ = shared_->factor(source_, [&] {
      SparseMatrix effective = block.K + mass_factor * block.M + damping_factor * block.C;
      effective.makeCompressed();
      auto made = std::make_shared<SparseCholesky>();
      if (const auto failed = made->factorize(effective))
        throw SingularBlockError(
            *failed, "direct: the structure's effective stiffness is singular at block DOF " +
                         std::to_string(*failed));
      return std::shared_ptr<const SparseCholesky>(std::move(made));
    });
    size_ = block.size();
    cache_.reset(size_, reachable_count_);
    flexibility_.reset(size_);
    step_ = 0;
    vehicle_columns_.clear();
    // A structure without a vehicle (moving loads only) has nothing to factor.
    if (vehicle_effective.rows() > 0) vehicle_.compute(vehicle_effective);
    if (vehicle_effective.rows() > 0 && vehicle_.info() != Eigen::Success)
      throw std::runtime_error(
          "direct: the vehicle's effective stiffness is not positive definite");
  }

  void solve(const std::vector<ActiveSpring>& springs, const Eigen::VectorXd& r_b,
             const Eigen::VectorXd& r_v, Eigen::VectorXd& x_b, Eigen::VectorXd& x_v) override {
    coupled_.clear();
    for (const ActiveSpring& s : springs)
      if (!s.structure_row.empty() && s.stiffness != 0.0) coupled_.push_back(&s);
    const int m = static_cast<int>(coupled_.size());
    const int nv = static_cast<int>(r_v.size());
    Eigen::VectorXd z = factor().solve_lower(r_b);
    const Eigen::VectorXd z_v = nv > 0 ? Eigen::VectorXd(vehicle_.solve(r_v)) : Eigen::VectorXd();
    if (m == 0) {
      x_b = factor().solve_lower_transposed(z);
      x_v = z_v;
      return;
    }
    ++step_;
    touch_slots();

    // U^T y0 = U^T W^T z over the touched DOF (one dot per DOF), and
    // G = U^T F U: entry by entry over the rows' few DOF (physical rows: a
    // beam element's), or as dense products when the rows are long (modal
    // rows reach every mode), whichever is cheaper.
    const int touched = static_cast<int>(touched_.size());
    const Eigen::MatrixXd& F = flexibility_.update(touched_, cache_);
    Eigen::VectorXd Wz(touched);
    for (int a = 0; a < touched; ++a) Wz(a) = cache_.column(touched_[a]).dot(z);
    Eigen::VectorXd k(m), Uy0(m);
    double entries = 0;
    for (int i = 0; i < m; ++i) {
      k(i) = coupled_[i]->stiffness;
      const SparseRow& row = coupled_[i]->structure_row;
      double sum = 0;
      for (std::size_t e = 0; e < row.index.size(); ++e) sum += row.value[e] * Wz(local_[i][e]);
      Uy0(i) = sum;
      entries += static_cast<double>(row.index.size());
    }
    Eigen::MatrixXd G(m, m);
    if (entries * entries <= static_cast<double>(touched) * touched * m) {
      for (int i = 0; i < m; ++i)
        for (int j = 0; j <= i; ++j) {
          const SparseRow& ri = coupled_[i]->structure_row;
          const SparseRow& rj = coupled_[j]->structure_row;
          double sum = 0;
          for (std::size_t e = 0; e < ri.index.size(); ++e)
            for (std::size_t f = 0; f < rj.index.size(); ++f)
              sum += ri.value[e] * rj.value[f] * F(local_[i][e], local_[j][f]);
          G(i, j) = G(j, i) = sum;
        }
    } else {
      Eigen::MatrixXd U = Eigen::MatrixXd::Zero(touched, m);
      for (int i = 0; i < m; ++i) {
        const SparseRow& row = coupled_[i]->structure_row;
        for (std::size_t e = 0; e < row.index.size(); ++e) U(local_[i][e], i) += row.value[e];
      }
      G.noalias() = U.transpose() * (F * U);
    }

    Eigen::MatrixXd E = k.asDiagonal();
    Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
    if (nv > 0) {
      // H = K^_v^-1 B column by column from the cache; B^T H and B^T z_v over
      // the few nonzeros of each contact's row.
      cache_vehicle_columns(nv);
      Eigen::MatrixXd BtH(m, m);
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) BtH(i, j) = vehicle_dot(*coupled_[i], *vehicle_column(j));
        c(i) = k(i) * vehicle_dot(*coupled_[i], z_v);
      }
      E -= k.asDiagonal() * BtH * k.asDiagonal();
    }
    const Eigen::MatrixXd I_EG = Eigen::MatrixXd::Identity(m, m) + E * G;
    const Eigen::VectorXd w = I_EG.partialPivLu().solve(E * (Uy0 + G * c));
    const Eigen::VectorXd c_minus_w = c - w;
    // x_b = P^T L^-T (z + W U (c - w)), one scatter per touched DOF.
    Eigen::VectorXd Uc = Eigen::VectorXd::Zero(touched);
    for (int i = 0; i < m; ++i) {
      const SparseRow& row = coupled_[i]->structure_row;
      for (std::size_t e = 0; e < row.index.size(); ++e)
        Uc(local_[i][e]) += row.value[e] * c_minus_w(i);
    }
    for (int a = 0; a < touched; ++a) cache_.column(touched_[a]).scatter(Uc(a), z);
    x_b = factor().solve_lower_transposed(z);
    if (nv > 0) {
      const Eigen::VectorXd Ux_b = Uy0 + G * c_minus_w;
      x_v = z_v;
      for (int i = 0; i < m; ++i) x_v += (k(i) * Ux_b(i)) * *vehicle_column(i);
    } else {
      x_v.resize(0);
    }
  }

 private:
  // The cache slots of the DOF the coupled springs' structure rows touch
  // (touched_, each once), and for every row entry its index among them.
  void touch_slots() {
    missing_.clear();
    for (const ActiveSpring* spring : coupled_)
      for (int dof : spring->structure_row.index) {
        if (dof > reachable_max_ || !reachable_[dof])
          throw std::logic_error("direct: a spring row touches a DOF outside the reachable set");
        if (!cache_.use(dof, step_) &&
            std::find(missing_.begin(), missing_.end(), dof) == missing_.end())
          missing_.push_back(dof);
      }
    if (!missing_.empty()) cache_.add(missing_, step_, factor());
    touched_.clear();
    local_.resize(coupled_.size());
    for (std::size_t i = 0; i < coupled_.size(); ++i) {
      local_[i].clear();
      for (int dof : coupled_[i]->structure_row.index) {
        const int slot = cache_.slot(dof);
        if (slot >= static_cast<int>(local_of_slot_.size())) local_of_slot_.resize(slot + 1, -1);
        if (local_of_slot_[slot] < 0) {
          local_of_slot_[slot] = static_cast<int>(touched_.size());
          touched_.push_back(slot);
        }
        local_[i].push_back(local_of_slot_[slot]);
      }
    }
    for (int slot : touched_) local_of_slot_[slot] = -1;
  }

  // sign a_i . v over the contact's row: (B^T v)_i.
  static double vehicle_dot(const ActiveSpring& s, const Eigen::VectorXd& v) {
    if (!s.vehicle_row) return 0.0;
    double sum = 0;
    for (VehicleRow::InnerIterator it(*s.vehicle_row); it; ++it)
      sum += it.value() * v(s.vehicle_offset + it.index());
    return s.sign * sum;
  }

  const Eigen::VectorXd* vehicle_column(int i) const {
    return &vehicle_columns_.at(coupled_[i]->vehicle_row);
  }

  // K^_v^-1 (sign a_i) of every coupled contact: solved when the contact
  // reaches the structure, dropped when it has left (a train passes once).
  void cache_vehicle_columns(int nv) {
    for (auto it = vehicle_columns_.begin(); it != vehicle_columns_.end();) {
      const bool coupled =
          std::any_of(coupled_.begin(), coupled_.end(),
                      [&](const ActiveSpring* s) { return s->vehicle_row == it->first; });
      it = coupled ? std::next(it) : vehicle_columns_.erase(it);
    }
    for (const ActiveSpring* s : coupled_) {
      if (vehicle_columns_.count(s->vehicle_row)) continue;
      Eigen::VectorXd b = Eigen::VectorXd::Zero(nv);
      if (s->vehicle_row)
        for (VehicleRow::InnerIterator it(*s->vehicle_row); it; ++it)
          b(s->vehicle_offset + it.index()) = s->sign * it.value();
      vehicle_columns_.emplace(s->vehicle_row, vehicle_.solve(b));
    }
  }

  std::vector<bool> reachable_;
  int reachable_max_ = -1;
  int reachable_count_ = 0;
  int size_ = 0;
  long step_ = 0;
  const SparseCholesky& factor() const { return *factor_; }
  std::shared_ptr<SharedStructureFactor> shared_;
  std::shared_ptr<const SparseCholesky> factor_;
  SharedStructureFactor::Source source_;
  FlexibilityCache cache_;
  TouchedFlexibility flexibility_;
  std::vector<int> missing_;             // DOF touched this step and not cached
  std::vector<int> touched_;             // cache slots of the DOF touched this step
  std::vector<std::vector<int>> local_;  // per coupled spring: its row's DOF among touched_
  std::vector<int> local_of_slot_;       // slot -> index in touched_ (-1 between steps)
  Eigen::SimplicialLLT<SparseMatrix> vehicle_;
  std::unordered_map<const VehicleRow*, Eigen::VectorXd> vehicle_columns_;
  std::vector<const ActiveSpring*> coupled_;
};

}  // namespace

std::unique_ptr<CoupledSolver> make_woodbury_solver(std::vector<int> reachable,
                                                    std::shared_ptr<SharedStructureFactor> shared,
                                                    SharedStructureFactor::Source source) {
  return std::make_unique<WoodburyCoupledSolver>(std::move(reachable), std::move(shared), source);
}

}  // namespace guideway
