"""ONNX export of the classifier, checked against OpenCV's DNN module."""
import cv2
import numpy as np
import torch

from . import model

# OpenCV 4.6's ONNX importer handles MobileNetV2's ReLU6 (Clip) only as opset 10.
OPSET = 10


def export_onnx(net, path, height, width, wrapper=model.WithSoftmax):
    wrapped = wrapper(net).eval()
    torch.onnx.export(wrapped, torch.zeros(1, 4, height, width), path, opset_version=OPSET,
                      input_names=['rgbd'], output_names=['p'])


def opencv_probabilities(onnx_path, inputs):
    net = cv2.dnn.readNetFromONNX(onnx_path)
    out = []
    for x in inputs:
        net.setInput(x[None])
        out.append(net.forward()[0].copy())
    return np.array(out)


def parity(net, onnx_path, inputs, wrapper=model.WithSoftmax):
    """Largest |p_opencv - p_torch| over the given inputs."""
    with torch.no_grad():
        ref = wrapper(net).eval()(torch.from_numpy(inputs)).numpy()
    return float(np.max(np.abs(opencv_probabilities(onnx_path, inputs) - ref))), ref
