"""The TD loss (mean MSE or Huber) and its gradient with respect to the predictions, as
nn.MSELoss / nn.SmoothL1Loss and loss.backward() compute them (the same ATen calls), for
the hand-run backward pass of linear_stack.py."""

import torch

# The kernels F.mse_loss / F.smooth_l1_loss end in, called directly: their Python wrappers
# only broadcast (the shapes here already match) and map 'mean' to at::Reduction::Mean.
_aten = torch.ops.aten
_MEAN = 1  # at::Reduction::Mean


class TdLoss:

    def __init__(self, kind, huber_delta=1.0):
        if kind not in ('mse', 'huber'):
            raise ValueError('unknown loss %r (mse or huber)' % (kind,))
        # nn.SmoothL1Loss with beta 0 is the L1 loss, another kernel: config.py refuses it.
        if kind == 'huber' and not huber_delta > 0.0:
            raise ValueError('huber_delta must be > 0, got %r' % (huber_delta,))
        self.kind = kind
        self.beta = float(huber_delta)

    def __call__(self, predicted, targets):
        """(loss, d loss / d predicted)."""
        with torch.no_grad():
            if self.kind == 'huber':
                loss = torch._C._nn.smooth_l1_loss(predicted, targets, _MEAN, self.beta)
                grad = _aten.smooth_l1_loss_backward(torch.ones_like(loss), predicted, targets,
                                                     _MEAN, self.beta)
            else:
                loss = torch._C._nn.mse_loss(predicted, targets, _MEAN)
                grad = _aten.mse_loss_backward(torch.ones_like(loss), predicted, targets, _MEAN)
            return loss, grad
