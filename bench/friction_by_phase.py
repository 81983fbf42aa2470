#!/usr/bin/python3
"""Where a SHISM perforation dissipates its friction: the contact history
(contact-<pair>.csv) split at the tip's positions (penetrator.csv) where
the nose has entered the plate, is whole in it, has left it, and the rest
(the shank alone in the hole); with the penetrator's speed at each split
and the normal contact force at given times. doc/shism.md compares three
meshes of shot 1831 with it.

    bench/friction_by_phase.py RUN_DIRECTORY [...] [--pair nose]
        [--nose-length 9.26e-3] [--plate-thickness 12.7e-3] [--times 30,40,50]

The defaults are the Forrestal block's (prm/forrestal/common.prm); the
tip's position is that of the target's frame (front face at 0, the rod
flying in -y).
"""
import argparse
import bisect
import csv
import os


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("runs", nargs="+")
    p.add_argument("--pair", default="nose")
    p.add_argument("--nose-length", type=float, default=9.26e-3)
    p.add_argument("--plate-thickness", type=float, default=12.7e-3)
    p.add_argument("--times", default="30,40,50,60,70,80", help="µs, for the normal force")
    a = p.parse_args()
    splits = [("nose entering", -a.nose_length),
              ("nose whole in the plate", -a.plate_thickness),
              ("nose leaving", -(a.plate_thickness + a.nose_length))]
    times = [float(t) for t in a.times.split(",")]
    for run in a.runs:
        tip = rows(os.path.join(run, "penetrator.csv"))
        contact = rows(os.path.join(run, f"contact-{a.pair}.csv"))
        tip_time = [float(r["time"]) for r in tip]
        print(run)
        before, phase = 0., 0
        for c in contact:
            i = min(bisect.bisect(tip_time, float(c["time"])), len(tip) - 1)
            if phase < len(splits) and float(tip[i]["tip_y"]) < splits[phase][1]:
                friction = float(c["friction_dissipation"])
                print(f"  {splits[phase][0]:24s} friction {friction - before:7.1f} J "
                      f"(to {1e6 * float(c['time']):6.1f} us, {float(tip[i]['axial_velocity']):6.1f} m/s)")
                before, phase = friction, phase + 1
        end = contact[-1]
        print(f"  {'the rest':24s} friction {float(end['friction_dissipation']) - before:7.1f} J "
              f"(to {1e6 * float(end['time']):6.1f} us, {float(tip[-1]['axial_velocity']):6.1f} m/s)")
        force = []
        for t in times:
            nearest = min(contact, key=lambda c: abs(1e6 * float(c["time"]) - t))
            force.append(f"{t:g} us {float(nearest['normal_force']) / 1e3:.0f}")
        print("  normal force, kN: " + ", ".join(force))


if __name__ == "__main__":
    main()
