# SPDX-License-Identifier: BSD-3-Clause
"""Crop a 32-bit XWD screen dump (Xvfb -fbdir's framebuffer) to a PNG.
usage: pvpython xwd_to_png.py SCREEN.xwd OUT.png X0,Y0,X1,Y1"""
import struct
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

data = open(sys.argv[1], "rb").read()
header = struct.unpack(">25I", data[:100])  # XWDFileHeader: 25 big-endian CARD32
size, width, height, byte_order, bytes_per_line, colours = (header[0], header[4], header[5], header[7],
                                                            header[12], header[19])
start = size + 12 * colours  # past the header and its colour map
pixels = np.frombuffer(data[start:start + bytes_per_line * height], dtype=np.uint8)
pixels = pixels.reshape(height, bytes_per_line)[:, :4 * width].reshape(height, width, 4)
rgb = pixels[:, :, [2, 1, 0]] if byte_order == 0 else pixels[:, :, [1, 2, 3]]  # BGRX or XRGB
x0, y0, x1, y1 = (int(v) for v in sys.argv[3].split(","))
rgb = np.ascontiguousarray(rgb[y0:y1, x0:x1][::-1])  # VTK images start at the bottom row
image = vtkImageData()
image.SetDimensions(rgb.shape[1], rgb.shape[0], 1)
image.GetPointData().SetScalars(numpy_to_vtk(rgb.reshape(-1, 3), deep=1))
writer = vtkPNGWriter()
writer.SetFileName(sys.argv[2])
writer.SetInputData(image)
writer.Write()
