"""The exceptions of the crater module.

Each carries the message exactly as the command line prints it; the C++
half (python/bind_errors.cpp) raises them from the C++ exceptions of the
same names.
"""


class RecipeError(ValueError):
    """A recipe refused: every problem, one a line, with file, line and key
    (as `crater run` and `crater check` print them). ``messages`` lists them."""

    def __init__(self, message, messages=None):
        super().__init__(message)
        self.messages = list(messages) if messages is not None else str(message).splitlines()


class BedFileError(ValueError):
    """A .bed file the C++ loader refuses (the message starts with its path)."""


class OutputError(OSError):
    """A run folder that cannot be made: one that holds a run (give
    overwrite=True or another out), a file in its place, no permission."""


class HealthError(RuntimeError):
    """A health check stopped the stepping. ``report`` names the step, the
    particle, its neighbours and contacts; for crater.run, ``folder`` is
    where the run was kept (NAME.failed, the report in health_failure.txt)."""

    def __init__(self, message, report="", folder=None):
        super().__init__(message)
        self.report = report
        self.folder = folder


class RunInterrupted(KeyboardInterrupt):
    """crater.run stopped by Ctrl-C: the run ended at a whole step and its
    work is kept in ``folder`` (NAME.interrupted, with a checkpoint for an
    impact or a bed preparation: `crater run --resume FOLDER` continues it)."""

    def __init__(self, message, folder):
        super().__init__(message)
        self.folder = folder
