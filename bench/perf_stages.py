#!/usr/bin/python3
"""Groups a perf profile of one `omtscan scan` by stage (issue 22): self time per symbol, summed
over the patterns below, first match wins. Usage:
  perf record -e cpu-clock -F 999 -o perf.data omtscan scan --scene builtin:suncg1_like --method full --robots 3 --seed 1 --out OUT
  /usr/bin/python3 bench/perf_stages.py perf.data
Self time is what a function itself ran, so work done on TBB worker threads is counted where it
runs, whatever thread started it."""
import re, subprocess, sys
from collections import OrderedDict

STAGES = OrderedDict([
    ("map derivation (validness map)", [r"ValidnessMap::", r"validness_phi", r"validness_psi", r"project_floor", r"unpack_cells", r"dt1d", r"label_components"]),
    ("fusion (TSDF, occupancy)", [r"TsdfVolume::integrate", r"TsdfVolume::find_block", r"TsdfVolume::voxel\b",
                                  r"TsdfVolume::max_weight_in", r"TsdfVolume::genuine_crossing", r"OccupancyMap::",
                                  r"octomap::", r"ScanState::", r"drop_edge_pixels", r"ScanMaps::", r"TsdfVolume::block", r"TsdfVolume::get_block", r"TsdfVolume::surface_normal"]),
    ("teammate filter", [r"teammate", r"ray_body_distance", r"TeammateBody"]),
    ("metrics (completeness, accuracy)", [r"covered_area_fraction", r"covered_fraction", r"has_point_within",
                                          r"spatial_cell_key", r"NearPointIndex", r"SurfaceDistanceCache",
                                          r"TsdfVolume::surface_positions", r"TsdfVolume::collect_over_blocks",
                                          r"TsdfVolume::surface_points", r"RayCaster::nearest", r"closest_point_on_triangle",
                                          r"surface_distances", r"reconstruction_quality", r"_Map_base<unsigned long"]),
    ("sensing (depth camera, lidar)", [r"add_depth_noise", r"DepthCamera::", r"render", r"RayCaster::cast", r"range_sweep",
                                       r"NormalStream", r"rtc", r"embree", r"sincos", r"RayCaster::"]),
    ("planning: tasks", [r"search_views", r"view_importance", r"walk_voxels", r"voxel_visible", r"in_frustum", r"seed",
                         r"ViewsTaskSource", r"frontier", r"worse", r"keep_views"]),
    ("planning: geodesics, assignment, routing", [r"geodesic", r"Geodesic", r"Dijkstra", r"lloyd", r"Lloyd", r"christofides",
                                                  r"two_opt", r"or_opt", r"Hungarian", r"assign", r"route", r"Sequencer"]),
    ("planning: smoothing, coordination", [r"Ipopt", r"ipopt", r"Smooth", r"smooth", r"camera_trajectory", r"Coordinat",
                                           r"reservation", r"Mumps", r"dmumps", r"MUMPS", r"blas", r"lapack"]),
    ("simulation stepping, safety, collisions", [r"SimRobot::", r"SimTeam::", r"step_all", r"SafetyLayer", r"blocking_hit",
                                                  r"disc_clear", r"overlap", r"collid", r"ScanLoop::"]),
    ("output (mesh, files, pictures)", [r"TsdfVolume::mesh", r"write_", r"png", r"cairo", r"deflate", r"json", r"fmt::"]),
    ("math library", [r"hypot", r"__ieee754", r"acos", r"atan2", r"exp"]),
    ("allocation, threads, kernel", [r"malloc", r"free", r"memcpy", r"memmove", r"memset", r"operator new", r"tbb::",
                                     r"sched_yield", r"\[k\]", r"pthread", r"_int_"]),
])

def main():
    data = sys.argv[1] if len(sys.argv) > 1 else "perf.data"
    out = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "symbol", "--stdio", "-g", "none"],
                         capture_output=True, text=True, check=True).stdout
    totals = OrderedDict((k, 0.0) for k in STAGES)
    other, top_other = 0.0, []
    for line in out.splitlines():
        m = re.match(r"\s*([0-9.]+)%\s+(.*)$", line)
        if not m:
            continue
        pct, sym = float(m.group(1)), m.group(2)
        for stage, pats in STAGES.items():
            if any(re.search(p, sym) for p in pats):
                totals[stage] += pct
                break
        else:
            other += pct
            top_other.append((pct, sym.strip()[:90]))
    print("| stage | share of CPU samples |\n|---|---|")
    for k, v in totals.items():
        print(f"| {k} | {v:.1f} % |")
    print(f"| other | {other:.1f} % |")
    if "-v" in sys.argv:
        for p, s in sorted(top_other, reverse=True)[:15]:
            print(f"  other: {p:.2f} % {s}")

if __name__ == "__main__":
    main()
