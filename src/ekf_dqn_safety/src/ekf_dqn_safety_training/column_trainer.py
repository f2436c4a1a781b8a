"""Fine-tuning of the column model: one sigmoid logit per column bin, binary cross-entropy."""
import numpy as np
import torch

from .trainer import Trainer


def predict_columns(net, inputs, batch=256):
    net.eval()
    out = []
    with torch.no_grad():
        for i in range(0, len(inputs), batch):
            out.append(torch.sigmoid(net(torch.from_numpy(inputs[i:i + batch]))))
    return torch.cat(out).numpy()


def f1(truth, pred):
    truth, pred = truth.astype(bool), pred.astype(bool)
    tp = np.sum(truth & pred)
    wrong = np.sum(truth != pred)
    return float(2 * tp / (2 * tp + wrong)) if tp + wrong else 1.0


class ColumnTrainer(Trainer):
    def __init__(self, arch, pretrained_weights, out_dir, bins, **kw):
        super().__init__(arch, pretrained_weights, out_dir, outputs=bins, **kw)

    def loss(self, logits, y):
        return torch.nn.functional.binary_cross_entropy_with_logits(logits, y)

    def flip_labels(self, y, flip):
        # A mirrored image shows its people in the mirrored bins.
        y = y.clone()
        y[flip] = torch.flip(y[flip], dims=[1])
        return y

    def validate(self, x_val, y_val, dist_val):
        score = f1(y_val > 0.5, predict_columns(self.net, x_val) >= 0.5)
        return score, {'val_bin_f1': score}, 'val bin F1 %.4f' % score
