#!/usr/bin/env bash
# Runs coop-bench (coop vs KDL + dynamic Eigen, NLopt, Ceres, Ipopt; one run, same
# scenarios), counts instructions with callgrind, and writes the Markdown
# table to host_sim/bench/RESULTS.md (override with OUT=...).
# Usage: host_sim/bench/run_comparison.sh [BUILD_DIR]   (default build/host)
#   WORST=100000 REALTIME=1 host_sim/bench/run_comparison.sh   # the long worst-case run
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/host}
out=${OUT:-$root/host_sim/bench/RESULTS.md}
worst=${WORST:-20000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bench=$build/bin/coop-bench
icount=$build/bin/coop-icount
[ -x "$bench" ] || { echo "run_comparison: build $bench first (cmake --workflow --preset host)" >&2; exit 2; }
rt=()
[ "${REALTIME:-0}" = 1 ] && rt=(--realtime)
"$bench" --report="$tmp/report.json" --calls=1000 --worst-case="$worst" "${rt[@]}" \
  --benchmark_min_time=0.2 --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$tmp/bench.json" --benchmark_out_format=json | tee "$tmp/stdout.txt"
: >"$tmp/icount.txt"
if command -v valgrind >/dev/null; then
  # Presets: paper (the 500-step Euler loop), fast (the default, every
  # iteration), early (the default with the bench's early exit).
  for s in paper paper_obstacles; do
    for k in local group; do
      for preset in paper fast early; do
        arg=$preset
        [ "$preset" = paper ] && arg=
        valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" --toggle-collect=coopIcountCall \
          "$icount" "$s" "$k" double $arg >/dev/null 2>&1
        echo "$s $k $preset $(grep -E '^(summary|totals):' "$tmp/cg" | head -1 | awk '{print $2}')" \
          >>"$tmp/icount.txt"
      done
    done
  done
fi
python3 - "$tmp" "$out" <<'PY'
import json, platform, subprocess, sys, datetime, os
tmp, out = sys.argv[1], sys.argv[2]
bench = json.load(open(os.path.join(tmp, "bench.json")))
rep = json.load(open(os.path.join(tmp, "report.json")))
icount = {}
for line in open(os.path.join(tmp, "icount.txt")):
    s, k, preset, n = line.split()
    icount[(s, k, preset)] = int(n)
med = {}
for b in bench["benchmarks"]:
    if b.get("aggregate_name") == "median":
        unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        med[b["run_name"]] = b["real_time"] * unit  # microseconds
def us(name): return med.get(name)
def fmt(x): return "n/a" if x is None else (f"{x:,.1f}" if x < 1e4 else f"{x:,.0f}")
def ratio(a, b): return "n/a" if a is None or b is None else f"{a / b:.1f}x"
cpu = "unknown"
for line in open("/proc/cpuinfo"):
    if line.startswith("model name"): cpu = line.split(":", 1)[1].strip(); break
L = []
L.append("# coop-bench results\n")
L.append(f"Date: {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC. Machine: {cpu}, "
         f"{os.cpu_count()} cores, {platform.platform()}. Timings are medians of 5 "
         f"repetitions, measured side by side in one run (coop and its peers built "
         f"Release; Google Benchmark itself is Debian's "
         f"{bench['context'].get('library_build_type', '')} build).\n")
L.append("Command: `host_sim/bench/run_comparison.sh` (after `cmake --workflow --preset host`).\n")
for s, acc in rep["accuracy"].items():
    L.append(f"\n## Scenario `{s}`\n")
    L.append("(The peers at equal accuracy: the section \"Equal accuracy\" below.)\n")
    L.append("| planner | median per call [us] | ratio to coop (same law) | result vs coop (same law) [rad] | instructions |")
    L.append("|---|---:|---:|---:|---:|")
    for kind in ("local", "group"):
        base = us(f"coop_{kind}/double/{s}")
        title = "LocalOptim" if kind == "local" else "GroupOptim"
        smooth = us(f"coop_{kind}/smooth/{s}")
        rows = [(f"coop {title}, double, 500 steps", f"coop_{kind}/double/{s}", base, "0 (reference)",
                 icount.get((s, kind, "paper"))),
                (f"coop {title}, float, 500 steps", f"coop_{kind}/float/{s}", base, f"{acc['float_' + kind]:.1e}", None),
                (f"coop {title}, coarse preset (100 x 0.05 s)", f"coop_{kind}/coarse/{s}", base, f"{acc['coarse_' + kind]:.1e}", None),
                (f"KDL + dynamic Eigen {title}", f"kdl_{kind}/double/{s}", base, f"{acc['kdl_' + kind]:.1e}", None),
                (f"coop {title}, smooth law, 500 steps", f"coop_{kind}/smooth/{s}", smooth, "(smooth reference)", None),
                (f"KDL + dynamic Eigen {title}, smooth law", f"kdl_{kind}/smooth/{s}", smooth, f"{acc['kdl_smooth_' + kind]:.1e} (vs coop smooth)", None),
                (f"coop {title}, fast solver (smooth law)", f"coop_{kind}/fast/{s}", smooth, "its stationary point",
                 icount.get((s, kind, "fast")))]
        for label, name, ref, err, ic in rows:
            L.append(f"| {label} | {fmt(us(name))} | {ratio(us(name), ref)} | {err} | "
                     f"{'' if ic is None else f'{ic:,}'} |")
    L.append("")
    L.append("Position-level optimum (smooth obstacle law; the fixed point is coop's 50 s Euler run):\n")
    L.append("| solver | median per call [us] | ratio to coop (to 1e-4) | distance to the fixed point [rad] | evaluations / steps |")
    L.append("|---|---:|---:|---:|---:|")
    c5 = us(f"optimum_coop5s/double/{s}")
    h = acc["coop_horizon_needed"]
    c4 = us(f"optimum_coop_1e-4/double/{s}")
    L.append(f"| coop LocalOptim, 5 s horizon (the paper preset's) | {fmt(c5)} | {ratio(c5, c4)} | {acc['coop5_to_fixed']:.1e} | 500 |")
    L.append(f"| coop LocalOptim, {h:.0f} s horizon (first to reach 1e-4) | {fmt(c4)} | 1.0x | < 1e-4 | {int(h * 100)} |")
    cf = us(f"coop_local/fast/{s}")
    L.append(f"| coop LocalOptim, fast solver | {fmt(cf)} | {ratio(cf, c4)} | {acc['fast_to_fixed']:.1e} | cap 30 iterations |")
    L.append("")
    L.append(f"Potential check: relative |grad_FD P + b| = {acc['grad_fd_error']:.1e} over 20 points; "
             f"at the fixed point |b| = {acc['b_at_fixed_point']:.1e}, |grad_FD P| = {acc['grad_fd_at_fixed_point']:.1e}.\n")
import statistics
peers = rep["peers"]
def problem(kind): return "LocalOptim" if kind == "local" else "GroupOptim"
def e(x): return "n/a" if x is None else f"{x:.1e}"
def rows_of(s): return peers[s]["rows"]
def coop_time(s, kind, which): return us(f"peers/coop_{which}_{kind}/{s}")
# coop's rows in the peer tables and the coop-icount preset of each (callgrind, above).
coop_preset = {"coop_paper": "paper", "coop_fast": "fast", "coop_fastexit": "early"}
L.append("\n## Equal accuracy: 1e-6 rad from the converged optimum (issue 18)\n")
L.append("Every solver starts from the scenario's q_now. The reference is coop's own Euler loop "
         "under the smooth law, run for 60 s (doubled up to 480 s until |qdot| < 1e-9 at its end; "
         "a GroupOptim reference that is damped is off the constraint and not used). "
         "LocalOptim's peers minimise the potential P(q) of potential.hpp (-grad P = b of Eq. 10); "
         "GroupOptim's minimise P without the transport term and the object POI subject to "
         "Eq. (11) as 6 equalities, x~(T_obj_d, T_obj(q)) = 0 (group_problem.hpp), with the exact "
         "constraint Jacobian -[J_v; J_r^-1(phi) J_w]. Joint limits are bounds (NLopt, Ipopt); "
         "Ceres has none: the potential's limit term alone keeps it in, and 'beyond limits' "
         "is how far any point it evaluated went past one. "
         "Each peer runs once with tight tolerances, every evaluation logged: 'evaluations' is "
         "the count up to the first point within 1e-6 rad (max-abs over joints) of the reference. "
         "The timed run stops there (NLopt: force_stop in that evaluation; Ceres and Ipopt: their "
         "iteration callback after that iteration), so the time is what the peer needs for 1e-6 "
         "and no more; a peer that never gets there is timed to its own stop and marked. "
         "'own end' is where the tight run ends by itself. coop runs as configured (its "
         "evaluations column: convergence.steps, Euler steps or Newton iterations) and its "
         "distance is what it returns. Ratios: peer time / coop time on the same scenario.\n")
for s in [k for k, v in peers.items() if not v["random"]]:
    p = peers[s]
    L.append(f"\n### Scenario `{s}`\n")
    L.append(f"Reference: LocalOptim {p['local_reference']['horizon']:.0f} s, |qdot| {p['local_reference']['last_qdot']:.1e}; "
             f"GroupOptim {p['group_reference']['horizon']:.0f} s, |qdot| {p['group_reference']['last_qdot']:.1e}"
             f"{' (damped)' if p['group_reference']['damped'] else ''}. "
             f"Constraint Jacobian vs central differences: {p['constraint_fd_error']:.1e} (relative).\n")
    L.append("| solver | problem | median per call [us] | ratio to coop default | ratio to coop early exit | ratio to coop paper preset | evaluations to 1e-6 | distance at stop [rad] | own end [rad] | beyond limits [rad] | instructions |")
    L.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows_of(s):
        ic = icount.get((s, r["kind"], coop_preset.get(r["key"].rsplit("_", 1)[0], "")))
        t = us(f"peers/{r['key']}/{s}")
        ev = str(r["evaluations"]) if r["coop"] or r["reached"] else f"not reached (closest {r['closest']:.1e})"
        L.append(f"| {r['label']} | {problem(r['kind'])} | {fmt(t)} | {ratio(t, coop_time(s, r['kind'], 'fast'))} | "
                 f"{ratio(t, coop_time(s, r['kind'], 'fastexit'))} | "
                 f"{ratio(t, coop_time(s, r['kind'], 'paper'))} | {ev} | {e(r['at_stop'])} | "
                 f"{'' if r['coop'] else e(r['own_distance'])} | {'' if r['coop'] else e(r['limit_excess'])} | "
                 f"{'' if ic is None else f'{ic:,}'} |")
rand = [k for k, v in peers.items() if v["random"]]
if rand:
    L.append(f"\n### {len(rand)} random scenarios (medians)\n")
    usable = {kind: sum(peers[s][f"{kind}_reference"]["usable"] for s in rand) for kind in ("local", "group")}
    L.append(f"Random inputs (scenarios.hpp randomInputs, seed 23). References usable: LocalOptim "
             f"{usable['local']} of {len(rand)}, GroupOptim {usable['group']} of {len(rand)} (the others: "
             f"|qdot| >= 1e-9 after 480 s, or damped). Per solver over the usable ones: the median of the "
             f"per-scenario times, of the per-scenario ratios, of the evaluations (reached runs only) and of "
             f"the distances at stop; 'beyond limits' is the maximum.\n")
    L.append("'where both reached' is the median ratio to coop's early exit over the scenarios where "
             "this solver and coop's early exit both reached 1e-6 of the reference (how many, in brackets): "
             "the ratio at equal accuracy; the column before it also counts the runs that stopped elsewhere.\n")
    L.append("| solver | problem | median per call [us] | median ratio to coop default | median ratio to coop early exit | where both reached | median ratio to coop paper preset | median evaluations to 1e-6 | reached 1e-6 | median distance at stop [rad] | max beyond limits [rad] |")
    L.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    def exit_reached(s, kind):
        return any(r["reached"] for r in rows_of(s) if r["key"] == f"coop_fastexit_{kind}")
    order = []
    for s in rand:
        for r in rows_of(s):
            if (r["label"], r["kind"]) not in order: order.append((r["label"], r["kind"]))
    def median_of(xs): return statistics.median(xs) if xs else None
    for label, kind in order:
        rs = [(s, r) for s in rand for r in rows_of(s) if r["label"] == label and r["kind"] == kind]
        times = [us(f"peers/{r['key']}/{s}") for s, r in rs]
        rf = [t / coop_time(s, kind, "fast") for (s, r), t in zip(rs, times) if t and coop_time(s, kind, "fast")]
        # Ratios to the early exit, each with whether both reached 1e-6 there.
        rx_both = [(t / coop_time(s, kind, "fastexit"), r["reached"] and exit_reached(s, kind))
                   for (s, r), t in zip(rs, times) if t and coop_time(s, kind, "fastexit")]
        rx = [x for x, both in rx_both]
        rb = [x for x, both in rx_both if both]
        rd = [t / coop_time(s, kind, "paper") for (s, r), t in zip(rs, times) if t and coop_time(s, kind, "paper")]
        evs = [r["evaluations"] for s, r in rs if r["coop"] or r["reached"]]
        reached = sum(1 for s, r in rs if r["reached"])
        coop = rs[0][1]["coop"]
        mr = median_of(rf); mx = median_of(rx); md = median_of(rd)
        L.append(f"| {label} | {problem(kind)} | {fmt(median_of([t for t in times if t]))} | "
                 f"{'n/a' if mr is None else f'{mr:.1f}x'} | {'n/a' if mx is None else f'{mx:.1f}x'} | "
                 f"{'n/a' if not rb else f'{median_of(rb):.1f}x ({len(rb)})'} | "
                 f"{'n/a' if md is None else f'{md:.1f}x'} | "
                 f"{'n/a' if not evs else f'{median_of(evs):.0f}'} | {reached} of {len(rs)} | "
                 f"{e(median_of([r['at_stop'] for s, r in rs]))} | {'' if coop else e(max(r['limit_excess'] for s, r in rs))} |")
L.append("\n## Latency per call (steady_clock around each call)\n")
L.append(f"Realtime (mlockall + SCHED_FIFO): {'yes' if rep.get('realtime') else 'no'}.\n")
L.append("| run | calls | median [us] | p99.9 [us] | max [us] |")
L.append("|---|---:|---:|---:|---:|")
for name, l in rep["latency"].items():
    L.append(f"| {name} | {l['calls']} | {l['median_us']:.1f} | {l['p999_us']:.1f} | {l['max_us']:.1f} |")
L.append("")
open(out, "w").write("\n".join(L) + "\n")
print(f"wrote {out}")
PY
