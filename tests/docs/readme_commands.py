#!/usr/bin/env python3
"""Runs every shell block of README.md, in order, in one empty folder, and fails when one fails.

Usage: readme_commands.py README BUILD_DIR SOURCE_DIR

Then checks that the images of docs/ that docs/screenshots.txt says these commands make
("readme:") are made, at their size (check_screenshots.py).

A README block fenced as ```sh is run with bash (errexit, pipefail) from a temporary folder in
which build/ is the build tree and tests/ and models/ are the checkout's, unless the line before
it is "<!-- docs-test: not run: REASON -->". Every fenced block must say its language (sh, text,
json, python, r...), so that a new command cannot slip past unrun. The runs are made small by
the substitutions below, each one a size the README's own text allows (fewer runs, seeds,
replications, participants and steps); nothing else of a command is changed.
"""
import os
import re
import subprocess
import sys
import tempfile

import check_screenshots

NOT_RUN = re.compile(r"^<!-- docs-test: not run: (.+) -->$")

# (pattern, replacement), applied in order to each command line of a run block
SMALL = [
    (r"--runs \d+", "--runs 2"),
    (r"--seeds \d+", "--seeds 2"),
    (r"--replications \d+", "--replications 2"),
    (r"--participants 13\b", "--participants 3"),
    (r"--participants 6,9,13,20,30", "--participants 4,6"),
    (r"--step 5000", "--step 500"),
    (r"--benchmark_repetitions=\d+", "--benchmark_repetitions=1 --benchmark_min_time=0.001"),
]
# commands that simulate: their runs shortened to 1000 steps (demo-study's least), the MAE's
# tail to match
SIMULATING = re.compile(r"acrl-cli (batch|demo-study|power|sweep plan)\b")
SHORT_RUNS = " --steps 1000 --set maeTailSteps=500"


def blocks(readme_lines):
    """(first line number, language, reason not run or None, body lines) of each fenced block."""
    out, i = [], 0
    while i < len(readme_lines):
        line = readme_lines[i]
        if line.startswith("```"):
            lang = line[3:].strip()
            reason = None
            if i > 0:
                m = NOT_RUN.match(readme_lines[i - 1].strip())
                reason = m.group(1) if m else None
            body, j = [], i + 1
            while j < len(readme_lines) and not readme_lines[j].startswith("```"):
                body.append(readme_lines[j])
                j += 1
            if j == len(readme_lines):
                raise SystemExit(f"README.md:{i + 1}: a code block is not closed")
            out.append((i + 1, lang, reason, body))
            i = j + 1
        else:
            i += 1
    return out


def commands(body):
    """The block's commands, continuation lines joined, comments kept (bash drops them)."""
    out, current = [], ""
    for line in body:
        current += line
        if current.endswith("\\"):
            current = current[:-1] + " "
            continue
        if current.strip():
            out.append(current)
        current = ""
    return out


def small(command):
    code = command.split(" #", 1)[0]
    comment = command[len(code):]
    for pattern, replacement in SMALL:
        code = re.sub(pattern, replacement, code)
    if SIMULATING.search(code) and "--steps" not in code:
        code = code.rstrip() + SHORT_RUNS
    if "acrl-studio" in code and "--quit-after" not in code:
        code = code.rstrip() + " --quit-after 2"
    return code + comment


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    readme, build, source = sys.argv[1:]
    lines = open(readme, encoding="utf-8").read().split("\n")
    found = blocks(lines)
    unlabelled = [n for n, lang, _, _ in found if not lang]
    if unlabelled:
        raise SystemExit("README.md: blocks without a language (sh, text, json, ...) at lines " +
                         ", ".join(map(str, unlabelled)))
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    failures, ran, skipped = [], 0, 0
    with tempfile.TemporaryDirectory(prefix="acrl-readme-") as work:
        os.symlink(os.path.abspath(build), os.path.join(work, "build"))
        for name in ("tests", "models"):
            os.symlink(os.path.join(os.path.abspath(source), name), os.path.join(work, name))
        for number, lang, reason, body in found:
            if lang != "sh":
                continue
            if reason:
                print(f"README.md:{number}: not run: {reason}")
                skipped += 1
                continue
            script = "\n".join(small(c) for c in commands(body))
            print(f"README.md:{number}:\n{script}", flush=True)
            result = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=work,
                                    env=env, capture_output=True, text=True, timeout=540)
            ran += 1
            if result.returncode != 0:
                failures.append(number)
                print(f"README.md:{number}: FAILED with exit code {result.returncode}\n"
                      f"--- stderr (last 40 lines):\n" +
                      "\n".join(result.stderr.splitlines()[-40:]), flush=True)
        # the images of docs/ that these commands make (docs/screenshots.txt, "readme:")
        shots = check_screenshots.check(os.path.join(source, "docs", "screenshots.txt"),
                                        os.path.join(source, "docs"), "readme", work)
    print(f"{ran} blocks run, {skipped} not run, {len(failures)} failed")
    for problem in shots:
        print(problem)
    if failures:
        raise SystemExit("README.md blocks that fail: lines " + ", ".join(map(str, failures)))
    if shots:
        raise SystemExit(f"{len(shots)} screenshot problem(s)")


if __name__ == "__main__":
    main()
