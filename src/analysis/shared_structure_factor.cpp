#include "guideway/analysis/shared_structure_factor.hpp"

#include <algorithm>

namespace guideway {

std::shared_ptr<const SparseCholesky> SharedStructureFactor::factor(
    const Source& source, const std::function<std::shared_ptr<const SparseCholesky>()>& factorize) {
  // Held while factoring: a second run of the same step waits for the factor
  // rather than computing it again (the runs of a sweep start together).
  const std::lock_guard lock(mutex_);
  const auto same = [&](const auto& kept) { return kept.first == source; };
  if (const auto found = std::find_if(kept_.begin(), kept_.end(), same); found != kept_.end()) {
    auto entry = std::move(*found);
    kept_.erase(found);
    kept_.push_back(std::move(entry));
    return kept_.back().second;
  }
  std::shared_ptr<const SparseCholesky> made = factorize();
  ++factorizations_;
  if (kept_.size() >= kKept) {
    const auto unused = std::find_if(kept_.begin(), kept_.end(),
                                     [](const auto& kept) { return kept.second.use_count() == 1; });
    if (unused != kept_.end()) kept_.erase(unused);
  }
  kept_.emplace_back(source, made);
  return made;
}

}  // namespace guideway
