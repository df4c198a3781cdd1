#!/usr/bin/env bash
# deploy-robots.sh: cross-compile tsswarm-robot, copy it and its configuration
# to a list of robots over ssh/rsync, start and stop it, collect the logs
# (docs/runtime/deploy.md).
#
#   scripts/deploy-robots.sh [options] ACTION...
#
# ACTION (several run in the order given, e.g. `build push start`):
#   build    cmake -S ROOT --preset overo && cmake --build ROOT/build/overo --target tsswarm-robot
#   push     mkdir the remote folder; rsync tsswarm-robot and the config (as robot.toml)
#   start    start it in the background (nohup), pid file in the remote folder
#   stop     SIGTERM (the robot stops its wheels, LEDs and emitters), wait, then SIGKILL
#   status   is it running?
#   logs     rsync each robot's log to LOGDIR/HOST.log
#   deploy   = build push start
#
# Options:
#   --robots FILE   the robot list (default robots.txt): one robot per line,
#                   `[USER@]HOST [ID]`; `#` starts a comment. ID (0..255)
#                   is passed as --id, else the robot takes it from its host name
#   --config FILE   the configuration to install (default
#                   runtime/linux-board/robot/config/robot.toml)
#   --user USER     ssh user for hosts without USER@ (default root)
#   --dir DIR       folder on the robot (default /home/root/tsswarm)
#   --log-dir DIR   where `logs` puts the logs (default out/robot-logs)
#   --ssh-option O  passed to ssh as -o O (repeatable), e.g. ConnectTimeout=5
#   --dry-run       print every command, one per line, exactly as it would run; run nothing
#   -h, --help
#
# Exit status: 0 when every command succeeded; 1 bad arguments or robot list;
# 2 a command failed (the others still run; each failure is named).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ROBOTS_FILE=robots.txt
CONFIG=$ROOT/runtime/linux-board/robot/config/robot.toml
USER_DEFAULT=root
REMOTE_DIR=/home/root/tsswarm
LOG_DIR=out/robot-logs
DRY_RUN=0
SSH_OPTS=(-o BatchMode=yes -o ConnectTimeout=10)
ACTIONS=()
BINARY=$ROOT/build/overo/runtime/linux-board/robot/tsswarm-robot

die() {
  echo "deploy-robots: $*" >&2
  exit 1
}

usage() { sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'; }

while [ $# -gt 0 ]; do
  case "$1" in
    --robots) [ $# -ge 2 ] || die "--robots needs a file"; ROBOTS_FILE=$2; shift 2 ;;
    --config) [ $# -ge 2 ] || die "--config needs a file"; CONFIG=$2; shift 2 ;;
    --user) [ $# -ge 2 ] || die "--user needs a name"; USER_DEFAULT=$2; shift 2 ;;
    --dir) [ $# -ge 2 ] || die "--dir needs a path"; REMOTE_DIR=$2; shift 2 ;;
    --log-dir) [ $# -ge 2 ] || die "--log-dir needs a path"; LOG_DIR=$2; shift 2 ;;
    --ssh-option) [ $# -ge 2 ] || die "--ssh-option needs a value"; SSH_OPTS+=(-o "$2"); shift 2 ;;
    --dry-run) DRY_RUN=1; shift ;;
    -h|--help) usage; exit 0 ;;
    build|push|start|stop|status|logs) ACTIONS+=("$1"); shift ;;
    deploy) ACTIONS+=(build push start); shift ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
[ ${#ACTIONS[@]} -gt 0 ] || die "no action given (build, push, start, stop, status, logs, deploy; see --help)"
case "$REMOTE_DIR" in
  /*) ;;
  *) die "--dir must be an absolute path, not '$REMOTE_DIR'" ;;
esac
[[ "$REMOTE_DIR" =~ ^[A-Za-z0-9._/-]+$ ]] || die "--dir '$REMOTE_DIR' may hold only letters, digits, . _ - /"
[[ "$USER_DEFAULT" =~ ^[a-z_][a-z0-9_-]*$ ]] || die "--user '$USER_DEFAULT' is not a user name"

# ---- the robot list ----
needs_robots=0
for a in "${ACTIONS[@]}"; do [ "$a" = build ] || needs_robots=1; done
HOSTS=()
IDS=()
if [ $needs_robots = 1 ]; then
  [ -f "$ROBOTS_FILE" ] || die "robot list '$ROBOTS_FILE' not found"
  lineno=0
  declare -A seen=()
  declare -A seen_id=()
  while IFS= read -r line || [ -n "$line" ]; do
    lineno=$((lineno + 1))
    line=${line%%#*}
    read -r -a f <<<"$line" || true
    [ ${#f[@]} -eq 0 ] && continue
    [ ${#f[@]} -le 2 ] || die "$ROBOTS_FILE:$lineno: expected '[USER@]HOST [ID]', got '${line}'"
    host=${f[0]}
    if [[ "$host" == *@* ]]; then
      user=${host%%@*}
      name=${host#*@}
    else
      user=$USER_DEFAULT
      name=$host
    fi
    [[ "$user" =~ ^[a-z_][a-z0-9_-]*$ ]] || die "$ROBOTS_FILE:$lineno: '$user' is not a user name"
    [[ "$name" =~ ^[A-Za-z0-9]([A-Za-z0-9.-]*[A-Za-z0-9])?$ ]] || die "$ROBOTS_FILE:$lineno: '$name' is not a host name or address"
    [ -z "${seen[$name]:-}" ] || die "$ROBOTS_FILE:$lineno: '$name' is listed twice (first on line ${seen[$name]})"
    seen[$name]=$lineno
    id=""
    if [ ${#f[@]} -eq 2 ]; then
      id=${f[1]}
      [[ "$id" =~ ^[0-9]{1,3}$ ]] && [ "$id" -le 255 ] || die "$ROBOTS_FILE:$lineno: robot ID '$id' is not 0..255"
      id=$((10#$id))
      [ -z "${seen_id[$id]:-}" ] || die "$ROBOTS_FILE:$lineno: robot ID $id is used twice (first on line ${seen_id[$id]})"
      seen_id[$id]=$lineno
    fi
    HOSTS+=("$user@$name")
    IDS+=("$id")
  done <"$ROBOTS_FILE"
  [ ${#HOSTS[@]} -gt 0 ] || die "robot list '$ROBOTS_FILE' names no robot"
fi

# ---- running (or printing) commands ----
FAILURES=0
run() {
  if [ $DRY_RUN = 1 ]; then
    local out="" a
    for a in "$@"; do out+="$(printf '%q' "$a") "; done
    echo "${out% }"
    return 0
  fi
  if ! "$@"; then
    echo "deploy-robots: FAILED: $*" >&2
    FAILURES=$((FAILURES + 1))
    return 1
  fi
}

remote() {  # remote HOST SCRIPT
  run ssh "${SSH_OPTS[@]}" "$1" "$2"
}

pidfile=$REMOTE_DIR/tsswarm-robot.pid
logfile=$REMOTE_DIR/tsswarm-robot.log

do_build() {
  # Serialised with other builds of the shared tree (docs/runtime/deploy.md).
  run flock /tmp/tsswarm-overo.lock cmake -S "$ROOT" --preset overo || exit 2
  run flock /tmp/tsswarm-overo.lock cmake --build "$ROOT/build/overo" --target tsswarm-robot || exit 2
}

do_push() {
  [ $DRY_RUN = 1 ] || [ -f "$BINARY" ] || die "no robot binary at $BINARY (run the build action first)"
  [ $DRY_RUN = 1 ] || [ -f "$CONFIG" ] || die "configuration '$CONFIG' not found"
  local i
  for i in "${!HOSTS[@]}"; do
    remote "${HOSTS[$i]}" "mkdir -p $REMOTE_DIR" || continue
    run rsync -az -e "ssh ${SSH_OPTS[*]}" "$BINARY" "${HOSTS[$i]}:$REMOTE_DIR/tsswarm-robot" || continue
    run rsync -az -e "ssh ${SSH_OPTS[*]}" "$CONFIG" "${HOSTS[$i]}:$REMOTE_DIR/robot.toml" || true
  done
}

do_start() {
  local i idopt
  for i in "${!HOSTS[@]}"; do
    idopt=""
    [ -z "${IDS[$i]}" ] || idopt=" --id ${IDS[$i]}"
    remote "${HOSTS[$i]}" "cd $REMOTE_DIR && if [ -f $pidfile ] && kill -0 \$(cat $pidfile) 2>/dev/null; then echo 'already running'; else nohup ./tsswarm-robot --config robot.toml$idopt >>$logfile 2>&1 </dev/null & echo \$! >$pidfile; fi" || true
  done
}

do_stop() {
  local i
  for i in "${!HOSTS[@]}"; do
    # SIGTERM: the runtime stops wheels, LEDs and emitters and exits; after 5 s
    # SIGKILL (the dsPIC's watchdog then stops the wheels).
    remote "${HOSTS[$i]}" "if [ -f $pidfile ]; then p=\$(cat $pidfile); kill -TERM \$p 2>/dev/null; for t in 1 2 3 4 5 6 7 8 9 10; do kill -0 \$p 2>/dev/null || break; sleep 0.5; done; kill -0 \$p 2>/dev/null && kill -KILL \$p; rm -f $pidfile; fi" || true
  done
}

do_status() {
  local i
  for i in "${!HOSTS[@]}"; do
    remote "${HOSTS[$i]}" "if [ -f $pidfile ] && kill -0 \$(cat $pidfile) 2>/dev/null; then echo \"\$(hostname): running, pid \$(cat $pidfile)\"; else echo \"\$(hostname): not running\"; fi" || true
  done
}

do_logs() {
  local i
  run mkdir -p "$LOG_DIR" || exit 2
  for i in "${!HOSTS[@]}"; do
    run rsync -az -e "ssh ${SSH_OPTS[*]}" "${HOSTS[$i]}:$logfile" "$LOG_DIR/${HOSTS[$i]#*@}.log" || true
  done
}

for a in "${ACTIONS[@]}"; do
  [ $DRY_RUN = 1 ] && echo "# $a"
  "do_$a"
done
[ $FAILURES -eq 0 ] || { echo "deploy-robots: $FAILURES command(s) failed" >&2; exit 2; }
