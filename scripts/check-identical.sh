#!/usr/bin/env bash
# Checks that a refactoring changed no result (issue 22's "done when"): runs the same commands with
# two builds of compensim-cli and compares their outputs byte for byte, apart from the fields that
# measure the machine (elapsed_s, threads). Usage:
#   scripts/check-identical.sh BASELINE_CLI NEW_CLI [TRIALS]
# BASELINE_CLI is a compensim-cli built from the commit before the change (for example from a
# `git worktree add --detach DIR REV` built with -DCOMPENSIM_BUILD_GUI=OFF). TRIALS (default 20000)
# is the trial count of every Monte Carlo command; the outputs compared are every preset's
# `run --json` and `bound --json`, a two-parameter sweep with degenerate points (--json and --csv),
# `budget --json` and `optimize --json` with both objectives. Exit 0 when all are identical, 1 when
# any differs (the first lines of each difference are printed), 2 on bad usage.
set -uo pipefail

if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 BASELINE_CLI NEW_CLI [TRIALS]" >&2
  exit 2
fi
baseline=$1 new=$2 trials=${3:-20000}
for cli in "$baseline" "$new"; do
  [[ -x $cli ]] || { echo "$0: not an executable: $cli" >&2; exit 2; }
done
[[ $trials =~ ^[1-9][0-9]*$ ]] || { echo "$0: TRIALS must be a positive integer, got $trials" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/check-identical.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT

# Each case: a name and the arguments after the CLI; @out is the output file (JSON or CSV), @mc
# the options of a command that runs Monte Carlo trials (two threads, no progress).
cases=()
while read -r preset _; do
  [[ -n $preset ]] || continue
  cases+=("run-$preset|run $preset --trials $trials --seed 7 @mc --json @out")
  cases+=("bound-$preset|bound $preset --json @out")
done < <("$baseline" presets)
sweep="sweep small-object-paper --param plan.stage1.alpha_step_deg --values 30,45,90,120,360"
sweep+=" --param2 errors.magnetometer_uT --values2 0.001,0.005 --trials $trials --seed 3 @mc"
cases+=("sweep2d-json|$sweep --json @out")
cases+=("sweep2d-csv|$sweep --csv @out")
cases+=("budget-small|budget small-object-paper --trials $trials --seed 5 @mc --json @out")
cases+=("budget-ship|budget ship-black-sea-2026 --trials $trials --seed 5 @mc --json @out")
cases+=("optimize-bound|optimize small-object-paper --readings 40 --top 5 @mc --json @out")
cases+=("optimize-mc|optimize small-object-paper --readings 24 --objective mc --estimator paper --trials 2000 --top 3 @mc --json @out")

# The machine's own numbers, not results.
mask() { sed -E 's/"(elapsed_s|threads)": *[-0-9.eE+]+/"\1": MASKED/g' "$1"; }

status=0
for entry in "${cases[@]}"; do
  name=${entry%%|*} args=${entry#*|}
  for side in baseline new; do
    cli=$baseline; [[ $side == new ]] && cli=$new
    out="$work/$name.$side"
    # shellcheck disable=SC2086  # the case's arguments are words by design
    words=${args//@out/$out}
    "$cli" ${words//@mc/--quiet --threads 2} >"$work/$name.$side.stdout" 2>"$work/$name.$side.stderr"
    echo $? >"$work/$name.$side.status"
  done
  if ! cmp -s "$work/$name.baseline.status" "$work/$name.new.status"; then
    echo "DIFFERS $name: exit status $(cat "$work/$name.baseline.status") -> $(cat "$work/$name.new.status")"
    sed -n 1,3p "$work/$name.new.stderr"
    status=1
    continue
  fi
  if [[ ! -f $work/$name.baseline ]]; then
    echo "FAILED  $name: no output (exit $(cat "$work/$name.baseline.status")): $(head -c 300 "$work/$name.baseline.stderr")"
    status=1
    continue
  fi
  if diff <(mask "$work/$name.baseline") <(mask "$work/$name.new") >"$work/$name.diff"; then
    echo "same    $name"
  else
    echo "DIFFERS $name:"
    head -8 "$work/$name.diff"
    status=1
  fi
done
exit $status
