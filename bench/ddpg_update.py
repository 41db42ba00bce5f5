#!/usr/bin/env python3
"""The DDPG update of seeker-bench learner, written in PyTorch from Python, for comparison.

Same shapes and algorithm as Seeker's: batch 64, two hidden layers of 256 ReLU units, tanh
actor output, Adam (actor 1e-4, critic 1e-3), gamma 0.99, tau 0.005, the critic held fixed
during the actor step, one thread. Prints one JSON object.
"""
import json
import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import torch  # noqa: E402
import torch.nn as nn  # noqa: E402
import torch.nn.functional as F  # noqa: E402

torch.set_num_threads(1)
torch.manual_seed(1)
OBS, ACT, HID, BATCH, CAP = 46, 2, 256, 64, 20000
seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 3.0


def mlp(inp, out, tanh):
    layers = [nn.Linear(inp, HID), nn.ReLU(), nn.Linear(HID, HID), nn.ReLU(), nn.Linear(HID, out)]
    if tanh:
        layers.append(nn.Tanh())
    return nn.Sequential(*layers)


actor, critic = mlp(OBS, ACT, True), mlp(OBS + ACT, 1, False)
actor_t, critic_t = mlp(OBS, ACT, True), mlp(OBS + ACT, 1, False)
actor_t.load_state_dict(actor.state_dict())
critic_t.load_state_dict(critic.state_dict())
for p in list(actor_t.parameters()) + list(critic_t.parameters()):
    p.requires_grad_(False)
aopt = torch.optim.Adam(actor.parameters(), lr=1e-4)
copt = torch.optim.Adam(critic.parameters(), lr=1e-3)
obs = torch.rand(CAP, OBS) * 2 - 1
act = torch.rand(CAP, ACT) * 2 - 1
rew = torch.rand(CAP, 1) * -3
nxt = torch.rand(CAP, OBS) * 2 - 1
nd = (torch.rand(CAP, 1) > 0.01).float()
gamma, tau = 0.99, 0.005


def update():
    i = torch.randint(0, CAP, (BATCH,))
    s, a, r, s2, d = obs[i], act[i], rew[i], nxt[i], nd[i]
    with torch.no_grad():
        y = r + gamma * d * critic_t(torch.cat([s2, actor_t(s2)], 1))
    loss = F.mse_loss(critic(torch.cat([s, a], 1)), y)
    copt.zero_grad()
    loss.backward()
    copt.step()
    for p in critic.parameters():
        p.requires_grad_(False)
    aloss = -critic(torch.cat([s, actor(s)], 1)).mean()
    aopt.zero_grad()
    aloss.backward()
    aopt.step()
    for p in critic.parameters():
        p.requires_grad_(True)
    with torch.no_grad():
        for net_t, net in ((actor_t, actor), (critic_t, critic)):
            for pt, p in zip(net_t.parameters(), net.parameters()):
                pt.mul_(1 - tau).add_(p, alpha=tau)
    return loss.item(), aloss.item()


for _ in range(50):
    update()
n, t0 = 0, time.perf_counter()
while time.perf_counter() - t0 < seconds:
    for _ in range(20):
        update()
    n += 20
el = time.perf_counter() - t0
print(json.dumps({"implementation": "pytorch-python", "torch": torch.__version__, "updates": n,
                  "seconds": el, "updates_per_second": n / el}))
