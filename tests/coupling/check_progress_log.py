#!/usr/bin/python3
"""fix ibm/fluid's progress line reaches the LIGGGHTS log (log.liggghts) and
screen: restart_grains.in on one rank to DEM step 30 (fluid steps 1 at setup,
then 2, 3, 4 at DEM steps 10, 20, 30) with `progress_every 2` must print, in
log.liggghts and on standard output, exactly the lines of fluid steps 2 and 4:
"fluid step k/4  t = <k dt_f> s  <wall> s/step  ETA hh:mm:ss ...", with the
simulated time k * 1e-3 s (to 1e-12), a positive wall time per fluid step,
ETA 00:00:00 at the last step, and the largest CFL number since the last
line, "CFL c (max 0.9)", with 0 <= c <= 0.9 and c > 0 at step 4 (the grains
have set the fluid moving); and no line with -screen none on stdout.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
LINE = re.compile(r"^fluid step (\d+)/(\d+)  t = (\S+) s  (\S+) s/step  ETA (\d\d):(\d\d):(\d\d)  fluid "
                  r".*  CFL (\S+) \(max (\S+)\)  ")


def progress_lines(text):
    return [LINE.match(line) for line in text.splitlines() if LINE.match(line)]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--driver", required=True)
    args = p.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as work:
        cmd = [os.path.abspath(args.driver), "-in", os.path.join(HERE, "restart_grains.in"), "-var", "start",
               os.path.join(HERE, "restart_grains_fresh.in"), "-var", "dir", "fluid", "-var", "upto", "30",
               "-var", "out", "d.dump", "-var", "extra", "progress_every 2", "-echo", "none"]
        proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        if proc.returncode != 0:
            sys.exit(f"rc {proc.returncode}\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
        with open(os.path.join(work, "log.liggghts")) as f:
            log = f.read()
        for where, text in (("log.liggghts", log), ("standard output", proc.stdout)):
            lines = progress_lines(text)
            steps = [(int(m.group(1)), int(m.group(2))) for m in lines]
            ok = steps == [(2, 4), (4, 4)]
            for m in lines:
                k, t, wall = int(m.group(1)), float(m.group(3)), float(m.group(4))
                eta = tuple(int(m.group(g)) for g in (5, 6, 7))
                cfl, cfl_max = float(m.group(8)), float(m.group(9))
                ok = ok and abs(t - k * 1e-3) < 1e-12 and wall > 0 and (k != 4 or eta == (0, 0, 0))
                ok = ok and cfl_max == 0.9 and 0 <= cfl <= cfl_max and (k != 4 or cfl > 0)
            print(f"{'ok  ' if ok else 'FAIL'} {where}: {[m.group(0) for m in lines]}")
            if not ok:
                failures.append(f"{where}: progress lines {steps}, expected fluid steps 2 and 4 of 4")
        quiet = subprocess.run(cmd + ["-screen", "none", "-log", "log.quiet"], cwd=work, capture_output=True, text=True)
        with open(os.path.join(work, "log.quiet")) as f:
            logged = len(progress_lines(f.read()))
        on_stdout = len(progress_lines(quiet.stdout))
        print(f"{'ok  ' if (logged, on_stdout) == (2, 0) else 'FAIL'} -screen none: {logged} lines in the log, "
              f"{on_stdout} on standard output")
        if (logged, on_stdout) != (2, 0):
            failures.append("-screen none: the progress lines must go to the log only")
    if failures:
        sys.exit("FAILED:\n  " + "\n  ".join(failures))


if __name__ == "__main__":
    main()
