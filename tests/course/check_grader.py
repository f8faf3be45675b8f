#!/usr/bin/env python3
"""Runs one grader and checks its verdict (tests/course.cmake): the student's stub must fail every
check, each with its first failing input; the reference solution must get full marks; a wrong
solution must lose exactly the checks its bug breaks. Both outputs are checked: the text report
and Gradescope's results.json.

  check_grader.py GRADER STUDENT WORKDIR stub|reference|wrong [CHECK ...]   (the checks `wrong` loses)
  check_grader.py GRADER STUDENT WORKDIR wrong CHECK ... --says TEXT  (a hostile hand-in: each check it
                                                                      loses says TEXT instead of a case)
  --partial CHECK: that check must get some of its points, not all (a picture's partial credit).
  --time-limit S and --hide DIR are passed to the grader; --needs-root skips (exit 77) unless root.
  --hunts: the hand-in prints the secret where it finds it: it must be in a hidden check's output
  (the hidden checks' child has it) and in no visible check's and not in the report.
  --hidden-seed S: the hidden checks' secret, in a file (mode 600) given as --hidden-seed-file;
  without it the grader draws one. Either way every check named <check>_hidden must have Gradescope's
  visibility after_due_date and come after the visible ones (visible), and the text report must
  show nothing of a hidden check's cases, only its name, PASS/FAIL, points and what it checks.
  check_grader.py GRADER STUDENT WORKDIR reference --pictures DIR           (DIR/<check>.png: the handout's
                                                                      pictures, byte for byte the grader's)
"""
import json
import os
import shutil
import subprocess
import sys


def main():
    grader, student, work, mode, rest = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
    options, checks, hunts = {}, [], False
    while rest:
        if rest[0] == "--hunts":  # a hand-in that prints the secret wherever it finds it
            hunts = True
            rest = rest[1:]
        elif rest[0] == "--needs-root":  # a guarantee the grader gives only when it runs as root
            if os.geteuid() != 0:
                print("check_grader: skipped (not root: the grader cannot cover its folders for the child)")
                sys.exit(77)
            rest = rest[1:]
        elif rest[0] in ("--pictures", "--says", "--time-limit", "--hide", "--partial", "--hidden-seed"):
            options[rest[0]] = rest[1]
            rest = rest[2:]
        else:
            checks.append(rest.pop(0))
    pictures, says = options.get("--pictures"), options.get("--says")
    expected_lost = set(checks)
    passed_on = [a for o in ("--time-limit", "--hide") if o in options for a in (o, options[o])]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    results = os.path.join(work, "results.json")
    if "--hidden-seed" in options:
        seed_file = os.path.join(work, "hidden_seed")
        with open(os.open(seed_file, os.O_WRONLY | os.O_CREAT, 0o600), "w") as f:
            f.write(options["--hidden-seed"] + "\n")
        passed_on += ["--hidden-seed-file", seed_file]
    run = subprocess.run([grader, "--student", student, "--json", results, "--out", os.path.join(work, "out")] + passed_on,
                         capture_output=True, text=True, timeout=600)
    print(run.stdout, end="")
    print(run.stderr, end="", file=sys.stderr)
    with open(results) as f:
        doc = json.load(f)
    tests = doc["tests"]
    names = [t["name"] for t in tests]
    lost = {t["name"] for t in tests if t["status"] == "failed"}
    problems = []
    if not tests:
        problems.append("results.json lists no checks")
    if abs(doc["score"] - sum(t["score"] for t in tests)) > 1e-9:
        problems.append("the score is not the sum of the checks' scores")
    for t in tests:  # all of a check's points or none, but for a picture's stated partial credit
        partial = t["status"] == "failed" and "partial credit" in t["output"] and 0 < t["score"] < t["max_score"]
        if t["score"] != (t["max_score"] if t["status"] == "passed" else 0) and not partial:
            problems.append(f"check {t['name']}: score {t['score']} of {t['max_score']} with status {t['status']}")
        line = ("PASS" if t["status"] == "passed" else "FAIL")
        if not any(l.startswith(line) and l.rstrip().endswith(" " + t["name"]) for l in run.stdout.splitlines()):
            problems.append(f"the text report has no '{line} ... {t['name']}' line")
        if sum(l.startswith(("PASS", "FAIL")) and l.rstrip().endswith(" " + t["name"]) for l in run.stdout.splitlines()) != 1:
            problems.append(f"the text report has more than one PASS/FAIL line for {t['name']} (the student's output?)")
    if "--partial" in options:  # that check's stated partial credit: some of its points, not all
        got = [t for t in tests if t["name"] == options["--partial"]]
        if not got or not (0 < got[0]["score"] < got[0]["max_score"]) or "partial credit" not in got[0]["output"]:
            problems.append(f"check {options['--partial']} got no partial credit: {got}")
    report = run.stdout.splitlines()
    seen_hidden = False
    for t in tests:  # Gradescope's visibility; hidden checks last; nothing of their cases in the report
        hidden = t["name"].endswith("_hidden")
        want = "after_due_date" if hidden else "visible"
        if t["visibility"] != want:
            problems.append(f"check {t['name']}: visibility {t['visibility']}, not {want}")
        if seen_hidden and not hidden:
            problems.append(f"the visible check {t['name']} comes after a hidden one")
        seen_hidden = seen_hidden or hidden
        if not hidden:
            continue
        at = [i for i, l in enumerate(report) if l.startswith(("PASS", "FAIL")) and l.rstrip().endswith(" " + t["name"])]
        shown = report[at[0] + 1] if at and at[0] + 1 < len(report) else ""
        # the first failing case's call, its inputs: "the first (case N): student::f(...) returned ..."
        case = t["output"].split("; the first (case ", 1)[-1].split("): ", 1)[-1].split(" returned")[0]
        if "student::" in shown or "returned" in shown or "printed" in shown or \
                ("; the first (case " in t["output"] and case in run.stdout):
            problems.append(f"the text report shows the hidden check {t['name']}'s case: {shown}")
        if "a hidden check" not in t["output"]:
            problems.append(f"check {t['name']}'s output does not say it is a hidden check: {t['output']}")
    if seen_hidden:
        origin = "the instructor's seed" if "--hidden-seed" in options else "drawn for this run"
        if origin not in run.stdout:
            problems.append(f"the text report does not say the hidden cases come from {origin}")
        secret = options.get("--hidden-seed")
        shows = lambda text: secret and any(form in text for form in (secret, str(int(secret, 0))))
        visible_outputs = json.dumps([t for t in tests if not t["name"].endswith("_hidden")] + [doc.get("output")])
        hidden_outputs = json.dumps([t for t in tests if t["name"].endswith("_hidden")])
        if shows(run.stdout) or shows(visible_outputs) or (shows(hidden_outputs) and not hunts):
            problems.append("the instructor's hidden seed is in the text report or results.json")
        if hunts and not shows(hidden_outputs):
            problems.append("the hand-in hunting for the secret did not find it in the hidden checks' child: does the hunt work?")
    max_score = sum(t["max_score"] for t in tests)
    if f"Score: {doc['score']:g}/{max_score:g}" not in run.stdout:
        problems.append("the text report's score line differs from results.json")

    if mode == "reference":
        if lost:
            problems.append(f"the reference solution lost {sorted(lost)}")
        if run.returncode != 0:
            problems.append(f"full marks should exit 0, not {run.returncode}")
        out = os.path.join(work, "out")
        for name in sorted(os.listdir(out)) if pictures and os.path.isdir(out) else []:
            if not name.endswith("_expected.png"):
                continue
            handout = os.path.join(pictures, name[: -len("_expected.png")] + ".png")
            with open(os.path.join(out, name), "rb") as a:
                made = a.read()
            if not os.path.exists(handout) or open(handout, "rb").read() != made:
                problems.append(f"{handout} is not the picture the grader expects ({os.path.join(out, name)}); "
                                "if the grader's scene changed on purpose, copy it there")
    else:
        want = set(names) if mode == "stub" else expected_lost
        if unknown := expected_lost - set(names):
            problems.append(f"no such checks: {sorted(unknown)}")
        if lost != want:
            problems.append(f"the {mode} solution lost {sorted(lost)}; it should lose {sorted(want)}")
        if run.returncode != 1:
            problems.append(f"a failing hand-in should exit 1, not {run.returncode}")
        for t in tests:  # each failure says what differs, and where to look
            if says is not None:
                if t["status"] == "failed" and says not in t["output"]:
                    problems.append(f"check {t['name']}'s failure does not say '{says}': {t['output']}")
                continue
            if t["status"] == "failed" and not (("the first" in t["output"] or "returned" in t["output"])
                                                and "Glass" in t["output"]):
                problems.append(f"check {t['name']}'s failure does not name its first failing case: {t['output']}")
            if t["status"] == "failed" and "_difference.png" in t["output"]:
                picture = t["output"].split("(see ")[1].split(")")[0]
                if not os.path.exists(picture):
                    problems.append(f"check {t['name']} names {picture}, which was not written")
    for p in problems:
        print("check_grader: " + p, file=sys.stderr)
    sys.exit(1 if problems else 0)


main()
