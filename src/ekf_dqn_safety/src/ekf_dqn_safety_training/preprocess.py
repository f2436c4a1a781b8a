"""Frames to network input, the same arithmetic as safety_core's makeBlob()."""
import numpy as np

# ImageNet statistics for r, g, b (the pretrained backbone expects them); depth is
# scaled to [0, 1] by DEPTH_CLIP, missing readings are 0, then centred like the others.
MEAN = (0.485, 0.456, 0.406, 0.5)
STD = (0.229, 0.224, 0.225, 0.3)
DEPTH_CLIP = 4.5


def to_input(rgb, depth, mean=MEAN, std=STD, depth_clip=DEPTH_CLIP):
    """rgb N x H x W x 3 uint8, depth N x H x W float32 -> N x 4 x H x W float32."""
    rgb = np.asarray(rgb)
    depth = np.asarray(depth, dtype=np.float32)
    n, h, w = depth.shape
    out = np.empty((n, 4, h, w), np.float32)
    mean = np.asarray(mean, np.float32)
    std = np.asarray(std, np.float32)
    for c in range(3):
        out[:, c] = (rgb[..., c].astype(np.float32) / np.float32(255.0) - mean[c]) / std[c]
    d = np.where(np.isfinite(depth), np.clip(depth, 0.0, depth_clip) / np.float32(depth_clip),
                 np.float32(0.0)).astype(np.float32)
    out[:, 3] = (d - mean[3]) / std[3]
    return out
