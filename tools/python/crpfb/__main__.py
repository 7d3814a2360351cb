"""python -m crpfb: the package's version and the commands it installs; and
the console command crpfb-detect, which runs the C tool built into the
package (the same binary as the repository's build/bin/crpfb-detect).

The C tool is looked for inside the installed package (bin/crpfb-detect),
else $CRPFB_DETECT, else build/bin/crpfb-detect of the repository checkout.
"""

import os
import sys
from pathlib import Path

import crpfb

COMMANDS = {
    "crpfb-detect": "detection over a recording, JSON Lines out (the C tool; --help)",
    "crpfb-plot": "spectrogram of a recording with crpfb-detect's events, to PNG (--help)",
}


def detect_path() -> Path:
    """The crpfb-detect binary: the package's, else $CRPFB_DETECT, else the
    checkout's build/bin/crpfb-detect (which may not exist)."""
    here = Path(__file__).resolve().parent
    packaged = here / "bin" / "crpfb-detect"
    if packaged.is_file():
        return packaged
    env = os.environ.get("CRPFB_DETECT")
    if env:
        return Path(env)
    return here.parents[2] / "build" / "bin" / "crpfb-detect"


def detect() -> int:
    """Console command crpfb-detect: replace this process with the C tool,
    its arguments, standard streams and exit status unchanged."""
    path = detect_path()
    if not os.access(path, os.X_OK):
        print(f"crpfb-detect: no executable C tool at {path} (the package is built "
              "without it when cJSON or libsndfile is missing; a checkout: make cli)",
              file=sys.stderr)
        return 127
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(str(path), [str(path)] + sys.argv[1:])
    return 127  # pragma: no cover - execv does not return


def main() -> int:
    """Print the version, the library and the commands."""
    print(f"crpfb {crpfb.__version__}")
    try:
        from ._lib import library
        print(f"library: {library().path}")
    except (OSError, ImportError) as e:
        print(f"library: not loaded ({e})")
    print("commands:")
    for name, what in COMMANDS.items():
        print(f"  {name:14s}{what}")
    print("  python -m crpfb  this summary")
    return 0


if __name__ == "__main__":
    sys.exit(main())
