#!/usr/bin/env bash
# Installs everything a fresh Debian 12 (bookworm) machine lacks to build and
# test TS-Swarm: host toolchain and libraries, the armhf cross toolchain with
# qemu-user for the `overo` preset. Idempotent: packages already present are
# skipped, and apt is not touched at all when nothing is missing.
#
#   scripts/install-deps.sh            # everything (host + armhf)
#   scripts/install-deps.sh --host     # host only
set -euo pipefail

want_arm=1
for a in "$@"; do
  case "$a" in
    --host) want_arm=0 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "install-deps: unknown option '$a'" >&2; exit 2 ;;
  esac
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

host_pkgs=(
  build-essential cmake ninja-build pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libopencv-dev libi2c-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  valgrind python3
  # scripts/plot-results.py (docs/batches.md); Debian's python3 has it
  python3-matplotlib
  # the 16-bit firmware checks (docs/firmware-toolchains.md): avr-gcc + simavr
  # for the mcu-avr preset, clang for the msp430 syntax check of the dsPIC
  # hardware layers (a host ctest)
  gcc-avr avr-libc simavr clang libclang-rt-14-dev
  # the TAM firmware image run in simavr by host tests (libsimavr + libelf),
  # and avrdude for the TAM flashing command
  libsimavr-dev libelf-dev avrdude
)
# qemu-user only (no qemu-user-binfmt): the overo preset runs the tests through
# CMAKE_CROSSCOMPILING_EMULATOR, not through binfmt_misc. libgmock-dev:armhf
# because the tests link GTest::gmock; no libbenchmark-dev:armhf (benchmarks are
# off in the overo preset).
arm_pkgs=(
  crossbuild-essential-armhf qemu-user
  libc6:armhf libstdc++6:armhf libgtest-dev:armhf libgmock-dev:armhf
  # the robot runtime (runtime/linux-board): i2c-dev helpers and the OpenCV
  # modules that co-install with the host's OpenCV (found by path)
  libi2c-dev:armhf libopencv-core-dev:armhf libopencv-imgproc-dev:armhf
)

missing=()
is_installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
for p in "${host_pkgs[@]}"; do is_installed "$p" || missing+=("$p"); done
if [ "$want_arm" -eq 1 ]; then
  if ! dpkg --print-foreign-architectures | grep -qx armhf; then
    echo "install-deps: adding the armhf architecture"
    $SUDO dpkg --add-architecture armhf
    need_update=1
  fi
  for p in "${arm_pkgs[@]}"; do is_installed "$p" || missing+=("$p"); done
fi

if [ "${#missing[@]}" -eq 0 ] && [ -z "${need_update:-}" ]; then
  echo "install-deps: nothing missing"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
