#!/usr/bin/env python3
"""The grader refuses a hidden seed file it should not use, before it grades (tests/course.cmake):
one without a number, and, run as root (the student's code then runs as nobody), one other users
may read. Each must exit 2, naming the file and what is wrong, and write no results.json.

  check_seed_file.py GRADER WORKDIR
"""
import os
import shutil
import subprocess
import sys

grader, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
cases = [("empty", "", 0o600, "no hidden seed there"), ("words", "seven\n", 0o600, "'seven' is not a hidden seed"),
         ("trailing", "12x\n", 0o600, "'12x' is not a hidden seed"), ("negative", "-5\n", 0o600, "'-5' is not a hidden seed")]
if os.geteuid() == 0:
    cases.append(("readable", "0x1234\n", 0o644, "other users may read it (mode 0644)"))
problems = []
for name, text, mode, says in cases:
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    os.chmod(path, mode)
    results = os.path.join(work, name + ".json")
    run = subprocess.run([grader, "--hidden-seed-file", path, "--json", results, "--out", os.path.join(work, "out")],
                         capture_output=True, text=True, timeout=120)
    if run.returncode != 2 or path not in run.stderr or says not in run.stderr:
        problems.append(f"{name}: exit {run.returncode}, stderr {run.stderr!r}; want exit 2 naming {path}: {says}")
    if os.path.exists(results):
        problems.append(f"{name}: the grader wrote {results} before refusing its seed file")
for p in problems:
    print("check_seed_file: " + p, file=sys.stderr)
print(f"check_seed_file: {len(cases) - len(problems)} of {len(cases)} bad seed files refused")
sys.exit(1 if problems else 0)
