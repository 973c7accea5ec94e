#!/usr/bin/python3
"""Regenerates every figure and table of the paper from a results folder.

    /usr/bin/python3 paper_figures/make_all.py RESULTS [--out DIR] [--only fig11,table1,...]

RESULTS holds one sub-folder per sweep (RESULTS/ablation, RESULTS/comparison, ...; each written by
`omtscan experiment run experiments/configs/NAME.yaml --out RESULTS/NAME`) and, for Figs. 4, 5, 8
and 9, a scan with interval dumps (RESULTS/interval_dump). Figures go to RESULTS/figures/ as PNG and
PDF, tables as Markdown and LaTeX. A figure whose sweep is missing is skipped with a message; the
exit status is non-zero only when a figure fails for another reason.

Reads result files only (sweep.json, summary.csv, run.json, paths.csv, reconstruction.ply,
intervals/); never runs a solver. Needs matplotlib, numpy and pandas (Debian's python3-matplotlib,
python3-numpy, python3-pandas).
"""

import argparse
import os
import sys
import time
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import common as C  # noqa: E402
import fig_curves  # noqa: E402
import fig_intervals  # noqa: E402
import fig_params  # noqa: E402
import fig_paths  # noqa: E402
import fig_waste  # noqa: E402
import tables  # noqa: E402


class Context:
    def __init__(self, results):
        self.results = results
        self.sweeps = C.find_sweeps(results)
        self.dump = None

    def sweep(self, name):
        return C.need_sweep(self.sweeps, name)


# Every output, in paper order. The names are the file stems (check_outputs.py reads this list).
ALL = (fig_intervals.FIGURES + fig_paths.FIGURES_EARLY + fig_curves.FIGURES_ABLATION + fig_params.FIGURES_12_13
       + fig_paths.FIGURES_13 + fig_curves.FIGURES_COMPARISON + fig_curves.FIGURES_15 + fig_params.FIGURES_16
       + fig_paths.FIGURES_LATE + tables.TABLES + fig_waste.FIGURES)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="results folder (one sub-folder per sweep)")
    ap.add_argument("--out", help="output folder (default RESULTS/figures)")
    ap.add_argument("--only", help="comma-separated output names or prefixes (fig11,table1,...)")
    ap.add_argument("--list", action="store_true", help="print the output names and exit")
    a = ap.parse_args(argv)
    if a.list:
        for name, _ in ALL:
            print(name)
        return 0
    if not os.path.isdir(a.results):
        print(f"make_all.py: no results folder {a.results}", file=sys.stderr)
        return 1
    out = C.Output(a.out or os.path.join(a.results, "figures"))
    ctx = Context(a.results)
    found = ", ".join(f"{n} ({s.note()})" for n, s in sorted(ctx.sweeps.items())) or "none"
    print(f"results {a.results}: sweeps {found}")
    only = [x.strip() for x in a.only.split(",")] if a.only else None
    made, skipped, failed = [], [], []
    for name, fn in ALL:
        if only and not any(name.startswith(o) for o in only):
            continue
        t0 = time.time()
        try:
            fn(ctx, out)
            made.append(name)
            print(f"  made    {name} ({time.time() - t0:.1f} s)")
        except C.Skip as e:
            skipped.append(name)
            print(f"  skipped {name}: {e}")
        except Exception:  # one broken figure must not stop the others
            failed.append(name)
            print(f"  FAILED  {name}:\n{traceback.format_exc()}", file=sys.stderr)
    print(f"{len(made)} made, {len(skipped)} skipped, {len(failed)} failed; output in {out.folder}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
