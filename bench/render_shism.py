#!/usr/bin/env python3
"""Render a SHISM run from its VTU output: the target's material (cells
shaded by volume fraction, coloured by equivalent plastic strain) and the
rod's mesh, in the r-z plane mirrored about the axis, at the output times
given. Usage:
    render_shism.py OUTPUT_DIR OUT.png [--times t1 t2 ...] [--window r y0 y1]
(/usr/bin/python3 with Debian's python3-matplotlib)."""
import argparse
import glob
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu_reader  # noqa: E402


def records(directory, body):
    """(time, vtu file) of a body's PVD record."""
    text = open(os.path.join(directory, body + ".pvd")).read()
    out = []
    for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text):
        pvtu = os.path.join(directory, f)
        piece = re.findall(r'Source="([^"]+)"', open(pvtu).read())
        out.append((float(t), [os.path.join(directory, p) for p in piece]))
    return out


def cells(files):
    """Quads (m, 4, 2) in mm and per-cell fields."""
    polys, fields = [], {}
    for f in files:
        d = vtu_reader.read(f)
        p = d["points"][:, :2] * 1e3
        c = d["cells"]
        polys.append(p[c])
        for name in ("volume_fraction", "plastic_strain"):
            if name in d:
                a = d[name]
                a = a[c][:, 0] if a.shape[0] == p.shape[0] else a
                fields.setdefault(name, []).append(a)
    return np.concatenate(polys), {k: np.concatenate(v) for k, v in fields.items()}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("directory")
    ap.add_argument("output")
    ap.add_argument("--times", type=float, nargs="*")
    ap.add_argument("--window", type=float, nargs=3, default=[25., -30., 40.],
                    help="half width r and y range, mm")
    a = ap.parse_args()
    plate, rod = records(a.directory, "plate"), records(a.directory, "rod")
    chosen = range(len(plate)) if not a.times else \
        [min(range(len(plate)), key=lambda i: abs(plate[i][0] - t)) for t in a.times]
    chosen = list(chosen)
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.2 * len(chosen), 5.), squeeze=False)
    for ax, i in zip(axes[0], chosen):
        t, files = plate[i]
        q, f = cells(files)
        phi = f["volume_fraction"]
        keep = phi > 0.5
        for mirror in (1., -1.):
            qq = q[keep].copy()
            qq[..., 0] *= mirror
            ax.add_collection(PolyCollection(qq, array=f["plastic_strain"][keep], cmap="viridis",
                                             clim=(0., 1.), edgecolors="none"))
        rq, _ = cells(rod[i][1])
        for mirror in (1., -1.):
            rr = rq.copy()
            rr[..., 0] *= mirror
            ax.add_collection(PolyCollection(rr, facecolors="0.6", edgecolors="0.3", linewidths=0.1))
        ax.set_xlim(-a.window[0], a.window[0])
        ax.set_ylim(a.window[1], a.window[2])
        ax.set_aspect("equal")
        ax.set_title(f"t = {1e6 * t:.0f} us", fontsize=9)
        ax.set_xlabel("r, mm")
    axes[0][0].set_ylabel("z, mm")
    fig.tight_layout()
    fig.savefig(a.output, dpi=150)


if __name__ == "__main__":
    main()
