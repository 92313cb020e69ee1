#!/usr/bin/env python3
"""Runs every case of a system with each damping controller and tabulates the dominant
inter-area mode of a recorded flow (Prony, `tcsim prony`), the table of the issue notes.

  tools/damping_table.py [--system three_area] [--cases A,B,C,D,E] [--signal line.L7_9a.p_mw]
                         [--out out/damping] [--t0 1.2] [--order 7] [--band 0.2:1.0]

Every run goes to OUT/<case>/<controller>/; the table (markdown) to stdout and OUT/damping.md.
Exit status 1 if any run failed (its row says so)."""
import argparse
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--system", default="three_area")
    ap.add_argument("--cases", default="A,B,C,D,E")
    ap.add_argument("--controllers", default="none,lead_lag,pole_shift")
    ap.add_argument("--signal", default="line.L7_9a.p_mw")
    ap.add_argument("--out", default="out/damping")
    ap.add_argument("--t0", type=float, default=1.2, help="Prony window start, s (after the disturbance)")
    ap.add_argument("--t1", type=float, default=0.0, help="window end, s (0: end of run)")
    ap.add_argument("--order", type=int, default=7, help="exponentials in the Prony fit")
    ap.add_argument("--band", default="0.2:1.0", help="inter-area band, Hz")
    ap.add_argument("--tcsim", default=os.path.join(ROOT, "build", "tcsim"))
    a = ap.parse_args()
    f_lo, f_hi = (float(x) for x in a.band.split(":"))
    rows, failed = [], False
    for case in a.cases.split(","):
        for ctl in a.controllers.split(","):
            out = os.path.join(a.out, case, ctl)
            run = subprocess.run([a.tcsim, "run", os.path.join(ROOT, "cases", a.system, case + ".yaml"),
                                  "--set", "controllers.pod.type=" + ctl, "--out", out, "-q"],
                                 capture_output=True, text=True)
            if run.returncode != 0:
                failed = True
                rows.append((case, ctl, "failed: " + run.stderr.strip().splitlines()[0], "", "", ""))
                continue
            args = [a.tcsim, "prony", os.path.join(out, "timeseries.csv"), "--signal", a.signal,
                    "--t0", str(a.t0), "--dt", "0.05", "--order", str(a.order),
                    "--out", os.path.join(out, "prony.csv")]
            if a.t1 > 0:
                args += ["--t1", str(a.t1)]
            pr = subprocess.run(args, capture_output=True, text=True)
            if pr.returncode != 0:
                failed = True
                rows.append((case, ctl, "prony failed: " + pr.stderr.strip(), "", "", ""))
                continue
            modes = [m for m in csv.DictReader(open(os.path.join(out, "prony.csv")))
                     if f_lo <= float(m["freq_hz"]) <= f_hi]
            modes.sort(key=lambda m: -float(m["energy"]))
            ts = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
            p = [float(r[a.signal]) for r in ts]
            swing = max(p) - min(p)
            if not modes:
                rows.append((case, ctl, "ok", "no mode in band", "", f"{swing:.0f}"))
                continue
            m = modes[0]
            rows.append((case, ctl, "ok", f"{float(m['freq_hz']):.3f}", f"{float(m['damping_pct']):.2f}", f"{swing:.0f}"))
    head = f"| case | controller | status | f (Hz) | damping (%) | {a.signal} swing (MW) |\n|---|---|---|---|---|---|\n"
    table = head + "".join("| " + " | ".join(r) + " |\n" for r in rows)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "damping.md"), "w") as f:
        f.write(table)
    sys.stdout.write(table)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
