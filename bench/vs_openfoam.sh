#!/usr/bin/env bash
# eisph against OpenFOAM v1912 (Debian's `openfoam` package) on the Re = 1000
# lid-driven cavity (cases.md, section 1): CPU time, steps and the l2 errors of
# the centreline profiles against the 256 x 256 FV reference, side by side.
#
#   bench/vs_openfoam.sh [--n 60,110] [--out DIR] [--skip-openfoam] [--skip-eisph]
#                        [--eisph-set KEY=VALUE]... [--overhead [--overhead-steps K]
#                        [--overhead-repeats R]]
#
#   --n LIST          resolutions N (N x N cells / particles), default 60,110
#   --out DIR         results directory (default bench/out, git-ignored)
#   --skip-openfoam   do not run OpenFOAM; reuse the results found in DIR
#   --skip-eisph      do not run eisph; reuse the results found in DIR
#   --eisph-set K=V   passed to `eisph run` as --set K=V (repeatable), e.g.
#                     --eisph-set time.end=1 for a short test run
#   --overhead        also measure the cost of the stopping function objects:
#                     icoFoam at the first N for K steps (default 1000) without
#                     and with them, alternately, R times (default 3); the
#                     fastest of each (OUT/overhead.json) is quoted in the table
#
# Per N, one after the other (never in parallel): icoFoam from rest (dt = 1/N)
# until max |U^{n+1} - U^n| / dt < 1e-5 (cases.md's steady criterion, L = U = 1);
# simpleFoam (SIMPLEC) until its initial residuals of p and U are < 1e-6, then
# one icoFoam step from that solution to measure the same criterion on it;
# eisph on cases/cavity/re1000_n{N}.toml as shipped. Each run is timed with
# /usr/bin/time (user + sys = CPU s, elapsed = wall s), with `uptime` before and
# after. The table goes to the terminal and to OUT/vs_openfoam.{md,json,csv}.
# The case dictionaries, with every choice commented, are written by
# bench/openfoam/foam_cases.py; the runs' directories stay in OUT for inspection.
# Exit status: 0, 1 when a run failed (the table is still written), 2 for bad options.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PY=/usr/bin/python3
HELPER="$REPO/bench/vs_openfoam.py"
OUT="$REPO/bench/out"
NS="60,110"
SKIP_OF=0
SKIP_EISPH=0
OVERHEAD=0
OVERHEAD_STEPS=1000
OVERHEAD_REPEATS=3
EISPH_SETS=()

usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; }
die() { echo "vs_openfoam: error: $*" >&2; exit 1; }

while (($#)); do
  case "$1" in
    --n) NS="${2:?--n needs a list, e.g. 60,110}"; shift 2 ;;
    --n=*) NS="${1#*=}"; shift ;;
    --out) OUT="${2:?--out needs a directory}"; shift 2 ;;
    --out=*) OUT="${1#*=}"; shift ;;
    --skip-openfoam) SKIP_OF=1; shift ;;
    --skip-eisph) SKIP_EISPH=1; shift ;;
    --eisph-set) EISPH_SETS+=("${2:?--eisph-set needs KEY=VALUE}"); shift 2 ;;
    --eisph-set=*) EISPH_SETS+=("${1#*=}"); shift ;;
    --overhead) OVERHEAD=1; shift ;;
    --overhead-steps) OVERHEAD_STEPS="${2:?--overhead-steps needs a number}"; OVERHEAD=1; shift 2 ;;
    --overhead-repeats) OVERHEAD_REPEATS="${2:?--overhead-repeats needs a number}"; OVERHEAD=1; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "vs_openfoam: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$NS" =~ ^[0-9]+(,[0-9]+)*$ ]] || { echo "vs_openfoam: --n wants a comma-separated list of integers, got '$NS'" >&2; exit 2; }
for kv in "${EISPH_SETS[@]}"; do
  [[ "$kv" == *=* ]] || { echo "vs_openfoam: --eisph-set wants KEY=VALUE, got '$kv'" >&2; exit 2; }
done
IFS=, read -r -a NLIST <<< "$NS"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
[ -x "$PY" ] || die "$PY not found (Debian's python3 with numpy: apt-get install python3-numpy)"

# --- packages and the eisph build ---------------------------------------------------
SUDO=(); [ "$(id -u)" -eq 0 ] || SUDO=(sudo)
need=()
[ -x /usr/bin/time ] || need+=(time)
if ((!SKIP_OF)) && ! dpkg-query -W -f='${Status}' openfoam 2>/dev/null | grep -q "install ok installed"; then
  need+=(openfoam)
fi
if ((${#need[@]})); then
  echo "vs_openfoam: installing ${need[*]}"
  "${SUDO[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq "${need[@]}" >/dev/null \
    || die "apt-get install ${need[*]} failed"
fi
if ((!SKIP_EISPH)) && [ ! -x "$REPO/build/eisph" ]; then
  echo "vs_openfoam: build/eisph missing, running scripts/setup.sh"
  "$REPO/scripts/setup.sh" || die "scripts/setup.sh failed"
fi

# Debian's package puts the applications in /usr/bin (icoFoam, simpleFoam, blockMesh,
# postProcess, ...) and the project's etc/ in /usr/share/openfoam/etc; there is no
# openfoam1912 wrapper on PATH and no /usr/lib/openfoam. The applications find their
# etc/ files (etc/controlDict, caseDicts for -func) through WM_PROJECT_DIR, which
# /usr/share/openfoam/etc/bashrc sets (to /usr/share/openfoam); sourcing it prints
# harmless complaints about bin/foamEtcFile, which Debian does not ship.
if ((!SKIP_OF)); then
  FOAM_BASHRC=/usr/share/openfoam/etc/bashrc
  [ -f "$FOAM_BASHRC" ] || die "$FOAM_BASHRC not found (is Debian's openfoam package installed?)"
  set +eu
  # shellcheck disable=SC1090
  source "$FOAM_BASHRC" >/dev/null 2>&1
  set -eu
  [ -f "${WM_PROJECT_DIR:-/nonexistent}/etc/controlDict" ] \
    || die "sourcing $FOAM_BASHRC did not give an OpenFOAM environment (WM_PROJECT_DIR='${WM_PROJECT_DIR:-}')"
  for app in blockMesh icoFoam simpleFoam postProcess; do
    command -v "$app" >/dev/null || die "OpenFOAM application $app not on PATH"
  done
  echo "vs_openfoam: OpenFOAM $WM_PROJECT_VERSION from $(dirname "$(command -v icoFoam)"), etc in $WM_PROJECT_DIR/etc"
fi

# --- timed runs ---------------------------------------------------------------------
FAILED=()
NPROC="$(nproc)"
EISPH_SHA=""
EISPH_MTIME=""

# timed CODE N DIR LOG CMD...: runs CMD in DIR under /usr/bin/time, stdout+stderr to LOG
# (echoed for eisph), records DIR/run.json; returns the command's exit status.
timed() {
  local code="$1" n="$2" dir="$3" log="$4"; shift 4
  local before after rc=0
  if [ "$code" = eisph ]; then   # which binary this run uses (others may rebuild build/ meanwhile)
    EISPH_SHA="$(sha256sum "$REPO/build/eisph" | cut -d' ' -f1)"
    EISPH_MTIME="$(stat -c %Y "$REPO/build/eisph")"
  fi
  before="$(uptime)"
  echo "  load before: $before  (nproc $NPROC)"
  echo "  \$ $*"
  if [ "$code" = eisph ]; then
    # eisph: its output and progress (stderr, then a pipe: progress lines, no bar) to the terminal and LOG
    set +e
    (cd "$dir" && /usr/bin/time -f '%U %S %e' -o "$dir/time.txt" "$@" 2>&1) | tee "$log"
    rc="${PIPESTATUS[0]}"
    set -e
  else
    (cd "$dir" && /usr/bin/time -f '%U %S %e' -o "$dir/time.txt" "$@") > "$log" 2>&1 || rc=$?
  fi
  after="$(uptime)"
  echo "  load after:  $after"
  local extra=()
  if [ "$code" = eisph ]; then
    for kv in "${EISPH_SETS[@]}"; do extra+=(--set "$kv"); done
    extra+=(--binary-sha256 "$EISPH_SHA" --binary-mtime "$EISPH_MTIME")
  fi
  "$PY" "$HELPER" record --dir "$dir" --code "$code" --n "$n" --time-file "$dir/time.txt" --log "$log" \
    --rc "$rc" --load-before "$before" --load-after "$after" --nproc "$NPROC" --command "$*" "${extra[@]}"
  if [ -f "$dir/time.txt" ]; then
    echo "  $code N = $n: exit $rc, $(awk 'END{printf "%.1f CPU s (user %s, sys %s), %s wall s", $1+$2, $1, $2, $3}' "$dir/time.txt")"
  fi
  return "$rc"
}

fail() { echo "vs_openfoam: error: $*" >&2; FAILED+=("$*"); }

# foam_case KIND N DIR [extra args]: write the case and its mesh
foam_case() {
  local kind="$1" n="$2" dir="$3"; shift 3
  rm -rf "$dir"
  "$PY" "$HELPER" case "$kind" --n "$n" --dir "$dir" "$@"
  (cd "$dir" && blockMesh > log.blockMesh 2>&1) || { echo "blockMesh failed, see $dir/log.blockMesh" >&2; return 1; }
}

# foam_sample DIR: cell centres of the final time, then the centreline profiles
foam_sample() {
  local dir="$1"
  (cd "$dir" && postProcess -func writeCellCentres -latestTime > log.cellCentres 2>&1) \
    || { echo "postProcess -func writeCellCentres failed, see $1/log.cellCentres" >&2; return 1; }
  "$PY" "$HELPER" sample --dir "$dir"
}

run_icofoam() {
  local n="$1" dir="$OUT/icoFoam_n$1"
  echo; echo "== icoFoam, N = $n ($dir)"
  foam_case ico "$n" "$dir" || { fail "icoFoam N = $n: case set-up failed"; return; }
  if ! timed icoFoam "$n" "$dir" "$dir/log.icoFoam" icoFoam; then
    fail "icoFoam N = $n failed (log: $dir/log.icoFoam)"; return
  fi
  grep -q "steady condition satisfied" "$dir/log.icoFoam" \
    || fail "icoFoam N = $n reached its end time without meeting the steady criterion (log: $dir/log.icoFoam)"
  foam_sample "$dir" || fail "icoFoam N = $n: sampling failed"
}

run_simplefoam() {
  local n="$1" dir="$OUT/simpleFoam_n$1" probe="$OUT/probe_simpleFoam_n$1"
  echo; echo "== simpleFoam, N = $n ($dir)"
  foam_case simple "$n" "$dir" || { fail "simpleFoam N = $n: case set-up failed"; return; }
  if ! timed simpleFoam "$n" "$dir" "$dir/log.simpleFoam" simpleFoam; then
    fail "simpleFoam N = $n failed (log: $dir/log.simpleFoam)"; return
  fi
  grep -q "SIMPLE solution converged" "$dir/log.simpleFoam" \
    || fail "simpleFoam N = $n did not converge to residuals 1e-6 (log: $dir/log.simpleFoam)"
  foam_sample "$dir" || { fail "simpleFoam N = $n: sampling failed"; return; }
  echo "  one icoFoam step (dt = 1/N) from the simpleFoam solution: the steady criterion on it"
  foam_case probe "$n" "$probe" --from "$dir" || { fail "probe N = $n: set-up failed"; return; }
  timed probe "$n" "$probe" "$probe/log.icoFoam" icoFoam || fail "probe N = $n failed (log: $probe/log.icoFoam)"
}

run_eisph() {
  local n="$1" dir="$OUT/eisph_n$1" case_file="$REPO/cases/cavity/re1000_n$1.toml"
  echo; echo "== eisph, N = $n ($dir)"
  [ -f "$case_file" ] || { fail "eisph N = $n: no case file $case_file"; return; }
  mkdir -p "$dir"
  rm -f "$dir/summary.json" "$dir/run.json"   # a stale summary must not pass for this run's
  local sets=()
  for kv in "${EISPH_SETS[@]}"; do sets+=(--set "$kv"); done
  if ! timed eisph "$n" "$dir" "$dir/eisph.log" "$REPO/build/eisph" run "$case_file" --out "$dir" "${sets[@]}"; then
    fail "eisph N = $n failed (log: $dir/eisph.log)"; return
  fi
  [ -f "$dir/summary.json" ] || fail "eisph N = $n wrote no $dir/summary.json"
}

run_overhead() {
  local n="${NLIST[0]}" k="$OVERHEAD_STEPS" r
  echo; echo "== overhead of the stopping function objects: icoFoam N = $n, $k steps without and with them, $OVERHEAD_REPEATS times"
  local with="$OUT/overhead_with_n$n" without="$OUT/overhead_without_n$n"
  if ! { foam_case ico-steps "$n" "$with" --steps "$k" && foam_case ico-plain "$n" "$without" --steps "$k"; }; then
    fail "overhead: case set-up failed"; return
  fi
  for ((r = 1; r <= OVERHEAD_REPEATS; r++)); do
    timed icoFoam-plain "$n" "$without" "$without/log.icoFoam" icoFoam || { fail "overhead run failed"; return; }
    cp "$without/run.json" "$without/run_$r.json"
    timed icoFoam "$n" "$with" "$with/log.icoFoam" icoFoam || { fail "overhead run failed"; return; }
    cp "$with/run.json" "$with/run_$r.json"
  done
  "$PY" "$HELPER" overhead --out "$OUT" --n "$n"
}

echo "vs_openfoam: N = $NS, results in $OUT, nproc $NPROC"
((OVERHEAD && !SKIP_OF)) && run_overhead
for n in "${NLIST[@]}"; do
  if ((!SKIP_OF)); then
    run_icofoam "$n"
    run_simplefoam "$n"
  fi
  if ((!SKIP_EISPH)); then
    run_eisph "$n"
  fi
done

echo
rc=0
"$PY" "$HELPER" report --out "$OUT" --n "$NS" || rc=$?
if ((${#FAILED[@]})); then
  echo >&2
  printf 'vs_openfoam: FAILED: %s\n' "${FAILED[@]}" >&2
  exit 1
fi
exit "$rc"
