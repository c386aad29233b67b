"""Type stubs of the toposafe package (see the docstrings of the implementation)."""

import os
from pathlib import Path
from typing import Any, Dict, List, Literal, NamedTuple, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt
import pandas as pd

__version__: str
RUNS_COLUMNS: Tuple[str, ...]

ArrayLike = npt.ArrayLike
Table = Union[pd.DataFrame, npt.ArrayLike]
InfiniteBar = Literal["cap", "drop"]
Compat = Optional[Literal["paper"]]

class Features(NamedTuple):
    series: npt.NDArray[np.float64]
    stats: Dict[str, float]

@overload
def entropy(points: Sequence[Sequence[float]], infinite_bar: InfiniteBar = ..., round: Optional[int] = ...,
            threads: int = ..., progress: bool = ...) -> float: ...
@overload
def entropy(points: ArrayLike, infinite_bar: InfiniteBar = ..., round: Optional[int] = ...,
            threads: int = ..., progress: bool = ...) -> Union[float, npt.NDArray[np.float64]]: ...
def features(positions: ArrayLike, infinite_bar: InfiniteBar = ..., round: Optional[int] = ...) -> Features: ...
def simulate(
    config: Union[None, str, os.PathLike[str], Dict[str, Any]] = ...,
    runs: Optional[int] = ...,
    run_index: Optional[int] = ...,
    threads: int = ...,
    semantics: Optional[Literal["navground-0.2", "navground-0.7"]] = ...,
    steps: Optional[int] = ...,
    record_positions: bool = ...,
    progress: bool = ...,
    as_arrow: bool = ...,
    allow_unsupported: bool = ...,
) -> Union[pd.DataFrame, Any, Tuple[pd.DataFrame, List[npt.NDArray[np.float32]]]]: ...

class Part(NamedTuple):
    X: pd.DataFrame
    y: npt.NDArray[np.int8]
    run_ids: npt.NDArray[np.uint64]

class Split(NamedTuple):
    feature_names: List[str]
    train: Part
    test: Part
    calib: Part

def load_split(dataset: Union[str, os.PathLike[str]], label: Literal["safe", "efficient", "compliant"],
               features: Literal["topological", "topological-extended", "behavior"] = ...,
               seed: Optional[int] = ..., split_dir: Union[None, str, os.PathLike[str]] = ...,
               stratify: bool = ...) -> Split: ...

class AdjustableSVM:
    sigma: float
    eta: float
    tau: float
    C: Optional[float]
    gamma: Optional[float]
    weight_pos: float
    weight_neg: float
    tol: float
    cache_mb: float
    feature_names_in_: npt.NDArray[np.object_]
    n_features_in_: int
    classes_: npt.NDArray[np.int64]
    def __init__(self, sigma: float = ..., eta: float = ..., tau: float = ..., C: Optional[float] = ...,
                 gamma: Optional[float] = ..., weight_pos: float = ..., weight_neg: float = ...,
                 tol: float = ..., cache_mb: float = ...) -> None: ...
    def get_params(self, deep: bool = ...) -> Dict[str, Any]: ...
    def set_params(self, **params: Any) -> "AdjustableSVM": ...
    def fit(self, X: Table, y: ArrayLike) -> "AdjustableSVM": ...
    @classmethod
    def from_paper(cls, params_json: Union[str, os.PathLike[str]]) -> "AdjustableSVM": ...
    @classmethod
    def from_json(cls, text: str) -> "AdjustableSVM": ...
    def to_json(self) -> str: ...
    def decision_function(self, X: Table) -> npt.NDArray[np.float64]: ...
    def predict(self, X: Table) -> npt.NDArray[np.int64]: ...
    @property
    def n_support_(self) -> int: ...

class SafetyRegion:
    classifier: Any
    method: Literal["ps", "cp", "classic"]
    epsilon: float
    delta: float
    compat: Compat
    rho_: float
    calibration_: Dict[str, Any]
    def __init__(self, classifier: Any, method: Literal["ps", "cp", "classic"] = ..., epsilon: float = ...,
                 delta: float = ..., compat: Compat = ...) -> None: ...
    def get_params(self, deep: bool = ...) -> Dict[str, Any]: ...
    def set_params(self, **params: Any) -> "SafetyRegion": ...
    def calibrate(self, X: Table, y: ArrayLike) -> "SafetyRegion": ...
    def fit(self, X: Table, y: ArrayLike) -> "SafetyRegion": ...
    def decision_function(self, X: Table) -> npt.NDArray[np.float64]: ...
    def predict(self, X: Table) -> npt.NDArray[np.int64]: ...
    def evaluate(self, X: Table, y: ArrayLike) -> Dict[str, float]: ...

class Rule:
    @classmethod
    def parse(cls, text: str, feature_names: Sequence[str]) -> "Rule": ...
    @property
    def feature_names(self) -> List[str]: ...
    def text(self, decimals: Optional[int] = ...) -> str: ...
    def evaluate(self, X: Table) -> npt.NDArray[np.bool_]: ...
    def __len__(self) -> int: ...

class SkopeRules:
    rules_: List[Tuple[Rule, Tuple[float, float, int]]]
    feature_names_in_: npt.NDArray[np.object_]
    def __init__(self, precision_min: float = ..., recall_min: float = ..., n_estimators: int = ...,
                 max_samples: float = ..., max_depth: Union[int, None, Sequence[Optional[int]]] = ...,
                 max_depth_duplication: Optional[int] = ..., max_features: float = ...,
                 min_samples_split: int = ..., bootstrap: bool = ..., random_state: int = ...,
                 compat: Compat = ...) -> None: ...
    def get_params(self, deep: bool = ...) -> Dict[str, Any]: ...
    def set_params(self, **params: Any) -> "SkopeRules": ...
    def fit(self, X: Table, y: ArrayLike) -> "SkopeRules": ...
    def decision_function(self, X: Table) -> npt.NDArray[np.float64]: ...
    def predict(self, X: Table) -> npt.NDArray[np.int64]: ...

class Anchor:
    rule: Rule
    label: int
    precision: float
    coverage: float
    valid: bool
    validation_samples: Optional[int]
    validation_precision: Optional[float]
    validation_lower_bound: Optional[float]

class AnchorsExplainer:
    feature_names: List[str]
    seed: int
    def __init__(self, region: Union[SafetyRegion, AdjustableSVM], X_train: Table, threshold: Optional[float] = ...,
                 beam_size: Optional[int] = ..., grid: Union[None, str, int] = ..., compat: Compat = ...,
                 seed: int = ...) -> None: ...
    def explain(self, x: Any, index: int = ...) -> Anchor: ...

class Results:
    dir: Path
    report: Path
    tables: Dict[str, pd.DataFrame]
    results: Dict[str, Any]
    summary: List[str]
    seconds: float
    resumed: bool

def reproduce(out: Union[str, os.PathLike[str]], runs: Optional[int] = ...,
              from_published: Union[None, bool, str, os.PathLike[str]] = ..., compat: Compat = ...,
              force: bool = ..., threads: Optional[int] = ..., split_seed: int = ...,
              progress: bool = ...) -> Results: ...

Label = Literal["safe", "efficient", "compliant"]

class MonitorModel:
    label: str
    every_s: float
    window_steps: int
    time_step: float
    max_steps: int
    epsilon: float
    delta: float
    semantics: str
    features: List[str]
    train_seeds: Tuple[int, int]
    calib_seeds: Tuple[int, int]
    baselines: List[str]
    @classmethod
    def load(cls, path: Union[str, os.PathLike[str]]) -> "MonitorModel": ...
    def save(self, path: Union[str, os.PathLike[str]], force: bool = ...) -> None: ...
    def threshold(self, epsilon: Optional[float] = ...) -> float: ...
    def score(self, features: Sequence[float]) -> float: ...
    def evaluate(self, runs: int = ..., run_index: Optional[int] = ...,
                 epsilons: Sequence[float] = ..., threads: int = ...,
                 progress: bool = ...,
                 dataset: Union[None, str, os.PathLike[str]] = ...) -> pd.DataFrame: ...
    def online(self, epsilon: Optional[float] = ...,
               regions: Union[None, str, os.PathLike[str]] = ...) -> "OnlineMonitor": ...

class OnlineMonitor:
    model: MonitorModel
    @property
    def steps(self) -> int: ...
    @property
    def threshold(self) -> float: ...
    def push(self, positions: ArrayLike) -> Optional[Dict[str, Any]]: ...

def fit_monitor(config: Union[None, str, os.PathLike[str], Dict[str, Any]] = ...,
                label: Label = ..., train: Optional[int] = ..., calib: Optional[int] = ...,
                every: float = ..., window: int = ..., epsilon: float = ..., delta: float = ...,
                steps: Optional[int] = ..., semantics: Optional[str] = ..., threads: int = ...,
                progress: bool = ...,
                dataset: Union[None, str, os.PathLike[str]] = ...) -> MonitorModel: ...

def import_navground(source: Union[str, os.PathLike[str]], out: Union[str, os.PathLike[str]],
                     force: bool = ..., threads: Optional[int] = ...,
                     progress: bool = ...) -> Dict[str, Any]: ...

def export_navground(run_dir: Union[str, os.PathLike[str]], out: Union[str, os.PathLike[str]],
                     force: bool = ..., threads: Optional[int] = ...,
                     progress: bool = ...) -> Tuple[int, int]: ...

def design(config: Union[None, str, os.PathLike[str], Dict[str, Any]] = ...,
           target: Literal["safe", "efficient", "compliant"] = ...,
           region_from: Optional[Union[str, os.PathLike[str]]] = ...,
           region_method: Literal["classic", "ps", "cp"] = ...,
           rule_from: Optional[Union[str, os.PathLike[str]]] = ...,
           epsilon: float = ..., confidence: float = ..., budget: int = ..., round: int = ...,
           verify: int = ..., seed: int = ..., strategy: Literal["adaptive", "uniform"] = ...,
           grid: int = ..., steps: Optional[int] = ...,
           semantics: Optional[Literal["navground-0.2", "navground-0.7"]] = ...,
           threads: int = ..., progress: bool = ...) -> Dict[str, Any]: ...
