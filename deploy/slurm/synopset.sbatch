#!/usr/bin/env bash
# SynopSet on a cluster compute node for the lifetime of a Slurm job.
# The server binds to the node's loopback on a free port; this script prints the exact `ssh -L`
# command to run on your laptop (in the job's output file), then serves until the job ends.
#
# GPU variant (default resources below):   sbatch deploy/slurm/synopset.sbatch /scratch/me/run1
# CPU variant (Mesa llvmpipe rendering):   sbatch --gres=none --partition=cpu \
#                                            --export=ALL,SYNOPSET_RENDER=cpu deploy/slurm/synopset.sbatch /scratch/me/run1
# Settings (environment): SYNOPSET_BIN (default: synopset on PATH, else ./build/synopset),
#   SYNOPSET_LOGIN (login host users ssh to; default: $SLURM_SUBMIT_HOST), SYNOPSET_LOCAL_PORT (8080),
#   SYNOPSET_CACHE_DIR (default: $TMPDIR or /tmp, per job), SYNOPSET_RENDER=gpu|cpu,
#   SYNOPSET_WEB_ROOT (the web-client/ directory when the binary is installed away from its source tree).
#SBATCH --job-name=synopset
#SBATCH --time=04:00:00
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8
#SBATCH --mem=8G
#SBATCH --gres=gpu:1
#SBATCH --output=synopset-%j.out
set -euo pipefail

bin=${SYNOPSET_BIN:-}
if [[ -z "$bin" ]]; then
  if command -v synopset >/dev/null; then bin=$(command -v synopset); else bin=./build/synopset; fi
fi
if [[ ! -x "$bin" ]]; then
  echo "synopset.sbatch: no synopset executable at '$bin' (set SYNOPSET_BIN)" >&2
  exit 1
fi

# A free TCP port on the node's loopback: ask the kernel for one (bind to port 0).
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}

port=${SYNOPSET_PORT:-$(free_port)}
node=${SLURMD_NODENAME:-$(hostname -s)}
login=${SYNOPSET_LOGIN:-${SLURM_SUBMIT_HOST:-login.cluster}}
local_port=${SYNOPSET_LOCAL_PORT:-8080}
cache_dir=${SYNOPSET_CACHE_DIR:-${TMPDIR:-/tmp}/synopset-cache-${SLURM_JOB_ID:-$$}}
mkdir -p "$cache_dir"

case "${SYNOPSET_RENDER:-gpu}" in
  gpu) ;;  # the renderer's EGL device platform picks the node's NVIDIA GPU when the driver is visible
  cpu) export CUDA_VISIBLE_DEVICES="" LP_NUM_THREADS="${SLURM_CPUS_PER_TASK:-$(nproc)}" ;;
  *) echo "synopset.sbatch: SYNOPSET_RENDER must be gpu or cpu" >&2; exit 1 ;;
esac

cat <<MSG
SynopSet is starting on ${node}, port ${port} (loopback only), job ${SLURM_JOB_ID:-none}.
On your laptop run:

    ssh -N -L ${local_port}:127.0.0.1:${port} -J ${USER}@${login} ${USER}@${node}

then open http://127.0.0.1:${local_port}/ . The server stops when the job ends (scancel ${SLURM_JOB_ID:-JOBID}).
MSG

web_root=()
if [[ -n "${SYNOPSET_WEB_ROOT:-}" ]]; then web_root=(--web-root "$SYNOPSET_WEB_ROOT"); fi

exec "$bin" serve --host 127.0.0.1 --port "$port" --cache-dir "$cache_dir" \
  --threads "${SLURM_CPUS_PER_TASK:-0}" "${web_root[@]}" "$@"
