# SPDX-License-Identifier: GPL-3.0-or-later
"""Make ``sloshpost`` (in validation/) and the test helpers importable."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
for p in (HERE.parent, HERE):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))
