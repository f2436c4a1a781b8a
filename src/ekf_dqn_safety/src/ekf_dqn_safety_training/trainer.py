"""Fine-tuning loop with per-epoch checkpoints: an interrupted run resumes where it was."""
import os
import random
import time

import numpy as np
import torch

from . import metrics, model


def seed_everything(seed):
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def predict(net, inputs, batch=256):
    net.eval()
    out = []
    with torch.no_grad():
        for i in range(0, len(inputs), batch):
            out.append(torch.softmax(net(torch.from_numpy(inputs[i:i + batch])), 1)[:, 1])
    return torch.cat(out).numpy()


class Trainer:
    def __init__(self, arch, pretrained_weights, out_dir, seed=0, epochs=5, batch=64, lr=5e-4,
                 log=print, outputs=2, schedule_epochs=None):
        self.arch, self.out_dir, self.seed = arch, out_dir, seed
        self.epochs, self.batch, self.lr, self.log = epochs, batch, lr, log
        seed_everything(seed)
        self.net = model.build(arch, pretrained_weights, outputs)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=lr)
        # schedule_epochs > epochs: stop early on a longer cosine schedule (a run cut for time
        # and then reproduced exactly).
        self.sched = torch.optim.lr_scheduler.CosineAnnealingLR(
            self.opt, T_max=schedule_epochs or epochs)
        self.epoch = 0
        self.best = None  # (val accuracy, epoch, state dict)
        self.history = []
        os.makedirs(out_dir, exist_ok=True)

    @property
    def checkpoint_path(self):
        return os.path.join(self.out_dir, 'checkpoint.pt')

    def save(self):
        tmp = self.checkpoint_path + '.part'
        torch.save({'net': self.net.state_dict(), 'opt': self.opt.state_dict(),
                    'sched': self.sched.state_dict(), 'epoch': self.epoch, 'best': self.best,
                    'history': self.history, 'arch': self.arch, 'seed': self.seed,
                    'torch_rng': torch.get_rng_state(), 'np_rng': np.random.get_state(),
                    'py_rng': random.getstate()}, tmp)
        os.replace(tmp, self.checkpoint_path)

    def resume(self):
        if not os.path.isfile(self.checkpoint_path):
            return False
        c = torch.load(self.checkpoint_path, map_location='cpu')
        if c['arch'] != self.arch or c['seed'] != self.seed:
            raise RuntimeError('%s is a %s run with seed %d, not %s seed %d' % (
                self.checkpoint_path, c['arch'], c['seed'], self.arch, self.seed))
        self.net.load_state_dict(c['net'])
        self.opt.load_state_dict(c['opt'])
        self.sched.load_state_dict(c['sched'])
        self.epoch, self.best, self.history = c['epoch'], c['best'], c['history']
        torch.set_rng_state(c['torch_rng'])
        np.random.set_state(c['np_rng'])
        random.setstate(c['py_rng'])
        self.log('resumed %s after epoch %d' % (self.checkpoint_path, self.epoch))
        return True

    def loss(self, logits, y):
        return torch.nn.functional.cross_entropy(logits, y)

    def flip_labels(self, y, flip):
        """Labels of mirrored images: a frame's class does not change."""
        return y

    def validate(self, x_val, y_val, dist_val):
        """(score the best epoch is kept by, history fields, log text)."""
        p = predict(self.net, x_val)
        s = metrics.summary(y_val, p >= 0.5, dist_val)
        return s['accuracy'], {'val_accuracy': s['accuracy'],
                               'val_recall_within_0.8m': s['recall_within_0.8m']}, (
            'val accuracy %.4f, recall <= 0.8 m %.4f' % (s['accuracy'],
                                                         s['recall_within_0.8m'] or 0))

    def fit(self, x_train, y_train, x_val, y_val, dist_val):
        n = len(x_train)
        while self.epoch < self.epochs:
            self.net.train()
            order = np.random.permutation(n)
            t0, total = time.time(), 0.0
            for i in range(0, n - self.batch + 1, self.batch):
                idx = order[i:i + self.batch]
                x = torch.from_numpy(x_train[idx])
                # Mirror images are as real as the originals: flip half of each batch.
                flip = torch.from_numpy(np.random.rand(len(idx)) < 0.5)
                x[flip] = torch.flip(x[flip], dims=[3])
                y = self.flip_labels(torch.from_numpy(y_train[idx]), flip)
                self.opt.zero_grad()
                loss = self.loss(self.net(x), y)
                loss.backward()
                self.opt.step()
                total += loss.item() * len(idx)
            self.sched.step()
            self.epoch += 1
            score, fields, text = self.validate(x_val, y_val, dist_val)
            self.history.append(dict({'epoch': self.epoch, 'train_loss': total / n}, **fields,
                                     seconds=time.time() - t0))
            self.log('epoch %d/%d: train loss %.4f, %s (%.0f s)' % (
                self.epoch, self.epochs, total / n, text, time.time() - t0))
            if self.best is None or score > self.best[0]:
                self.best = (score, self.epoch,
                             {k: v.clone() for k, v in self.net.state_dict().items()})
            self.save()
        self.net.load_state_dict(self.best[2])
        self.log('kept epoch %d (validation score %.4f)' % (self.best[1], self.best[0]))
        return self.net
