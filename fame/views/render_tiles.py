"""Tile rendering for :mod:`fame.views.render`: the standard camera and the render window.

Every picture uses the same camera (from the front-left and above, parallel
projection, fitted to the object with a margin). :class:`TileRenderer` holds one
offscreen pyvista/VTK render window (EGL, no display; pyvista is imported only
when a window is made), draws shapes one after another at :data:`_SUPERSAMPLE`
times the final resolution and averages each picture down for smooth edges.
"""

from __future__ import annotations

import math
import os

import numpy as np

from ..errors import FameError
from .render_colours import UNLABELED_COLOUR, _BACKGROUND, _FLOOR, _face_colours

#: Camera azimuth in degrees, from -Y (the front) toward -X (the left).
AZIMUTH = 35.0
#: Camera elevation above the floor plane, in degrees.
ELEVATION = 25.0
#: Empty border around a fitted object, as a fraction of its projected size.
MARGIN = 0.06

_SUPERSAMPLE = 2


# --------------------------------------------------------------------------- camera

def view_direction(azimuth: float = AZIMUTH, elevation: float = ELEVATION) -> np.ndarray:
    """Return the unit vector from the object toward the camera.

    Parameters
    ----------
    azimuth : float
        Degrees from -Y (the front) toward -X (the object's left side).
    elevation : float
        Degrees above the floor.
    """
    az, el = math.radians(azimuth), math.radians(elevation)
    return np.array([-math.sin(az) * math.cos(el), -math.cos(az) * math.cos(el), math.sin(el)])


def fit_view(points, aspect: float, margin: float = MARGIN) -> dict:
    """Fit the standard parallel-projection camera to a point set.

    Parameters
    ----------
    points : (n, 3) float
        Points that must be in view (the shape's vertices and its floor).
    aspect : float
        Width over height of the picture.
    margin : float
        Empty border, as a fraction of the projected size.

    Returns
    -------
    dict
        ``focal_point``, ``position``, ``up`` (3-tuples) and
        ``parallel_scale`` (half the visible height).
    """
    pts = np.asarray(points, dtype=np.float64)
    toward = view_direction()
    right = np.cross(-toward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, -toward)
    centre = 0.5 * (pts.min(0) + pts.max(0))
    x, y = (pts - centre) @ right, (pts - centre) @ up
    focal = centre + right * 0.5 * (x.min() + x.max()) + up * 0.5 * (y.min() + y.max())
    half = max(0.5 * np.ptp(y), 0.5 * np.ptp(x) / aspect, 1e-6)
    diag = max(float(np.linalg.norm(np.ptp(pts, axis=0))), 1e-3)
    return {"focal_point": tuple(focal), "position": tuple(focal + toward * 4 * diag),
            "up": tuple(up), "parallel_scale": half * (1 + 2 * margin)}


# --------------------------------------------------------------------------- geometry

def _pyvista():
    """Import pyvista for offscreen EGL rendering and return the module."""
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista

    pyvista.OFF_SCREEN = True
    return pyvista


def _shape_mesh(pv, shape):
    """Return the shape as :class:`pyvista.PolyData` ready for smooth shading.

    Point normals are split at sharp edges (boxes stay crisp, cylinders round);
    the face colours are the cell array ``rgb``.
    """
    mesh = pv.PolyData.from_regular_faces(np.asarray(shape.vertices, dtype=np.float64),
                                          np.asarray(shape.faces, dtype=np.int64))
    mesh.cell_data["rgb"] = _face_colours(shape)
    mesh = mesh.compute_normals(cell_normals=False, point_normals=True, split_vertices=True,
                                feature_angle=30.0, auto_orient_normals=False)
    mesh.set_active_scalars("rgb", preference="cell")
    return mesh


def _floor_corners(vertices) -> np.ndarray:
    """Return the 4 corners of a floor rectangle a little larger than the footprint."""
    lo, hi = vertices.min(0), vertices.max(0)
    pad = 0.06 * max(hi[0] - lo[0], hi[1] - lo[1], 1e-3)
    z = lo[2] - 1e-3 * max(float(np.linalg.norm(hi - lo)), 1e-3)
    (x0, y0), (x1, y1) = lo[:2] - pad, hi[:2] + pad
    return np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]])


def _floor_mesh(pv, corners):
    """Return the floor rectangle as :class:`pyvista.PolyData`."""
    return pv.PolyData(corners, faces=np.array([4, 0, 1, 2, 3]))


class TileRenderer:
    """One offscreen render window that draws shapes one after another.

    Parameters
    ----------
    width, height : int
        Size of the returned pictures in pixels.
    supersample : int
        The window is this many times larger; pictures are averaged down.
    floor : bool
        Draw a light floor rectangle under each shape.
    """

    #: Surface material of the shapes (pyvista ``add_mesh`` keywords).
    material = {"ambient": 0.25, "diffuse": 0.75, "specular": 0.12, "specular_power": 20}

    def __init__(self, width: int, height: int, supersample: int = _SUPERSAMPLE,
                 floor: bool = True):
        pv = _pyvista()
        self._pv = pv
        self.width, self.height, self.supersample, self.floor = width, height, supersample, floor
        try:
            self._plotter = pv.Plotter(off_screen=True, lighting="none",
                                       window_size=(width * supersample, height * supersample))
        except Exception as exc:  # VTK reports a missing EGL/OpenGL in many ways
            raise FameError(f"cannot open an offscreen render window: {exc}") from None
        self._add_lights()
        self._plotter.set_background(_BACKGROUND)
        self._plotter.enable_parallel_projection()
        self._actors = []

    def _add_lights(self) -> None:
        """A headlight and a key light from above the front-left.

        Balanced so that top faces show their label colour at full brightness,
        front faces a little darker and left faces darker still.
        """
        pv = self._pv
        self._plotter.add_light(pv.Light(light_type="headlight", intensity=0.7))
        self._plotter.add_light(pv.Light(position=(-0.3, -0.5, 1.0), focal_point=(0, 0, 0),
                                         light_type="scene light", intensity=0.82))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        """Release the render window."""
        if self._plotter is not None:
            self._plotter.close()
            self._plotter = None

    def _clear(self) -> None:
        for actor in self._actors:
            self._plotter.remove_actor(actor, render=False)
        self._actors = []

    def _add_shape(self, shape) -> None:
        actor = self._plotter.add_mesh(
            _shape_mesh(self._pv, shape), scalars="rgb", rgb=True, preference="cell",
            show_scalar_bar=False, render=False, **self.material)
        actor.prop.interpolation = "phong"  # uses the split point normals
        self._actors.append(actor)

    def _add_ghost(self, shape) -> None:
        actor = self._plotter.add_mesh(
            _shape_mesh(self._pv, shape), color=UNLABELED_COLOUR, opacity=0.35,
            show_scalar_bar=False, render=False, **self.material)
        self._actors.append(actor)

    def _add_points(self, points, rgb) -> None:
        cloud = self._pv.PolyData(np.asarray(points, dtype=np.float64))
        cloud.point_data["rgb"] = np.asarray(np.clip(rgb, 0, 1) * 255, dtype=np.uint8)
        actor = self._plotter.add_mesh(
            cloud, scalars="rgb", rgb=True, render_points_as_spheres=True,
            point_size=3.5 * self.supersample, show_scalar_bar=False, render=False)
        self._actors.append(actor)

    def _add_floor(self, corners) -> None:
        actor = self._plotter.add_mesh(
            _floor_mesh(self._pv, corners), color=_FLOOR, lighting=False,
            show_scalar_bar=False, render=False)
        self._actors.append(actor)

    def _place_camera(self, points) -> None:
        view = fit_view(points, self.width / self.height)
        cam = self._plotter.camera
        cam.focal_point, cam.position, cam.up = view["focal_point"], view["position"], view["up"]
        cam.parallel_projection = True
        cam.parallel_scale = view["parallel_scale"]
        self._plotter.camera_set = True
        self._plotter.renderer.ResetCameraClippingRange()

    def render(self, shape, overlay=None) -> np.ndarray:
        """Draw one shape with the standard camera.

        Parameters
        ----------
        shape : fame.geometry.shape.Shape
        overlay : tuple of ((k, 3) float, (k, 3) float), optional
            Points and their RGB colours (0..1) to draw as dots over the shape,
            which is then drawn as a translucent grey ghost.

        Returns
        -------
        (height, width, 3) uint8
            The picture.
        """
        if len(shape.vertices) == 0 or len(shape.faces) == 0:
            raise FameError(f"shape {shape.id} has an empty mesh")
        self._clear()
        if overlay is None:
            self._add_shape(shape)
        else:
            self._add_ghost(shape)
            self._add_points(*overlay)
        points = np.asarray(shape.vertices, dtype=np.float64)[np.unique(shape.faces)]
        if self.floor:
            corners = _floor_corners(points)
            self._add_floor(corners)
            points = np.concatenate([points, corners])
        self._place_camera(points)
        self._plotter.render()  # pyvista renders by itself only for the first screenshot
        img = np.asarray(self._plotter.screenshot(None, return_img=True))[..., :3]
        return _downsample(img, self.supersample, self.height, self.width)


def _downsample(img: np.ndarray, factor: int, height: int, width: int) -> np.ndarray:
    """Average ``factor x factor`` pixel blocks of ``img`` into a ``height x width`` picture."""
    img = img[:height * factor, :width * factor].astype(np.float32)
    img = img.reshape(height, factor, width, factor, 3).mean(axis=(1, 3))
    return np.round(img).astype(np.uint8)
