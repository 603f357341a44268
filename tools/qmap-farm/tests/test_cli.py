"""qmap-farm as users run it: the entry point in a subprocess ($QMAP_FARM, the copy in the
build's bin/ under ctest; else the one in the source tree). Only the paths that need no
Slurm: usage errors, missing folders, the command-line split."""

import os
import subprocess
import sys
import tempfile
import unittest

from farm_testing import TOOL_DIR, FarmTestCase

from qmap_farm.cli import split_pov_args

FARM = os.environ.get("QMAP_FARM") or os.path.join(TOOL_DIR, "qmap-farm")
# the entry point finds its package by itself: not through the tests' PYTHONPATH
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def farm(*args: str, cwd: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([FARM, *args], capture_output=True, text=True, timeout=60, cwd=cwd,
                          env=ENV)


class CommandLine(FarmTestCase):
    def assertOneLineError(self, p: subprocess.CompletedProcess[str], code: int,
                           line: str) -> None:
        self.assertEqual(p.returncode, code, p.stderr)
        self.assertNotIn("Traceback", p.stderr)
        self.assertEqual(p.stderr, line + "\n")
        self.assertEqual(p.stdout, "")

    def test_help(self) -> None:
        p = farm("--help")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("qmap-farm: render a POV-Ray animation as a Slurm job array", p.stdout)
        for command in ("render", "contact-sheet", "video", "local-cluster"):
            self.assertIn(command, p.stdout)

    def test_version(self) -> None:
        p = farm("--version")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertRegex(p.stdout, r"^qmap-farm \(povray-qmap\) \S+")

    def test_no_traceback_on_bad_paths(self) -> None:
        """Every subcommand, with a missing and with a bad path: one line, exit 2."""
        with tempfile.TemporaryDirectory() as d:
            frames = os.path.join(d, "frames")
            os.mkdir(frames)
            a_file = os.path.join(d, "file.txt")
            with open(a_file, "w") as f:
                f.write("not a folder\n")
            cases = [
                ("render", "/missing/scene.pov", "--frames", "1-2"),
                ("render", d, "--frames", "1-2"),
                ("render", a_file, "--ini", "/missing/anim.ini"),
                ("contact-sheet", "/missing/dir"),
                ("contact-sheet", a_file),
                ("contact-sheet", frames, "-o", "/missing/dir/sheet.png"),
                ("video", "/missing/dir"),
                ("video", a_file),
                ("video", frames, "-o", "/missing/dir/clip.mp4"),
                ("local-cluster", "start", "--state", os.path.join(a_file, "state")),
            ]
            for args in cases:
                with self.subTest(args=args):
                    p = farm(*args)
                    self.assertNotIn("Traceback", p.stderr)
                    self.assertEqual(p.returncode, 2, p.stderr)
                    self.assertRegex(p.stderr, r"^qmap-farm: error: [^\n]+\n$")

    def test_contact_sheet_of_a_missing_folder(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing", "dir")
            self.assertOneLineError(farm("contact-sheet", missing, cwd=d), 2,
                                    f"qmap-farm: error: {missing}: no such folder")
            self.assertEqual(os.listdir(d), [])          # no contact_sheet.png

    def test_video_of_a_missing_folder(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing", "dir")
            p = farm("video", missing, "-o", os.path.join(d, "v.mp4"))
            self.assertOneLineError(p, 2, f"qmap-farm: error: {missing}: no such folder")
            self.assertNotIn("The frames are in", p.stderr)

    def test_a_file_is_not_a_folder(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "a1.png")
            open(path, "w").close()
            self.assertOneLineError(farm("contact-sheet", path), 2,
                                    f"qmap-farm: error: {path}: is not a folder")
            self.assertOneLineError(farm("video", path), 2,
                                    f"qmap-farm: error: {path}: is not a folder")

    def test_options_after_dashes_are_for_render_only(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            self.assertOneLineError(farm("contact-sheet", d, "--", "+A"), 2,
                                    "qmap-farm: error: options after -- are for render only")

    def test_render_usage_errors(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            scene = os.path.join(d, "a.pov")
            open(scene, "w").close()
            self.assertOneLineError(farm("render", os.path.join(d, "none.pov")), 2,
                                    f"qmap-farm: error: {d}/none.pov: no such scene file")
            self.assertOneLineError(farm("render", scene), 2, "qmap-farm: error: no frame "
                                    "range: give --frames A-B (or an --ini with "
                                    "Initial_Frame/Final_Frame)")
            self.assertOneLineError(farm("render", scene, "--frames", "0-3", "--", "+Ox"), 2,
                                    "qmap-farm: error: +Ox: qmap-farm sets this option "
                                    "itself (see --frames, --ini, --out)")
            self.assertOneLineError(farm("render", scene, "--frames", "0-3", "--video", "v.mp4",
                                         "--fps", "0", cwd=d), 2,
                                    "qmap-farm: error: --fps 0: must be a number of frames "
                                    "per second above 0")
            self.assertFalse(os.path.exists(os.path.join(d, "a-frames")))

    def test_argparse_errors_exit_2(self) -> None:
        p = farm("bogus")
        self.assertEqual(p.returncode, 2)
        self.assertIn("invalid choice: 'bogus'", p.stderr)
        self.assertEqual(farm("render", "a.pov", "--chunk", "x").returncode, 2)

    def test_usage_errors_are_gnu_style(self) -> None:
        """Two lines, the problem and "Try '... --help'.", not the usage text."""
        self.assertOneLineError(farm("render"), 2, "qmap-farm render: error: the following "
                                "arguments are required: scene\nTry 'qmap-farm render --help'.")
        self.assertOneLineError(farm(), 2, "qmap-farm: error: the following arguments are "
                                "required: command\nTry 'qmap-farm --help'.")
        p = farm("video", "--fps", "x", "d")
        self.assertEqual(p.returncode, 2)
        self.assertNotIn("usage:", p.stderr)
        self.assertTrue(p.stderr.endswith("Try 'qmap-farm video --help'.\n"), p.stderr)

    def test_runs_through_a_symlink(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            link = os.path.join(d, "qmap-farm")
            os.symlink(os.path.abspath(FARM), link)
            p = subprocess.run([link, "local-cluster", "env", "--state", d],
                               capture_output=True, text=True, timeout=60, env=ENV)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(p.stdout, f"export SLURM_CONF={d}/slurm.conf\n")

    def test_without_its_package_a_clear_error(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            lone = os.path.join(d, "qmap-farm")
            with open(FARM) as src, open(lone, "w") as dst:
                dst.write(src.read())
            os.chmod(lone, 0o755)
            p = subprocess.run([lone, "--help"], capture_output=True, text=True, timeout=60,
                               env=ENV)
            self.assertEqual(p.returncode, 2)
            self.assertTrue(p.stderr.startswith(
                f"qmap-farm: error: cannot load its package qmap_farm from {d}: "), p.stderr)

    def test_the_copy_holds_the_whole_package(self) -> None:
        """The build copies every file of qmap_farm/ beside $QMAP_FARM (CMakeLists.txt)."""
        package = os.path.join(TOOL_DIR, "qmap_farm")
        copy = os.path.join(os.path.dirname(os.path.realpath(FARM)), "qmap_farm")
        if os.path.samefile(package, copy):
            self.skipTest("QMAP_FARM is the source tree's entry point")
        want = {n for n in os.listdir(package) if n != "__pycache__"}
        self.assertEqual(want - set(os.listdir(copy)), set())
        for name in want:
            with open(os.path.join(package, name), "rb") as a, \
                 open(os.path.join(copy, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), f"{copy}/{name} is out of date")


class Split(unittest.TestCase):
    def test_split_pov_args(self) -> None:
        self.assertEqual(split_pov_args(["render", "a.pov"]), (["render", "a.pov"], []))
        self.assertEqual(split_pov_args(["render", "a.pov", "--", "+A", "--", "x"]),
                         (["render", "a.pov"], ["+A", "--", "x"]))
        self.assertEqual(split_pov_args(["render", "--"]), (["render"], []))


if __name__ == "__main__":
    print(f"qmap-farm under test: {FARM}", file=sys.stderr)
    unittest.main()
