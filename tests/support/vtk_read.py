"""Reading crater's VTK files with VTK's own XML reader (Debian's
python3-vtk9), for the scripts the tests run."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader


def read_polydata(path):
    """The PolyData of a .vtp; exits with its name if VTK cannot read it."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK could not read it")
    return reader.GetOutput()


def read_imagedata(path):
    """The ImageData of a .vti; exits with its name if VTK cannot read it."""
    reader = vtkXMLImageDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK could not read it")
    return reader.GetOutput()


def collection(pvd):
    """A .pvd's datasets as (time, path) pairs, paths beside the .pvd."""
    pvd = Path(pvd)
    sets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    return [(float(s.get("timestep")), pvd.parent / s.get("file")) for s in sets]
