#!/usr/bin/env bash
# Times LAMMPS (gran/hooke/history, RANKS MPI ranks of 1 thread) on the beds written by
#   ./build/tests/bench/crater_bench --lammps-out=out/lammps
# and prints one line per scene:
#   scene natoms steps loop_seconds particle_steps_per_second
# plus '#' lines with LAMMPS's neighbour statistics for the timed run.
#
# Usage: tests/bench/lammps/run_lammps.sh [bed.data [bed_ball.data]]
# Environment: LMP (executable, default lmp), RANKS (MPI ranks, default 1;
#              more run through mpirun, one thread each), N (timed steps, 5000),
#              WARM (warm-up steps, 200), NEIGH (bin|multi, default bin),
#              LOGDIR (where the LAMMPS logs go, default a fresh temp dir).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
LMP="${LMP:-lmp}"
N="${N:-5000}"
WARM="${WARM:-200}"
NEIGH="${NEIGH:-bin}"
RANKS="${RANKS:-1}"
launch=()
if [[ "$RANKS" -gt 1 ]]; then
  if ! command -v mpirun >/dev/null 2>&1; then
    echo "run_lammps.sh: RANKS=$RANKS needs mpirun (apt-get install -y openmpi-bin)" >&2
    exit 2
  fi
  # root in a container needs the two --allow flags; --bind-to core keeps one rank per core.
  launch=(mpirun --allow-run-as-root --oversubscribe --bind-to core -np "$RANKS")
fi

if ! command -v "$LMP" >/dev/null 2>&1; then
  echo "run_lammps.sh: LAMMPS executable '$LMP' not found." >&2
  echo "  Install it (Debian/Ubuntu: apt-get install -y lammps, which provides 'lmp')" >&2
  echo "  or point LMP at your binary, e.g. LMP=lmp_serial $0" >&2
  exit 2
fi

beds=("${1:-$root/out/lammps/dense_bed.data}" "${2:-$root/out/lammps/dense_bed_ball.data}")
for f in "${beds[@]}"; do
  if [[ ! -r "$f" ]]; then
    echo "run_lammps.sh: data file '$f' not found; write it first with" >&2
    echo "  ./build/tests/bench/crater_bench --lammps-out=out/lammps" >&2
    exit 3
  fi
done

LOGDIR="${LOGDIR:-$(mktemp -d -t crater-lammps.XXXXXX)}"
mkdir -p "$LOGDIR"
export OMP_NUM_THREADS=1

echo "# $("$LMP" -h 2>/dev/null | grep -m1 -E '^Large-scale|LAMMPS \(' || true)"
echo "# neighbor 0.25 $NEIGH, $RANKS MPI rank(s), warm-up $WARM steps, logs in $LOGDIR"
echo "scene natoms steps loop_seconds particle_steps_per_second"
for f in "${beds[@]}"; do
  scene="$(basename "$f" .data)"
  log="$LOGDIR/$scene.log"
  if ! "${launch[@]}" "$LMP" -in "$here/dense_bed.in" -var data "$f" -var N "$N" -var warm "$WARM" \
       -var nstyle "$NEIGH" -log "$log" -screen none; then
    echo "run_lammps.sh: LAMMPS failed on $f (see $log)" >&2
    exit 4
  fi
  # The timed run is the last "Loop time" of the log.
  line="$(grep -E '^Loop time of [0-9.eE+-]+ on [0-9]+ procs for [0-9]+ steps with [0-9]+ atoms' "$log" | tail -n 1)"
  if [[ -z "$line" ]]; then
    echo "run_lammps.sh: no 'Loop time' line in $log" >&2
    exit 4
  fi
  read -r secs steps natoms <<<"$(sed -E 's/^Loop time of ([^ ]+) on [0-9]+ procs for ([0-9]+) steps with ([0-9]+) atoms.*/\1 \2 \3/' <<<"$line")"
  pss="$(awk -v n="$natoms" -v s="$steps" -v t="$secs" 'BEGIN { printf "%.4g", n * s / t }')"
  echo "$scene $natoms $steps $secs $pss"
  builds="$(grep -E '^Neighbor list builds' "$log" | tail -n 1 | awk '{print $NF}')"
  neighs="$(grep -E '^Ave neighs/atom' "$log" | tail -n 1 | awk '{print $NF}')"
  ke0="$(awk '/^ *Step Atoms c_ket/{getline; print $3; exit}' "$log")"
  ke1="$(awk '/^ *Step Atoms c_ket/{h=1; next} h && /^ +[0-9]+ +[0-9]+ /{k=$3} /^Loop time/{h=0} END{print k}' "$log")"
  echo "#   $scene: neighbor list builds $builds, ave neighs/atom $neighs (half list), translational KE of mobile atoms $ke0 -> $ke1"
done
