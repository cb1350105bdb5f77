"""Viewpoints as command-line values: parsed once by tyro where they enter, typed after."""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest
import tyro

from legible_il.task.viewpoint import Viewpoint
from legible_il.task.viewregion import RANDOM, ViewRegion
from legible_il.task.views import (
    ABOVE_THE_TABLE,
    TOP,
    TOP_AND_SIDE,
    ObserverSetsArg,
    RegionArg,
    ViewpointArg,
    ViewpointsArg,
    ViewsConfig,
    choice_text,
    parse_choice,
)


@dataclass(frozen=True)
class _Command:
    """A command with every kind of view value."""

    views: tyro.conf.OmitArgPrefixes[ViewsConfig] = field(default_factory=ViewsConfig)
    viewpoint: ViewpointArg = TOP
    watched: ViewpointsArg = TOP_AND_SIDE
    region: RegionArg = ABOVE_THE_TABLE
    sets: ObserverSetsArg = ()


def _parse(*args: str) -> _Command:
    return tyro.cli(_Command, args=list(args))


def test_the_defaults_are_the_papers_observers_and_every_view_above_the_table():
    cmd = _parse()
    assert cmd.viewpoint == Viewpoint.top() and cmd.watched == (Viewpoint.top(), Viewpoint.side())
    assert cmd.views.viewpoints == TOP_AND_SIDE and cmd.views.view_region == ViewRegion()
    assert cmd.views.region() == ViewRegion() and not cmd.views.draws_random


def test_every_word_becomes_a_typed_value_once():
    cmd = _parse(
        "--viewpoints", "top", "random", "top+side", "400,45",
        "--view-region", "-90:0,10:60", "--hold-out-grid", "45", "25",
        "--viewpoint", "side", "--watched", "-45,30", "--region", "0:90,0:45",
        "--sets", "top+side", "side+-45,30",
    )  # fmt: skip
    assert cmd.views.viewpoints == (TOP, RANDOM, TOP_AND_SIDE, Viewpoint(40.0, 45.0))
    assert cmd.views.draws_random
    assert cmd.views.view_region == ViewRegion((-90.0, 0.0), (10.0, 60.0))
    assert cmd.viewpoint == Viewpoint.side() and cmd.watched == (Viewpoint(-45.0, 30.0),)
    assert cmd.region == ViewRegion((0.0, 90.0), (0.0, 45.0))
    assert cmd.sets == (TOP_AND_SIDE, (Viewpoint.side(), Viewpoint(-45.0, 30.0)))


def test_the_held_out_grid_is_taken_out_of_the_region():
    views = ViewsConfig.parse(("random",), "-180:180,0:90", (90.0, 45.0), 12.0)
    region = views.region()
    assert region.hold_out == tuple(ViewRegion().grid(90.0, 45.0))
    assert region.hold_out_radius == 12.0


@pytest.mark.parametrize(
    ("args", "said"),
    [
        (["--viewpoint", "front"], "unknown viewpoint 'front'"),
        (["--viewpoints", "top", "10,95"], "elevation 95"),
        (["--watched", "random"], "unknown viewpoint 'random'"),  # only --viewpoints draws
        (["--region", "0:400,0:90"], "at most 360 degrees"),
        (["--sets", "top+north"], "unknown viewpoint 'north'"),
    ],
)
def test_a_bad_word_is_refused_at_the_command_line_naming_the_flag(args, said, capsys):
    with pytest.raises(SystemExit) as exit_:
        _parse(*args)
    assert exit_.value.code == 2
    err = " ".join(capsys.readouterr().err.replace("│", " ").split())
    assert f"Error parsing {args[0]}" in err and said in err


def test_help_shows_the_defaults_as_they_are_written(capsys):
    with pytest.raises(SystemExit):
        _parse("--help")
    shown = " ".join(capsys.readouterr().out.replace("│", " ").split())
    assert "--viewpoints VIEW [VIEW ...]" in shown and "(default: top side)" in shown
    assert "(default: -180:180,0:90)" in shown


def test_saved_settings_keep_the_flat_text_layout():
    views = ViewsConfig.parse(("top", "random", "top+side", "-45,30"), "-90:0,0:45", (90, 45))
    assert views.flat() == {
        "viewpoints": ["top", "random", "top+side", "-45,30"],
        "view_region": "-90:0,0:45",
        "hold_out_grid": [90, 45],
        "hold_out_radius": 10.0,
    }
    again = ViewsConfig.parse(**views.flat())
    assert again == views


def test_choices_print_as_they_are_written():
    for text in ("top", "side", "random", "top+side", "-45,30"):
        assert choice_text(parse_choice(text)) == text
