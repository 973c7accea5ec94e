"""Path pictures: Fig. 10 (with and without clustering refinement), Fig. 13 (paths per robot
count), Fig. 17 (5 initialisations) and Fig. 18 (gallery of scenes x methods). Each panel is one
run: its reconstructed surfaces (reconstruction.ply, top view) in grey and the driven paths
(paths.csv) in the robots' colours, start circles hollow, end dots filled."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import common as C


def first_run(rows):
    """The run of a cell: lowest seed (the same start positions across a row)."""
    if rows.empty:
        return None
    return rows.sort_values("seed").iloc[0]


def row_extent(sweep, row):
    """(x0, x1, y0, y1) that holds every panel of a row (one scene): the union of the runs'
    reconstructions and driven paths, so that the panels of a scene line up; None without data."""
    boxes = []
    for c in row:
        if c is None:
            continue
        folder = sweep.run_dir(c["key"])
        img = C.reconstruction_image(folder)
        if img is not None:
            boxes.append(img[1])
        paths = C.read_paths(folder)
        if paths is not None and len(paths):
            boxes.append((paths["x"].min() - 0.3, paths["x"].max() + 0.3, paths["y"].min() - 0.3, paths["y"].max() + 0.3))
    if not boxes:
        return None
    b = np.array(boxes, dtype=float)
    return float(b[:, 0].min()), float(b[:, 1].max()), float(b[:, 2].min()), float(b[:, 3].max())


def panel_grid(ctx, out, sweep, cells, row_labels, col_labels, name, title, size=2.6):
    """cells[i][j] is a summary row or None; draws one picture per cell, every panel of a row on the
    row's common extent."""
    nr, nc = len(row_labels), len(col_labels)
    extents = [row_extent(sweep, row) for row in cells]
    aspects = [1.0 if e is None else float(np.clip((e[3] - e[2]) / max(e[1] - e[0], 1e-6), 0.4, 2.5)) for e in extents]
    heights = [size * a + 0.6 for a in aspects]
    fig, axes = plt.subplots(nr, nc, figsize=(size * nc, sum(heights) + 0.4), squeeze=False,
                             gridspec_kw={"height_ratios": heights})
    for i in range(nr):
        for j in range(nc):
            ax = axes[i][j]
            row = cells[i][j]
            if row is None:
                ax.axis("off")
                ax.text(0.5, 0.5, "no run", ha="center", va="center", transform=ax.transAxes, color="#888")
                continue
            C.draw_run_paths(ax, sweep.run_dir(row["key"]), title=C.metrics_line(row))
            if extents[i] is not None:
                ax.set_xlim(extents[i][0], extents[i][1])
                ax.set_ylim(extents[i][2], extents[i][3])
            if j == 0:
                ax.set_ylabel(row_labels[i], fontsize=8)
            if i == 0:
                ax.text(0.5, 1.16, col_labels[j], ha="center", va="bottom", transform=ax.transAxes, fontsize=9,
                        fontweight="bold")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    out.figure(fig, name)


def fig10(ctx, out):
    s = ctx.sweep("refinement")
    runs = s.require(2)
    if "assignment.refine" not in runs.columns:
        raise C.Skip("the refinement sweep has no assignment.refine grid")
    scene = sorted(runs["scene"].unique())[0]
    runs = runs[runs["scene"] == scene]
    refine = runs["assignment.refine"].astype(str).str.lower()
    counts = sorted(runs["robots"].unique())
    cols = [("true", "with refinement"), ("false", "without refinement")]
    cells = [[first_run(runs[(runs["robots"] == r) & (refine == v)]) for v, _ in cols] for r in counts]
    panel_grid(ctx, out, s, cells, [f"{r} robots" for r in counts], [c for _, c in cols], "fig10_refinement",
               f"Fig. 10 - paths with and without clustering refinement, {C.scene_label(scene)} ({s.note()})", 3.2)


def fig13_paths(ctx, out):
    s = ctx.sweep("robot_count")
    runs = s.require(2)
    scenes = sorted(runs["scene"].unique())
    counts = sorted(runs["robots"].unique())
    if len(counts) > 6:  # keep the picture readable: 1, 2, 4, 6, 8, 10 of 1-10
        keep = [c for c in counts if c in (1, 2, 4, 6, 8, 10)] or counts[:: max(1, len(counts) // 6)]
        counts = keep
    cells = [[first_run(runs[(runs["scene"] == sc) & (runs["robots"] == r)]) for r in counts] for sc in scenes]
    panel_grid(ctx, out, s, cells, [C.scene_label(x) for x in scenes], [f"{r} robot{'s' if r > 1 else ''}" for r in counts],
               "fig13_robot_count_paths", f"Fig. 13 - paths for different robot counts ({s.note()})")


def fig17(ctx, out):
    s = ctx.sweep("initialisations")
    runs = s.require(2)
    scene = sorted(runs["scene"].unique())[0]
    r = sorted(runs["robots"].unique())[0]
    rows = runs[(runs["scene"] == scene) & (runs["robots"] == r)].sort_values("seed")
    seeds = list(rows["seed"])[:5]
    cells = [[rows[rows["seed"] == sd].iloc[0] for sd in seeds]]
    c = pd.to_numeric(rows["completeness_pct"], errors="coerce")
    e = pd.to_numeric(rows["energy_m"], errors="coerce")
    panel_grid(ctx, out, s, cells, [f"{r} robots"], [f"seed {sd}" for sd in seeds], "fig17_initialisations",
               f"Fig. 17 - {len(seeds)} random initialisations, {C.scene_label(scene)}: completeness "
               f"{c.mean():.1f} ± {c.std(ddof=0):.1f} %, energy {e.mean():.0f} ± {e.std(ddof=0):.0f} m ({s.note()})", 2.8)


def fig18(ctx, out):
    s = ctx.sweep("gallery")
    runs = s.require(2)
    scenes = sorted(runs["scene"].unique())
    methods = sorted(runs["method"].unique(), key=C.method_sort_key)
    cells = [[first_run(runs[(runs["scene"] == sc) & (runs["method"] == m)]) for m in methods] for sc in scenes]
    r = ", ".join(str(x) for x in sorted(runs["robots"].unique()))
    panel_grid(ctx, out, s, cells, [C.scene_label(x) for x in scenes], [C.label(m) for m in methods], "fig18_gallery",
               f"Fig. 18 - path gallery, {r} robots, same seed ({s.note()})")


FIGURES_EARLY = [("fig10_refinement", fig10)]
FIGURES_13 = [("fig13_robot_count_paths", fig13_paths)]
FIGURES_LATE = [("fig17_initialisations", fig17), ("fig18_gallery", fig18)]
