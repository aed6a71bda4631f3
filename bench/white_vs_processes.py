#!/usr/bin/env python3
"""What the realistic instruments change against the paper's white-error assumption
(docs/instruments.md): each realistic preset is run three ways, from the same seed,

  realistic         the preset as shipped: white errors plus its error processes;
  white part only   the processes off: what a white-error analysis of the datasheet's noise figures
                    predicts;
  white-equivalent  every process folded into its instrument's white error with the same variance
                    (the paper's model with the instrument's whole error budget as white noise).

and prints one Markdown table per preset: the relative RMS error of the field |(H,Z)| and of P per
estimator, the accuracy limit (bound), and the dominant source of the best estimator's field error
(the error budget's largest share, docs/budget.md §3).

Usage: bench/white_vs_processes.py [build/bin/compensim-cli] [trials]
"""
import json
import math
import subprocess
import sys

CLI = sys.argv[1] if len(sys.argv) > 1 else "build/bin/compensim-cli"
TRIALS = sys.argv[2] if len(sys.argv) > 2 else "10000"
PRESETS = ["ship-black-sea-2026", "uav-kyiv-2026"]
ESTIMATORS = ["paper", "refined", "joint"]
PROCESS_KEYS = ["gyro_bias_deg", "gyro_markov_sigma_deg", "magnetometer_bias_uT", "magnetometer_scale",
                "dfm_encoder_bits"]


def cli_json(*args):
    out = subprocess.run([CLI, *args, "--json", "-", "--quiet"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def processes_off():
    return [f"errors.{k}=0" for k in PROCESS_KEYS]


def white_equivalent(scenario):
    """The same variance per instrument, all of it white (docs/error-processes.md: a uniform
    half-width h has variance h^2/3, the Gauss-Markov term sigma^2, the encoder's stop q^2/12)."""
    e = scenario["errors"]
    assert e["distribution"] == "uniform"
    gyro_var = e["gyro_deg"] ** 2 / 3 + e.get("gyro_bias_deg", 0) ** 2 / 3 + e.get("gyro_markov_sigma_deg", 0) ** 2
    field_uT = math.hypot(scenario["truth"]["H_uT"], scenario["truth"]["Z_uT"])
    # The scale factor multiplies the whole field: its variance in an output is about (s F)^2 / 3.
    mag_var = (e["magnetometer_uT"] ** 2 + e.get("magnetometer_bias_uT", 0) ** 2 +
               (e.get("magnetometer_scale", 0) * field_uT) ** 2) / 3
    bits = e.get("dfm_encoder_bits", 0)
    q_rad = 2 * math.pi / 2 ** bits if bits else 0
    dfm_var = e["dfm_angle_rad"] ** 2 / 3 + q_rad ** 2 / 12
    return processes_off() + [f"errors.gyro_deg={math.sqrt(3 * gyro_var)!r}",
                              f"errors.magnetometer_uT={math.sqrt(3 * mag_var)!r}",
                              f"errors.dfm_angle_rad={math.sqrt(3 * dfm_var)!r}"]


def row(preset, label, sets):
    args = [preset, "--trials", TRIALS]
    for s in sets:
        args += ["--set", s]
    run = cli_json("run", *args)
    budget = cli_json("budget", *args, "--estimator", "joint")
    cells = []
    for quantity in ["field", "P"]:
        for est in ESTIMATORS:
            cells.append(f"{run['estimators'][est]['chained'][quantity]['rel_rms_pct']:.3g}")
        cells.append(f"{run['bound'][quantity]['rel_pct']:.3g}")
    by_source = budget["estimators"]["joint"]["field"]["by_source"]
    name, part = max(by_source.items(), key=lambda kv: kv[1]["share"] if kv[1]["share"] is not None else -1)
    cells.append(f"{name} ({100 * part['share']:.0f} %)")
    return f"| {label} | " + " | ".join(cells) + " |"


def main():
    for preset in PRESETS:
        scenario = cli_json("run", preset, "--trials", "1")["scenario"]
        print(f"\n{preset}, {TRIALS} trials, seed {scenario['seed']}; relative RMS error, %\n")
        head = [f"field {e}" for e in ESTIMATORS] + ["field bound"] + [f"P {e}" for e in ESTIMATORS] + \
               ["P bound", "joint's dominant source (field)"]
        print("| instruments | " + " | ".join(head) + " |")
        print("|---" * (len(head) + 1) + "|")
        print(row(preset, "realistic", []))
        print(row(preset, "white part only", processes_off()))
        print(row(preset, "white-equivalent", white_equivalent(scenario)))


if __name__ == "__main__":
    main()
