#!/usr/bin/python3
"""The SAC update of src/learn/sac.cc written the usual PyTorch way (CleanRL style: two critic
modules, plain backward passes), timed for sac_update_bench. It warms up, then serves blocks:
for each line N read from stdin it runs N updates and prints one line, the ms per update. The
benchmark alternates these blocks with its own, so machine drift hits both sides alike.

Run with Debian's interpreter: echo 20 | /usr/bin/python3 bench/sac_update.py --threads 1
"""
import argparse
import math
import sys
import time

import torch
import torch.nn as nn
import torch.nn.functional as F


def mlp(inp, out, hidden):
    return nn.Sequential(nn.Linear(inp, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(),
                         nn.Linear(hidden, out))


class Actor(nn.Module):
    def __init__(self, obs_dim, act_dim, hidden):
        super().__init__()
        self.net = mlp(obs_dim, 2 * act_dim, hidden)

    def sample(self, obs):
        mean, pre_std = self.net(obs).chunk(2, dim=1)
        std = F.softplus(pre_std) + 1e-3
        eps = torch.randn_like(mean)
        u = mean + std * eps
        gauss = -0.5 * eps.square() - std.log() - 0.5 * math.log(2 * math.pi)
        squash = 2.0 * (math.log(2.0) - u - F.softplus(-2.0 * u))
        return torch.tanh(u), (gauss - squash).sum(1, keepdim=True)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--batch", type=int, default=256)
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    obs_dim, act_dim, hidden, gamma, tau = 39, 4, 256, 0.99, 0.01
    actor = Actor(obs_dim, act_dim, hidden)
    q1, q2 = mlp(obs_dim + act_dim, 1, hidden), mlp(obs_dim + act_dim, 1, hidden)
    q1_t, q2_t = mlp(obs_dim + act_dim, 1, hidden), mlp(obs_dim + act_dim, 1, hidden)
    q1_t.load_state_dict(q1.state_dict())
    q2_t.load_state_dict(q2.state_dict())
    log_alpha = torch.zeros(1, requires_grad=True)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-4)
    q_opt = torch.optim.Adam(list(q1.parameters()) + list(q2.parameters()), lr=1e-4)
    a_opt = torch.optim.Adam([log_alpha], lr=1e-4)
    target_entropy = -0.5 * act_dim
    b = args.batch
    obs, nxt = torch.randn(b, obs_dim), torch.randn(b, obs_dim)
    act, rew, done = torch.rand(b, act_dim) * 2 - 1, -torch.rand(b, 1), torch.zeros(b, 1)

    def update():
        alpha = log_alpha.exp().detach()
        with torch.no_grad():
            na, nlogp = actor.sample(nxt)
            x = torch.cat([nxt, na], 1)
            y = rew + gamma * (1 - done) * (torch.min(q1_t(x), q2_t(x)) - alpha * nlogp)
        x = torch.cat([obs, act], 1)
        q_loss = F.mse_loss(q1(x), y) + F.mse_loss(q2(x), y)
        q_opt.zero_grad()
        q_loss.backward()
        q_opt.step()
        a, logp = actor.sample(obs)
        x = torch.cat([obs, a], 1)
        actor_loss = (alpha * logp - torch.min(q1(x), q2(x))).mean()
        actor_opt.zero_grad()
        actor_loss.backward()
        actor_opt.step()
        alpha_loss = (log_alpha.exp() * (-logp.detach() - target_entropy)).mean()
        a_opt.zero_grad()
        alpha_loss.backward()
        a_opt.step()
        with torch.no_grad():
            for net, tgt in ((q1, q1_t), (q2, q2_t)):
                for p_, t_ in zip(net.parameters(), tgt.parameters()):
                    t_.lerp_(p_, tau)

    for _ in range(20):
        update()
    for line in sys.stdin:
        n = int(line)
        start = time.perf_counter()
        for _ in range(n):
            update()
        print(f"{(time.perf_counter() - start) * 1000 / n:.4f}", flush=True)


if __name__ == "__main__":
    main()
