#!/usr/bin/env python3
"""scripts/plot-results.py on small synthetic batch and grid files: each
subcommand writes a PNG, the printed RTD / success / members values match
hand-computed ones, bad input is a clear error (exit 2).

  test_plot_results.py PATH/TO/plot-results.py
"""

import importlib.util
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout

SCRIPT = None
plot = None
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def header(name="synth", point=None, setting=None, duration=1000.0):
    return {"kind": "header", "format": "tsswarm-batch", "format_version": 1, "name": name, "batch_seed": 1,
            "point": point, "setting": setting, "config": {"duration_s": duration, "swarm": {"robots": 20}}}


def run(i, t1=None, t5=None, t10=None, success=False, robots=20, side=0.9, members=None, setting=None, point=None):
    return {"kind": "run", "run": i, "seed": 100 + i, "robots": robots, "arena_side_m": side, "m": 3,
            "success": success, "sequences": None, "time_to_1_s": t1, "time_to_5_s": t5, "time_to_10_s": t10,
            "chain_complete_s": None, "chain_members": members,
            "failure_cause": None if success else "no chain", "simulated_time_s": 1000.0, "wall_time_s": 0.5,
            "variant": "mark1", "state_hash": "0x0", "point": point, "setting": setting}


# Five runs: times to 1 sequence 100, 200, 200, 300 and one unreached; to 5
# sequences 400 and 500; to 10 sequences 900 only.
FIVE = [run(0, 100, 400, 900, True), run(1, 300), run(2, 200, 500), run(3), run(4, 200)]
EXPECTED_RTD = {"1": [[100.0, 0.2], [200.0, 0.6], [300.0, 0.8]],
                "5": [[400.0, 0.2], [500.0, 0.4]],
                "10": [[900.0, 0.2]]}


def write_jsonl(path, records, head=None, tail=""):
    with open(path, "w", encoding="utf-8") as f:
        if head is not None:
            f.write(json.dumps(head) + "\n")
        for r in records:
            f.write(json.dumps(r) + "\n")
        f.write(tail)


COLUMNS = ["run", "seed", "robots", "arena_side_m", "m", "success", "sequences", "time_to_1_s", "time_to_5_s",
           "time_to_10_s", "chain_complete_s", "chain_members", "failure_cause", "simulated_time_s", "wall_time_s",
           "variant", "state_hash", "point", "setting"]


def write_csv(path, records, head):
    def cell(v):
        if v is None:
            return ""
        if isinstance(v, bool):
            return "true" if v else "false"
        return str(v)
    with open(path, "w", encoding="utf-8") as f:
        f.write(",".join(COLUMNS) + "\n")
        for r in records:
            f.write(",".join(cell(r[c]) for c in COLUMNS) + "\n")
    with open(path + ".header.json", "w", encoding="utf-8") as f:
        f.write(json.dumps(head) + "\n")


def call(*argv):
    """Runs main() in this process: (exit code, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = plot.main(list(argv))
        except SystemExit as e:  # argparse
            code = e.code
    return code, out.getvalue(), err.getvalue()


def is_png(path):
    with open(path, "rb") as f:
        data = f.read()
    return data.startswith(PNG_MAGIC) and len(data) > 1000


class PlotResults(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="tsswarm-plot-")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    # --- the RTD helper ---------------------------------------------------
    def test_rtd_points_hand_computed(self):
        self.assertEqual(plot.rtd_points([300.0, 100.0, 200.0, 200.0], 5), [(100.0, 0.2), (200.0, 0.6), (300.0, 0.8)])
        self.assertEqual(plot.rtd_points([], 3), [])
        self.assertEqual(plot.rtd_points([7.0], 1), [(7.0, 1.0)])
        self.assertAlmostEqual(plot.rtd_value([100.0, 200.0, 200.0, 300.0], 5, 250.0), 0.6)
        self.assertAlmostEqual(plot.rtd_value([100.0, 200.0, 200.0, 300.0], 5, 99.0), 0.0)
        with self.assertRaises(ValueError):
            plot.rtd_points([1.0, 2.0], 1)

    # --- Mark II: chain (Fig 4.9) and branches (Fig 4.10) ----------------
    def mark2_runs(self):
        runs = [run(0, 500, success=True), run(1, 900), run(2), run(3)]
        for r, chain, sizes in zip(runs, (100.0, 300.0, 200.0, None), ([4, 5, 6], [3, 3, 8], [5, 5, 5], None)):
            r["variant"] = "mark2"
            r["chain_complete_s"] = chain
            r["branch_sizes"] = sizes
        return runs

    def test_mark2_chain_rtd_print_and_png(self):
        f = self.path("m2.jsonl")
        write_jsonl(f, self.mark2_runs(), header("m2"))
        png = self.path("chain.png")
        code, out, err = call("chain", f, "-o", png, "--print")
        self.assertEqual(code, 0, err)
        self.assertTrue(is_png(png))
        got = json.loads(out)["chain"][0]
        self.assertEqual(got["k"], 4)
        self.assertEqual(got["chain"], [[100.0, 0.25], [200.0, 0.5], [300.0, 0.75]])
        self.assertEqual(got["first"], [[500.0, 0.25], [900.0, 0.5]])

    def test_mark2_branches_print_and_png(self):
        f = self.path("m2.jsonl")
        write_jsonl(f, self.mark2_runs(), header("m2"))
        png = self.path("branches.png")
        code, out, err = call("branches", f, "-o", png, "--print")
        self.assertEqual(code, 0, err)
        self.assertTrue(is_png(png))
        got = json.loads(out)["branches"][0]
        self.assertEqual(got["runs"], 3)  # the run whose loop never closed has no sizes
        self.assertEqual(got["sizes"], [3, 3, 4, 5, 5, 5, 5, 6, 8])
        self.assertEqual(got["median"], 5)
        # Mark I records have no branch sizes: a clear error.
        g = self.path("m1.jsonl")
        write_jsonl(g, FIVE, header())
        code, out, err = call("branches", g, "--print")
        self.assertEqual(code, 2)
        self.assertIn("no run with branch sizes", err)

    # --- rtd --------------------------------------------------------------
    def test_rtd_print_and_png(self):
        f = self.path("b.jsonl")
        write_jsonl(f, FIVE, header())
        png = self.path("plots", "rtd.png")
        code, out, err = call("rtd", f, "-o", png, "--print")
        self.assertEqual(code, 0, err)
        self.assertTrue(is_png(png))
        got = json.loads(out)["rtd"]
        self.assertEqual(len(got), 1)
        self.assertEqual(got[0]["k"], 5)
        self.assertEqual(got[0]["cap_s"], 1000.0)
        self.assertAlmostEqual(got[0]["success_ratio"], 0.2)
        for n, pts in EXPECTED_RTD.items():
            self.assertEqual(len(got[0]["rtd"][n]), len(pts), n)
            for (t, v), (et, ev) in zip(got[0]["rtd"][n], pts):
                self.assertEqual(t, et)
                self.assertAlmostEqual(v, ev)

    def test_rtd_reads_csv_like_jsonl(self):
        write_jsonl(self.path("b.jsonl"), FIVE, header())
        write_csv(self.path("b.csv"), FIVE, header())
        a = json.loads(call("rtd", self.path("b.jsonl"), "--print")[1])["rtd"][0]["rtd"]
        code, out, err = call("rtd", self.path("b.csv"), "--print")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["rtd"][0]["rtd"], a)

    def test_rtd_several_files_and_interrupted_tail(self):
        write_jsonl(self.path("a.jsonl"), FIVE, header("a"))
        # Two runs and a truncated third line: left out with a warning; a
        # duplicated run index counts once.
        write_jsonl(self.path("b.jsonl"), [run(0, 50), run(1, 60), run(1, 70)], header("b"), tail='{"kind": "run", "ru')
        png = self.path("two.png")
        code, out, err = call("rtd", self.path("a.jsonl"), self.path("b.jsonl"), "-o", png, "--print", "--logx")
        self.assertEqual(code, 0, err)
        self.assertIn("incomplete", err)
        got = json.loads(out)["rtd"]
        self.assertEqual([g["k"] for g in got], [5, 2])
        self.assertEqual(got[1]["rtd"]["1"], [[50.0, 0.5], [60.0, 1.0]])
        self.assertTrue(is_png(png))

    def test_rtd_errors(self):
        code, _, err = call("rtd", self.path("missing.jsonl"), "-o", self.path("x.png"))
        self.assertEqual(code, 2)
        self.assertIn("missing.jsonl: no such file", err)
        write_jsonl(self.path("empty.jsonl"), [])
        code, _, err = call("rtd", self.path("empty.jsonl"), "-o", self.path("x.png"))
        self.assertEqual(code, 2)
        self.assertIn("no run records", err)
        write_jsonl(self.path("head.jsonl"), [], header())
        self.assertEqual(call("rtd", self.path("head.jsonl"), "--print")[0], 2)
        with open(self.path("junk.jsonl"), "w") as f:
            f.write("not json\n{}\n")
        code, _, err = call("rtd", self.path("junk.jsonl"), "--print")
        self.assertEqual(code, 2)
        self.assertIn("junk.jsonl:1", err)
        write_jsonl(self.path("b.jsonl"), FIVE, header())
        self.assertEqual(call("rtd", self.path("b.jsonl"))[0], 2)  # neither -o nor --print
        self.assertEqual(call("rtd", self.path("b.jsonl"), "-o", self.path("x.jpg"))[0], 2)
        self.assertFalse(os.path.exists(self.path("x.png")))

    # --- grids ------------------------------------------------------------
    def make_grid(self):
        """Two settings x two swarm sizes, 4 runs each, with known successes
        and chain members."""
        g = self.path("grid")
        os.makedirs(g)
        spec = {  # name: (setting, side, robots, successes, members)
            "s0-n16": (0, 0.9, 16, 1, [7, 8, 8, None]),
            "s0-n20": (0, 0.9, 20, 3, [8, 9, 9, 10]),
            "s1-n23": (1, 1.27, 23, 0, [None, None, 11, 12]),
            "s1-n28": (1, 1.27, 28, 4, [12, 12, 13, 14]),
        }
        for name, (setting, side, robots, succ, members) in spec.items():
            recs = [run(i, 100.0 + i, success=i < succ, robots=robots, side=side, members=members[i],
                        setting=setting, point=name) for i in range(4)]
            write_jsonl(os.path.join(g, name + ".jsonl"), recs, header("mark1-3", name, setting))
        return g

    def test_success(self):
        g = self.make_grid()
        png = self.path("success.png")
        code, out, err = call("success", g, "-o", png, "--print")
        self.assertEqual(code, 0, err)
        self.assertTrue(is_png(png))
        lines = json.loads(out)["success"]
        self.assertEqual([line["setting"] for line in lines], [0, 1])
        self.assertEqual(lines[0]["points"], [[16, 0.25, 4], [20, 0.75, 4]])
        self.assertEqual(lines[1]["points"], [[23, 0.0, 4], [28, 1.0, 4]])

    def test_members(self):
        g = self.make_grid()
        png = self.path("members.png")
        code, out, err = call("members", g, "-o", png, "--print")
        self.assertEqual(code, 0, err)
        self.assertTrue(is_png(png))
        boxes = json.loads(out)["members"]
        self.assertEqual([b["arena_side_m"] for b in boxes], [0.9, 1.27])
        self.assertEqual(boxes[0]["members"], [7, 8, 8, 8, 9, 9, 10])
        self.assertEqual(boxes[1]["members"], [11, 12, 12, 12, 13, 14])

    def test_grid_errors(self):
        code, _, err = call("success", self.path("nowhere"), "-o", self.path("x.png"))
        self.assertEqual(code, 2)
        self.assertIn("no such folder", err)
        os.makedirs(self.path("emptygrid"))
        code, _, err = call("members", self.path("emptygrid"), "-o", self.path("x.png"))
        self.assertEqual(code, 2)
        self.assertIn("no results files", err)
        # Random-walk style records: no chain members anywhere.
        os.makedirs(self.path("rw"))
        write_jsonl(self.path("rw", "p.jsonl"), [run(0), run(1)], header())
        code, _, err = call("members", self.path("rw"), "-o", self.path("x.png"))
        self.assertEqual(code, 2)
        self.assertIn("chain_members", err)
        # ... but their success ratio (0) plots.
        code, out, err = call("success", self.path("rw"), "--print")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["success"][0]["points"], [[20, 0.0, 2]])

    # --- the script as a program -------------------------------------------
    def test_command_line(self):
        write_jsonl(self.path("b.jsonl"), FIVE, header())
        png = self.path("cli.png")
        p = subprocess.run([sys.executable, SCRIPT, "rtd", self.path("b.jsonl"), "-o", png, "--print"],
                           capture_output=True, text=True, timeout=120, check=False)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(is_png(png))
        self.assertEqual(json.loads(p.stdout)["rtd"][0]["rtd"]["10"], EXPECTED_RTD["10"])
        p = subprocess.run([sys.executable, SCRIPT, "rtd", self.path("none.jsonl"), "-o", png],
                           capture_output=True, text=True, timeout=120, check=False)
        self.assertEqual(p.returncode, 2)
        self.assertTrue(p.stderr.startswith("plot-results: error: "), p.stderr)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    SCRIPT = os.path.abspath(sys.argv.pop(1))
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        sys.exit(f"matplotlib is missing for {sys.executable}: apt-get install python3-matplotlib "
                 "(scripts/install-deps.sh --host)")
    # Never let the script re-run itself under another python inside this process.
    os.environ["TSSWARM_PLOT_REEXEC"] = "1"
    spec = importlib.util.spec_from_file_location("plot_results", SCRIPT)
    plot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plot)
    unittest.main(verbosity=2)
