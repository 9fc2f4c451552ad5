"""Run the doctests of the guide pages (docs/*.rst) and write the results as JSON.

Run by tests/conftest.py as a background process beside the other tests
(``doc_pages`` fixture); tests/test_docs.py checks the results page by page.
Each page runs in a fresh temporary working directory (pages may write
files), headless, with every figure closed afterwards.

Usage: python tests/_doc_pages.py RESULT.json PAGE.rst [PAGE.rst ...]
"""

import contextlib
import doctest
import io
import json
import os
import sys
import tempfile
import time

import _forked  # noqa: E402,F401 - sets the garbage-collector thresholds of the test processes


def main(argv):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out, pages = argv[0], argv[1:]
    results = {}
    home = os.getcwd()
    for page in pages:
        start = time.monotonic()
        buf = io.StringIO()
        with tempfile.TemporaryDirectory(prefix="motocontrol-page-") as tmp:
            os.chdir(tmp)
            try:
                with contextlib.redirect_stdout(buf):
                    r = doctest.testfile(page, module_relative=False,
                                         optionflags=doctest.ELLIPSIS, encoding="utf-8")
                failed, attempted = r.failed, r.attempted
            except Exception as exc:  # noqa: BLE001 - reported to the test, not raised here
                failed, attempted = 1, 0
                buf.write(f"{type(exc).__name__}: {exc}\n")
            finally:
                os.chdir(home)
                plt.close("all")
        results[os.path.basename(page)] = {"failed": failed, "attempted": attempted,
                                           "report": buf.getvalue(),
                                           "seconds": time.monotonic() - start}
    with open(out, "w", encoding="utf-8") as fh:
        json.dump(results, fh)


if __name__ == "__main__":
    main(sys.argv[1:])
