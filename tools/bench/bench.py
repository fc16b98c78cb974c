#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only (lammps-cement, see LICENSE)
"""Read LAMMPS logs of tools/bench/*.in and write the cost tables of doc/benchmarks.md.

Each run in a log is preceded by a line "BENCH <name>"; the Section lines of LAMMPS's timing
breakdown that follow it (Pair, Bond, Modify, ...) are collected per name. Ratios are formed
repetition by repetition (same run, neighbouring in time), then the median and the spread
(min..max) over the repetitions are reported.
"""
import re
import statistics
import sys


def sections(logfile):
    """[(name, {section: avg time})] in the order of the runs."""
    runs, name = [], None
    with open(logfile) as fh:
        for line in fh:
            m = re.match(r'^BENCH (\S+)', line)
            if m:
                name = m.group(1)
                runs.append((name, {}))
                continue
            m = re.match(r'^(Pair|Bond|Neigh|Comm|Output|Modify|Other)\s+\|\s*(\S+)\s*\|\s*(\S+)', line)
            if m and runs and name:
                runs[-1][1][m.group(1)] = float(m.group(3))    # avg over ranks
            m = re.match(r'^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms', line)
            if m and runs and name:
                runs[-1][1]['Loop'] = float(m.group(1))
                runs[-1][1]['steps'] = int(m.group(3))
    return runs


def by_rep(runs):
    """list of {name: times} per repetition (a repetition ends when a name comes back)."""
    reps, cur = [], {}
    for name, t in runs:
        if name in cur:
            reps.append(cur)
            cur = {}
        cur[name] = t
    if cur:
        reps.append(cur)
    return reps


def ratio_table(logfile, section, ref, names, net=None, per=None, label=None):
    reps = by_rep(sections(logfile))
    rows = []
    def val(r, n):
        v = r[n][section]
        if net:
            v -= r[net][section]
        return v
    for n in names:
        ratios = [val(r, n) / val(r, ref) for r in reps if n in r and ref in r and val(r, ref) > 0]
        times = [val(r, n) for r in reps if n in r]
        if not ratios:
            continue
        steps = reps[0][n]['steps']
        cost = statistics.median(times) / steps / per * 1e9 if per else float('nan')
        rows.append((n, statistics.median(ratios), min(ratios), max(ratios), len(ratios), cost))
    out = ['| %s | %s time / %s (median) | spread (min .. max) | repetitions | ns per %s |'
           % (label or 'style', section, ref, 'item' if not per else 'evaluation'),
           '|---|---|---|---|---|']
    for n, med, lo, hi, k, cost in rows:
        out.append('| %s | %.3f | %.3f .. %.3f | %d | %.1f |' % (n, med, lo, hi, k, cost))
    return '\n'.join(out)


if __name__ == '__main__':
    # bench.py LOG SECTION REF PER NET NAME...   (PER = evaluations per step, NET = '-' or a name)
    log, section, ref, per, net = sys.argv[1:6]
    print(ratio_table(log, section, ref, sys.argv[6:], net=None if net == '-' else net,
                      per=float(per)))
