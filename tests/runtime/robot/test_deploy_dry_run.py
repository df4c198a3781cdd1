"""scripts/deploy-robots.sh --dry-run: the robot list is parsed and checked,
and the commands printed are exactly those it would run (argv shell-quoted,
one per line). Nothing is executed: the test puts failing `ssh`, `rsync`,
`cmake` and `flock` first in PATH, so a command that did run would fail the
script."""
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = sys.argv.pop(1) if len(sys.argv) > 1 and sys.argv[1].endswith(".sh") else None


class DeployDryRun(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        bindir = os.path.join(self.dir, "bin")
        os.mkdir(bindir)
        for tool in ("ssh", "rsync", "cmake", "flock"):
            path = os.path.join(bindir, tool)
            with open(path, "w") as f:
                f.write("#!/bin/sh\necho \"$0 must not run in a dry run\" >&2\nexit 99\n")
            os.chmod(path, 0o755)
        self.env = dict(os.environ, PATH=bindir + os.pathsep + os.environ["PATH"])

    def tearDown(self):
        self.tmp.cleanup()

    def robots(self, text):
        path = os.path.join(self.dir, "robots.txt")
        with open(path, "w") as f:
            f.write(text)
        return path

    def run_script(self, *args):
        return subprocess.run(["bash", SCRIPT, *args], capture_output=True, text=True, env=self.env, timeout=60)

    def test_deploy_prints_build_push_start_per_robot(self):
        robots = self.robots("# lab robots\nepuck-03\n\nadmin@10.0.0.7 12   # by address\n")
        r = self.run_script("--dry-run", "--robots", robots, "--config", "/tmp/lab.toml", "deploy")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual(lines[0], "# build")
        self.assertTrue(lines[1].startswith("flock /tmp/tsswarm-overo.lock cmake -S "), lines[1])
        self.assertTrue(lines[1].endswith(" --preset overo"), lines[1])
        self.assertTrue(lines[2].startswith("flock /tmp/tsswarm-overo.lock cmake --build "), lines[2])
        self.assertTrue(lines[2].endswith("build/overo --target tsswarm-robot"), lines[2])
        self.assertEqual(lines[3], "# push")
        push = lines[4:10]
        self.assertEqual(len(push), 6, lines)
        self.assertTrue(push[0].startswith("ssh -o BatchMode=yes -o ConnectTimeout=10 root@epuck-03 "), push[0])
        self.assertIn("mkdir\\ -p\\ /home/root/tsswarm", push[0])
        self.assertTrue(push[1].startswith("rsync -az -e "), push[1])
        self.assertTrue(push[1].endswith("build/overo/runtime/linux-board/robot/tsswarm-robot "
                                         "root@epuck-03:/home/root/tsswarm/tsswarm-robot"), push[1])
        self.assertTrue(push[2].endswith("/tmp/lab.toml root@epuck-03:/home/root/tsswarm/robot.toml"), push[2])
        self.assertIn("admin@10.0.0.7", push[3])
        self.assertEqual(lines[10], "# start")
        start = lines[11:]
        self.assertEqual(len(start), 2, lines)
        self.assertIn("nohup\\ ./tsswarm-robot\\ --config\\ robot.toml\\ \\>\\>", start[0])
        self.assertNotIn("--id", start[0])  # epuck-03: the ID comes from its host name
        self.assertIn("--config\\ robot.toml\\ --id\\ 12\\ ", start[1])
        self.assertIn("tsswarm-robot.pid", start[1])

    def test_stop_and_logs(self):
        robots = self.robots("epuck-01\nepuck-02\n")
        r = self.run_script("--dry-run", "--robots", robots, "--dir", "/opt/ts", "--log-dir", "out/l", "stop", "logs")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual(lines[0], "# stop")
        self.assertIn("kill\\ -TERM", lines[1])
        self.assertIn("kill\\ -KILL", lines[1])
        self.assertIn("/opt/ts/tsswarm-robot.pid", lines[1])
        self.assertIn("root@epuck-02", lines[2])
        self.assertEqual(lines[3], "# logs")
        self.assertEqual(lines[4], "mkdir -p out/l")
        self.assertTrue(lines[5].endswith("root@epuck-01:/opt/ts/tsswarm-robot.log out/l/epuck-01.log"), lines[5])
        self.assertEqual(len(lines), 7)

    def expect_error(self, text, *needles, args=("start",)):
        robots = self.robots(text)
        r = self.run_script("--dry-run", "--robots", robots, *args)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertEqual(r.stdout, "")
        for n in needles:
            self.assertIn(n, r.stderr)

    def test_bad_robot_lists(self):
        self.expect_error("# nothing\n\n", "names no robot")
        self.expect_error("epuck-01\nbad_host!\n", "robots.txt:2:", "'bad_host!' is not a host name")
        self.expect_error("epuck-01\nepuck-01\n", "robots.txt:2:", "listed twice (first on line 1)")
        self.expect_error("epuck-01 300\n", "robots.txt:1:", "robot ID '300' is not 0..255")
        self.expect_error("a 1\nb 1\n", "robots.txt:2:", "robot ID 1 is used twice")
        self.expect_error("epuck-01 1 extra\n", "robots.txt:1:", "expected '[USER@]HOST [ID]'")
        self.expect_error("Root@epuck\n", "'Root' is not a user name")
        r = self.run_script("--dry-run", "--robots", os.path.join(self.dir, "missing.txt"), "stop")
        self.assertEqual(r.returncode, 1)
        self.assertIn("not found", r.stderr)

    def test_bad_arguments(self):
        robots = self.robots("epuck-01\n")
        r = self.run_script("--dry-run", "--robots", robots)
        self.assertEqual(r.returncode, 1)
        self.assertIn("no action given", r.stderr)
        r = self.run_script("--dry-run", "--robots", robots, "launch")
        self.assertEqual(r.returncode, 1)
        self.assertIn("unknown argument 'launch'", r.stderr)
        r = self.run_script("--dry-run", "--robots", robots, "--dir", "relative/dir", "start")
        self.assertEqual(r.returncode, 1)
        self.assertIn("absolute path", r.stderr)
        r = self.run_script("--dry-run", "--robots", robots, "--dir", "/x; rm -rf /", "start")
        self.assertEqual(r.returncode, 1)

    def test_build_alone_needs_no_robot_list(self):
        r = self.run_script("--dry-run", "--robots", os.path.join(self.dir, "none.txt"), "build")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(r.stdout.splitlines()), 3)

    def test_real_run_reports_failed_commands(self):
        # Without --dry-run the (failing) fake ssh runs: each failure is named,
        # the other robots are still tried, the exit status is 2.
        robots = self.robots("epuck-01\nepuck-02\n")
        r = self.run_script("--robots", robots, "status")
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertEqual(r.stderr.count("FAILED: ssh"), 2, r.stderr)
        self.assertIn("2 command(s) failed", r.stderr)


if __name__ == "__main__":
    unittest.main()
