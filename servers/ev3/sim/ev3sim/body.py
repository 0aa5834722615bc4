# body.py -- the simulated robot's body: its motors and how two driven wheels move it over the floor.
#
# Units: millimetres, seconds, degrees. The pose is the point midway
# between the wheels (the axle) and the heading, anticlockwise from east.
# A motor turns at a constant speed until told otherwise or until its run
# ends (`until`, in simulated seconds), so between such moments the robot
# moves along a circular arc, which advance() follows exactly.

import math


class SimMotor(object):
    """A tacho motor: speed in degrees a second, position in degrees."""

    def __init__(self, port, driver_name, max_speed):
        self.port = port
        self.driver_name = driver_name
        self.max_speed = max_speed
        self.position = 0.0
        self.speed = 0.0
        self.until = None          # when the current run ends (None: until told otherwise)
        self.stop_action = 'coast'
        self.moved_since_rest = 0.0

    def run(self, speed, now, duration=None):
        """Runs at `speed` (clamped to max_speed), for `duration` seconds if given."""
        self.speed = max(-self.max_speed, min(self.max_speed, float(speed)))
        self.until = None if duration is None else now + max(0.0, duration)
        if self.until is not None and self.until <= now:
            self.speed, self.until = 0.0, None

    def stop(self):
        self.speed, self.until = 0.0, None

    def running(self):
        return self.speed != 0.0

    def advance(self, dt):
        self.position += self.speed * dt
        self.moved_since_rest += abs(self.speed * dt)


class Body(object):
    """A two-wheeled robot: wheel diameter and track (distance between the wheels) in mm."""

    def __init__(self, left, right, wheel_diameter, track, x, y, heading):
        self.left, self.right = left, right
        self.wheel_radius = wheel_diameter / 2.0
        self.track = track
        self.x, self.y = x, y
        self.heading = heading % 360.0

    def wheel_speeds(self):
        """Linear speeds (mm/s) of the left and right wheels."""
        k = math.pi / 180.0 * self.wheel_radius
        return self.left.speed * k, self.right.speed * k

    def advance(self, dt):
        """Moves the body (and its wheels) for dt seconds at the current speeds."""
        vl, vr = self.wheel_speeds()
        v = (vl + vr) / 2.0
        w = (vr - vl) / self.track                     # radians a second, anticlockwise
        theta = math.radians(self.heading)
        if abs(w) < 1e-9:
            self.x += v * dt * math.cos(theta)
            self.y += v * dt * math.sin(theta)
        else:
            r = v / w
            self.x += r * (math.sin(theta + w * dt) - math.sin(theta))
            self.y -= r * (math.cos(theta + w * dt) - math.cos(theta))
            self.heading = (self.heading + math.degrees(w * dt)) % 360.0
        self.left.advance(dt)
        self.right.advance(dt)

    def point_ahead(self, distance):
        theta = math.radians(self.heading)
        return self.x + distance * math.cos(theta), self.y + distance * math.sin(theta)

    def moving(self):
        return self.left.running() or self.right.running()
