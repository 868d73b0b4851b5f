#!/usr/bin/env bash
# Runs coop-bench (coop vs KDL + dynamic Eigen vs NLopt, one run, same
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
  for s in paper paper_obstacles; do
    for k in local group; do
      valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" --toggle-collect=coopIcountCall \
        "$icount" "$s" "$k" double >/dev/null 2>&1
      echo "$s $k $(grep -E '^(summary|totals):' "$tmp/cg" | head -1 | awk '{print $2}')" >>"$tmp/icount.txt"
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
    s, k, n = line.split()
    icount[(s, k)] = int(n)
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
    L.append("| planner | median per call [us] | ratio to coop (same law) | result vs coop (same law) [rad] | instructions |")
    L.append("|---|---:|---:|---:|---:|")
    for kind in ("local", "group"):
        base = us(f"coop_{kind}/double/{s}")
        title = "LocalOptim" if kind == "local" else "GroupOptim"
        smooth = us(f"coop_{kind}/smooth/{s}")
        rows = [(f"coop {title}, double, 500 steps", f"coop_{kind}/double/{s}", base, "0 (reference)",
                 icount.get((s, kind))),
                (f"coop {title}, float, 500 steps", f"coop_{kind}/float/{s}", base, f"{acc['float_' + kind]:.1e}", None),
                (f"coop {title}, coarse preset (100 x 0.05 s)", f"coop_{kind}/coarse/{s}", base, f"{acc['coarse_' + kind]:.1e}", None),
                (f"KDL + dynamic Eigen {title}", f"kdl_{kind}/double/{s}", base, f"{acc['kdl_' + kind]:.1e}", None),
                (f"coop {title}, smooth law, 500 steps", f"coop_{kind}/smooth/{s}", smooth, "(smooth reference)", None),
                (f"KDL + dynamic Eigen {title}, smooth law", f"kdl_{kind}/smooth/{s}", smooth, f"{acc['kdl_smooth_' + kind]:.1e} (vs coop smooth)", None),
                (f"coop {title}, fast solver (smooth law)", f"coop_{kind}/fast/{s}", smooth, "its stationary point", None)]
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
    L.append(f"| coop LocalOptim, 5 s horizon (the default) | {fmt(c5)} | {ratio(c5, c4)} | {acc['coop5_to_fixed']:.1e} | 500 |")
    L.append(f"| coop LocalOptim, {h:.0f} s horizon (first to reach 1e-4) | {fmt(c4)} | 1.0x | < 1e-4 | {int(h * 100)} |")
    cf = us(f"coop_local/fast/{s}")
    L.append(f"| coop LocalOptim, fast solver | {fmt(cf)} | {ratio(cf, c4)} | {acc['fast_to_fixed']:.1e} | cap 30 iterations |")
    for name, n in acc["nlopt"].items():
        t = us(f"optimum_nlopt_{name}/double/{s}")
        reached = "" if n["reached"] else " (not reached)"
        L.append(f"| NLopt {name}, xtol_abs {n['xtol']:.0e} | {fmt(t)} | {ratio(t, c4)} | {n['error']:.1e}{reached} | {n['evaluations']} |")
    L.append("")
    L.append(f"Potential check: relative |grad_FD P + b| = {acc['grad_fd_error']:.1e} over 20 points; "
             f"at the fixed point |b| = {acc['b_at_fixed_point']:.1e}, |grad_FD P| = {acc['grad_fd_at_fixed_point']:.1e}.\n")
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
