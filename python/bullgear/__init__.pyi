# Type stubs of the bullgear package (docs/python.md). SI units; speeds in r/min (*_rpm).
from os import PathLike
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from ._bullgear import Case as Case
from ._bullgear import ComputationError as ComputationError
from ._bullgear import Error as Error
from ._bullgear import InputError as InputError
from ._bullgear import TableRangeError as TableRangeError

__version__: str
git_commit: str
DEFAULT_TABLES_DIR: str

ArrayLike = Union[float, Sequence[float], np.ndarray]
Progress = Optional[Callable[[int, int], Any]]
Span = Union[Tuple[float, float], Tuple[float, float, int]]

class JournalThermal(Dict[str, Any]):
    """JournalResult.thermal (bearings with an oil; docs/thermal.md): keys also attributes."""
    model: str                        # "isothermal" | "effective_temperature" | "thd"
    oil: str
    supply_temperature_c: float       # degC
    inlet_temperature_c: float        # degC, oil entering the film (tilting pads: inflow-weighted mean)
    effective_temperature_c: float    # degC (thd: area mean of the film temperature)
    outlet_temperature_c: float       # degC
    max_temperature_c: float          # degC (effective_temperature: = outlet)
    film_solves: int
    # model "thd" only:
    max_temperature_theta_deg: float  # deg, bearing frame, from +y toward +z, [0, 360)
    max_temperature_axial_m: float    # m, from the mid-plane
    max_temperature_land: int         # land index (tilting pads: the pad index)
    max_temperature_pad: int          # tilting pads only: the pad of the hottest node
    heat_carried_w: float             # W, heat convected out of the films minus in (= power loss)
    picard_iterations: int

class TiltingPadState(Dict[str, Any]):
    """One entry of JournalResult.tilting_pad.pads (docs/model-tilting-pad.md): keys also attributes."""
    pivot_deg: float
    tilt_rad: float
    tilt_displacement_m: float
    pivot_deflection_m: float
    load_n: float
    radial_load_n: float
    tangential_load_n: float
    min_film_thickness_m: float
    max_pressure_pa: float
    friction_power_w: float
    # thermal model "thd" only:
    inlet_temperature_c: float        # degC, oil entering the leading edge
    trailing_temperature_c: float     # degC, flow-weighted, leaving the trailing edge
    max_temperature_c: float          # degC
    max_temperature_theta_deg: float  # deg, bearing frame
    max_temperature_axial_m: float    # m, from the mid-plane
    power_loss_w: float               # W, this pad's shear power
    heat_carried_w: float             # W

class TiltingPadBlock(Dict[str, Any]):
    """JournalResult.tilting_pad (tilting-pad bearings): keys also attributes."""
    pad_clearance_m: float
    whirl_ratio: float
    pads: List[TiltingPadState]
    full_coefficients: Dict[str, Any]  # dofs, convention, stiffness_n_per_m / damping_ns_per_m / mass_kg (numpy)

class JournalResult:
    """The keys of `bullgear journal --format json`; matrices as numpy (2, 2); objects also as attributes."""
    bearing: str
    speed_rpm: float
    load_n: float
    load_angle_deg: float
    converged: bool
    equilibrium_iterations: int
    active_set_iterations: int
    factorizations: int
    force_residual: float
    grid: Dict[str, int]
    eccentricity_ratio: float
    attitude_angle_deg: float
    journal_position_m: Dict[str, float]
    sommerfeld_number: float
    min_film_thickness_m: float
    max_pressure_pa: float
    friction_power_w: float
    power_loss_w: float               # W
    friction_torque_n_m: float        # N m
    friction_coefficient: float
    inlet_flow_m3_per_s: float        # m^3/s
    side_leakage_m3_per_s: float      # m^3/s
    groove_outflow_m3_per_s: float    # m^3/s (tilting pads: out of the trailing edges)
    film_viscosity_pa_s: float        # Pa s
    thermal: JournalThermal           # present with an oil only
    tilting_pad: TiltingPadBlock      # tilting-pad bearings only
    frame: str
    stiffness_n_per_m: np.ndarray  # (2, 2), bearing frame (y, z), N/m
    damping_ns_per_m: np.ndarray   # (2, 2), N s/m
    load_frame: Dict[str, Any]     # convention, K_bar, B_bar, stiffness_n_per_m, damping_ns_per_m
    def to_dict(self) -> dict: ...

class ThrustThermal(Dict[str, Any]):
    """ThrustResult.thermal (bearings with an oil; docs/thermal.md): keys also attributes."""
    model: str
    oil: str
    supply_temperature_c: float          # degC
    inlet_temperature_c: float           # degC
    effective_temperature_c: float       # degC (thd: area mean of the film temperature)
    outlet_temperature_c: float          # degC
    max_temperature_c: float             # degC
    film_solves: int
    # model "thd" only:
    max_temperature_pad: int             # 0: all pads alike
    max_temperature_radius_m: float      # m
    max_temperature_theta_deg: float     # deg from the pad's leading edge
    trailing_edge_temperature_c: float   # degC
    heat_carried_w: float                # W (= power loss)
    picard_iterations: int

class ThrustPerPad(Dict[str, Any]):
    """ThrustResult.per_pad: one pad's share; keys also attributes."""
    power_loss_w: float                  # W
    inlet_flow_m3_per_s: float           # m^3/s
    side_leakage_m3_per_s: float         # m^3/s
    trailing_edge_flow_m3_per_s: float   # m^3/s

class ThrustResult:
    """The keys of `bullgear thrust --format json`; objects also as attributes."""
    bearing: str
    kind: str
    pads: int
    speed_rpm: float
    load_n: float
    whirl_ratio: float
    converged: bool
    iterations: int
    active_set_iterations: int
    residual: float
    grid: Dict[str, int]
    min_film_thickness_m: float
    pitch_rad: float
    roll_rad: float
    max_pressure_pa: float
    friction_power_w: float
    power_loss_w: float                  # W
    friction_torque_n_m: float           # N m
    inlet_flow_m3_per_s: float           # m^3/s
    side_leakage_m3_per_s: float         # m^3/s
    trailing_edge_flow_m3_per_s: float   # m^3/s
    per_pad: ThrustPerPad
    film_viscosity_pa_s: float           # Pa s
    thermal: ThrustThermal               # present with an oil only
    stiffness_n_per_m: float
    damping_ns_per_m: float
    static_stiffness_n_per_m: float
    frozen_tilt_stiffness_n_per_m: float
    frozen_tilt_damping_ns_per_m: float
    convention: str
    def to_dict(self) -> dict: ...

class JournalBearing:
    @staticmethod
    def from_json(path_or_dict: Union[str, PathLike, dict]) -> JournalBearing: ...
    name: str
    diameter_m: float
    length_m: float
    radial_clearance_m: float
    viscosity_pa_s: float
    source: str
    def to_dict(self) -> dict: ...
    def solve(self, speed_rpm: float, load_n: float, load_angle_deg: float = 0.0,
              grid: Optional[Tuple[int, int]] = None, factorization: str = "umfpack") -> JournalResult: ...

class ThrustBearing:
    @staticmethod
    def from_json(path_or_dict: Union[str, PathLike, dict]) -> ThrustBearing: ...
    name: str
    kind: str
    pads: int
    source: str
    def to_dict(self) -> dict: ...
    def solve(self, speed_rpm: float, load_n: float, whirl_ratio: float = 1.0,
              grid: Optional[Tuple[int, int]] = None) -> ThrustResult: ...

class Table:
    @staticmethod
    def load(path: str, clamp: bool = False) -> Table: ...
    source: str
    kind: str  # "journal" | "thrust"
    bearing_name: str
    bearing: dict
    solver_options: dict
    input_hash: str
    created_utc: str
    speed_rpm: np.ndarray  # r/min
    load_n: np.ndarray     # N
    non_converged: int
    quantities: List[str]
    clamped_count: int
    generation: Optional[dict]
    def values(self, name: str) -> np.ndarray: ...  # (n_load, n_speed)
    def lookup(self, speed_rpm: ArrayLike, load_n: ArrayLike) -> Tuple[np.ndarray, np.ndarray]: ...
    def lookup_yz(self, speed_rpm: ArrayLike, load_n: ArrayLike, load_angle_deg: ArrayLike = 0.0,
                  spin: int = 1) -> Tuple[np.ndarray, np.ndarray]: ...
    def to_csv(self) -> str: ...
    def save(self, path: str) -> None: ...

def generate_table(bearing: Union[JournalBearing, ThrustBearing, str, PathLike, dict], speeds: Span, loads: Span, *,
                   out: Optional[Union[str, PathLike]] = None, threads: int = 0, progress: Progress = None) -> Table: ...
def to_ross(table: Table, speed_rpm: ArrayLike, load_n: ArrayLike, load_angle_deg: float = 0.0,
            spin: int = 1) -> Dict[str, np.ndarray]: ...
def generate_case_tables(case: Case, out_dir: Union[str, PathLike] = ..., *, threads: int = 0,
                         progress: Progress = None) -> dict: ...
def simulate(case: Case, condition: str, speed_rpm: float, *, periods: float = 100, transient_periods: float = 200,
             dofs: Sequence[str] = ("y4", "z4"), steps_per_period: int = 64, tables_dir: Union[str, PathLike] = ...,
             poincare: bool = False, instantaneous_load: bool = False, clamp_table_range: bool = False,
             ramp_to_rpm: Optional[float] = None, ramp_duration_s: float = 0.0,
             progress: Progress = None) -> Dict[str, Any]: ...

class SweepResult:
    outputs: List[str]
    summary: dict
    csv: Dict[str, str]
    statistics: List[dict]
    bifurcation: List[dict]
    impact: List[dict]
    waterfall: Dict[str, List[dict]]
    @property
    def records(self) -> List[dict]: ...
    def write(self, out_dir: Union[str, PathLike]) -> List[str]: ...

def sweep(case: Case, condition: str, *, from_rpm: float = 500.0, to_rpm: float = 4000.0, step_rpm: float = 10.0,
          direction: str = "up", outputs: Sequence[str] = (), transient_periods: int = 300,
          initial_transient_periods: Optional[int] = None, record_periods: int = 64, steps_per_period: int = 64,
          threads: int = 0, tables_dir: Union[str, PathLike] = ..., progress: Progress = None) -> SweepResult: ...
def modes(case: Case, condition: str, speeds_rpm: ArrayLike, *, max_frequency_hz: float = 20000.0,
          tables_dir: Union[str, PathLike] = ...) -> dict: ...

class WhatifResult:
    doc: dict
    csv: str
    records: List[dict]
    tables_generated: int  # only with dynamics / write
    tables_reused: int

# dynamics: None/False (films only), True (default sweep) or a dict with any of
# sweep=(from_rpm, to_rpm, step_rpm), transient_periods, record_periods, outputs=[...],
# operating_range_rpm=(from, to), table_points=(n_speeds, n_loads), steps_per_period.
Dynamics = Union[None, bool, Dict[str, Any]]

def whatif(case: Union[Case, str, PathLike], vary: Dict[str, Tuple[float, float, int]], *, condition: str = "",
           speeds_rpm: Sequence[float] = (), threads: int = 0, dynamics: Dynamics = None,
           out_dir: Union[str, PathLike] = "whatif", write: bool = False) -> WhatifResult: ...

class OptimizeResult:
    doc: dict               # optimize.json
    history: List[dict]     # history.csv rows
    history_csv: str
    comparison: List[dict]  # comparison.csv rows (before vs after)
    comparison_csv: str
    best_case: dict         # best_case.json (expanded case tree)

def optimize(case: Union[Case, str, PathLike], free: Dict[str, Tuple[float, float]], objective: str, *,
             constraints: Sequence[str] = (), condition: str = "", speeds_rpm: Sequence[float] = (),
             max_evals: int = 40, algorithm: str = "auto", seed: int = 12345, xtol: float = 1e-4,
             threads: int = 0, dynamics: Optional[Dict[str, Any]] = None,
             out_dir: Union[str, PathLike] = "optimize", write: bool = False) -> OptimizeResult: ...

def reproduce(out_dir: Union[str, PathLike] = "results", quick: bool = False, *, case: Union[str, PathLike],
              tables_dir: Optional[Union[str, PathLike]] = None, support_model: str = "", fresh: bool = False,
              from_rpm: Optional[float] = None, to_rpm: Optional[float] = None, step_rpm: Optional[float] = None,
              transient_periods: Optional[int] = None, initial_transient_periods: Optional[int] = None,
              record_periods: Optional[int] = None, steps_per_period: Optional[int] = None, threads: int = 0,
              plot_scripts: Optional[Union[str, PathLike]] = None, progress: Progress = None) -> Dict[str, Any]: ...
