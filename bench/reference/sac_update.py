#!/usr/bin/python3
"""The reference for bench_learning: the same SAC update (and, with --cql K, the CQL(H) update with
K sampled actions of each kind) (B 256, 4 x 128 actor and twin critics,
Adam, soft target update, automatic temperature) and batch-1 actor inference in Debian's PyTorch,
written the plain way a PyTorch user would. Prints one JSON line with the timings."""
import argparse
import json
import math
import time

import torch
import torch.nn as nn


def mlp(i, o, hidden=128, layers=4):
    mods, d = [], i
    for _ in range(layers):
        mods += [nn.Linear(d, hidden), nn.ReLU()]
        d = hidden
    mods.append(nn.Linear(d, o))
    return nn.Sequential(*mods)


class Actor(nn.Module):
    def __init__(self, obs, act):
        super().__init__()
        self.net = mlp(obs, 2 * act)
        self.act = act

    def forward(self, s):
        mean, log_std = self.net(s).split(self.act, dim=1)
        return mean, log_std.clamp(-5, 2)

    def sample(self, s):
        mean, log_std = self(s)
        noise = torch.randn_like(mean)
        pre = mean + log_std.exp() * noise
        a = torch.tanh(pre)
        logp = (-0.5 * noise.pow(2) - log_std - 0.5 * math.log(2 * math.pi)).sum(1, keepdim=True)
        logp -= (2 * (math.log(2) - pre - nn.functional.softplus(-2 * pre))).sum(1, keepdim=True)
        return a, logp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--updates", type=int, default=200)
    ap.add_argument("--cql", type=int, default=0, help="CQL(H) with this many sampled actions of each kind")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    obs, act, b = 30, 3, 256
    actor = Actor(obs, act)
    q1, q2 = mlp(obs + act, 1), mlp(obs + act, 1)
    t1, t2 = mlp(obs + act, 1), mlp(obs + act, 1)
    t1.load_state_dict(q1.state_dict())
    t2.load_state_dict(q2.state_dict())
    log_alpha = torch.zeros(1, requires_grad=True)
    opt_a = torch.optim.Adam(actor.parameters(), lr=1e-4)
    opt_q = torch.optim.Adam(list(q1.parameters()) + list(q2.parameters()), lr=1e-4)
    opt_al = torch.optim.Adam([log_alpha], lr=1e-4)
    data = [torch.randn(b, obs), torch.rand(b, act) * 2 - 1, torch.randn(b, 1), torch.randn(b, obs), torch.zeros(b, 1)]

    def update():
        s, a, r, s2, d = data
        alpha = log_alpha.exp().detach()
        with torch.no_grad():
            a2, lp2 = actor.sample(s2)
            x2 = torch.cat([s2, a2], 1)
            backup = torch.min(t1(x2), t2(x2))
            y = r + 0.99 * (1 - d) * (backup if args.cql else backup - alpha * lp2)
        x = torch.cat([s, a], 1)
        q1d, q2d = q1(x), q2(x)
        lq = 0.5 * ((q1d - y).pow(2).mean() + (q2d - y).pow(2).mean())
        if args.cql:
            k = args.cql
            sk, s2k = s.repeat_interleave(k, 0), s2.repeat_interleave(k, 0)
            unif = torch.rand(b * k, act) * 2 - 1
            with torch.no_grad():
                an, lpn = actor.sample(sk)
                ann, lpnn = actor.sample(s2k)
            xs = torch.cat([torch.cat([sk, unif], 1), torch.cat([sk, an], 1), torch.cat([sk, ann], 1)], 0)
            dens = torch.cat([torch.full((b * k, 1), act * math.log(0.5)), lpn, lpnn], 0)
            for q, qd in ((q1, q1d), (q2, q2d)):
                cat = (q(xs) - dens).view(3, b, k).permute(1, 0, 2).reshape(b, 3 * k)
                lq = lq + 5.0 * (torch.logsumexp(cat, 1).mean() - qd.mean())
        opt_q.zero_grad()
        lq.backward()
        opt_q.step()
        pi, lp = actor.sample(s)
        xp = torch.cat([s, pi], 1)
        la = (alpha * lp - torch.min(q1(xp), q2(xp))).mean()
        opt_a.zero_grad()
        la.backward()
        opt_a.step()
        lal = -(log_alpha * (lp.detach() - 3)).mean()
        opt_al.zero_grad()
        lal.backward()
        opt_al.step()
        with torch.no_grad():
            for net, tgt in ((q1, t1), (q2, t2)):
                for p, tp in zip(net.parameters(), tgt.parameters()):
                    tp.mul_(0.99).add_(p, alpha=0.01)

    for _ in range(20):
        update()
    t0 = time.perf_counter()
    for _ in range(args.updates):
        update()
    upd = (time.perf_counter() - t0) / args.updates
    one = torch.randn(1, obs)
    with torch.no_grad():
        for _ in range(200):
            torch.tanh(actor(one)[0])
        t0 = time.perf_counter()
        n = 5000
        for _ in range(n):
            torch.tanh(actor(one)[0])
        inf = (time.perf_counter() - t0) / n
    print(json.dumps({"torch": torch.__version__, "threads": args.threads, "cql": args.cql,
                      "update_ms": 1e3 * upd, "inference_us": 1e6 * inf}))


if __name__ == "__main__":
    main()
