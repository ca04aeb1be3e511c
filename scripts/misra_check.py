#!/usr/bin/env python3
"""misra_check.py - cppcheck's MISRA C:2012 addon over the firmware and its HAL.

Runs cppcheck (with --addon=misra, no rule texts: findings carry rule numbers
only) over firmware/ and hal/ (not hal/f28335/target, which needs TI's
compiler keywords), counts the findings by rule and category, and fails
when a mandatory or required rule has a finding and no deviation in
docs/misra.md. Advisory findings are counted, never fatal.

  scripts/misra_check.py               the check (exit 0 clean, 1 on an undeviated finding)
  scripts/misra_check.py --list        also print every finding
  scripts/misra_check.py --self-test   the check must fail on a planted required finding

Exit status 77: cppcheck is not installed (scripts/nsnt.sh setup installs it).
"""
import argparse
import collections
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEVIATIONS = ROOT / "docs" / "misra.md"

# What cppcheck reads: the sources of the core and of every HAL part that
# builds with a standard C compiler; the headers come in through the include path.
SOURCES = ["firmware/src", "hal/can/codec/src", "hal/can/link/src", "hal/host", "hal/f28335/src"]
INCLUDES = ["firmware/include", "hal/can/codec/include", "hal/can/link/include", "hal/host/include",
            "hal/f28335/include"]

# The categories of MISRA C:2012 (with amendments 1 and 2) for the rules that
# are not "required"; every other rule is required.
MANDATORY = {"9.1", "12.5", "13.6", "17.3", "17.4", "17.6", "19.1", "21.13", "21.17", "21.18", "21.19",
             "21.20", "22.2", "22.4", "22.5", "22.6"}
ADVISORY = {"1.2", "2.3", "2.4", "2.5", "2.6", "2.7", "4.2", "5.9", "8.7", "8.9", "8.11", "8.13", "10.5",
            "11.4", "11.5", "12.1", "12.3", "12.4", "13.3", "13.4", "15.1", "15.4", "15.5", "17.5", "17.8",
            "18.4", "18.5", "19.2", "20.1", "20.5", "20.10", "21.12"}

FINDING = re.compile(r"^(?P<file>[^:\n]+):(?P<line>\d+):(?P<col>\d+): misra-c2012-(?P<rule>\d+\.\d+)$")
# A deviation is a row of docs/misra.md's table whose first cell is a rule number.
DEVIATION_ROW = re.compile(r"^\|\s*(?P<rule>\d+\.\d+)\s*\|")

PLANTED = """/* A planted violation of required rule 15.6 (an if without braces). */
int planted(int x);
int planted(int x)
{
    if (x > 0)
        return 1;
    return 0;
}
"""


def category(rule):
    """Returns the rule's category: mandatory, required or advisory."""
    if rule in MANDATORY:
        return "mandatory"
    if rule in ADVISORY:
        return "advisory"
    return "required"


def rule_key(rule):
    """Returns a sort key that orders 10.4 after 8.6."""
    return tuple(int(part) for part in rule.split("."))


def deviated_rules(path):
    """Returns the rule numbers deviated in path's table."""
    if not path.exists():
        sys.exit(f"misra_check: {path} not found (the deviation list)")
    rules = set()
    for line in path.read_text(encoding="utf-8").splitlines():
        m = DEVIATION_ROW.match(line)
        if m:
            rules.add(m.group("rule"))
    return rules


def run_cppcheck(cppcheck, sources, includes, cwd):
    """Returns the MISRA findings of cppcheck over sources as (file, line, rule) tuples."""
    with tempfile.TemporaryDirectory(prefix="nsnt-misra-") as build_dir:
        cmd = [cppcheck, "--addon=misra", "--std=c99", "--language=c", "--platform=unix64", "--quiet",
               f"--cppcheck-build-dir={build_dir}", "--template={file}:{line}:{column}: {id}"]
        cmd += [f"-I{inc}" for inc in includes] + list(sources)
        proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, check=False)
    findings = []
    other = []
    for line in (proc.stdout + proc.stderr).splitlines():
        m = FINDING.match(line.strip())
        if m:
            findings.append((m.group("file"), int(m.group("line")), m.group("rule")))
        elif line.strip():
            other.append(line)
    if proc.returncode != 0:
        print("\n".join(other), file=sys.stderr)
        sys.exit(f"misra_check: cppcheck failed (exit {proc.returncode})")
    if other:
        # cppcheck's own diagnostics (not MISRA): shown, not counted.
        print("cppcheck also said:\n  " + "\n  ".join(other))
    return sorted(set(findings))


def report(findings, deviations, list_all):
    """Prints the counts by rule; returns the undeviated mandatory and required findings."""
    by_rule = collections.defaultdict(list)
    for f in findings:
        by_rule[f[2]].append(f)
    failing = []
    totals = collections.Counter()
    print(f"{'rule':>6}  {'category':9}  {'findings':>8}  status")
    for rule in sorted(by_rule, key=rule_key):
        cat = category(rule)
        n = len(by_rule[rule])
        totals[cat] += n
        if cat == "advisory":
            status = "counted"
        elif rule in deviations:
            status = "deviation (docs/misra.md)"
        else:
            status = "NOT DEVIATED"
            failing += by_rule[rule]
        print(f"{rule:>6}  {cat:9}  {n:8d}  {status}")
        if list_all:
            for file, line, _ in by_rule[rule]:
                print(f"          {file}:{line}")
    print(f"total: {totals['mandatory']} mandatory, {totals['required']} required, "
          f"{totals['advisory']} advisory findings")
    unused = sorted((r for r in deviations if r not in by_rule), key=rule_key)
    if unused:
        print("deviations without a finding (remove them from docs/misra.md): " + ", ".join(unused))
    for file, line, rule in failing:
        print(f"{file}:{line}: MISRA C:2012 rule {rule} ({category(rule)}) has no deviation in docs/misra.md")
    return failing


def self_test(cppcheck):
    """Returns 0 when the check finds a planted required finding that is not deviated."""
    with tempfile.TemporaryDirectory(prefix="nsnt-misra-planted-") as tmp:
        src = pathlib.Path(tmp) / "planted.c"
        src.write_text(PLANTED, encoding="utf-8")
        findings = run_cppcheck(cppcheck, [str(src)], [], tmp)
    failing = report(findings, deviated_rules(DEVIATIONS), False)
    if any(rule == "15.6" for _, _, rule in failing):
        print("misra_check self-test: the planted rule 15.6 finding fails the check, as it must")
        return 0
    print("misra_check self-test: FAILED: the planted rule 15.6 finding did not fail the check")
    return 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--list", action="store_true", help="print every finding under its rule")
    parser.add_argument("--self-test", action="store_true", help="check that a planted finding fails the check")
    parser.add_argument("--cppcheck", default="cppcheck", help="the cppcheck program (default: from PATH)")
    args = parser.parse_args()
    cppcheck = shutil.which(args.cppcheck)
    if cppcheck is None:
        print(f"SKIPPED: {args.cppcheck} is not installed (scripts/nsnt.sh setup installs it)")
        return 77
    if args.self_test:
        return self_test(cppcheck)
    version = subprocess.run([cppcheck, "--version"], capture_output=True, text=True, check=False).stdout.strip()
    print(f"{version}, MISRA C:2012 addon, over {', '.join(SOURCES)}")
    findings = run_cppcheck(cppcheck, SOURCES, INCLUDES, ROOT)
    failing = report(findings, deviated_rules(DEVIATIONS), args.list)
    return 1 if failing else 0


if __name__ == "__main__":
    sys.exit(main())
