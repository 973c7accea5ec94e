"""Tables 1 (ablations), 2 (comparisons, incl. UB) and 3 (timings) as Markdown and LaTeX."""

import numpy as np
import pandas as pd

import common as C
import fig_params

# The paper's averages over its 80 scenes with 10 robots (DESIGN section 9), for the side-by-side
# columns; None where the paper's number is not restated there.
PAPER_ENERGY_PER_M2 = {"full": 0.525, "no_tsp": 0.673, "no_refine": 0.649, "no_po": 0.686, "no_lloyd": 0.721,
                       "no_tv": 0.934, "mtsp": 0.876, "seg": 0.924, "amtsp": 1.165, "grd": 1.293}
PAPER_COV = {"full": 0.105, "grd": 0.040, "seg": 0.519}
PAPER_COMPLETENESS = {"full": 83.6}


def paper(d, m, digits):
    v = d.get(m)
    return "-" if v is None else f"{v:.{digits}f}"


def quality_cells(g):
    """Completeness, error (mm), energy per m² and COV of a group of runs, mean ± std."""
    return [C.mean_std(g["completeness_pct"], 1), C.mean_std(pd.to_numeric(g["accuracy_m"], errors="coerce") * 1000.0, 2),
            C.mean_std(g["energy_per_m2"], 3), C.mean_std(g["load_balance_cov"], 3)]


def method_table(ctx, out, sweep_name, number, stem, what):
    s = ctx.sweep(sweep_name)
    runs = s.require(1)
    r_star = int(runs["robots"].max())
    at = runs[runs["robots"] == r_star]
    # Energy over full's (ratio of the mean energies per m²) beside the paper's ratio, and over the
    # oracle's (energy_vs_oracle, issue 19) when the sweep ran the oracle.
    with_oracle = "energy_vs_oracle" in at.columns and at["energy_vs_oracle"].notna().any()
    headers = ["Method", "Completeness (%)", "Error (mm)", "Energy (m/m²)", "COV", "Frames", "#I", "Time (s)",
               "Energy / full", "Paper energy / full"] + (["Energy / oracle"] if with_oracle else []) + [
               "Paper completeness (%)", "Paper energy (m/m²)", "Paper COV"]
    full_energy = float(pd.to_numeric(at[at["method"] == "full"]["energy_per_m2"], errors="coerce").mean()) \
        if (at["method"] == "full").any() else float("nan")
    rows = []
    for m in sorted(at["method"].unique(), key=C.method_sort_key):
        g = at[at["method"] == m]
        ratio = float(pd.to_numeric(g["energy_per_m2"], errors="coerce").mean()) / full_energy
        paper_ratio = PAPER_ENERGY_PER_M2.get(m)
        rows.append([C.label(m)] + quality_cells(g) + [
                     C.mean_std(g["frames"], 0), C.mean_std(g["intervals"], 1), C.mean_std(g["sim_time_s"], 0),
                     C.fmt_value(ratio, 2),
                     "-" if paper_ratio is None else f"{paper_ratio / PAPER_ENERGY_PER_M2['full']:.2f}"] +
                    ([C.mean_std(pd.to_numeric(g["energy_vs_oracle"], errors="coerce"), 2)] if with_oracle else []) +
                    [paper(PAPER_COMPLETENESS, m, 1), paper(PAPER_ENERGY_PER_M2, m, 3), paper(PAPER_COV, m, 3)])
    scenes = sorted(at["scene"].unique())
    caption = (f"Table {number}: {what}, {r_star} robots, mean ± std over {len(at) // max(1, at['method'].nunique())} "
               f"runs per method ({len(scenes)} scene{'s' if len(scenes) > 1 else ''}; {s.profile} profile). "
               "Paper columns: averages over 80 scenes with 10 robots.")
    out.text(f"{stem}.md", C.markdown_table(headers, rows, caption))
    out.text(f"{stem}.tex", C.latex_table(headers, rows, caption, f"tab:{sweep_name}"))


def table1(ctx, out):
    method_table(ctx, out, "ablation", 1, "table1_ablation", "ablations")


def table2(ctx, out):
    method_table(ctx, out, "comparison", 2, "table2_comparison", "comparison with baselines and the upper bound UB")


def table3(ctx, out):
    s = ctx.sweep("timing")
    runs = fig_params.with_interval_stats(s, s.require(1))
    headers = ["Scene", "R", "Area (m²)", "#I", "PT (ms)", "PT max (ms)", "maps (ms)", "tasks (ms)", "assign (ms)",
               "route (ms)", "smooth (ms)", "IT (s)", "Sim time (s)", "Wall (s)"]
    rows = []
    for (scene, r), g in runs.groupby(["scene", "robots"], sort=True):
        def ms(col, digits=1):
            return C.fmt_value(float(pd.to_numeric(g[col], errors="coerce").mean()), digits)
        rows.append([C.scene_label(scene), str(r), C.fmt_value(float(g["scene.area_m2"].mean()), 1),
                     C.fmt_value(float(g["intervals"].mean()), 1), ms("planning_time_ms_mean"),
                     ms("planning_time_ms_max"), ms("pt_maps"), ms("pt_tasks"), ms("pt_assign"), ms("pt_route"),
                     ms("pt_smooth"),
                     C.fmt_value(float(g["interval_duration_s_mean"].mean()), 1),
                     C.fmt_value(float(g["sim_time_s"].mean()), 0), C.fmt_value(float(g["wall_time_s"].mean()), 1)])
    caption = (f"Table 3: timings of the full method ({s.profile} profile): planning time per interval (PT) and its "
               "stages, interval duration (IT), intervals (#I); wall clock of this machine while the sweep ran. "
               "Stages are means over intervals that had tasks. Paper: PT 0.5-2.3 s on a 4-core desktop.")
    out.text("table3_timing.md", C.markdown_table(headers, rows, caption))
    out.text("table3_timing.tex", C.latex_table(headers, rows, caption, "tab:timing"))


def table_eleven_methods(ctx, out):
    method_table(ctx, out, "eleven_methods", "M", "table_eleven_methods",
                 "all eleven methods on the four reference scenes")
    s = ctx.sweep("eleven_methods")
    runs = s.require(1)
    headers = ["Scene", "Method", "Completeness (%)", "Error (mm)", "Energy (m/m²)", "COV", "Collisions", "Runs"]
    rows = []
    for scene in sorted(runs["scene"].unique()):
        at = runs[runs["scene"] == scene]
        for m in sorted(at["method"].unique(), key=C.method_sort_key):
            g = at[at["method"] == m]
            rows.append([C.scene_label(scene), C.label(m)] + quality_cells(g) + [
                         C.fmt_value(float(pd.to_numeric(g["collisions"], errors="coerce").sum()), 0), str(len(g))])
    caption = f"All eleven methods per scene, mean ± std over seeds ({s.profile} profile)."
    out.text("table_eleven_methods_by_scene.md", C.markdown_table(headers, rows, caption))
    out.text("table_eleven_methods_by_scene.tex", C.latex_table(headers, rows, caption, "tab:eleven_methods_by_scene"))


def table_four_scenes(ctx, out):
    s = ctx.sweep("four_scenes")
    runs = s.require(1)
    headers = ["Scene", "R", "Area (m²)", "Completeness (%)", "Energy (m/m²)", "COV", "#I", "PT (ms)", "Sim time (s)",
               "Wall (s)", "Collisions", "Termination"]
    rows = []
    for (scene, r), g in runs.groupby(["scene", "robots"], sort=True):
        def mean(col, digits):
            return C.fmt_value(float(pd.to_numeric(g[col], errors="coerce").mean()), digits)
        rows.append([C.scene_label(scene), str(r), mean("scene.area_m2", 1), mean("completeness_pct", 1),
                     mean("energy_per_m2", 3), mean("load_balance_cov", 3), mean("intervals", 1),
                     mean("planning_time_ms_mean", 1), mean("sim_time_s", 0), mean("wall_time_s", 1),
                     mean("collisions", 0), ", ".join(sorted(set(g["termination_reason"].astype(str))))])
    caption = (f"The full method on the four reference scenes ({s.profile} profile). Paper Table 3, SunCG#1 with 3 "
               "robots: 16 intervals, 0.9 s planning, 6 min, 48 m.")
    out.text("table_four_scenes.md", C.markdown_table(headers, rows, caption))
    out.text("table_four_scenes.tex", C.latex_table(headers, rows, caption, "tab:four_scenes"))


TABLES = [("table1_ablation", table1), ("table2_comparison", table2), ("table3_timing", table3),
          ("table_eleven_methods", table_eleven_methods), ("table_four_scenes", table_four_scenes)]
