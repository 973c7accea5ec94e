"""Figs. 4, 5, 8 and 9 from one scan's interval dumps (`omtscan scan --dump-intervals`):
the map as scanning proceeds, validness at four yaw angles, one interval's tasks -> assignment ->
smoothed paths, and the paths over successive intervals."""

import json
import os

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.colors import ListedColormap

import common as C

FLOOR_CMAP = ListedColormap(["#c9d3e0", "#ffffff", "#3a3a3a"])  # unknown, free, occupied


class Dump:
    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "run.json")) as f:
            self.run = json.load(f)
        root = os.path.join(folder, "intervals")
        self.indices = sorted(int(d) for d in os.listdir(root) if d.isdigit()
                              and os.path.isfile(os.path.join(root, d, "meta.json")))
        self.root = root
        self.paths = C.read_paths(folder)
        self.timeline = {int(e["interval"]): e for e in self.run.get("timeline", [])}

    def dir(self, i):
        return os.path.join(self.root, f"{i:03d}")

    def meta(self, i):
        with open(os.path.join(self.dir(i), "meta.json")) as f:
            return json.load(f)

    def grid(self, i, name, geometry_key):
        m = self.meta(i)
        g = m[geometry_key]
        a = np.loadtxt(os.path.join(self.dir(i), name), delimiter=",", ndmin=2)
        x0, y0 = g["origin"]
        r = g["resolution"]
        return a, (x0, x0 + g["width"] * r, y0, y0 + g["height"] * r)

    def floor(self, i):
        return self.grid(i, "floor.csv", "floor_geometry")

    def tasks(self, i):
        p = os.path.join(self.dir(i), "tasks.csv")
        return pd.read_csv(p) if os.path.getsize(p) > 0 else pd.DataFrame()

    def routes(self, i):
        return pd.read_csv(os.path.join(self.dir(i), "routes.csv"))

    def t_start(self, i):
        return float(self.meta(i).get("t_start", 0.0))

    def driven_until(self, t):
        if self.paths is None:
            return None
        return self.paths[self.paths["t"] <= t + 1e-9]

    def title(self, i):
        e = self.timeline.get(i)
        s = f"interval {i}, t = {self.t_start(i):.0f} s"
        if e is not None:
            s += f"\ncompleteness {e['completeness_pct']:.0f}% after it"
        return s


def pick_dump(ctx):
    if ctx.dump is not None:
        return ctx.dump
    runs = C.find_dump_runs(ctx.results)
    if not runs:
        raise C.Skip("no scan with interval dumps in the results "
                     "(run `omtscan scan ... --dump-intervals --out RESULTS/interval_dump`)")
    d = Dump(runs[0])
    if len(d.indices) < 2:
        raise C.Skip(f"{runs[0]} has {len(d.indices)} interval dumps (needs 2)")
    ctx.dump = d
    return d


def union_extent(dump, indices):
    e = np.array([dump.floor(i)[1] for i in indices])
    return e[:, 0].min(), e[:, 1].max(), e[:, 2].min(), e[:, 3].max()


def set_extent(axes, ext):
    for ax in np.atleast_1d(axes):
        ax.set_xlim(ext[0], ext[1])
        ax.set_ylim(ext[2], ext[3])


def draw_floor(ax, dump, i):
    a, ext = dump.floor(i)
    ax.set_facecolor(FLOOR_CMAP.colors[0])  # beyond the map's extent: unknown
    ax.imshow(a, extent=ext, origin="lower", cmap=FLOOR_CMAP, vmin=-0.5, vmax=2.5, interpolation="nearest")
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    return ext


def draw_uncertainty(ax, dump, i):
    """The 2D uncertainty map of interval i (dumps since issue 8); False when the dump has none."""
    u = dump.meta(i).get("uncertainty")
    if not u:
        return False
    g = u["geometry"]
    a = np.loadtxt(os.path.join(dump.dir(i), u["file"]), delimiter=",", ndmin=2)
    x0, y0 = g["origin"]
    r = g["resolution"]
    ax.set_facecolor(plt.cm.magma(1.0))  # beyond the map: unknown, uncertainty 1
    ax.imshow(a, extent=(x0, x0 + g["width"] * r, y0, y0 + g["height"] * r), origin="lower", cmap="magma",
              vmin=0.0, vmax=1.0, interpolation="nearest")
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    return True


def draw_driven(ax, dump, t, lw=0.8, alpha=0.6):
    p = dump.driven_until(t)
    if p is None or p.empty:
        return
    for r, g in p.groupby("robot"):
        c = C.ROBOT_COLORS[int(r) % len(C.ROBOT_COLORS)]
        ax.plot(g["x"], g["y"], "-", color=c, lw=lw, alpha=alpha)
        ax.plot(g["x"].iloc[-1], g["y"].iloc[-1], "o", color=c, ms=4, mec="k", mew=0.5)


def arrows(ax, tasks, colors, scale=0.35, **kw):
    if tasks.empty:
        return
    u = np.cos(tasks["theta"].to_numpy()) * scale
    v = np.sin(tasks["theta"].to_numpy()) * scale
    ax.quiver(tasks["x"], tasks["y"], u, v, color=colors, angles="xy", scale_units="xy", scale=1,
              width=0.006, headwidth=3.5, headlength=3.5, **kw)


def spread(indices, n):
    if len(indices) <= n:
        return list(indices)
    pos = np.linspace(0, len(indices) - 1, n).round().astype(int)
    return [indices[p] for p in pos]


def fig4(ctx, out):
    d = pick_dump(ctx)
    chosen = spread(d.indices, 4)
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.0 * len(chosen), 3.2))
    axes = np.atleast_1d(axes)
    imp_max = max((d.tasks(i)["importance"].max() for i in chosen if not d.tasks(i).empty), default=1.0)
    sm = None
    with_uncertainty = True
    for ax, i in zip(axes, chosen):
        if not draw_uncertainty(ax, d, i):
            with_uncertainty = False
            draw_floor(ax, d, i)
        draw_driven(ax, d, d.t_start(i))
        t = d.tasks(i)
        if not t.empty:
            sm = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(0, imp_max))
            arrows(ax, t, sm.to_rgba(t["importance"].to_numpy()))
        ax.set_title(d.title(i), fontsize=8)
    set_extent(axes, union_extent(d, chosen))
    if sm is not None:
        cb = fig.colorbar(sm, ax=list(axes), shrink=0.7, pad=0.01)
        cb.set_label("task-view importance (m²)")
    background = ("the 2D uncertainty map (mean voxel uncertainty in the height band: bright unknown, dark "
                  "known)" if with_uncertainty else "the 2D map (grey-blue unknown, white free, black occupied)")
    fig.suptitle(f"Fig. 4 - {background} as scanning proceeds "
                 f"with the task views still to scan; {C.scene_label(d.run['scene']['spec'])}, "
                 f"{d.run['robots']['count']} robots", fontsize=9)
    out.figure(fig, "fig04_scan_progress")


def fig5(ctx, out):
    d = pick_dump(ctx)
    with_v = [i for i in d.indices if "validness" in d.meta(i)]
    if not with_v:
        raise C.Skip("the interval dumps have no validness slices")
    i = with_v[len(with_v) // 2]
    m = d.meta(i)
    fl, fext = d.floor(i)
    fig, axes = plt.subplots(1, len(m["validness"]), figsize=(3.0 * len(m["validness"]), 3.1))
    im = None
    for ax, s in zip(np.atleast_1d(axes), m["validness"]):
        a, ext = d.grid(i, s["file"], "validness_geometry")
        im = ax.imshow(a, extent=ext, origin="lower", cmap="viridis", vmin=0, vmax=max(1e-6, float(a.max()) or 1),
                       interpolation="nearest")
        occ = np.ma.masked_where(fl != 2, fl)
        ax.imshow(occ, extent=fext, origin="lower", cmap=ListedColormap(["#ff4040"]), interpolation="nearest")
        ax.set_title(f"camera yaw {s['yaw_deg']}°", fontsize=8)
        ax.annotate("", xy=(0.9 + 0.07 * np.cos(np.radians(s["yaw_deg"])), 0.9 + 0.07 * np.sin(np.radians(s["yaw_deg"]))),
                    xytext=(0.9, 0.9), xycoords="axes fraction", arrowprops=dict(arrowstyle="->", color="w", lw=1.5))
        ax.set_xticks([])
        ax.set_yticks([])
        ax.grid(False)
        ax.set_aspect("equal")
    fig.colorbar(im, ax=list(np.atleast_1d(axes)), shrink=0.7, pad=0.01).set_label("validness")
    fig.suptitle(f"Fig. 5 - validness of a view position for four camera yaws (interval {i}; occupied cells red)",
                 fontsize=9)
    out.figure(fig, "fig05_validness")


def busiest_interval(d):
    best, score = d.indices[0], -1
    for i in d.indices:
        t = d.tasks(i)
        if t.empty:
            continue
        s = int((t["robot"] >= 0).sum()) * 10 + t["robot"].nunique()
        if s > score:
            best, score = i, s
    return best


def fig8(ctx, out):
    d = pick_dump(ctx)
    i = busiest_interval(d)
    t = d.tasks(i)
    if t.empty:
        raise C.Skip("no interval with task views")
    r = d.routes(i)
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.6))
    # (a) task views by importance
    draw_floor(axes[0], d, i)
    sm = plt.cm.ScalarMappable(cmap="plasma", norm=plt.Normalize(0, t["importance"].max()))
    arrows(axes[0], t, sm.to_rgba(t["importance"].to_numpy()))
    fig.colorbar(sm, ax=axes[0], shrink=0.7, pad=0.01).set_label("importance (m²)")
    axes[0].set_title(f"(a) {len(t)} task views", fontsize=8)
    # (b) assignment
    draw_floor(axes[1], d, i)
    colors = [C.ROBOT_COLORS[int(k) % len(C.ROBOT_COLORS)] if k >= 0 else "#999999" for k in t["robot"]]
    arrows(axes[1], t, colors)
    un = t[t["robot"] < 0]
    if not un.empty:
        axes[1].plot(un["x"], un["y"], "x", color="#666666", ms=4, label="not assigned")
        axes[1].legend(loc="lower right", fontsize=6)
    starts = r.sort_values("seq").groupby("robot").first()
    for k, row in starts.iterrows():
        axes[1].plot(row["x"], row["y"], "o", color=C.ROBOT_COLORS[int(k) % len(C.ROBOT_COLORS)], ms=7, mec="k")
    axes[1].set_title(f"(b) assignment: {int((t['robot'] >= 0).sum())} tasks to {t.loc[t['robot'] >= 0, 'robot'].nunique()} robots",
                      fontsize=8)
    # (c) raw routes and smoothed paths
    draw_floor(axes[2], d, i)
    for (k, kind), g in r.groupby(["robot", "kind"]):
        g = g.sort_values("seq")
        c = C.ROBOT_COLORS[int(k) % len(C.ROBOT_COLORS)]
        if kind == "raw":
            axes[2].plot(g["x"], g["y"], "--", color=c, lw=0.8, alpha=0.7)
        else:
            axes[2].plot(g["x"], g["y"], "-", color=c, lw=1.6)
    arrows(axes[2], t[t["robot"] >= 0], [C.ROBOT_COLORS[int(k) % len(C.ROBOT_COLORS)] for k in t.loc[t["robot"] >= 0, "robot"]],
           scale=0.25, alpha=0.6)
    axes[2].plot([], [], "k--", lw=0.8, label="route (grid geodesics)")
    axes[2].plot([], [], "k-", lw=1.6, label="smoothed path")
    axes[2].legend(loc="lower right", fontsize=6)
    axes[2].set_title("(c) routes and smoothed paths", fontsize=8)
    fig.suptitle(f"Fig. 8 - one planning interval (interval {i}, t = {d.t_start(i):.0f} s): "
                 "task views -> OMT assignment -> TSP routes -> smoothed paths", fontsize=9)
    out.figure(fig, "fig08_interval_pipeline")


def fig9(ctx, out):
    d = pick_dump(ctx)
    planned = [i for i in d.indices if (d.routes(i)["kind"] == "smooth").any()]
    if len(planned) < 2:
        raise C.Skip("fewer than 2 intervals with smoothed paths")
    start = max(0, len(planned) // 3 - 1)
    chosen = planned[start:start + 4]
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.0 * len(chosen), 3.2))
    for ax, i in zip(np.atleast_1d(axes), chosen):
        draw_floor(ax, d, i)
        draw_driven(ax, d, d.t_start(i), lw=0.7, alpha=0.45)
        for k, g in d.routes(i).query("kind == 'smooth'").groupby("robot"):
            g = g.sort_values("seq")
            ax.plot(g["x"], g["y"], "-", color=C.ROBOT_COLORS[int(k) % len(C.ROBOT_COLORS)], lw=1.8)
        ax.set_title(d.title(i), fontsize=8)
    set_extent(axes, union_extent(d, chosen))
    fig.suptitle("Fig. 9 - paths over successive intervals (thin: driven so far, thick: this interval's smoothed path)",
                 fontsize=9)
    out.figure(fig, "fig09_successive_intervals")


FIGURES = [("fig04_scan_progress", fig4), ("fig05_validness", fig5), ("fig08_interval_pipeline", fig8),
           ("fig09_successive_intervals", fig9)]
