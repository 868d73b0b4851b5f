#!/usr/bin/env python3
"""Plots of a coop-sim run folder (python3-matplotlib from Debian).

    plot_run.py RUN_DIR

internal_load.png  the internal force (tension) and moment over time,
                   uncoordinated beside coordinated (the paper's Fig. 5/6);
                   the tube's deformation too when the object is the tube
costs.png          each robot's integrated costs per cycle (Fig. 7/8)
stick_figures.png  both arms and the object in the XZ plane at the four
                   stick positions, without and with coordination (Fig. 3/4)
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODES = ["uncoordinated", "coordinated"]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) if k.split("_")[-1] != "mode" else r[k] for r in rows] for k in rows[0]}


def hold_times(routine):
    """Middle of every hold (two equal consecutive keyframes with the stick in view)."""
    kf = routine["stick"]["keyframes"]
    out = []
    for a, b in zip(kf, kf[1:]):
        same = all(abs(a.get(k, 0.0) - b.get(k, 0.0)) < 1e-9 for k in ("x", "y", "z"))
        if same and a["z"] < 1.2:
            out.append(0.5 * (a["t"] + b["t"]))
    return out


def main(run):
    runs = {m: read(os.path.join(run, m + ".csv")) for m in MODES if os.path.exists(os.path.join(run, m + ".csv"))}
    if not runs:
        sys.exit("plot_run.py: no run CSV in " + run)
    summary = json.load(open(os.path.join(run, "summary.json")))
    routine = json.load(open(os.path.join(run, "routine.json")))
    tube = summary.get("object") == "tube"
    modes = [m for m in MODES if m in runs]

    # Internal load.
    rows = 3 if tube else 2
    fig, ax = plt.subplots(rows, len(modes), figsize=(6 * len(modes), 2.6 * rows), sharex=True, squeeze=False)
    tmax = max(max(abs(v) for v in runs[m]["tension_n"]) for m in modes) * 1.1 + 1e-3
    mmax = max(max(max(abs(v) for v in runs[m]["moment_" + a + "_nm"]) for a in "xyz") for m in modes) * 1.1 + 1e-3
    for j, m in enumerate(modes):
        d = runs[m]
        ax[0][j].plot(d["time_s"], d["tension_n"], color="tab:red", lw=1)
        ax[0][j].set_ylim(-tmax, tmax)
        ax[0][j].set_title(m)
        ax[0][j].set_ylabel("tension along X [N]")
        for a, c in zip("xyz", ("tab:blue", "tab:green", "tab:gray")):
            ax[1][j].plot(d["time_s"], d["moment_" + a + "_nm"], color=c, lw=1, label="about " + a.upper())
        ax[1][j].set_ylim(-mmax, mmax)
        ax[1][j].set_ylabel("internal moment [Nm]")
        ax[1][j].legend(loc="upper right", fontsize=7)
        if tube:
            ax[2][j].plot(d["time_s"], d["deformation_mm"], color="tab:orange", lw=1)
            ax[2][j].set_ylabel("tube deformation [mm]")
        ax[-1][j].set_xlabel("time [s]")
    fig.suptitle("Internal load on the %s (virtual linkage, object frame)" % summary.get("object", "object"))
    fig.tight_layout()
    fig.savefig(os.path.join(run, "internal_load.png"), dpi=110)
    plt.close(fig)

    # Costs.
    robots = sorted({k.split("_")[0] for k in runs[modes[0]] if k.startswith("r") and k.endswith("_cost_trp")})
    fig, ax = plt.subplots(len(robots), len(modes), figsize=(6 * len(modes), 2.6 * len(robots)), sharex=True, squeeze=False)
    for j, m in enumerate(modes):
        d = runs[m]
        for i, r in enumerate(robots):
            for term, c in (("trp", "tab:blue"), ("obs", "tab:red"), ("mpb", "tab:green")):
                ax[i][j].plot(d["time_s"], d[r + "_cost_" + term], color=c, lw=1, label=term)
            ax[i][j].set_ylabel("robot %s cost" % r[1:])
            ax[i][j].legend(loc="upper right", fontsize=7)
        ax[0][j].set_title(m + (" (GroupOptim: no transport term)" if m == "coordinated" else " (LocalOptim)"))
        ax[-1][j].set_xlabel("time [s]")
    fig.suptitle("Integrated costs per planner cycle")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "costs.png"), dpi=110)
    plt.close(fig)

    # Stick figures.
    times = hold_times(routine)[:4] or [routine["duration_s"] / 2]
    bases = summary.get("bases", [[0, 0, 0], [0.956, 0, 0]])
    # The shoulder (DH frame 1) above each base: the model's first d.
    shoulder = {"panda": 0.333, "iiwa14": 0.36}
    team = summary.get("team", "panda,panda").split(",")
    fig, ax = plt.subplots(len(modes), len(times), figsize=(3.2 * len(times), 3.0 * len(modes)), squeeze=False)
    for i, m in enumerate(modes):
        d = runs[m]
        for j, t in enumerate(times):
            k = min(range(len(d["time_s"])), key=lambda n: abs(d["time_s"][n] - t))
            a = ax[i][j]
            tcps = []
            for n, r in enumerate(robots):
                b = bases[n]
                xs = [b[0], b[0], d[r + "_elbow_x"][k], d[r + "_wrist_x"][k], d[r + "_tcp_x"][k]]
                up = shoulder.get(team[n] if n < len(team) else "panda", 0.333)
                zs = [b[2], b[2] + up, d[r + "_elbow_z"][k], d[r + "_wrist_z"][k], d[r + "_tcp_z"][k]]
                a.plot(xs, zs, "-o", color=["tab:blue", "tab:purple", "tab:green"][n % 3], ms=3, lw=2)
                tcps.append((xs[-1], zs[-1]))
            if len(tcps) == 2:
                a.plot([tcps[0][0], tcps[1][0]], [tcps[0][1], tcps[1][1]], color="tab:orange", lw=4)
            a.add_patch(plt.Circle((d["stick_x"][k], d["stick_z"][k]), 0.02, color="tab:brown"))
            a.add_patch(plt.Circle((d["stick_x"][k], d["stick_z"][k]), 0.3, color="tab:red", fill=False, ls="--", lw=0.8))
            a.set_xlim(-0.45, 1.4)
            a.set_ylim(-0.05, 1.2)
            a.set_aspect("equal")
            a.set_title("%s, t = %.1f s" % (m, d["time_s"][k]), fontsize=8)
            a.tick_params(labelsize=7)
    fig.suptitle("Arms and object in the XZ plane at the stick positions (dashed: r_obs)")
    fig.tight_layout()
    fig.savefig(os.path.join(run, "stick_figures.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py RUN_DIR")
    main(sys.argv[1])
