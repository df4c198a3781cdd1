#!/usr/bin/env python3
"""Plots of tsswarm batch and grid results (docs/batches.md).

  plot-results.py rtd FILE.jsonl... -o rtd.png        run-time distributions
  plot-results.py success GRIDDIR -o success.png      success ratio vs swarm size
  plot-results.py members GRIDDIR -o members.png      chain members vs arena side
  plot-results.py chain FILE.jsonl... -o chain.png     RTD of chain completion and 1st sequence (Fig 4.9)
  plot-results.py branches FILE.jsonl... -o br.png     robots per branch of Mark II loops (Fig 4.10)

FILE is a results file of `tsswarm batch` or `tsswarm grid` (JSON lines, or
CSV with its .header.json sidecar); GRIDDIR is the folder a grid wrote
(one file per point). --print writes the plotted values as one JSON object
on stdout (with or without -o). Needs matplotlib (Debian: python3-matplotlib);
draws headless (Agg).

Exit codes: 0 ok, 2 bad arguments or unusable input.
"""

import argparse
import csv
import json
import math
import os
import sys

MARKS = (1, 5, 10)
# The thesis's Fig 3.17 / 3.21: 1 sequence dotted, 5 dash-dot, 10 solid.
MARK_STYLE = {1: ":", 5: "-.", 10: "-"}


class InputError(Exception):
    """Unusable input: reported as 'plot-results: error: ...', exit 2."""


def warn(msg):
    print(f"plot-results: warning: {msg}", file=sys.stderr)


# --- reading results files ---------------------------------------------------

INT_COLUMNS = {"run", "seed", "robots", "m", "sequences", "chain_members", "setting"}
FLOAT_COLUMNS = {"arena_side_m", "time_to_1_s", "time_to_5_s", "time_to_10_s", "chain_complete_s",
                 "simulated_time_s", "wall_time_s"}


def _csv_value(column, text, quoted):
    if text == "" and not quoted:
        return None
    if column in INT_COLUMNS:
        return int(text)
    if column in FLOAT_COLUMNS:
        return float(text)
    if column == "success":
        return text == "true"
    return text


def _read_csv(path):
    header = None
    sidecar = path + ".header.json"
    if os.path.exists(sidecar):
        with open(sidecar, encoding="utf-8") as f:
            header = json.load(f)
    with open(path, encoding="utf-8", newline="") as f:
        text = f.read()
    lines = text.split("\n")
    if lines and lines[-1] != "":
        warn(f"{path}: the last line is incomplete (an interrupted write); it is left out")
    lines = [line for line in lines[:-1] if line != ""]
    if not lines:
        return header, []
    columns = next(csv.reader([lines[0]]))
    if "run" not in columns:
        raise InputError(f"{path}: not a tsswarm batch CSV (no 'run' column)")
    records = []
    for number, line in enumerate(lines[1:], start=2):
        cells = next(csv.reader([line]))
        if len(cells) != len(columns):
            raise InputError(f"{path}:{number}: expected {len(columns)} columns, found {len(cells)}")
        # csv.reader drops the quotes: an empty quoted field ("") is an empty
        # string, an empty unquoted one is null.
        quoted = [cell.startswith('"') for cell in _raw_cells(line)]
        try:
            records.append({c: _csv_value(c, v, q) for c, v, q in zip(columns, cells, quoted)})
        except ValueError as e:
            raise InputError(f"{path}:{number}: {e}") from e
    return header, records


def _raw_cells(line):
    cells, cur, in_quotes = [], "", False
    for ch in line:
        if ch == '"':
            in_quotes = not in_quotes
        if ch == "," and not in_quotes:
            cells.append(cur)
            cur = ""
        else:
            cur += ch
    cells.append(cur)
    return cells


def _read_jsonl(path):
    header, records = None, []
    with open(path, encoding="utf-8") as f:
        text = f.read()
    lines = text.split("\n")
    if lines and lines[-1] != "":
        warn(f"{path}: the last line is incomplete (an interrupted write); it is left out")
    lines = lines[:-1]
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as e:
            if number == len(lines):
                warn(f"{path}:{number}: the last line is damaged; it is left out")
                break
            raise InputError(f"{path}:{number}: not a JSON record ({e.msg})") from e
        kind = obj.get("kind") if isinstance(obj, dict) else None
        if kind == "header":
            header = obj
        elif kind == "run":
            records.append(obj)
        else:
            raise InputError(f"{path}:{number}: not a tsswarm batch record (no \"kind\": \"header\" or \"run\")")
    return header, records


def read_results(path):
    """(header or None, run records with duplicates of an index dropped)."""
    if not os.path.exists(path):
        raise InputError(f"{path}: no such file")
    if os.path.isdir(path):
        raise InputError(f"{path}: is a directory, not a results file")
    header, records = _read_csv(path) if path.endswith(".csv") else _read_jsonl(path)
    seen, unique = set(), []
    for r in records:
        if r.get("run") in seen:
            continue
        seen.add(r.get("run"))
        unique.append(r)
    return header, unique


def read_run_records(path):
    header, records = read_results(path)
    if not records:
        raise InputError(f"{path}: no run records (an empty or unfinished batch)")
    return header, records


def grid_files(griddir):
    if not os.path.exists(griddir):
        raise InputError(f"{griddir}: no such folder")
    if not os.path.isdir(griddir):
        raise InputError(f"{griddir}: not a folder (give the folder a grid wrote, e.g. out/mark1-3-robustness)")
    files = sorted(os.path.join(griddir, n) for n in os.listdir(griddir)
                   if n.endswith(".jsonl") or (n.endswith(".csv")))
    if not files:
        raise InputError(f"{griddir}: no results files (*.jsonl, *.csv)")
    return files


# --- the numbers -------------------------------------------------------------

def finite_times(records, n):
    """Times to n sequences of the runs that reached them."""
    out = []
    for r in records:
        t = r.get(f"time_to_{n}_s")
        if isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t):
            out.append(float(t))
    return out


def rtd_points(times, k):
    """The empirical run-time distribution RTD(t) = #{runs with time <= t} / k
    over all k runs (unreached ones never count): its steps, as (t, RTD(t))
    for each distinct time, ascending."""
    if k <= 0:
        raise ValueError("k must be positive")
    ts = sorted(times)
    if len(ts) > k:
        raise ValueError("more times than runs")
    points = []
    for i, t in enumerate(ts):
        if i + 1 < len(ts) and ts[i + 1] == t:
            continue  # ties: one step of their combined height
        points.append((t, (i + 1) / k))
    return points


def rtd_value(times, k, t):
    """RTD(t) at one time t."""
    return sum(1 for x in times if x <= t) / k


def point_of(path, header, records):
    """What a grid point's file says about itself."""
    setting = header.get("setting") if header else None
    if setting is None:
        setting = records[0].get("setting")
    robots = records[0].get("robots")
    side = records[0].get("arena_side_m")
    name = (header or {}).get("point") or records[0].get("point") or os.path.splitext(os.path.basename(path))[0]
    return {"file": path, "grid": (header or {}).get("name"), "point": name, "setting": setting,
            "robots": robots, "arena_side_m": side,
            "runs": len(records), "successes": sum(1 for r in records if r.get("success") is True)}


def label_of(path, header):
    if header:
        name = header.get("name", "")
        point = header.get("point")
        return f"{name} {point}" if point else name or os.path.basename(path)
    return os.path.splitext(os.path.basename(path))[0]


def cap_of(header):
    try:
        return float(header["config"]["duration_s"])
    except (KeyError, TypeError, ValueError):
        return None


# --- plotting ----------------------------------------------------------------

def pyplot():
    """matplotlib.pyplot with the Agg backend. Where this interpreter lacks
    matplotlib but Debian's python3 has it (a pyenv python first in PATH),
    the script runs again under Debian's."""
    try:
        import matplotlib
    except ImportError:
        alt = "/usr/bin/python3"
        if (os.path.exists(alt) and os.path.realpath(sys.executable) != os.path.realpath(alt)
                and not os.environ.get("TSSWARM_PLOT_REEXEC")):
            os.environ["TSSWARM_PLOT_REEXEC"] = "1"
            sys.stdout.flush()
            os.execv(alt, [alt, os.path.abspath(__file__)] + sys.argv[1:])
        raise InputError("matplotlib is not installed: apt-get install python3-matplotlib "
                         "(scripts/install-deps.sh --host)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, out):
    d = os.path.dirname(out)
    if d:
        os.makedirs(d, exist_ok=True)
    fig.savefig(out, dpi=120, bbox_inches="tight")


def cmd_rtd(args):
    plt = pyplot() if args.output else None
    sets = []
    for path in args.files:
        header, records = read_run_records(path)
        k = len(records)
        entry = {"file": path, "label": label_of(path, header), "k": k, "cap_s": cap_of(header), "rtd": {}}
        for n in MARKS:
            entry["rtd"][str(n)] = [[t, v] for t, v in rtd_points(finite_times(records, n), k)]
        entry["success_ratio"] = sum(1 for r in records if r.get("success") is True) / k
        sets.append(entry)
    if plt:
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        tmax = 0.0
        for e in sets:
            tmax = max([tmax, e["cap_s"] or 0.0] + [p[0] for n in MARKS for p in e["rtd"][str(n)]])
        tmax = tmax or 1.0
        for i, e in enumerate(sets):
            colour = colours[i % len(colours)]
            for n in MARKS:
                pts = e["rtd"][str(n)]
                xs = [0.0] + [p[0] for p in pts] + [tmax]
                ys = [0.0] + [p[1] for p in pts] + [pts[-1][1] if pts else 0.0]
                label = f"{n} sequence{'s' if n > 1 else ''}"
                if len(sets) > 1:
                    label = f"{e['label']}: {label}"
                ax.step(xs, ys, where="post", linestyle=MARK_STYLE[n], color=colour, label=label)
        ax.set_xlim(0, tmax)
        ax.set_ylim(0, 1.02)
        if args.logx:
            ax.set_xscale("symlog", linthresh=max(tmax / 1000.0, 1.0))
        ax.set_xlabel("run time t [s]")
        ax.set_ylabel("RTD(t)  (fraction of all runs)")
        ks = ", ".join(str(e["k"]) for e in sets)
        ax.set_title(args.title or (sets[0]["label"] if len(sets) == 1 else "run-time distributions") + f"  (k = {ks})")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right", fontsize="small")
        save(fig, args.output)
    if args.print:
        print(json.dumps({"rtd": sets}))
    return 0


def finite_field(records, key):
    """The finite numeric values of `key` over the records."""
    out = []
    for r in records:
        t = r.get(key)
        if isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t):
            out.append(float(t))
    return out


def cmd_chain(args):
    """Fig 4.9: per results file, the RTD of the chain's completion (Mark II:
    the loop closed) dashed and of the first correct sequence dotted."""
    plt = pyplot() if args.output else None
    sets = []
    for path in args.files:
        header, records = read_run_records(path)
        k = len(records)
        sets.append({"file": path, "label": label_of(path, header), "k": k, "cap_s": cap_of(header),
                     "chain": [[t, v] for t, v in rtd_points(finite_field(records, "chain_complete_s"), k)],
                     "first": [[t, v] for t, v in rtd_points(finite_times(records, 1), k)]})
    if plt:
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        # a margin after the last event, so that its step is visible
        tmax = 1.25 * max([1.0] + [p[0] for e in sets for key in ("chain", "first") for p in e[key]])
        for i, e in enumerate(sets):
            colour = colours[i % len(colours)]
            for key, style, what in (("chain", "--", "chain complete"), ("first", ":", "1st sequence")):
                pts = e[key]
                xs = [0.0] + [p[0] for p in pts] + [tmax]
                ys = [0.0] + [p[1] for p in pts] + [pts[-1][1] if pts else 0.0]
                ax.step(xs, ys, where="post", linestyle=style, color=colour, label=f"{e['label']}: {what}")
        ax.set_xlim(0, tmax)
        ax.set_ylim(0, 1.02)
        if args.logx:
            ax.set_xscale("symlog", linthresh=max(tmax / 1000.0, 1.0))
        ax.set_xlabel("run time t [s]")
        ax.set_ylabel("RTD(t)  (fraction of all runs)")
        ks = ", ".join(str(e["k"]) for e in sets)
        ax.set_title(args.title or f"chain completion and first sequence  (k = {ks})")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right", fontsize="small")
        save(fig, args.output)
    if args.print:
        print(json.dumps({"chain": sets}))
    return 0


def cmd_branches(args):
    """Fig 4.10: per results file, the distribution of the number of robots in
    each branch of the closed loop (Mark II records' branch_sizes: the links
    of each branch when the loop closed), as box plots."""
    plt = pyplot() if args.output else None
    sets = []
    for path in args.files:
        header, records = read_run_records(path)
        sizes = []
        runs = 0
        for r in records:
            b = r.get("branch_sizes")
            if isinstance(b, list) and b and r.get("chain_complete_s") is not None:
                runs += 1
                sizes.extend(int(x) for x in b if isinstance(x, int))
        if not sizes:
            raise InputError(f"{path}: no run with branch sizes (Mark II records whose loop closed)")
        ss = sorted(sizes)
        sets.append({"file": path, "label": label_of(path, header), "runs": runs, "branches": len(ss),
                     "sizes": ss, "median": ss[len(ss) // 2] if len(ss) % 2 else (ss[len(ss) // 2 - 1] + ss[len(ss) // 2]) / 2})
    if plt:
        fig, ax = plt.subplots(figsize=(5.0, 4.2))
        ax.boxplot([e["sizes"] for e in sets], labels=[e["label"] for e in sets])
        ax.set_ylabel("links per branch")
        ax.set_title(args.title or "robots per branch of the closed loop")
        ax.grid(True, axis="y", alpha=0.3)
        save(fig, args.output)
    if args.print:
        print(json.dumps({"branches": sets}))
    return 0


def grid_points(griddir):
    points = []
    for path in grid_files(griddir):
        header, records = read_results(path)
        if not records:
            warn(f"{path}: no run records; left out")
            continue
        p = point_of(path, header, records)
        p["members"] = [r["chain_members"] for r in records if isinstance(r.get("chain_members"), int)]
        points.append(p)
    if not points:
        raise InputError(f"{griddir}: no run records in any results file")
    return points


def grid_name(griddir, points):
    """The experiment's name from the headers, else the folder's."""
    names = {p["grid"] for p in points if p["grid"]}
    return names.pop() if len(names) == 1 else os.path.basename(os.path.normpath(griddir))


def group_by_setting(points):
    groups = {}
    for p in points:
        key = p["setting"] if p["setting"] is not None else f"side {p['arena_side_m']:.2f} m"
        groups.setdefault(key, []).append(p)
    return sorted(groups.items(), key=lambda kv: (isinstance(kv[0], str), kv[0]))


def setting_label(key, pts):
    side = pts[0]["arena_side_m"]
    if isinstance(key, str):
        return key
    return f"setting {key} (side {side:.2f} m)" if side is not None else f"setting {key}"


def cmd_success(args):
    plt = pyplot() if args.output else None
    points = grid_points(args.griddir)
    lines = []
    for key, pts in group_by_setting(points):
        pts = sorted(pts, key=lambda p: p["robots"])
        lines.append({"setting": key, "label": setting_label(key, pts),
                      "points": [[p["robots"], p["successes"] / p["runs"], p["runs"]] for p in pts]})
    if plt:
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for line in lines:
            ax.plot([p[0] for p in line["points"]], [p[1] for p in line["points"]], marker="o", label=line["label"])
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("robots in the swarm")
        ax.set_ylabel("success ratio $S_{TC}$")
        ax.set_title(args.title or f"success ratio: {grid_name(args.griddir, points)}")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small")
        save(fig, args.output)
    if args.print:
        print(json.dumps({"success": lines}))
    return 0


def cmd_members(args):
    plt = pyplot() if args.output else None
    points = grid_points(args.griddir)
    boxes = []
    for key, pts in group_by_setting(points):
        members = sorted(m for p in pts for m in p["members"])
        if not members:
            warn(f"{setting_label(key, pts)}: no run reports chain_members; left out")
            continue
        sides = sorted({p["arena_side_m"] for p in pts})
        if len(sides) > 1:
            warn(f"{setting_label(key, pts)}: points with different arena sides {sides}; placed at the first")
        boxes.append({"setting": key, "label": setting_label(key, pts), "arena_side_m": sides[0],
                      "members": members, "runs": sum(p["runs"] for p in pts)})
    if not boxes:
        raise InputError(f"{args.griddir}: no run reports chain_members (not task-sequencing runs?)")
    if plt:
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        positions = [b["arena_side_m"] for b in boxes]
        gaps = [b - a for a, b in zip(positions, positions[1:]) if b > a]
        width = 0.4 * min(gaps) if gaps else 0.2
        ax.boxplot([b["members"] for b in boxes], positions=positions, widths=width, manage_ticks=False)
        ax.set_xticks(positions)
        ax.set_xticklabels([f"{b['arena_side_m']:.2f}" + (f"\n(s{b['setting']})" if isinstance(b["setting"], int)
                                                          else "") for b in boxes])
        ax.set_xlim(min(positions) - width * 1.5, max(positions) + width * 1.5)
        ax.set_xlabel("arena side [m]")
        ax.set_ylabel("chain members")
        ax.set_title(args.title or f"chain members: {grid_name(args.griddir, points)}")
        ax.grid(True, axis="y", alpha=0.3)
        save(fig, args.output)
    if args.print:
        print(json.dumps({"members": boxes}))
    return 0


def parser():
    p = argparse.ArgumentParser(prog="plot-results.py", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    def common(s):
        s.add_argument("-o", "--output", help="PNG to write")
        s.add_argument("--print", action="store_true", help="print the plotted values as JSON on stdout")
        s.add_argument("--title", help="plot title")

    r = sub.add_parser("rtd", help="run-time distributions for 1, 5 and 10 sequences (Fig 3.17 / 3.21)")
    r.add_argument("files", nargs="+", metavar="FILE", help="results files (.jsonl or .csv)")
    r.add_argument("--logx", action="store_true", help="logarithmic time axis (long caps)")
    common(r)
    r.set_defaults(func=cmd_rtd)
    s = sub.add_parser("success", help="success ratio against swarm size, one line per setting (Fig 3.19 F-J)")
    s.add_argument("griddir", metavar="GRIDDIR")
    common(s)
    s.set_defaults(func=cmd_success)
    m = sub.add_parser("members", help="chain members against arena side, a box per setting (Fig 3.20)")
    m.add_argument("griddir", metavar="GRIDDIR")
    common(m)
    m.set_defaults(func=cmd_members)
    c = sub.add_parser("chain", help="RTD of chain completion and of the first sequence, per file (Fig 4.9)")
    c.add_argument("files", nargs="+", metavar="FILE", help="results files (.jsonl)")
    c.add_argument("--logx", action="store_true", help="logarithmic time axis (long caps)")
    common(c)
    c.set_defaults(func=cmd_chain)
    b = sub.add_parser("branches", help="robots per branch of the Mark II loops, a box per file (Fig 4.10)")
    b.add_argument("files", nargs="+", metavar="FILE", help="results files (.jsonl, Mark II)")
    common(b)
    b.set_defaults(func=cmd_branches)
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    if not args.output and not args.print:
        print("plot-results: error: give -o FILE.png and/or --print", file=sys.stderr)
        return 2
    if args.output and not args.output.lower().endswith(".png"):
        print(f"plot-results: error: {args.output}: the output must be a .png file", file=sys.stderr)
        return 2
    try:
        return args.func(args)
    except InputError as e:
        print(f"plot-results: error: {e}", file=sys.stderr)
        return 2
    except (OSError, json.JSONDecodeError) as e:
        print(f"plot-results: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
