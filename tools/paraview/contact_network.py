"""A crater run's VTK captures in ParaView, from the command line.

    pvpython tools/paraview/contact_network.py RUN [--png FILE] [--time T] [--size W H]
                                               [--window X0 X1 Y0 Y1] [--log] [--min-force F]

RUN is a run folder written with output.vtk_every (an impact or a bed
preparation). Opens its particles.pvd and contacts.pvd as one time series
each, prints the number of captures and, at the first and the last time, the
number of particles (points) and contacts (lines), then, with --png, draws the
capture at --time (default: the last) offscreen: the grains as grey disks
(their radius), the contact network as lines coloured by the normal force
k_n delta, with a colour bar (--log: on a log scale, as forces in a
granular bed span decades; --min-force: the colour scale's low end, weaker
contacts drawn in its colour), framed on every particle or on --window (in d_g).
Under Debian's pvpython (python3-paraview) with
no display, run it under xvfb-run.
"""
import argparse
import sys
from pathlib import Path

from paraview import simple as pv


def counts(source, time):
    source.UpdatePipeline(time)
    info = source.GetDataInformation()
    return info.GetNumberOfPoints(), info.GetNumberOfCells()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--png", type=Path)
    parser.add_argument("--time", type=float)
    parser.add_argument("--size", type=int, nargs=2, default=(1600, 900))
    parser.add_argument("--window", type=float, nargs=4, metavar=("X0", "X1", "Y0", "Y1"))
    parser.add_argument("--log", action="store_true")
    parser.add_argument("--min-force", type=float)
    a = parser.parse_args()
    particles = pv.PVDReader(FileName=str(a.run / "particles.pvd"))
    contacts = pv.PVDReader(FileName=str(a.run / "contacts.pvd"))
    times = list(particles.TimestepValues) if particles.TimestepValues else [0.0]
    if list(contacts.TimestepValues or [0.0]) != times:
        sys.exit(f"{a.run}: particles.pvd and contacts.pvd have different times")
    print(f"{len(times)} captures, t = {times[0]:g} .. {times[-1]:g}")
    for t in (times[0], times[-1]):
        n_particles, _ = counts(particles, t)
        _, n_contacts = counts(contacts, t)
        print(f"t = {t:g}: {n_particles} particles, {n_contacts} contacts")
    if not a.png:
        return
    t = a.time if a.time is not None else times[-1]
    view = pv.CreateRenderView()
    view.ViewSize = list(a.size)
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.ViewTime = t
    # Spheres seen from above in a parallel projection, lit flat: disks of
    # the particles' radii (ParaView's 2D circle glyph is an octagon).
    disks = pv.Glyph(Input=particles, GlyphType="Sphere")
    disks.GlyphType.ThetaResolution = 48
    disks.GlyphType.PhiResolution = 8
    disks.ScaleArray = ["POINTS", "radius"]
    disks.ScaleFactor = 2.0  # the sphere glyph has unit diameter
    disks.GlyphMode = "All Points"
    shown = pv.Show(disks, view)
    pv.ColorBy(shown, None)
    shown.AmbientColor = shown.DiffuseColor = [0.84, 0.84, 0.84]
    shown.Ambient, shown.Diffuse, shown.Specular = 1.0, 0.0, 0.0
    # The network above every sphere (the ball's included), so no disk hides it.
    lifted = pv.Transform(Input=contacts)
    lifted.Transform.Translate = [0.0, 0.0, 100.0]
    lines = pv.Show(lifted, view)
    pv.ColorBy(lines, ("CELLS", "normal_force"))
    lines.LineWidth = 2.0
    lut = pv.GetColorTransferFunction("normal_force")
    lut.ApplyPreset("Inferno (matplotlib)", True)
    lut.InvertTransferFunction()
    lines.RescaleTransferFunctionToDataRange(False, True)
    if a.min_force is not None:
        low, high = lut.RGBPoints[0], lut.RGBPoints[-4]
        lut.RescaleTransferFunction(max(a.min_force, low), high)
    if a.log:
        lut.UseLogScale = 1
    lines.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "normal force k_n delta [m_g g]"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [0.88, 0.25]
    bar.ScalarBarLength = 0.5
    caption = pv.Text(Text=f"t = {t:.3g}")
    shown_caption = pv.Show(caption, view)
    shown_caption.Color = [0, 0, 0]
    shown_caption.FontSize = 14
    shown_caption.WindowLocation = "Upper Left Corner"
    # Framed on the particles (the lifted network would widen a reset
    # camera's box), after the first render, which resets the camera.
    pv.Render(view)
    particles.UpdatePipeline(t)
    x0, x1, y0, y1, _, _ = particles.GetDataInformation().GetBounds()
    r = particles.GetDataInformation().GetPointDataInformation().GetArrayInformation("radius").GetComponentRange(0)[1]
    x0, x1, y0, y1 = (x0 - r, x1 + r, y0 - r, y1 + r) if not a.window else a.window
    # A margin on the right for the colour bar.
    x1 += 0.22 * (x1 - x0)
    view.CameraParallelProjection = 1
    view.InteractionMode = "2D"
    view.CameraFocalPoint = [(x0 + x1) / 2, (y0 + y1) / 2, 0.0]
    view.CameraPosition = [(x0 + x1) / 2, (y0 + y1) / 2, 5000.0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 1.02 * max(y1 - y0, (x1 - x0) * a.size[1] / a.size[0]) / 2
    pv.Render(view)
    pv.SaveScreenshot(str(a.png), view, ImageResolution=list(a.size))
    print(f"wrote {a.png} (t = {t:g})")


if __name__ == "__main__":
    main()
