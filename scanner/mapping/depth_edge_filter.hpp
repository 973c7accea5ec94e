// Mixed ("flying") pixels at depth edges. A depth camera's pixel straddling an edge returns a
// depth between the near and the far surface (the simulator's sub-pixel resampling does the same
// by bilinear interpolation), a point floating in free space behind the edge. Seen obliquely
// through a doorway from many views, such points fill the opening with occupied voxels and the
// floor projection closes the door. Applied before fusion: drop every pixel that lies between its
// neighbours, i.e. has an 8-neighbour nearer and another farther by more than a fraction of the
// nearer depth of each pair (a neighbour without a return counts as farther: it is beyond the
// range). A true edge pixel has a jump on one side only and is kept, so silhouettes are still
// fused.
#pragma once

#include <vector>

namespace omtscan {

/// Sets to kDroppedDepth (not fused: a dropped pixel must not clear space along its ray as "no
/// return" would) every pixel p of the row-major `depth` (width x height, 0 = none) with
/// 8-neighbours q, r such that d_q < d_p and d_r > d_p (or r has no return), each differing from
/// d_p by more than max_jump * min(d_p, d_q or d_r). Decided on the input image; returns how many
/// pixels it dropped. `max_jump <= 0` keeps everything.
int drop_edge_pixels(std::vector<float>& depth, int width, int height, double max_jump);

}  // namespace omtscan
