#!/usr/bin/env bash
# The MPI roadmap build: `mpirun -np 2 rogue roadmap build` writes the file a single-process build
# writes, byte for byte; and a rank killed mid-build fails the job with no file written.
#   tools/check_mpi_build.sh ROGUE MPIEXEC WORKDIR
set -euo pipefail
rogue=$1 mpiexec=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir"
# Root may run ranks here (CI runs as root); localhost only, more ranks than cores allowed.
mpi=("$mpiexec" --allow-run-as-root --oversubscribe -np 2)
build=(roadmap build --scenario narrow --spacing 2 --headings 4 --threads 1)

"$rogue" "${build[@]}" --out "$dir/single.roadmap" > "$dir/single.out"
"${mpi[@]}" "$rogue" "${build[@]}" --out "$dir/ranks.roadmap" > "$dir/ranks.out" 2> "$dir/ranks.err"
grep -q "building over 2 MPI ranks" "$dir/ranks.err" || { cat "$dir/ranks.err"; echo "not built over 2 ranks" >&2; exit 1; }
cmp "$dir/single.roadmap" "$dir/ranks.roadmap"
# The statistics line is the same too (rollouts, steps and edges summed over the ranks).
diff <(sed 's/, [0-9.]* s (.*//' "$dir/single.out" | grep milestones) \
     <(sed 's/, [0-9.]* s (.*//' "$dir/ranks.out" | grep milestones)

# Rank 1 killed while it builds (a finer grid, so that the build lasts a few seconds): the job
# fails and neither the roadmap nor a temporary file is left.
"${mpi[@]}" "$rogue" roadmap build --scenario narrow --spacing 0.5 --headings 8 --threads 1 \
  --out "$dir/killed.roadmap" > /dev/null 2> "$dir/killed.err" &
job=$!
rank1=""
for _ in $(seq 100); do
  for p in $(pgrep -f "roadmap build --scenario narrow --spacing 0.5" || true); do
    if tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then rank1=$p; fi
  done
  [ -n "$rank1" ] && break
  sleep 0.1
done
[ -n "$rank1" ] || { kill $job; echo "rank 1 never started" >&2; exit 1; }
sleep 1
kill -9 "$rank1"
if wait $job; then echo "the job succeeded although rank 1 was killed" >&2; exit 1; fi
if compgen -G "$dir/killed.roadmap*" > /dev/null; then ls -la "$dir"; echo "a file was left by the failed job" >&2; exit 1; fi
echo "mpi roadmap build: 2 ranks give the single-process file; a killed rank leaves no file"
