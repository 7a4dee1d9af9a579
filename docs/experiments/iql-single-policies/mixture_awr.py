"""Prototype: advantage-weighted regression with a Gaussian-mixture actor on IQL's
fixed critics and value (a train-cql IQL checkpoint), exported as two TorchScript policies for
auvnav's torchscript controller: OUT_weight.pt flies the mean of the most probable component,
OUT_q.pt the component mean the critics value most. Not the framework's trainer (Debian's
PyTorch, one thread): a check of whether a mixture keeps pid_apf's and sac's ways of flying
apart. Decisions are grouped as train-cql groups them (5 steps: the first observation, the last
next observation, the mean action); the weights are IQL's, min(exp(T (min Q_target - V)), 100).

usage: mixture_awr.py --data H5 --checkpoint DIR --components K [--temperature T] --out STEM"""
import argparse, json, math, time

import h5py
import numpy as np
import torch

p = argparse.ArgumentParser()
p.add_argument("--data", required=True)
p.add_argument("--checkpoint", required=True)
p.add_argument("--components", type=int, default=2)
p.add_argument("--temperature", type=float, default=10.0)
p.add_argument("--updates", type=int, default=100000)
p.add_argument("--seed", type=int, default=1)
p.add_argument("--average", type=float, default=2e-4)
p.add_argument("--out", required=True)
args = p.parse_args()
torch.set_num_threads(1)
torch.manual_seed(args.seed)
rng = np.random.default_rng(args.seed)

f = h5py.File(args.data, "r")
first, steps = f["episodes/first"][:], f["episodes/steps"][:]
R = 5
starts, counts = [], []
for e0, n in zip(first, steps):
    s = np.arange(0, n, R)
    starts.append(e0 + s)
    counts.append(np.minimum(R, n - s))
starts, counts = np.concatenate(starts), np.concatenate(counts)
last = starts + counts - 1
obs_all = f["observations"][:]
act_all = f["actions"][:].astype(np.float64)
obs = torch.from_numpy(obs_all[starts])
csum = np.concatenate([np.zeros((1, 3)), np.cumsum(act_all, 0)])
act = torch.from_numpy(((csum[starts + counts] - csum[starts]) / counts[:, None]).astype(np.float32))
del obs_all, act_all, csum
print("decisions", len(starts), flush=True)


def mlp(ck, name):
    m = torch.jit.load(ck + "/" + name)
    return [(getattr(m, f"w{l}"), getattr(m, f"b{l}")) for l in range(5)]


def run(layers, x):
    if x.dim() == 2:
        x = x.unsqueeze(0).expand(layers[0][0].size(0), -1, -1)
    for i, (w, b) in enumerate(layers):
        x = torch.baddbmm(b, x, w)
        if i + 1 < len(layers):
            x = torch.relu(x)
    return x


critics, value = mlp(args.checkpoint, "critics_target.pt"), mlp(args.checkpoint, "value.pt")
with torch.no_grad():
    adv = torch.empty(len(starts))
    for i in range(0, len(starts), 65536):
        o, a = obs[i:i + 65536], act[i:i + 65536]
        q = run(critics, torch.cat([o, a], 1)).min(0).values.view(-1)
        adv[i:i + 65536] = q - run(value, o).view(-1)
weights = (adv * args.temperature).exp().clamp(max=100.0)
print("weights: mean %.3f, at cap %.3f" % (weights.mean(), (weights >= 100).float().mean()), flush=True)

K, A = args.components, 3


class Mixture(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.k, self.a = K, A
        layers, n = [], 30
        for _ in range(4):
            layers += [torch.nn.Linear(n, 128), torch.nn.ReLU()]
            n = 128
        self.body = torch.nn.Sequential(*layers)
        self.head = torch.nn.Linear(128, K * (2 * A + 1))

    def parts(self, o):
        K, A = self.k, self.a
        h = self.head(self.body(o))
        logits = h[:, :K]
        mean = h[:, K:K + K * A].reshape(-1, K, A)
        log_std = h[:, K + K * A:].reshape(-1, K, A).clamp(-5.0, 2.0)
        return logits, mean, log_std

    def log_prob(self, o, a):
        logits, mean, log_std = self.parts(o)
        a = a.clamp(-1 + 1e-4, 1 - 1e-4)
        pre = torch.atanh(a).unsqueeze(1)
        z = (pre - mean) * torch.exp(-log_std)
        comp = (-0.5 * z.pow(2) - log_std - 0.5 * math.log(2 * math.pi)).sum(2)
        return torch.logsumexp(torch.log_softmax(logits, 1) + comp, 1) - torch.log1p(-a.pow(2)).sum(1)


actor = Mixture()
averaged = Mixture()
averaged.load_state_dict(actor.state_dict())
opt = torch.optim.Adam(actor.parameters(), lr=3e-4)
n = len(starts)
t0 = time.time()
for u in range(1, args.updates + 1):
    idx = torch.from_numpy(rng.integers(0, n, 256))
    loss = -(weights[idx] * actor.log_prob(obs[idx], act[idx])).mean()
    opt.zero_grad()
    loss.backward()
    opt.step()
    with torch.no_grad():
        for pa, pb in zip(averaged.parameters(), actor.parameters()):
            pa.mul_(1 - args.average).add_(pb, alpha=args.average)
    if u % 10000 == 0:
        print("update %d loss %.3f (%.0f s)" % (u, loss.item(), time.time() - t0), flush=True)


torch.save(averaged.state_dict(), args.out + "_mixture.pt")


class Greedy(torch.nn.Module):
    """The mean of one component: the most probable, or the one the critics value most."""

    def __init__(self, mix, critic_layers, by_q: bool):
        super().__init__()
        self.mix = mix
        self.by_q = by_q
        for l, (w, b) in enumerate(critic_layers):
            self.register_buffer("w%d" % l, w.detach().clone())
            self.register_buffer("b%d" % l, b.detach().clone())
        self.observation_layout = "auvnav-paper"
        self.observation_version = 1
        self.observation_width = 30
        self.action_repeat = 5

    def forward(self, o: torch.Tensor) -> torch.Tensor:
        logits, mean, log_std = self.mix.parts(o)
        means = torch.tanh(mean)  # [B, K, A]
        if self.by_q:
            b, k = means.size(0), means.size(1)
            x = torch.cat([o.unsqueeze(1).expand(b, k, o.size(1)), means], 2).reshape(b * k, -1)
            e = self.w0.size(0)
            x = torch.relu(torch.baddbmm(self.b0, x.unsqueeze(0).expand(e, b * k, x.size(1)), self.w0))
            x = torch.relu(torch.baddbmm(self.b1, x, self.w1))
            x = torch.relu(torch.baddbmm(self.b2, x, self.w2))
            x = torch.relu(torch.baddbmm(self.b3, x, self.w3))
            x = torch.baddbmm(self.b4, x, self.w4)
            score = x.min(0).values.view(b, k)
        else:
            score = logits
        pick = score.argmax(1)
        return means[torch.arange(means.size(0)), pick]


online = mlp(args.checkpoint, "critics.pt")
for by_q in (False, True):
    g = Greedy(averaged, online, by_q)
    g.eval()
    path = args.out + ("_q.pt" if by_q else "_weight.pt")
    torch.jit.script(g).save(path)
    print("wrote", path)
