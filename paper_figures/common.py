"""Shared helpers of the figure scripts: finding sweeps in a results folder, reading result files
(summary.csv, run.json, paths.csv, reconstruction.ply, interval dumps), writing figures and tables.

The scripts read result files only; they never run a solver. A results folder holds one
sub-folder per sweep (RESULTS/<sweep>/{sweep.json, summary.csv, runs/<key>/...}), as written by
`omtscan experiment run CONFIG --out RESULTS/<sweep>` (scripts/run-quick-sweeps does exactly that),
and optionally scan folders with interval dumps (RESULTS/interval_dump/{run.json, intervals/}).
"""

import functools
import json
import os
import struct
import sys
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

# Method names as the paper prints them, in the order of its tables.
METHOD_LABELS = {
    "full": "Full", "no_tv": "NoTV", "no_tsp": "NoTSP", "no_lloyd": "NoLloyd",
    "no_refine": "NoRefine", "no_po": "NoPO", "grd": "GRD", "seg": "SEG", "mtsp": "mTSP",
    "amtsp": "AmTSP", "ub": "UB",
}
METHOD_ORDER = list(METHOD_LABELS)
ROBOT_COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
                "#17becf", "#bcbd22", "#7f7f7f"]

plt.rcParams.update({
    "figure.dpi": 100, "savefig.dpi": 130, "font.size": 9, "axes.titlesize": 9,
    "axes.labelsize": 9, "legend.fontsize": 7.5, "axes.grid": True, "grid.alpha": 0.3,
    "pdf.fonttype": 42,
})


class Skip(Exception):
    """A figure cannot be made from this results folder (a sweep is missing); not an error."""


def label(method):
    return METHOD_LABELS.get(method, method)


def method_sort_key(m):
    return (METHOD_ORDER.index(m) if m in METHOD_ORDER else len(METHOD_ORDER), m)


def scene_label(spec):
    """A short name for a scene spec: builtin:narrow_cross -> narrow_cross, a world path -> its stem."""
    if spec.startswith("builtin:"):
        return spec[len("builtin:"):]
    if spec.startswith("apartment:"):
        parts = spec.split(":")
        return f"apartment {parts[1]} ({parts[2]} m²)" if len(parts) == 3 else spec
    return os.path.splitext(os.path.basename(spec))[0]


# ---- sweeps ------------------------------------------------------------------------------------

class Sweep:
    """One sweep's result folder: its manifest, summary table and run folders."""

    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "sweep.json")) as f:
            self.manifest = json.load(f)
        self.name = self.manifest.get("sweep", os.path.basename(folder))
        self.profile = self.manifest.get("profile", "?")
        summary = os.path.join(folder, "summary.csv")
        if not os.path.exists(summary):
            raise Skip(f"{folder} has no summary.csv (run `omtscan experiment collect {folder}`)")
        df = pd.read_csv(summary, keep_default_na=True)
        self.all_runs = df
        self.runs = df[df["status"] == "ok"].copy()
        self.failed = int((df["status"] == "failed").sum())
        self._json = {}

    def run_dir(self, key):
        return os.path.join(self.folder, "runs", key)

    def run_json(self, key):
        if key not in self._json:
            with open(os.path.join(self.run_dir(key), "run.json")) as f:
                self._json[key] = json.load(f)
        return self._json[key]

    def require(self, n=1, what="runs"):
        if len(self.runs) < n:
            raise Skip(f"sweep '{self.name}' has {len(self.runs)} finished {what} (needs {n})")
        return self.runs

    def note(self):
        """'(quick profile, 24 runs)' for titles; failed runs are mentioned."""
        s = f"{self.profile} profile, {len(self.runs)} runs"
        if self.failed:
            s += f", {self.failed} failed"
        return s


def find_sweeps(results):
    """name -> Sweep for every sub-folder of `results` with a sweep.json (and the folder itself)."""
    found = {}
    candidates = [results] + [os.path.join(results, d) for d in sorted(os.listdir(results))]
    for c in candidates:
        if os.path.isfile(os.path.join(c, "sweep.json")):
            try:
                s = Sweep(c)
            except Skip as e:
                print(f"  note: {e}", file=sys.stderr)
                continue
            found.setdefault(s.name, s)
    return found


def need_sweep(sweeps, name, config=None):
    if name not in sweeps:
        cfg = config or f"experiments/configs/{name}.yaml"
        raise Skip(f"no '{name}' sweep in the results (run `omtscan experiment run {cfg} --out RESULTS/{name}`)")
    return sweeps[name]


def find_dump_runs(results, max_depth=4):
    """Scan folders with interval dumps (run.json + intervals/000/meta.json), shallowest first."""
    out = []
    base = results.rstrip(os.sep).count(os.sep)
    for root, dirs, files in os.walk(results):
        depth = root.count(os.sep) - base
        if depth >= max_depth:
            dirs[:] = []
        if "run.json" in files and os.path.isfile(os.path.join(root, "intervals", "000", "meta.json")):
            out.append(root)
        dirs.sort()
        if os.path.basename(root) == "figures":
            dirs[:] = []
    out.sort(key=lambda p: (p.count(os.sep), p))
    return out


# ---- one run's files -----------------------------------------------------------------------------

def timeline(run):
    """DataFrame of a run's timeline (interval, t, frames, completeness_pct, accuracy_m)."""
    t = pd.DataFrame(run.get("timeline", []))
    if t.empty:
        return t
    return t.sort_values("frames")


def intervals(run):
    return run.get("intervals", [])


def read_paths(run_folder):
    p = os.path.join(run_folder, "paths.csv")
    if not os.path.exists(p):
        return None
    return pd.read_csv(p)


def read_ply_points(path, max_points=None):
    """Vertices (N x 3 float32) of a binary little-endian PLY (omtscan's reconstruction.ply)."""
    with open(path, "rb") as f:
        header = b""
        while not header.endswith(b"end_header\n"):
            line = f.readline()
            if not line:
                raise ValueError(f"{path}: no end_header")
            header += line
        text = header.decode("ascii", "replace").splitlines()
        if "format binary_little_endian 1.0" not in text:
            raise ValueError(f"{path}: not binary little-endian")
        n = 0
        props = []
        in_vertex = False
        for line in text:
            w = line.split()
            if w[:2] == ["element", "vertex"]:
                n, in_vertex = int(w[2]), True
            elif w and w[0] == "element":
                in_vertex = False
            elif in_vertex and w[:1] == ["property"] and w[1] == "float":
                props.append(w[2])
        data = np.frombuffer(f.read(n * 4 * len(props)), dtype="<f4").reshape(n, len(props))
    pts = data[:, [props.index("x"), props.index("y"), props.index("z")]]
    if max_points and len(pts) > max_points:
        pts = pts[:: int(np.ceil(len(pts) / max_points))]
    return pts


@functools.lru_cache(maxsize=128)
def reconstruction_image(run_folder, cell=0.05, z_band=(0.2, 2.0)):
    """Top view of the reconstructed surface: (image, extent) with cells holding surface points,
    or None without a reconstruction.ply. Walls and furniture show; the floor does not. Cached:
    a gallery asks for each run twice (its row's extent, then its panel); do not modify it."""
    p = os.path.join(run_folder, "reconstruction.ply")
    if not os.path.exists(p):
        return None
    try:
        pts = read_ply_points(p)
    except (OSError, ValueError):
        return None
    pts = pts[(pts[:, 2] >= z_band[0]) & (pts[:, 2] <= z_band[1])]
    if len(pts) == 0:
        return None
    lo = pts[:, :2].min(axis=0) - 0.3
    hi = pts[:, :2].max(axis=0) + 0.3
    nx = max(1, int(np.ceil((hi[0] - lo[0]) / cell)))
    ny = max(1, int(np.ceil((hi[1] - lo[1]) / cell)))
    h, _, _ = np.histogram2d(pts[:, 0], pts[:, 1], bins=[nx, ny], range=[[lo[0], hi[0]], [lo[1], hi[1]]])
    return (h.T > 0).astype(float), (lo[0], hi[0], lo[1], hi[1])


def draw_run_paths(ax, run_folder, run=None, title=None, legend=False):
    """A run's top view: reconstructed surfaces in grey, each robot's driven path in its colour,
    start circles and end dots (the style of the paper's path figures)."""
    img = reconstruction_image(run_folder)
    if img is not None:
        im, ext = img
        ax.imshow(np.ma.masked_where(im == 0, im), extent=ext, origin="lower", cmap="Greys", vmin=0, vmax=1.6,
                  interpolation="nearest")
    paths = read_paths(run_folder)
    if paths is not None and len(paths):
        for r, g in paths.groupby("robot"):
            c = ROBOT_COLORS[int(r) % len(ROBOT_COLORS)]
            ax.plot(g["x"], g["y"], "-", color=c, lw=1.0, alpha=0.9, label=f"robot {int(r)}")
            ax.plot(g["x"].iloc[0], g["y"].iloc[0], "o", mfc="none", mec=c, ms=6, mew=1.2)
            ax.plot(g["x"].iloc[-1], g["y"].iloc[-1], "o", color=c, ms=3.5)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    if title:
        ax.set_title(title, fontsize=8)
    if legend and paths is not None:
        ax.legend(loc="lower right", fontsize=6, frameon=True)


def metrics_line(row):
    """'C 71.0%  E 44 m  COV 0.12' from a summary row."""
    parts = []
    if pd.notna(row.get("completeness_pct")):
        parts.append(f"C {row['completeness_pct']:.1f}%")
    if pd.notna(row.get("energy_m")):
        parts.append(f"E {row['energy_m']:.0f} m")
    if pd.notna(row.get("load_balance_cov")):
        parts.append(f"COV {row['load_balance_cov']:.2f}")
    return "  ".join(parts)


# ---- curves over frames ------------------------------------------------------------------------

def curve_on_frames(runs_tl, column, grid):
    """Each run's timeline value at the given frame counts (step-wise: the value of the last interval
    at or before that many frames; after a run ends its final value holds). Returns runs x grid."""
    rows = []
    for tl in runs_tl:
        if tl.empty or column not in tl:
            continue
        f = tl["frames"].to_numpy(dtype=float)
        v = tl[column].to_numpy(dtype=float)
        idx = np.searchsorted(f, grid, side="right") - 1
        vals = np.where(idx >= 0, v[np.clip(idx, 0, len(v) - 1)], np.nan)
        rows.append(vals)
    return np.array(rows)


def band_plot(ax, grid, values, color, name):
    """Mean line with a +-1 std band over runs (NaN where no run has reached that frame count)."""
    if values.size == 0:
        return
    with warnings.catch_warnings():  # columns before any run's first interval are all NaN
        warnings.simplefilter("ignore", RuntimeWarning)
        mean = np.nanmean(values, axis=0)
        std = np.nanstd(values, axis=0)
    ax.plot(grid, mean, color=color, lw=1.4, label=name)
    ax.fill_between(grid, mean - std, mean + std, color=color, alpha=0.18, lw=0)


# ---- output ------------------------------------------------------------------------------------

class Output:
    """Where figures and tables go; remembers what was written for the summary."""

    def __init__(self, folder):
        self.folder = folder
        os.makedirs(folder, exist_ok=True)
        self.written = []

    def figure(self, fig, name):
        for ext in ("png", "pdf"):
            path = os.path.join(self.folder, f"{name}.{ext}")
            tmp = path + ".tmp"
            fig.savefig(tmp, format=ext, bbox_inches="tight")
            os.replace(tmp, path)
            self.written.append(path)
        plt.close(fig)

    def text(self, name, content):
        path = os.path.join(self.folder, name)
        with open(path + ".tmp", "w") as f:
            f.write(content)
        os.replace(path + ".tmp", path)
        self.written.append(path)


def fmt_value(v, digits):
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:.{digits}f}"


def markdown_table(headers, rows, caption=None):
    lines = []
    if caption:
        lines += [caption, ""]
    lines.append("| " + " | ".join(headers) + " |")
    lines.append("|" + "|".join("---" if i == 0 else "---:" for i in range(len(headers))) + "|")
    for r in rows:
        lines.append("| " + " | ".join(r) + " |")
    return "\n".join(lines) + "\n"


def latex_escape(s):
    return (s.replace("\\", "\\textbackslash{}").replace("_", "\\_").replace("%", "\\%").replace("&", "\\&")
            .replace("#", "\\#").replace("^2", "$^2$").replace("²", "$^2$").replace("±", "$\\pm$"))


def latex_table(headers, rows, caption, label_):
    cols = "l" + "r" * (len(headers) - 1)
    out = ["\\begin{table}[t]", "\\centering", f"\\caption{{{latex_escape(caption)}}}", f"\\label{{{label_}}}",
           f"\\begin{{tabular}}{{{cols}}}", "\\toprule",
           " & ".join(latex_escape(h) for h in headers) + " \\\\", "\\midrule"]
    for r in rows:
        out.append(" & ".join(latex_escape(c) for c in r) + " \\\\")
    out += ["\\bottomrule", "\\end{tabular}", "\\end{table}"]
    return "\n".join(out) + "\n"


def mean_std(series, digits):
    s = pd.to_numeric(series, errors="coerce").dropna()
    if s.empty:
        return "-"
    if len(s) == 1:
        return f"{s.iloc[0]:.{digits}f}"
    return f"{s.mean():.{digits}f} ± {s.std(ddof=0):.{digits}f}"


def png_ok(path):
    """True when the file is a PNG with a sane IHDR (signature, chunk type, non-zero size)."""
    try:
        with open(path, "rb") as f:
            head = f.read(33)
    except OSError:
        return False
    if len(head) < 33 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return False
    w, h = struct.unpack(">II", head[16:24])
    return w > 0 and h > 0
