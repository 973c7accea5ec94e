"""Where the metres go (issue 19): for a sweep, each method's drive split into metres towards task
views it took, towards views it abandoned, over floor driven before (for views first handed out
since that floor was driven, and other), and with no view ahead (per m^2 of floor, mean over runs); the task views handed out against taken; and the completeness gained
per metre over the run. Reads summary.csv (waste_* columns) and each run.json's `waste` section."""

import matplotlib.pyplot as plt
import numpy as np

import common as C

# Sweeps looked for, first found is drawn (the four-scene sweep is the one results are compared on).
SWEEPS = ("four_scenes", "eleven_methods", "comparison", "ablation")
BUCKETS = (("waste_taken_m", "towards views taken", "#2ca02c"),
           ("waste_abandoned_m", "towards views abandoned", "#d62728"),
           ("waste_revisit_m", "over floor driven before", "#ff7f0e"),
           ("waste_other_m", "no view ahead (making way)", "#7f7f7f"))


def pick_sweep(ctx):
    for name in SWEEPS:
        s = ctx.sweeps.get(name)
        if s is not None and "waste_taken_m" in s.runs.columns and len(s.runs):
            return s
    raise C.Skip(f"no sweep with waste accounting among {', '.join(SWEEPS)} (re-run one on this code)")


def curve(run, grid_per_m2, area):
    pts = run.get("waste", {}).get("completeness_per_metre", [])
    if len(pts) < 2 or not area:
        return None
    m = np.array([p[0] for p in pts]) / area
    share = np.array([p[1] for p in pts])
    return np.interp(grid_per_m2, m, share, right=share[-1])


def where_the_meters_go(ctx, out):
    s = pick_sweep(ctx)
    runs = s.runs.copy()
    groups = [(m, r) for m, r in sorted(runs.groupby("method"), key=lambda g: C.method_sort_key(g[0]))]
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 4.0))
    # (a) metres per m^2 by bucket; the returns split by when the view they head for was first
    # handed out, where every run.json has it (run.json waste.total.revisit_found_later_m).
    ax = axes[0]
    x = np.arange(len(groups))
    bottom = np.zeros(len(groups))
    later = []
    for _, r in groups:
        totals = [s.run_json(k).get("waste", {}).get("total", {}) for k in r["key"]]
        if not all("revisit_found_later_m" in t for t in totals):
            later = None
            break
        later.append(np.mean([t["revisit_found_later_m"] / a for t, a in zip(totals, r["scene.area_m2"])]))
    for col, name, colour in BUCKETS:
        v = np.array([(r[col] / r["scene.area_m2"]).mean() for _, r in groups])
        if col == "waste_revisit_m" and later is not None:
            ax.bar(x, later, bottom=bottom, color=colour, width=0.7,
                   label="over floor driven before, for views found since")
            bottom += later
            v = v - np.array(later)
            name, colour = "over floor driven before, other", "#ffbb78"
        ax.bar(x, v, bottom=bottom, color=colour, label=name, width=0.7)
        bottom += v
    ax.set_xticks(x, [C.label(m) for m, _ in groups], rotation=45, ha="right")
    ax.set_ylim(0.0, 1.7 * max(1e-6, float(bottom.max())))  # room for the legend above the bars
    ax.set_ylabel("metres driven per m² of floor (mean over runs)")
    ax.set_title("(a) where the metres go")
    ax.legend(loc="upper left", fontsize=7)
    # (b) task views handed out, taken and abandoned per run.
    ax = axes[1]
    w = 0.38
    taken = np.array([r["views_taken"].mean() for _, r in groups])
    abandoned = np.array([r["views_abandoned"].mean() for _, r in groups])
    ax.bar(x - w / 2, taken, w, color="#2ca02c", label="taken")
    ax.bar(x + w / 2, abandoned, w, color="#d62728", label="abandoned")
    ax.set_xticks(x, [C.label(m) for m, _ in groups], rotation=45, ha="right")
    ax.set_ylabel("task views per run (mean)")
    ax.set_title("(b) task views handed out")
    ax.legend(loc="upper left", fontsize=7)
    # (c) completeness gained per metre.
    ax = axes[2]
    top = max(1e-6, float((runs["energy_m"] / runs["scene.area_m2"]).max()))
    grid = np.linspace(0.0, top, 100)
    for i, (m, r) in enumerate(groups):
        cs = [curve(s.run_json(k), grid, a) for k, a in zip(r["key"], r["scene.area_m2"])]
        cs = [c for c in cs if c is not None]
        if cs:
            ax.plot(grid, 100.0 * np.mean(cs, axis=0), color=C.ROBOT_COLORS[i % len(C.ROBOT_COLORS)],
                    lw=1.3, label=C.label(m))
    ax.set_xlabel("metres driven per m² of floor")
    ax.set_ylabel("share of the final completeness (%)")
    ax.set_title("(c) completeness gained per metre")
    ax.legend(loc="lower right", fontsize=7, ncol=2)
    fig.suptitle(f"Where the metres go - sweep {s.name} ({s.note()})", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    out.figure(fig, "where_the_meters_go")


FIGURES = [("where_the_meters_go", where_the_meters_go)]
