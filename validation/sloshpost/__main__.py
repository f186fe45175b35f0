# SPDX-License-Identifier: GPL-3.0-or-later
"""``python3 -m sloshpost <command>``; see sloshpost.cli."""

import sys

from .cli import main

sys.exit(main())
