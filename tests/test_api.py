"""The public API's docstring examples run, and every API function is documented."""

import doctest

import fastcdpr as fc
import fastcdpr.core.api


def test_api_examples_run():
    result = doctest.testmod(fastcdpr.core.api, optionflags=doctest.ELLIPSIS)
    assert result.attempted >= 15 and result.failed == 0


def test_every_exported_function_has_a_numpydoc_docstring():
    for name in fc.__all__:
        obj = getattr(fc, name)
        if callable(obj) and obj.__module__ == "fastcdpr.core.api":
            doc = obj.__doc__ or ""
            for section in ("Parameters", "Returns", "Examples"):
                assert section in doc, f"{name} has no {section} section"
