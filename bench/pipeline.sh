#!/usr/bin/env bash
# The steel-node job as a Swath user runs it, one `swath` process per step, each timed with its
# peak memory: voxel 0.5 mm of every sweep → multiway registration (normals inside) → TSDF fusion
# of the aligned sweeps → Taubin → STL. The peer's side is `bench/peers.py pipeline`.
#   SWATH=target/release/swath bench/pipeline.sh OUT_DIR SWEEP_0.ply … SWEEP_5.ply
# Prints one line per step ("step seconds peak_kB") and the total; the largest peak is the
# job's peak memory (the steps run one after another).
set -euo pipefail
swath="${SWATH:-target/release/swath}"
out="$1"; shift
mkdir -p "$out"
step() { local name="$1"; shift; /usr/bin/time -f "$name %e %M" "$@" > /dev/null 2>> "$out/times.txt"; tail -1 "$out/times.txt"; }
: > "$out/times.txt"
voxelled=()
for i in $(seq 0 $(($# - 1))); do
  step "voxel_$i" "$swath" filter voxel "${@:$((i + 1)):1}" --size 0.5 --out "$out/v$i.ply"
  voxelled+=("$out/v$i.ply")
done
step multiway "$swath" register multiway "${voxelled[@]}" --voxel 0.5 --out "$out/aligned" --json
aligned=()
for i in $(seq 0 $(($# - 1))); do aligned+=("$out/aligned/aligned_$i.ply"); done
step tsdf "$swath" mesh tsdf "${aligned[@]}" --out "$out/fused.ply" --json
step taubin "$swath" smooth taubin "$out/fused.ply" --out "$out/mesh.stl" --json
awk '{ s += $2; if ($3 > m) m = $3 } END { printf "total %.2f s, peak %.0f MB\n", s, m / 1024 }' "$out/times.txt"
