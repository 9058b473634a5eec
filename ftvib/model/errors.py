"""Errors that name the input field at fault.

Every bad input raises :class:`InputError`; the CLI turns it into one line on stderr and
exit status 2.
"""


class InputError(ValueError):
    """A user input that cannot be used.

    Parameters
    ----------
    field
        The name of the offending input (a config key such as ``beam.Jz`` or a CLI option
        such as ``--speed``).
    problem
        What is wrong with it, in a few words.
    """

    def __init__(self, field: str, problem: str) -> None:
        self.field = field
        self.problem = problem
        super().__init__(f"{field}: {problem}")
