# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Result types of a plan: time series per model, a summary, and the models' comparison."""

from dataclasses import asdict
from dataclasses import dataclass
from dataclasses import field
from dataclasses import fields
import math
from typing import Any, Optional, TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # the request module imports the results (a cycle at run time)
    from cruise_planner.physics.flight_results import FlightProfile
    from cruise_planner.physics.flight_results import FuelPlan
    from cruise_planner.physics.request import RouteRequest

#: Time series of a trajectory, in the order of cruise_planner_msgs/Trajectory.
TRAJECTORY_FIELDS = (
    'time_s', 'latitude_deg', 'longitude_deg', 'altitude_m', 'east_m', 'north_m',
    'airspeed_mps', 'ground_speed_mps', 'mach', 'flight_path_angle_rad', 'course_rad',
    'heading_rad', 'bank_angle_rad', 'angle_of_attack_rad', 'elevator_rad', 'lift_coefficient',
    'drag_coefficient', 'thrust_n', 'thrust_available_n', 'fuel_flow_kgps', 'mass_kg',
    'distance_m', 'cross_track_m', 'distance_to_go_m', 'wind_east_mps', 'wind_north_mps',
    'temperature_k', 'true_airspeed_mps')


@dataclass
class Trajectory:
    """
    Struct of arrays, all of one length; angles in rad, course/heading from north.

    ``wind_east_mps`` / ``wind_north_mps`` and ``temperature_k`` are the air at the aircraft
    (the weather field's, or the ISA and the constant wind); ``true_airspeed_mps`` equals
    ``airspeed_mps`` (the air-relative speed), under the name of the weather outputs.
    """

    time_s: np.ndarray
    latitude_deg: np.ndarray
    longitude_deg: np.ndarray
    altitude_m: np.ndarray
    east_m: np.ndarray
    north_m: np.ndarray
    airspeed_mps: np.ndarray
    ground_speed_mps: np.ndarray
    mach: np.ndarray
    flight_path_angle_rad: np.ndarray
    course_rad: np.ndarray
    heading_rad: np.ndarray
    bank_angle_rad: np.ndarray
    angle_of_attack_rad: np.ndarray
    elevator_rad: np.ndarray
    lift_coefficient: np.ndarray
    drag_coefficient: np.ndarray
    thrust_n: np.ndarray
    thrust_available_n: np.ndarray
    fuel_flow_kgps: np.ndarray
    mass_kg: np.ndarray
    distance_m: np.ndarray
    cross_track_m: np.ndarray
    distance_to_go_m: np.ndarray
    wind_east_mps: np.ndarray
    wind_north_mps: np.ndarray
    temperature_k: np.ndarray
    true_airspeed_mps: np.ndarray

    def __len__(self):
        """Return the number of samples."""
        return int(self.time_s.size)

    def as_dict(self) -> dict:
        """Return a mapping of series name to list of floats (JSON-ready)."""
        return {name: getattr(self, name).tolist() for name in TRAJECTORY_FIELDS}

    @classmethod
    def from_dict(cls, data: dict) -> 'Trajectory':
        """Inverse of as_dict (e.g. from ``cruise-planner plan --json`` output)."""
        return cls(**{name: np.asarray(data[name], dtype=float) for name in TRAJECTORY_FIELDS})


@dataclass
class Summary:
    """
    Summary figures of one model's trajectory (SI units, angles in rad).

    Means are over time. ``mean_wind_component_mps`` is the wind along the ground track
    (positive: a tailwind); ``mean_true_airspeed_mps`` equals ``mean_airspeed_mps``.
    ``great_circle_distance_m`` and ``geodesic_distance_m`` are the route's, along its legs
    (for a direct route, origin to destination).
    """

    earth_model: str
    aircraft: str
    cruise_altitude_m: float
    mach: float
    initial_mass_kg: float
    flight_time_s: float
    fuel_burned_kg: float
    ground_distance_m: float
    great_circle_distance_m: float
    geodesic_distance_m: float
    arrival_latitude_deg: float
    arrival_longitude_deg: float
    arrival_altitude_m: float
    arrival_miss_m: float
    max_abs_cross_track_m: float
    mean_bank_angle_rad: float
    max_abs_bank_angle_rad: float
    mean_lift_coefficient: float
    mean_drag_coefficient: float
    mean_airspeed_mps: float
    mean_ground_speed_mps: float
    mean_true_airspeed_mps: float
    mean_wind_component_mps: float
    max_thrust_fraction: float
    integrator: str
    step_count: int
    compute_time_s: float

    def as_dict(self) -> dict:
        """JSON-ready mapping, with the bank angles also in degrees."""
        # Plain values only: no deep copy (dataclasses.asdict) needed; a batch makes many.
        data = {f.name: getattr(self, f.name) for f in fields(self)}
        data['mean_bank_deg'] = math.degrees(self.mean_bank_angle_rad)
        data['max_abs_bank_deg'] = math.degrees(self.max_abs_bank_angle_rad)
        return data

    @classmethod
    def from_dict(cls, data: dict) -> 'Summary':
        """Inverse of as_dict."""
        return cls(**{f.name: data[f.name] for f in fields(cls)})


@dataclass
class ModelResult:
    """
    One Earth model's trajectory, summary and navigation log (``navlog.NavLogEntry``).

    A complete flight's also has its vertical profile and fuel plan (``flight_results``).
    """

    earth_model: str
    trajectory: Trajectory
    summary: Summary
    nav_log: tuple = ()
    profile: Optional['FlightProfile'] = None
    fuel_plan: Optional['FuelPlan'] = None


@dataclass
class Comparison:
    """How another model differs from the reference model (other minus reference)."""

    reference_model: str
    other_model: str
    flight_time_difference_s: float
    fuel_difference_kg: float
    arrival_separation_m: float
    max_track_separation_m: float
    max_bank_difference_rad: float

    def as_dict(self) -> dict:
        """JSON-ready mapping."""
        return asdict(self)


@dataclass
class Replay:
    """
    A model's plan flown open loop in the rotating-ellipsoid (WGS-84) world.

    ``trajectory`` is the replayed flight (cross-track against the WGS-84 geodesic, extended
    beyond its ends); ``miss_m`` the geodesic distance from where it ends (at the plan's
    flight time, ``flight_time_s``, unless the state left the valid space before) to the
    destination; ``max_deviation_m`` its largest distance from the geodesic; at the end,
    ``end_cross_track_m`` (+ right) and ``end_along_track_to_go_m`` (along the geodesic,
    negative past the destination).
    """

    model: str
    trajectory: Trajectory
    miss_m: float
    max_deviation_m: float
    end_cross_track_m: float
    end_along_track_to_go_m: float
    flight_time_s: float

    #: Series of the replayed trajectory in the JSON form (``as_dict``'s ``track``).
    TRACK_FIELDS = ('time_s', 'latitude_deg', 'longitude_deg', 'cross_track_m')

    def as_dict(self) -> dict:
        """JSON-ready mapping: the figures and the replayed track's main series."""
        data = {name: getattr(self, name) for name in (
            'miss_m', 'max_deviation_m', 'end_cross_track_m', 'end_along_track_to_go_m',
            'flight_time_s')}
        data['track'] = {name: getattr(self.trajectory, name).tolist()
                         for name in self.TRACK_FIELDS}
        return data


@dataclass(frozen=True)
class OptimizedRoute:
    """
    The route a route search made (``route_search``) and what it saves.

    ``objective`` ``time`` or ``fuel``; ``earth_model`` the model the track was searched in
    (its geometry, its air) and whose flown plans are compared: the plan along the track
    (``RoutePlan.models``) against ``great_circle_time_s`` / ``great_circle_fuel_kg``, the
    great-circle plan through the same air, flown by the same equations; ``saving_s`` and
    ``saving_kg`` are great circle minus track. ``waypoints``: the track's points between
    the ends, (name, latitude_deg, longitude_deg), none without a weather field (the great
    circle is then the answer, with saving 0). ``predicted_*``: the search's own figures
    along the track and the great circle; ``corridor_half_width_m`` the corridor's;
    ``search_time_s`` the search's wall-clock time.
    """

    objective: str
    earth_model: str
    waypoints: tuple
    great_circle_time_s: float
    great_circle_fuel_kg: float
    saving_s: float
    saving_kg: float
    predicted_time_s: float = math.nan
    predicted_fuel_kg: float = math.nan
    predicted_great_circle_time_s: float = math.nan
    predicted_great_circle_fuel_kg: float = math.nan
    corridor_half_width_m: float = 0.0
    search_time_s: float = 0.0

    def as_dict(self) -> dict:
        """
        JSON-ready mapping: ``waypoints`` as name / latitude_deg / longitude_deg objects.

        The predicted figures are null when there was no search (no weather field).
        """
        data = {name: (None if isinstance(value, float) and math.isnan(value) else value)
                for name, value in asdict(self).items()}
        data['waypoints'] = [{'name': name, 'latitude_deg': lat, 'longitude_deg': lon}
                             for name, lat, lon in self.waypoints]
        return data

    @classmethod
    def from_dict(cls, data: dict) -> 'OptimizedRoute':
        """Return the OptimizedRoute of its :meth:`as_dict` mapping (null figures: NaN)."""
        values = {name: (math.nan if value is None else value) for name, value in data.items()
                  if name in cls.__dataclass_fields__}
        values['waypoints'] = tuple((str(w['name']), float(w['latitude_deg']),
                                     float(w['longitude_deg'])) for w in data['waypoints'])
        return cls(**values)  # type: ignore[arg-type]  # the fields by name, of mixed types


@dataclass
class RoutePlan:
    """
    The answer to a RouteRequest: one ModelResult per requested model, in order.

    ``replays``: each other model's plan flown in the rotating-ellipsoid world, when that
    model was requested (else empty).
    ``notes`` come from the aircraft's data (what was missing and what is used instead);
    ``unavailable_series`` names the trajectory series its model cannot give (all NaN).
    ``optimized``: for a request with a route objective, the OptimizedRoute; ``request`` is
    then the request as flown (the track's waypoints, ``route_objective`` great_circle).
    """

    request: 'RouteRequest'
    models: list
    comparisons: list
    replays: list = field(default_factory=list)
    notes: tuple = ()
    unavailable_series: tuple = ()
    optimized: Optional[OptimizedRoute] = None
    #: With ``cruise_levels`` auto, the vertical plan (``physics.vertical.plan.VerticalPlan``).
    vertical: Optional[Any] = None

    def model(self, name: str) -> ModelResult:
        """Return the ModelResult of an Earth model by name."""
        for result in self.models:
            if result.earth_model == name:
                return result
        raise KeyError(name)

    def replay(self, name: str) -> Replay:
        """Return the Replay of a model's plan by the model's name."""
        for replay in self.replays:
            if replay.model == name:
                return replay
        raise KeyError(name)
