"""Fixtures shared by the test modules."""

import matplotlib
import matplotlib.pyplot as plt
import pytest


@pytest.fixture
def no_show_and_close(monkeypatch):
    """Fail if library plotting code calls show(); close every figure afterwards."""
    def show(*args, **kwargs):
        raise AssertionError("library plotting code must not call plt.show()")

    monkeypatch.setattr(plt, "show", show)
    monkeypatch.setattr(matplotlib.figure.Figure, "show", show)
    yield
    plt.close("all")
