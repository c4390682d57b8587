#!/usr/bin/env bash
# A Monte Carlo campaign as a Slurm job array: one shard per array task, then a merge job.
#   sbatch tools/jobs/campaign-slurm.sh
#   sbatch --dependency=afterok:<jobid> --wrap "ipu campaign merge --out runs/mc runs/mc/shard-*"
#SBATCH --job-name=ipu-campaign
#SBATCH --array=0-19
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --output=runs/mc/slurm-%A_%a.log
set -euo pipefail
SHARDS=${SLURM_ARRAY_TASK_COUNT:-20}
K=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task}
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-2}
ipu campaign --scenario monte-carlo --frames 2000 --seed 42 --algorithm threshold-centroid \
    --shard "${K}/${SHARDS}" --out "runs/mc/shard-${K}"
