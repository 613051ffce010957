// The factors of K^_b = K_b + mass_factor M_b + damping_factor C_b, shared by
// the direct solvers of every analysis on one structure set-up: an
// interaction and its moving-load comparison, and the runs of a sweep or of
// a study's grid point, which step with the same matrix whenever their time
// step is the same (the seed example's is 1 ms at every speed from 100 to
// 600 km/h). The first solver that asks for a factor computes it; the next
// ones, in any thread, reuse it.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "guideway/solvers/sparse_cholesky.hpp"

namespace guideway {

class SharedStructureFactor {
 public:
  // What a factor was built from (the caller's choice: the structure, its
  // damping and basis, and the step's factors). Equal sources, equal factors.
  struct Source {
    const void* structure = nullptr;
    const void* modes = nullptr;  // the modal basis (modal strategy), else null
    double alpha = 0, beta = 0, modal_damping_ratio = -1;
    double mass_factor = 0, damping_factor = 0;
    int rows = 0;
    bool operator==(const Source&) const = default;
  };

  // The factor for `source`: one kept, else `factorize()`'s (which may throw:
  // nothing is then kept). Callers asking for the same source meanwhile wait
  // for it instead of factoring it again.
  std::shared_ptr<const SparseCholesky> factor(
      const Source& source,
      const std::function<std::shared_ptr<const SparseCholesky>()>& factorize);
  // How many factors were computed (the others were reused).
  int factorizations() const { return factorizations_; }

 private:
  // A sweep's runs at two time steps may overlap; more factors than this are
  // dropped, the one asked for longest ago first, once no solver holds it.
  static constexpr std::size_t kKept = 4;
  std::mutex mutex_;
  std::vector<std::pair<Source, std::shared_ptr<const SparseCholesky>>> kept_;  // newest last
  int factorizations_ = 0;
};

}  // namespace guideway
