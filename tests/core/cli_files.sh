#!/usr/bin/env bash
# docs/cli.md, "Input and output files" and "Sweeps", checked against the real binary: what
# --json/--csv do to what is already at PATH, refusals before the study, scenario files that are
# not regular files, quoted messages, and the sweep size limit.
set -u
cli=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
ok() { echo "ok   $1"; }
fail() { echo "FAIL $1"; [ -f "$work/err" ] && cat "$work/err"; failures=$((failures + 1)); }
quick=(run ideal --trials 20 --quiet --threads 1)

# A symlink is written through: it stays a symlink and its target gets the JSON.
echo old >"$work/target.json"
ln -s target.json "$work/link.json"
if "$cli" "${quick[@]}" --json "$work/link.json" >/dev/null 2>"$work/err" && [ -L "$work/link.json" ] &&
  python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["schema"]=="compensim.run/1"' "$work/target.json"; then
  ok symlink-written-through
else
  fail symlink-written-through
fi

# A FIFO gets the content in place and stays a FIFO.
mkfifo "$work/pipe"
timeout 60 cat "$work/pipe" >"$work/from-pipe" &
reader=$!
if timeout 60 "$cli" "${quick[@]}" --csv "$work/pipe" >/dev/null 2>"$work/err"; then :; else fail fifo-status; fi
wait "$reader"
if [ -p "$work/pipe" ] && [ "$(head -1 "$work/from-pipe" | cut -d, -f1-3)" = "value,value2,estimator" ]; then
  ok fifo-in-place
else
  fail fifo-in-place
fi

# Devices: as root, a private copy of /dev/null and /dev/full (mknod), so that a binary which
# renames over its output replaces only the copy; otherwise the real ones, which a user cannot
# replace.
if [ "$(id -u)" = 0 ] && mknod -m 666 "$work/null" c 1 3 && mknod -m 666 "$work/full" c 1 7; then
  null=$work/null full=$work/full
else
  null=/dev/null full=/dev/full
fi
# The null device stays a character device (run as root, a rename over it would replace it).
if "$cli" "${quick[@]}" --json "$null" --csv "$null" >/dev/null 2>"$work/err" && [ -c "$null" ]; then
  ok dev-null-stays-a-device
else
  fail dev-null-stays-a-device
fi

# A read-only file is refused with exit 1, and keeps its content and mode.
echo precious >"$work/ro.json"
chmod 0444 "$work/ro.json"
"$cli" "${quick[@]}" --json "$work/ro.json" >/dev/null 2>"$work/err"
status=$?
if [ "$status" = 1 ] && grep -qF "cannot write $work/ro.json" "$work/err" &&
  [ "$(cat "$work/ro.json")" = precious ] && [ "$(stat -c %a "$work/ro.json")" = 444 ]; then
  ok read-only-refused
else
  echo "exit $status"
  fail read-only-refused
fi

# A regular file is replaced whole, keeping its mode, with no temporary file left beside it.
echo old >"$work/keep-mode.csv"
chmod 0640 "$work/keep-mode.csv"
if "$cli" "${quick[@]}" --csv "$work/keep-mode.csv" >/dev/null 2>"$work/err" &&
  [ "$(stat -c %a "$work/keep-mode.csv")" = 640 ] && [ "$(head -c 5 "$work/keep-mode.csv")" = value ] &&
  [ -z "$(ls -A "$work" | grep -F keep-mode.csv. )" ]; then
  ok regular-file-replaced
else
  fail regular-file-replaced
fi

# A full device is a write error: exit 1 with the reason.
for option in --csv --json; do
  "$cli" "${quick[@]}" "$option" "$full" >/dev/null 2>"$work/err"
  status=$?
  if [ "$status" = 1 ] && grep -qF "cannot write $full: No space left on device" "$work/err" && [ -c "$full" ]; then
    ok "full-device$option"
  else
    echo "exit $status"
    fail "full-device$option"
  fi
done

# An unwritable output fails before the study: a study of 10^8 trials takes minutes.
start=$(date +%s%N)
timeout 20 "$cli" run ideal --trials 100000000 --quiet --threads 1 --json "$work/no-such-dir/out.json" >/dev/null 2>"$work/err"
status=$?
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
if [ "$status" = 1 ] && [ "$elapsed_ms" -lt 1000 ] && grep -qF "cannot write $work/no-such-dir/out.json" "$work/err"; then
  ok unwritable-fails-first
else
  echo "exit $status after $elapsed_ms ms"
  fail unwritable-fails-first
fi
# ... also for a sweep's CSV, and the check neither creates nor truncates the final file.
echo kept >"$work/ro.csv"
chmod 0444 "$work/ro.csv"
start=$(date +%s%N)
timeout 20 "$cli" sweep ideal --param errors.gyro_deg --values 0.1,0.2 --trials 100000000 --quiet --threads 1 \
  --json "$work/sweep-new.json" --csv "$work/ro.csv" >/dev/null 2>"$work/err"
status=$?
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
if [ "$status" = 1 ] && [ "$elapsed_ms" -lt 1000 ] && [ ! -e "$work/sweep-new.json" ] && [ "$(cat "$work/ro.csv")" = kept ]; then
  ok sweep-unwritable-fails-first
else
  echo "exit $status after $elapsed_ms ms"
  fail sweep-unwritable-fails-first
fi

# A memory cap for the checks below, where a regression would fill the memory; a sanitizer
# build reserves terabytes of shadow address space and cannot start under one, so there the
# timeouts alone bound the checks.
memory_cap_kb=4000000
(ulimit -v "$memory_cap_kb"; exec "$cli" presets) >/dev/null 2>&1 || memory_cap_kb=unlimited

# Scenario files: regular files only, never blocking, a distinct message per reason (exit 2).
check_input() {  # check_input NAME PATTERN SCENARIO
  local name=$1 pattern=$2
  # ulimit -v: a reader of /dev/zero would otherwise fill the memory until the timeout.
  (
    ulimit -v "$memory_cap_kb"
    exec timeout 10 "$cli" run "$3" --trials 10 --quiet
  ) >/dev/null 2>"$work/err"
  local status=$?
  if [ "$status" = 2 ] && grep -qF -- "$pattern" "$work/err" && [ "$(wc -l <"$work/err")" = 1 ]; then
    ok "$name"
  else
    echo "exit $status"
    fail "$name"
  fi
}
: >"$work/empty.json"
mkdir "$work/folder.json"
mkfifo "$work/scenario-pipe"
check_input input-dev-zero "not a regular file" /dev/zero
check_input input-fifo "not a regular file" "$work/scenario-pipe"
check_input input-empty "the file is empty" "$work/empty.json"
check_input input-directory "is a directory" "$work/folder.json"
head -c $((4 * 1024 * 1024 + 1)) /dev/zero | tr '\0' ' ' >"$work/huge.json"
check_input input-too-large "larger than the limit of 4194304 bytes" "$work/huge.json"
check_input input-missing "no such preset" "$work/missing.json"

# A name is quoted, escaped and cut in the message: no raw control bytes, no 100 000-character echo.
long=$(head -c 100000 /dev/zero | tr '\0' x)
"$cli" run "$long" --trials 10 --quiet >/dev/null 2>"$work/err"
status=$?
if [ "$status" = 2 ] && [ "$(wc -c <"$work/err")" -lt 400 ] && grep -qF "(100000 bytes)" "$work/err"; then
  ok long-name-cut
else
  echo "exit $status, $(wc -c <"$work/err") bytes"
  fail long-name-cut
fi
"$cli" run "$(printf 'bad\033[2Jname')" --trials 10 --quiet >/dev/null 2>"$work/err"
if ! grep -q "$(printf '\033')" "$work/err" && grep -qF 'bad\x1B[2Jname' "$work/err"; then
  ok control-bytes-escaped
else
  fail control-bytes-escaped
fi

# The sweep size limit (points x trials x readings), refused before any work with exit 2,
# naming the limit and the override: 1000 points x 10^8 trials x the ideal plan's readings.
start=$(date +%s%N)
timeout 20 "$cli" sweep ideal --param errors.gyro_deg --range 0.001:1:0.001 --trials 100000000 --quiet --threads 1 >/dev/null 2>"$work/err"
status=$?
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
if [ "$status" = 2 ] && [ "$elapsed_ms" -lt 5000 ] && grep -qF "sweep too large" "$work/err" &&
  grep -qF -- "--allow-large" "$work/err" && grep -qF "1e+11" "$work/err"; then
  ok sweep-limit
else
  echo "exit $status after $elapsed_ms ms"
  fail sweep-limit
fi
# A 2-D sweep of 10^4 x 10^4 points is refused before its 10^8 points are built.
start=$(date +%s%N)
# ulimit -v: a sweep that builds its points would otherwise take the machine's memory.
(
  ulimit -v "$memory_cap_kb"
  exec timeout 60 "$cli" sweep ideal --param errors.gyro_deg --range 0.0001:1:0.0001 \
    --param2 errors.magnetometer_uT --range2 0.0001:1:0.0001 --trials 1000 --quiet --threads 1
) >/dev/null 2>"$work/err"
status=$?
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
if [ "$status" = 2 ] && grep -qF "sweep too large" "$work/err"; then
  ok sweep-limit-2d
else
  echo "exit $status after $elapsed_ms ms"
  fail sweep-limit-2d
fi
# Just under the limit runs, and --allow-large lets a sweep over it start (here cut short by an
# unwritable output, which is checked after the size).
if "$cli" sweep ideal --param errors.gyro_deg --values 0.1,0.2 --trials 20 --quiet >/dev/null 2>"$work/err"; then
  ok sweep-under-limit
else
  fail sweep-under-limit
fi
timeout 20 "$cli" sweep ideal --param errors.gyro_deg --range 0.001:1:0.001 --trials 100000000 --quiet --threads 1 --allow-large \
  --json "$work/no-such-dir/x.json" >/dev/null 2>"$work/err"
status=$?
if [ "$status" = 1 ] && grep -qF "cannot write" "$work/err"; then
  ok allow-large
else
  echo "exit $status"
  fail allow-large
fi

# A streamed sweep's JSON and CSV are complete documents.
if "$cli" sweep small-object-paper --param plan.stage1.alpha_step_deg --values 30,45,90 --trials 200 --quiet \
  --json "$work/s.json" --csv "$work/s.csv" >"$work/s.txt" 2>"$work/err" &&
  python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["schema"] == "compensim.sweep/1" and [p["value"] for p in d["points"]] == [30, 45, 90]
assert "degenerate" in d["points"][2] and d["elapsed_s"] >= 0
rows = open(sys.argv[2]).read().splitlines()
assert rows[0].startswith("value,value2,estimator") and any(r.startswith("90,,bound,") for r in rows)
' "$work/s.json" "$work/s.csv" && grep -q "^3 point(s) in" "$work/s.txt" &&
  # A sweep refused at a point has written nothing to stdout: streaming starts at the first point.
  { "$cli" sweep ideal --param plan.stage1.alpha_step_deg --values 30,0 --quiet --json - >"$work/refused.out" 2>/dev/null
    [ $? = 2 ] && [ ! -s "$work/refused.out" ]; }; then
  ok sweep-streamed
else
  fail sweep-streamed
fi

echo "$failures failure(s)"
[ "$failures" = 0 ]
