"""The panel's scene: the observer's viewpoint and where the goal and the distractor stand.

Scene k of a session is drawn from (seed, k), ambiguous for the viewpoint; with a random view
per episode the viewpoint is drawn with each scene, from its own stream of the same (seed, k).
The operator may place the objects by hand (dragged, or typed table coordinates; the scene's
seed is then -1). Nothing changes while an episode records. Control thread only.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.simulation import Simulation
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.viewregion import ViewRegion
from legible_il.teleop.gizmos import Gizmos
from legible_il.teleop.mirror import SceneMirror
from legible_il.teleop.page import Page
from legible_il.teleop.session import EpisodeSession
from legible_il.teleop.workspace import Workspace

__all__ = ["Scenes"]


class Scenes:
    """The viewpoint and the objects; :meth:`bind` gives it the simulation (or the real arm's
    twin), the handles and the mirror once the panel has built them."""

    def __init__(
        self,
        viewpoint: Viewpoint,
        seed: int,
        task: TaskConfig,
        workspace: Workspace,
        session: EpisodeSession,
        pages: Callable[[], Sequence[Page]],
        say: Callable[[str], None],
        post: Callable[[Callable[[], None]], None] = lambda write: write(),
    ) -> None:
        """``post`` runs the writes to the pages and handles (the panel's: on viser's loop)."""
        self.viewpoint = viewpoint
        self.random_views = False
        """Draw a fresh observer view (and a scene for it) for every episode."""
        self.seed = seed
        self.scene_seed = -1
        """Seed of the scene drawn (-1: placed by hand)."""
        self.task = task
        self.workspace = workspace
        self._session = session
        self._pages = pages
        self._say = say
        self._post = post
        self._index = 0

    def bind(self, sim: Simulation, gizmos: Gizmos, mirror: SceneMirror) -> None:
        self._sim, self._gizmos, self._mirror = sim, gizmos, mirror

    # -- the viewpoint ---------------------------------------------------------------------

    def set_viewpoint(self, viewpoint: Viewpoint) -> None:
        if refused := self._session.refuse_change("viewpoint"):
            self._say(refused)
        else:
            self.random_views = False
            self.viewpoint = viewpoint
            self._say(f"observer: {viewpoint}")
        self.show_viewpoint()

    def set_random_views(self) -> None:
        """From now on a fresh view per episode, uniform over every observer above the table
        (drawn with each new scene: now, after each save and on New scene)."""
        if refused := self._session.refuse_change("viewpoint"):
            self._say(refused)
        else:
            self.random_views = True
            self.draw()
            self._say(f"a random observer per episode; this one: {self.viewpoint}")
        self.show_viewpoint()

    def show_viewpoint(self) -> None:
        """Put every page's viewpoint controls on the panel's viewpoint (after a change, or
        a refused one)."""
        pages, vp, random, gizmos = self._pages(), self.viewpoint, self.random_views, self._gizmos

        def write() -> None:
            gizmos.face(vp.up)
            for page in pages:
                page.show_viewpoint(vp, random)

        self._post(write)

    # -- the objects -----------------------------------------------------------------------

    def new_scene(self) -> None:
        """A new random scene, ambiguous for the current viewpoint."""
        if refused := self._session.refuse_change("scene"):
            self._say(refused)
            return
        self.draw()
        self._say(f"new scene for the {self.viewpoint} observer (seed {self.scene_seed})")

    def continue_from(self, index: int) -> None:
        """Draw scene ``index`` of the session's sequence next: a resumed dataset with
        ``index`` episodes goes on with new scenes, as ``generate`` does."""
        self._index = index

    def draw(self) -> None:
        """The next scene of the session's sampler (and its view, with random views)."""
        seq = np.random.SeedSequence([self.seed, self._index])
        if self.random_views:  # the view from its own stream of the same (seed, index)
            view_seq = np.random.SeedSequence([self.seed, self._index, 21])
            self.viewpoint = ViewRegion().sample(np.random.default_rng(view_seq))
            self.show_viewpoint()
        self._index += 1
        self.scene_seed = int(seq.generate_state(1, dtype=np.uint32)[0])
        scene = sample_scene(self.task, self.viewpoint, self.scene_seed)
        self.place(scene.goal, scene.distractor)

    def set_objects(
        self, goal: ArrayLike | None = None, distractor: ArrayLike | None = None
    ) -> None:
        """Place the goal and/or the distractor by hand (kept on the table)."""
        sim = self._sim
        if refused := self._session.refuse_change("scene"):
            self._say(refused)
            self.place(sim.goal, sim.distractor)  # the gizmos go back
            return
        ws, z = self.workspace, self.task.object_height

        def on_table(p: ArrayLike | None, current: NDArray[np.float64]) -> NDArray[np.float64]:
            if p is None:
                return current
            q = np.asarray(p, dtype=float)
            return np.array([np.clip(q[0], *ws.object_x), np.clip(q[1], *ws.object_y), z])

        self.place(on_table(goal, sim.goal), on_table(distractor, sim.distractor))
        self.scene_seed = -1
        self._say("scene placed by hand")

    def place_typed(self, goal_xy: ArrayLike, distractor_xy: ArrayLike) -> None:
        """Place both objects at typed table coordinates (x, y), m: the operator measures
        where the physical objects stand."""
        z = self.task.object_height
        g, d = np.asarray(goal_xy, dtype=float), np.asarray(distractor_xy, dtype=float)
        self.set_objects(goal=(g[0], g[1], z), distractor=(d[0], d[1], z))

    def place(self, goal: ArrayLike, distractor: ArrayLike) -> None:
        """Put the objects there (the simulation, the handles, every page, the 3D view)."""
        sim = self._sim
        sim.set_objects(goal, distractor)
        g, d, gizmos, pages = sim.goal.copy(), sim.distractor.copy(), self._gizmos, self._pages()
        up = self.viewpoint.up

        def write() -> None:
            gizmos.place(g, d)
            gizmos.face(up)
            for page in pages:
                page.show_objects(g, d)

        self._post(write)
        self._mirror.update(sim.data)

    def put_back(self) -> None:
        """Put the handles back on the objects (a watcher dragged one)."""
        self.place(self._sim.goal, self._sim.distractor)
