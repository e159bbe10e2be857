#!/bin/bash
# One run on Slurm: one `antsar run --roles ...` per task, started with srun.
# Task 0 runs the world and the relay; task k > 0 runs agents of range k.
# The agents ask the first node for the world and the relay (star
# discovery over unicast). Set ANTSAR_INTERFACE to the nodes' interface.
#   sbatch docker/slurm/antsar.sbatch
#SBATCH --job-name=antsar
#SBATCH --ntasks=3
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
set -euo pipefail
AGENTS=40
PER_TASK=20            # agents per agent task (tasks 1 and 2)
IFACE=${ANTSAR_INTERFACE:-eth0}
# awk reads every line (head would stop early, and pipefail turn the SIGPIPE into a failure)
HUB=$(scontrol show hostnames "$SLURM_JOB_NODELIST" | awk 'NR == 1')
COMMON="--preset B8 --agents $AGENTS --walls penetrable --domain 7 --run-id $SLURM_JOB_ID --interface $IFACE --discovery star --peers $HUB"
srun --ntasks=3 bash -c '
  if [ "$SLURM_PROCID" -eq 0 ]; then
    exec antsar run --roles world,relay '"$COMMON"' --json antsar-$SLURM_JOB_ID.json
  else
    first=$(( (SLURM_PROCID - 1) * '"$PER_TASK"' ))
    exec antsar run --roles agents=$first-$(( first + '"$PER_TASK"' - 1 )) '"$COMMON"'
  fi'
