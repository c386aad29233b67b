"""The bar of long calls: tqdm when it is installed (and progress was asked), else nothing.
The native side calls `callback(stage, done, total, notes)` about every 100 ms from the
calling thread."""

import sys


def callback(progress):
    """A progress callback for `progress` (True: tqdm if installed; False/None: none)."""
    if not progress:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return _Bars(tqdm)


class _Bars:
    """One tqdm bar per stage; notes (e.g. a resumed run) are written above the bar."""

    def __init__(self, tqdm):
        self._tqdm = tqdm
        self._bar = None
        self._stage = None

    def __call__(self, stage, done, total, notes):
        for note in notes:
            (self._tqdm.write if self._bar is not None else _stderr)(note)
        if not stage:
            return
        if stage != self._stage or self._bar is None:
            self.close()
            self._stage = stage
            # disable=None: no bar when stderr is not a terminal (a log gets no \r spam).
            self._bar = self._tqdm(total=total or None, desc=stage, leave=False, disable=None)
        if total and self._bar.total != total:
            self._bar.total = total
        self._bar.n = done
        self._bar.refresh()

    def close(self):
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def _stderr(line):
    print(line, file=sys.stderr)


def run(progress, call):
    """`call(cb)` with a bar made from `progress`, closed whatever happens."""
    cb = callback(progress)
    try:
        return call(cb)
    finally:
        if cb is not None:
            cb.close()
