#!/usr/bin/python3
"""Runs many figure jobs in one Python process, one after the other: `dualcap reproduce` starts
it once instead of one interpreter per figure script, which spent most of each job's time
starting Python and importing matplotlib.

    figure_server.py [--channel FD]

Each job is one line of JSON, {"script": PATH, "args": [ARG, ...]}: the script is run as if
started as `python3 PATH ARG...` (sys.argv is set, its top-level code runs, then its
main(argv) if it has one) and the job is answered with one line holding its exit status (0
made, 3 matplotlib missing, other statuses failed). Jobs are read from FD and answered on it
(dualcap passes a socket); without --channel, from stdin and on stdout, for trying by hand. The
scripts' own output goes to stdout and stderr as when they run alone. The server ends at the
end of its input, or by SIGTERM or SIGINT (exit status 128 + the signal, no traceback), in the
middle of a job too: the job's temporary files are removed (dualcap_plot.save_atomically)."""

import argparse
import json
import os
import runpy
import signal
import sys
import traceback


class Ended(SystemExit):
    """A signal ended the server. A SystemExit, so that the scripts' cleanups (`except
    BaseException`, `finally`) run; told apart from a job's own sys.exit(), which ends only
    the job."""


def end(number, frame):
    raise Ended(128 + number)


def preload():
    """Imports what the figure scripts use while dualcap still runs the sweep, so that the first
    job does not wait for it. A missing package is the scripts' to report (exit status 3)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot  # noqa: F401
        import numpy  # noqa: F401
        import PIL.Image  # noqa: F401
    except ImportError:
        pass


def exit_status(code):
    """The status a process would exit with for sys.exit(code)."""
    if code is None:
        return 0
    if isinstance(code, int):
        return code & 0xFF
    print(code, file=sys.stderr)
    return 1


def flush_stdout():
    """As dualcap_plot.say: a reader of stdout that went away is not a failure of the figures."""
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)


def run_job(script, args):
    """Runs one script as its own process would and returns its exit status. What a script may
    change for the next one is put back: sys.argv and sys.path, matplotlib's rcParams and its
    open figures."""
    saved_argv, saved_path = sys.argv, list(sys.path)
    matplotlib = sys.modules.get("matplotlib")
    saved_rc = matplotlib.rcParams.copy() if matplotlib is not None else None
    sys.argv = [script] + list(args)
    try:
        # Not "__main__": the script's own `if __name__ == "__main__"` would call sys.exit.
        namespace = runpy.run_path(script, run_name="__figure_job__")
        main = namespace.get("main")
        return exit_status(main(list(args)) if callable(main) else 0)
    except Ended:
        raise
    except SystemExit as stop:
        return exit_status(stop.code)
    except Exception:
        traceback.print_exc()
        return 1
    finally:
        sys.argv, sys.path[:] = saved_argv, saved_path
        pyplot = sys.modules.get("matplotlib.pyplot")
        if pyplot is not None:
            pyplot.close("all")
        matplotlib = sys.modules.get("matplotlib")
        if matplotlib is not None:
            if saved_rc is None:
                matplotlib.rcdefaults()
            else:
                # dict.update: rcParams.update would validate every entry again, and the
                # backend is left as the job found it (Agg).
                dict.update(matplotlib.rcParams, {k: v for k, v in saved_rc.items() if k != "backend"})
        flush_stdout()


def answer(out, status):
    os.write(out, f"{status}\n".encode())


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--channel", type=int, default=None, help="read jobs from and answer on this descriptor")
    args = parser.parse_args(argv)
    signal.signal(signal.SIGTERM, end)
    signal.signal(signal.SIGINT, end)
    source, out = (args.channel, args.channel) if args.channel is not None else (0, 1)
    preload()
    with open(source, "rb", buffering=0, closefd=False) as jobs:
        while True:
            line = jobs.readline()
            if not line:
                return 0
            try:
                # surrogateescape: a path that is not UTF-8 reaches open() as the same bytes.
                job = json.loads(line.decode("utf-8", "surrogateescape"))
                script, script_args = job["script"], job["args"]
            except (ValueError, KeyError, TypeError) as error:
                print(f"figure_server.py: not a job ({error}): {line!r}", file=sys.stderr)
                answer(out, 2)
                continue
            try:
                answer(out, run_job(script, script_args))
            except BrokenPipeError:
                return 0  # dualcap went away: nobody to draw for


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
