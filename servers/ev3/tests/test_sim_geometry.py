# test_sim_geometry.py -- the simulator's floor: the book's map laid out consistently, what the sensor sees, how the body moves.
import math

import pytest

from ev3sim.roadmap import BOOK_MAP, ADJACENCY, RoadMap, angle_difference
from ev3sim.floor import (Floor, ROAD_REFLECTANCE, TERRAIN_REFLECTANCE, TAG_REFLECTANCE,
                          ROAD_COLOUR, TERRAIN_COLOUR, TAG_COLOUR)
from ev3sim.body import Body, SimMotor


def test_the_map_is_the_books_table():
    # Figure 8.9's adjacency table, written out again here
    assert ADJACENCY == {
        1: (None, 2, None, None), 2: (None, 7, 4, 1), 3: (None, 4, None, None), 4: (3, 2, 5, 10),
        5: (4, None, 6, None), 6: (5, 7, 9, 11), 7: (2, None, 8, 6), 8: (7, None, None, 9),
        9: (6, 8, None, None), 10: (None, 4, None, None), 11: (None, 6, None, None)}
    assert len(BOOK_MAP.roads) == 12


def test_every_exit_is_where_the_clockwise_order_puts_it():
    assert BOOK_MAP.check_layout() == []
    for x, headings in BOOK_MAP.exit_headings.items():
        for i in range(4):            # u(i+1) lies 90 degrees clockwise of u(i)
            assert angle_difference(headings[i], headings[(i + 1) % 4]) == pytest.approx(90.0)


def test_a_layout_against_the_table_is_reported():
    swapped = dict(ADJACENCY)
    swapped[4] = (2, 3, 5, 10)        # 3 and 2 exchanged: no longer clockwise
    problems = RoadMap(adjacency=swapped).check_layout()
    assert any('from 4 to' in p for p in problems)


@pytest.mark.parametrize('x, ori, location, orientation', [
    (4, 1, 2, 0), (1, 1, 2, 1), (2, 2, 4, 3), (8, 3, 9, 3), (9, 1, 8, 1), (6, 2, 9, 2), (7, 3, 6, 3),
])
def test_next_location_and_orientation_follow_the_book(x, ori, location, orientation):
    # the values the book's next-location and next-orientation give (see ch8-delivery-map)
    assert BOOK_MAP.next_location(x, ori) == location
    assert BOOK_MAP.next_orientation(x, ori) == orientation


def test_a_robot_arriving_faces_away_from_where_it_came_from():
    for x, neighbours in ADJACENCY.items():
        for ori, y in enumerate(neighbours):
            if y is None:
                continue
            arriving = BOOK_MAP.heading(y, BOOK_MAP.next_orientation(x, ori))
            back = BOOK_MAP.road(x, y).exit_heading(y)
            assert abs(angle_difference(arriving, back + 180.0)) < 1.0, (x, y)


def test_the_bent_road_from_8_to_9_is_longer_than_the_straight_line():
    road = BOOK_MAP.road(8, 9)
    (ax, ay), (bx, by) = BOOK_MAP.positions[8], BOOK_MAP.positions[9]
    assert road.length > math.hypot(bx - ax, by - ay) * 1.05
    assert road.nearest(BOOK_MAP.positions[8])[0] == pytest.approx(0.0, abs=1e-6)


class NoNoise(object):
    def gauss(self, mu, sigma):
        return 0.0


def test_the_sensor_sees_road_terrain_tag_and_a_gradient_at_the_edge():
    floor = Floor(BOOK_MAP, NoNoise())
    on_road = (225.0, 0.0)                       # between 3 and 4
    assert floor.reflectance(on_road) == ROAD_REFLECTANCE
    assert floor.colour(on_road) == ROAD_COLOUR
    assert floor.reflectance((225.0, 200.0)) == TERRAIN_REFLECTANCE
    assert floor.colour((225.0, 200.0)) == TERRAIN_COLOUR
    assert floor.reflectance(BOOK_MAP.positions[5]) == TAG_REFLECTANCE
    assert floor.colour(BOOK_MAP.positions[5]) == TAG_COLOUR
    across = [floor.reflectance((225.0, y)) for y in range(0, 30, 2)]
    assert across == sorted(across)              # brighter and brighter away from the road
    assert ROAD_REFLECTANCE < floor.reflectance((225.0, 10.0)) < TERRAIN_REFLECTANCE


def body(left_speed, right_speed):
    left, right = SimMotor('outB', 'lego-ev3-l-motor', 1050), SimMotor('outC', 'lego-ev3-l-motor', 1050)
    left.run(left_speed, 0.0)
    right.run(right_speed, 0.0)
    return Body(left, right, 56.0, 120.0, 0.0, 0.0, 0.0)


def test_equal_wheel_speeds_drive_straight():
    b = body(360.0, 360.0)
    b.advance(2.0)                                # two turns of a 56 mm wheel
    assert b.x == pytest.approx(2 * math.pi * 56.0)
    assert b.y == pytest.approx(0.0) and b.heading == pytest.approx(0.0)
    assert b.left.position == pytest.approx(720.0)


def test_opposite_wheel_speeds_spin_on_the_spot():
    wheel = 90.0 * 120.0 / 56.0                   # wheel degrees for a quarter turn
    b = body(-wheel, wheel)
    b.advance(1.0)
    assert b.heading == pytest.approx(90.0)
    assert math.hypot(b.x, b.y) == pytest.approx(0.0, abs=1e-9)


def test_unequal_speeds_follow_an_arc_whatever_the_step():
    whole, steps = body(200.0, 300.0), body(200.0, 300.0)
    whole.advance(1.5)
    for _ in range(150):
        steps.advance(0.01)
    assert (whole.x, whole.y, whole.heading) == pytest.approx((steps.x, steps.y, steps.heading))
    assert whole.heading > 0                      # the faster right wheel turns it left
