"""The exceptions of the drumroll package. The C++ library's own (src/scenario/input_error.hpp,
src/restart/state_archive.hpp, src/io/durable_file.hpp) arrive as these, with the command line's
message: the file, and where it applies the key and the value."""


class Error(Exception):
    """Any error drumroll reports (the command line's exit codes 2 and 4)."""


class InputError(Error, ValueError):
    """Bad input: a scenario key out of range, of the wrong type or unknown, a file that cannot
    be read, a scene that cannot be built (grains outside their walls, a step above the critical
    step). The message names the file, the key and the value, e.g.
    "ramp.toml: key 'contact.k_n' = -5: must be > 0"."""


class CheckpointError(Error, RuntimeError):
    """A checkpoint that cannot be resumed: missing, corrupt, of another format, scenario or build."""


class WriteError(Error, OSError):
    """An output could not be written (full disk, quota, file size limit, I/O error). The run
    stopped there; the message names the file, the reason and the checkpoint that resumes it."""


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C (KeyboardInterrupt) ended a run: cleanly, with a checkpoint if it was in its time
    loop, as SIGINT ends the command line's. `result` is the interrupted run's `Result` (None if
    it was interrupted while its bed settled: then nothing was written); resume it with
    ``drumroll.run(scenario, out=result.dir, resume=True)``. A KeyboardInterrupt, so a loop of
    runs stops at Ctrl-C unless it catches this."""

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result
