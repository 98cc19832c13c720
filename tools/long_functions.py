#!/usr/bin/env python3
"""Lists the functions longer than a limit in C++ files of the given folders.

A function here is a definition that opens at column 0 (the project's clang-format style puts
every out-of-class definition there) and ends at the next line holding only "}" at column 0.
Usage: long_functions.py [--max N] DIR... ; exits 1 when one is longer than N lines (default 80).
"""
import argparse
import pathlib
import re
import sys

NOT_FUNCTION = re.compile(r"^(namespace|class|struct|enum|union|extern|template\s*<[^>]*>\s*(class|struct))\b")


def long_functions(path, limit):
    lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    found = []
    start = None  # first line of the definition being read
    in_body = False
    for number, line in enumerate(lines, 1):
        if in_body:
            if line.rstrip() == "}":
                length = number - start + 1
                if length > limit:
                    found.append((length, start, lines[start - 1].strip()))
                start, in_body = None, False
            continue
        if start is None:
            top_level = line and not line[0].isspace() and line[0] not in "#/}*"
            if not top_level or NOT_FUNCTION.match(line) or "(" not in line:
                continue
            start = number
        # reading a signature (perhaps over several lines, with an initializer list)
        stripped = line.rstrip()
        if stripped.endswith(";") or stripped.endswith("}"):
            start = None  # a declaration, or a one-line definition
        elif stripped.endswith("{"):
            in_body = True
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=80)
    parser.add_argument("dirs", nargs="+")
    args = parser.parse_args()
    bad = 0
    for folder in args.dirs:
        for path in sorted(pathlib.Path(folder).rglob("*")):
            if path.suffix not in (".cc", ".cpp", ".h"):
                continue
            for length, start, head in long_functions(path, args.max):
                print(f"{path}:{start}: {length} lines: {head}")
                bad += 1
    print(f"{bad} function(s) longer than {args.max} lines")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
