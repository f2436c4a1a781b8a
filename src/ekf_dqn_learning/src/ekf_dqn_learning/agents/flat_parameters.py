"""One contiguous parameter (and gradient) buffer behind a module's parameters.

Adam is elementwise, so stepping one flat tensor gives the same numbers as stepping each
weight matrix, but costs ~10 tensor ops instead of ~10 per parameter, and zeroing the
gradients is one fill. On the paper's small MLP that removes about a fifth of the update time.
"""

import torch
from torch import nn


def flatten_parameters(module):
    """Re-seat `module`'s parameters and gradients as views of two flat buffers.

    Returns the flat nn.Parameter to hand to the optimizer; its .grad is the flat gradient
    that backward() accumulates into through the views. load_state_dict() on the module keeps
    working, because it copies into the parameters in place.
    """
    params = list(module.parameters())
    flat = torch.cat([p.detach().reshape(-1) for p in params])
    flat_grad = torch.zeros_like(flat)
    offset = 0
    for p in params:
        n = p.numel()
        p.data = flat[offset:offset + n].view_as(p)
        p.grad = flat_grad[offset:offset + n].view_as(p)
        offset += n
    flat_param = nn.Parameter(flat, requires_grad=False)
    flat_param.grad = flat_grad
    return flat_param
