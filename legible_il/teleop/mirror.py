"""Mirroring a MuJoCo scene in viser: one scene frame per body, carrying that body's visual
geometry, whose poses follow the simulation.

Only the geometry a person should see is sent: the arm's visual meshes (geom group 2; the
convex collision hulls in group 3 are skipped), and the table and objects as boxes and
cylinders. The floor plane is left out (viser draws its own grid). Meshes are sent once; each
update sends only the poses of the bodies that moved, grouped in ``server.atomic()`` so a
browser never draws half of an update. A panel hands that write to viser's event loop
(``post``: :class:`legible_il.teleop.ui.UiLoop`).
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np
import trimesh
import viser
from numpy.typing import NDArray

__all__ = ["SceneMirror"]

_VISUAL_GROUP = 2
_MOVED = 1e-7  # a pose change below this (m, or quaternion units) is not resent
_ROOT = "/sim"


def _rgb(model: mujoco.MjModel, geom: int) -> tuple[int, int, int]:
    """The geom's colour as MuJoCo draws it: its material's colour if it has one."""
    mat = int(model.geom_matid[geom])
    rgba = model.mat_rgba[mat] if mat >= 0 else model.geom_rgba[geom]
    r, g, b = (round(255 * float(c)) for c in rgba[:3])
    return (r, g, b)


def _shown(model: mujoco.MjModel, geom: int) -> bool:
    kind = int(model.geom_type[geom])
    if kind == mujoco.mjtGeom.mjGEOM_MESH:
        return int(model.geom_group[geom]) == _VISUAL_GROUP
    return kind in (mujoco.mjtGeom.mjGEOM_BOX, mujoco.mjtGeom.mjGEOM_CYLINDER)


class SceneMirror:
    """Adds the scene to ``server`` once; :meth:`update` moves it to ``data``'s state."""

    def __init__(
        self,
        server: viser.ViserServer,
        model: mujoco.MjModel,
        colors: dict[str, tuple[int, int, int]] | None = None,
        root: str = _ROOT,
        bodies: tuple[str, ...] | None = None,
        opacity: float | None = None,
        post: Callable[[Callable[[], None]], None] | None = None,
    ) -> None:
        """``colors`` overrides the colour of bodies by name (the panel tells the operator
        which object is the goal, which the observer's render must not); ``bodies`` keeps only
        those bodies and ``opacity`` makes them translucent (the real arm's commanded ghost);
        ``post`` runs each update's write (by default at once, on the caller's thread)."""
        self.server = server
        self._post = post
        self.model = model
        self.root = root
        self.opacity = opacity
        colors = colors or {}
        self.frames: dict[int, viser.FrameHandle] = {}
        self._pos: dict[int, NDArray[np.float64]] = {}
        self._quat: dict[int, NDArray[np.float64]] = {}
        by_body: dict[int, list[int]] = {}
        for geom in range(model.ngeom):
            if _shown(model, geom):
                by_body.setdefault(int(model.geom_bodyid[geom]), []).append(geom)
        for body, geoms in by_body.items():
            name = model.body(body).name or f"body{body}"
            if bodies is not None and name not in bodies:
                continue
            frame = server.scene.add_frame(f"{root}/{name}", show_axes=False)
            self.frames[body] = frame
            for geom in geoms:
                self._add_geom(f"{root}/{name}/g{geom}", geom, colors.get(name))

    def _add_geom(self, node: str, geom: int, color: tuple[int, int, int] | None) -> None:
        model = self.model
        pose = {
            "position": model.geom_pos[geom].copy(),
            "wxyz": model.geom_quat[geom].copy(),
        }
        rgb = color or _rgb(model, geom)
        if self.opacity is not None:
            pose["opacity"] = self.opacity
        kind = int(model.geom_type[geom])
        size = model.geom_size[geom]
        if kind == mujoco.mjtGeom.mjGEOM_MESH:
            mesh = int(model.geom_dataid[geom])
            v0, nv = int(model.mesh_vertadr[mesh]), int(model.mesh_vertnum[mesh])
            f0, nf = int(model.mesh_faceadr[mesh]), int(model.mesh_facenum[mesh])
            vertices = model.mesh_vert[v0 : v0 + nv].astype(np.float32)
            faces = model.mesh_face[f0 : f0 + nf].astype(np.uint32)
            self.server.scene.add_mesh_simple(
                node, vertices, faces, color=rgb, flat_shading=False, **pose
            )
        elif kind == mujoco.mjtGeom.mjGEOM_BOX:
            self.server.scene.add_box(node, color=rgb, dimensions=tuple(2 * size[:3]), **pose)
        else:  # a cylinder along its local z, as MuJoCo's
            cyl = trimesh.creation.cylinder(radius=float(size[0]), height=2 * float(size[1]))
            self.server.scene.add_mesh_simple(
                node,
                np.asarray(cyl.vertices, dtype=np.float32),
                np.asarray(cyl.faces, dtype=np.uint32),
                color=rgb,
                flat_shading=False,
                **pose,
            )

    def update(self, data: mujoco.MjData, force: bool = False) -> int:
        """Move every frame whose body moved to its pose in ``data``; returns how many."""
        moved = []
        for body in self.frames:
            pos, quat = data.xpos[body], data.xquat[body]
            old_pos, old_quat = self._pos.get(body), self._quat.get(body)
            if (
                force
                or old_pos is None
                or old_quat is None
                or np.abs(pos - old_pos).max() > _MOVED
                or np.abs(quat - old_quat).max() > _MOVED
            ):
                moved.append(body)
                self._pos[body], self._quat[body] = pos.copy(), quat.copy()
        if moved:
            poses = [(self.frames[b], self._pos[b], self._quat[b]) for b in moved]

            def write() -> None:
                with self.server.atomic():
                    for frame, pos, quat in poses:
                        frame.position = pos
                        frame.wxyz = quat

            if self._post is not None:
                self._post(write)
            else:
                write()
        return len(moved)
