"""The classifier: an image backbone whose first convolution takes 4 channels (RGB-D)."""
import torch
import torchvision

ARCHS = ('mobilenet_v2', 'mobilenet_v2_11', 'resnet18', 'resnet50')
# MobileNetV2 and its truncations: how many of its 19 feature blocks are kept. At 80 x 60 px
# the last eight blocks cost more than half of the inference (their weights, not their tiny
# feature maps); the first eleven end at stride 16 with 64 channels.
MOBILENET_BLOCKS = {'mobilenet_v2': 19, 'mobilenet_v2_11': 11}
PRETRAINED_ARCHS = tuple(MOBILENET_BLOCKS)


def widen_first_conv(conv):
    """The same convolution with a 4th (depth) input channel; pretrained RGB filters are
    kept and the depth filter starts as their mean, as is usual when adding a channel."""
    wide = torch.nn.Conv2d(4, conv.out_channels, conv.kernel_size, conv.stride, conv.padding,
                           bias=conv.bias is not None)
    with torch.no_grad():
        wide.weight[:, :3] = conv.weight
        wide.weight[:, 3] = conv.weight.mean(dim=1)
        if conv.bias is not None:
            wide.bias.copy_(conv.bias)
    return wide


def build(arch, pretrained_weights=None, outputs=2):
    """arch in ARCHS. pretrained_weights: a torchvision state dict path (PRETRAINED_ARCHS
    only: a truncated MobileNetV2 keeps the pretrained weights of the blocks it keeps);
    without it every weight is randomly initialised (trained from scratch). outputs: the
    head's width (2 classes for person_near, one logit per column bin for person_columns)."""
    if arch not in ARCHS:
        raise ValueError('arch must be one of %s, got %r' % (', '.join(ARCHS), arch))
    if arch in MOBILENET_BLOCKS:
        net = torchvision.models.mobilenet_v2()
        if pretrained_weights:
            net.load_state_dict(torch.load(pretrained_weights, map_location='cpu'))
        net.features[0][0] = widen_first_conv(net.features[0][0])
        net.features = net.features[:MOBILENET_BLOCKS[arch]]
        net.classifier[1] = torch.nn.Linear(net.features[-1].out_channels, outputs)
        return net
    if pretrained_weights:
        raise ValueError('no pretrained weights are available here for %s' % arch)
    net = getattr(torchvision.models, arch)()
    net.conv1 = widen_first_conv(net.conv1)
    net.fc = torch.nn.Linear(net.fc.in_features, outputs)
    return net


def describe(arch):
    """The architecture as the model card names it."""
    blocks, full = MOBILENET_BLOCKS.get(arch), MOBILENET_BLOCKS['mobilenet_v2']
    if blocks is not None and blocks < full:
        return ('%s (MobileNetV2\'s first %d of its %d feature blocks, then global average '
                'pooling)' % (arch, blocks, full))
    return arch


class WithSoftmax(torch.nn.Module):
    """What is exported: class probabilities (not near, near) instead of logits."""

    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, x):
        return torch.softmax(self.net(x), dim=1)


class WithSigmoid(torch.nn.Module):
    """What the column model exports: p(person in bin) per bin instead of logits."""

    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, x):
        return torch.sigmoid(self.net(x))
