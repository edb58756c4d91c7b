#!/bin/bash
# Three alternating rounds: Swath (whole process) vs Open3D and small_gicp (read + op), voxel
# then normals. Usage: SWATH=target/release/swath [SWATH_OLD=other/swath] bench/voxel_normals.sh [cloud.ply] [v.ply]
P=${PYTHON:-/work/o3d-venv/bin/python}
B=$(dirname "$0")/peers.py
S=${SWATH:-target/release/swath}
OLD=${SWATH_OLD:-$S}
C=${1:-/tmp/demo-p/cloud.ply}
V=${2:-/tmp/v.ply}
wall() { /usr/bin/time -f "wall %e rss_kb %M" "$@" 2>&1 >/dev/null | grep wall; }
for r in 1 2 3; do
  echo "round $r $(uptime)"
  echo "swath-new voxel $(wall $S filter voxel $C --size 0.5 --out $V --json)"
  echo "o3d $($P $B voxel --lib o3d $C --size 0.5 --runs 1)"
  echo "swath-old voxel $(wall $OLD filter voxel $C --size 0.5 --out /tmp/pv-old.ply --json)"
  echo "sg $($P $B voxel --lib sg $C --size 0.5 --runs 1)"
done
cmp $V /tmp/pv-old.ply && echo VOXEL_IDENTICAL
for r in 1 2 3; do
  echo "nround $r $(uptime)"
  echo "swath-new normals-h $(wall $S normals $V --radius 1.5 --max-nn 30 --out /tmp/pn-h.ply --json)"
  echo "swath-new normals-k20 $(wall $S normals $V --max-nn 20 --out /tmp/pn-k.ply --json)"
  echo "swath-old normals-k20 $(wall $OLD normals $V --max-nn 20 --out /tmp/pn-k-old.ply --json)"
  echo "o3d $($P $B normals --lib o3d $V --radius 1.5 --max-nn 30)"
  echo "o3d $($P $B normals --lib o3d $V --k 20)"
  echo "sg $($P $B normals --lib sg $V --k 20)"
done
echo END
