# roadmap.py -- the book's road map (Figure 8.9) laid out on a floor: where the locations are and where the roads run, in millimetres.
#
#   1 ------ 2 ------------- 7 ------ 8          y = 450
#            |               |         \
#            |               |          `---.
#   3 ------ 4 ------ 5 ---- 6 --------------- 9  y = 0
#            |               |
#            10              11                  y = -450
#
# The connectivity is the book's adjacency table: location x maps to four
# neighbours (u0 u1 u2 u3) in clockwise order, #f (None) where no road
# leaves. The floor has a road (dark tape) along every pair of neighbours
# and a bright tag at every location. Roads leave a location in straight
# lines at right angles, so that a robot can turn there by dead reckoning;
# the road from 8 to 9 bends on the way. The direction of each exit is
# computed from the road's shape, and check_layout() verifies that the
# exits of every location lie clockwise in the table's order.

import math

# The book's adjacency table (Figure 8.9), location -> (u0, u1, u2, u3).
ADJACENCY = {
    1: (None, 2, None, None), 2: (None, 7, 4, 1), 3: (None, 4, None, None),
    4: (3, 2, 5, 10), 5: (4, None, 6, None), 6: (5, 7, 9, 11), 7: (2, None, 8, 6),
    8: (7, None, None, 9), 9: (6, 8, None, None), 10: (None, 4, None, None),
    11: (None, 6, None, None),
}

GRID = 450.0
POSITIONS = {
    1: (0.0, GRID), 2: (GRID, GRID), 7: (3 * GRID, GRID), 8: (4 * GRID, GRID),
    3: (0.0, 0.0), 4: (GRID, 0.0), 5: (2 * GRID, 0.0), 6: (3 * GRID, 0.0), 9: (5 * GRID, 0.0),
    10: (GRID, -GRID), 11: (3 * GRID, -GRID),
}

# Roads that are not straight: (from, to) -> an S-bend that leaves `from` in
# the direction `leaves` (degrees) and enters `to` in that same direction:
# a straight run of `straight` mm, an arc of `radius` mm bending `bend`
# degrees towards `to`, a straight diagonal, the same arc bending back, and
# a last straight run. The straight ends let the sensor of a robot standing
# on either tag see the road's centre ahead of it.
CURVES = {(8, 9): {'leaves': 270.0, 'straight': 60.0, 'radius': 150.0, 'bend': 80.0}}
ARC_STEP_DEGREES = 5.0

ROAD_HALF_WIDTH = 10.0    # black tape 20 mm wide
TAG_RADIUS = 30.0         # a bright disc 60 mm across at each location


def bezier(points, t):
    """A point of the Bezier curve with these control points (de Casteljau)."""
    pts = list(points)
    while len(pts) > 1:
        pts = [((1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1]) for a, b in zip(pts, pts[1:])]
    return pts[0]


def s_bend(start, end, leaves, straight, radius, bend):
    """The points of an S-bend road from start to end (see CURVES)."""
    h = math.radians(leaves)
    forward, left = (math.cos(h), math.sin(h)), (-math.sin(h), math.cos(h))
    dx, dy = end[0] - start[0], end[1] - start[1]
    ahead, aside = dx * forward[0] + dy * forward[1], dx * left[0] + dy * left[1]
    side = 1.0 if aside > 0 else -1.0
    a = math.radians(bend)
    diagonal = (abs(aside) - 2 * radius * (1 - math.cos(a))) / math.sin(a)
    last = ahead - straight - 2 * radius * math.sin(a) - diagonal * math.cos(a)
    if diagonal < 0 or last < 0:
        raise ValueError('no S-bend with these measures fits between %s and %s' % (start, end))
    points = [start]
    pos, heading = start, leaves

    def go(distance):
        r = math.radians(heading)
        return pos[0] + distance * math.cos(r), pos[1] + distance * math.sin(r)

    def arc(turn):
        # turn > 0: anticlockwise; the centre lies `radius` to that side
        nonlocal pos, heading
        steps = int(math.ceil(abs(turn) / ARC_STEP_DEGREES))
        r = math.radians(heading + (90.0 if turn > 0 else -90.0))
        centre = (pos[0] + radius * math.cos(r), pos[1] + radius * math.sin(r))
        start_angle = math.degrees(math.atan2(pos[1] - centre[1], pos[0] - centre[0]))
        for i in range(1, steps + 1):
            angle = math.radians(start_angle + turn * i / steps)
            points.append((centre[0] + radius * math.cos(angle), centre[1] + radius * math.sin(angle)))
        pos, heading = points[-1], heading + turn

    pos = go(straight)
    points.append(pos)
    arc(side * bend)
    pos = go(diagonal)
    points.append(pos)
    arc(-side * bend)
    points.append(end)
    return points


def heading_of(a, b):
    """The direction from point a to point b, in degrees anticlockwise from east (0..360)."""
    return math.degrees(math.atan2(b[1] - a[1], b[0] - a[0])) % 360.0


def angle_difference(a, b):
    """a - b in degrees, in (-180, 180]."""
    d = (a - b) % 360.0
    return d - 360.0 if d > 180.0 else d


class Road(object):
    """A road between two neighbouring locations: a polyline from `a` to `b`."""

    def __init__(self, a, b, points, tangents=None):
        self.a, self.b = a, b
        self.points = points
        # the directions in which the road leaves a and leaves b
        self.tangents = tangents or (heading_of(points[0], points[1]), heading_of(points[-1], points[-2]))
        self.segments = list(zip(points, points[1:]))
        self.lengths = [math.hypot(q[0] - p[0], q[1] - p[1]) for p, q in self.segments]
        self.length = sum(self.lengths)
        xs, ys = [q[0] for q in points], [q[1] for q in points]
        self.box = (min(xs), min(ys), max(xs), max(ys))

    def box_distance(self, p):
        """A lower bound of the distance from p to the road (0 inside its bounding box)."""
        x0, y0, x1, y1 = self.box
        dx = max(x0 - p[0], 0.0, p[0] - x1)
        dy = max(y0 - p[1], 0.0, p[1] - y1)
        return math.hypot(dx, dy)

    def nearest(self, p):
        """(distance from p to the road, fraction of the way from a to b of the nearest point)."""
        best, best_along, along = float('inf'), 0.0, 0.0
        for (s, e), length in zip(self.segments, self.lengths):
            dx, dy = e[0] - s[0], e[1] - s[1]
            t = 0.0 if length == 0 else max(0.0, min(1.0, ((p[0] - s[0]) * dx + (p[1] - s[1]) * dy) / (length * length)))
            d = math.hypot(p[0] - (s[0] + t * dx), p[1] - (s[1] + t * dy))
            if d < best:
                best, best_along = d, along + t * length
            along += length
        return best, best_along / self.length

    def exit_heading(self, location):
        """The direction in which the road leaves `location` (one of its ends)."""
        return self.tangents[0] if location == self.a else self.tangents[1]


class RoadMap(object):
    def __init__(self, adjacency=ADJACENCY, positions=POSITIONS, curves=CURVES):
        self.adjacency = dict(adjacency)
        self.positions = dict(positions)
        self.roads = {}
        for x, neighbours in sorted(self.adjacency.items()):
            for y in neighbours:
                if y is not None and frozenset((x, y)) not in self.roads:
                    self.roads[frozenset((x, y))] = self.make_road(x, y, curves)
        self.exit_headings = dict((x, self.exits_of(x)) for x in self.adjacency)

    def make_road(self, x, y, curves):
        if (x, y) not in curves and (y, x) not in curves:
            return Road(x, y, [self.positions[x], self.positions[y]])
        a, b = (x, y) if (x, y) in curves else (y, x)
        return Road(a, b, s_bend(self.positions[a], self.positions[b], **curves[(a, b)]))

    def road(self, x, y):
        return self.roads.get(frozenset((x, y)))

    def exits_of(self, x):
        """Headings (degrees) of the four slots (u0..u3) of location x: each slot
        lies 90 degrees clockwise of the one before, starting from a real exit."""
        neighbours = self.adjacency[x]
        for i, y in enumerate(neighbours):
            if y is not None:
                h = self.road(x, y).exit_heading(x)
                return [(h + 90.0 * (i - j)) % 360.0 for j in range(4)]
        return [0.0, 270.0, 180.0, 90.0]          # an isolated point: any compass will do

    def check_layout(self, tolerance=1.0):
        """Problems with the layout: exits not where the table's clockwise order puts them."""
        problems = []
        for x, neighbours in sorted(self.adjacency.items()):
            for i, y in enumerate(neighbours):
                if y is None:
                    continue
                actual = self.road(x, y).exit_heading(x)
                wanted = self.exit_headings[x][i]
                if abs(angle_difference(actual, wanted)) > tolerance:
                    problems.append('the road from %d to %d leaves at %.0f degrees, not %.0f'
                                    % (x, y, actual, wanted))
                if self.adjacency.get(y) is None or x not in self.adjacency[y]:
                    problems.append('%d lists %d as a neighbour but not the other way round' % (x, y))
        return problems

    # --- what the floor looks like at a point ------------------------------------

    def distance_to_road(self, p):
        best = float('inf')
        for road in self.roads.values():
            if road.box_distance(p) < best:
                best = min(best, road.nearest(p)[0])
        return best

    def nearest_road(self, p):
        """(road, distance, fraction of the way from road.a to road.b)."""
        best = None
        for road in self.roads.values():
            d, along = road.nearest(p)
            if best is None or d < best[1]:
                best = (road, d, along)
        return best

    def distance_to_tag(self, p):
        """(distance to the nearest location's centre, that location)."""
        return min((math.hypot(p[0] - c[0], p[1] - c[1]), x) for x, c in self.positions.items())

    def location_near(self, p, radius):
        d, x = self.distance_to_tag(p)
        return x if d <= radius else None

    def bounds(self):
        xs = [p[0] for road in self.roads.values() for p in road.points]
        ys = [p[1] for road in self.roads.values() for p in road.points]
        return min(xs), min(ys), max(xs), max(ys)

    # --- the book's map functions, for checking a route --------------------------

    def next_location(self, x, orientation):
        return self.adjacency[x][orientation]

    def next_orientation(self, x, orientation):
        y = self.next_location(x, orientation)
        return (self.adjacency[y].index(x) + 2) % 4

    def heading(self, x, orientation):
        """The compass heading (degrees) of a robot at x with the book's orientation."""
        return self.exit_headings[x][orientation]


BOOK_MAP = RoadMap()
