#!/bin/bash
# Render one reel job on a Slurm cluster: one array task per shard, every task on the same
# shared file system (the job file, its scene and output.dir must be visible to all nodes).
#
#   sbatch --array=0-15 configs/farm/slurm-array.sh /shared/jobs/shot.yaml   # 16 shards
#   # then, once every task has succeeded (or chain it with --dependency=afterok:<job id>):
#   reel stats merge /shared/out/shot                    # stats.shard-*-of-16.csv -> stats.csv
#
# Extra arguments go to `reel render` (e.g. --set image.spp=16 --shard-mode blocks).
# The array must be 0-based and contiguous (--array=0-N-1, a %limit is fine): the array index
# is the shard index and the array size is the shard count.
#
# Each task runs with --resume, so a task that is requeued (preemption, node failure, `scontrol
# requeue`) or resubmitted skips the frames it already finished: frames are written under a
# temporary name and renamed, so a frame on disk is always complete. On preemption or scancel
# Slurm sends SIGTERM: reel finishes the frame in flight, flushes its CSV and exits 143; the
# grace period before SIGKILL is the cluster's KillWait (default 30 s), so keep single frames
# shorter than that or ask for an early warning with --signal below.
#
#SBATCH --job-name=reel
#SBATCH --cpus-per-task=8
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=reel-%A_%a.log
#SBATCH --requeue
## On a GPU partition, e.g.:  #SBATCH --gres=gpu:1
## SIGTERM to reel 120 s before the time limit, so it stops cleanly and can be resumed:
## #SBATCH --signal=TERM@120

set -euo pipefail

job=${1:?usage: sbatch --array=0-N-1 slurm-array.sh JOB.yaml [reel render options...]}
shift
reel=${REEL:-reel}  # the reel binary; REEL=/path/to/reel to use another

: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-N-1}"
min=${SLURM_ARRAY_TASK_MIN:-0}
max=${SLURM_ARRAY_TASK_MAX:?}
count=$((max - min + 1))
if [[ $min -ne 0 || ${SLURM_ARRAY_TASK_COUNT:-$count} -ne $count ]]; then
    echo "error: use a contiguous 0-based array (--array=0-$((count - 1))), got" \
        "min $min max $max count ${SLURM_ARRAY_TASK_COUNT:-?}" >&2
    exit 2
fi

# exec: reel itself receives Slurm's signals (and its exit code is the task's).
exec "$reel" render "$job" --shard "${SLURM_ARRAY_TASK_ID}/${count}" --resume "$@"
