"""QNetwork's Linear/ReLU stack run by hand: its forward pass, and the backward pass that
autograd would run, as the same ATen calls in the same order.

Why: on the paper's 200-200 MLP with batch 64 the products take about 0.6 ms an update, and
nn.Module, the autograd engine and the optimizer's wrapper added about 0.25 ms. Calling
the ops directly removes that overhead and leaves every bit of the result as it was: the
same kernels get the same operands with the same layouts (test_linear_stack.py checks it
against nn.Module, loss.backward() and torch.optim.Adam).
"""

import torch
from torch import nn

_aten = torch.ops.aten


class LinearStack:
    """A QNetwork's Linear layers: their parameters, and the weights' transposed views that
    nn.Linear passes to addmm, made once (a view per call cost ~3 % of a step). Loading a
    state dict into the module copies in place, so it is seen; re-seating a parameter's .data
    (flatten_parameters()) must come before, and backward() refuses views it left stale."""

    def __init__(self, network):
        layers = list(network.layers)
        if len(layers) % 2 != 1 or not all(
                isinstance(m, nn.Linear if i % 2 == 0 else nn.ReLU) for i, m in enumerate(layers)):
            raise ValueError('LinearStack expects Linear (ReLU Linear)* layers')
        self.weights = [m.weight for m in layers[::2]]
        self.biases = [m.bias for m in layers[::2]]
        self._weights_t = [w.t() for w in self.weights]

    def forward(self, inputs, activations=None):
        """The network's output for a 2-D batch; appends each hidden ReLU output to
        `activations` when given (backward() needs them). No autograd graph is built."""
        with torch.no_grad():
            h = inputs
            last = len(self._weights_t) - 1
            for i, (weight_t, bias) in enumerate(zip(self._weights_t, self.biases)):
                h = torch.addmm(bias, h, weight_t)
                if i < last:
                    h = torch.relu(h)
                    if activations is not None:
                        activations.append(h)
            return h

    def backward(self, grad_output, inputs, activations):
        """Adds d loss / d parameter to each parameter's .grad, given d loss / d output.

        As autograd does for addmm(bias, x, W.t()): the weight's gradient is
        (grad.t() @ x) (W.t() is column-major, mm_mat2_backward), the bias's the sum over the
        batch (sum_to), the input's grad @ W, then ReLU's threshold_backward on its output;
        each is accumulated into a .grad the caller zeroed, as AccumulateGrad does.
        """
        if any(w.data_ptr() != w_t.data_ptr() for w, w_t in zip(self.weights, self._weights_t)):
            raise RuntimeError('a weight was re-seated after its LinearStack was made')
        with torch.no_grad():
            grad = grad_output
            layer_inputs = [inputs] + activations
            for i in reversed(range(len(self.weights))):
                self.weights[i].grad.add_(grad.t().mm(layer_inputs[i]))
                self.biases[i].grad.add_(grad.sum([0], keepdim=True).squeeze(0))
                if i > 0:
                    grad = _aten.threshold_backward(grad.mm(self.weights[i]),
                                                    activations[i - 1], 0)
