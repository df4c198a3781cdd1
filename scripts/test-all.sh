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
usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; }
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
for s in "${stages[@]}"; do
  banner "stage $s: cmake --workflow --preset $s ${fresh[*]}"
  log="build/logs/$s.log"
  t0=$SECONDS
  cmake --workflow --preset "$s" "${fresh[@]}" 2>&1 | tee "$log"
  rc=${PIPESTATUS[0]}
  seconds[$s]=$((SECONDS - t0))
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
  if [ "$rc" -eq 0 ]; then result[$s]=PASS; else result[$s]=FAIL; fi
  echo "test-all: stage $s ${result[$s]} in $(fmt_time "${seconds[$s]}") (${detail[$s]})"
done

banner "summary ($(fmt_time $((SECONDS - start_all))) in all)"
n_ok=0
n_bad=0
for s in "${stages[@]}"; do
  printf '  %-7s %-4s %8s  %s\n' "$s" "${result[$s]}" "$(fmt_time "${seconds[$s]}")" "${detail[$s]}"
  if [ "${result[$s]}" = PASS ]; then n_ok=$((n_ok + 1)); else n_bad=$((n_bad + 1)); fi
done
echo "stages: $n_ok passed, $n_bad failed"
echo "tests: $tests_passed passed, $tests_failed failed"
[ "$n_bad" -eq 0 ]
