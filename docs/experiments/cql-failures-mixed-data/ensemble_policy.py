#!/usr/bin/python3
"""An ensemble of exported policies as one TorchScript policy (the mean of their actions):
    ensemble_policy.py OUT.pt MEMBER.pt [MEMBER.pt ...]
Members are `auvnav export` files; fly OUT.pt with the `torchscript` controller."""
import sys
from typing import List

import torch


class MeanOfPolicies(torch.nn.Module):
    def __init__(self, members):
        super().__init__()
        self.members = torch.nn.ModuleList(members)
        first = members[0]
        self.observation_layout = first.observation_layout
        self.observation_version = first.observation_version
        self.observation_width = first.observation_width
        self.action_repeat = first.action_repeat

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        actions: List[torch.Tensor] = []
        for m in self.members:
            actions.append(m(obs))
        return torch.stack(actions).mean(0)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    torch.jit.script(MeanOfPolicies([torch.jit.load(f) for f in sys.argv[2:]])).save(sys.argv[1])
