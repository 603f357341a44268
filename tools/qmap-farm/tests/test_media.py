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

    def test_no_frames_dies(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            self.assertDies(media.make_sheet, d, "s.png", None,
                            message=f"{d}: no frames to put on a contact sheet")


class Video(FarmTestCase):
    def test_concat_list(self) -> None:
        self.assertEqual(media.concat_list([(1, "/f/a1.png"), (2, "/f/a2.png")], 4),
                         "file '/f/a1.png'\nduration 0.25\nfile '/f/a2.png'\nduration 0.25\n")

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
