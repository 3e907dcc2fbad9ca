"""examples/custom_controller.py as a user runs it: exit 0, prints where it wrote the plot, and that file
is a PNG that decodes to an image of a sensible size.

usage: check_example.py EXAMPLE SCRATCH_DIR   (the environment is the caller's: ctest removes PYTHONPATH)
The plot goes to a fresh folder under TEST_TMPDIR when set, else under SCRATCH_DIR: never a stale one.
"""
import os
import re
import struct
import subprocess
import sys
import tempfile
import zlib

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_problem(path):
    """None for a well-formed PNG (signature, IHDR first, every chunk's CRC, IEND last), else what is wrong."""
    with open(path, "rb") as f:
        data = f.read()
    if not data.startswith(PNG_SIGNATURE):
        return "no PNG signature"
    pos, chunks = len(PNG_SIGNATURE), []
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = data[pos + 8 + length:pos + 12 + length]
        if len(body) != length or len(crc) != 4:
            return f"chunk {kind!r} truncated"
        if struct.unpack(">I", crc)[0] != zlib.crc32(kind + body):
            return f"chunk {kind!r} has a bad CRC"
        chunks.append((kind, body))
        pos += 12 + length
    if not chunks or chunks[0][0] != b"IHDR" or chunks[-1][0] != b"IEND":
        return "does not start with IHDR and end with IEND"
    width, height = struct.unpack(">II", chunks[0][1][:8])
    if width < 200 or height < 200:
        return f"an image of {width} x {height} pixels"
    return None


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    example = argv[1]
    base = os.environ.get("TEST_TMPDIR") or argv[2]
    os.makedirs(base, exist_ok=True)
    out = tempfile.mkdtemp(prefix="custom_controller_", dir=base)
    r = subprocess.run(["/usr/bin/python3", example, "--out", out], capture_output=True, text=True)
    print(r.stdout)
    if r.returncode != 0:
        print(f"FAIL {example} exited {r.returncode}\n{r.stderr[-3000:]}")
        return 1
    m = re.search(r"^wrote (.+\.png)$", r.stdout, re.M)
    if not m:
        print("FAIL the example does not print 'wrote PATH.png'")
        return 1
    path = m.group(1)
    if not os.path.isfile(path) or os.path.dirname(os.path.realpath(path)) != os.path.realpath(out):
        print(f"FAIL {path}: not a file in {out}")
        return 1
    problem = png_problem(path)
    if problem:
        print(f"FAIL {path}: {problem}")
        return 1
    print(f"ok   {path} is a valid PNG")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
