#!/usr/bin/python3
"""An exported policy that never raises the thrust command above a cap:
    thrust_cap.py OUT.pt POLICY.pt CAP_N
Each decision's thrust increment (1 N a step, held action_repeat steps) is at most what brings
the held command (observation entry 27: (T - 4.5) / 1.5) to the cap by the decision's end.
Fly OUT.pt with the `torchscript` controller."""
import sys

import torch


class ThrustCap(torch.nn.Module):
    def __init__(self, policy, cap: float):
        super().__init__()
        self.policy = policy
        self.cap = cap
        self.observation_layout = policy.observation_layout
        self.observation_version = policy.observation_version
        self.observation_width = policy.observation_width
        self.action_repeat = policy.action_repeat

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        a = self.policy(obs)
        room_n = (self.cap - obs[:, 27]) * 1.5  # newtons below the cap
        limit = (room_n / (1.0 * self.action_repeat)).clamp(-1.0, 1.0)
        thrust = torch.minimum(a[:, 0], limit)
        return torch.cat([thrust.unsqueeze(1), a[:, 1:]], 1)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    cap = (float(sys.argv[3]) - 4.5) / 1.5
    torch.jit.script(ThrustCap(torch.jit.load(sys.argv[2]), cap)).save(sys.argv[1])
