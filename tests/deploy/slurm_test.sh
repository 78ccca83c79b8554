#!/usr/bin/env bash
# Runs deploy/slurm/synopset.sbatch outside Slurm with a job-like environment and the built binary:
# it must print an `ssh -L` command naming a port on which the server then answers /api/health on
# 127.0.0.1 only, and the server must stop when the "job" is cancelled.
# Usage: slurm_test.sh REPO BINARY DATASET_DIR
set -euo pipefail
repo=$1 bin=$2 dataset=$3
tmp=$(mktemp -d)
pid=""
cleanup() {
  if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then kill "$pid"; wait "$pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "slurm_test: $*" >&2; echo "--- job output:" >&2; cat "$tmp/out" >&2 || true; exit 1; }

SLURM_JOB_ID=4242 SLURMD_NODENAME=node17 SLURM_SUBMIT_HOST=login1 SLURM_CPUS_PER_TASK=2 USER=alice \
  SYNOPSET_BIN="$bin" SYNOPSET_RENDER=cpu SYNOPSET_CACHE_DIR="$tmp/cache" TMPDIR="$tmp" \
  bash "$repo/deploy/slurm/synopset.sbatch" "$dataset" >"$tmp/out" 2>&1 &
pid=$!

deadline=$((SECONDS + 60))
line=""
while ((SECONDS < deadline)); do
  line=$(grep -E '^\s+ssh ' "$tmp/out" || true)
  [[ -n "$line" ]] && break
  kill -0 "$pid" 2>/dev/null || fail "the job script exited before printing the ssh command"
  sleep 0.2
done
[[ -n "$line" ]] || fail "no ssh command printed within 60 s"
re='ssh -N -L 8080:127\.0\.0\.1:([0-9]+) -J alice@login1 alice@node17$'
[[ "$line" =~ $re ]] || fail "unexpected ssh command: '$line'"
port=${BASH_REMATCH[1]}
echo "slurm_test: ssh command: ${line#"${line%%[! ]*}"}"

until curl -fsS "http://127.0.0.1:$port/api/health" >"$tmp/health" 2>/dev/null; do
  ((SECONDS < deadline)) || fail "no answer on 127.0.0.1:$port/api/health within 60 s"
  kill -0 "$pid" 2>/dev/null || fail "the server exited"
  sleep 0.3
done
echo "slurm_test: /api/health on port $port: $(cat "$tmp/health")"

# Bound to loopback only: the listening socket's local address is 127.0.0.1.
listen=$(ss -Hltn "sport = :$port" | awk '{print $4}')
[[ "$listen" == "127.0.0.1:$port" ]] || fail "server listens on '$listen', expected 127.0.0.1:$port only"

kill "$pid"
wait "$pid" 2>/dev/null || true
pid=""
if curl -fsS -m 2 "http://127.0.0.1:$port/api/health" >/dev/null 2>&1; then
  fail "server still answers after the job was cancelled"
fi
echo "slurm_test: ok"
