# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The planner process under fuzzed requests, under load, and killed in the middle of a plan.

- Fuzz: hypothesis requests through the real service of one planner_node process; each answer
  is compared with the physics core called here on the same request (the same success or
  error code, the same message), a success has no non-finite value, and the node answers a
  good request at the end.
- Load: 16 clients in spawned processes (each its own rclpy context), 20 Zagreb-London
  requests each, at once, against one planner_node started with max_concurrent_requests:=16,
  its maximum. Each client has one request in flight at a time, so at most 16 run at once and
  BUSY cannot happen: a BUSY answer counts as a failure (nothing is retried). Every response
  must be correct, none lost, and the planner's RSS after the load within 10% of its level
  after a warm-up. Throughput and latencies are printed (run with -s), never asserted.
- Faults: the planner SIGKILLed while it plans a long route (Singapore-New York, 1 s samples,
  three models) for a service call and for an action goal: the client's wait ends at its own
  timeout (never a hang) and the client is still usable; a restarted planner serves it.

The bad-request matrix, BUSY past the cap, cancel and the sample cap are in
test_planner_process.py and test_planner_limits.py.
"""

import math
import os
import signal
import time
import types

from cruise_planner import config
from cruise_planner import fleet
from cruise_planner.conversion import messages as convert
from cruise_planner.interface import error_code_of, ErrorCode, PLANNER_NODE
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.physics import plan
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics import PlanningError
from cruise_planner.resolver import RequestDefaults, resolve_inputs
from cruise_planner.testing import load_clients
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
from hypothesis import example
from hypothesis import given
from hypothesis import HealthCheck
from hypothesis import settings
from hypothesis import strategies as st
import numpy as np
import psutil
import pytest

CLIENTS = 16
REQUESTS_PER_CLIENT = 20
#: Per-request timeout of the load clients: a Zagreb-London plan takes ~10 ms; 16 at once on
#: 2 cores well under a second.
CLIENT_TIMEOUT_S = 10.0
#: Concurrent requests of each warm-up round from the test's client.
WARM_UP_BURST = 8
RSS_TOLERANCE = 0.10
FUZZ_CASES = 60
KILL_WAIT_S = 3.0

SERVICE_FUZZ = settings(max_examples=FUZZ_CASES, derandomize=True, database=None,
                        deadline=None, suppress_health_check=list(HealthCheck),
                        print_blob=True)


# --- one planner for the fuzz and the load tests ------------------------------------------


@pytest.fixture(scope='module')
def planner(start_planner):
    """Start one planner_node allowing 16 concurrent plans."""
    return start_planner('-p', f'max_concurrent_requests:={CLIENTS}')


@pytest.fixture(scope='module')
def client(planner, make_client):
    """Return a client of the shared planner, ready."""
    client = make_client('load_and_faults_client')
    client.wait_ready(processes=[planner])
    return client


def assert_good_request_served(client, process):
    """Assert the node answers a default (Zagreb-London) request with success."""
    process.check_alive()
    response = client.call(PlanRoute.Request(), 30.0)
    assert response.success, response.message
    assert [t.earth_model for t in response.trajectories] == ['flat', 'rotating_sphere']


# --- fuzz through the service ---------------------------------------------------------------

#: Text as a ROS string carries it: no surrogates (not UTF-8), no NUL (C strings).
ROS_TEXT = st.text(st.characters(exclude_categories=('Cs',), exclude_characters='\x00'),
                   max_size=60)
WILD_TEXT = st.one_of(ROS_TEXT, st.sampled_from(['', 'b747', 'flat', 'rk4', 'adaptive',
                                                 'x' * 10240, 'ü' * 3000, 'a\nb']))
SPECIAL = st.sampled_from([math.nan, math.inf, -math.inf, 0.0, -0.0, 5e-324, 1e308, -1e308,
                           91.0, -181.0, 1e-6, 0.1, 13747.0, 1e9, -1.0])
WILD_FLOAT = st.one_of(st.floats(), SPECIAL, st.floats(-1e4, 1e4))

FLOAT_FIELDS = {
    'origin.latitude': st.floats(-65.0, 65.0), 'origin.longitude': st.floats(-180.0, 180.0),
    'destination.latitude': st.floats(-65.0, 65.0),
    'destination.longitude': st.floats(-180.0, 180.0),
    'cruise_altitude_m': st.floats(0.0, 13747.0), 'mach': st.floats(0.0, 0.92),
    'mass_kg': st.one_of(st.just(0.0), st.floats(178756.0, 396893.0)),
    'wind_mps.x': st.floats(-60.0, 60.0), 'wind_mps.y': st.floats(-60.0, 60.0),
    'sample_interval_s': st.one_of(st.just(0.0), st.floats(20.0, 900.0)),
}
TEXT_FIELDS = {
    'route_id': st.text(st.characters(min_codepoint=32, max_codepoint=126), max_size=30),
    'aircraft': st.sampled_from(['', 'b747']),
    'integrator': st.sampled_from(['', 'rk4', 'adaptive']),
    'earth_models': st.lists(st.sampled_from(('flat', 'sphere', 'rotating_sphere')),
                             max_size=3, unique=True),
}
#: Requests that plan, run whatever the draw gives (the success side of the fuzz): the default
#: route, other model sets, a wind, another level and Mach, and Munich - Rome.
SUCCESS_EXAMPLES = (
    {}, {'earth_models': ['sphere', 'rotating_sphere']}, {'wind_mps.x': 30.0, 'wind_mps.y': -10.0},
    {'cruise_altitude_m': 10000.0, 'mach': 0.85, 'integrator': 'adaptive'},
    {'origin.latitude': 48.354, 'origin.longitude': 11.786, 'destination.latitude': 41.800,
     'destination.longitude': 12.239, 'earth_models': ['flat']},
)
WILD_LISTS = st.lists(st.one_of(st.sampled_from(('flat', 'sphere', 'rotating_sphere')),
                                WILD_TEXT), max_size=5)


@st.composite
def service_requests(draw):
    """Draw a PlanRoute request as {field: value}: sensible but for up to 4 wild fields."""
    names = sorted(FLOAT_FIELDS) + sorted(TEXT_FIELDS)
    wild = draw(st.sets(st.sampled_from(names), max_size=4))
    values = {}
    for name in names:
        if name in FLOAT_FIELDS:
            values[name] = draw(WILD_FLOAT if name in wild else FLOAT_FIELDS[name])
        elif name == 'earth_models':
            values[name] = draw(WILD_LISTS if name in wild else TEXT_FIELDS[name])
        else:
            values[name] = draw(WILD_TEXT if name in wild else TEXT_FIELDS[name])
    return values


def example_each(cases):
    """Decorate a hypothesis test with an explicit example for each of cases."""
    def decorate(test):
        for case in reversed(cases):
            test = example(case)(test)
        return test
    return decorate


def to_message(values, cls=PlanRoute.Request):
    """Build a request message from {dotted field: value}."""
    return convert.message_with(cls, values)


class LocalPlanner:
    """The physics core called here as the node is configured (config/planner.yaml)."""

    def __init__(self):
        """Read the defaults and settings of config/planner.yaml."""
        parameters = config.load_planner_defaults()
        self.defaults = RequestDefaults.from_parameters(parameters, config.load_routes()[0])
        self.settings = PlannerSettings.from_parameters(parameters)

    def outcome(self, message):
        """Return (error code, message) the node should answer, (NONE, '') for a success."""
        try:
            resolved = resolve_inputs(convert.to_inputs(message), self.defaults,
                                      fleet.load_aircraft)
            plan(resolved.request, resolved.aircraft, self.settings, replays=False)
        except PlanningError as error:
            return error_code_of(error), str(error)
        return ErrorCode.NONE, ''


def non_finite_in(response):
    """Return the first non-finite float of a response (series and summaries), or None."""
    for trajectory in response.trajectories:
        for name, kind in trajectory.get_fields_and_field_types().items():
            if kind == 'sequence<double>':
                values = np.asarray(getattr(trajectory, name))
                if not np.all(np.isfinite(values)):
                    return f'{trajectory.earth_model} {name}'
    for message in list(response.summaries) + list(response.comparisons):
        for name, kind in message.get_fields_and_field_types().items():
            if kind == 'double' and not math.isfinite(getattr(message, name)):
                return f'{type(message).__name__} {name}'
    return None


@pytest.mark.timeout(120)
def test_fuzzed_requests_through_the_service(client, planner):
    """Every fuzzed request is answered as the physics core says; successes are finite."""
    local = LocalPlanner()
    tally = {}

    @SERVICE_FUZZ
    @given(service_requests())
    @example_each(SUCCESS_EXAMPLES)
    def run(values):
        message = to_message(values)
        expected_code, expected_message = local.outcome(message)
        response = client.call(message, 30.0)
        name = ErrorCode(response.error_code).name
        tally[name] = tally.get(name, 0) + 1
        if expected_code == ErrorCode.NONE:
            assert response.success, response.message
            assert response.error_code == ErrorCode.NONE
            problem = non_finite_in(response)
            assert problem is None, f'non-finite value in a success: {problem}'
            assert len(response.trajectories) == len(response.summaries) >= 1
        else:
            assert not response.success
            assert response.error_code == expected_code, response.message
            assert response.message == expected_message
            assert response.trajectories == [] and response.summaries == []
    try:
        run()
    finally:
        print(f'\nservice fuzz: {dict(sorted(tally.items()))}')
    assert tally.get('NONE', 0) >= 5, tally
    assert sum(tally.values()) - tally.get('NONE', 0) >= 10, tally
    assert_good_request_served(client, planner)


# --- load ------------------------------------------------------------------------------------


def warm_up(client, rounds=4, burst=WARM_UP_BURST):
    """Serve bursts of concurrent Zagreb-London requests from the test's client."""
    for r in range(rounds):
        futures = [client.service.call_async(load_clients.zagreb_london_request(f'warm-{r}-{i}'))
                   for i in range(burst)]
        for i, future in enumerate(futures):
            response = client.result(future, CLIENT_TIMEOUT_S)
            assert load_clients.response_problem(response, f'warm-{r}-{i}') is None


@pytest.mark.timeout(150)
def test_sixteen_client_processes_at_once(client, planner):
    """Serve 16 x 20 concurrent requests correctly, none lost, RSS back after the load."""
    warm_up(client)
    rss_warm = load_clients.settled_rss_bytes(planner.pid)
    results, started = load_clients.run_load(CLIENTS, REQUESTS_PER_CLIENT, CLIENT_TIMEOUT_S,
                                             REQUESTS_PER_CLIENT * CLIENT_TIMEOUT_S / 4)
    planner.check_alive()
    errors = {i: error for i, (_, error) in results.items() if error}
    assert not errors, errors
    assert sorted(results) == list(range(CLIENTS)), f'clients reported: {sorted(results)}'
    records = [record for i in sorted(results) for record in results[i][0]]
    rss_after = load_clients.settled_rss_bytes(planner.pid, samples=10)
    figures = load_clients.figures(records, started)
    print(f'\nload ({os.cpu_count()} CPUs): '
          + load_clients.describe(figures, CLIENTS, rss_warm, rss_after))
    statuses = figures['statuses']
    bad = [(i, r) for i in sorted(results) for r in results[i][0] if r[1] != 'ok']
    assert not bad, (f'{statuses} of {CLIENTS * REQUESTS_PER_CLIENT} requests '
                     f'(timeout = no answer in {CLIENT_TIMEOUT_S} s, lost); first: {bad[:5]}')
    for i, (client_records, _) in results.items():
        assert [r[0] for r in client_records] == list(range(REQUESTS_PER_CLIENT)), i
    assert len(records) == CLIENTS * REQUESTS_PER_CLIENT
    assert rss_after <= rss_warm * (1 + RSS_TOLERANCE), (rss_warm, rss_after)
    assert_good_request_served(client, planner)


# --- faults: SIGKILL during a plan -----------------------------------------------------------


def served_again(client, process, timeout_s=60.0, attempt_s=3.0):
    """Send good requests until one succeeds (a new server needs discovery first)."""
    deadline = time.monotonic() + timeout_s
    attempts = 0
    while time.monotonic() < deadline:
        process.check_alive()
        attempts += 1
        try:
            response = client.call(PlanRoute.Request(route_id=f'again-{attempts}'), attempt_s)
        except TimeoutError:
            continue
        assert response.success, response.message
        assert response.trajectories[0].route_id == f'again-{attempts}'
        return attempts
    raise AssertionError(f'restarted planner did not answer in {timeout_s} s')


def wait_until_busy(pid, cpu_s=0.3, timeout_s=EVENT_TIMEOUT_S):
    """Wait until a process has used cpu_s of CPU time more than now (it is computing)."""
    process = psutil.Process(pid)
    before = sum(process.cpu_times()[:2])
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if sum(process.cpu_times()[:2]) - before >= cpu_s:
            return
        time.sleep(0.02)
    raise AssertionError(f'planner did not start computing within {timeout_s} s')


@pytest.fixture(scope='module')
def faults(start_planner, make_client):
    """Return the fault tests' state: start() of planners under /faults, client, process."""
    def start():
        return start_planner('-r', '__ns:=/faults')
    state = types.SimpleNamespace(
        start=start, process=start(),
        client=make_client('faults_client', planner_node=f'faults/{PLANNER_NODE}'))
    state.client.wait_ready(processes=[state.process])
    return state


@pytest.mark.timeout(120)
def test_planner_killed_during_a_service_call(faults, tools):
    """The client's wait ends at its timeout; the restarted planner serves the same client."""
    faults.client.wait_ready(processes=[faults.process])
    future = faults.client.service.call_async(tools.long_request(route_id='killed-call'))
    wait_until_busy(faults.process.pid)
    assert not future.done(), 'the long plan finished before the kill: make it longer'
    assert faults.process.kill() == -signal.SIGKILL
    waited = time.monotonic()
    answered = faults.client.wait_for_future(future, KILL_WAIT_S)
    waited = time.monotonic() - waited
    faults.client.service.remove_pending_request(future)
    assert not answered, future.result()
    assert waited < KILL_WAIT_S + 1.0
    faults.process = faults.start()
    attempts = served_again(faults.client, faults.process)
    print(f'\nservice kill: no answer within {KILL_WAIT_S} s, as expected; restarted planner '
          f'answered attempt {attempts}')


@pytest.mark.timeout(120)
def test_planner_killed_during_an_action_goal(faults, tools):
    """A goal killed mid-integration: get_result ends at its timeout; a restart serves."""
    faults.client.wait_ready(processes=[faults.process])
    feedback = []
    goal = tools.long_request(PlanRouteAction.Goal, route_id='killed-goal')
    handle = faults.client.send_goal(goal, feedback, 30.0)
    result_future = faults.client.result_async(handle)
    assert tools.wait_until(lambda: feedback and feedback[-1][1].fraction_complete > 0.05,
                            30.0), 'no feedback past 5%: not integrating'
    assert not result_future.done(), 'the goal finished before the kill: make it longer'
    fraction = feedback[-1][1].fraction_complete
    assert faults.process.kill() == -signal.SIGKILL
    waited = time.monotonic()
    answered = faults.client.wait_for_future(result_future, KILL_WAIT_S)
    waited = time.monotonic() - waited
    assert not answered, result_future.result()
    assert waited < KILL_WAIT_S + 1.0
    faults.process = faults.start()
    attempts = served_again(faults.client, faults.process)
    # The restarted planner also runs a goal to the end for the same action client.
    handle = faults.client.send_goal(PlanRouteAction.Goal(route_id='after-restart'),
                                     timeout_s=30.0)
    result = faults.client.result(faults.client.result_async(handle), 30.0).result
    assert result.success, result.message
    print(f'\naction kill at {fraction:.0%} of the goal: no result within {KILL_WAIT_S} s, as '
          f'expected; restarted planner answered attempt {attempts}, then a goal')
