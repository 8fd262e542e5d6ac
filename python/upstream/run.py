#!/usr/bin/env python3
"""Runs the test suites of MiniSom 2.3.6 and of scipy's linear_sum_assignment against the
installed somkit, with only the import changed.

The test code is read at run time from the installed packages (nothing of it is copied
into this repository):

* MiniSom: the ``TestMinisom`` class at the end of ``minisom.py``. Every other top-level
  definition of that module (``MiniSom``, ``fast_norm``, ``_build_iteration_indexes``,
  ...) is replaced by an import of the same name from ``somkit.minisom``; the module's own
  imports (numpy, unittest, ...) stay.
* scipy: ``scipy/optimize/tests/test_linear_assignment.py``, with its line
  ``from scipy.optimize import linear_sum_assignment`` replaced by
  ``from somkit.assign import linear_sum_assignment``.

Each suite runs whole (every test of the file, nothing deselected) under pytest in a fresh
temporary folder. The run fails unless pytest collects ``EXPECTED_COUNTS`` tests (so that a
suite that silently shrank is noticed) and every test passes, except the tests in
``EXPECTED_FAILURES``, which must fail with an ``AssertionError`` at the named line
(python/README.md gives the reasons).

    python python/upstream/run.py [minisom|scipy ...]
"""

import ast
import importlib.metadata
import importlib.util
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

MINISOM_VERSION = "2.3.6"

#: suite -> how many tests its file holds: MiniSom 2.3.6's TestMinisom, and
#: test_linear_assignment.py of the scipy that python/run_tests.sh installs (its
#: parametrised cases count one each, as pytest counts them).
EXPECTED_COUNTS = {"minisom": 44, "scipy": 22}

#: test id -> (the source text of the assertion that fails, why somkit is right).
EXPECTED_FAILURES = {
    "test_minisom.TestMinisom.test_distance_map": (
        "assert_array_equal(som.distance_map(), array([[.5, 1.], [1., .5]]))",
        "on a 2 x 2 hexagonal map MiniSom's distance_map compares the wrong neurons (it "
        "assumes one row parity); by MiniSom's own coordinates every neuron has its "
        "neighbours at distance 1, and somkit's answer follows them",
    ),
}


def minisom_suite():
    """The test module of MiniSom with somkit's definitions in place of MiniSom's."""
    version = importlib.metadata.version("MiniSom")
    if version != MINISOM_VERSION:
        raise SystemExit(f"MiniSom {MINISOM_VERSION} is needed, {version} is installed")
    origin = pathlib.Path(importlib.util.find_spec("minisom").origin)
    text = origin.read_text()
    kept, replaced = [], []
    for node in ast.parse(text, filename=str(origin)).body:
        if isinstance(node, (ast.Import, ast.ImportFrom)) or (
                isinstance(node, ast.ClassDef) and node.name == "TestMinisom"):
            kept.append(ast.get_source_segment(text, node))
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            replaced.append(node.name)
    if "TestMinisom" not in "".join(kept) or "MiniSom" not in replaced:
        raise SystemExit(f"{origin} does not hold MiniSom and TestMinisom as expected")
    header = f"# Generated from {origin}: MiniSom's tests on somkit's {', '.join(replaced)}.\n"
    swap = "from somkit.minisom import " + ", ".join(replaced)
    kept.insert(len(kept) - 1, swap)
    return "test_minisom.py", header + "\n\n".join(kept) + "\n"


def scipy_suite():
    """scipy's linear_sum_assignment tests, importing somkit's function."""
    spec = importlib.util.find_spec("scipy.optimize")
    path = pathlib.Path(spec.submodule_search_locations[0]) / "tests" / \
        "test_linear_assignment.py"
    text = path.read_text()
    original = "from scipy.optimize import linear_sum_assignment\n"
    if text.count(original) != 1:
        raise SystemExit(f"{path} does not import linear_sum_assignment as expected")
    text = text.replace(original, "from somkit.assign import linear_sum_assignment\n")
    return "test_linear_assignment.py", f"# Generated from {path}, somkit's function.\n" + text


SUITES = {"minisom": minisom_suite, "scipy": scipy_suite}


def run(name, make):
    """Runs one suite; returns the problems found (empty when it passed)."""
    filename, source = make()
    with tempfile.TemporaryDirectory(prefix=f"somkit-{name}-") as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / filename).write_text(source)
        report = tmp / "report.xml"
        subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--tb=short",
                        f"--junitxml={report}", filename], cwd=tmp)
        if not report.exists():
            return [f"{name}: pytest wrote no report"]
        cases = list(ET.parse(report).getroot().iter("testcase"))
        problems = check(name, cases)
        if len(cases) != EXPECTED_COUNTS[name]:
            problems.append(f"{name}: pytest ran {len(cases)} tests, {EXPECTED_COUNTS[name]} "
                            "expected (is the installed version the one run_tests.sh pins?)")
        return problems


def check(name, cases):
    """Checks every test case of one suite against ``EXPECTED_FAILURES``."""
    problems, passed, expected = [], 0, 0
    for case in cases:
        test_id = f"{case.get('classname')}.{case.get('name')}"
        bad = case.find("failure")
        if bad is None:
            bad = case.find("error")
        skipped = case.find("skipped")
        if test_id in EXPECTED_FAILURES:
            line, _ = EXPECTED_FAILURES[test_id]
            text = (bad.text or "") if bad is not None else ""
            if bad is None or "AssertionError" not in text or line not in text:
                problems.append(f"{test_id} was expected to fail at `{line}`")
            else:
                expected += 1
        elif bad is not None or skipped is not None:
            problems.append(f"{test_id} did not pass")
        else:
            passed += 1
    print(f"{name}: {len(cases)} tests: {passed} passed, {expected} expected failure(s), "
          f"{len(problems)} problem(s)")
    return problems


def main():
    names = sys.argv[1:] or list(SUITES)
    problems = []
    for name in names:
        problems += run(name, SUITES[name])
    for p in problems:
        print("FAIL:", p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
