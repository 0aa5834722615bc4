# display.py -- shows the simulated robot in the terminal: a line for each event (--show), or a map redrawn in place (--show=map).

import math
import sys
import threading

from ev3sim.clock import REAL_SLEEP

COMPASS = ['east', 'north-east', 'north', 'north-west', 'west', 'south-west', 'south', 'south-east']
ARROWS = ['>', '/', '^', '\\', '<', '/', 'v', '\\']


def compass(heading):
    return COMPASS[int((heading + 22.5) % 360 // 45)]


def whereabouts(world, x, y, heading):
    """Where the robot is, in words: at a location, or how far along which road
    towards the location it faces."""
    roadmap = world.roadmap
    location = roadmap.location_near((x, y), 45.0)
    if location is not None:
        return 'at %d' % location
    road, distance, along = roadmap.nearest_road((x, y))
    if distance > 60.0:
        return 'off the roads, %.0f mm from the road %d-%d' % (distance, road.a, road.b)
    ahead = (x + 10.0 * math.cos(math.radians(heading)), y + 10.0 * math.sin(math.radians(heading)))
    start, end = road.a, road.b
    if road.nearest(ahead)[1] < along:          # facing a: say how far towards a
        start, end, along = end, start, 1.0 - along
    return 'on the road %d-%d, %d%% of the way to %d' % (start, end, round(100 * along), end)


class LineDisplay(object):
    """Prints each event, and the robot's position every simulated second while it moves."""

    def __init__(self, world, stream=None):
        self.world = world
        self.stream = stream or sys.stdout
        world.listeners.append(self.show)

    def show(self, event):
        if event.kind == 'position':
            x, y, heading = event.args
            text = 'robot %s, heading %s' % (whereabouts(self.world, x, y, heading), compass(heading))
        else:
            text = str(event)
        self.stream.write('[sim %7.2f s] %s\n' % (event.time, text))
        self.stream.flush()


class MapDisplay(object):
    """Redraws the map with the robot on it, and the latest events, a few times a second."""
    MM_PER_COLUMN = 50.0
    MM_PER_ROW = 90.0
    EVENTS_SHOWN = 8

    def __init__(self, world, stream=None, every=0.2):
        self.world = world
        self.stream = stream or sys.stdout
        self.every = every
        self.background = self.draw_roads()
        threading.Thread(target=self.run, name='map-display', daemon=True).start()

    def cell(self, x, y):
        x0, _, _, y1 = self.bounds
        return int(round((y1 - y) / self.MM_PER_ROW)), int(round((x - x0) / self.MM_PER_COLUMN))

    def draw_roads(self):
        roadmap = self.world.roadmap
        x0, y0, x1, y1 = self.bounds = roadmap.bounds()
        rows = int(round((y1 - y0) / self.MM_PER_ROW)) + 1
        columns = int(round((x1 - x0) / self.MM_PER_COLUMN)) + 3
        grid = [[' '] * columns for _ in range(rows)]
        for road in roadmap.roads.values():
            for (sx, sy), (ex, ey) in road.segments:
                steps = max(1, int(max(abs(ex - sx), abs(ey - sy)) / 10))
                dx, dy = ex - sx, ey - sy
                mark = '-' if abs(dx) > 2 * abs(dy) else '|' if abs(dy) > 2 * abs(dx) else ('/' if dx * dy > 0 else '\\')
                for i in range(steps + 1):
                    r, c = self.cell(sx + dx * i / steps, sy + dy * i / steps)
                    grid[r][c] = mark
        for location, (x, y) in roadmap.positions.items():
            r, c = self.cell(x, y)
            for i, ch in enumerate(str(location)):
                grid[r][min(columns - 1, c + i)] = ch
        return grid

    def frame(self):
        s = self.world.snapshot()
        grid = [row[:] for row in self.background]
        r, c = self.cell(s['x'], s['y'])
        grid[r][c] = ARROWS[int((s['heading'] + 22.5) % 360 // 45)]
        lines = [''.join(row).rstrip() for row in grid]
        lines.append('')
        lines.append('[sim %7.2f s] robot %s, heading %s%s%s' % (
            s['time'], whereabouts(self.world, s['x'], s['y'], s['heading']), compass(s['heading']),
            ', moving' if s['moving'] else '', ', flag up' if s['flag'] >= 60 else ''))
        lines.append('on board: %s' % (' '.join(s['on_board']) or 'nothing'))
        for event in self.world.events()[-self.EVENTS_SHOWN:]:
            lines.append('  [%7.2f s] %s' % (event.time, event))
        return lines

    def run(self):
        while True:
            self.stream.write('\x1b[H\x1b[2J' + '\n'.join(self.frame()) + '\n')
            self.stream.flush()
            REAL_SLEEP(self.every)
