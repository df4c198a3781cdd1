"""End to end: the tsswarm-robot executable, as a separate process (under
qemu-arm in the overo build), with its devices pointed at emulated ones:
  - the dsPIC: tsswarm-pic-peer, the real firmware/pic logic behind a pty;
  - the I2C bus: tsswarm-i2c-model-server, the RAB board model (real
    firmware/rab logic) with a neighbour sending, the ground sensor and the
    RGB LEDs, on a UNIX socket ("unix:PATH");
  - the camera: a folder of PPM frames (the file frame source).
It runs the TS-Swarm Mark I controller for a number of steps, gets SIGTERM,
and must exit cleanly; the peers then report what the robot left behind:
wheels 0 and the session stopped (the firmware's side), LEDs dark and no
frame on the air (the I2C side).

Usage: test_end_to_end.py --robot EXE --peer EXE --server EXE [--emulator CMD]
Every wait is bounded; nothing is asserted about wall-clock durations."""
import argparse
import os
import re
import select
import shlex
import signal
import subprocess
import sys
import tempfile
import time
import unittest

ARGS = None
STEPS_BEFORE_SIGTERM = 20  # control steps the robot must have run (status every 10)


def emulated(exe):
    return (shlex.split(ARGS.emulator) if ARGS.emulator else []) + [exe]


def read_line(proc, timeout_s):
    """One line of proc's stdout within timeout_s (None on timeout or EOF)."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        r, _, _ = select.select([proc.stdout], [], [], max(0.0, end - time.monotonic()))
        if r:
            line = proc.stdout.readline()
            return line.rstrip("\n") if line else None
    return None


def write_ppm(path, width, height, discs):
    """A dim floor with coloured discs (col, row, radius, (r, g, b))."""
    px = bytearray()
    for row in range(height):
        for col in range(width):
            c = (40, 42, 38)
            for (dc, dr, rad, rgb) in discs:
                if (col - dc) ** 2 + (row - dr) ** 2 <= rad * rad:
                    c = rgb
            px += bytes(c)
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (width, height))
        f.write(px)


class RobotEndToEnd(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="tsswarm-e2e-")
        self.dir = self.tmp.name
        self.procs = []

    def tearDown(self):
        for p in self.procs:
            if p.poll() is None:
                p.kill()
                p.wait(timeout=10)
        self.tmp.cleanup()

    def spawn(self, argv, **kw):
        p = subprocess.Popen(argv, text=True, **kw)
        self.procs.append(p)
        return p

    def run_robot(self, controller):
        """Runs the robot with `controller` until SIGTERM; returns (log, peer's
        final fields, the server's stopped line) after the common checks."""
        # The dsPIC: firmware logic behind a pty; the first line is its path.
        peer = self.spawn(emulated(ARGS.peer) + ["--max-seconds", "300"], stdin=subprocess.DEVNULL,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        pty = read_line(peer, 60)
        self.assertIsNotNone(pty, "tsswarm-pic-peer printed no pty path")
        self.assertTrue(pty.startswith("/dev/"), pty)

        # The I2C devices, with a neighbour (ID 9) 20 cm to the left.
        sock = os.path.join(self.dir, "i2c.sock")
        ready = os.path.join(self.dir, "i2c.ready")
        server = self.spawn(emulated(ARGS.server) + ["--socket", sock, "--neighbour", "9,90,20",
                                                      "--ready-file", ready],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        end = time.monotonic() + 60
        while not os.path.exists(ready) and time.monotonic() < end and server.poll() is None:
            time.sleep(0.05)
        self.assertTrue(os.path.exists(ready), "the I2C model server never became ready")

        # The camera: frames with a cyan and a yellow LED.
        frames = os.path.join(self.dir, "frames")
        os.mkdir(frames)
        write_ppm(os.path.join(frames, "f0.ppm"), 352, 288, [(182, 90, 3, (0, 235, 235)), (120, 150, 3, (235, 235, 0))])
        write_ppm(os.path.join(frames, "f1.ppm"), 352, 288, [(182, 92, 3, (0, 235, 235))])

        cfg = os.path.join(self.dir, "robot.toml")
        with open(cfg, "w") as f:
            f.write(f"""[robot]
id = 5
seed = 7
log_every_steps = 10
[controller]
type = "{controller}"
tasks = 3
[i2c]
bus = "unix:{sock}"
[link]
device = "{pty}"
timeout_ms = 40
[camera]
source = "files"
device = "{frames}"
""")
        log_path = os.path.join(self.dir, "robot.log")
        with open(log_path, "w") as log:
            robot = self.spawn(emulated(ARGS.robot) + ["--config", cfg], stdout=log, stderr=subprocess.STDOUT)

        def log_text():
            with open(log_path) as f:
                return f.read()

        # Let it run STEPS_BEFORE_SIGTERM steps (its own status lines count them).
        end = time.monotonic() + 120
        while time.monotonic() < end and robot.poll() is None:
            if log_text().count("status:") >= STEPS_BEFORE_SIGTERM // 10:
                break
            time.sleep(0.1)
        text = log_text()
        self.assertIsNone(robot.poll(), "tsswarm-robot exited early:\n" + text)
        self.assertGreaterEqual(text.count("status:"), STEPS_BEFORE_SIGTERM // 10, text)

        robot.send_signal(signal.SIGTERM)
        rc = robot.wait(timeout=60)
        text = log_text()
        self.assertEqual(rc, 0, text)
        self.assertIn("stopped (signal 15)", text)
        self.assertIn("dsPIC link up on serial " + pty, text)
        self.assertNotIn("[error]", text)
        self.assertNotIn("dspic_link degraded", text)

        status = [l for l in text.splitlines() if "status:" in l]
        # The robot moved, and heard the neighbour.
        self.assertTrue(any(not re.search(r"wheels 0\.00 0\.00", l) for l in status), "\n".join(status))
        last = status[-1]
        self.assertRegex(last, r"dspic_link ok .*rab ok \(packets [1-9]")
        self.assertRegex(last, r"camera ok \(frames [1-9]")
        self.assertRegex(last, r"ground ok")
        steps = int(re.search(r"after (\d+) steps", text).group(1))
        self.assertGreaterEqual(steps, STEPS_BEFORE_SIGTERM)

        # The firmware's view: the last applied wheel command is 0, the session
        # was stopped (STOP: LEDs off), no watchdog fault (the robot said goodbye).
        peer.send_signal(signal.SIGTERM)
        final = None
        end = time.monotonic() + 30
        while time.monotonic() < end:
            line = read_line(peer, max(0.1, end - time.monotonic()))
            if line is None:
                break
            if line.startswith("final "):
                final = line
                break
        self.assertIsNotNone(final, "tsswarm-pic-peer printed no final line")
        fields = dict(kv.split("=", 1) for kv in final.split()[1:])
        self.assertEqual(fields["left_sps"], "0", final)
        self.assertEqual(fields["right_sps"], "0", final)
        self.assertEqual(fields["started"], "0", final)
        self.assertEqual(fields["ring"], "0x00", final)
        self.assertEqual(fields["watchdog_fault"], "0", final)
        self.assertGreaterEqual(int(fields["actuators"]), STEPS_BEFORE_SIGTERM // 2, final)
        peer.wait(timeout=30)

        # The I2C side: LEDs dark, no frame on the air, frames were sent. The
        # board may still be finishing the one frame requested before the stop
        # (<= 7.8 ms of air time); its model's air runs at about real time, so
        # one second of grace is ample.
        time.sleep(1.0)
        server.send_signal(signal.SIGTERM)
        out, err = server.communicate(timeout=30)
        stopped = [l for l in out.splitlines() if "stopped;" in l]
        self.assertEqual(len(stopped), 1, out + err)
        self.assertIn("LED0 rgb 0,0,0", stopped[0])
        self.assertIn("board tx busy 0", stopped[0])
        return text, fields, stopped[0]

    def test_mark1_runs_and_stops_cleanly_on_sigterm(self):
        self.run_robot("mark1")

    def test_random_walk_emits_then_goes_dark_on_sigterm(self):
        # The random walk broadcasts every step and lights its LEDs green, so
        # the I2C side sees emission during the run and darkness at the end.
        _, _, stopped = self.run_robot("random_walk")
        emitted = int(re.search(r"(\d+) frames emitted", stopped).group(1))
        self.assertGreater(emitted, 0, stopped)
        data = int(re.search(r"last data 0x([0-9a-f]+)", stopped).group(1), 16)
        self.assertEqual(data & 0xFF, 5, "DATA[0] = the robot ID: " + stopped)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--robot", required=True)
    ap.add_argument("--peer", required=True)
    ap.add_argument("--server", required=True)
    ap.add_argument("--emulator", default="")
    ARGS, rest = ap.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest)
