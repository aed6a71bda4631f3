#!/usr/bin/env bash
# CLI.md's contract, checked against the real binary: exit codes, one clear line on stderr
# for rejected input, nothing but JSON on stdout with --json -.
set -u
cli=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # check NAME EXPECTED_STATUS STDERR_PATTERN -- ARGS...
  local name=$1 expected=$2 pattern=$3
  shift 4
  "$cli" "$@" >"$work/out" 2>"$work/err"
  local status=$?
  if [ "$status" != "$expected" ]; then
    echo "FAIL $name: exit $status, expected $expected"; cat "$work/err"; failures=$((failures + 1)); return
  fi
  if [ -n "$pattern" ] && ! grep -qF -- "$pattern" "$work/err"; then
    echo "FAIL $name: stderr lacks '$pattern':"; cat "$work/err"; failures=$((failures + 1)); return
  fi
  if [ "$expected" = 2 ] && [ "$(wc -l <"$work/err")" != 1 ]; then
    echo "FAIL $name: rejected input must give exactly one stderr line"; cat "$work/err"; failures=$((failures + 1)); return
  fi
  echo "ok   $name"
}

check zero-step 2 "plan.stage1.alpha_step_deg: must be > 0, got 0" -- run ideal --set plan.stage1.alpha_step_deg=0
check degenerate 2 "degenerate plan: stage 1, estimator paper" -- run ideal --set plan.stage1.alpha_step_deg=90
check unknown-option 2 "unknown option '--frobnicate'" -- run ideal --frobnicate
check unknown-preset 2 "no such preset" -- run no-such-thing
check unknown-key 2 "plan.stage1.colour: unknown key" -- run ideal --set plan.stage1.colour=1
check bad-estimator 2 "unknown estimator 'best'" -- run ideal --estimator best
echo '{"schema": "compensim.scenario/1", "errors": {"gyro_deg": -1}}' >"$work/bad.json"
check bad-file 2 "errors.gyro_deg: must be >= 0, got -1" -- run "$work/bad.json"
check unwritable 1 "cannot write" -- run ideal --trials 10 --quiet --json /nonexistent-dir/x.json

# --json - : stdout is exactly one JSON document.
"$cli" run ideal --trials 50 --json - >"$work/run.json" 2>/dev/null
if python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["schema"]=="compensim.run/1"; assert max(v["rel_rms_pct"] for e in d["estimators"].values() for v in e["chained"].values()) < 1e-6' "$work/run.json"; then
  echo "ok   json-stdout"
else
  echo "FAIL json-stdout"; failures=$((failures + 1))
fi
# Sweep: degenerate point kept and marked; files written.
"$cli" sweep small-object-paper --param plan.stage1.alpha_step_deg --values 30,45,60,90 --trials 2000 --quiet \
  --json "$work/sweep.json" --csv "$work/sweep.csv" >/dev/null
if python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["points"]; assert "degenerate" in p[3] and "estimators" not in p[3]; assert all("estimators" in x for x in p[:3])' "$work/sweep.json" \
   && [ "$(head -1 "$work/sweep.csv" | cut -d, -f1-3)" = "value,value2,estimator" ]; then
  echo "ok   sweep-degenerate"
else
  echo "FAIL sweep-degenerate"; failures=$((failures + 1))
fi
exit $((failures > 0))
