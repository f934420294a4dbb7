#!/usr/bin/env python3
"""What Press Bell's fingertips pictures can tell, measured outside ohprl (docs/vision-notes.md).

Trains a small image classifier or travel regressor in PyTorch on frames written by
tools/vision_probe_frames (press_frames mode: fingertips camera; observation tcp_position,
object1_in_object0 x 100), and prints the held-out precision / recall of the success label at the
threshold validation picks (the lowest with 99% validation precision), the same on a second
seed's frames, and the best recall at 98% precision ("frontier") on each. PyTorch is not an
ohprl dependency: this is a research probe, as bench/torch_learner_step.py is a reference.

  tools/vision_probe.py FRAMES OTHER_FRAMES SPEC...
  SPEC = [reg-]HEAD:TRAIN_ENCODER:SEED:STEPS, HEAD one of kp, sle, grid4+kp;
         reg-: regress the button's travel (half of each batch over 4 mm) and threshold it;
         else: binary cross-entropy on balanced batches; TRAIN_ENCODER 0 uses --encoder's weights.
"""
import argparse, json, struct, time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F


def load_encoder(path):
    b = open(path, 'rb').read()
    n = struct.unpack('<Q', b[:8])[0]
    h = json.loads(b[8:8 + n])
    t = {k: torch.from_numpy(np.frombuffer(b[8 + n + v['data_offsets'][0]:8 + n + v['data_offsets'][1]],
                                           dtype=np.float32).reshape(v['shape']).copy())
         for k, v in h.items() if k != '__metadata__'}
    meta = h['__metadata__']
    return t, [float(x) for x in meta['mean'].split(',')], [float(x) for x in meta['std'].split(',')]


def load_frames(prefix):
    lab = np.fromfile(prefix + '.lab').reshape(-1, 8)
    img = np.fromfile(prefix + '.img', dtype=np.uint8).reshape(-1, 64, 64, 3)
    episode = lab[:, 7].astype(int)
    keep = episode < episode.max()  # the unfinished last episode is left out
    travel = ((7.0 - lab[keep, 5]) * 10).astype(np.float32)  # mm below the button's reference
    return img[keep], lab[keep, 6].astype(np.float32), episode[keep], travel


class Encoder(nn.Module):  # ohprl's shipped architecture: 16k5s2p2r 32k3s2p1r 32k3s1p1
    def __init__(self, weights=None):
        super().__init__()
        self.c0, self.c1, self.c2 = nn.Conv2d(3, 16, 5, 2, 2), nn.Conv2d(16, 32, 3, 2, 1), nn.Conv2d(32, 32, 3, 1, 1)
        if weights:
            for i, c in enumerate([self.c0, self.c1, self.c2]):
                c.weight.data, c.bias.data = weights[f'conv{i}.weight'], weights[f'conv{i}.bias']

    def forward(self, x):
        return self.c2(F.relu(self.c1(F.relu(self.c0(x)))))


def keypoints(m):
    b, c, h, w = m.shape
    p = F.softmax(m.view(b, c, -1), -1).view(b, c, h, w)
    return torch.cat([(p.sum(2) * torch.linspace(-1, 1, w)).sum(-1), (p.sum(3) * torch.linspace(-1, 1, h)).sum(-1)], 1)


class Head(nn.Module):
    def __init__(self, kind):
        super().__init__()
        self.kind = kind
        n = {'kp': 64, 'sle': 256, 'grid4+kp': 64 + 512}[kind]
        if kind == 'sle':  # HIL-SERL's SpatialLearnedEmbeddings, 8 per channel
            self.embed = nn.Parameter(torch.randn(32, 16, 16, 8) / 16)
        self.mlp = nn.Sequential(nn.Linear(n, 256), nn.LayerNorm(256), nn.Tanh(), nn.Dropout(0.1), nn.Linear(256, 1))

    def forward(self, m):
        if self.kind == 'kp':
            f = keypoints(m)
        elif self.kind == 'sle':
            f = torch.einsum('bchw,chwk->bck', m, self.embed).flatten(1)
        else:
            f = torch.cat([keypoints(m), F.adaptive_avg_pool2d(m, 4).flatten(1)], 1)
        return self.mlp(f).squeeze(1)


def shifted(x, pad=4):  # HIL-SERL's random crop of a padded image
    xp = F.pad(x, (pad,) * 4, mode='replicate')
    dx, dy = np.random.randint(0, 2 * pad + 1, (2, len(x)))
    return torch.stack([xp[i, :, dy[i]:dy[i] + 64, dx[i]:dx[i] + 64] for i in range(len(x))])


def precision_recall(score, y, t):
    pos = score >= t
    tp, fp, fn = (pos & (y > .5)).sum(), (pos & (y < .5)).sum(), (~pos & (y > .5)).sum()
    return round(100 * tp / max(tp + fp, 1), 1), round(100 * tp / max(tp + fn, 1), 1)


def frontier(score, y):
    return max([r for p, r in (precision_recall(score, y, t) for t in np.unique(score)) if p >= 98] + [0])


def run(spec, data, other, weights, mean, std):
    kind, train_encoder, seed, steps = spec.split(':')
    regress = kind.startswith('reg-')
    kind = kind[4:] if regress else kind
    seed, steps, train_encoder = int(seed), int(steps), train_encoder == '1'
    torch.manual_seed(seed)
    np.random.seed(seed)
    img, y, episode, travel = data
    episodes = np.unique(episode)
    np.random.default_rng(seed).shuffle(episodes)
    a, b = int(.7 * len(episodes)), int(.85 * len(episodes))
    train, valid, test = (np.isin(episode, episodes[s]) for s in (slice(0, a), slice(a, b), slice(b, None)))
    norm = lambda u8: (torch.from_numpy(u8).permute(0, 3, 1, 2).float() / 255 - torch.tensor(mean).view(1, 3, 1, 1)) / torch.tensor(std).view(1, 3, 1, 1)
    encoder, head = Encoder(None if train_encoder else weights), Head(kind)
    opt = torch.optim.Adam(list(head.parameters()) + (list(encoder.parameters()) if train_encoder else []), 3e-4)
    rows = np.where(train)[0]
    positives, negatives, near = rows[y[rows] > .5], rows[y[rows] < .5], rows[travel[rows] > 4.0]
    start = time.time()
    for _ in range(steps):
        batch = (np.concatenate([np.random.choice(near, 32), np.random.choice(rows, 32)]) if regress else
                 np.concatenate([np.random.choice(positives, 32), np.random.choice(negatives, 32)]))
        with torch.set_grad_enabled(train_encoder):
            maps = encoder(shifted(norm(img[batch])))
        out = head(maps)
        loss = (F.smooth_l1_loss(out, torch.from_numpy(travel[batch]), beta=0.5) if regress else
                F.binary_cross_entropy_with_logits(out, torch.from_numpy(y[batch])))
        opt.zero_grad()
        loss.backward()
        opt.step()
    encoder.eval()
    head.eval()

    def score(x):  # travel in mm, or a probability
        with torch.no_grad():
            s = np.concatenate([head(encoder(norm(x[i:i + 1024]))).numpy() for i in range(0, len(x), 1024)])
        return s if regress else 1 / (1 + np.exp(-s))
    sv, st, so = score(img[valid]), score(img[test]), score(other[0])
    t = next((t for t in np.sort(np.unique(sv)) if precision_recall(sv, y[valid], t)[0] >= 99), np.inf)
    if regress:
        close = test & (travel > 6) & (travel < 10)
        rmse = float(np.sqrt(np.mean((score(img[close]) - travel[close]) ** 2)))
        print(f'  travel rmse 6-10 mm: {rmse:.3f} mm')
    print(spec, 'held out', precision_recall(st, y[test], t), 'other', precision_recall(so, other[1], t),
          'frontier', frontier(st, y[test]), frontier(so, other[1]), f'{time.time() - start:.0f}s', flush=True)


if __name__ == '__main__':
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('frames')
    parser.add_argument('other')
    parser.add_argument('specs', nargs='+')
    parser.add_argument('--encoder', default='models/press_bell_encoder_fingertips.safetensors')
    args = parser.parse_args()
    torch.set_num_threads(2)
    weights, mean, std = load_encoder(args.encoder)
    data, other = load_frames(args.frames), load_frames(args.other)
    for spec in args.specs:
        run(spec, data, other, weights, mean, std)
