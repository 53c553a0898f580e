"""bubbledem: a particle meets an air bubble in froth flotation (docs/python.md).

Type stubs of the compiled module (python/*.cpp). Keys and units are the config keys'
(`bubbledem config --defaults`, `config_defaults()`).
"""
import os
from typing import Any, Callable, Literal, Mapping, Optional, Protocol, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike]
SettingValue = Union[bool, int, float, str, Sequence[Any]]  # lists of numbers, strings or lists

class _Updatable(Protocol):
    """A progress bar such as tqdm: its total is set and update(n) advances it."""
    total: Any
    def update(self, n: int) -> Any: ...

class Run:
    """One trajectory (`bubbledem simulate`)."""
    @property
    def summary(self) -> dict[str, Any]:
        """summary.json as a dict (a new dict each time)."""
    @property
    def trajectory(self) -> dict[str, npt.NDArray[Any]]:
        """trajectory.csv as numpy arrays, one per column, at full double precision:
        float64 (t_s, x_m, ..., alpha_deg, F_<force>_N), stage int64, attached bool, event str."""
    def to_pandas(self) -> Any:
        """The trajectory as a pandas.DataFrame (needs pandas)."""
    def save(self, dir: PathLike) -> None:
        """trajectory.csv, summary.json and experiment.toml, as `simulate --out dir` writes."""

def simulate(experiment: Optional[PathLike] = None, *, shape: Optional[PathLike] = None,
             theta_deg: Optional[float] = None, x0_um: Optional[float] = None,
             posture: Optional[int] = None,
             settings: Optional[Mapping[str, SettingValue]] = None) -> Run:
    """One trajectory; ValueError with the command line's message for a bad key or value."""

def critical(experiment: Optional[PathLike] = None, *, shape: Optional[PathLike] = None,
             theta_deg: Optional[float] = None,
             posture: Union[None, int, Literal["all"]] = None,
             settings: Optional[Mapping[str, SettingValue]] = None,
             jobs: int = 0) -> dict[str, Any]:
    """critical.json of `bubbledem critical` as a dict."""

def shape(path_or_name: PathLike, *, diameter_um: Optional[float] = None,
          postures: bool = False) -> dict[str, Any]:
    """A mesh's descriptors: the object `bubbledem shape --json` prints for it."""

def config_defaults() -> dict[str, dict[str, Any]]:
    """{key: {"default", "unit", "allowed", "meaning"}} for every config key."""

def config(experiment: Optional[PathLike] = None, *, shape: Optional[PathLike] = None,
           theta_deg: Optional[float] = None, x0_um: Optional[float] = None,
           posture: Optional[int] = None,
           settings: Optional[Mapping[str, SettingValue]] = None) -> dict[str, Any]:
    """The resolved parameters {key: value} for these inputs (ValueError if bad)."""

def study(path: PathLike, out: PathLike, *, jobs: int = 0,
          progress: Union[None, Callable[[int, int], Any], _Updatable] = None) -> dict[str, int]:
    """Run a study file into out (resumable); {"cases", "resumed", "trajectories", "steps", "jobs"}."""

class Swarm:
    """Many particles at once (`bubbledem swarm`)."""
    @property
    def summary(self) -> dict[str, Any]:
        """swarm.json as a dict (a new dict each time)."""
    @property
    def series(self) -> dict[str, npt.NDArray[Any]]:
        """series.csv as numpy arrays: t_s, captured_fraction, coverage_fraction float64; the counts int64."""
    @property
    def particles(self) -> list[Run]:
        """Every particle's trajectory as a Run, in the swarm's order."""
    def save(self, dir: PathLike, *, vtk: bool = False, vtk_interval_ms: float = 1.0) -> None:
        """swarm.json, series.csv, trajectories.csv, experiment.toml (and vtk/), as `swarm --out dir`."""

def swarm(experiment: PathLike, *, settings: Optional[Mapping[str, SettingValue]] = None,
          progress: Optional[Callable[[float, int, int], Any]] = None) -> Swarm:
    """Run a swarm experiment (a [swarm] table); "swarm.KEY" settings go to that table."""

def efficiency(experiment: Optional[PathLike] = None, *, shape: Optional[PathLike] = None,
               theta_deg: Optional[float] = None, posture: Optional[int] = None,
               settings: Optional[Mapping[str, SettingValue]] = None,
               progress: Optional[Callable[[str, int, int], Any]] = None) -> dict[str, Any]:
    """efficiency.json of `bubbledem efficiency` as a dict."""
