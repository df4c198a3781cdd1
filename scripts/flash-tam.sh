#!/usr/bin/env bash
# Flashes the TAM firmware (ATmega1284P) through the TAM's serial bootloader
# with avrdude (docs/tam-firmware.md):
#
#   scripts/flash-tam.sh --port /dev/ttyUSB0 [--baud 115200|57600] [--old-bootloader]
#                        [--dry-run] [IMAGE.hex]
#
#   --port DEV        the TAM's serial port (required; there is no default)
#   --baud N          bootloader baud rate (default 115200, Optiboot)
#   --old-bootloader  the same as --baud 57600 (older ATmegaBOOT bootloaders)
#   --dry-run         check the image and print the avrdude command, run nothing
#   IMAGE.hex         default build/tam/firmware/tam-arduino/tam-firmware.hex
#                     (cmake --workflow --preset tam)
#
# Before flashing, the Intel HEX file is checked: well-formed records with good
# checksums, some data, and no byte at or above 0x1FC00, where the 1 KB boot
# section (high fuse 0xDE) begins: the application must fit below it.
#
# Exit codes: 0 flashed (or dry run OK); 1 avrdude failed; 2 usage, missing
# port or avrdude; 3 bad or oversize image.
set -uo pipefail

BOOT_START=$((0x1FC00))
root=$(cd "$(dirname "$0")/.." && pwd)
port=""
baud=115200
dry=0
image=""
usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --port) port=${2-}; [ -n "$port" ] || { echo "flash-tam: --port needs a device" >&2; exit 2; }; shift 2 ;;
    --port=*) port=${1#--port=}; shift ;;
    --baud) baud=${2-}; shift 2 ;;
    --old-bootloader) baud=57600; shift ;;
    --dry-run) dry=1; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "flash-tam: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    *) [ -z "$image" ] || { echo "flash-tam: one image only" >&2; exit 2; }; image=$1; shift ;;
  esac
done
[ -n "$image" ] || image="$root/build/tam/firmware/tam-arduino/tam-firmware.hex"
case "$baud" in
  115200|57600) ;;
  *) echo "flash-tam: baud must be 115200 (Optiboot) or 57600 (old bootloader), not '$baud'" >&2; exit 2 ;;
esac
if [ -z "$port" ]; then
  echo "flash-tam: no serial port given (--port /dev/ttyUSB0); refusing to guess" >&2
  exit 2
fi
if [ ! -r "$image" ]; then
  echo "flash-tam: cannot read image '$image' (build it: cmake --workflow --preset tam)" >&2
  exit 3
fi

# Intel HEX check: prints "<lowest> <end> <bytes>" or an error naming the line.
check=$(awk -v boot="$BOOT_START" '
  function hexv(s,   i, v, c) { v = 0; s = toupper(s)
    for (i = 1; i <= length(s); i++) { c = index("0123456789ABCDEF", substr(s, i, 1)); if (c == 0) return -1; v = v * 16 + c - 1 }
    return v }
  BEGIN { base = 0; lo = -1; hi = 0; total = 0; eof = 0 }
  { sub(/\r$/, "") }
  /^$/ { next }
  {
    if (substr($0, 1, 1) != ":" || (length($0) - 1) % 2 != 0 || length($0) < 11) { printf "line %d: not an Intel HEX record\n", NR; exit 1 }
    n = hexv(substr($0, 2, 2)); addr = hexv(substr($0, 4, 4)); type = hexv(substr($0, 8, 2))
    if (n < 0 || addr < 0 || type < 0 || length($0) != 11 + 2 * n) { printf "line %d: bad record length\n", NR; exit 1 }
    sum = 0
    for (i = 2; i < length($0); i += 2) { b = hexv(substr($0, i, 2)); if (b < 0) { printf "line %d: not hex\n", NR; exit 1 }; sum += b }
    if (sum % 256 != 0) { printf "line %d: bad checksum\n", NR; exit 1 }
    if (eof) { printf "line %d: data after the end-of-file record\n", NR; exit 1 }
    if (type == 0) {
      a = base + addr; if (lo < 0 || a < lo) lo = a; if (a + n > hi) hi = a + n; total += n
    } else if (type == 1) { eof = 1
    } else if (type == 2) { base = hexv(substr($0, 10, 4)) * 16
    } else if (type == 4) { base = hexv(substr($0, 10, 4)) * 65536
    } else if (type != 3 && type != 5) { printf "line %d: unknown record type %d\n", NR, type; exit 1 }
  }
  END { if (total == 0) { print "no data records"; exit 1 }
        if (!eof) { print "no end-of-file record (truncated file?)"; exit 1 }
        printf "%d %d %d\n", lo, hi, total }
' "$image") || { echo "flash-tam: '$image': $check" >&2; exit 3; }
read -r lo end bytes <<<"$check"
if [ "$end" -gt "$BOOT_START" ]; then
  printf 'flash-tam: %s reaches 0x%X: it would overwrite the boot section at 0x%X (%d bytes too many); refusing\n' \
    "$image" "$end" "$BOOT_START" $((end - BOOT_START)) >&2
  exit 3
fi
printf 'flash-tam: %s: %d bytes at 0x%X..0x%X, %d bytes free below the bootloader (0x%X)\n' \
  "$image" "$bytes" "$lo" $((end - 1)) $((BOOT_START - end)) "$BOOT_START"

cmd=(avrdude -p atmega1284p -c arduino -P "$port" -b "$baud" -D -U "flash:w:$image:i")
if [ "$dry" = 1 ]; then
  echo "flash-tam: dry run, would run:"
  printf '%q ' "${cmd[@]}"
  echo
  exit 0
fi
command -v avrdude >/dev/null 2>&1 || { echo "flash-tam: avrdude not found (Debian: apt-get install avrdude)" >&2; exit 2; }
if [ ! -e "$port" ]; then
  echo "flash-tam: serial port '$port' does not exist (is the TAM connected? ls /dev/ttyUSB* /dev/ttyACM*)" >&2
  exit 2
fi
echo "flash-tam: resetting the TAM into its bootloader and writing (${baud} baud)"
"${cmd[@]}" || { echo "flash-tam: avrdude failed; with an old bootloader try --old-bootloader (57600)" >&2; exit 1; }
echo "flash-tam: done"
