"""Opens a run's frames.pvd in ParaView and saves a screenshot of one time, the particles coloured by
pressure: what docs/PARAVIEW.md tells a user to do by hand, scripted.

    xvfb-run -a pvbatch docs/tools/paraview_screenshot.py RUN_DIR TIME OUT.png

(pvbatch renders offscreen; Debian's ParaView needs an X display even so, which xvfb-run provides.)"""
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
                             PVDReader, SaveScreenshot, Show, Threshold)

run_dir, time, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
reader = PVDReader(FileName=f"{run_dir}/frames.pvd")
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = time
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 700]
view.OrientationAxesVisibility = 0
# Fluid (kind 0) coloured by pressure, walls and dummies grey.
fluid = Threshold(Input=reader)
fluid.Scalars = ["POINTS", "kind"]
fluid.LowerThreshold, fluid.UpperThreshold = 0, 0
walls = Threshold(Input=reader)
walls.Scalars = ["POINTS", "kind"]
walls.LowerThreshold, walls.UpperThreshold = 1, 2
for source, size in ((walls, 3), (fluid, 5)):
    d = Show(source, view)
    d.SetRepresentationType("Points")
    d.PointSize = size
    d.RenderPointsAsSpheres = 1
    if source is walls:
        ColorBy(d, None)
        d.AmbientColor = d.DiffuseColor = [0.6, 0.6, 0.6]
    else:
        ColorBy(d, ("POINTS", "pressure"))
        d.RescaleTransferFunctionToDataRange(True)
        d.SetScalarBarVisibility(view, True)
GetColorTransferFunction("pressure").ApplyPreset("Viridis (matplotlib)", True)
view.InteractionMode = "2D"
view.ResetCamera()
SaveScreenshot(out, view, ImageResolution=[1200, 700])
print("wrote", out)
