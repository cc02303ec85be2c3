#!/usr/bin/python3
"""Self-test of collapse_figures.py and collapse_report.py on synthetic run folders.

Builds in a temporary folder a dense "sim1" at rest (series, envelope, two small
pressure maps on a stretched y grid, deposit, run_info, a packing file beside its
column) and a loose "sim6" still running (no deposit, no packing file), runs the
report on them and checks its outputs; then checks that a folder without
collapse_series.csv fails with a message naming it. Exits non-zero on failure.

Usage: test_collapse_post.py [--keep DIR]   (DIR: where to copy the outputs)
"""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import h5py

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
D, G = 0.0152, 9.81
R_O, H_O = 16 * D, 8 * D
SCALE = (7840.0 - 1000.0) * G * H_O
EKX_MAX = 0.0213   # the synthetic E_kx^max/(m g D) of sim1, to be found in the report


def write_run(folder, run_out, pb_sign, at_rest, column):
    """One synthetic run: S-shaped front to run_out, a bump of E_kx, a P_b peak of sign pb_sign."""
    os.makedirs(folder)
    t_unit = np.sqrt(D / G)
    t_star = np.arange(0, 30.0, 0.025)
    front_star = run_out / (1 + np.exp(-(t_star - 8) / 2)) - run_out / (1 + np.exp(4))
    ekx = EKX_MAX * np.exp(-((t_star - 8) / 3) ** 2)
    pb = pb_sign * 0.05 * np.exp(-((t_star - 5) / 2) ** 2)
    with open(os.path.join(folder, "collapse_series.csv"), "w") as f:
        f.write("step,time,t_star,front_m,front_star,E_kx_J,E_kx_star,P_b_Pa,P_b_star,v_max_star,grains\n")
        for k, ts in enumerate(t_star):
            f.write("%d,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,280\n" % (
                1000 * k, ts * t_unit, ts, R_O * (1 + front_star[k]), front_star[k], ekx[k] * 0.014 * G * D,
                ekx[k], pb[k] * SCALE, pb[k], 10 * ekx[k]))
        f.write("999999,0.5,")   # a half-written last line, as in a running case
    xc = (np.arange(64) + 0.5) * D
    with open(os.path.join(folder, "collapse_envelope.csv"), "w") as f:
        f.write("step,time,t_star," + ",".join("h_%gD" % (k + 0.5) for k in range(64)) + "\n")
        for k in range(0, len(t_star), 20):
            x_front = R_O * (1 + front_star[k])
            h = np.clip(H_O * (1 - 0.6 * front_star[k]) * np.minimum(1, (x_front - xc) / (6 * D)), 0, None)
            f.write("%d,%.9g,%.9g," % (1000 * k, t_star[k] * t_unit, t_star[k]) + ",".join("%.6g" % v for v in h) + "\n")
    x = (np.arange(40) + 0.5) * 1.6 * D
    y = np.cumsum(np.linspace(0.5, 2.0, 20)) * D        # stretched upward
    for step in (4000, 16000):
        ts = step / 1000 * 0.025
        env_h = np.clip(H_O * np.minimum(1, (R_O * 1.2 - xc) / (6 * D)), 0, None)
        p = pb_sign * 0.04 * SCALE * np.exp(-((x[None, :] - 0.8 * R_O) ** 2 + y[:, None] ** 2) / (0.3 * R_O) ** 2)
        with h5py.File(os.path.join(folder, "collapse_pressure_%d.h5" % step), "w") as h:
            h["p"], h["x"], h["y"], h["envelope_x"], h["envelope_h"] = p, x, y, xc, env_h
            h["t_star"], h["pressure_scale_Pa"] = [ts], [SCALE]
            h.attrs["time"], h.attrs["step"] = [ts * t_unit], [step]
    with open(os.path.join(folder, "run_info.txt"), "w") as f:
        f.write("a=0.5 W_D=2.1 L_D=64 H_D=30 per_D=10 ny=176 band_D=16 ranks=2 wall_s=4190 column=%s\n" % column)
    if at_rest:
        T_v = 18 / (6840 * G * H_O)
        with open(os.path.join(folder, "collapse_deposit.txt"), "w") as f:
            f.write("# synthetic deposit\n")
            for key, v in [("t_rest_star", 21.5), ("R_inf_m", R_O * (1 + run_out)), ("R_inf_over_R_o", 1 + run_out),
                           ("runout_star", run_out), ("H_inf_m", 7.6 * D), ("H_inf_over_R_o", 7.6 / 16),
                           ("H_inf_over_H_o", 7.6 / 8), ("plateau_over_D", 6), ("trapezoid", 1),
                           ("angle_deg", 24.5), ("angle_bins", 5), ("E_kx_max_star", EKX_MAX),
                           ("P_b_max_star", pb_sign * 0.05), ("front_speed_m_s", 0.2), ("front_speed_sqrt_gD", 0.52),
                           ("T_v_s", T_v), ("T_i_s", "nan"), ("T_ff_s", "-nan"),
                           ("front_speed_R_o_per_T_v", 0.2 * T_v / R_O), ("grains", 280), ("D_m", D),
                           ("t_unit_s", t_unit)]:
                f.write("%-18s %s   # synthetic\n" % (key, v))


def check(ok, what, failures):
    print("%s: %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def main():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        runs = os.path.join(tmp, "runs")
        write_run(os.path.join(runs, "sim1"), 0.47, -1, True, "column_test.data")
        write_run(os.path.join(runs, "sim6"), 0.52, +1, False, "loose_column_test.data")
        os.makedirs(os.path.join(runs, "column_generation"))
        with open(os.path.join(runs, "column_generation", "packing_column_test.txt"), "w") as f:
            f.write("grains N_g                      280\nphi control volume              0.5943\n"
                    "phi control volume x 0.60       0.6099  (+1.51 %)\nphi grain volume / R_o H_o W    0.5512\n")
        notes = os.path.join(tmp, "notes.md")
        with open(notes, "w") as f:
            f.write("Synthetic reading text.\n")
        out = os.path.join(tmp, "report")
        cmd = [sys.executable, os.path.join(HERE, "collapse_report.py"), "--run", "sim1=" + os.path.join(runs, "sim1"),
               "--run", "sim6=" + os.path.join(runs, "sim6"), "-o", out, "--notes", notes, "--title", "Self-test"]
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        check(res.returncode == 0, "collapse_report.py exit code 0 (got %d)" % res.returncode, failures)
        if res.returncode != 0:
            print(res.stdout, res.stderr)
        report = os.path.join(out, "report.md")
        text = open(report).read() if os.path.isfile(report) else ""
        check(bool(text), "report.md written", failures)
        ekx = [l for l in text.splitlines() if l.startswith("| E_kx^max") and "sim1" in l]
        check(len(ekx) == 1 and "%.3g" % EKX_MAX in ekx[0] and "0.023" in ekx[0],
              "E_kx^max row of sim1 shows %.3g beside the paper's 0.023" % EKX_MAX, failures)
        check("0.594" in text and "0.551" in text, "phi_i of the packing file in the run table", failures)
        check("Synthetic reading text." in text and "## Reading" in text, "notes under 'Reading'", failures)
        check("## The paper's inconsistencies" in text, "inconsistencies section", failures)
        for name in ("fig4_fronts.png", "fig9_pressure_maps.png", "fig10_basal_pressure.png", "fig_run_sim1.png",
                     "fig_run_sim6.png", "fig3_envelopes.png", "fig8_dense_loose.png"):
            path = os.path.join(out, name)
            check(os.path.isfile(path) and os.path.getsize(path) > 1000, name + " written", failures)
            check("![](%s)" % name in text, name + " embedded in report.md", failures)
        rows = list(csv.DictReader(open(os.path.join(out, "summary.csv")))) \
            if os.path.isfile(os.path.join(out, "summary.csv")) else []
        check(len(rows) == 2 and rows[0]["label"] == "sim1" and rows[1]["at_rest"] == "0",
              "summary.csv: 2 rows, sim1 first, sim6 not at rest", failures)
        # The shape rule of the report against the C++ one (tests/plugin/test_collapse_measures.cpp,
        # same piles): a flat top of 6 D then a slope of 1/2 is a trapezoid, plateau 8 D, angle atan(1/2);
        # a slope from the wall is a triangle with a plateau of 3 D.
        sys.path.insert(0, HERE)
        import collapse_figures as cf
        for flat, trapezoid, plateau in ((6.0, True, 8.0), (0.0, False, 3.0), (1.0, False, 3.0), (3.0, True, 5.0)):
            folder = os.path.join(tmp, "pile_%g" % flat)
            write_run(folder, 0.5, -1, False, None)
            xc = (np.arange(40) + 0.5) * D
            h = np.maximum(0.0, 8 * D - 0.5 * np.maximum(0.0, xc - flat * D))
            with open(os.path.join(folder, "collapse_envelope.csv"), "w") as f:
                f.write("step,time,t_star," + ",".join("h_%gD" % (k + 0.5) for k in range(40)) + "\n")
                f.write("0,0,0," + ",".join("%.17g" % v for v in h) + "\n")
            shape = cf.Run("pile", folder).shape_from_envelope()
            check(shape["trapezoid"] == trapezoid and abs(shape["plateau_D"] - plateau) < 1e-9 and
                  abs(shape["angle_deg"] - 26.565051177) < 1e-6,
                  "shape rule on a pile with a %g D flat top: %s" % (flat, shape), failures)
        empty = os.path.join(tmp, "empty_run")
        os.makedirs(empty)
        res = subprocess.run([sys.executable, os.path.join(HERE, "collapse_report.py"), "--run", "bad=" + empty,
                              "-o", os.path.join(tmp, "bad")], capture_output=True, text=True, timeout=60)
        check(res.returncode != 0 and empty in res.stderr and "collapse_series.csv" in res.stderr,
              "a folder without collapse_series.csv fails naming it (%r)" % res.stderr.strip(), failures)
        if "--keep" in sys.argv[1:-1]:   # --keep DIR: copy the outputs there for a look
            import shutil
            shutil.copytree(out, sys.argv[sys.argv.index("--keep") + 1], dirs_exist_ok=True)
    print("%d failure(s)" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
