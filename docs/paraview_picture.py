# The picture docs/paraview.png from a run's raw.xdmf: u_x in colour, membranes as black
# loops, at the last field snapshot. ParaView 5.11 (Debian: paraview, python3-paraview; without a
# display: Xvfb :94 -ac & DISPLAY=:94):  pvpython docs/paraview_picture.py raw.xdmf picture.png
import sys
from paraview.simple import *
r = XDMFReader(FileNames=[sys.argv[1]])
r.UpdatePipelineInformation()
t = max(r.TimestepValues)
view = CreateView('RenderView')
view.ViewSize = [1100, 460]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.ViewTime = t
fields = ExtractBlock(Input=r)
fields.Selectors = ['/Root/fields']
membranes = ExtractBlock(Input=r)
membranes.Selectors = ['/Root/membranes']
fd = Show(fields, view)
fd.Representation = 'Surface'
ColorBy(fd, ('POINTS', 'velocity_x'))
lut = GetColorTransferFunction('velocity_x')
lut.ApplyPreset('Viridis (matplotlib)', True)
fd.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = 'u_x (lattice units)'
bar.ComponentTitle = ''
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
md = Show(membranes, view)
md.DiffuseColor = [0, 0, 0]
md.AmbientColor = [0, 0, 0]
md.ColorArrayName = ['POINTS', '']
md.LineWidth = 2.0
view.ResetCamera()
view.CameraParallelProjection = 1
Render(view)
view.ResetCamera()
fields.UpdatePipeline(t)
b = fields.GetDataInformation().GetBounds()
view.CameraFocalPoint = [0.5 * (b[0] + b[1]) + 0.08 * (b[1] - b[0]), 0.5 * (b[2] + b[3]), 0]
view.CameraPosition = [view.CameraFocalPoint[0], view.CameraFocalPoint[1], 100]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelScale = 0.5 * (b[3] - b[2]) * 1.25
SaveScreenshot(sys.argv[2], view, ImageResolution=[1100, 460])
print('time', t)
