#!/usr/bin/env bash
# The project's main command (README): one simulated TS-Swarm Mark I_3 run,
# 20 e-pucks in the hexagon of side 0.9 m with three TAMs, cap 2,400 s, the
# realistic sensor models. Installs the host dependencies
# (scripts/install-deps.sh --host), configures and builds the `host` preset
# (only the tsswarm tool), then runs
#   build/host/apps/tsswarm/tsswarm run experiments/mark1-3.toml [ARGS...]
# which prints the times of the chain and of the 1st, 5th and 10th correct
# sequences and writes the results JSON and a PNG snapshot of the chain.
#
#   scripts/run-demo.sh                                  # the experiment as written
#   scripts/run-demo.sh --seed 7 --robots 24 --out results/demo
#   scripts/run-demo.sh experiments/other.toml --seed 3  # another experiment file
# Every argument is passed to `tsswarm run` (see `tsswarm run --help`); a first
# argument ending in .toml replaces the experiment file.
# TSSWARM_NO_DEPS=1 skips the dependency check.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

experiment=experiments/mark1-3.toml
if [ $# -gt 0 ] && [[ "$1" == *.toml ]]; then
  experiment=$1
  shift
fi
case "${1:-}" in
  -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
esac

if [ "${TSSWARM_NO_DEPS:-0}" != 1 ]; then
  bash scripts/install-deps.sh --host
fi

mkdir -p build/logs
log=build/logs/run-demo-build.log
echo "run-demo: configuring and building the host preset's tsswarm target (log: $log)"
if ! { cmake --preset host && cmake --build --preset host --target tsswarm; } >"$log" 2>&1; then
  tail -n 40 "$log" >&2
  echo "run-demo: the build failed; the whole log is $log" >&2
  exit 1
fi

exe=build/host/apps/tsswarm/tsswarm
[ -x "$exe" ] || { echo "run-demo: $exe was not built" >&2; exit 1; }
[ -f "$experiment" ] || { echo "run-demo: no experiment file $experiment" >&2; exit 1; }
echo "run-demo: $exe run $experiment $*"
exec "$exe" run "$experiment" "$@"
