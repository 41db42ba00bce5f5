#!/usr/bin/env python3
"""The generalist's SAC update of seeker-bench-learner sac, written in PyTorch from Python.

Same shapes and algorithm as Seeker's (engine/agent/sac.cpp): observation 578 (a 2 x 15 x 15
crop through two 3 x 3 convolutions of 16 and 32 channels, the second with stride 2, into 128
units, then with the 128 other values into 2 x 256), batch 128, twin critics with targets, the
tanh-squashed Gaussian actor, the tuned temperature, Adam 3e-4, one thread. Prints one JSON object.
"""
import json
import math
import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import torch  # noqa: E402
import torch.nn as nn  # noqa: E402
import torch.nn.functional as F  # noqa: E402

torch.set_num_threads(1)
torch.manual_seed(1)
OBS, IMG, HID, BATCH, CAP = 578, 450, 256, 128, 20000
seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 3.0


class Encoder(nn.Module):
    def __init__(self):
        super().__init__()
        self.conv1 = nn.Conv2d(2, 16, 3, padding=1)
        self.conv2 = nn.Conv2d(16, 32, 3, stride=2)
        self.fc = nn.Linear(32 * 7 * 7, 128)

    def forward(self, o):
        b = o.shape[0]
        x = F.relu(self.conv2(F.relu(self.conv1(o[:, :IMG].reshape(b, 2, 15, 15)))))
        return torch.cat([F.relu(self.fc(x.reshape(b, -1))), o[:, IMG:]], 1)


FEAT = 128 + OBS - IMG


class Actor(nn.Module):
    def __init__(self):
        super().__init__()
        self.enc, self.l1, self.l2, self.out = Encoder(), nn.Linear(FEAT, HID), nn.Linear(HID, HID), nn.Linear(HID, 4)

    def forward(self, o):
        y = self.out(F.relu(self.l2(F.relu(self.l1(self.enc(o))))))
        return y[:, :2], y[:, 2:].clamp(-5, 2)


class Critic(nn.Module):
    def __init__(self):
        super().__init__()
        self.enc, self.l1, self.l2, self.out = Encoder(), nn.Linear(FEAT + 2, HID), nn.Linear(HID, HID), nn.Linear(HID, 1)

    def forward(self, o, a):
        return self.out(F.relu(self.l2(F.relu(self.l1(torch.cat([self.enc(o), a], 1))))))


actor, q1, q2, q1t, q2t = Actor(), Critic(), Critic(), Critic(), Critic()
q1t.load_state_dict(q1.state_dict())
q2t.load_state_dict(q2.state_dict())
log_alpha = torch.tensor([math.log(0.2)], requires_grad=True)
aopt = torch.optim.Adam(actor.parameters(), lr=3e-4)
copt = torch.optim.Adam(list(q1.parameters()) + list(q2.parameters()), lr=3e-4)
alpha_opt = torch.optim.Adam([log_alpha], lr=3e-4)
obs = torch.rand(CAP, OBS)
act = torch.rand(CAP, 2) * 2 - 1
rew = torch.rand(CAP, 1) - 0.5
nxt = torch.rand(CAP, OBS)
nd = (torch.rand(CAP, 1) > 0.01).float()
gamma, tau = 0.97, 0.005


def sample(o):
    mean, log_std = actor(o)
    std = log_std.exp()
    x = mean + std * torch.randn_like(mean)
    logp = (-0.5 * ((x - mean) / std) ** 2 - log_std - 0.5 * math.log(2 * math.pi)).sum(1, keepdim=True)
    logp = logp - (2 * (math.log(2) - x - F.softplus(-2 * x))).sum(1, keepdim=True)
    return torch.tanh(x), logp


def update():
    i = torch.randint(0, CAP, (BATCH,))
    s, a, r, s2, d = obs[i], act[i], rew[i], nxt[i], nd[i]
    alpha = log_alpha.exp().detach()
    with torch.no_grad():
        a2, lp2 = sample(s2)
        y = r + gamma * d * (torch.min(q1t(s2, a2), q2t(s2, a2)) - alpha * lp2)
    closs = F.mse_loss(q1(s, a), y) + F.mse_loss(q2(s, a), y)
    copt.zero_grad()
    closs.backward()
    copt.step()
    an, lp = sample(s)
    aloss = (alpha * lp - torch.min(q1(s, an), q2(s, an))).mean()
    aopt.zero_grad()
    aloss.backward()
    aopt.step()
    alpha_loss = -(log_alpha * (lp.detach() - 2.0)).mean()
    alpha_opt.zero_grad()
    alpha_loss.backward()
    alpha_opt.step()
    with torch.no_grad():
        for tn, n in ((q1t, q1), (q2t, q2)):
            for pt, p in zip(tn.parameters(), n.parameters()):
                pt.mul_(1 - tau).add_(p, alpha=tau)


for _ in range(10):
    update()
n, t0 = 0, time.perf_counter()
while time.perf_counter() - t0 < seconds:
    for _ in range(5):
        update()
    n += 5
el = time.perf_counter() - t0
print(json.dumps({"implementation": "pytorch-python", "torch": torch.__version__, "updates": n, "seconds": el,
                  "updates_per_second": n / el}))
