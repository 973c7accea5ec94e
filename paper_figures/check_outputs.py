#!/usr/bin/python3
"""Checks a figures folder: every figure of make_all.py exists as PNG and PDF, each PNG is a valid,
decodable, non-blank image, and every table exists as Markdown and LaTeX.

    /usr/bin/python3 paper_figures/check_outputs.py FIGURES_DIR [--allow-missing fig04,...]

Exit status 0 when all is there, 1 otherwise (each problem is printed)."""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import common as C  # noqa: E402


def expected():
    import make_all
    return [name for name, _ in make_all.ALL]


def check(folder, allow_missing=()):
    import matplotlib.image as mpimg
    import numpy as np

    problems = []
    for name in expected():
        if any(name.startswith(a) for a in allow_missing):
            continue
        if name.startswith("table"):
            for ext in ("md", "tex"):
                p = os.path.join(folder, f"{name}.{ext}")
                if not os.path.isfile(p) or os.path.getsize(p) == 0:
                    problems.append(f"{name}.{ext}: missing or empty")
            continue
        png = os.path.join(folder, f"{name}.png")
        pdf = os.path.join(folder, f"{name}.pdf")
        if not os.path.isfile(png):
            problems.append(f"{name}.png: missing")
            continue
        if not C.png_ok(png):
            problems.append(f"{name}.png: not a valid PNG")
            continue
        try:
            img = mpimg.imread(png)
        except Exception as e:  # noqa: BLE001 - any decoding error is the finding
            problems.append(f"{name}.png: cannot be decoded ({e})")
            continue
        if img.ndim < 2 or min(img.shape[:2]) < 50:
            problems.append(f"{name}.png: implausible size {img.shape}")
        elif float(np.std(img[..., :3] if img.ndim == 3 else img)) < 1e-3:
            problems.append(f"{name}.png: blank image")
        if not os.path.isfile(pdf) or open(pdf, "rb").read(5) != b"%PDF-":
            problems.append(f"{name}.pdf: missing or not a PDF")
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--allow-missing", default="", help="comma-separated names or prefixes that may be absent")
    a = ap.parse_args(argv)
    allow = [x for x in a.allow_missing.split(",") if x]
    problems = check(a.folder, allow)
    for p in problems:
        print(f"check_outputs: {p}", file=sys.stderr)
    n = len(expected())
    print(f"check_outputs: {n - len(allow)} outputs expected in {a.folder}, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
