#!/usr/bin/env bash
# The project's test command (README, CI). Installs what is missing
# (scripts/install-deps.sh, idempotent), then runs the CMake workflows
#   host   Release build, every test          (cmake --workflow --preset host)
#   asan   ASan+UBSan build, every test       (cmake --workflow --preset asan)
#   overo  armhf cross build, tests in qemu   (cmake --workflow --preset overo)
#   mcu-avr  firmware logic built by avr-gcc (16-bit int), tests under simavr
#            (cmake --workflow --preset mcu-avr)
#   tam    the TAM firmware image, as a user builds it to flash (no tests of
#          its own: the host and asan stages run the image in simavr)
#            (cmake --workflow --preset tam)
# Every stage runs even if an earlier one failed; the exit code is non-zero if
# any stage (or the dependency install) failed. Logs: build/logs/<stage>.log.
#
# Each stage runs its workflow's steps (configure, build, test), and the stages
# overlap where the machine would otherwise idle: the small mcu-avr and tam
# stages run in the background from the start, the big builds (overo, asan,
# host: each uses every core) run one after the other, and a stage's tests run
# while the next stage builds (they mostly wait on ptys, subprocesses and
# simulated peers). The output of a background step is shown when it ends.
#
#   scripts/test-all.sh                    # every stage (what CI runs)
#   scripts/test-all.sh --only host        # one stage; repeat or use a comma
#   scripts/test-all.sh --only host,asan   #   list for several
#   scripts/test-all.sh --no-deps          # skip scripts/install-deps.sh
#   scripts/test-all.sh --fresh            # reconfigure from scratch
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
cd "$root" || exit 2

default_stages=(host asan overo mcu-avr tam)
stages=()
deps=1
fresh=()
usage() { sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --only)
      [ $# -ge 2 ] || { echo "test-all: --only needs host, asan, overo, mcu-avr or tam" >&2; exit 2; }
      IFS=',' read -r -a picked <<<"$2"
      for s in "${picked[@]}"; do
        case "$s" in
          host|asan|overo|mcu-avr|tam) stages+=("$s") ;;
          *) echo "test-all: unknown stage '$s' (host, asan, overo, mcu-avr, tam)" >&2; exit 2 ;;
        esac
      done
      shift 2 ;;
    --only=*) set -- --only "${1#--only=}" "${@:2}" ;;
    --no-deps) deps=0; shift ;;
    --fresh) fresh=(--fresh); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "test-all: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[ ${#stages[@]} -gt 0 ] || stages=("${default_stages[@]}")

banner() {
  printf '\n%s\n== %s\n%s\n' "================================================================" "$*" \
    "================================================================"
}
fmt_time() { printf '%dm%02ds' $(($1 / 60)) $(($1 % 60)); }

start_all=$SECONDS
if [ "$deps" -eq 1 ]; then
  dep_args=()
  case " ${stages[*]} " in *" overo "*) ;; *) dep_args=(--host) ;; esac
  banner "dependencies: scripts/install-deps.sh ${dep_args[*]}"
  if ! bash "$here/install-deps.sh" "${dep_args[@]}"; then
    echo "test-all: installing the dependencies failed; nothing was built" >&2
    echo "stages: 0 passed, ${#stages[@]} failed"
    exit 1
  fi
fi

mkdir -p build/logs
declare -A result seconds detail
tests_passed=0
tests_failed=0
rcdir=$(mktemp -d)
trap 'rm -rf "$rcdir"' EXIT
# Interrupted: stop the background steps too (they ignore SIGINT).
kill_tree() { local c; for c in $(ps -o pid= --ppid "$1" 2>/dev/null); do kill_tree "$c"; done; kill "$1" 2>/dev/null; }
trap 'trap - INT TERM; for c in $(ps -o pid= --ppid $$); do kill_tree "$c"; done; exit 130' INT TERM

# One step of stage $1 (configure+build or test) into its log; its exit code
# lands in $rcdir/$1.<step>.
run_build() {
  local s=$1 log="build/logs/$1.log" rc=0
  {
    echo "test-all: stage $s: cmake --preset $s ${fresh[*]} && cmake --build --preset $s"
    cmake --preset "$s" "${fresh[@]}" && cmake --build --preset "$s"
  } >>"$log" 2>&1 || rc=$?
  echo "$rc" >"$rcdir/$s.build"
}
run_test() {
  local s=$1 log="build/logs/$1.log" rc=0
  echo "test-all: stage $s: ctest --preset $s" >>"$log"
  ctest --preset "$s" >>"$log" 2>&1 || rc=$?
  echo "$rc" >"$rcdir/$s.test"
}
# The whole stage: its build, then (except tam, which has no tests) its tests.
run_stage() {
  local s=$1
  SECONDS=0
  run_build "$s"
  [ "$s" = tam ] || [ "$(cat "$rcdir/$s.build")" -ne 0 ] || run_test "$s"
  echo "$SECONDS" >"$rcdir/$s.seconds"
}
has_stage() { case " ${stages[*]} " in *" $1 "*) return 0 ;; esac; return 1; }

for s in "${stages[@]}"; do : >"build/logs/$s.log"; done
pids=()
# The small stages, in the background.
for s in mcu-avr tam; do
  if has_stage "$s"; then
    run_stage "$s" &
    pids+=("$s:$!")
  fi
done
# The big ones: builds in turn (shown live), each stage's tests in the background.
for s in overo asan host; do
  has_stage "$s" || continue
  banner "stage $s: build (cmake --preset $s ${fresh[*]} && cmake --build --preset $s)"
  t0=$SECONDS
  run_build "$s" &
  bpid=$!
  tail -n +1 -f --pid="$bpid" "build/logs/$s.log" 2>/dev/null
  wait "$bpid"
  echo "$((SECONDS - t0))" >"$rcdir/$s.build_seconds"
  if [ "$(cat "$rcdir/$s.build")" -eq 0 ]; then
    echo "test-all: stage $s built in $(fmt_time $((SECONDS - t0))); its tests run in the background (ctest --preset $s)"
    ( t1=$SECONDS; run_test "$s"; echo "$((SECONDS - t1))" >"$rcdir/$s.seconds" ) &
    pids+=("$s:$!")
  else
    echo "$((SECONDS - t0))" >"$rcdir/$s.seconds"
  fi
done
# Wait for the background steps, showing each one's output as it ends.
for entry in "${pids[@]}"; do
  s=${entry%%:*}
  wait "${entry#*:}"
  case "$s" in
    mcu-avr|tam) banner "stage $s (ran in the background)"; cat "build/logs/$s.log" ;;
    *) banner "stage $s: tests (ran in the background)"; sed -n '/^test-all: stage [a-z-]*: ctest/,$p' "build/logs/$s.log" ;;
  esac
done

for s in "${stages[@]}"; do
  log="build/logs/$s.log"
  rc=$(cat "$rcdir/$s.build" 2>/dev/null || echo 1)
  if [ "$rc" -eq 0 ] && [ "$s" != tam ]; then rc=$(cat "$rcdir/$s.test" 2>/dev/null || echo 1); fi
  seconds[$s]=$(cat "$rcdir/$s.seconds" 2>/dev/null || echo 0)
  # ctest's closing line: "100% tests passed, 0 tests failed out of 123"
  line=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n 1)
  if [ -n "$line" ]; then
    failed=$(sed -E 's/.* ([0-9]+) tests? failed out of.*/\1/' <<<"$line")
    total=$(sed -E 's/.*out of ([0-9]+).*/\1/' <<<"$line")
    tests_passed=$((tests_passed + total - failed))
    tests_failed=$((tests_failed + failed))
    detail[$s]="$((total - failed)) of $total tests passed"
  elif [ "$s" = tam ] && [ "$rc" -eq 0 ]; then
    elf=build/tam/firmware/tam-arduino/tam-firmware.elf
    detail[$s]="image built: $(avr-size -C --mcu=atmega1284p "$elf" 2>/dev/null | grep -E '^(Program|Data):' | tr -s ' ' | paste -sd ';' -)"
  elif grep -q 'No tests were found' "$log"; then
    detail[$s]="no tests found"
  else
    detail[$s]="did not reach ctest (configure or build failed, see $log)"
  fi
  if [ -f "$rcdir/$s.build_seconds" ]; then
    detail[$s]="${detail[$s]}; build $(fmt_time "$(cat "$rcdir/$s.build_seconds")")"
    [ ! -f "$rcdir/$s.test" ] || detail[$s]="${detail[$s]}, tests $(fmt_time "${seconds[$s]}")"
  else
    detail[$s]="${detail[$s]}; $(fmt_time "${seconds[$s]}") in the background"
  fi
  if [ "$rc" -eq 0 ]; then result[$s]=PASS; else result[$s]=FAIL; fi
  echo "test-all: stage $s ${result[$s]} (${detail[$s]})"
done

banner "summary ($(fmt_time $((SECONDS - start_all))) in all)"
n_ok=0
n_bad=0
for s in "${stages[@]}"; do
  printf '  %-7s %-4s  %s\n' "$s" "${result[$s]}" "${detail[$s]}"
  if [ "${result[$s]}" = PASS ]; then n_ok=$((n_ok + 1)); else n_bad=$((n_bad + 1)); fi
done
echo "stages: $n_ok passed, $n_bad failed"
echo "tests: $tests_passed passed, $tests_failed failed"
[ "$n_bad" -eq 0 ]
