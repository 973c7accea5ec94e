"""Figs. 11 and 14 (ablation / comparison: completeness and accuracy against frames with std bands,
energy and load balance against robot count) and Fig. 15 (diminishing returns: completeness
against frames per robot count, for four methods)."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import common as C

METHOD_COLORS = {
    "full": "#d62728", "no_tv": "#1f77b4", "no_tsp": "#2ca02c", "no_lloyd": "#9467bd",
    "no_refine": "#ff7f0e", "no_po": "#8c564b", "grd": "#1f77b4", "seg": "#2ca02c", "mtsp": "#9467bd",
    "amtsp": "#ff7f0e", "ub": "#7f7f7f",
}


def color(m, i):
    return METHOD_COLORS.get(m, C.ROBOT_COLORS[i % len(C.ROBOT_COLORS)])


def timelines(sweep, rows):
    return [C.timeline(sweep.run_json(k)) for k in rows["key"]]


def frame_grid(tls, n=120):
    fmax = max((tl["frames"].max() for tl in tls if not tl.empty), default=0)
    return np.linspace(0, max(fmax, 1), n)


def methods_of(runs):
    return sorted(runs["method"].unique(), key=C.method_sort_key)


def stat_vs_robots(ax, runs, column, ylabel):
    """Mean ± std of a column against the robot count per method; with one robot count (the paper
    profiles run 10 robots only) one bar per method instead."""
    methods = methods_of(runs)
    counts = sorted(runs["robots"].unique())
    if len(counts) == 1:
        vals = [pd.to_numeric(runs[runs["method"] == m][column], errors="coerce") for m in methods]
        ax.bar(range(len(methods)), [v.mean() for v in vals], yerr=[v.std(ddof=0) for v in vals], capsize=2,
               color=[color(m, i) for i, m in enumerate(methods)])
        ax.set_xticks(range(len(methods)))
        ax.set_xticklabels([C.label(m) for m in methods], fontsize=8)
        ax.set_xlabel(f"method ({counts[0]} robots)")
        ax.set_ylabel(ylabel)
        return
    for i, m in enumerate(methods):
        g = runs[runs["method"] == m].groupby("robots")[column]
        mean, std = g.mean(), g.std(ddof=0).fillna(0)
        ax.errorbar(mean.index, mean.values, yerr=std.values, color=color(m, i), marker="o", ms=3.5, lw=1.2,
                    capsize=2, label=C.label(m))
    ax.set_xlabel("robots")
    ax.set_ylabel(ylabel)
    ax.set_xticks(counts)


def scenes_note(specs, most=4):
    """The scenes named when few, else counted (a benchmark's names would make the title metres wide)."""
    labels = sorted({C.scene_label(x) for x in specs})
    if len(labels) <= most:
        return "scenes: " + ", ".join(labels)
    apartments = sum(1 for x in set(specs) if str(x).startswith("apartment:"))
    rest = len(labels) - apartments
    return f"{len(labels)} scenes: {apartments} apartments and {rest} others" if apartments else f"{len(labels)} scenes"


def method_figure(ctx, out, sweep_name, fig_no, name, title):
    s = ctx.sweep(sweep_name)
    runs = s.require(2)
    r_star = int(runs["robots"].max())
    at = runs[runs["robots"] == r_star]
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.6))
    per_method = {m: at[at["method"] == m] for m in methods_of(at)}
    tls = {m: timelines(s, rows) for m, rows in per_method.items()}
    grid = frame_grid([tl for v in tls.values() for tl in v])
    # The paper's error is an RMS; sweeps from before it was recorded show the mean distance.
    rms = all("accuracy_rms_m" in tl for v in tls.values() for tl in v if not tl.empty)
    error = "accuracy_rms_m" if rms else "accuracy_m"
    for i, (m, t) in enumerate(tls.items()):
        C.band_plot(axes[0, 0], grid, C.curve_on_frames(t, "completeness_pct", grid), color(m, i), C.label(m))
        C.band_plot(axes[0, 1], grid, C.curve_on_frames(t, error, grid) * 1000.0, color(m, i), C.label(m))
    n_each = ", ".join(sorted({str(len(v)) for v in per_method.values()}))
    axes[0, 0].set_title(f"(a) completeness, {r_star} robots (mean ± std of {n_each} runs each)")
    axes[0, 0].set_xlabel("frames (all robots)")
    axes[0, 0].set_ylabel("completeness (%)")
    axes[0, 0].legend(loc="lower right", ncol=2)
    axes[0, 1].set_title(f"(b) accuracy ({'RMS' if rms else 'mean'} distance to the ground truth), {r_star} robots")
    axes[0, 1].set_xlabel("frames (all robots)")
    axes[0, 1].set_ylabel("error (mm)")
    stat_vs_robots(axes[1, 0], runs, "energy_per_m2", "total path length per m² (m/m²)")
    axes[1, 0].set_title("(c) total energy")
    stat_vs_robots(axes[1, 1], runs, "load_balance_cov", "COV of per-robot path length")
    axes[1, 1].set_title("(d) load balance (lower is more even)")
    if runs["robots"].nunique() > 1:
        axes[1, 1].legend(loc="best", ncol=2)
    fig.suptitle(f"Fig. {fig_no} - {title} ({s.note()}; {scenes_note(runs['scene'])})", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    out.figure(fig, name)


def fig11(ctx, out):
    method_figure(ctx, out, "ablation", 11, "fig11_ablation", "ablations")


def fig14(ctx, out):
    method_figure(ctx, out, "comparison", 14, "fig14_comparison", "comparison with the baselines and UB")


def fig15(ctx, out):
    s = ctx.sweep("diminishing_returns")
    runs = s.require(2)
    methods = methods_of(runs)
    fig, axes = plt.subplots(1, len(methods), figsize=(2.9 * len(methods), 3.2), sharey=True, squeeze=False)
    counts = sorted(runs["robots"].unique())
    cmap = plt.cm.viridis(np.linspace(0.0, 0.9, max(2, len(counts))))
    tl_all = timelines(s, runs)
    grid = frame_grid(tl_all)
    for ax, m in zip(axes[0], methods):
        for j, r in enumerate(counts):
            rows = runs[(runs["method"] == m) & (runs["robots"] == r)]
            if rows.empty:
                continue
            v = C.curve_on_frames(timelines(s, rows), "completeness_pct", grid)
            C.band_plot(ax, grid, v, cmap[j], f"{r} robot{'s' if r > 1 else ''}")
        ax.set_title(C.label(m))
        ax.set_xlabel("frames (all robots)")
    axes[0, 0].set_ylabel("completeness (%)")
    axes[0, -1].legend(loc="lower right")
    fig.suptitle(f"Fig. 15 - diminishing returns: completeness against frames for {', '.join(map(str, counts))} robots "
                 f"({s.note()})", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    out.figure(fig, "fig15_diminishing_returns")


FIGURES_ABLATION = [("fig11_ablation", fig11)]
FIGURES_COMPARISON = [("fig14_comparison", fig14)]
FIGURES_15 = [("fig15_diminishing_returns", fig15)]
