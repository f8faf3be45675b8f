#!/usr/bin/env bash
# Gradescope's setup script (their "Manual Docker configuration": an autograder zip holding
# setup.sh and run_autograder), for a Debian 12 base image. Put a clone of Glass in the zip as
# glass/ (or clone it here), with this file and run_autograder at the zip's top level, and set
# ASSIGNMENT in run_autograder. This installs what Glass needs (scripts/setup.sh, apt-get),
# installs Glass, and builds the assignment's grader once, so that grading a hand-in compiles
# only the student's file.
set -euo pipefail
cd /autograder/source
bash glass/scripts/setup.sh
bash ./run_autograder --setup-only
