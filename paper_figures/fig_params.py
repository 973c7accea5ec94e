"""Fig. 12 (the kappa and delta studies), Fig. 13 (robot count: redundancy, energy, load balance on
the narrow cross and the empty square) and Fig. 16 (the termination threshold)."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import common as C

STAGES = ["maps", "tasks", "assign", "route", "smooth"]
STAGE_COLORS = ["#bbbbbb", "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e"]


def grid_column(runs, key):
    if key not in runs.columns:
        raise C.Skip(f"the summary has no '{key}' column (the sweep's grid must vary {key})")
    v = pd.to_numeric(runs[key], errors="coerce")
    if v.isna().all():
        raise C.Skip(f"no numeric values of {key}")
    return v


def per_run_interval_stats(sweep, key):
    """Mean planning time per stage (ms) and mean tasks / assigned per interval of one run."""
    iv = C.intervals(sweep.run_json(key))
    planned = [e for e in iv if e.get("tasks", 0) > 0] or iv
    if not planned:
        return {}
    out = {f"pt_{s}": float(np.mean([e.get("planning_ms", {}).get(s, 0.0) for e in planned])) for s in STAGES}
    out["pt_total"] = float(np.mean([e.get("planning_ms", {}).get("total", 0.0) for e in planned]))
    out["tasks_mean"] = float(np.mean([e.get("tasks", 0) for e in planned]))
    out["assigned_mean"] = float(np.mean([e.get("assigned", 0) for e in planned]))
    return out


def with_interval_stats(sweep, runs):
    stats = pd.DataFrame([per_run_interval_stats(sweep, k) for k in runs["key"]], index=runs.index)
    return pd.concat([runs, stats], axis=1)


def errorline(ax, x, y, **kw):
    d = pd.DataFrame({"x": x, "y": y}).dropna().groupby("x")["y"]
    m, s = d.mean(), d.std(ddof=0).fillna(0)
    ax.errorbar(m.index, m.values, yerr=s.values, marker="o", ms=3.5, capsize=2, lw=1.2, **kw)
    return m


def fig12_kappa(ctx, out):
    s = ctx.sweep("kappa")
    runs = with_interval_stats(s, s.require(2))
    k = grid_column(runs, "tasks.kappa")
    runs = runs.assign(kappa=k)
    fig, axes = plt.subplots(1, 3, figsize=(10.5, 3.3))
    g = runs.groupby("kappa")
    bottom = np.zeros(len(g))
    xs = np.array(sorted(runs["kappa"].unique()))
    width = 0.6 * (np.min(np.diff(xs)) if len(xs) > 1 else 1.0)
    for stage, c in zip(STAGES, STAGE_COLORS):
        v = g[f"pt_{stage}"].mean().reindex(xs).to_numpy() / 1000.0
        axes[0].bar(xs, v, width, bottom=bottom, color=c, label=stage)
        bottom += v
    axes[0].set_xlabel("κ (task views per robot)")
    axes[0].set_ylabel("planning time per interval (s)")
    axes[0].set_title("(a) planning time by stage")
    axes[0].legend(fontsize=6.5)
    errorline(axes[1], runs["kappa"], runs["tasks_mean"], color="#1f77b4", label="extracted")
    errorline(axes[1], runs["kappa"], runs["assigned_mean"], color="#d62728", label="assigned")
    axes[1].set_xlabel("κ")
    axes[1].set_ylabel("tasks per interval")
    axes[1].set_title("(b) task views per interval")
    axes[1].legend()
    errorline(axes[2], runs["kappa"], runs["completeness_pct"], color="#2ca02c", label="completeness (%)")
    ax2 = axes[2].twinx()
    errorline(ax2, runs["kappa"], runs["energy_per_m2"], color="#8c564b", label="energy (m/m²)")
    ax2.grid(False)
    axes[2].set_xlabel("κ")
    axes[2].set_ylabel("completeness (%)", color="#2ca02c")
    ax2.set_ylabel("energy per m² (m/m²)", color="#8c564b")
    axes[2].set_title("(c) completeness and energy")
    fig.suptitle(f"Fig. 12 (left) - the number of task views, K = κ·R ({s.note()})", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    out.figure(fig, "fig12_kappa")


def fig12_delta(ctx, out):
    s = ctx.sweep("delta")
    runs = s.require(2)
    runs = runs.assign(delta=grid_column(runs, "assignment.delta"))
    # run.json metrics.omt_objective_mean: the assignment's OMT objective, mean over intervals
    has_objective = ("omt_objective_mean" in runs.columns
                     and pd.to_numeric(runs["omt_objective_mean"], errors="coerce").notna().any())
    panels = [("energy_per_m2", "total energy per m² (m/m²)", "(a) energy"),
              ("load_balance_cov", "COV of per-robot path length", "(b) load balance")]
    if has_objective:
        panels.append(("omt_objective_mean", "OMT objective (mean per interval)", "(c) OMT objective"))
    else:
        panels.append(("completeness_pct", "completeness (%)", "(c) completeness (no objective recorded)"))
    fig, axes = plt.subplots(1, len(panels), figsize=(3.5 * len(panels), 3.2))
    for ax, (col, ylabel, title) in zip(axes, panels):
        errorline(ax, runs["delta"], pd.to_numeric(runs[col], errors="coerce"), color="#d62728")
        ax.set_xlabel("δ (m)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
    fig.suptitle(f"Fig. 12 (right) - the clustering-refinement distance δ ({s.note()})", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    out.figure(fig, "fig12_delta")


def fig13_metrics(ctx, out):
    s = ctx.sweep("robot_count")
    runs = s.require(2)
    panels = [("frames", "frames (all robots)", "(a) redundancy"),
              ("energy_m", "total path length (m)", "(b) total energy"),
              ("load_balance_cov", "COV of path lengths", "(c) load balance"),
              ("completeness_pct", "completeness (%)", "(d) completeness")]
    fig, axes = plt.subplots(1, 4, figsize=(13.0, 3.1))
    for j, scene in enumerate(sorted(runs["scene"].unique())):
        rows = runs[runs["scene"] == scene]
        for ax, (col, ylabel, title) in zip(axes, panels):
            errorline(ax, rows["robots"], pd.to_numeric(rows[col], errors="coerce"), color=C.ROBOT_COLORS[j],
                      label=C.scene_label(scene))
            ax.set_xlabel("robots")
            ax.set_ylabel(ylabel)
            ax.set_title(title)
    for ax in axes:
        ax.set_xticks(sorted(runs["robots"].unique()))
    axes[0].legend()
    fig.suptitle(f"Fig. 13 - how many robots a scene needs ({s.note()})", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    out.figure(fig, "fig13_robot_count")


def fig16(ctx, out):
    s = ctx.sweep("termination")
    runs = s.require(2)
    runs = runs.assign(th=grid_column(runs, "loop.termination_threshold"))
    fig, axes = plt.subplots(1, 2, figsize=(7.5, 3.2))
    errorline(axes[0], runs["th"], runs["completeness_pct"], color="#d62728")
    axes[0].set_xlabel("termination threshold (m²)")
    axes[0].set_ylabel("completeness (%)")
    axes[0].set_title("(a) completeness at termination")
    errorline(axes[1], runs["th"], runs["frames"], color="#1f77b4", label="frames")
    ax2 = axes[1].twinx()
    errorline(ax2, runs["th"], runs["sim_time_s"], color="#2ca02c", label="simulated time")
    ax2.grid(False)
    axes[1].set_xlabel("termination threshold (m²)")
    axes[1].set_ylabel("frames", color="#1f77b4")
    ax2.set_ylabel("simulated time (s)", color="#2ca02c")
    axes[1].set_title("(b) cost of scanning on")
    reasons = runs.groupby("th")["termination_reason"].agg(lambda x: x.value_counts().index[0]) \
        if "termination_reason" in runs else None
    if reasons is not None and (reasons != "no task above threshold").any():
        capped = ", ".join(f"{t:g}" for t, r in reasons.items() if r != "no task above threshold")
        axes[0].annotate(f"stopped by a cap at {capped}", (0.02, 0.03), xycoords="axes fraction", fontsize=7)
    fig.suptitle(f"Fig. 16 - the termination threshold ({s.note()})", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.92))
    out.figure(fig, "fig16_termination")


FIGURES_12_13 = [("fig12_kappa", fig12_kappa), ("fig12_delta", fig12_delta), ("fig13_robot_count", fig13_metrics)]
FIGURES_16 = [("fig16_termination", fig16)]
