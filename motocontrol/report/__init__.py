"""report"""

from .paper_report import *  # noqa: F401,F403
from .paper_report import __all__  # noqa: F401
