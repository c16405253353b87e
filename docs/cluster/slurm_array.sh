#!/usr/bin/env bash
# A Slurm job array that runs a folder of seakeep inputs in 8 shards and merges the summaries.
#
#   sbatch docs/cluster/slurm_array.sh studies/ results/
#
# Each array task runs the K-th of N deterministic slices (`--shard K/N`, K from 1) into the
# shared results folder; the last step (a dependent job) joins batch_summary.K-of-N.json into
# results/batch_summary.{xlsx,json}. Outputs mirror the inputs' paths; every input's workbook
# and JSON are committed together, so a task that dies leaves the others' results in place.
#SBATCH --job-name=seakeep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
set -euo pipefail
inputs=${1:?folder of inputs}
out=${2:?results folder}
n=${SLURM_ARRAY_TASK_COUNT:-8}
k=$(( ${SLURM_ARRAY_TASK_ID:-0} - ${SLURM_ARRAY_TASK_MIN:-0} + 1 ))
# exit 2 (an invalid input) is a result, not a failure of the task: it is in the summary
seakeep run "$inputs" --recursive -o "$out" --shard "$k/$n" --jobs "${SLURM_CPUS_PER_TASK:-2}" --quiet || [ $? -eq 2 ]
if [ "$k" -eq 1 ]; then
  # the merge runs once every task of the array has ended
  sbatch --dependency="afterany:${SLURM_ARRAY_JOB_ID}" --wrap "seakeep merge-summaries '$out'"
fi
