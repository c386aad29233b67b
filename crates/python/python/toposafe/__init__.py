"""toposafe: topological features and explainable safety regions for multi-robot navigation.

The Python face of the toposafe Rust toolkit (Toscano-Duran et al., XAI 2025): simulate navground
experiments (Cross scenario, HL behaviour), compute H0 persistent-entropy features, learn safety
regions with controlled error (RBF-SVM, probabilistic scaling, conformal prediction) and explain
them with SkopeRules and Anchors, and warn online with a calibrated monitor
(`fit_monitor`, `MonitorModel`, `toposafe.navground.Monitor`); every function runs the same code as the `toposafe` CLI.

Conventions: +1 = the good outcome (safe / efficient / compliant); lengths in m, times in s,
entropies in nats. Long calls release the GIL, show a tqdm bar when tqdm is installed and stop
on Ctrl-C. Bad input raises ValueError (FileNotFoundError for a missing file, TypeError for a
wrong dtype) with the CLI's one-line message.
"""

from . import _native
from ._design import design
from ._features import Features, entropy, features
from ._interop import export_navground, import_navground
from ._monitor import MonitorModel, OnlineMonitor, fit_monitor
from ._regions import AdjustableSVM, Part, SafetyRegion, Split, load_split
from ._reproduce import Results, reproduce
from ._rules import Anchor, AnchorsExplainer, Rule, SkopeRules
from ._simulate import simulate

__version__ = _native.__version__
RUNS_COLUMNS = tuple(_native.RUNS_COLUMNS)

__all__ = [
    "RUNS_COLUMNS",
    "AdjustableSVM",
    "Anchor",
    "AnchorsExplainer",
    "Features",
    "MonitorModel",
    "OnlineMonitor",
    "Part",
    "Results",
    "Rule",
    "SafetyRegion",
    "SkopeRules",
    "Split",
    "design",
    "entropy",
    "export_navground",
    "features",
    "fit_monitor",
    "import_navground",
    "load_split",
    "reproduce",
    "simulate",
]
