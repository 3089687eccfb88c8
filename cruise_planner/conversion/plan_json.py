# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The JSON form of a plan (``cruise-planner plan --json``) and its reading back.

Shape: ``{"route": {...}, "models": {"<model>": {"summary": {...}, "trajectory":
{"<series>": [...]}}}, "comparison": {"<other>_vs_<reference>": {...}}, "notes": [...],
"unavailable_series": [...]}``. A series the aircraft's model cannot give (the elevator of an
OpenAP type: NaN in the plan) is a list of nulls, since JSON has no NaN; ``notes`` say why.
When the plan has replays in the rotating-ellipsoid world (``rotating_ellipsoid`` was requested
with other models), ``comparison`` also holds ``"replay": {"<model>": {"miss_m",
"max_deviation_m", "end_cross_track_m", "end_along_track_to_go_m", "flight_time_s", "track":
{"time_s", "latitude_deg", "longitude_deg", "cross_track_m"}}}``.
"""

from dataclasses import asdict

from cruise_planner.physics.results import Summary
from cruise_planner.physics.results import Trajectory


def route_to_dict(request):
    """Return the request as a JSON-ready mapping."""
    data = asdict(request)
    data['earth_models'] = list(request.earth_models)
    return data


#: Key of the replays in the JSON's ``comparison`` mapping (model pairs are "<a>_vs_<b>").
REPLAY_KEY = 'replay'


def _trajectory_dict(trajectory, unavailable_series):
    data = trajectory.as_dict()
    for name in unavailable_series:
        data[name] = [None] * len(trajectory)
    return data


def plan_to_dict(route_plan):
    """Return a RoutePlan as a JSON-ready mapping (no NaN: unavailable series are nulls)."""
    comparison = {f'{c.other_model}_vs_{c.reference_model}': c.as_dict()
                  for c in route_plan.comparisons}
    if route_plan.replays:
        comparison[REPLAY_KEY] = {replay.model: replay.as_dict()
                                  for replay in route_plan.replays}
    return {
        'route': route_to_dict(route_plan.request),
        'models': {result.earth_model: {
            'summary': result.summary.as_dict(),
            'trajectory': _trajectory_dict(result.trajectory, route_plan.unavailable_series)}
            for result in route_plan.models},
        'comparison': comparison,
        'notes': list(route_plan.notes),
        'unavailable_series': list(route_plan.unavailable_series),
    }


def models_from_dict(data):
    """Return {model: (Trajectory, Summary)} from a mapping made by plan_to_dict (null: NaN)."""
    return {name: (Trajectory.from_dict(entry['trajectory']), Summary.from_dict(entry['summary']))
            for name, entry in data['models'].items()}
