"""The set-up's promise: /usr/bin/python3 imports tiltwing with no PYTHONPATH, and gets this build's module.

ctest runs it with PYTHONPATH removed (tests/python/CMakeLists.txt), from a folder without the package.
It fails when scripts/link-python.sh (run by scripts/build.sh) has not pointed the interpreter at this
build, or when another checkout's build is the one imported.

usage: check_import.py BUILD_PYTHON_DIR
"""
import os
import sys

HINT = "run scripts/build.sh (or scripts/link-python.sh) in this checkout to set the import up"


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    if os.environ.get("PYTHONPATH"):
        print(f"FAIL PYTHONPATH is set ({os.environ['PYTHONPATH']}): this test must run without it")
        return 1
    want = os.path.realpath(argv[1])
    try:
        import tiltwing
    except ImportError as e:
        print(f"FAIL import tiltwing without PYTHONPATH: {e}; {HINT}")
        return 1
    got = os.path.realpath(os.path.dirname(tiltwing.__file__))
    if os.path.dirname(got) != want:
        print(f"FAIL imported {got}, not this build's {want}/tiltwing; {HINT}")
        return 1
    tiltwing.load_scenario  # the extension itself, not only __init__.py
    print(f"ok   import tiltwing -> {got}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
