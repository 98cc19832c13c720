#!/usr/bin/env python3
"""Checks that the tracked C++ files keep the project's style.

Two checks, each a ctest entry (label "style"):
  --format      clang-format (the root's .clang-format) would leave every file as it is;
  --columns N   no line is wider than N characters.
The files are those git tracks (*.cc, *.h, *.cpp) under the source folder, or, in a copy that is
not a git checkout, every such file outside build folders. Prints each file and line at fault and
the command that fixes it; exits 1 when one is at fault, 2 when the check could not run.
Usage: check_style.py [--source DIR] [--clang-format PATH] [--format] [--columns N] [FILE...]
(from the root: tools/check_style.py --format --columns 100)
"""
import argparse
import pathlib
import re
import shutil
import subprocess
import sys

SUFFIXES = (".cc", ".h", ".cpp")
# Files the project does not write; none are tracked today. Patterns match relative paths.
EXCLUDED = ()
# clang-format's style changes between major versions: the tree is formatted with this one
CLANG_FORMAT_MAJOR = 14
VIOLATION = re.compile(r"^(?P<path>.+?):(?P<line>\d+):\d+: (?:error|warning): ")


def tracked_files(source):
    """The C++ files git tracks, relative to source; None when source is not a git checkout."""
    try:
        out = subprocess.run(["git", "-C", str(source), "ls-files", "-z", "--"]
                             + ["*" + s for s in SUFFIXES],
                             check=True, capture_output=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return [pathlib.Path(p) for p in out.decode("utf-8").split("\0") if p]


def walked_files(source):
    files = []
    for path in sorted(source.rglob("*")):
        rel = path.relative_to(source)
        if path.suffix in SUFFIXES and path.is_file() and not any(
                part.startswith(("build", ".")) for part in rel.parts[:-1]):
            files.append(rel)
    return files


def excluded(rel):
    return any(rel.match(pattern) for pattern in EXCLUDED)


def clang_format_major(binary):
    out = subprocess.run([binary, "--version"], check=True, capture_output=True, text=True).stdout
    found = re.search(r"version (\d+)\.", out)
    return int(found.group(1)) if found else None


def format_faults(source, files, binary):
    """{file: [line, ...]} for the files clang-format would change."""
    faults = {}
    for start in range(0, len(files), 50):  # a bounded command line
        batch = [str(f) for f in files[start:start + 50]]
        result = subprocess.run([binary, "--dry-run", "-Werror", "--style=file"] + batch,
                                cwd=source, capture_output=True, text=True, errors="replace")
        for line in result.stderr.splitlines():
            found = VIOLATION.match(line)
            if found:
                faults.setdefault(found.group("path"), []).append(int(found.group("line")))
        if result.returncode != 0 and not any(f in faults for f in batch):
            raise RuntimeError(f"{binary} failed (exit {result.returncode}):\n{result.stderr}")
    return faults


def column_faults(source, files, limit):
    """[(file, line, width)] for the lines wider than limit characters."""
    faults = []
    for rel in files:
        text = (source / rel).read_text(encoding="utf-8", errors="replace")
        for number, line in enumerate(text.splitlines(), 1):
            if len(line) > limit:
                faults.append((rel, number, len(line)))
    return faults


def check_format(source, files, binary):
    if not binary:
        print("check_style: clang-format was not found; install it (Debian: clang-format, "
              f"version {CLANG_FORMAT_MAJOR}; ./dev.sh installs it) and configure again")
        return 2
    major = clang_format_major(binary)
    if major != CLANG_FORMAT_MAJOR:
        print(f"check_style: warning: {binary} is version {major}, the tree is formatted with "
              f"{CLANG_FORMAT_MAJOR}; other versions may differ")
    faults = format_faults(source, files, binary)
    for path in sorted(faults):
        lines = sorted(set(faults[path]))
        print(f"{path}: not clang-formatted at line(s) {', '.join(map(str, lines))}")
    named = " ".join(sorted(faults)) if len(faults) <= 10 else "FILE..."
    print(f"{len(faults)} of {len(files)} file(s) not clang-formatted", end="")
    print(f"; fix: cd {source} && clang-format -i {named}" if faults else "")
    return 1 if faults else 0


def check_columns(source, files, limit):
    faults = column_faults(source, files, limit)
    for rel, number, width in faults:
        print(f"{rel}:{number}: {width} columns, more than {limit}")
    print(f"{len(faults)} line(s) wider than {limit} columns in {len(files)} file(s)")
    return 1 if faults else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", type=pathlib.Path, default=pathlib.Path.cwd())
    parser.add_argument("--clang-format", dest="clang_format", default=None,
                        help="the binary; default: clang-format-14 or clang-format on PATH")
    parser.add_argument("--format", action="store_true", help="check clang-format's verdict")
    parser.add_argument("--columns", type=int, default=0, help="check the lines' width")
    parser.add_argument("files", nargs="*", type=pathlib.Path,
                        help="check only these (relative to --source); default: every tracked one")
    args = parser.parse_args()
    if not args.format and not args.columns:
        parser.error("name a check: --format, --columns N or both")
    if args.clang_format is None:
        args.clang_format = shutil.which("clang-format-14") or shutil.which("clang-format") or ""
    source = args.source.resolve()
    files = args.files or tracked_files(source)
    if files is None:
        files = walked_files(source)
    files = [f for f in files
             if f.suffix in SUFFIXES and not excluded(f) and (source / f).is_file()]
    status = 0
    if args.format:
        status = max(status, check_format(source, files, args.clang_format))
    if args.columns:
        status = max(status, check_columns(source, files, args.columns))
    return status


if __name__ == "__main__":
    sys.exit(main())
