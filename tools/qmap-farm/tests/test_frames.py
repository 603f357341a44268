"""Unit tests of qmap_farm.frames: finished and damaged frames, the frames of a folder."""

import os
import tempfile
import unittest
import zlib

from farm_testing import FarmTestCase

from qmap_farm.animation import Animation
from qmap_farm.frames import count_done, frame_complete, frames_in, missing_frames, pick_frames


def png_bytes() -> bytes:
    """A valid 1x1 grey PNG, made here."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return (len(data).to_bytes(4, "big") + kind + data
                + zlib.crc32(kind + data).to_bytes(4, "big"))
    ihdr = (1).to_bytes(4, "big") + (1).to_bytes(4, "big") + bytes([8, 0, 0, 0, 0])
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
            + chunk(b"IDAT", zlib.compress(b"\x00\x80")) + chunk(b"IEND", b""))


class Folder(FarmTestCase):
    def setUp(self) -> None:
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self) -> None:
        self.tmp.cleanup()

    def put(self, name: str, data: bytes = b"x") -> str:
        path = os.path.join(self.dir, name)
        with open(path, "wb") as f:
            f.write(data)
        return path


class FrameComplete(Folder):
    def test_whole_png(self) -> None:
        self.assertTrue(frame_complete(self.put("a1.png", png_bytes())))

    def test_truncated_png(self) -> None:
        data = png_bytes()
        self.assertFalse(frame_complete(self.put("a1.png", data[:len(data) - 5])))
        self.assertFalse(frame_complete(self.put("a2.png", data[:8])))

    def test_not_a_png(self) -> None:
        self.assertFalse(frame_complete(self.put("a1.png", b"GIF89a" + png_bytes()[6:])))

    def test_empty_and_missing(self) -> None:
        self.assertFalse(frame_complete(self.put("a1.png", b"")))
        self.assertFalse(frame_complete(self.put("a1.tga", b"")))
        self.assertFalse(frame_complete(os.path.join(self.dir, "none.png")))

    def test_other_types_need_only_bytes(self) -> None:
        self.assertTrue(frame_complete(self.put("a1.tga", b"\0" * 20)))


class PickFrames(FarmTestCase):
    def test_the_most_common_series_in_frame_order(self) -> None:
        names = ["fig01_10.png", "fig01_02.png", "fig01_01.png", "sheet1.png", "notes.txt",
                 "fig01_3.png", "fig01_.png", "x.png"]
        self.assertEqual(pick_frames(names), [(1, "fig01_01.png"), (2, "fig01_02.png"),
                                              (10, "fig01_10.png")])

    def test_numbers_sort_as_numbers(self) -> None:
        self.assertEqual(pick_frames(["a100.tga", "a99.tga", "a98.tga", "b1.png"]),
                         [(98, "a98.tga"), (99, "a99.tga")])
        self.assertEqual(pick_frames(["a9.tga", "a10.tga", "a11.tga"]),
                         [(10, "a10.tga"), (11, "a11.tga")])

    def test_none(self) -> None:
        self.assertEqual(pick_frames([]), [])
        self.assertEqual(pick_frames(["a.png", "b.gif1", "c1.gif", "d1.png.part"]), [])


class FramesIn(Folder):
    def test_folder(self) -> None:
        self.put("anim2.png")
        self.put("anim1.png")
        os.mkdir(os.path.join(self.dir, "anim3.png"))      # a folder is not a frame
        self.assertEqual(frames_in(self.dir), [(1, os.path.join(self.dir, "anim1.png")),
                                               (2, os.path.join(self.dir, "anim2.png"))])

    def test_empty_folder(self) -> None:
        self.assertEqual(frames_in(self.dir), [])

    def test_missing_folder_dies(self) -> None:
        missing = os.path.join(self.dir, "missing", "dir")
        line = self.assertDies(frames_in, missing)
        self.assertEqual(line, f"qmap-farm: error: {missing}: no such folder")

    def test_a_file_dies(self) -> None:
        path = self.put("anim1.png")
        self.assertDies(frames_in, path, message=f"{path}: is not a folder")

    def test_with_an_animation(self) -> None:
        a = Animation("/s/anim.pov", None, (0, 11), None)
        self.put("anim03.png")
        self.put("anim05.png")
        self.put("other07.png")
        self.assertEqual([n for n, _ in frames_in(self.dir, a)], [3, 5])
        self.assertEqual(count_done(a, self.dir), 2)
        self.assertEqual(missing_frames(a, self.dir), [0, 1, 2, 4, 6, 7, 8, 9, 10, 11])


if __name__ == "__main__":
    unittest.main()
