#!/bin/bash
# One shard of a study per array task. Submit with --array=1-N and SHARDS=N in the environment
# (task ids are the 1-based shard numbers), from the checkout's root: the task runs ./build/bin/offroad.
#SBATCH --job-name=offroad-shards
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=logs/%x-%A_%a.out
set -euo pipefail

: "${STUDY:?set STUDY to the study file}"
: "${OUT:?set OUT to the output folder}"
: "${SHARDS:?set SHARDS to the number of shards}"
: "${SLURM_ARRAY_TASK_ID:?submit as an array job: sbatch --array=1-N}"
: "${SLURM_CPUS_PER_TASK:?submit with --cpus-per-task}"
SHARD=${SLURM_ARRAY_TASK_ID}          # 1 .. SHARDS; offroad checks the pair and says if it is not I/N

# Each task runs its cases on the cores Slurm gave it. No progress line: the output is a log file.
srun --cpus-per-task="${SLURM_CPUS_PER_TASK}" \
  ./build/bin/offroad sweep "${STUDY}" --shard "${SHARD}/${SHARDS}" --jobs "${SLURM_CPUS_PER_TASK}" \
  --out "${OUT}" --quiet
