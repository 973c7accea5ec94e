#include "scanner/mapping/depth_edge_filter.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/error.hpp"
#include "scanner/mapping/depth_frame.hpp"

namespace omtscan {

int drop_edge_pixels(std::vector<float>& depth, int width, int height, double max_jump) {
  if (width < 0 || height < 0 ||
      depth.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw InvalidArgument("drop_edge_pixels: depth.size() must be width x height");
  }
  if (!(max_jump > 0.0)) return 0;
  // Decide on the unfiltered image, then drop: the result does not depend on the scan order.
  std::vector<char> drop(depth.size(), 0);
  const auto at = [&](int u, int v) { return depth[static_cast<std::size_t>(v) * width + u]; };
  // Rows on both cores: each decides on the unfiltered image alone.
  std::vector<int> row_dropped(static_cast<std::size_t>(height), 0);
  tbb::parallel_for(0, height, [&](int v) {
    for (int u = 0; u < width; ++u) {
      const float d = at(u, v);
      if (!(d > 0.0f)) continue;
      bool nearer = false, farther = false;
      for (int dv = -1; dv <= 1 && !(nearer && farther); ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int nu = u + du, nv = v + dv;
          if ((du == 0 && dv == 0) || nu < 0 || nv < 0 || nu >= width || nv >= height) continue;
          const float q = at(nu, nv);
          if (q < 0.0f) continue;  // dropped before
          if (!(q > 0.0f)) {
            farther = true;  // no return: beyond the range (or nothing there)
          } else if (std::abs(d - q) > max_jump * std::min(d, q)) {
            (q < d ? nearer : farther) = true;
          }
        }
      }
      if (nearer && farther) {
        drop[static_cast<std::size_t>(v) * width + u] = 1;
        ++row_dropped[static_cast<std::size_t>(v)];
      }
    }
  });
  int dropped = 0;
  for (int n : row_dropped) dropped += n;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (drop[i]) depth[i] = kDroppedDepth;
  }
  return dropped;
}

}  // namespace omtscan
