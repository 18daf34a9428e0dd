"""smps-run's VTU frames and PVD series opened by VTK's own XML reader (the
one ParaView uses), not by our decoder: every frame parses, carries the
fields the docs list with the right types and sizes, and the series' times
match the frames'. A block in free fall has an exact answer to check the
values against: v = g t for every particle, y = y0 + g t^2 / 2."""

import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import binary

vtkIOXML = pytest.importorskip("vtkmodules.vtkIOXML", reason="python3-vtk9 (scripts/setup installs it)")
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

G = 9.81
SCENES = {
    2: """
name: "free_fall_vtk"
dimension: 2
spacing: 0.01
gravity { y: -9.81 }
fluid { box { min { x: 0 y: 0 } max { x: 0.06 y: 0.06 } } }
domain { min { x: -1 y: -1 } max { x: 1 y: 1 } }
output { end_time: 0.05 output_interval: 0.01 frame_format: VTU }
""",
    # The last axis is vertical: z in 3D.
    3: """
name: "free_fall_vtk_3d"
dimension: 3
spacing: 0.01
gravity { z: -9.81 }
fluid { box { min { x: 0 y: 0 z: 0 } max { x: 0.04 y: 0.04 z: 0.04 } } }
domain { min { x: -1 y: -1 z: -1 } max { x: 1 y: 1 z: 1 } }
output { end_time: 0.05 output_interval: 0.01 frame_format: VTU }
""",
}
COUNT = {2: 36, 3: 64}


def read_vtu(path):
    reader = vtkIOXML.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0, path
    return reader.GetOutput()


@pytest.mark.parametrize("dim", [2, 3])
def test_vtk_reads_every_frame_of_the_series(tmp_path, dim):
    scene = tmp_path / "scene.pbtxt"
    scene.write_text(SCENES[dim])
    out = tmp_path / "out"
    run = subprocess.run([binary("smps-run"), str(scene), "--out", str(out), "--quiet", "--threads", "1"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr

    series = ET.parse(out / "frames.pvd").getroot()
    assert series.get("type") == "Collection"
    datasets = series.find("Collection").findall("DataSet")
    times = [float(d.get("timestep")) for d in datasets]
    np.testing.assert_allclose(times, [0.0, 0.01, 0.02, 0.03, 0.04, 0.05], atol=1e-12)

    y0 = None
    for dataset, t in zip(datasets, times):
        grid = read_vtu(out / dataset.get("file"))
        n = COUNT[dim]
        assert grid.GetNumberOfPoints() == n
        assert grid.GetNumberOfCells() == n  # one vertex cell per particle, so ParaView draws them
        field_time = grid.GetFieldData().GetArray("TimeValue")
        assert field_time is not None and abs(field_time.GetValue(0) - t) < 1e-12
        points = vtk_to_numpy(grid.GetPoints().GetData())
        assert points.shape == (n, 3)
        if dim == 2:
            assert np.all(points[:, 2] == 0.0)
        up = dim - 1
        data = grid.GetPointData()
        arrays = {data.GetArrayName(i): data.GetArray(i) for i in range(data.GetNumberOfArrays())}
        for name in ("velocity", "pressure", "number_density", "kind", "free_surface"):
            assert name in arrays, (name, sorted(arrays))
        assert arrays["velocity"].GetNumberOfComponents() == 3
        velocity = vtk_to_numpy(arrays["velocity"])
        # Free fall: the solver's only force is gravity (p = 0 on a block with no walls).
        np.testing.assert_allclose(velocity[:, up], -G * t, atol=1e-9)
        np.testing.assert_allclose(np.delete(velocity, up, axis=1), 0.0, atol=1e-9)
        if y0 is None:
            y0 = points[:, up].copy()
        # Semi-implicit Euler moves by g t (t + dt) / 2 in place of g t^2 / 2; with dt <= max_dt = 1e-3
        # the difference is at most g t dt / 2 = 2.5e-4 m at t = 0.05 s.
        np.testing.assert_allclose(points[:, up] - y0, -0.5 * G * t * t, atol=0.5 * G * t * 1e-3 + 1e-12)
        assert vtk_to_numpy(arrays["kind"]).dtype == np.uint8
