"""Fixtures shared by the tests of the sphcore package (tests/core: unit tests; tests/core/physics:
physics checks). tests/study and tests/workflow do not use them; tests/workflow has its own.

The numba kernels are compiled with cache=True, so the first test that runs a simulation pays the
compile (~30 s on a cold cache, 2 cores) and every later test and session reuses it (no warm-up
fixture is needed). `numba_threads` restores the thread count that a test
may change (run_case(threads=...) sets it process-wide). sphcore clears its numba cache itself
when a source file changes.
"""

import numba
import numpy as np
import pytest
import yaml

from sphcore.case import parse_case


def case_from(data):
    """A validated Case from a plain dict (dumped to YAML, as a user would write it)."""
    return parse_case(yaml.safe_dump(data, sort_keys=False))


@pytest.fixture(scope="session")
def make_case():
    """dict -> Case."""
    return case_from


@pytest.fixture
def refused(tmp_path, capsys):
    """refused(text, key, words): `sphcore check` of the case text exits 2 with one line
    `sphcore: error: KEY: ...` that contains `words`."""
    from sphcore.cli import main

    def check(text, key, words):
        path = tmp_path / "case.yaml"
        path.write_text(text)
        code = main(["check", str(path)])
        err = capsys.readouterr().err.strip()
        assert code == 2 and "\n" not in err, err
        assert err.startswith(f"sphcore: error: {key}: "), err
        assert words in err, err
    return check


@pytest.fixture(autouse=True)
def numba_threads():
    """Put numba's thread count back after each test."""
    n = numba.get_num_threads()
    yield n
    numba.set_num_threads(n)


np.set_printoptions(precision=4)
