# test_delivery_routes.py -- the delivery manager on the simulated robot: every road leads to the right tag, turns face the right road, whole routes work.
import pytest

from conftest import Signals
from ev3sim.roadmap import BOOK_MAP, ADJACENCY, angle_difference
from sexp import Symbol

ROADS = [(x, ori) for x, ns in sorted(ADJACENCY.items()) for ori, y in enumerate(ns) if y is not None]
TURN_STEPS = {'left': -1, 'right': 1, 'around': 2}


def get_direction(x, ori, y):
    """The book's get-direction: the turn that faces y from x with orientation ori."""
    for i in range(4):
        if ADJACENCY[x][(ori + i) % 4] == y:
            return [None, 'right', 'around', 'left'][i]
    raise AssertionError('%d is not next to %d' % (y, x))


def find_path(start, end):
    """A shortest path (breadth first, as the book's find-path)."""
    paths, seen = [[start]], {start}
    while paths:
        path = paths.pop(0)
        if path[-1] == end:
            return path
        for y in ADJACENCY[path[-1]]:
            if y is not None and y not in seen:
                seen.add(y)
                paths.append(path + [y])


class Robot(object):
    """The delivery manager on a fresh simulated world, its signals recorded."""

    def __init__(self, simulation, monkeypatch, **world):
        self.sim = simulation(**world)
        self.manager = self.sim.load('delivery_manager')
        self.signals = Signals()
        monkeypatch.setattr(self.manager, 'signal_exogenous', self.signals)
        self.world = self.sim.world

    def leave(self):
        count = len(self.signals.actions) + 1
        self.manager.do_leave_location()
        self.sim.clock.release()            # waits for the robot, as a session waits for ERGO
        assert self.signals.wait(count) == ('arrive-at-location!', [])
        return self.world.snapshot()

    def turn(self, direction):
        self.manager.do_turn(direction)
        self.sim.clock.release()
        return self.world.snapshot()


def assert_arrived(snapshot, location, orientation):
    """At rest over the location's tag, facing (roughly) the way the book's orientation says.
    Off a straight road the robot faces the road's way within a few degrees; off the
    bent road from 8 to 9 it is still turning as it reaches the tag (up to 15 degrees)."""
    assert snapshot['location'] == location and snapshot['rest_location'] == location
    cx, cy = BOOK_MAP.positions[location]
    assert abs(snapshot['x'] - cx) < 20 and abs(snapshot['y'] - cy) < 20, snapshot
    assert abs(angle_difference(snapshot['heading'], BOOK_MAP.heading(location, orientation))) < 16, snapshot


@pytest.mark.parametrize('x, ori', ROADS)
def test_every_road_leads_to_the_next_tag(simulation, monkeypatch, x, ori):
    robot = Robot(simulation, monkeypatch, home=x, orientation=ori, wheel_error=0.0, track_error=0.0)
    after = robot.leave()
    assert_arrived(after, BOOK_MAP.next_location(x, ori), BOOK_MAP.next_orientation(x, ori))
    assert robot.world.events('off-road', 'stop') == []


@pytest.mark.parametrize('ori', range(4))
@pytest.mark.parametrize('direction', ['left', 'right', 'around'])
def test_a_turn_faces_the_road_the_book_expects(simulation, monkeypatch, ori, direction):
    robot = Robot(simulation, monkeypatch, home=4, orientation=ori, wheel_error=0.02, track_error=-0.04)
    after = robot.turn(direction)
    new_ori = (ori + TURN_STEPS[direction]) % 4
    assert abs(angle_difference(after['heading'], BOOK_MAP.heading(4, new_ori))) < 8
    assert robot.manager.colour.reflected_light_intensity <= robot.manager.EDGE_LIGHT
    assert robot.leave()['location'] == ADJACENCY[4][new_ori]


@pytest.mark.parametrize('wheel_error, track_error', [(0.0, 0.0), (0.03, -0.06), (-0.03, 0.12)])
def test_a_long_route_with_an_imperfectly_calibrated_robot(simulation, monkeypatch,
                                                           wheel_error, track_error):
    robot = Robot(simulation, monkeypatch, wheel_error=wheel_error, track_error=track_error)
    location, ori = 1, 1
    visited = []
    for goal in (9, 3, 11, 10, 8, 1):
        for nxt in find_path(location, goal)[1:]:
            direction = get_direction(location, ori, nxt)
            if direction:
                robot.turn(direction)
                ori = (ori + TURN_STEPS[direction]) % 4
            after = robot.leave()
            location, ori = nxt, BOOK_MAP.next_orientation(location, ori)
            assert_arrived(after, location, ori)
            visited.append(location)
    arrivals = [e.args[0] for e in robot.world.events('arrive')]
    assert arrivals == visited
    assert robot.world.events('off-road', 'stop') == []


def test_a_second_leave_while_moving_is_refused(simulation, monkeypatch):
    from ergo_manager import ActionError
    robot = Robot(simulation, monkeypatch)
    robot.manager.do_leave_location()
    with pytest.raises(ActionError) as e:
        robot.manager.do_leave_location()
    assert 'the robot is still following a road' in str(e.value)
    with pytest.raises(ActionError) as e:
        robot.manager.do_turn('left')
    assert 'turn! while the robot is still following a road' in str(e.value)
    assert robot.signals.wait(1) == ('arrive-at-location!', [])
    with pytest.raises(ActionError) as e:
        robot.manager.do_turn(Symbol('up'))
    assert 'turn! takes left, right or around, not up' in str(e.value)


def test_the_customer_loads_and_unloads_then_presses_the_button(simulation, monkeypatch):
    robot = Robot(simulation, monkeypatch, home=4, orientation=2)
    robot.world.request_delivery('pkg1', 4, 5)
    robot.manager.do_req_customer_action()
    assert robot.signals.wait(1) == ('customer-action-done!', [])
    assert [str(e) for e in robot.world.events('load', 'unload')] == ['load pkg1 at 4']
    assert robot.world.snapshot()['flag'] == pytest.approx(0.0, abs=1)   # lowered again
    robot.leave()
    robot.manager.do_req_customer_action()
    assert robot.signals.wait(3) == ('customer-action-done!', [])
    assert [str(e) for e in robot.world.events('load', 'unload')] == ['load pkg1 at 4', 'unload pkg1 at 5']
    assert robot.world.snapshot()['all_delivered']


def test_when_ergo_leaves_the_robot_stops(simulation, monkeypatch):
    robot = Robot(simulation, monkeypatch)
    robot.manager.do_leave_location()
    robot.sim.clock.sleep(1.0)                      # a second on the road
    assert robot.world.snapshot()['location'] is None
    robot.manager.finalize()
    stopped = robot.world.snapshot()
    assert not stopped['moving'] and stopped['location'] is None
    robot.sim.clock.sleep(1.0)
    assert robot.world.snapshot()['x'] == stopped['x']
    assert robot.signals.actions == []
