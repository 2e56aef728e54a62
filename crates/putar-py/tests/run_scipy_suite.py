"""Run scipy's own Rotation / Slerp / RotationSpline tests against putar.

The test files are taken at run time from the installed scipy package (never stored in this
repository), copied into a temporary directory together with scipy's conftest.py (which
provides the ``xp`` fixture; only the numpy backend is exercised), and their imports of
``scipy.spatial.transform.{Rotation, Slerp, RotationSpline}`` are rewritten to import putar's
classes. Everything else they import (numpy, scipy.stats, scipy's private helpers used for
reference values) is left alone.

The run must pass at least 99% of the collected tests, and every failing test must be one
listed in EXPECTED_FAILURES below with the reason. Unlisted failures fail the script, and so do
listed tests that now pass (so the list stays honest).

Usage: python run_scipy_suite.py  (exit status 0 on success); prints the counts.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import scipy

SCIPY_DIR = os.path.dirname(scipy.__file__)
TEST_DIR = os.path.join(SCIPY_DIR, "spatial", "transform", "tests")
FILES = ["test_rotation.py", "test_rotation_spline.py", "test_rotation_groups.py"]

# test id prefix (file::name, parametrization ignored when no "[" is given) -> reason.
EXPECTED_FAILURES: dict[str, str] = {
    "test_rotation.py::test_cython_backend_selection": (
        "private scipy internals: checks that scipy picks its Cython backend module"
    ),
}

MIN_PASS_RATE = 0.99

# Appended to the copied conftest.py: scipy's test decorators look functions up in scipy's
# array-API capabilities table, so putar's methods get the entries of their scipy namesakes.
CONFTEST_SHIM = """

def _putar_register_capabilities():
    from scipy._lib._array_api import xp_capabilities_table as table
    import scipy.spatial.transform as sst
    import putar

    for name in ("Rotation", "Slerp", "RotationSpline"):
        ours, theirs = getattr(putar, name, None), getattr(sst, name)
        if ours is None:
            continue
        for attr in dir(theirs):
            f = getattr(theirs, attr, None)
            try:
                entry = table.get(f)
            except TypeError:
                continue
            if entry is not None and hasattr(ours, attr):
                table[getattr(ours, attr)] = entry


_putar_register_capabilities()
"""

IMPORT_RE = re.compile(r"^from scipy\.spatial\.transform import (.+)$", re.M)


def rewrite(src: str) -> str:
    def repl(m: re.Match) -> str:
        names = [n.strip() for n in m.group(1).split(",")]
        ours = [n for n in names if n in ("Rotation", "Slerp", "RotationSpline")]
        rest = [n for n in names if n not in ours]
        lines = []
        if ours:
            lines.append(f"from putar import {', '.join(ours)}")
        if rest:
            lines.append(f"from scipy.spatial.transform import {', '.join(rest)}")
        return "\n".join(lines)

    out, n = IMPORT_RE.subn(repl, src)
    if n == 0:
        raise SystemExit("no scipy.spatial.transform import found to rewrite: scipy layout changed?")
    return out


def expected_reason(test_id: str) -> str | None:
    for key, reason in EXPECTED_FAILURES.items():
        if test_id == key or (("[" not in key) and test_id.split("[")[0] == key):
            return reason
    return None


def main() -> int:
    tmp = tempfile.mkdtemp(prefix="putar-scipy-suite-")
    try:
        with open(os.path.join(SCIPY_DIR, "conftest.py"), encoding="utf-8") as fh:
            conftest = fh.read()
        with open(os.path.join(tmp, "conftest.py"), "w", encoding="utf-8") as fh:
            fh.write(conftest + CONFTEST_SHIM)
        for f in FILES:
            with open(os.path.join(TEST_DIR, f), encoding="utf-8") as fh:
                src = fh.read()
            with open(os.path.join(tmp, f), "w", encoding="utf-8") as fh:
                fh.write(rewrite(src))
        report = os.path.join(tmp, "report.xml")
        cmd = [
            sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
            "-W", "ignore::DeprecationWarning", "--continue-on-collection-errors",
            f"--junitxml={report}", *FILES,
        ]
        env = dict(os.environ)
        env.pop("SCIPY_ARRAY_API", None)
        proc = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True)
        if not os.path.exists(report):
            print(proc.stdout[-5000:], proc.stderr[-5000:])
            print("pytest produced no report")
            return 1
        tree = ET.parse(report)
        passed, failed, skipped = [], [], []
        for case in tree.iter("testcase"):
            cls = case.get("classname", "")
            file = cls.split(".")[-1] + ".py" if cls else "?"
            test_id = f"{file}::{case.get('name')}"
            if case.find("failure") is not None or case.find("error") is not None:
                node = case.find("failure") if case.find("failure") is not None else case.find("error")
                failed.append((test_id, (node.get("message") or "").splitlines()[0][:200] if node is not None else ""))
            elif case.find("skipped") is not None:
                skipped.append(test_id)
            else:
                passed.append(test_id)
        total = len(passed) + len(failed)
        unexpected = [(t, m) for t, m in failed if expected_reason(t) is None]
        expected = [(t, expected_reason(t)) for t, _ in failed if expected_reason(t) is not None]
        failed_ids = {t for t, _ in failed}
        stale = [
            k for k in EXPECTED_FAILURES
            if not any(t == k or t.split("[")[0] == k for t in failed_ids)
        ]
        rate = len(passed) / total if total else 0.0
        print(f"scipy {scipy.__version__} test files: {', '.join(FILES)}")
        for t, reason in expected:
            print(f"  expected failure: {t}  ({reason})")
        for t, msg in unexpected:
            print(f"  UNEXPECTED failure: {t}: {msg}")
        for k in stale:
            print(f"  listed as failing but passed (remove from EXPECTED_FAILURES): {k}")
        print(f"pass rate {100 * rate:.2f}% (need >= {100 * MIN_PASS_RATE:.0f}%)")
        ok = total > 0 and rate >= MIN_PASS_RATE and not unexpected and not stale
        # The plain closing line CI reads.
        print(f"scipy-suite: {len(passed)} passed, {len(failed)} failed, {len(skipped)} skipped")
        return 0 if ok else 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
