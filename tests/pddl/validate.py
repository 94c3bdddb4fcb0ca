#!/usr/bin/env python3
"""Validates exported AquaChat plans with unified-planning's sequential plan validator.

Usage: validate.py DIR [DIR ...]   each DIR holds domain.pddl, problem.pddl and plan.pddl, as
                                   `aquachat plan <dep> "<command>" --pddl DIR` writes them.
Prints one line per directory (VALID or INVALID with the reason) and exits 1 if any is
invalid, 2 if unified-planning is not installed (pip install unified-planning).
"""
import os
import sys

try:
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import PlanValidator, get_environment
    from unified_planning.engines import ValidationResultStatus
except ImportError:
    print("unified-planning is not installed: pip install unified-planning (.ci/test does)", file=sys.stderr)
    sys.exit(2)


def validate(directory):
    reader = PDDLReader()
    problem = reader.parse_problem(os.path.join(directory, "domain.pddl"), os.path.join(directory, "problem.pddl"))
    plan = reader.parse_plan(problem, os.path.join(directory, "plan.pddl"))
    with PlanValidator(problem_kind=problem.kind, plan_kind=plan.kind) as validator:
        result = validator.validate(problem, plan)
    return result.status == ValidationResultStatus.VALID, result


def main(dirs):
    get_environment().credits_stream = None
    if not dirs:
        print(__doc__, file=sys.stderr)
        return 2
    bad = 0
    for d in dirs:
        ok, result = validate(d)
        reason = "" if ok else f": {result.reason} {getattr(result, 'inapplicable_action', '') or ''}"
        print(f"{'VALID' if ok else 'INVALID'} {d}{reason}")
        bad += not ok
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
