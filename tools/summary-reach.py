#!/usr/bin/env python3
"""The reach of the first tested genome's row (not a baseline's) of an `evonav test` summary.csv:
"share% [low, high]" (the 95% Wilson interval), or with --counts "reached of trials | share% [low, high]".
Usage: tools/summary-reach.py SUMMARY_CSV [--counts]"""
import csv
import sys


def main(path, counts):
    for r in csv.DictReader(open(path)):
        if r["grouping"] == "case" and r["kind"] not in ("wall_follow", "bug"):
            share = f'{float(r["share"]) * 100:.1f}% [{float(r["wilson_low"]) * 100:.1f}, ' \
                    f'{float(r["wilson_high"]) * 100:.1f}]'
            print(f'{r["reached"]} of {r["trials"]} | {share}' if counts else share)
            return
    raise SystemExit(f"{path}: no tested genome's row")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--counts"):
        raise SystemExit(__doc__)
    main(sys.argv[1], len(sys.argv) == 3)
