"""Tables 1 (ablations), 2 (comparisons, incl. UB) and 3 (timings) as Markdown and LaTeX."""

import numpy as np
import pandas as pd

import common as C
import fig_params

# The paper's Tables 1 and 2 (averages over its 80 scenes with 10 robots): per method completeness
# (%), RMS error (as printed; we read it as metres), energy (m per m²) and load balance (COV). Full
# appears in both with a different RMS error (0.0560 in Table 1, 0.0566 in Table 2).
PAPER_TABLE1 = {"full": (83.62, 0.0560, 0.525, 0.105), "no_tv": (81.83, 0.0576, 0.934, 0.105),
                "no_tsp": (82.69, 0.0574, 0.673, 0.121), "no_lloyd": (82.12, 0.0573, 0.721, 0.171),
                "no_refine": (81.61, 0.0573, 0.649, 0.146), "no_po": (81.90, 0.0572, 0.686, 0.115)}
PAPER_TABLE2 = {"full": (83.62, 0.0566, 0.525, 0.105), "grd": (82.48, 0.0572, 1.293, 0.040),
                "seg": (80.23, 0.0571, 0.924, 0.519), "mtsp": (81.66, 0.0573, 0.876, 0.136),
                "amtsp": (81.65, 0.0571, 1.165, 0.130)}


def paper_cell(table, m, k, digits):
    v = table.get(m)
    return "-" if v is None else f"{v[k]:.{digits}f}"


def numeric(g, col):
    """A column as numbers (NaN where it is missing: older sweeps have no RMS error)."""
    return pd.to_numeric(g[col], errors="coerce") if col in g.columns else pd.Series(np.nan, index=g.index)


def quality_cells(g):
    """Completeness, error (mm), energy per m² and COV of a group of runs, mean ± std."""
    return [C.mean_std(g["completeness_pct"], 1), C.mean_std(numeric(g, "accuracy_m") * 1000.0, 2),
            C.mean_std(g["energy_per_m2"], 3), C.mean_std(g["load_balance_cov"], 3)]


def runs_at_most_robots(ctx, sweep_name):
    s = ctx.sweep(sweep_name)
    runs = s.require(1)
    r_star = int(runs["robots"].max())
    return s, runs[runs["robots"] == r_star], r_star


def method_table(ctx, out, sweep_name, number, stem, what, paper_table):
    """Table 1 or 2 as the paper's: per method completeness, RMS error, energy per m² and COV, ours
    (mean ± std over runs) beside the paper's, the energy ratio to full (ours, the paper's), and to
    the oracle when the sweep ran it; then mean distance, frames, intervals and simulated time."""
    s, at, r_star = runs_at_most_robots(ctx, sweep_name)
    with_oracle = "energy_vs_oracle" in at.columns and at["energy_vs_oracle"].notna().any()
    headers = ["Method", "Completeness (%)", "Paper", "RMS error (m)", "Paper", "Energy (m/m²)", "Paper", "COV",
               "Paper", "Energy / full", "Paper"] + (["Energy / oracle"] if with_oracle else []) + [
               "Mean dist. (mm)", "Frames", "#I", "Time (s)"]
    full_energy = float(numeric(at[at["method"] == "full"], "energy_per_m2").mean()) \
        if (at["method"] == "full").any() else float("nan")
    rows = []
    for m in sorted(at["method"].unique(), key=C.method_sort_key):
        g = at[at["method"] == m]
        ratio = float(numeric(g, "energy_per_m2").mean()) / full_energy
        paper_ratio = "-" if m not in paper_table or "full" not in paper_table else \
            f"{paper_table[m][2] / paper_table['full'][2]:.2f}"
        rows.append([C.label(m), C.mean_std(g["completeness_pct"], 1), paper_cell(paper_table, m, 0, 2),
                     C.mean_std(numeric(g, "accuracy_rms_m"), 4), paper_cell(paper_table, m, 1, 4),
                     C.mean_std(g["energy_per_m2"], 3), paper_cell(paper_table, m, 2, 3),
                     C.mean_std(g["load_balance_cov"], 3), paper_cell(paper_table, m, 3, 3),
                     C.fmt_value(ratio, 2), paper_ratio] +
                    ([C.mean_std(numeric(g, "energy_vs_oracle"), 2)] if with_oracle else []) +
                    [C.mean_std(numeric(g, "accuracy_m") * 1000.0, 2), C.mean_std(g["frames"], 0),
                     C.mean_std(g["intervals"], 1), C.mean_std(g["sim_time_s"], 0)])
    scenes = sorted(at["scene"].unique())
    caption = (f"Table {number}: {what}, {r_star} robots, mean ± std over {len(at) // max(1, at['method'].nunique())} "
               f"runs per method ({len(scenes)} scene{'s' if len(scenes) > 1 else ''}; {s.profile} profile). "
               "Paper columns: the paper's averages over its 80 scenes with 10 robots (RMS error as printed there).")
    out.text(f"{stem}.md", C.markdown_table(headers, rows, caption))
    out.text(f"{stem}.tex", C.latex_table(headers, rows, caption, f"tab:{sweep_name}"))
    paired_table(out, s, at, r_star, number, stem)


PAIRED = [("completeness_pct", "Completeness (pt)", 1.0, 2), ("accuracy_rms_m", "RMS error (mm)", 1000.0, 2),
          ("energy_per_m2", "Energy (m/m²)", 1.0, 3), ("load_balance_cov", "COV", 1.0, 3)]


def paired_differences(at, method, col, base="full"):
    """method − base over the (scene, seed) pairs both ran: the differences as a Series."""
    keys = ["scene", "seed"]
    a = at[at["method"] == method].set_index(keys)
    b = at[at["method"] == base].set_index(keys)
    j = numeric(a, col).to_frame("m").join(numeric(b, col).to_frame("b"), how="inner").dropna()
    return j["m"] - j["b"]


def paired_cell(d, scale, digits):
    """'mean ± SE*' of paired differences; '*' where the mean is more than two standard errors from 0."""
    if len(d) < 2:
        return "-"
    mean = float(d.mean()) * scale
    se = float(d.std(ddof=1)) / np.sqrt(len(d)) * scale
    star = "*" if len(d) >= 5 and se > 0 and abs(mean) > 2.0 * se else ""
    return f"{mean:+.{digits}f} ± {se:.{digits}f}{star}"


def paired_table(out, s, at, r_star, number, stem):
    """Each method minus full, paired over the (scene, seed) runs both made: mean ± standard error,
    so that an ordering is claimed only where it is more than noise (issue 21, item 4)."""
    if not (at["method"] == "full").any():
        return
    headers = ["Method", "Pairs"] + [h for _, h, _, _ in PAIRED] + ["Energy ratio to full"]
    rows = []
    for m in sorted(at["method"].unique(), key=C.method_sort_key):
        if m == "full":
            continue
        diffs = [paired_differences(at, m, col) for col, _, _, _ in PAIRED]
        keys = ["scene", "seed"]
        a = at[at["method"] == m].set_index(keys)
        b = at[at["method"] == "full"].set_index(keys)
        e = (numeric(a, "energy_per_m2") / numeric(b, "energy_per_m2")).dropna()
        ratio = "-" if len(e) < 2 else f"{e.mean():.2f} ± {e.std(ddof=1) / np.sqrt(len(e)):.2f}"
        rows.append([C.label(m), str(len(diffs[0]))] +
                    [paired_cell(d, scale, digits) for d, (_, _, scale, digits) in zip(diffs, PAIRED)] + [ratio])
    caption = (f"Table {number}, paired: each method minus Full over the (scene, seed) runs both made, {r_star} "
               f"robots ({s.profile} profile): mean ± standard error; * where the mean is more than two standard "
               "errors from zero (with at least 5 pairs). The energy ratio is the mean of per-run ratios.")
    out.text(f"{stem}_paired.md", C.markdown_table(headers, rows, caption))
    out.text(f"{stem}_paired.tex", C.latex_table(headers, rows, caption, f"tab:{stem}_paired"))


def table1(ctx, out):
    method_table(ctx, out, "ablation", 1, "table1_ablation", "ablations", PAPER_TABLE1)


def table2(ctx, out):
    method_table(ctx, out, "comparison", 2, "table2_comparison", "comparison with baselines and the upper bound UB",
                 PAPER_TABLE2)


# The paper's Table 3 rows that DESIGN and the issues restate, keyed by our counterpart scene and
# robot count: (paper scene, area m², #I, PT s, TT s, TD m); None where not restated.
PAPER_TABLE3 = {("suncg1_like", 3): ("SunCG#1", 110, 16, 0.9, 360, 48),
                ("mp3d1_like", 6): ("MP3D#1", 125, None, None, None, 55),
                ("apartment:1080:300", 6): ("Lab", 300, None, None, None, 156)}


def paper_row(scene, r):
    for (key, pr), v in PAPER_TABLE3.items():
        if pr == r and (scene == key or scene.endswith(":" + key) or scene.endswith("/" + key)):
            return v
    return None


def table3(ctx, out):
    """Table 3 in the paper's layout (area, #R, #I, PT, IT, TT, TD) with the paper's row beside ours
    where it has one; the planning stages in table3_stages."""
    s = ctx.sweep("timing")
    runs = fig_params.with_interval_stats(s, s.require(1))

    def mean(g, col, digits):
        return C.fmt_value(float(numeric(g, col).mean()), digits)

    headers = ["Scene", "Area (m²)", "#R", "#I", "PT (s)", "IT (s)", "TT (s)", "TD (m)", "Completeness (%)",
               "Paper scene", "Paper area", "Paper #I", "Paper PT (s)", "Paper TT (s)", "Paper TD (m)"]
    rows, stages = [], []
    for (scene, r), g in runs.groupby(["scene", "robots"], sort=True):
        pt_s = float(numeric(g, "planning_time_ms_mean").mean()) / 1000.0
        p = paper_row(scene, int(r))
        rows.append([C.scene_label(scene), mean(g, "scene.area_m2", 0), str(r), mean(g, "intervals", 0),
                     C.fmt_value(pt_s, 3), mean(g, "interval_duration_s_mean", 1), mean(g, "sim_time_s", 0),
                     mean(g, "energy_m", 0), mean(g, "completeness_pct", 1)] +
                    (["-"] * 6 if p is None else [p[0]] + [C.fmt_value(v, d) if v is not None else "-"
                                                           for v, d in zip(p[1:], (0, 0, 1, 0, 0))]))
        stages.append([C.scene_label(scene), str(r), mean(g, "planning_time_ms_mean", 1),
                       mean(g, "planning_time_ms_max", 1)] +
                      [mean(g, c, 1) for c in ("pt_maps", "pt_tasks", "pt_assign", "pt_route", "pt_smooth")] +
                      [mean(g, "wall_time_s", 1)])
    caption = (f"Table 3: the full method per scene ({s.profile} profile): floor area, robots (#R), planning "
               "intervals (#I), planning time per interval (PT), interval duration (IT), total simulated time (TT) "
               "and total distance driven by the team (TD), beside the paper's row for its counterpart scene where "
               "the paper's numbers are restated (SunCG#1 3 robots, MP3D#1 6, Lab 300 m² 6). PT is this 2-core "
               "machine's wall clock while the sweep ran; the paper's is a 4-core desktop.")
    out.text("table3_timing.md", C.markdown_table(headers, rows, caption))
    out.text("table3_timing.tex", C.latex_table(headers, rows, caption, "tab:timing"))
    headers = ["Scene", "R", "PT (ms)", "PT max (ms)", "maps (ms)", "tasks (ms)", "assign (ms)", "route (ms)",
               "smooth (ms)", "Wall (s)"]
    caption = (f"Table 3, stages: planning time per interval by stage, ms ({s.profile} profile; means over intervals "
               "that had tasks), and the run's wall clock.")
    out.text("table3_stages.md", C.markdown_table(headers, stages, caption))
    out.text("table3_stages.tex", C.latex_table(headers, stages, caption, "tab:timing_stages"))


def table_eleven_methods(ctx, out):
    method_table(ctx, out, "eleven_methods", "M", "table_eleven_methods",
                 "all eleven methods on the four reference scenes", {**PAPER_TABLE1, **PAPER_TABLE2})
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
