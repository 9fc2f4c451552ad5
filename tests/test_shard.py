"""The test files a whole-suite run hands to a second pytest process (tests/conftest.py).

A whole-suite run (``python3 -m pytest``) runs ``SHARD_FILES`` in a second
process beside this one, on the core that would otherwise idle; each test
here fails if any test of its file failed or erred there, or if the file did
not run, naming the tests and their messages. Running a file of
``SHARD_FILES`` directly runs it in this process as usual (and leaves this
file out).
"""

import pytest

from conftest import SHARD_FILES


@pytest.mark.parametrize("name", SHARD_FILES)
def test_shard_file_passed_in_the_second_process(name, shard_run):
    cases = [c for c in shard_run.cases if c[0] == name]
    assert shard_run.returncode is not None, f"the second process was killed:\n{shard_run.stderr}"
    # pytest's exit status: 0 all passed, 1 some failed (reported below); any
    # other is an error of the run itself (usage, internal, interrupted)
    assert shard_run.returncode in (0, 1), (
        f"the second process ended with status {shard_run.returncode}:\n"
        f"{shard_run.stdout[-3000:]}\n{shard_run.stderr[-3000:]}")
    assert cases, (f"{name} ran no test in the second process (exit {shard_run.returncode}):\n"
                   f"{shard_run.stdout[-3000:]}\n{shard_run.stderr[-3000:]}")
    bad = [f"{test}: {outcome}\n{message}" for _, test, outcome, message in cases
           if outcome in ("failed", "error")]
    assert not bad, f"{len(bad)} of {len(cases)} tests of {name} failed:\n\n" + "\n\n".join(bad)
