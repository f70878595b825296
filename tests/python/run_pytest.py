# SPDX-License-Identifier: BSD-3-Clause
"""Runs tests/python with pytest, or skips (exit 77, ctest's skip code) naming the missing package."""
import importlib.util
import sys

for module, package in (("numpy", "python3-numpy"), ("pytest", "python3-pytest")):
    if importlib.util.find_spec(module) is None:
        print(f"skipped: the Python module's tests need {package}")
        sys.exit(77)

import pytest  # noqa: E402

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", sys.argv[1]]))
