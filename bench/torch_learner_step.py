#!/usr/bin/env python3
"""The OHP-RL learner step of bench/learner_bench.cc written plainly in PyTorch, for comparison.

Same sizes and the same work per step as pipelines/learn/ohp_learner.yaml at the reference size:
two batches of 256 (128 online + 128 preference) sampled from buffers of 5000, two critic updates
(ensemble of 2, min target, entropy backup, Polyak 0.005), the actor loss on the last batch, the
temperature, the online gate, the preference gate and the gate-guided term, with one actor sample
on the last batch serving the actor loss, the gate's a~_w and the guided term, and one backward
and one actor step for both actor terms (as ohprl's kept sample). MLPs 256x256, LayerNorm then
tanh, float32, one thread. The critics are frozen while the actor's loss is differentiated (the
usual PyTorch SAC idiom), so no wasted gradients.

With --bf16 the step runs under torch.autocast("cpu", dtype=torch.bfloat16): its products in
bf16, its weights and optimiser in fp32 (PyTorch's mixed precision, the fair reference for
ohprl's learner precision bf16).

Prints torch_ms_per_step=<median ms>. Needs Debian's python3-torch (run with /usr/bin/python3).
"""
import contextlib
import statistics
import sys
import time

import torch
import torch.nn as nn
import torch.nn.functional as F

OBS, ACT, HIDDEN, BATCH, CAPACITY = 32, 7, 256, 256, 5000
GAMMA, TAU, LR, LAMBDA = 0.97, 0.005, 3e-4, 1.0
TARGET_ENTROPY = -0.5 * ACT


class LayerNorm(nn.LayerNorm):
    # in fp32 (a no-op without autocast): torch 1.13's CPU autocast leaves layer_norm to its
    # input's type, and a bf16 input against fp32 weights is refused
    def forward(self, x):
        return super().forward(x.float())


def mlp(inputs, outputs):
    return nn.Sequential(nn.Linear(inputs, HIDDEN), LayerNorm(HIDDEN), nn.Tanh(),
                         nn.Linear(HIDDEN, HIDDEN), LayerNorm(HIDDEN), nn.Tanh(),
                         nn.Linear(HIDDEN, outputs))


class Policy(nn.Module):
    def __init__(self):
        super().__init__()
        self.trunk = mlp(OBS, 2 * ACT)

    def sample(self, obs):
        mean, log_sigma = self.trunk(obs).chunk(2, dim=-1)
        sigma = log_sigma.exp().clamp(1e-5, 5.0)
        noise = torch.randn_like(mean)
        u = mean + sigma * noise
        gaussian = -0.5 * noise.pow(2) - sigma.log() - 0.5 * torch.log(torch.tensor(2 * torch.pi))
        log_one_minus_tanh2 = 2 * (torch.log(torch.tensor(2.0)) - u - F.softplus(-2 * u))
        return torch.tanh(u), (gaussian - log_one_minus_tanh2).sum(-1)


def q_values(critics, obs, action):
    x = torch.cat([obs, action], dim=-1)
    return torch.stack([c(x).squeeze(-1) for c in critics])  # critics x batch


def main():
    torch.set_num_threads(1)
    torch.manual_seed(0)
    actor = Policy()
    critics = nn.ModuleList([mlp(OBS + ACT, 1) for _ in range(2)])
    targets = nn.ModuleList([mlp(OBS + ACT, 1) for _ in range(2)])
    targets.load_state_dict(critics.state_dict())
    gate = mlp(OBS, 1)
    rho = torch.zeros(1, requires_grad=True)  # alpha = softplus(rho)
    actor_opt = torch.optim.Adam(actor.parameters(), lr=LR)
    critic_opt = torch.optim.Adam(critics.parameters(), lr=LR)
    gate_opt = torch.optim.Adam(gate.parameters(), lr=LR)
    rho_opt = torch.optim.Adam([rho], lr=LR)

    def buffer(with_weak):
        b = {"obs": torch.rand(CAPACITY, OBS) * 2 - 1, "action": torch.rand(CAPACITY, ACT) * 2 - 1,
             "reward": torch.rand(CAPACITY), "done": torch.zeros(CAPACITY),
             "next_obs": torch.rand(CAPACITY, OBS) * 2 - 1}
        if with_weak:
            b["weak"] = torch.rand(CAPACITY, ACT) * 2 - 1
        return b

    online, preference = buffer(False), buffer(True)

    def sample_batch():
        i = torch.randint(CAPACITY, (BATCH // 2,))
        j = torch.randint(CAPACITY, (BATCH // 2,))
        batch = {k: torch.cat([online[k][i], preference[k][j]]) for k in online}
        batch["weak"] = preference["weak"][j]
        return batch

    def step():
        batches = [sample_batch() for _ in range(2)]
        alpha = F.softplus(rho).detach()
        for b in batches:  # critic updates
            with torch.no_grad():
                next_action, next_log_prob = actor.sample(b["next_obs"])
                next_value = q_values(targets, b["next_obs"], next_action).min(0).values
                y = b["reward"] + GAMMA * (1 - b["done"]) * (next_value - alpha * next_log_prob)
            loss = (q_values(critics, b["obs"], b["action"]) - y).pow(2).mean()
            critic_opt.zero_grad()
            loss.backward()
            critic_opt.step()
            with torch.no_grad():
                for t, c in zip(targets.parameters(), critics.parameters()):
                    t.mul_(1 - TAU).add_(c, alpha=TAU)

        last = batches[-1]
        half = BATCH // 2
        critics.requires_grad_(False)
        # one sample on the last batch serves the actor's loss, the preference gate's a~_w and
        # the gate-guided term, differentiated once (as ohprl's kept sample)
        action, log_prob = actor.sample(last["obs"])
        q = q_values(critics, last["obs"], action)
        actor_loss = alpha * log_prob.mean() - q.mean()

        entropy = -log_prob.detach().mean()
        rho_loss = F.softplus(rho) * (entropy - TARGET_ENTROPY)
        rho_opt.zero_grad()
        rho_loss.backward()
        rho_opt.step()

        gate_loss = torch.sigmoid(gate(last["obs"][:half])).pow(2).mean()  # online gate
        gate_opt.zero_grad()
        gate_loss.backward()
        gate_opt.step()

        p_obs, p_action = last["obs"][half:], last["action"][half:]
        with torch.no_grad():  # preference gate target, a~_w the shared sample
            advantage = q_values(critics, p_obs, p_action).mean(0) - q[:, half:].mean(0)
            target = torch.sigmoid(advantage)
        gate_loss = (torch.sigmoid(gate(p_obs)).squeeze(-1) - target).pow(2).mean()
        gate_opt.zero_grad()
        gate_loss.backward()
        gate_opt.step()
        critics.requires_grad_(True)

        with torch.no_grad():
            beta = torch.sigmoid(gate(p_obs)).squeeze(-1)
        guided = action[half:]  # gate-guided actor term on the same sample
        guided_loss = LAMBDA * (beta * ((guided - p_action).norm(dim=-1) -
                                        (guided - last["weak"]).norm(dim=-1))).mean()
        actor_opt.zero_grad()
        # the critics were frozen when actor_loss's graph was recorded, so this backward trains
        # the actor alone even though their requires_grad is back on
        (actor_loss + guided_loss).backward()
        actor_opt.step()

    bf16 = "--bf16" in sys.argv[1:]

    def precision():
        if bf16:
            return torch.autocast("cpu", dtype=torch.bfloat16)
        return contextlib.nullcontext()

    for _ in range(5):
        with precision():
            step()
    rounds = []
    for _ in range(15):
        start = time.perf_counter()
        for _ in range(8):
            with precision():
                step()
        rounds.append((time.perf_counter() - start) / 8 * 1e3)
    print(f"torch {torch.__version__}, {torch.get_num_threads()} thread, "
          f"{'bf16 autocast' if bf16 else 'fp32'}")
    print(f"torch_ms_per_step={statistics.median(rounds):.3f}")


if __name__ == "__main__":
    main()
