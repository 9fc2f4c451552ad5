"""Test-session setup: headless plotting, and modules that must not be imported by doctest."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

collect_ignore = ["motocontrol/__main__.py", "docs"]  # docs/conf.py is no test module
