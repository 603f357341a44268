"""Unit tests of qmap_farm.render's pure helpers (no Slurm is run)."""

import os
import tempfile
import unittest
from unittest import mock

from farm_testing import FarmTestCase

from qmap_farm import render


class Chunks(FarmTestCase):
    def test_chunked(self) -> None:
        self.assertEqual(render.chunked([1, 2, 3, 4, 5], 2), [[1, 2], [3, 4], [5]])
        self.assertEqual(render.chunked([3, 8, 9], 1), [[3], [8], [9]])
        self.assertEqual(render.chunked([3, 8, 9], 10), [[3, 8, 9]])
        self.assertEqual(render.chunked([], 2), [])


class FailureReports(FarmTestCase):
    def test_no_verdict_means_the_task_ended(self) -> None:
        for status in ("queued", "running task 95_5 povray pid 123 on h since 2026-01-01 1:00"):
            self.assertEqual(render.failure_reason(status), "its task ended before the frame "
                             "was finished (killed, cancelled or timed out)")

    def test_a_verdict_is_shown_as_it_is(self) -> None:
        status = "failed: povray exited with status 137 (task 95_8)"
        self.assertEqual(render.failure_reason(status), status)
        self.assertEqual(render.failure_reason("no status"), "no status")

    def test_status_task(self) -> None:
        self.assertEqual(render.status_task("failed: x (task 95_8)"), ("95_8", "8"))
        self.assertEqual(render.status_task("running task 12_0 povray pid 3"), ("12_0", "0"))
        self.assertIsNone(render.status_task("queued"))
        self.assertIsNone(render.status_task("failed: cannot make /x"))


class FindPovray(FarmTestCase):
    def test_given_binary(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            exe = os.path.join(d, "povray-qmap")
            with open(exe, "w") as f:
                f.write("#!/bin/sh\n")
            os.chmod(exe, 0o755)
            self.assertEqual(render.find_povray(exe), exe)
            with mock.patch.dict(os.environ, {"QMAP_FARM_POVRAY": exe}):
                self.assertEqual(render.find_povray(None), exe)

    def test_not_executable_dies(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "povray-qmap")
            with open(path, "w") as f:
                f.write("")
            self.assertDies(render.find_povray, path, message="povray-qmap not found: give "
                            "--povray PATH (or set QMAP_FARM_POVRAY)")
            self.assertDies(render.find_povray, os.path.join(d, "none"),
                            message="povray-qmap not found")


if __name__ == "__main__":
    unittest.main()
