"""Shared helpers of the qmap-farm unit tests (tools/qmap-farm/tests, run by ctest as
farm.unit.*): the package is imported from the source tree (PYTHONPATH, or the folder above)."""

import contextlib
import io
import os
import sys
import unittest
from collections.abc import Callable
from typing import Any

TOOL_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if TOOL_DIR not in sys.path:
    sys.path.insert(0, TOOL_DIR)


class FarmTestCase(unittest.TestCase):
    def assertDies(self, fn: Callable[..., Any], *args: Any, code: int = 2,
                   message: str = "") -> str:
        """fn(*args) ends qmap-farm with exit status code and a one-line
        "qmap-farm: error: ..." message that contains message; returns that line."""
        err = io.StringIO()
        with contextlib.redirect_stderr(err), self.assertRaises(SystemExit) as cm:
            fn(*args)
        self.assertEqual(cm.exception.code, code, err.getvalue())
        text = err.getvalue()
        self.assertTrue(text.startswith("qmap-farm: error: "), text)
        self.assertEqual(text.count("\n"), 1, f"not one line: {text!r}")
        self.assertIn(message, text)
        return text.strip()
