"""Unit tests of qmap_farm.animation: .ini reading, --frames/--size/--clock, Animation."""

import os
import tempfile
import unittest

from farm_testing import FarmTestCase

from qmap_farm import animation as A
from qmap_farm.animation import Animation


class ParseIni(FarmTestCase):
    def test_keys_lower_cased_values_unquoted(self) -> None:
        opts = A.parse_ini(["Initial_Frame = 1", "  FINAL_FRAME=24  ",
                            'Output_File_Name="out/fig01_"'])
        self.assertEqual(opts, {"initial_frame": "1", "final_frame": "24",
                                "output_file_name": "out/fig01_"})

    def test_comments_outside_quotes_only(self) -> None:
        opts = A.parse_ini(["Final_Frame=10 ; the last one", '; Initial_Frame=5',
                            'Declare="a;b" ; comment'])
        self.assertEqual(opts, {"final_frame": "10", "declare": "a;b"})

    def test_stops_at_first_section(self) -> None:
        opts = A.parse_ini(["Final_Frame=10", "[hires]", "Final_Frame=99", "Width=800"])
        self.assertEqual(opts, {"final_frame": "10"})

    def test_lines_without_equals_are_ignored(self) -> None:
        opts = A.parse_ini(["+W96", "scene.pov", "", "Cyclic_Animation=on"])
        self.assertEqual(opts, {"cyclic_animation": "on"})

    def test_later_key_wins_and_value_may_hold_equals(self) -> None:
        opts = A.parse_ini(["Declare=A=1", "declare=B=2"])
        self.assertEqual(opts, {"declare": "B=2"})

    def test_read_ini_file(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "a.ini")
            with open(path, "wb") as f:
                f.write(b"Initial_Frame=3\r\nFinal_Frame=7\r\nOutput_File_Name=caf\xe9_\r\n")
            self.assertEqual(A.read_ini(path), {"initial_frame": "3", "final_frame": "7",
                                                "output_file_name": "caf\u00e9_"})

    def test_read_ini_missing_file_dies(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "none.ini")
            self.assertDies(A.read_ini, path, message=f"{path}: cannot read it")


class IniValues(FarmTestCase):
    def test_ini_bool(self) -> None:
        for v in ("on", "On", "true", "YES", "1", " on "):
            self.assertTrue(A.ini_bool(v), v)
        for v in ("off", "false", "no", "0", "", "2"):
            self.assertFalse(A.ini_bool(v), v)

    def test_ini_int(self) -> None:
        self.assertEqual(A.ini_int({"k": "12"}, "k", "x.ini"), 12)
        self.assertEqual(A.ini_int({"k": "12.9"}, "k", "x.ini"), 12)
        self.assertEqual(A.ini_int({"k": "-3"}, "k", "x.ini"), -3)

    def test_ini_int_not_a_number_dies(self) -> None:
        for bad in ("twelve", "", "nan", "inf", "1e999"):
            self.assertDies(A.ini_int, {"final_frame": bad}, "final_frame", "x.ini",
                            message=f"x.ini: final_frame = {bad!r} is not a number")


class ParseFrames(FarmTestCase):
    def test_ranges(self) -> None:
        self.assertEqual(A.parse_frames("0-119"), (0, 119))
        self.assertEqual(A.parse_frames(" 5 - 7 "), (5, 7))
        self.assertEqual(A.parse_frames("4"), (4, 4))
        self.assertEqual(A.parse_frames("007-010"), (7, 10))

    def test_bad_ranges_die(self) -> None:
        for bad in ("", "a-b", "1-", "-3", "1-2-3", "1.5-3", "1,3", "-1-4"):
            self.assertDies(A.parse_frames, bad, message=f"--frames {bad!r}: expected A-B")
        self.assertDies(A.parse_frames, None, message="--frames None: expected A-B")

    def test_reversed_range_dies(self) -> None:
        self.assertDies(A.parse_frames, "9-3",
                        message="--frames 9-3: the last frame comes before the first")


class ParseSizeAndClock(FarmTestCase):
    def test_size(self) -> None:
        self.assertEqual(A.parse_size("96x72"), (96, 72))
        self.assertEqual(A.parse_size("1X1"), (1, 1))

    def test_bad_size_dies(self) -> None:
        for bad in ("96", "0x72", "96x0", "96x72x3", " 96x72", "-1x4", "axb"):
            self.assertDies(A.parse_size, bad, message=f"--size {bad!r}: expected WxH")

    def test_clock(self) -> None:
        self.assertEqual(A.parse_clock("0,1"), (0.0, 1.0))
        self.assertEqual(A.parse_clock("-0.5, 2.5"), (-0.5, 2.5))

    def test_bad_clock_dies(self) -> None:
        for bad in ("1", "0,1,2", "a,b", ",", "0;1"):
            self.assertDies(A.parse_clock, bad, message=f"--clock {bad!r}: expected C0,C1")


class PovArgs(FarmTestCase):
    def test_allowed(self) -> None:
        A.check_pov_args(["+L/usr/share/x", "+A0.1", "Declare=X=1", "+FN", "-J", "+W96"])

    def test_reserved_die(self) -> None:
        for opt in ("+Ofoo", "-o/tmp", "+SF3", "+EF4", "+KFI0", "+KFF9", "+KI0", "+KF1",
                    "+KC", "+Iscene.pov", "-F", "Output_File_Name=x", "final_frame = 3",
                    "Subset_Start_Frame=1", "Input_File_Name=a.pov", "Cyclic_Animation=on"):
            self.assertDies(A.check_pov_args, ["+L.", opt],
                            message=f"{opt}: qmap-farm sets this option itself")


class AnimationFromIni(FarmTestCase):
    def anim(self, opts: dict[str, str], frames: tuple[int, int] | None = None,
             clock: tuple[float, float] | None = None) -> Animation:
        return Animation("/s/fig01_style_animation.pov", "/s/fig01.ini", frames, clock, opts)

    def test_ini_defines_the_animation(self) -> None:
        a = self.anim({"initial_frame": "1", "final_frame": "24",
                       "output_file_name": "fig01_"})
        self.assertEqual(a.frames, list(range(1, 25)))
        self.assertEqual((a.initial, a.final, a.digits, a.cyclic), (1, 24, 2, False))
        self.assertEqual(a.pass_opts, [])           # the .ini itself goes to every task
        self.assertEqual(a.name(1), "fig01_01.png")
        self.assertEqual(a.name(24), "fig01_24.png")

    def test_frames_pick_a_subset(self) -> None:
        a = self.anim({"initial_frame": "1", "final_frame": "24"}, frames=(5, 7))
        self.assertEqual(a.frames, [5, 6, 7])
        self.assertEqual(a.name(5), "fig01_style_animation05.png")

    def test_ini_subset(self) -> None:
        a = self.anim({"initial_frame": "0", "final_frame": "100",
                       "subset_start_frame": "10", "subset_end_frame": "12"})
        self.assertEqual(a.frames, [10, 11, 12])
        self.assertEqual(a.digits, 3)

    def test_cyclic_counts_one_more_digit_at_the_edge(self) -> None:
        a = self.anim({"initial_frame": "1", "final_frame": "9", "cyclic_animation": "on"})
        self.assertTrue(a.cyclic)
        self.assertEqual(a.digits, 2)               # POV-Ray counts Final_Frame + 1 = 10
        self.assertEqual(self.anim({"initial_frame": "1", "final_frame": "9"}).digits, 1)

    def test_final_only_and_negative_initial(self) -> None:
        a = self.anim({"final_frame": "3"})
        self.assertEqual(a.frames, [1, 2, 3])
        a = self.anim({"initial_frame": "-5", "final_frame": "2"})
        self.assertEqual(a.frames, [0, 1, 2])

    def test_output_names(self) -> None:
        cases = [({"output_file_name": "out/shot."}, "shot1.png"),
                 ({"output_file_name": "shot.png"}, "shot1.png"),
                 ({"output_file_name": "dir/"}, "fig01_style_animation1.png"),
                 ({"output_file_name": ".png"}, "fig01_style_animation1.png"),
                 ({"output_file_type": "T", "output_file_name": "a.tga"}, "a1.tga"),
                 ({"output_file_type": "exr"}, "fig01_style_animation1.exr"),
                 ({"output_file_type": "j"}, "fig01_style_animation1.jpg"),
                 ({"output_file_type": ""}, "fig01_style_animation1.png")]
        for extra, want in cases:
            a = self.anim({"initial_frame": "1", "final_frame": "3", **extra})
            self.assertEqual(a.name(1), want, extra)

    def test_frames_outside_the_ini_die(self) -> None:
        opts = {"initial_frame": "1", "final_frame": "24"}
        for frames in ((0, 4), (20, 25)):
            self.assertDies(self.anim, opts, frames, message=(
                f"--frames {frames[0]}-{frames[1]} is outside the animation of /s/fig01.ini "
                "(Initial_Frame=1, Final_Frame=24)"))

    def test_clock_with_an_ini_dies(self) -> None:
        self.assertDies(self.anim, {"final_frame": "4"}, None, (0.0, 2.0),
                        message="--clock: the .ini sets the animation")

    def test_frame_step_dies(self) -> None:
        self.assertDies(self.anim, {"final_frame": "4", "frame_step": "2"},
                        message="/s/fig01.ini: Frame_Step other than 1 is not supported")
        self.anim({"final_frame": "4", "frame_step": "1"})        # 1 is fine

    def test_fractional_subset_dies(self) -> None:
        self.assertDies(self.anim, {"final_frame": "4", "subset_end_frame": "0.5"},
                        message="a fractional subset_end_frame is not supported")

    def test_bad_numbers_die(self) -> None:
        self.assertDies(self.anim, {"initial_frame": "one", "final_frame": "4"},
                        message="/s/fig01.ini: initial_frame = 'one' is not a number")
        self.assertDies(self.anim, {"final_frame": "4", "subset_start_frame": "abc"},
                        message="/s/fig01.ini: subset_start_frame = 'abc' is not a number")

    def test_unsupported_type_dies(self) -> None:
        self.assertDies(self.anim, {"final_frame": "4", "output_file_type": "S"},
                        message="/s/fig01.ini: Output_File_Type 'S' is not supported")

    def test_reads_the_ini_file(self) -> None:
        with tempfile.TemporaryDirectory() as d:
            ini = os.path.join(d, "a.ini")
            with open(ini, "w") as f:
                f.write("Initial_Frame=10\nFinal_Frame=12\nOutput_File_Name=x_\n")
            a = Animation(os.path.join(d, "a.pov"), ini, None, None)
            self.assertEqual([a.name(f) for f in a.frames], ["x_10.png", "x_11.png", "x_12.png"])


class AnimationFromFrames(FarmTestCase):
    def test_frames_become_the_animation(self) -> None:
        a = Animation("/t/farm_anim.pov", None, (0, 11), None)
        self.assertEqual(a.frames, list(range(12)))
        self.assertEqual(a.pass_opts, ["Initial_Frame=0", "Final_Frame=11"])
        self.assertEqual(a.name(0), "farm_anim00.png")

    def test_clock(self) -> None:
        a = Animation("/t/farm_anim.pov", None, (1, 2), (0.0, 0.5))
        self.assertEqual(a.pass_opts, ["Initial_Frame=1", "Final_Frame=2",
                                       "Initial_Clock=0.0", "Final_Clock=0.5"])

    def test_no_range_dies(self) -> None:
        self.assertDies(Animation, "/t/a.pov", None, None, None,
                        message="no frame range: give --frames A-B")

    def test_one_frame_dies(self) -> None:
        self.assertDies(Animation, "/t/a.pov", None, (3, 3), None,
                        message="a one-frame range is a still, not an animation")

    def test_pov_args_set_the_type(self) -> None:
        a = Animation("/t/a.pov", None, (1, 3), None)
        a.apply_pov_args(["+L.", "+FT", "+A"])
        self.assertEqual(a.name(2), "a2.tga")
        a.apply_pov_args(["+Fe"])
        self.assertEqual(a.ext, ".exr")
        self.assertDies(a.apply_pov_args, ["+FX"], message="+FX: output file type not supported")


if __name__ == "__main__":
    unittest.main()
