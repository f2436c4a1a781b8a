"""torch.optim.Adam's step on one flat parameter, without the optimizer's Python around it.

torch 1.13's single-tensor Adam, op for op (so the numbers are its numbers), on the
optimizer's own state, so its state_dict, checkpoints and resumes are untouched. The
square-root buffer is kept instead of allocated each step. The first step is left to the
optimizer itself, which creates the state.
"""

import math

import torch


def _check_group(group):
    for key, plain in (('amsgrad', False), ('weight_decay', 0), ('maximize', False),
                       ('capturable', False), ('differentiable', False)):
        if group.get(key, plain) != plain:
            raise ValueError('AdamStep does not implement Adam(%s=%r)' % (key, group[key]))
    if group.get('foreach') or group.get('fused'):
        raise ValueError('AdamStep replicates the single-tensor Adam only')


class AdamStep:

    def __init__(self, optimizer, param):
        groups = optimizer.param_groups
        if len(groups) != 1 or len(groups[0]['params']) != 1 or groups[0]['params'][0] is not param:
            raise ValueError('AdamStep steps an Adam over exactly one parameter')
        _check_group(groups[0])
        self.optimizer = optimizer
        self.param = param
        self._denom = torch.empty_like(param)

    def step(self):
        state = self.optimizer.state[self.param]
        if not state:
            self.optimizer.step()
            return
        # Read each step: optimizer.load_state_dict() replaces the group (a resume's lr is the
        # checkpoint's).
        group = self.optimizer.param_groups[0]
        _check_group(group)
        beta1, beta2 = group['betas']
        grad = self.param.grad
        exp_avg, exp_avg_sq = state['exp_avg'], state['exp_avg_sq']
        with torch.no_grad():
            state['step'] += 1
            step = state['step'].item()
            exp_avg.mul_(beta1).add_(grad, alpha=1 - beta1)
            exp_avg_sq.mul_(beta2).addcmul_(grad, grad.conj(), value=1 - beta2)
            step_size = group['lr'] / (1 - beta1 ** step)
            torch.sqrt(exp_avg_sq, out=self._denom)
            self._denom.div_(math.sqrt(1 - beta2 ** step)).add_(group['eps'])
            self.param.addcdiv_(exp_avg, self._denom, value=-step_size)
