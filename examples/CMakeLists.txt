# Programs that use csi's outputs the way a deployer would, outside the training stack.
add_subdirectory(onnx-drive)
