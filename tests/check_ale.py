#!/usr/bin/env python3
"""Checks of ALE scenes (prm/ale): conservation through the remap. Used by
ctest; prints the measured numbers and exits 1 when a bound is not met."""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check import fail, output_directory, run, summary_value  # noqa: E402


def conservation(args):
    """Mass (with what left the mesh), momentum along an axis and the
    energy balance (with the kinetic energy the remap dissipates) at every
    history row."""
    out = run([args.shism, args.scene])
    with open(output_directory(args.scene) + "/history.csv") as f:
        history = list(csv.DictReader(f))
    mass = max(abs(float(r["mass_error"])) for r in history)
    axis = f"momentum_{args.axis}"
    p0 = float(history[0][axis])
    momentum = max(abs(float(r[axis]) - p0) for r in history) / abs(p0)
    energy = summary_value(out, "largest relative energy error")
    first, last = history[0], history[-1]
    dissipated = float(last["remap_dissipation"]) / float(first["kinetic"])
    print(f"mass {mass:.2e}, momentum along {args.axis} {momentum:.2e}, energy balance "
          f"{energy:.2e}; the remap dissipated {dissipated:.3e} of the initial kinetic energy")
    for name, value in (("mass", mass), ("momentum", momentum), ("energy", energy)):
        if not value <= args.tol:
            fail(f"{name} error {value} > {args.tol}")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--shism", required=True)
    sub = p.add_subparsers(dest="what", required=True)
    c = sub.add_parser("conservation")
    c.add_argument("scene")
    c.add_argument("--axis", default="x")
    c.add_argument("--tol", type=float, required=True)
    args = p.parse_args()
    {"conservation": conservation}[args.what](args)
    print("CHECK PASSED")


if __name__ == "__main__":
    main()
