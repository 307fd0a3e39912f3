#!/bin/sh
# Scheduler overhead: runs each 200-run study with 1 and with 2 threads on fresh databases and
# prints sandpile's own summary (wall time, share of worker time in the engine), runs/s and the
# 2-thread speed-up. overhead_study.toml uses the default checkpoint cadence;
# overhead_study_checkpointed.toml stores a checkpoint and a snapshot in every run.
# Usage: sweep/scheduler/bench/run_overhead.sh path/to/sandpile [scratch-dir]
set -eu
sandpile=${1:?usage: run_overhead.sh path/to/sandpile [scratch-dir]}
dir=${2:-$(mktemp -d)}
mkdir -p "$dir"
here=$(dirname "$0")
for study in overhead_study overhead_study_checkpointed; do
  for threads in 1 2; do
    db="$dir/$study-$threads.sqlite"
    rm -f "$db" "$db-wal" "$db-shm"
    start=$(date +%s.%N)
    "$sandpile" run "$here/$study.toml" --db "$db" --threads "$threads" 2>&1 | tail -n 1
    end=$(date +%s.%N)
    rate=$(echo "200 / ($end - $start)" | bc -l)
    [ "$threads" = 1 ] && base=$rate
    echo "$study threads=$threads: $(echo "$rate" | cut -c1-6) runs/s" \
         "(process wall $(echo "$end - $start" | bc -l | cut -c1-6) s," \
         "speed-up $(echo "$rate / $base" | bc -l | cut -c1-4))"
  done
done
