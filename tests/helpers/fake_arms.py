"""A maker of FakeXArmAPIs for tests: the robot asks for an API by address, the test keeps
every one made (the real SDK's ``XArmAPI`` is what it stands in for)."""

from typing import Any

from legible_il.robots.fake_xarm import FakeXArmAPI


class Fakes:
    """Builds FakeXArmAPIs as the robot asks for them (``make_api``), and keeps them."""

    def __init__(self, **kwargs: Any) -> None:
        self.kwargs = kwargs
        """Passed to every FakeXArmAPI (start pose, device type, serial number...)."""
        self.made: list[FakeXArmAPI] = []

    def __call__(self, ip: str) -> FakeXArmAPI:
        self.made.append(FakeXArmAPI(ip, is_radian=True, do_not_open=True, **self.kwargs))
        return self.made[-1]

    @property
    def fake(self) -> FakeXArmAPI:
        """The latest one made."""
        assert self.made, "no FakeXArmAPI was made yet"
        return self.made[-1]
