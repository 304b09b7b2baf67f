"""paraviewCheck.py: open an OpenFOAM case the way paraFoam does (ParaView's
built-in OpenFOAM reader), check what it shows at the latest time and render
a PNG.  Run through bin/paraviewCheck (xvfb-run + pvpython offscreen).

Checks (each failure is reported; exit status 1 if any failed):
  - the lagrangian cloud exists (unless --cloud none) and holds
    --particles N particles,
  - every --cell-field exists on the internal mesh with finite values,
  - every --cloud-field exists on the cloud with finite values,
  - the PNG was written and shows the checked time (same colour-field range).
"""
import argparse
import os
import sys

import numpy
from paraview import servermanager as sm
from paraview import simple as pv
from vtk.util.numpy_support import vtk_to_numpy

failures = []


def fail(message):
    failures.append(message)
    print("paraviewCheck: FAILED: " + message)


def parseArgs():
    ap = argparse.ArgumentParser(
        prog="paraviewCheck",
        description="Check an OpenFOAM case (mesh + lagrangian cloud) with "
                    "ParaView's OpenFOAM reader and render a PNG.")
    ap.add_argument("case", help="OpenFOAM case directory")
    ap.add_argument("--particles", type=int, metavar="N",
                    help="expected number of particles in the cloud")
    ap.add_argument("--cell-field", nargs="+", action="extend", default=[],
                    metavar="NAME", help="cell fields that must exist (finite)")
    ap.add_argument("--cloud-field", nargs="+", action="extend", default=[],
                    metavar="NAME", help="cloud fields that must exist (finite)")
    ap.add_argument("--cloud", default="demCloud",
                    help="lagrangian cloud name (demCloud); none: a case without particles")
    ap.add_argument("--color-by", metavar="NAME",
                    help="cloud field colouring the particles (default U, else d); "
                         "with --cloud none a cell field (default: the first --cell-field)")
    ap.add_argument("--png", metavar="FILE", help="render mesh outline + particles")
    return ap.parse_args()


def blockByName(multiBlock, name):
    """Child block of a vtkMultiBlockDataSet by its name (None if absent)."""
    if multiBlock is None:
        return None
    for i in range(multiBlock.GetNumberOfBlocks()):
        if multiBlock.HasMetaData(i) and \
           multiBlock.GetMetaData(i).Get(multiBlock.NAME()) == name:
            return multiBlock.GetBlock(i)
    return None


def magnitude(values):
    """Scalars as they are, vectors/tensors (one row per item) by magnitude."""
    values = numpy.asarray(values, dtype=float)
    return values if values.ndim == 1 else numpy.sqrt((values**2).sum(axis=1))


def checkArray(kind, name, data, where):
    """Check that array 'name' exists in vtkDataSetAttributes 'data' and is
    finite; print its range (magnitude range for vectors)."""
    array = data.GetArray(name) if data is not None else None
    if array is None:
        have = [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())] \
            if data is not None else []
        fail("%s field '%s' not found on %s (available: %s)"
             % (kind, name, where, " ".join(sorted(have)) or "none"))
        return
    values = vtk_to_numpy(array).astype(float)
    if values.size == 0:
        fail("%s field '%s' on %s is empty" % (kind, name, where))
        return
    bad = int((~numpy.isfinite(values)).any(axis=-1).sum()) if values.ndim > 1 \
        else int((~numpy.isfinite(values)).sum())
    if bad:
        fail("%s field '%s' on %s has %d non-finite values" % (kind, name, where, bad))
        return
    label = name if values.ndim == 1 else "|%s|" % name
    values = magnitude(values)
    print("  %-6s %-14s n = %-7d min = %-13.6g max = %.6g"
          % (kind, label, values.size, values.min(), values.max()))


def render(reader, time, mesh, cloud, cloudData, colorBy, png):
    """Mesh outline + particles as spheres of their diameter d, coloured by a
    cloud field; without a cloud the mesh surface coloured by a cell field."""
    view = pv.CreateRenderView()
    view.ViewTime = time          # else the view shows the first time step
    view.ViewSize = [1200, 900]
    view.OrientationAxesVisibility = 1

    internal = pv.ExtractBlock(Input=reader, Selectors=["/Root/internalMesh"])
    outline = pv.Show(internal, view)
    outline.SetRepresentationType("Outline")
    outline.AmbientColor = outline.DiffuseColor = [1, 1, 1]

    if cloudData is not None:
        source = pv.ExtractBlock(Input=reader, Selectors=["/Root/lagrangian/" + cloud])
        association, checkedData = "POINTS", cloudData.GetPointData()
        if checkedData.GetArray("d") is not None:
            # Sphere glyph of unit diameter scaled by d: the real particle size
            glyph = pv.Glyph(Input=source, GlyphType="Sphere")
            glyph.ScaleArray = ["POINTS", "d"]
            glyph.ScaleFactor = 1.0
            glyph.GlyphMode = "All Points"
            glyph.GlyphType.ThetaResolution = 12
            glyph.GlyphType.PhiResolution = 12
            shown = pv.Show(glyph, view)
        else:
            shown = pv.Show(source, view)
            shown.SetRepresentationType("Points")
            shown.PointSize = 4
    else:
        source, association, checkedData = internal, "CELLS", mesh.GetCellData()
        shown = outline
        shown.SetRepresentationType("Surface")
    if colorBy:
        pv.ColorBy(shown, (association, colorBy))
        shown.RescaleTransferFunctionToDataRange(True, False)
        shown.SetScalarBarVisibility(view, True)

    view.CameraPosition = [1, -1.6, 0.9]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    pv.Render(view)
    pv.SaveScreenshot(png, view, ImageResolution=view.ViewSize)
    if colorBy:
        # The picture must show the checked time: same range as checked above
        arrays = source.PointData if association == "POINTS" else source.CellData
        shownRange = arrays[colorBy].GetRange(-1)
        checked = magnitude(vtk_to_numpy(checkedData.GetArray(colorBy)))
        scale = max(abs(checked).max(), 1e-300)
        if abs(shownRange[0] - checked.min()) > 1e-9*scale \
           or abs(shownRange[1] - checked.max()) > 1e-9*scale:
            fail("the PNG shows %s in [%g, %g], not the checked time's [%g, %g]"
                 % ((colorBy,) + tuple(shownRange) + (checked.min(), checked.max())))
    # Release the OpenGL context now: left to interpreter shutdown, Xvfb's GLX
    # raises GLXBadContext and pvpython exits with status 1
    pv.Delete(view)
    del view
    if not os.path.isfile(png) or os.path.getsize(png) == 0:
        fail("no PNG written to " + png)
    else:
        print("  png    %s (%d bytes, coloured by %s)"
              % (png, os.path.getsize(png), colorBy or "solid colour"))


def main():
    args = parseArgs()
    case = os.path.abspath(args.case)
    if not os.path.isfile(os.path.join(case, "system", "controlDict")):
        print("paraviewCheck: FAILED: %s is not an OpenFOAM case "
              "(no system/controlDict)" % case)
        return 1

    # The reader opens a (possibly empty) <case>.foam file, as paraFoam does
    foamFile = os.path.join(case, os.path.basename(case) + ".foam")
    if not os.path.exists(foamFile):
        open(foamFile, "w").close()
        print("paraviewCheck: created " + foamFile)

    reader = pv.OpenFOAMReader(FileName=foamFile)
    reader.SkipZeroTime = 0           # a case holding only 0/ is readable too
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues or [])
    if not times:
        print("paraviewCheck: FAILED: no time directories in " + case)
        return 1
    time = max(times)

    cloudRegion = "lagrangian/" + args.cloud
    regions = list(reader.GetProperty("MeshRegions").Available)
    wanted = ["internalMesh"]
    if args.cloud != "none" and cloudRegion in regions:
        wanted.append(cloudRegion)
    reader.MeshRegions = wanted
    reader.CellArrays = list(reader.CellArrays.Available)
    reader.LagrangianArrays = list(reader.LagrangianArrays.Available)
    reader.UpdatePipeline(time)
    data = sm.Fetch(reader)

    print("paraviewCheck: case %s, time %g (of %d times)" % (case, time, len(times)))
    print("  regions available: " + " ".join(regions))

    mesh = blockByName(data, "internalMesh")
    if mesh is None or mesh.GetNumberOfCells() == 0:
        fail("no internal mesh read")
    else:
        b = mesh.GetBounds()
        print("  mesh   %d cells, %d points, bounds x [%g, %g] y [%g, %g] z [%g, %g]"
              % ((mesh.GetNumberOfCells(), mesh.GetNumberOfPoints()) + tuple(b)))
        cd = mesh.GetCellData()
        print("  cell fields: " + (" ".join(sorted(
            cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays()))) or "none"))
    for name in args.cell_field:
        checkArray("cell", name, mesh.GetCellData() if mesh else None, "internalMesh")

    cloudData = blockByName(blockByName(data, "lagrangian"), args.cloud)
    if args.cloud == "none":
        if args.particles is not None or args.cloud_field:
            fail("--particles/--cloud-field given with --cloud none")
    elif cloudData is None:
        fail("cloud '%s' not found at time %g (regions: %s)"
             % (args.cloud, time, " ".join(regions)))
    else:
        n = cloudData.GetNumberOfPoints()
        pd = cloudData.GetPointData()
        print("  cloud  %s: %d particles, fields: %s" % (args.cloud, n, " ".join(sorted(
            pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())))))
        if args.particles is not None and n != args.particles:
            fail("cloud '%s' holds %d particles, expected %d" % (args.cloud, n, args.particles))
        for name in args.cloud_field:
            checkArray("cloud", name, pd, args.cloud)

    if args.png and mesh is not None and (cloudData is not None or args.cloud == "none"):
        if cloudData is not None:
            arrays, where, defaults = cloudData.GetPointData(), "cloud " + args.cloud, ["U", "d"]
        else:
            arrays, where, defaults = mesh.GetCellData(), "internalMesh", args.cell_field
        colorBy = args.color_by or next(
            (f for f in defaults if arrays.GetArray(f) is not None), None)
        if colorBy and arrays.GetArray(colorBy) is None:
            fail("--color-by field '%s' not found on %s" % (colorBy, where))
        else:
            render(reader, time, mesh, args.cloud, cloudData, colorBy,
                   os.path.abspath(args.png))

    if failures:
        print("paraviewCheck: %d check(s) FAILED" % len(failures))
        return 1
    print("paraviewCheck: all checks passed")
    return 0


sys.exit(main())
