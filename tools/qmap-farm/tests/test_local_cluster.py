"""Unit tests of qmap_farm.local_cluster's helpers (no daemon is started: the cluster itself
is tested by tests/farm, farm.cluster.start and farm.cluster.stop)."""

import os
import subprocess
import tempfile
import time
import unittest

from farm_testing import FarmTestCase

from qmap_farm import local_cluster as lc


class Paths(FarmTestCase):
    def test_state_paths(self) -> None:
        p = lc.state_paths("/tmp/st")
        self.assertEqual(p["conf"], "/tmp/st/slurm.conf")
        self.assertEqual(p["socket"], "/tmp/st/munge/munge.socket.2")
        self.assertEqual(p["slurmd.pid"], "/tmp/st/slurmd.pid")
        self.assertEqual({k for k in p if k.endswith(".pid")},
                         {f"{d}.pid" for d in lc.DAEMONS})

    def test_slurm_conf(self) -> None:
        p = lc.state_paths("/tmp/st")
        text = lc.slurm_conf_text("/tmp/st", p, 40001, 40002, 3)
        lines = text.splitlines()
        for want in ("SlurmctldPort=40001", "SlurmdPort=40002",
                     "AuthInfo=socket=/tmp/st/munge/munge.socket.2",
                     "StateSaveLocation=/tmp/st/slurmctld", "SlurmdSpoolDir=/tmp/st/slurmd",
                     "SlurmctldLogFile=/tmp/st/log/slurmctld.log",
                     "SlurmctldHost=localhost(127.0.0.1)"):
            self.assertIn(want, lines)
        self.assertIn(f"NodeName={lc.NODE} NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=3 "
                      "RealMemory=1000 State=UNKNOWN", lines)
        self.assertFalse([ln for ln in lines if "{" in ln or "}" in ln])

    def test_cluster_env(self) -> None:
        env = lc.cluster_env("/tmp/st")
        self.assertEqual(env["SLURM_CONF"], "/tmp/st/slurm.conf")
        self.assertEqual(env[lc.MARK], "/tmp/st")

    def test_free_ports(self) -> None:
        a, b = lc.free_ports(2)
        self.assertNotEqual(a, b)
        self.assertTrue(1024 <= a < 65536 and 1024 <= b < 65536)


class Processes(FarmTestCase):
    def test_read_pid(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "x.pid")
            self.assertIsNone(lc.read_pid(path))
            for text, want in (("123\n", 123), ("", None), ("abc", None)):
                with open(path, "w") as f:
                    f.write(text)
                self.assertEqual(lc.read_pid(path), want)

    def test_pid_is_checks_the_program(self) -> None:
        p = subprocess.Popen(["sleep", "30"])
        try:
            self.assertTrue(lc.wait_for(lambda: lc.pid_is(p.pid, "sleep"), 5, 0.05))
            self.assertFalse(lc.pid_is(p.pid, "slurmd"))
        finally:
            p.kill()
            p.wait()
        self.assertFalse(lc.pid_is(p.pid, "sleep"))
        self.assertFalse(lc.pid_is(None, "sleep"))

    def test_marked_processes_finds_the_mark_and_descendants(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            self.assertEqual(lc.marked_processes(d), [])
            env = dict(os.environ, **{lc.MARK: os.path.abspath(d)})
            p = subprocess.Popen(["sh", "-c", "sleep 30 & wait"], env=env)
            try:
                def both() -> bool:
                    return len(lc.marked_processes(d)) >= 2
                self.assertTrue(lc.wait_for(both, 5, 0.05))
                found = dict(lc.marked_processes(d))
                self.assertEqual(found[p.pid], "sh -c sleep 30 & wait")
                self.assertIn("sleep 30", found.values())
            finally:
                for pid in dict(lc.marked_processes(d)):
                    if pid != p.pid:
                        os.kill(pid, 9)
                p.kill()
                p.wait()
            self.assertTrue(lc.wait_for(lambda: lc.marked_processes(d) == [], 5, 0.05))

    def test_wait_for_is_bounded(self) -> None:
        t = time.monotonic()
        self.assertFalse(lc.wait_for(lambda: False, 0.2, 0.05))
        self.assertLess(time.monotonic() - t, 2)
        calls = []
        self.assertTrue(lc.wait_for(lambda: calls.append(1) or len(calls) == 3, 5, 0.01))
        self.assertEqual(len(calls), 3)


if __name__ == "__main__":
    unittest.main()
