#!/usr/bin/env python3
"""Tries an extreme value for every numeric key a stage's resolved config has (a developer tool for
the limits of docs/configuration.md, not part of `make test`).

For each key that --print-config shows with a number, runs the stage with --set KEY=VALUE for a
huge positive and a huge negative value (2e9 for integers, 1e12 otherwise) under a timeout, and
prints one tab-separated line per run: stage, override, exit status (or TIMEOUT, or a negative
signal number for a crash) and the first 200 characters of stderr. Every line should be a clear
one-line error (status 1) unless the value is legitimate (a seed).

  scripts/fuzz_numeric_keys.py MTAC_BINARY WORK_DIR STAGE -- STAGE_ARGS...
e.g.
  scripts/fuzz_numeric_keys.py build/mtac /tmp/w train-expert -- --config expert.yaml \\
      --profile smoke --quiet --out /tmp/w/p.h5 --force
"""
import re
import subprocess
import sys


def numeric_keys(command, cwd):
    out = subprocess.run(command + ["--print-config"], capture_output=True, text=True, cwd=cwd)
    stack, keys = [], []
    for line in out.stdout.splitlines():
        m = re.match(r"^( *)([A-Za-z_0-9]+):\s*(.*)$", line)
        if not m:
            continue
        depth = len(m.group(1)) // 2
        stack = stack[:depth] + [m.group(2)]
        if re.fullmatch(r"-?[0-9.eE+-]+", m.group(3)):
            keys.append((".".join(stack), m.group(3)))
    return keys


def main():
    binary, cwd, stage = sys.argv[1], sys.argv[2], sys.argv[3]
    args = sys.argv[sys.argv.index("--") + 1:]
    command = [binary, stage] + args
    for key, value in numeric_keys(command, cwd):
        integer = re.fullmatch(r"-?[0-9]+", value) is not None
        for extreme in (["2000000000", "-2000000000"] if integer else ["1e12", "-1e12"]):
            try:
                r = subprocess.run(["nice"] + command + ["--set", f"{key}={extreme}"],
                                   capture_output=True, text=True, timeout=6, cwd=cwd)
                status, err = str(r.returncode), r.stderr.strip().replace("\n", "\\n")
            except subprocess.TimeoutExpired:
                status, err = "TIMEOUT", ""
            print(f"{stage}\t{key}={extreme}\t{status}\t{err[:200]}", flush=True)


if __name__ == "__main__":
    main()
