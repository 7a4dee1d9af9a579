#!/usr/bin/python3
"""same_policy.py A B: are two policy folders' networks equal, parameter by parameter, bit for bit?"""
import sys, os, torch
a, b = sys.argv[1], sys.argv[2]
files = ['critics.pt'] + sorted(os.path.join(d, 'actor.pt') for d in os.listdir(a) if d.startswith('head-'))
ok = True
for f in files:
    pa = dict(torch.jit.load(os.path.join(a, f)).named_parameters())
    pb = dict(torch.jit.load(os.path.join(b, f)).named_parameters())
    same = pa.keys() == pb.keys() and all(torch.equal(pa[k], pb[k]) for k in pa)
    print(f, 'equal' if same else 'DIFFER', len(pa), 'tensors')
    ok &= same
sys.exit(0 if ok else 1)
