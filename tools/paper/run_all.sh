#!/bin/sh
# Reproduce the paper's figures and tables into docs/results/.
#   tools/paper/run_all.sh           reduced scale (about 15 minutes on one core)
#   tools/paper/run_all.sh --full    the paper's scale (hours)
# Progress bars go to stderr; set CRPFB_PROGRESS_LOG=file to log them as well.
set -e
cd "$(dirname "$0")/../.."
export PYTHONPATH=tools/python
[ -f build/libcrpfb.so ] || make build/libcrpfb.so
for s in detection sweeps rmse_nm gev_thresholds timing; do
  echo "== tools/paper/$s.py $*"
  python3 tools/paper/$s.py "$@" > /dev/null
done
# the comparison detectors (FB-CRPF, chirplet chain, parallel-resampling CRPFs), which
# add their rows to the results of detection.py and sweeps.py
for part in detect sweeps parallel timing; do
  echo "== tools/paper/baselines.py $part $*"
  python3 tools/paper/baselines.py $part "$@" > /dev/null
done
echo "results in docs/results/"
