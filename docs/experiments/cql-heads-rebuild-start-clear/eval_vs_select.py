#!/usr/bin/python3
"""Training's evaluation rows of the lower-rate branch (cql-heads-checkpoints) beside `select`'s flights of the
same snapshots over the same 100 validation tasks, and beside `select` built to value each head's
raw action (the one-line change in README.md). Run from this folder."""
import csv, gzip, statistics

rows = {r['updates']: r for r in csv.DictReader(open('../cql-heads-checkpoints/heads-anneal.eval.csv'))}

def flown(name):
    e = list(csv.DictReader(gzip.open(name, 'rt')))
    count = lambda s: sum(x['status'] == s for x in e)
    return e, (count('success'), count('collision'), count('timeout'),
               statistics.mean(float(x['path_length_m']) for x in e),
               statistics.mean(float(x['min_clearance_m']) for x in e))

print('checkpoint | eval.csv | select | select valuing raw actions | episodes that differ')
for k in (105, 110, 115, 120):
    r = rows[str(k * 1000)]
    row = (int(r['successes']), int(r['collisions']), int(r['timeouts']),
           float(r['mean_path_m']), float(r['mean_min_clearance_m']))
    se, s = flown(f'val100-anneal_{k}k-select.episodes.csv.gz')
    re, w = flown(f'val100-anneal_{k}k-raw-valued.episodes.csv.gz')
    differ = sum(a['path_length_m'] != b['path_length_m'] for a, b in zip(se, re))
    fmt = lambda t: '%d/%d/%d %.3f %.3f' % t
    print(f'{k}k | {fmt(row)} | {fmt(s)} | {fmt(w)} | {differ}')
