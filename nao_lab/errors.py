"""The one exception type for user mistakes: the CLI prints its message as one line."""


class NaoLabError(Exception):
    """Bad input (a malformed file, an unknown value): the message says what and where."""
