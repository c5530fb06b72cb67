"""The one exception type for user mistakes: the CLI prints its message as one line."""


class NaoLabError(Exception):
    """Bad input (a malformed file, an unknown value): the message says what and where."""


class WorldDied(NaoLabError):
    """A world's server or child process stopped answering under a trial (the league's 2026 server,
    rcssserver3d): the evaluator starts a new world and runs the trial again, as for a worker's death."""
