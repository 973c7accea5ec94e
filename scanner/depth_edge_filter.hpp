// Mixed ("flying") pixels at depth edges. A depth camera's pixel straddling an edge returns a
// depth between the near and the far surface (the simulator's sub-pixel resampling does the same
// by bilinear interpolation), a point floating in free space behind the edge. Seen obliquely
// through a doorway from many views, such points fill the opening with occupied voxels and the
// floor projection closes the door. The usual remedy, applied before fusion: drop every pixel
// whose depth differs from a valid 8-neighbour's by more than a fraction of the nearer of the two.
// The true edge pixels beside a jump go too (one pixel on each side).
#pragma once

#include <vector>

namespace omtscan {

/// Sets to 0 ("no return") every pixel of the row-major `depth` (width x height, 0 = none) with a
/// valid 8-neighbour q such that |d_p - d_q| > max_jump * min(d_p, d_q). Returns how many pixels
/// it dropped. `max_jump <= 0` keeps everything.
int drop_edge_pixels(std::vector<float>& depth, int width, int height, double max_jump);

}  // namespace omtscan
