#!/usr/bin/env bash
# Tests scripts/flash-tam.sh without hardware: a stub avrdude on PATH records
# what it would have been asked to do.
#   test_flash_tam.sh <path/to/flash-tam.sh>
set -uo pipefail
script=${1:?usage: test_flash_tam.sh path/to/flash-tam.sh}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fails=$((fails + 1)); }

# one Intel HEX record: rec <type> <addr16> <hexbytes>
rec() {
  local type=$1 addr=$2 data=$3 n sum i
  n=$(( ${#data} / 2 ))
  sum=$(( n + (addr >> 8) + (addr & 0xFF) + type ))
  for ((i = 0; i < ${#data}; i += 2)); do sum=$(( sum + 16#${data:i:2} )); done
  printf ':%02X%04X%02X%s%02X\n' "$n" "$addr" "$type" "$data" $(( (256 - sum % 256) % 256 ))
}
{ rec 0 0x0000 0C9434000C944600; rec 1 0 ""; } >"$tmp/small.hex"
# last byte at 0x1FBFF: fits exactly
{ rec 4 0 0001; rec 0 0xFBF0 00112233445566778899AABBCCDDEEFF; rec 1 0 ""; } >"$tmp/edge.hex"
# one byte at 0x1FC00: the boot section
{ rec 0 0 0C94; rec 4 0 0001; rec 0 0xFC00 FF; rec 1 0 ""; } >"$tmp/over.hex"
sed 's/^:080000000C94/:080000000C95/' "$tmp/small.hex" >"$tmp/badsum.hex"
{ rec 0 0 0C94; } >"$tmp/noeof.hex"

mkdir -p "$tmp/bin"
cat >"$tmp/bin/avrdude" <<STUB
#!/bin/sh
echo "\$@" >"$tmp/avrdude.args"
exit 0
STUB
chmod +x "$tmp/bin/avrdude"
export PATH="$tmp/bin:$PATH"

run() { out=$("$script" "$@" 2>&1); rc=$?; }

run --dry-run --port /dev/ttyUSB7 "$tmp/small.hex"
if [ $rc -eq 0 ] && grep -q -- "avrdude -p atmega1284p -c arduino -P /dev/ttyUSB7 -b 115200 -D -U flash:w:$tmp/small.hex:i" <<<"$out" \
   && [ ! -e "$tmp/avrdude.args" ]; then ok "dry run prints the avrdude command and runs nothing"; else bad "dry run: rc=$rc $out"; fi

run --dry-run --old-bootloader --port /dev/ttyUSB7 "$tmp/small.hex"
if [ $rc -eq 0 ] && grep -q -- "-b 57600" <<<"$out"; then ok "--old-bootloader uses 57600"; else bad "old bootloader: $out"; fi

run --dry-run --port /dev/ttyUSB7 "$tmp/edge.hex"
if [ $rc -eq 0 ] && grep -q "0 bytes free" <<<"$out"; then ok "an image ending at 0x1FBFF fits"; else bad "edge: rc=$rc $out"; fi

run --dry-run --port /dev/ttyUSB7 "$tmp/over.hex"
if [ $rc -eq 3 ] && grep -q "boot section at 0x1FC00" <<<"$out"; then ok "an oversize image is refused"; else bad "oversize: rc=$rc $out"; fi

run --dry-run "$tmp/small.hex"
if [ $rc -eq 2 ] && grep -q "no serial port" <<<"$out"; then ok "a missing port is refused"; else bad "missing port: rc=$rc $out"; fi

run --port /dev/does-not-exist "$tmp/small.hex"
if [ $rc -eq 2 ] && grep -q "'/dev/does-not-exist' does not exist" <<<"$out" && [ ! -e "$tmp/avrdude.args" ]; then
  ok "a port that does not exist is refused before avrdude"; else bad "absent port: rc=$rc $out"; fi

run --dry-run --port /dev/ttyUSB7 "$tmp/badsum.hex"
if [ $rc -eq 3 ] && grep -q "line 1: bad checksum" <<<"$out"; then ok "a bad record checksum is refused"; else bad "checksum: rc=$rc $out"; fi

run --dry-run --port /dev/ttyUSB7 "$tmp/noeof.hex"
if [ $rc -eq 3 ] && grep -q "no end-of-file" <<<"$out"; then ok "a truncated image is refused"; else bad "noeof: rc=$rc $out"; fi

run --dry-run --port /dev/ttyUSB7 "$tmp/missing.hex"
if [ $rc -eq 3 ] && grep -q "cannot read image" <<<"$out"; then ok "a missing image is named"; else bad "missing image: rc=$rc $out"; fi

run --dry-run --baud 19200 --port /dev/ttyUSB7 "$tmp/small.hex"
if [ $rc -eq 2 ]; then ok "an unsupported baud is refused"; else bad "baud: rc=$rc $out"; fi

# a real run against the stub (an existing "port")
run --port /dev/null "$tmp/small.hex"
if [ $rc -eq 0 ] && [ "$(cat "$tmp/avrdude.args" 2>/dev/null)" = "-p atmega1284p -c arduino -P /dev/null -b 115200 -D -U flash:w:$tmp/small.hex:i" ]; then
  ok "a real run calls avrdude with the bootloader's part, protocol and baud"; else bad "real run: rc=$rc $out"; fi

echo "$fails failed"
[ $fails -eq 0 ]
