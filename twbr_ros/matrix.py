"""``twbr matrix``: every controller x robustness scenario, as a table like the thesis' (no rclpy
here beyond what :func:`twbr_ros.runner.run_scenario` starts)."""

from __future__ import annotations

import csv
import dataclasses
from pathlib import Path
from typing import Any

from twbr_ros.runner import run_scenario
from twbr_ros.scenario import load_scenario

COLUMNS = ("controller", "impulse survived", "impulse max abs pitch [rad]", "largest impulse rejected [N]", "max settling after an impulse [s]", "step 5 N held", "ramp held (20 N)", "ramp force at failure [N]", "ramp final speed [m/s]", "lightest mass held [kg]", "heaviest mass held [kg]")


def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.3g}"
    return str(v)


DEFAULT_CONTROLLERS = ("pid", "hsmc", "hsmc_adaptive", "lqr")


def run_matrix(controllers: list[str], scenarios: list[str], out: Path, seed: int = 0, log=print) -> list[dict[str, Any]]:
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for ctl in controllers:
        row: dict[str, Any] = {"controller": ctl}
        for name in scenarios:
            scn = load_scenario(name)
            if scn.sweep:
                held = []
                for key, values in scn.sweep.items():
                    for val in values:
                        nodes = {k: dict(v) for k, v in scn.nodes.items()}
                        nodes["plant"][key] = val
                        res = run_scenario(dataclasses.replace(scn, nodes=nodes), controller=ctl, seed=seed, out_dir=out / f"{name}-{ctl}-{key}-{val:g}", plot=False)
                        log(f"  {ctl:5s} {name} {key}={val:g}: {'held' if not res.summary.get('fell', True) else 'fell'}")
                        if res.summary and not res.summary["fell"]:
                            held.append(val)
                row["lightest mass held [kg]"] = min(held) if held else None
                row["heaviest mass held [kg]"] = max(held) if held else None
                continue
            res = run_scenario(scn, controller=ctl, seed=seed, out_dir=out / f"{name}-{ctl}", plot=False)
            s = res.summary
            log(f"  {ctl:5s} {name}: {'held' if not s.get('fell', True) else 'fell at %.2f s' % s['fall_time']}  max |pitch| {s.get('max_abs_pitch', float('nan')):.3f}")
            if name == "impulse":
                row["impulse survived"] = not s["fell"]
                row["impulse max abs pitch [rad]"] = s["max_abs_pitch"]
                row["largest impulse rejected [N]"] = s.get("largest_rejected")
                row["max settling after an impulse [s]"] = s.get("max_settling_time")
            elif name == "step":
                row["step 5 N held"] = not s["fell"]
            elif name == "ramp":
                row["ramp held (20 N)"] = not s["fell"]
                row["ramp force at failure [N]"] = s.get("force_at_fall")
                row["ramp final speed [m/s]"] = s.get("final_speed")
        rows.append(row)
    with open(out / "matrix.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({c: _fmt(r.get(c)) for c in COLUMNS})
    md = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    md += ["| " + " | ".join(_fmt(r.get(c)) for c in COLUMNS) + " |" for r in rows]
    (out / "matrix.md").write_text("\n".join(md) + "\n")
    _figure(rows, out / "matrix.png")
    return rows


def _figure(rows: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    names = [r["controller"] for r in rows]
    vals = [r.get("largest impulse rejected [N]") or 0.0 for r in rows]
    ax.bar(names, vals)
    ax.set_ylabel("largest impulse rejected [N]")
    ax.axhline(225, ls="--", c="k", lw=0.8, label="whole train (225 N)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
