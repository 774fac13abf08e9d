"""The sweep's exceptions (the command line turns them into `friction sweep: ...`)."""
from ..errors import FrictionError


class SweepError(FrictionError):
    """A sweep that cannot go on: bad arguments, a file that cannot be
    written or used; str() names the option or file and the fix."""


class PointSkipped(SweepError):
    """A point that cannot be run or tabled now; str() says why and how to fix it."""
