"""The one exception type of the package's library code."""


class FrictionError(Exception):
    """Bad input, or a file that cannot be used, found by library code: str()
    is one line naming the file or option and, where there is one, the fix.
    Only the command line (friction.cli) turns it into a message and an exit
    status; library code never exits."""
