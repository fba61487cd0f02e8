"""Reading crater's VTK files with VTK's own XML reader (Debian's
python3-vtk9), for the scripts the tests run."""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader


def _read(reader, path):
    """What `reader` reads from path; exits with its name if VTK cannot read it."""
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK could not read it")
    return reader.GetOutput()


def read_polydata(path):
    """The PolyData of a .vtp."""
    return _read(vtkXMLPolyDataReader(), path)


def read_imagedata(path):
    """The ImageData of a .vti."""
    return _read(vtkXMLImageDataReader(), path)


def collection(pvd):
    """A .pvd's datasets as (time, path) pairs, paths beside the .pvd."""
    pvd = Path(pvd)
    sets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    return [(float(s.get("timestep")), pvd.parent / s.get("file")) for s in sets]
