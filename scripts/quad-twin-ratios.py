#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
# quad-twin-ratios.py — the twins of the quadrotor flights of a suite (paper-quadrotor's 19 1x
# flights by default) against their flights: the twin / flight ratio of the paper's clipped position
# RMSE per flight, how many land in the band [0.7, 1.4], and the median (docs/identify.md,
# "The quadrotor"). Each twin is `nrtrack replay LOG --twin --json`, with --twin-set KEY=VALUE passed
# on; --holdout DIR flies each flight on DIR/quadrotor-without-<trajectory>.yaml (the refits of
# `nrtrack identify --suite S --holdout trajectory --holdout-out DIR`), as the goal asks: the vehicle
# identified without that flight's trajectory.
#
#   scripts/quad-twin-ratios.py                                   # today's defaults
#   scripts/quad-twin-ratios.py --twin-set vehicle=quadrotor_flown
#   nrtrack identify --suite paper-quadrotor --holdout trajectory --holdout-out /tmp/refits \
#     && scripts/quad-twin-ratios.py --holdout /tmp/refits
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BAND = (0.7, 1.4)
FIGURE = "rmse_quad_clipped"


def flights(suite_path):
    with open(suite_path) as f:
        suite = yaml.safe_load(f)
    here = os.path.dirname(suite_path)
    for entry in suite.get("logs", []):
        if entry.get("speed", 1) == 1:
            yield entry["controller"], entry["trajectory"], os.path.normpath(os.path.join(here, entry["file"]))


def twin(binary, log, sets):
    cmd = [binary, "replay", log, "--twin", "--json"]
    for s in sets:
        cmd += ["--twin-set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "exit %d" % r.returncode
    return json.loads(r.stdout), ""


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--nrtrack", default=os.path.join(ROOT, "build", "bin", "nrtrack"))
    p.add_argument("--suite", default=os.path.join(ROOT, "configs", "suites", "paper-quadrotor.yaml"))
    p.add_argument("--twin-set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--holdout", metavar="DIR", help="refits of identify --holdout trajectory --holdout-out DIR")
    p.add_argument("--vehicle", default="quadrotor", help="the vehicle plugin the refits were made of (their names)")
    p.add_argument("-j", "--jobs", type=int, default=2)
    p.add_argument("--json", action="store_true", help="one JSON object per flight instead of the table")
    a = p.parse_args()

    work = []
    for controller, trajectory, log in flights(a.suite):
        sets = list(a.twin_set)
        if a.holdout:
            refit = os.path.join(a.holdout, "%s-without-%s.yaml" % (a.vehicle, trajectory))
            if not os.path.isfile(refit):
                sys.exit("error: --holdout %s: no refit %s" % (a.holdout, refit))
            sets += ["plant=" + refit, "vehicle=" + refit]  # the controller's mass from the refit too
        work.append((controller, trajectory, log, sets))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(lambda w: twin(a.nrtrack, w[2], w[3]), work))

    ratios = []
    if not a.json:
        print("%-28s %-5s %9s %9s %7s" % ("flight", "ctrl", "flight", "twin", "ratio"))
    for (controller, trajectory, log, _), (j, why) in zip(work, results):
        name = os.path.splitext(os.path.basename(log))[0]
        if j is None:
            print("%-28s %-5s %s" % (name, controller, "twin failed: " + why))
            continue
        flown = j["paper"].get(FIGURE)
        flew = j["twin"]["paper"].get(FIGURE)
        ratio = j["twin_ratio"].get(FIGURE)
        if ratio is not None:
            ratios.append(ratio)
        if a.json:
            print(json.dumps({"flight": name, "controller": controller, "trajectory": trajectory, "flight_rmse": flown,
                              "twin_rmse": flew, "ratio": ratio}))
            continue
        fmt = lambda v: "%9.4f" % v if v is not None else "%9s" % "n/a"
        mark = "" if ratio is None else (" *" if BAND[0] <= ratio <= BAND[1] else "")
        print("%-28s %-5s %s %s %7s%s" % (name, controller, fmt(flown), fmt(flew),
                                          "%.2f" % ratio if ratio is not None else "n/a", mark))
    inside = sum(1 for r in ratios if BAND[0] <= r <= BAND[1])
    median = statistics.median(ratios) if ratios else float("nan")
    summary = "%d of %d within [%.1f, %.1f] (*), median ratio %.2f" % (inside, len(work), BAND[0], BAND[1], median)
    print(summary if not a.json else json.dumps({"within": inside, "flights": len(work), "median": median}))


if __name__ == "__main__":
    main()
