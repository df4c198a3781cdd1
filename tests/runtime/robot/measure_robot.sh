#!/usr/bin/env bash
# measure_robot.sh: runs the native tsswarm-robot for N steps in the
# end-to-end setup (firmware peer on a pty, I2C model server on a UNIX socket
# with a neighbour, camera frames from files) under a measuring wrapper, for
# docs/performance.md ("Robot runtime: control step"):
#
#   tests/runtime/robot/measure_robot.sh BUILD_DIR STEPS WRAPPER...
#   e.g.  measure_robot.sh build/host 300 /usr/bin/time -v
#         measure_robot.sh build/host 300 valgrind --tool=callgrind --callgrind-out-file=/tmp/robot.cg
#         measure_robot.sh build/host 300 valgrind --tool=massif --massif-out-file=/tmp/robot.massif
#
# Ends the peer and the server it started (by their process ids) on exit.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 BUILD_DIR STEPS WRAPPER..." >&2; exit 2; }
BUILD=$(cd "$1" && pwd)
STEPS=$2
shift 2
TMP=$(mktemp -d /tmp/tsswarm-measure.XXXXXX)
PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$TMP"
}
trap cleanup EXIT

"$BUILD/tests/runtime/link/tsswarm-pic-peer" --max-seconds 3600 >"$TMP/peer.out" 2>&1 &
PIDS+=($!)
"$BUILD/runtime/linux-board/i2c/tsswarm-i2c-model-server" --socket "$TMP/i2c.sock" --neighbour 9,90,20 \
  --ready-file "$TMP/ready" >"$TMP/server.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 100); do [ -s "$TMP/peer.out" ] && [ -f "$TMP/ready" ] && break; sleep 0.1; done
PTY=$(head -1 "$TMP/peer.out")
[ -n "$PTY" ] && [ -f "$TMP/ready" ] || { echo "measure_robot: the peers did not come up" >&2; exit 1; }

mkdir "$TMP/frames"
python3 - "$TMP/frames" <<'EOF'
import sys
w, h = 352, 288
for n, discs in enumerate([[(182, 90, (0, 235, 235)), (120, 150, (235, 235, 0))], [(182, 92, (0, 235, 235))]]):
    px = bytearray()
    for r in range(h):
        for c in range(w):
            col = (40, 42, 38)
            for (dc, dr, rgb) in discs:
                if (c - dc) ** 2 + (r - dr) ** 2 <= 9:
                    col = rgb
            px += bytes(col)
    with open(f"{sys.argv[1]}/f{n}.ppm", "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h) + px)
EOF

cat >"$TMP/robot.toml" <<EOF
[robot]
id = 5
log_every_steps = 100
[controller]
type = "mark1"
[i2c]
bus = "unix:$TMP/i2c.sock"
[link]
device = "$PTY"
timeout_ms = 40
[camera]
source = "files"
device = "$TMP/frames"
EOF
"$@" "$BUILD/runtime/linux-board/robot/tsswarm-robot" --config "$TMP/robot.toml" --steps "$STEPS"
