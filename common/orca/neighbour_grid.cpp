#include "common/orca/neighbour_grid.h"

#include <algorithm>
#include <cmath>

namespace corca {

NeighbourGrid::NeighbourGrid(double width, double height, double bucketSize)
    : bucketSize_(bucketSize),
      columns_(std::max(1, static_cast<int>(std::ceil(width / bucketSize)))),
      rows_(std::max(1, static_cast<int>(std::ceil(height / bucketSize)))) {}

int NeighbourGrid::bucketOf(const Vec2& p) const {
  // Positions off the map (which only a bug produces) are clamped to the border buckets.
  const int bx = std::clamp(floorToInt(p.x() / bucketSize_), 0, columns_ - 1);
  const int by = std::clamp(floorToInt(p.y() / bucketSize_), 0, rows_ - 1);
  return by * columns_ + bx;
}

void NeighbourGrid::rebuild(const std::vector<Vec2>& positions) {
  positions_ = positions;
  bucketStart_.assign(static_cast<std::size_t>(columns_ * rows_) + 1, 0);
  for (const Vec2& p : positions_) ++bucketStart_[static_cast<std::size_t>(bucketOf(p)) + 1];
  for (std::size_t b = 1; b < bucketStart_.size(); ++b) bucketStart_[b] += bucketStart_[b - 1];
  slots_.assign(positions_.size(), 0);
  std::vector<int> fill(bucketStart_.begin(), bucketStart_.end() - 1);
  for (int i = 0; i < static_cast<int>(positions_.size()); ++i) {
    slots_[static_cast<std::size_t>(fill[static_cast<std::size_t>(bucketOf(positions_[i]))]++)] = i;
  }
}

void NeighbourGrid::query(const Vec2& p, double range, int self, std::vector<int>& out) const {
  out.clear();
  const double rangeSq = range * range;
  const int span = std::max(1, static_cast<int>(std::ceil(range / bucketSize_)));
  const int home = bucketOf(p);
  const int hx = home % columns_;
  const int hy = home / columns_;
  for (int by = std::max(0, hy - span); by <= std::min(rows_ - 1, hy + span); ++by) {
    for (int bx = std::max(0, hx - span); bx <= std::min(columns_ - 1, hx + span); ++bx) {
      const int b = by * columns_ + bx;
      for (int k = bucketStart_[static_cast<std::size_t>(b)];
           k < bucketStart_[static_cast<std::size_t>(b) + 1]; ++k) {
        const int slot = slots_[static_cast<std::size_t>(k)];
        if (slot != self && absSq(positions_[static_cast<std::size_t>(slot)] - p) < rangeSq)
          out.push_back(slot);
      }
    }
  }
}

}  // namespace corca
