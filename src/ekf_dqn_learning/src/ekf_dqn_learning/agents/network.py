"""The paper's fully connected Q-network (Section 6: input, 200, 200, actions; ReLU)."""

import torch
from torch import nn


class QNetwork(nn.Module):

    def __init__(self, state_dim, num_actions, hidden_layers=(200, 200)):
        super().__init__()
        layers = []
        width = state_dim
        for hidden in hidden_layers:
            layers += [nn.Linear(width, hidden), nn.ReLU()]
            width = hidden
        layers.append(nn.Linear(width, num_actions))
        self.layers = nn.Sequential(*layers)

    def forward(self, states: torch.Tensor) -> torch.Tensor:
        return self.layers(states)
