"""QNetwork's Linear/ReLU stack run by hand: its forward pass, and the backward pass that
autograd would run, as the same ATen calls in the same order.

Why: on the paper's 200-200 MLP with batch 64 the products take about 0.75 ms an update and
the Python modules and the autograd engine around them a further quarter of that. Calling
the ops directly removes that overhead and leaves every bit of the result as it was: the
same kernels get the same operands with the same layouts (test_linear_stack.py checks it
against nn.Module, loss.backward() and torch.optim.Adam).
"""

import torch
from torch import nn

_aten = torch.ops.aten


class LinearStack:
    """Views of a QNetwork's weights (transposed as nn.Linear passes them to addmm) and
    biases. Views, so loading a state dict into the module is seen here."""

    def __init__(self, network):
        linears = [m for m in network.layers if isinstance(m, nn.Linear)]
        relus = [m for m in network.layers if isinstance(m, nn.ReLU)]
        if len(relus) != len(linears) - 1 or len(network.layers) != 2 * len(linears) - 1:
            raise ValueError('LinearStack expects Linear (ReLU Linear)* layers')
        self.weights = [m.weight for m in linears]
        self.biases = [m.bias for m in linears]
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
        with torch.no_grad():
            grad = grad_output
            layer_inputs = [inputs] + activations
            for i in reversed(range(len(self.weights))):
                self.weights[i].grad.add_(grad.t().mm(layer_inputs[i]))
                self.biases[i].grad.add_(grad.sum([0], keepdim=True).squeeze(0))
                if i > 0:
                    grad = _aten.threshold_backward(grad.mm(self.weights[i]),
                                                    activations[i - 1], 0)
