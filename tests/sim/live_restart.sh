#!/usr/bin/env bash
# Live mode with the real coop-hub process over UDP and the SCIP laser path:
# the hub is killed for one second in the middle of each run and started
# again. The robots hold (the fault policy), the coordinated bound still
# holds over the whole run, the team resumes, and the run folder is complete.
set -euo pipefail
sim=$1
routine=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$sim" --live --routine "$routine" --kill-hub-at 7 --hub-down 1 --out "$work/run" --no-plots --quiet
python3 - "$work/run" <<'PY'
import csv, json, sys
run = sys.argv[1]
s = json.load(open(run + "/summary.json"))
c, u = s["runs"]["coordinated"], s["runs"]["uncoordinated"]
ok = True
def check(cond, what):
    global ok
    print(("ok: " if cond else "FAIL: ") + what)
    ok = ok and cond
check(s["hub"] == "live", "the run was live")
check(c["hub_restarts"] == 1 and u["hub_restarts"] == 1, "the hub was restarted once in each run")
check(c["cycles"]["holding"] > 0, "the robots held while the hub was gone (%d holding cycles)" % c["cycles"]["holding"])
check(u["peak_tension_n"] > 10, "uncoordinated peak tension %.1f N > 10 N" % u["peak_tension_n"])
r = s["coordinated_over_uncoordinated"]
check(r["peak_tension"] <= 0.1, "coordinated peak tension %.1f %% of uncoordinated" % (100 * r["peak_tension"]))
check(r["peak_moment"] <= 0.1, "coordinated peak moment %.1f %% of uncoordinated" % (100 * r["peak_moment"]))
check(c["contact_steps"] == 0, "no contact with the stick")
rows = list(csv.DictReader(open(run + "/coordinated.csv")))
check(len(rows) >= int(c["duration_s"] / 0.01) - 1, "every cycle is in the CSV (%d rows)" % len(rows))
after = [r for r in rows if float(r["time_s"]) > 10.0]
modes = [r[k] for r in after for k in ("r1_mode", "r2_mode")]
agreed = sum(m == "agreed" for m in modes) / max(1, len(modes))
check(after and agreed >= 0.5 and not any(m in ("holding", "waiting") for m in modes),
      "the team resumed: from 10 s on %.0f %% of the cycles agreed, none holding" % (100 * agreed))
for f in ("coordinated_timing.csv", "uncoordinated_timing.csv", "hub.log", "routine.json"):
    try:
        open(run + "/" + f).close()
        check(True, f + " kept")
    except OSError:
        check(False, f + " kept")
sys.exit(0 if ok else 1)
PY
