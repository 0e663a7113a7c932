#!/usr/bin/env bash
# Roadmap builds of the warehouses of tools/run_scale_sites.sh (OUT/warehouse_S.yaml, which that
# script writes) on 1 thread, 2 threads and 2 MPI ranks of 1 thread, for the speed-up; the three
# files must be identical (cmp). Appends nothing: writes OUT/mpi.csv (size, wall seconds and peak
# KB of each, rank 0's for MPI), which tools/plot_scale_sites.py adds to its roadmap figure.
# About 6 minutes for 20 50 100 200 on a 2-core machine. Needs rogue built with MPI.
#
#   tools/run_scale_mpi.sh build/bin/rogue out/scale_sites "20 50 100 200"
set -euo pipefail
rogue=$1 out=$2 sizes=${3:-"20 50 100 200"}
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "size,threads1_s,threads1_kb,threads2_s,threads2_kb,ranks2_s,ranks2_kb" > "$tmp/mpi.csv"
for size in $sizes; do
  sc=$out/warehouse_$size.yaml
  [ -f "$sc" ] || { echo "scale-mpi: $sc missing: run tools/run_scale_sites.sh first" >&2; exit 1; }
  row=$size
  for how in threads1 threads2 ranks2; do
    case $how in
      threads1) cmd=("$rogue" roadmap build --scenario "$sc" --threads 1) ;;
      threads2) cmd=("$rogue" roadmap build --scenario "$sc" --threads 2) ;;
      ranks2) cmd=("${mpi[@]}" "$rogue" roadmap build --scenario "$sc" --threads 1) ;;
    esac
    echo "scale-mpi: ${size} m, ${how}" >&2
    /usr/bin/time -f "%e %M" -o "$tmp/time.txt" "${cmd[@]}" --out "$tmp/$how.roadmap" \
      > /dev/null 2> "$tmp/log.txt"
    read -r wall kb < "$tmp/time.txt"
    row="$row,$wall,$kb"
  done
  cmp "$tmp/threads1.roadmap" "$tmp/threads2.roadmap"
  cmp "$tmp/threads1.roadmap" "$tmp/ranks2.roadmap"
  echo "$row" >> "$tmp/mpi.csv"
done
mv "$tmp/mpi.csv" "$out/mpi.csv"
echo "wrote $out/mpi.csv" >&2
