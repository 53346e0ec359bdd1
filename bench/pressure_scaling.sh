#!/usr/bin/env bash
# The pressure solvers on the Re = 1000 lid-driven cavity (steady mode, as
# cases/cavity/re1000_n110.toml, with cavity.n = N) at growing N: set-up,
# time per step, pressure-solve time and iterations per step, peak memory.
#
#   bench/pressure_scaling.sh [--n 110,220,440] [--solvers direct,amg,gamg] [--steps K]
#                             [--ranks 1,2] [--out DIR] [--set KEY=VALUE]...
#
#   --n LIST        particles per side, default 110,220,440
#   --solvers LIST  solver.pressure_solver values, default direct,amg,gamg;
#                   NAME@KEY=VALUE adds a --set for that run only, e.g.
#                   amg@solver.tolerance=1e-6
#   --steps K       pseudo-time steps per run (time.max_steps), default 30;
#                   per-step figures are what is measured, not the steady state
#   --ranks LIST    MPI rank counts, default 1: each run on R > 1 ranks is
#                   `mpirun -np R build/eisph run ...` (app/parallel_run.hpp:
#                   the serial solvers are mapped onto distributed ones; the
#                   momentum column says which solver ran)
#   --out DIR       results directory (default bench/out, git-ignored)
#   --set K=V       passed to every run as --set K=V
#   --repeat K      run the whole set K times, interleaved (every configuration
#                   once, then again), and report each configuration's fastest
#                   run with the median of the K in brackets: on a shared
#                   machine the minimum is the steadiest estimate of the cost
#   --eisph LIST    the binaries to time, comma-separated (default build/eisph);
#                   with several (a before and an after), their runs are
#                   interleaved too, and the table's solver column names the binary
#
# One run at a time, each under /usr/bin/time -v (peak RSS), `uptime` before
# and after. Per-step times come from the run's summary.json (seconds_per_step,
# seconds_per_step_by_phase.poisson_solve), set-up from setup_seconds (all of
# it: particles, operators, the pressure solver) and pressure_solver.setup_seconds
# (the LU factorisation, or the AMG hierarchy and the left null vector).
# The table goes to the terminal and to OUT/pressure_scaling.md.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$REPO/bench/out"
NS="110,220,440"
RANKS="1"
SOLVERS="direct,amg,gamg"
STEPS=30
REPEAT=1
EISPH=""
SETS=()
while (($#)); do
  case "$1" in
    --n) NS="$2"; shift 2 ;;
    --solvers) SOLVERS="$2"; shift 2 ;;
    --steps) STEPS="$2"; shift 2 ;;
    --ranks) RANKS="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --set) SETS+=(--set "$2"); shift 2 ;;
    --repeat) REPEAT="$2"; shift 2 ;;
    --eisph) EISPH="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "pressure_scaling: unknown option $1" >&2; exit 2 ;;
  esac
done
if [ -z "$EISPH" ]; then
  EISPH="$REPO/build/eisph"
  [ -x "$EISPH" ] || "$REPO/scripts/setup.sh"
fi
mkdir -p "$OUT"
TABLE="$OUT/pressure_scaling.md"
{
  echo "| N | particles | ranks | solver | momentum | set-up s (pressure) | ms / step$( ((REPEAT > 1)) && echo " (median)") | pressure ms / step | predictor ms / step | KSP it. / step | peak RSS MiB (a rank) | load before -> after |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$TABLE"
cat "$TABLE"
IFS=, read -r -a ns <<< "$NS"
IFS=, read -r -a solvers <<< "$SOLVERS"
IFS=, read -r -a rank_counts <<< "$RANKS"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
IFS=, read -r -a binaries <<< "$EISPH"
run_one() {  # n ranks spec dir binary
  local n="$1" ranks="$2" spec="$3" dir="$4" binary="$5"
  local solver="${spec%%@*}" extra=() launch=() status=0
  [[ "$spec" == *@* ]] && extra=(--set "${spec#*@}")
  ((ranks > 1)) && launch=(mpirun -np "$ranks")
  rm -rf "$dir"
  uptime | sed 's/.*load average: //' | cut -d, -f1 > "$dir.load"
  /usr/bin/time -v -o "$dir.time" "${launch[@]}" "$binary" run "$REPO/cases/cavity/re1000_n110.toml" --out "$dir" \
    --set "cavity.n=$n" --set "case.name=cavity_re1000_n$n" --set "solver.pressure_solver=$solver" \
    --set "time.max_steps=$STEPS" "${extra[@]}" "${SETS[@]}" > "$dir.log" 2>&1 || status=$?
  uptime | sed 's/.*load average: //' | cut -d, -f1 >> "$dir.load"
  echo "$status" >> "$dir.load"
}
run_dir() {  # n ranks spec k binary-index
  local dir="$OUT/pressure_n${1}_r${2}_${3//[^A-Za-z0-9.=-]/_}"
  ((${#binaries[@]} > 1)) && dir="${dir}_b$5"
  ((REPEAT > 1)) && dir="${dir}_$4"
  echo "$dir"
}
for ((k = 1; k <= REPEAT; ++k)); do
  for n in "${ns[@]}"; do
    for ranks in "${rank_counts[@]}"; do
      for spec in "${solvers[@]}"; do
        for b in "${!binaries[@]}"; do
          run_one "$n" "$ranks" "$spec" "$(run_dir "$n" "$ranks" "$spec" "$k" "$b")" "${binaries[$b]}"
          ((REPEAT > 1)) && echo "pressure_scaling: run $k of $REPEAT: N = $n, $ranks rank(s), $spec, ${binaries[$b]} done"
        done
      done
    done
  done
done
for n in "${ns[@]}"; do
  for ranks in "${rank_counts[@]}"; do
    for spec in "${solvers[@]}"; do
      for b in "${!binaries[@]}"; do
      dirs=()
      for ((k = 1; k <= REPEAT; ++k)); do dirs+=("$(run_dir "$n" "$ranks" "$spec" "$k" "$b")"); done
      label=""
      ((${#binaries[@]} > 1)) && label=" [${binaries[$b]}]"
      /usr/bin/python3 - "$n" "$spec$label" "$ranks" "${dirs[@]}" >> "$TABLE" <<'PY'
import json, statistics, sys
n, spec, ranks, dirs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
runs = []
for d in dirs:
    before, after, status = open(d + ".load").read().split()
    rss = 0
    for line in open(d + ".time"):
        if "Maximum resident set size" in line:
            rss = int(line.split(":")[1])
    try:
        runs.append((json.load(open(d + "/summary.json")), rss, before, after))
    except OSError:
        print(f"| {n} | | {ranks} | {spec} | | run failed (status {status}, {d}.log) | | | | | {rss / 1024:.0f} | {before} -> {after} |")
        sys.exit()
times = [1e3 * s["seconds_per_step"] for s, *_ in runs]
s, rss, before, after = runs[times.index(min(times))]
p = s["pressure_solver"]
phase = s["seconds_per_step_by_phase"]
momentum = "petsc" if s["momentum_solver"]["kind"].startswith("PETSc") else "eigen"
particles = s["particles"]["total"]
step = f"{min(times):.1f}" + (f" ({statistics.median(times):.1f})" if len(times) > 1 else "")
print(f"| {n} | {particles:,} | {s.get('mpi_ranks', 1)} | {p['kind']}{spec[len(spec.split('@')[0]):]} | {momentum} | "
      f"{s['setup_seconds']:.2f} ({p['setup_seconds']:.2f}) | "
      f"{step} | {1e3 * phase['poisson_solve']:.1f} | {1e3 * phase['predictor']:.1f} | "
      f"{p['iterations_mean']:.1f} | {rss / 1024:.0f} | {before} -> {after} |")
PY
      tail -1 "$TABLE"
      done
    done
  done
done
echo "pressure_scaling: table in $TABLE (nproc $(nproc))"
