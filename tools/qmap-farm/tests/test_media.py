"""Unit tests of qmap_farm.media: contact sheet and video command lines, and their errors
(oiiotool and ffmpeg are not run)."""

import contextlib
import io
import os
import tempfile
import unittest
from unittest import mock

from farm_testing import FarmTestCase

from qmap_farm import media


class Sheet(FarmTestCase):
    def test_grid(self) -> None:
        self.assertEqual(media.sheet_grid(24, None), (5, 5))
        self.assertEqual(media.sheet_grid(24, 6), (6, 4))
        self.assertEqual(media.sheet_grid(25, None), (5, 5))
        self.assertEqual(media.sheet_grid(26, None), (6, 5))
        self.assertEqual(media.sheet_grid(1, None), (1, 1))
        self.assertEqual(media.sheet_grid(3, 10), (10, 1))

    def test_command(self) -> None:
        cmd = media.sheet_command("oiiotool", [(1, "/f/a1.png"), (2, "/f/a2.png")], 2, 1,
                                  "/o/sheet.png")
        self.assertEqual(cmd, ["oiiotool",
                               "/f/a1.png", "--text:x=3:y=13:size=12:font=DejaVuSans:color=1,0,0", "1",
                               "/f/a2.png", "--text:x=3:y=13:size=12:font=DejaVuSans:color=1,0,0", "2",
                               "--mosaic:pad=2", "2x1", "-o", "/o/sheet.png"])

    def test_missing_folder_is_one_line_exit_2(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing")
            line = self.assertDies(media.make_sheet, missing, "s.png", None)
            self.assertEqual(line, f"qmap-farm: error: {missing}: no such folder")

    def test_no_frames_dies(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            self.assertDies(media.make_sheet, d, "s.png", None,
                            message=f"{d}: no frames to put on a contact sheet")


class Video(FarmTestCase):
    def test_concat_list(self) -> None:
        self.assertEqual(media.concat_list([(1, "/f/a1.png"), (2, "/f/a2.png")], 4),
                         "file '/f/a1.png'\nduration 0.25\nfile '/f/a2.png'\nduration 0.25\n")

    def test_bad_fps_dies(self) -> None:
        for fps in (0.0, -24.0, float("nan"), float("inf")):
            self.assertDies(media.check_fps, fps, message="--fps")
        media.check_fps(0.5)

    def test_missing_folder_is_an_error_not_a_frames_folder(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing", "dir")
            for path in (d, ""):                 # whether or not ffmpeg is on PATH
                with mock.patch.dict(os.environ, {"PATH": path}):
                    line = self.assertDies(media.make_video, missing, "v.mp4", 24.0)
                    self.assertEqual(line, f"qmap-farm: error: {missing}: no such folder")
                    self.assertNotIn("The frames are in", line)

    def test_no_frames_is_an_error(self) -> None:
        with tempfile.TemporaryDirectory() as d, mock.patch.dict(os.environ, {"PATH": d}):
            self.assertDies(media.make_video, d, "v.mp4", 24.0,
                            message=f"{d}: no frames to make a video of")

    def test_frames_without_ffmpeg_exit_4(self) -> None:
        with tempfile.TemporaryDirectory() as d, mock.patch.dict(os.environ, {"PATH": d}):
            with open(os.path.join(d, "a1.png"), "wb") as f:
                f.write(b"x")
            err = io.StringIO()
            with contextlib.redirect_stderr(err):
                rc = media.make_video(d, os.path.join(d, "v.mp4"), 24.0)
            self.assertEqual(rc, 4)
            self.assertEqual(err.getvalue(), "qmap-farm: ffmpeg is not installed (Debian "
                             f"package ffmpeg): no video made. The frames are in {d}.\n")
            self.assertFalse(os.path.exists(os.path.join(d, "v.mp4")))


if __name__ == "__main__":
    unittest.main()
