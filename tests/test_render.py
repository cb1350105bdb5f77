import numpy as np
import pytest
from PIL import Image

from legible_il.errors import UserError
from legible_il.render import RenderConfig, render
from legible_il.task.viewpoint import Viewpoint


def test_render_writes_the_scene_from_the_viewpoint(tmp_path):
    top = render(
        RenderConfig(
            viewpoint=Viewpoint.top(), output=tmp_path / "top.png", seed=3, width=160, height=120
        )
    )
    side = render(
        RenderConfig(
            viewpoint=Viewpoint.side(), output=tmp_path / "side.png", seed=3, width=160, height=120
        )
    )
    a = np.asarray(Image.open(tmp_path / "top.png"))
    b = np.asarray(Image.open(tmp_path / "side.png"))
    assert a.shape == b.shape == (120, 160, 3)
    assert a.std() > 10 and not np.array_equal(a, b)
    assert top["viewpoint"] == "top" and len(top["goal"]) == 3
    assert side["goal"] != top["goal"]  # each scene is ambiguous for its own viewpoint


def test_same_seed_same_picture(tmp_path):
    for name in ("a", "b"):
        render(
            RenderConfig(
                viewpoint=Viewpoint(-45, 30),
                output=tmp_path / f"{name}.png",
                seed=1,
                width=64,
                height=48,
            )
        )
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"width": 4}, "--width 4"),
        ({"output": "x.jpg"}, "must end in .png"),
        ({"output": "nope/x.png"}, "does not exist"),
    ],
)
def test_bad_input(kwargs, message, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    from pathlib import Path

    if "output" in kwargs:
        kwargs["output"] = Path(kwargs["output"])
    with pytest.raises(UserError, match=message):
        render(RenderConfig(**kwargs))
