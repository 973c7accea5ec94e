#!/usr/bin/python3
"""ctest paper_figures_synthetic: the figure scripts on tiny synthetic results folders.

1. every sweep present: every figure and table is made and passes check_outputs;
2. only the ablation sweep and the interval dump: those figures are made, the others are skipped
   with a message, and the exit status is still 0;
3. an empty results folder: nothing is made, nothing fails.

    /usr/bin/python3 paper_figures/tests/test_synthetic.py WORK_DIR
Exit 0 on success, 1 on failure, 77 (skip) without matplotlib/numpy/pandas."""

import contextlib
import io
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

try:
    import matplotlib  # noqa: F401
    import numpy  # noqa: F401
    import pandas  # noqa: F401
except ImportError as e:
    print(f"SKIP: {e} (install python3-matplotlib python3-numpy python3-pandas)")
    sys.exit(77)

import check_outputs  # noqa: E402
import make_all  # noqa: E402
import make_synthetic  # noqa: E402

failures = []


def expect(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run_make_all(results):
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = make_all.main([results])
    text = buf.getvalue()
    print(text)
    return rc, text


def main():
    work = sys.argv[1] if len(sys.argv) > 1 else "/tmp/omtscan_figures_synthetic"
    shutil.rmtree(work, ignore_errors=True)
    names = [n for n, _ in make_all.ALL]

    full = os.path.join(work, "all")
    make_synthetic.make(full)
    rc, text = run_make_all(full)
    expect(rc == 0, "all sweeps: make_all exits 0")
    expect(f"{len(names)} made, 0 skipped, 0 failed" in text, "all sweeps: every output made, nothing skipped")
    problems = check_outputs.check(os.path.join(full, "figures"))
    for p in problems:
        print("   ", p)
    expect(not problems, f"all sweeps: check_outputs finds every one of {len(names)} outputs valid")
    t1 = open(os.path.join(full, "figures", "table1_ablation.md")).read()
    expect("| Full |" in t1 and "| NoPO |" in t1 and "0.525" in t1 and "81.90" in t1 and "0.0576" in t1,
           "table 1 lists the methods and every method's paper numbers")
    paired = open(os.path.join(full, "figures", "table1_ablation_paired.md")).read()
    expect("| NoPO |" in paired and "| Full |" not in paired and "±" in paired,
           "table 1's paired differences list each method against Full")
    tex = open(os.path.join(full, "figures", "table3_timing.tex")).read()
    expect("\\begin{tabular}" in tex and "\\_" not in tex.split("\\caption")[0], "table 3 is LaTeX")

    part = os.path.join(work, "part")
    make_synthetic.make(part, only={"ablation", "interval_dump"})
    rc, text = run_make_all(part)
    expect(rc == 0, "ablation only: make_all still exits 0")
    fig = os.path.join(part, "figures")
    for n in ("fig11_ablation", "fig04_scan_progress", "fig08_interval_pipeline"):
        expect(os.path.isfile(os.path.join(fig, n + ".png")), f"ablation only: {n} made")
    expect(not os.path.exists(os.path.join(fig, "fig14_comparison.png")), "ablation only: no fig14")
    expect("skipped fig14_comparison: no 'comparison' sweep" in text, "ablation only: fig14 skip says why")
    expect("ablation (synthetic profile, 23 runs, 1 failed)" in text, "ablation only: the failed run is counted, not used")

    empty = os.path.join(work, "empty")
    os.makedirs(empty)
    rc, text = run_make_all(empty)
    expect(rc == 0 and "0 made" in text and "0 failed" in text, "empty folder: nothing made, nothing failed")

    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
