#!/usr/bin/env bash
# Side by side with the numpy peer (peer_numpy.py, an independent study that is not part of this
# repository: COMPENSIM_PEER names it), whole processes, same
# machine, same sitting: throughput ratio, the cost of --estimator all, peak memory against the
# trial count, and a 20×20 sweep. Needs a build (scripts/compensim.sh build), python3-numpy, time.
# usage: COMPENSIM_PEER=PATH/peer_numpy.py bench/compare_peer.sh [TRIALS]   (default 2000000)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${COMPENSIM_CLI:-$root/build/bin/compensim-cli}
peer=${COMPENSIM_PEER:?set COMPENSIM_PEER to the numpy peer, peer_numpy.py}
trials=${1:-2000000}
python=/usr/bin/python3  # Debian's, which has python3-numpy

# measure LABEL CMD... → prints "seconds peak_kB" of the whole process
measure() {
  local report
  report=$(mktemp)
  /usr/bin/time -o "$report" -f "%e %M" "$@" >/dev/null 2>&1
  tail -1 "$report"
  rm -f "$report"
}
best_of() {  # best_of N CMD... → the fastest of N runs (seconds peak_kB)
  local n=$1 best="" run
  shift
  for _ in $(seq "$n"); do
    run=$(measure "$@")
    if [ -z "$best" ] || awk -v a="${run% *}" -v b="${best% *}" 'BEGIN{exit !(a<b)}'; then best=$run; fi
  done
  echo "$best"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN{printf "%.1f", a/b}'; }

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "trials: $trials; every figure is the best of 3 whole-process runs"
# The peer as the environment runs it, and with the OpenBLAS overrides unset; the faster counts.
peer_env=$(best_of 3 "$python" "$peer" "$trials")
peer_plain=$(best_of 3 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$python" "$peer" "$trials")
peer_s=$(printf '%s\n%s\n' "${peer_env% *}" "${peer_plain% *}" | sort -g | head -1)
paper=$(best_of 3 "$cli" run small-object-paper --estimator paper --trials "$trials" --threads 2 --quiet)
all=$(best_of 3 "$cli" run small-object-paper --estimator all --trials "$trials" --threads 2 --quiet)
printf '%-58s %8s s  %12s trials/s\n' "peer_numpy.py $trials" "$peer_s" "$(awk -v n="$trials" -v s="$peer_s" 'BEGIN{printf "%.0f", n/s}')"
printf '%-58s %8s s  %12s trials/s  %sx the peer\n' "compensim-cli run small-object-paper --estimator paper" "${paper% *}" \
  "$(awk -v n="$trials" -v s="${paper% *}" 'BEGIN{printf "%.0f", n/s}')" "$(ratio "$peer_s" "${paper% *}")"
printf '%-58s %8s s  %12s trials/s  %sx the cost of paper\n' "compensim-cli run small-object-paper --estimator all" "${all% *}" \
  "$(awk -v n="$trials" -v s="${all% *}" 'BEGIN{printf "%.0f", n/s}')" "$(ratio "${all% *}" "${paper% *}")"
small=$(measure "$cli" run small-object-paper --estimator all --trials 10000 --threads 2 --quiet)
large=$(measure "$cli" run small-object-paper --estimator all --trials 10000000 --threads 2 --quiet)
echo "peak resident memory: 1e4 trials ${small#* } kB, 1e7 trials ${large#* } kB (difference $(( ${large#* } - ${small#* } )) kB)"
sweep=$(measure "$cli" sweep small-object-paper --param errors.magnetometer_uT --range 0.001:0.02:0.001 \
  --param2 errors.gyro_deg --range2 0.05:1:0.05 --trials 10000 --threads 2 --quiet)
echo "sweep 20 x 20 points x 1e4 trials, all estimators: ${sweep% *} s"
