#!/usr/bin/env python3
"""Checks of ALE scenes (prm/ale): conservation through the remap. Used by
ctest; prints the measured numbers and exits 1 when a bound is not met."""
import argparse
import csv
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check import fail, output_directory, run, summary_value  # noqa: E402
from shism_summary import penetrator_verdict, residual_velocity  # noqa: E402
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bench"))
from vtu_reader import read_flat  # noqa: E402


def momentum_drift(history, axis):
    """Largest change of the momentum along an axis, counting what the
    remap carried out of the mesh and the supports' reactions gave,
    relative to the initial momentum."""
    def total(r):
        return (float(r[f"momentum_{axis}"]) + float(r[f"outflow_momentum_{axis}"]) -
                float(r[f"support_impulse_{axis}"]))
    p0 = total(history[0])
    return max(abs(total(r) - p0) for r in history) / abs(p0)


def conservation_errors(out, directory, axis):
    """Mass (with what left the mesh), momentum along an axis (with the
    outflow) over every history row, and the run's energy balance."""
    with open(directory + "/history.csv") as f:
        history = list(csv.DictReader(f))
    mass = max(abs(float(r["mass_error"])) for r in history)
    return history, {"mass": mass, "momentum": momentum_drift(history, axis),
                     "energy": summary_value(out, "largest relative energy error")}


def require_conserved(errors, tol, label=""):
    """Fails on the first of conservation_errors() above tol; label starts
    the message (e.g. which run)."""
    for name, value in errors.items():
        if not value <= tol:
            fail(f"{label}{name} error {value} > {tol}")


def material_line(out, body):
    """The summary's 'material of <body>' line as numbers."""
    m = re.search(rf"material of {body}: volume = (\S+) m\^3, centroid = \(([^)]*)\) m, "
                  rf"mixed cells = (\d+), volume fraction in \[(\S+), (\S+)\], velocity in (.*) m/s",
                  out)
    if not m:
        fail(f"no material summary of {body} in the output")
    ranges = [[float(v) for v in r.split(", ")] for r in re.findall(r"\[([^\]]*)\]", m.group(6))]
    return {"volume": float(m.group(1)), "centroid": [float(v) for v in m.group(2).split()],
            "mixed": int(m.group(3)), "phi": (float(m.group(4)), float(m.group(5))),
            "velocity": ranges}


def translation(args):
    """A block of material translating through void on an Eulerian mesh:
    mass and momentum exact, the interface at most `--width` cells wide,
    the centroid where the shift puts it, no new velocity extrema."""
    out = run([args.shism, args.scene])
    with open(output_directory(args.scene) + "/history.csv") as f:
        history = list(csv.DictReader(f))
    mass = max(abs(float(r["mass_error"])) for r in history)
    momentum = max(momentum_drift(history, axis)
                   for axis, v in zip("xyz", args.velocity) if v != 0.)
    m = material_line(out, args.body)
    t = float(history[-1]["time"])
    expected = [c + v * t for c, v in zip(args.centroid, args.velocity)]
    shift = max(abs(a - b) for a, b in zip(m["centroid"], expected)) / args.cell
    width = m["mixed"] / (args.perimeter / args.cell)
    v_dev = max(max(abs(lo - v), abs(hi - v)) for (lo, hi), v in zip(m["velocity"], args.velocity))
    print(f"mass {mass:.2e}, momentum {momentum:.2e}, centroid off by {shift:.2e} cells, "
          f"{m['mixed']} mixed cells: interface {width:.2f} cells wide, volume fraction in "
          f"[{m['phi'][0]}, {m['phi'][1]}], velocity off by at most {v_dev:.2e}")
    checks = [("mass", mass, 1e-12), ("momentum", momentum, 1e-12)]
    if not args.conservation_only:
        checks += [("centroid", shift, 0.1), ("interface width", width, args.width),
                   ("velocity extrema", v_dev, 1e-12 * max(map(abs, args.velocity)))]
    for name, value, bound in checks:
        if not value <= bound:
            fail(f"{name}: {value} > {bound}")
    if not (m["phi"][0] >= 0. and m["phi"][1] <= 1.):
        fail(f"volume fraction outside [0, 1]: {m['phi']}")


def tracking(args):
    """A block at rest on an Eulerian mesh that tracks another body moving
    at a known velocity: the mesh offset equal to that body's displacement,
    the block's mass exact, its centroid in place, its velocity still zero."""
    out = run([args.shism, args.scene])
    with open(output_directory(args.scene) + "/history.csv") as f:
        history = list(csv.DictReader(f))
    t = float(history[-1]["time"])
    mass = max(abs(float(r["mass_error"])) for r in history)
    m = re.search(rf"mesh offset of {args.body} = (.*) m", out)
    if not m:
        fail(f"no mesh offset of {args.body} in the output")
    offset = [float(v) for v in m.group(1).split()]
    expected = [v * t for v in args.velocity]
    offset_error = max(abs(a - b) for a, b in zip(offset, expected)) / max(map(abs, expected))
    block = material_line(out, args.body)
    shift = max(abs(a - b) for a, b in zip(block["centroid"], args.centroid)) / args.cell
    speed = max(max(abs(lo), abs(hi)) for lo, hi in block["velocity"])
    print(f"mesh offset {offset} against {expected} (relative error {offset_error:.2e}), "
          f"mass {mass:.2e}, centroid off by {shift:.2e} cells, {block['mixed']} mixed cells, "
          f"largest speed of the block {speed:.2e}")
    checks = [("mesh offset", offset_error, 1e-12), ("mass", mass, 1e-12),
              ("centroid", shift, 0.1),
              ("velocity extrema", speed, 1e-12 * max(map(abs, args.velocity)))]
    if args.band_departure is not None:
        departure = summary_value(out, f"band of {args.body}: largest departure from the "
                                       "Eulerian positions") / args.cell
        print(f"the smoothed band departed at most {departure:.2e} cells from the rigid motion")
        checks.append(("band departure", departure, args.band_departure))
    for name, value, bound in checks:
        if not value <= bound:
            fail(f"{name}: {value} > {bound}")


def chords(args):
    """The material chords of an ALE body with void (e.g. a rod's length
    and radius) against reference values, relative tolerance. With several
    --levels (global refinements of the body, coarse to fine) the tolerance
    holds at the finest, and with --min-error-ratio the largest error must
    fall by at least that factor from each level to the next."""
    largest = []
    for level in args.levels or [None]:
        command = [args.shism, args.scene]
        for setting in args.set or []:
            command += ["--set", setting]
        label = ""
        if level is not None:
            label = f"level {level}: "
            directory = f"{output_directory(args.scene)}-level-{level}"
            command += ["--set", f"Body {args.body}/Mesh/Global refinement={level}",
                        "--set", f"Output/Directory={directory}"]
        out = run(command)
        m = re.search(rf"material chords of {args.body} = (.*) m", out)
        if not m:
            fail(f"{label}no material chords of {args.body} in the output")
        measured = [float(v) for v in m.group(1).split()]
        errors = []
        for axis, (value, expected) in enumerate(zip(measured, args.expect)):
            errors.append((value - expected) / expected)
            print(f"{label}chord along axis {axis}: {value:.6g} m against {expected:.6g} m "
                  f"({100 * errors[-1]:+.2f} %)")
        largest.append(max(map(abs, errors)))
    for axis, error in enumerate(errors):
        if not abs(error) <= args.tol:
            fail(f"{label}chord along axis {axis} off by {error:+.3e} > {args.tol}")
    for coarse, fine in zip(largest, largest[1:]):
        ratio = coarse / fine if fine > 0. else float("inf")
        print(f"largest error {coarse:.3e} -> {fine:.3e}: falls by {ratio:.2f}")
        if args.min_error_ratio is not None and not ratio >= args.min_error_ratio:
            fail(f"the error falls by {ratio:.3f} < {args.min_error_ratio} from one level "
                 "to the next")


def frames(args):
    """A SHISM scene in the forward and the reverse-ballistic frame: both
    conserve mass, axial momentum (with the outflow) and energy, and the
    penetrator's speed relative to the target agrees, measured against the
    speed it lost."""
    speeds, times = [], []
    for frame in ("forward", "reverse ballistic"):
        directory = output_directory(args.scene) + "-" + frame.replace(" ", "-")
        out = run([args.shism, "--set", f"SHISM/Frame={frame}",
                   "--set", f"Output/Directory={directory}", args.scene])
        _, errors = conservation_errors(out, directory, "y")
        strike = float(re.search(r"SHISM: .*?, (\S+) m/s, ", out).group(1))
        # the speed at the last history row, with all its digits (the
        # summary prints six)
        with open(directory + "/penetrator.csv") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            fail(f"no penetrator.csv rows in the {frame} output")
        times.append(float(rows[-1]["time"]))
        speeds.append(float(rows[-1]["axial_velocity"]))
        overlap = float(re.search(r"mass lost to contact overlap .* kg = (\S+) of the plate",
                                  out).group(1))
        print(f"{frame}: axial velocity {speeds[-1]!r} m/s at t = {times[-1]!r} s (striking {strike:g}); mass "
              f"{errors['mass']:.2e}, momentum {errors['momentum']:.2e}, energy balance "
              f"{errors['energy']:.2e}, overlap {overlap:.2e} of the plate")
        if not overlap <= args.max_overlap:
            fail(f"{frame}: overlap {overlap} of the plate > {args.max_overlap}")
        require_conserved(errors, args.tol, f"{frame}: ")
    # (the traction-free interface's normals are least-squares fits of
    # positions that differ by the frames' translation: the steps agree to
    # round-off, not to the bit)
    if abs(times[0] - times[1]) > 1e-9 * times[0]:
        fail(f"the frames' last history rows are at different times: {times}")
    lost = strike - speeds[0]
    difference = abs(speeds[1] - speeds[0]) / lost
    print(f"frames differ by {abs(speeds[1] - speeds[0]):.3e} m/s, {difference:.2e} of the "
          f"{lost:.4f} m/s the penetrator lost")
    if not difference <= args.rel_tol:
        fail(f"frames differ by {difference:.3e} of the speed lost > {args.rel_tol}")


def decided(args):
    """A SHISM scene run to its end time and with 'SHISM/Stop when decided':
    the second ends earlier by at least --min-saving of the end time, with
    the same verdict and, when perforated, the same residual velocity to
    --rel-tol."""
    sets = [a for s in args.set or [] for a in ("--set", s)]
    results = []
    for stop in ("false", "true"):
        directory = output_directory(args.scene) + ("-decided" if stop == "true" else "-full")
        out = run([args.shism, *sets, "--set", f"SHISM/Stop when decided={stop}",
                   "--set", f"Output/Directory={directory}", args.scene])
        verdict, v = penetrator_verdict(out), residual_velocity(out)
        if verdict is None or v is None:
            fail(f"no verdict or residual velocity with 'Stop when decided = {stop}'")
        t = summary_value(out, "end time")
        results.append((verdict, v, t))
        print(f"Stop when decided = {stop}: {verdict} at t = {t:.6e} s, residual velocity "
              f"{v:.6f} m/s")
    (full_verdict, full_v, full_t), (early_verdict, early_v, early_t) = results
    if full_verdict.split()[0] != early_verdict.split()[0] or full_verdict.startswith("undecided"):
        fail(f"verdicts differ or undecided: '{full_verdict}' to the end, '{early_verdict}' "
             "when decided")
    saving = 1. - early_t / full_t
    print(f"ended {saving:.1%} of the end time earlier; residual velocities differ by "
          f"{abs(early_v - full_v):.3e} m/s")
    if not saving >= args.min_saving:
        fail(f"ended only {saving:.1%} earlier, expected at least {args.min_saving:.0%}")
    if abs(early_v - full_v) > args.rel_tol * max(full_v, 1e-300) and full_v > 0.:
        fail(f"residual velocity {early_v} when decided, {full_v} to the end: more than "
             f"{args.rel_tol} apart")


def meshes(args):
    """A SHISM shot at two cell sizes at the rod (--cell-sizes, coarse then
    fine; --outer outside the band): each residual velocity within
    --rel-tol of the measured --measured, and the two within --mesh-tol of
    each other (relative to the finer)."""
    sets = [a for s in args.set or [] for a in ("--set", s)]
    speeds = []
    for size in args.cell_sizes:
        directory = output_directory(args.scene) + f"-cells-{size:g}"
        out = run([args.shism, *sets, "--set", f"SHISM/Geometry/Cell size={size!r}",
                   "--set", f"SHISM/Geometry/Outer cell size={args.outer!r}",
                   "--set", f"Output/Directory={directory}", args.scene])
        v = residual_velocity(out)
        if v is None:
            fail(f"no residual velocity on {size:g} m cells")
        speeds.append(v)
        print(f"{size:g} m cells: residual velocity {v:.3f} m/s, "
              f"{(v - args.measured) / args.measured:+.2%} from the measured {args.measured:g}")
        if not abs(v - args.measured) <= args.rel_tol * args.measured:
            fail(f"{v} m/s on {size:g} m cells is more than {args.rel_tol:.0%} from {args.measured}")
    change = abs(speeds[0] - speeds[1]) / speeds[1]
    print(f"the meshes differ by {change:.2%}")
    if not change <= args.mesh_tol:
        fail(f"the meshes differ by {change:.3%} > {args.mesh_tol:.1%}")


def conservation(args):
    """Mass (with what left the mesh), momentum along an axis and the
    energy balance (with the kinetic energy the remap dissipates) at every
    history row."""
    out = run([args.shism, args.scene])
    history, errors = conservation_errors(out, output_directory(args.scene), args.axis)
    first, last = history[0], history[-1]
    dissipated = float(last["remap_dissipation"]) / float(first["kinetic"])
    print(f"mass {errors['mass']:.2e}, momentum along {args.axis} {errors['momentum']:.2e}, "
          f"energy balance {errors['energy']:.2e}; the remap dissipated {dissipated:.3e} of "
          f"the initial kinetic energy")
    require_conserved(errors, args.tol)


def remap_frequency(args):
    """A scene with void remapped every step and every --intervals[-1]
    steps: a consistent remap dissipates no more kinetic energy when it
    remaps more often (its error per remap shrinks with the mesh's motion),
    so the dissipation at the first interval is at most --max-ratio of that
    at the last, and below --max-fraction of the initial kinetic energy."""
    sets = [a for s in args.set or [] for a in ("--set", s)]
    dissipated = []
    for interval in args.intervals:
        directory = output_directory(args.scene) + f"-remap-interval-{interval}"
        out = run([args.shism, *sets, "--set", f"Body {args.body}/ALE/Remap interval={interval}",
                   "--set", f"Output/Directory={directory}", args.scene])
        history, errors = conservation_errors(out, directory, args.axis)
        require_conserved(errors, args.tol, f"remap interval {interval}: ")
        dissipated.append(float(history[-1]["remap_dissipation"]) /
                          float(history[0]["kinetic"]))
        print(f"remap interval {interval}: the remap dissipated {dissipated[-1]:.4e} of the "
              "initial kinetic energy")
    ratio = dissipated[0] / dissipated[-1]
    print(f"dissipation every {args.intervals[0]} step(s) / every {args.intervals[-1]}: "
          f"{ratio:.3f}")
    if not ratio <= args.max_ratio:
        fail(f"remapping more often dissipates {ratio:.3f} times as much > {args.max_ratio}")
    if not max(dissipated) <= args.max_fraction:
        fail(f"the remap dissipated {max(dissipated):.3e} > {args.max_fraction} of the "
             "initial kinetic energy")


def run_with_settings(args):
    """Runs args.scene with each --set of args.set: the output and the
    output directory (a set Output/Directory, else the scene's)."""
    sets = [a for kv in (args.set or []) for a in ("--set", kv)]
    out = run([args.shism] + sets + [args.scene])
    directory = next((kv.split("=", 1)[1] for kv in args.set or []
                      if kv.startswith("Output/Directory=")), output_directory(args.scene))
    return out, directory


def heated_block(args):
    """A heated block at rest beside void: the expansion's kinetic energy
    stays below the work of the Mie-Grueneisen isentrope from the thermal
    pressure p0 = Gamma0 rho0 e0 down to zero, 1/2 p0^2 / (rho0 c0^2) per
    volume (the reference is linear in tension, and along the isentrope the
    energy and with it the pressure fall: the bound is an upper one). The
    cells the block's faces cut must hold material and void."""
    out, directory = run_with_settings(args)
    with open(directory + "/history.csv") as f:
        history = list(csv.DictReader(f))
    errors = {"mass": max(abs(float(r["mass_error"])) for r in history),
              "energy": summary_value(out, "largest relative energy error")}
    p0 = args.gruneisen * args.density * args.energy
    bound = 0.5 * p0 ** 2 / (args.density * args.sound_speed ** 2) * args.volume
    kinetic = max(float(r["kinetic"]) for r in history)
    heat = float(history[0]["internal"])
    m = material_line(out, args.body)
    print(f"mixed cells {m['mixed']}; largest kinetic energy {kinetic:.1f} J against the "
          f"isentrope's {bound:.1f} J ({kinetic / heat:.2e} of the heat {heat:.1f} J); "
          f"mass {errors['mass']:.2e}, energy {errors['energy']:.2e}")
    if m["mixed"] == 0:
        fail("no mixed cells: the scene does not exercise the closure")
    if not errors["mass"] <= args.tol or not errors["energy"] <= args.tol:
        fail(f"conservation error above {args.tol}")
    if not kinetic <= bound:
        fail(f"kinetic energy {kinetic} J > {bound} J: heat became work the expansion "
             "cannot give")


def plastic_work(args):
    """A body of linearly hardening J2 material (yield stress Y, modulus H)
    on an ALE mesh: at the end its internal energy sum m e is at least
    the work its plastic strain field cost, sum phi V (Y ep + H ep^2 / 2)
    (the dissipation of radial return; elastic, compression and q energy
    only add to e, and the remap's averaging of ep only lowers the
    quadratic term). Plastic flow without work (a material driven by a
    strain rate its exerted stress does not work on) fails it."""
    out, directory = run_with_settings(args)
    with open(directory + "/used_parameters.prm") as f:
        axisymmetric = re.search(r"set Geometry\s*=\s*axisymmetric", f.read()) is not None
    last = sorted(n for n in os.listdir(directory)
                  if n.startswith(args.body + "_") and n.endswith(".0.vtu"))
    if not last:
        fail(f"no field output of {args.body} in {directory}")
    fields = read_flat(os.path.join(directory, last[-1]))
    points, dim = fields["points"]
    cells = fields["connectivity"][0]
    phi, rho, e, ep = (fields[n][0] for n in ("volume_fraction", "density",
                                               "specific_internal_energy", "plastic_strain"))
    energy = work = 0.
    least_e = float("inf")
    for c in range(len(cells) // 4):
        k = cells[4 * c:4 * c + 4]
        x = [points[dim * i] for i in k]
        y = [points[dim * i + 1] for i in k]
        volume = 0.5 * abs((x[0] - x[2]) * (y[1] - y[3]) - (x[1] - x[3]) * (y[0] - y[2]))
        if axisymmetric:
            volume *= 2. * 3.141592653589793 * sum(x) / 4.
        first = k[0]
        if not phi[first] > 0.:
            continue
        energy += phi[first] * volume * rho[first] * e[first]
        work += phi[first] * volume * (args.yield_stress * ep[first] +
                                       0.5 * args.hardening * ep[first] ** 2)
        least_e = min(least_e, e[first])
    m = material_line(out, args.body)
    print(f"{last[-1]}: internal energy {energy:.2f} J, plastic work {work:.2f} J; "
          f"smallest e {least_e:.3g} J/kg; mixed cells {m['mixed']}")
    if m["mixed"] == 0:
        fail("no mixed cells: the scene does not exercise the mixed-cell closure")
    if not work > 0.:
        fail("no plastic flow: the scene does not exercise the bound")
    if not energy >= work:
        fail(f"plastic work {work} J > internal energy {energy} J: plastic flow without work")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--shism", required=True)
    sub = p.add_subparsers(dest="what", required=True)
    c = sub.add_parser("conservation")
    c.add_argument("scene")
    c.add_argument("--axis", default="x")
    c.add_argument("--tol", type=float, required=True)
    f = sub.add_parser("frames")
    f.add_argument("scene")
    f.add_argument("--tol", type=float, required=True, help="conservation, relative")
    f.add_argument("--rel-tol", type=float, required=True,
                   help="difference of the two frames' speeds over the speed lost")
    f.add_argument("--max-overlap", type=float, required=True,
                   help="target mass lost to contact overlap, fraction of the plate")
    d = sub.add_parser("decided")
    d.add_argument("scene")
    d.add_argument("--set", action="append", help="a parameter for both runs, 'path=value'")
    d.add_argument("--rel-tol", type=float, required=True,
                   help="residual velocities, relative")
    d.add_argument("--min-saving", type=float, required=True,
                   help="fraction of the end time the decided run saves at least")
    m = sub.add_parser("meshes")
    m.add_argument("scene")
    m.add_argument("--cell-sizes", type=float, nargs=2, required=True, help="m, coarse then fine")
    m.add_argument("--outer", type=float, required=True, help="outer cell size, m")
    m.add_argument("--measured", type=float, required=True, help="residual velocity, m/s")
    m.add_argument("--rel-tol", type=float, required=True, help="each mesh against --measured")
    m.add_argument("--mesh-tol", type=float, required=True, help="the two meshes, relative")
    m.add_argument("--set", action="append", help="a parameter for both runs, 'path=value'")
    t = sub.add_parser("translation")
    t.add_argument("scene")
    t.add_argument("--body", required=True)
    t.add_argument("--centroid", type=float, nargs="+", required=True, help="initial centroid")
    t.add_argument("--velocity", type=float, nargs="+", required=True)
    t.add_argument("--perimeter", type=float, required=True, help="of the block's cross-section")
    t.add_argument("--cell", type=float, required=True, help="cell size")
    t.add_argument("--width", type=float, required=True, help="bound on the interface width, cells")
    t.add_argument("--conservation-only", action="store_true",
                   help="assert mass and momentum only (the other numbers are printed)")
    k = sub.add_parser("tracking")
    k.add_argument("scene")
    k.add_argument("--body", required=True, help="the tracking body")
    k.add_argument("--centroid", type=float, nargs="+", required=True,
                   help="the block's centroid (at rest)")
    k.add_argument("--velocity", type=float, nargs="+", required=True,
                   help="of the tracked body")
    k.add_argument("--cell", type=float, required=True, help="cell size")
    k.add_argument("--band-departure", type=float,
                   help="bound on the smoothed band's departure from the rigid motion, cells")
    h = sub.add_parser("chords")
    h.add_argument("scene")
    h.add_argument("--body", required=True)
    h.add_argument("--expect", type=float, nargs="+", required=True)
    h.add_argument("--tol", type=float, required=True, help="at the finest level")
    h.add_argument("--levels", type=int, nargs="+",
                   help="global refinements of the body, coarse to fine")
    h.add_argument("--min-error-ratio", type=float,
                   help="by which the largest error falls at least from level to level")
    h.add_argument("--set", action="append", help="a parameter for every run, 'path=value'")
    q = sub.add_parser("remap-frequency")
    q.add_argument("scene")
    q.add_argument("--body", required=True)
    q.add_argument("--axis", default="y", help="of the momentum checked")
    q.add_argument("--intervals", type=int, nargs=2, required=True,
                   help="remap intervals, steps: the frequent one first")
    q.add_argument("--tol", type=float, required=True, help="conservation, relative")
    q.add_argument("--max-ratio", type=float, required=True)
    q.add_argument("--max-fraction", type=float, required=True)
    q.add_argument("--set", action="append", help="a parameter for both runs, 'path=value'")
    b = sub.add_parser("heated-block")
    b.add_argument("scene")
    b.add_argument("--body", required=True)
    b.add_argument("--density", type=float, required=True, help="rho0, kg/m^3")
    b.add_argument("--sound-speed", type=float, required=True, help="c0, m/s")
    b.add_argument("--gruneisen", type=float, required=True, help="Gamma0")
    b.add_argument("--energy", type=float, required=True, help="e0, J/kg")
    b.add_argument("--volume", type=float, required=True, help="of the block, m^3 (per m)")
    b.add_argument("--tol", type=float, required=True, help="mass and energy, relative")
    b.add_argument("--set", action="append", help="a parameter, 'path=value'")
    w = sub.add_parser("plastic-work")
    w.add_argument("scene")
    w.add_argument("--body", required=True)
    w.add_argument("--yield-stress", type=float, required=True, help="Y, Pa")
    w.add_argument("--hardening", type=float, required=True, help="H, Pa")
    w.add_argument("--set", action="append", help="a parameter, 'path=value'")
    args = p.parse_args()
    {"heated-block": heated_block, "plastic-work": plastic_work, "conservation": conservation,
     "translation": translation, "tracking": tracking,
     "chords": chords, "frames": frames, "decided": decided, "meshes": meshes,
     "remap-frequency": remap_frequency}[args.what](args)
    print("CHECK PASSED")


if __name__ == "__main__":
    main()
