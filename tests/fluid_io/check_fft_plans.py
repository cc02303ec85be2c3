#!/usr/bin/python3
"""Reproducibility: two separate runs of the fluid solver with `fft_plans
estimate` (a 3-D flow with walls and a lid, 2 ranks) end with the same
velocity and pressure, bit for bit, read from their checkpoints; and a bad
value of the keyword is refused naming it.

Usage: check_fft_plans.py --solver fluid_solver [--mpiexec mpiexec] [--np 2]
"""
import argparse
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

INPUT = """cells        24 20 12
length       1.0 0.8 0.5
boundary_x   noslip
boundary_y   noslip
boundary_z   periodic
wall_velocity_y_hi 1.0 0.0 0.2
density      1.0
viscosity    0.01
dt           0.01
steps        30
fft_plans    {plans}
output_dir   out
checkpoint_every 30
progress_every 0
"""


def run(a, folder, plans):
    os.makedirs(folder)
    with open(os.path.join(folder, "in.fluid"), "w") as f:
        f.write(INPUT.format(plans=plans))
    return subprocess.run([a.mpiexec, "--oversubscribe", "--allow-run-as-root", "-np", str(a.np), a.solver, "in.fluid"],
                          cwd=folder, capture_output=True, text=True, errors="replace", timeout=120)


def fields(folder):
    files = [f for f in os.listdir(os.path.join(folder, "out")) if f.startswith("checkpoint") and f.endswith(".h5")]
    out = {}
    with h5py.File(os.path.join(folder, "out", sorted(files)[-1]), "r") as h:
        h.visititems(lambda name, obj: out.__setitem__(name, np.array(obj)) if isinstance(obj, h5py.Dataset) else None)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--solver", required=True)
    p.add_argument("--mpiexec", default="mpiexec")
    p.add_argument("--np", type=int, default=2)
    a = p.parse_args()
    a.solver = os.path.abspath(a.solver)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        runs = [run(a, os.path.join(tmp, "run%d" % k), "estimate") for k in (1, 2)]
        if any(r.returncode != 0 for r in runs):
            failures.append("a run failed: " + " | ".join((r.stdout + r.stderr)[-400:] for r in runs))
        else:
            f1, f2 = fields(os.path.join(tmp, "run1")), fields(os.path.join(tmp, "run2"))
            names = [n for n in f1 if f1[n].dtype.kind == "f" and f1[n].size > 100]
            if not names:
                failures.append("no field datasets in the checkpoint (%s)" % sorted(f1))
            for n in names:
                if not np.array_equal(f1[n], f2[n]):
                    failures.append("%s differs between the two runs: max |diff| %g" % (n, np.max(np.abs(f1[n] - f2[n]))))
            if not failures:
                print("ok: %d fields equal bit for bit (%s)" % (len(names), ", ".join(names)))
            if names and np.max(np.abs(f1[names[0]])) == 0:
                failures.append("the flow is at rest: the comparison tests nothing")
        bad = run(a, os.path.join(tmp, "bad"), "patient")
        text = bad.stdout + bad.stderr
        if bad.returncode == 0 or "fft_plans" not in text or "measure, estimate" not in text:
            failures.append("fft_plans patient: exit %d, message %s" % (bad.returncode, text[-300:]))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
