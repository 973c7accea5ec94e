#!/usr/bin/python3
"""Writes a tiny synthetic results folder in the formats omtscan writes (sweep.json, summary.csv
as `omtscan experiment collect` lays it out, runs/<key>/{status.json, run.json, paths.csv,
reconstruction.ply}, and a scan with interval dumps), so the figure scripts can be tested in
seconds without running a scan.

    /usr/bin/python3 paper_figures/tests/make_synthetic.py OUT [--only ablation,...]
"""

import argparse
import hashlib
import itertools
import json
import math
import os
import struct
import sys

import numpy as np

SQUARE = 4.0  # the synthetic scene: a 8 x 8 m room centred on the origin


def key_of(*parts):
    return hashlib.sha1(repr(parts).encode()).hexdigest()[:16]


def write(path, text, mode="w"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(text)


def write_ply(path, rng):
    # Points on the four walls between 0.2 and 2.0 m, as reconstruction.ply stores vertices.
    n = 800
    side = rng.integers(0, 4, n)
    s = rng.uniform(-SQUARE, SQUARE, n)
    z = rng.uniform(0.2, 2.0, n)
    x = np.where(side == 0, -SQUARE, np.where(side == 1, SQUARE, s))
    y = np.where(side == 2, -SQUARE, np.where(side == 3, SQUARE, s))
    header = ("ply\nformat binary_little_endian 1.0\ncomment omtscan reconstruction\n"
              f"element vertex {n}\nproperty float x\nproperty float y\nproperty float z\n"
              "property float nx\nproperty float ny\nproperty float nz\n"
              "element face 0\nproperty list uchar int vertex_indices\nend_header\n").encode()
    body = np.stack([x, y, z, np.zeros(n), np.zeros(n), np.ones(n)], axis=1).astype("<f4").tobytes()
    write(path, header + body, "wb")


def fake_run(method, scene, robots, seed, labels):
    """Metrics that depend smoothly on the inputs (so the plots have something to show)."""
    rng = np.random.default_rng(int(key_of(method, scene, robots, seed, sorted(labels.items()))[:8], 16))
    quality = {"full": 1.0, "ub": 1.05, "grd": 0.8, "seg": 0.85}.get(method, 0.92)
    kappa = float(labels.get("tasks.kappa", 6))
    threshold = float(labels.get("loop.termination_threshold", 1.5))
    n_int = 6 + int(rng.integers(0, 4))
    frames_per = 20 * robots
    final_c = min(95.0, 60 + 25 * quality + 3 * math.log(robots) - 2 * threshold + rng.normal(0, 1.5))
    timeline, intervals = [], []
    for i in range(n_int):
        f = (i + 1) * frames_per + int(rng.integers(0, 5))
        c = final_c * (1 - math.exp(-2.5 * (i + 1) / n_int))
        timeline.append({"interval": i, "t": 10.0 * (i + 1), "frames": f, "completeness_pct": c,
                         "accuracy_m": 0.002 + 0.001 * rng.random(),
                         "accuracy_rms_m": 0.004 + 0.002 * rng.random()})
        stages = {"maps": 1.0, "tasks": 5 * kappa, "assign": 2 * kappa * robots, "route": 0.5 * kappa,
                  "smooth": 8.0 * robots}
        stages["total"] = sum(stages.values())
        k = int(kappa * robots)
        intervals.append({"index": i, "t_start": 10.0 * i, "t_end": 10.0 * (i + 1), "tasks": k,
                          "assigned": int(0.8 * k), "planning_ms": stages, "active_robots": robots,
                          "tasks_per_robot": [k // robots] * robots, "frames_total": f, "unreachable": 0,
                          "importance_sum": 100.0, "fallbacks": [], "notes": []})
    lengths = list(rng.uniform(20, 30, robots) / quality)
    energy = float(sum(lengths))
    area = 60.0
    cov = float(np.std(lengths) / np.mean(lengths)) if robots > 1 else 0.0
    metrics = {
        "completeness_pct": final_c, "completeness_all_pct": final_c * 0.8, "accuracy_m": timeline[-1]["accuracy_m"],
        "accuracy_rms_m": timeline[-1]["accuracy_rms_m"],
        "energy_m": energy, "energy_per_m2": energy / area, "load_balance_cov": cov, "frames": timeline[-1]["frames"],
        "sim_time_s": 10.0 * n_int, "wall_time_s": 2.0 + rng.random(), "intervals": n_int,
        "interval_duration_s_mean": 10.0, "collisions": 0, "fallbacks": 0, "stale_events": 0,
        "planning_time_ms_mean": float(np.mean([e["planning_ms"]["total"] for e in intervals])),
        "planning_time_ms_max": float(max(e["planning_ms"]["total"] for e in intervals)),
        "omt_objective_mean": 50.0 * robots + 2.0 * float(labels.get("assignment.delta", 1.0)) + rng.normal(0, 2),
        "omt_objective_intervals": n_int, "termination_reason": "no task above threshold",
        # Where the metres went: shares of the drive that sum to it.
        "waste_taken_m": 0.5 * energy, "waste_abandoned_m": 0.2 * energy, "waste_revisit_m": 0.25 * energy,
        "waste_other_m": 0.05 * energy, "views_planned": 10 * n_int, "views_taken": 7 * n_int,
        "views_abandoned": 3 * n_int, "idle_robot_s": 5.0 * robots,
    }
    starts = [[0.3 * r, 0.0, 0.0] for r in range(robots)]
    run = {"status": "complete", "method": method, "seed": seed, "metrics": metrics, "timeline": timeline,
           "intervals": intervals, "scene": {"spec": scene, "name": scene, "area_m2": area, "triangles": 12},
           "robots": {"count": robots, "starts": starts, "path_length_m": lengths,
                      "frames": [timeline[-1]["frames"] // robots] * robots},
           "termination": {"reason": "no task above threshold", "detail": ""}, "events": [],
           "waste": {"completeness_per_metre": [[0.0, 0.0]] + [
               [energy * (i + 1) / n_int, t["completeness_pct"] / final_c] for i, t in enumerate(timeline)]}}
    # paths.csv: each robot circles the room at its own radius
    lines = ["t,robot,x,y,yaw"]
    for r in range(robots):
        rad = 1.0 + 2.5 * (r + 1) / (robots + 1)
        for j in range(60):
            a = 2 * math.pi * j / 60 + r
            lines.append(f"{j * 1.0:.3f},{r},{rad * math.cos(a):.4f},{rad * math.sin(a):.4f},{a:.4f}")
    return run, "\n".join(lines) + "\n", rng


def csv_field(s):
    s = str(s)
    if any(c in s for c in ',"\n'):
        return '"' + s.replace('"', '""') + '"'
    return s


def flatten(d, prefix, out):
    for k, v in d.items():
        kk = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            flatten(v, kk, out)
        elif isinstance(v, list):
            continue
        elif isinstance(v, bool):
            out[kk] = "true" if v else "false"
        else:
            out[kk] = f"{v}"


def write_sweep(root, name, methods, scenes, robots, seeds, grid=None, fail_first=False):
    grid = grid or {}
    folder = os.path.join(root, name)
    combos = [dict(zip(grid, vals)) for vals in itertools.product(*grid.values())] if grid else [{}]
    runs, rows = [], []
    label_keys = sorted(grid)
    for m, sc, r, labels, sd in itertools.product(methods, scenes, robots, combos, seeds):
        labels = {k: str(v).lower() if isinstance(v, bool) else str(v) for k, v in labels.items()}
        key = key_of(name, m, sc, r, sd, sorted(labels.items()))
        spec = {"method": m, "scene": sc, "robots": r, "seed": sd, "labels": labels,
                "overrides": [f"{k}={v}" for k, v in labels.items()]}
        runs.append({"key": key, "spec": spec})
        d = os.path.join(folder, "runs", key)
        if fail_first and len(rows) == 0:
            write(os.path.join(d, "status.json"), json.dumps({"key": key, "status": "failed", "reason": "exit code 2"}))
            rows.append((key, m, sc, r, sd, labels, "failed", "exit code 2", {}))
            continue
        run, paths, rng = fake_run(m, sc, r, sd, labels)
        write(os.path.join(d, "run.json"), json.dumps(run, indent=1))
        write(os.path.join(d, "paths.csv"), paths)
        write(os.path.join(d, "status.json"), json.dumps({"key": key, "status": "ok", "reason": ""}))
        write_ply(os.path.join(d, "reconstruction.ply"), rng)
        flat = {}
        flatten(run["metrics"], "", flat)
        flatten(run["scene"], "scene", flat)
        rows.append((key, m, sc, r, sd, labels, "ok", "", flat))
    write(os.path.join(folder, "sweep.json"),
          json.dumps({"sweep": name, "profile": "synthetic", "timeout_s": 60, "runs": runs}, indent=1))
    metric_keys = sorted({k for row in rows for k in row[8]})
    out = ["key,method,scene,robots,seed" + "".join("," + csv_field(k) for k in label_keys) + ",status,reason"
           + "".join("," + csv_field(k) for k in metric_keys)]
    for key, m, sc, r, sd, labels, st, reason, flat in rows:
        out.append(f"{key},{csv_field(m)},{csv_field(sc)},{r},{sd}" + "".join("," + csv_field(labels.get(k, ""))
                                                                        for k in label_keys)
                   + f",{st},{csv_field(reason)}" + "".join("," + csv_field(flat.get(k, "")) for k in metric_keys))
    write(os.path.join(folder, "summary.csv"), "\n".join(out) + "\n")


def grid_csv(a, fmt):
    return "\n".join(",".join(fmt(v) for v in row) for row in a) + "\n"


def write_dump(root):
    """A 2-robot scan with 5 interval dumps, the layout of experiments/episode_outputs.cpp."""
    folder = os.path.join(root, "interval_dump")
    run, paths, rng = fake_run("full", "builtin:synthetic", 2, 1, {})
    write(os.path.join(folder, "run.json"), json.dumps(run))
    write(os.path.join(folder, "paths.csv"), paths)
    res, w, h = 0.1, 90, 90
    origin = [-4.5, -4.5]
    yy, xx = np.mgrid[0:h, 0:w]
    cx, cy = origin[0] + (xx + 0.5) * res, origin[1] + (yy + 0.5) * res
    wall = (np.abs(cx) > SQUARE - 0.1) | (np.abs(cy) > SQUARE - 0.1)
    for i in range(5):
        d = os.path.join(folder, "intervals", f"{i:03d}")
        seen = np.hypot(cx, cy) < 1.5 + 0.8 * i
        floor = np.where(seen, np.where(wall, 2, 1), 0)
        write(os.path.join(d, "floor.csv"), grid_csv(floor, str))
        slices = []
        for q in range(4):
            yaw = q * math.pi / 2
            v = np.clip(np.cos(np.arctan2(-cy, -cx) - yaw), 0, 1) * seen
            name = f"validness_{q * 90:03d}.csv"
            write(os.path.join(d, name), grid_csv(v, lambda x: f"{x:.3f}"))
            slices.append({"file": name, "yaw_deg": q * 90, "bin": q * 18})
        geom = {"origin": origin, "resolution": res, "width": w, "height": h}
        write(os.path.join(d, "meta.json"), json.dumps({"interval": i, "t_start": 10.0 * i, "frames": 40 * i,
                                                        "floor_geometry": geom, "validness_geometry": geom,
                                                        "floor_states": ["unknown", "free", "occupied"],
                                                        "validness": slices}))
        tasks = ["task,x,y,theta,importance,validness,robot"]
        routes = ["robot,kind,seq,x,y"]
        for k in range(8):
            a = 2 * math.pi * k / 8 + 0.3 * i
            tasks.append(f"{k},{2.5 * math.cos(a)},{2.5 * math.sin(a)},{a},{10 + 5 * k},1,{k % 3 - 1 if k < 6 else k % 2}")
        for r in range(2):
            for j in range(10):
                a = math.pi * r + 0.3 * j
                routes.append(f"{r},raw,{j},{2 * math.cos(a)},{2 * math.sin(a)}")
                routes.append(f"{r},smooth,{j},{1.9 * math.cos(a)},{1.9 * math.sin(a)}")
        write(os.path.join(d, "tasks.csv"), "\n".join(tasks) + "\n")
        write(os.path.join(d, "routes.csv"), "\n".join(routes) + "\n")


SWEEPS = {
    "ablation": dict(methods=["full", "no_tv", "no_tsp", "no_lloyd", "no_refine", "no_po"], scenes=["builtin:a"],
                     robots=[2, 4], seeds=[1, 2], fail_first=True),
    "comparison": dict(methods=["full", "grd", "seg", "mtsp", "amtsp", "ub"], scenes=["builtin:a"], robots=[2, 4],
                       seeds=[1, 2]),
    "kappa": dict(methods=["full"], scenes=["builtin:a"], robots=[3], seeds=[1], grid={"tasks.kappa": [2, 6, 12]}),
    "delta": dict(methods=["full"], scenes=["builtin:a"], robots=[3], seeds=[1], grid={"assignment.delta": [0.5, 1, 2]}),
    "robot_count": dict(methods=["full"], scenes=["builtin:narrow_cross", "builtin:empty_square"], robots=[1, 4, 10],
                        seeds=[1]),
    "diminishing_returns": dict(methods=["full", "mtsp", "seg", "grd"], scenes=["builtin:a"], robots=[1, 5, 9],
                                seeds=[1]),
    "termination": dict(methods=["full"], scenes=["apartment:1001:35"], robots=[2], seeds=[1],
                        grid={"loop.termination_threshold": [0.5, 1.5, 3.0]}),
    "initialisations": dict(methods=["full"], scenes=["apartment:1001:35"], robots=[3], seeds=[1, 2, 3, 4, 5]),
    "gallery": dict(methods=["full", "grd", "seg", "mtsp", "amtsp"], scenes=["builtin:a", "/x/worlds/house.world"],
                    robots=[3], seeds=[1]),
    "refinement": dict(methods=["full"], scenes=["apartment:1001:35"], robots=[3, 6], seeds=[1],
                       grid={"assignment.refine": [True, False]}),
    "timing": dict(methods=["full"], scenes=["builtin:a", "apartment:1001:35"], robots=[2, 4], seeds=[1]),
    "four_scenes": dict(methods=["full"], scenes=["builtin:a", "/x/worlds/house.world"], robots=[3, 6], seeds=[1]),
    "eleven_methods": dict(methods=["full", "no_tv", "no_tsp", "no_lloyd", "no_refine", "no_po", "grd", "seg", "mtsp",
                                    "amtsp", "ub"], scenes=["builtin:a", "/x/worlds/house.world"], robots=[6],
                           seeds=[1, 2]),
}


def make(root, only=None):
    os.makedirs(root, exist_ok=True)
    for name, kw in SWEEPS.items():
        if only is None or name in only:
            write_sweep(root, name, **kw)
    if only is None or "interval_dump" in only:
        write_dump(root)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--only")
    a = ap.parse_args()
    make(a.out, set(a.only.split(",")) if a.only else None)
    print(a.out)
    sys.exit(0)
