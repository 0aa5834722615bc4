# world.py -- the simulated delivery robot on the book's map: its body, ports, sensors, the customers, and the trace of what happens.
#
# The robot as built (what a real one would be): a large motor on each of
# ports B (left wheel) and C (right wheel), a large motor on port A that
# raises a flag, a touch sensor on port 1 (on top, for the customer) and a
# colour sensor on port 3 looking down, SENSOR_AHEAD mm in front of the axle.
# It starts at its home location with the book's initial orientation.
# A customer answers the robot's call when, at rest at a location, it
# raises its flag: after a while the customer loads and unloads and presses
# the touch sensor.
#
# The world is advanced lazily to the clock's time by every access, in
# steps of at most MAX_STEP simulated seconds, and split exactly where a
# motor's run ends or a customer acts. Every access holds the world's lock,
# so the robot's threads, the clock and the display see one consistent
# world. A thread that uses a device holds simulated time until it sleeps
# (see clock.py); snapshot() (for displays and tests) does not. What happens is appended to `trace` (events with their simulated
# time) and passed to the listeners (the display).

import math
import random
import threading

from ev3sim.body import Body, SimMotor
from ev3sim.customers import Customers
from ev3sim.floor import Floor
from ev3sim.roadmap import BOOK_MAP, angle_difference

WHEEL_DIAMETER = 56.0       # mm, the EV3 set's tyres
TRACK = 120.0               # mm between the wheels
SENSOR_AHEAD = 70.0         # mm from the axle to the colour sensor
LARGE_MOTOR_MAX_SPEED = 1050.0

FLAG, LEFT_WHEEL, RIGHT_WHEEL = 'outA', 'outB', 'outC'
TOUCH_PORT, COLOUR_PORT = 'in1', 'in3'
SENSOR_DRIVERS = {TOUCH_PORT: 'lego-ev3-touch', COLOUR_PORT: 'lego-ev3-color'}

ZONE_RADIUS = 45.0          # the axle this close to a location's centre is "at" it
OFF_ROAD = 60.0             # the axle this far from every road is lost
BACK_ON_ROAD = 20.0
MAX_STEP = 0.02
FLAG_UP = 60.0             # degrees: the flag motor this far round shows the flag
PRESS_SECONDS = 0.5         # how long a customer holds the touch sensor
TICK_SECONDS = 0.05         # how often the world moves on while a motor runs
POSITION_EVERY = 1.0        # simulated seconds between position reports on the road


# How each kind of event reads in the trace, given its details.
EVENT_FORMATS = {
    'arrive': 'arrive %d (%.0f mm from its centre)',
    'leave': 'leave %d',
    'turn': 'turn %s at %d',
    'load': 'load %s at %d',
    'unload': 'unload %s at %d',
    'customer': 'customer at %d: nothing to load or unload',
    'sound': 'sound %s',
    'motor': 'motor %s turned %.0f degrees',
    'off-road': 'off the road at (%.0f, %.0f)',
    'on-road': 'back on the road at (%.0f, %.0f)',
    'stop': 'stop at (%.0f, %.0f), at no location',
    'position': 'position (%.0f, %.0f) heading %.0f',
}


class Event(object):
    """Something that happened: kind, simulated time, details."""

    def __init__(self, time, kind, *args):
        self.time, self.kind, self.args = time, kind, args

    def __str__(self):
        return EVENT_FORMATS[self.kind] % self.args


def turn_name(degrees):
    """The turn (left, right, around) closest to a change of heading, or None if straight."""
    if abs(degrees) < 45.0:
        return None
    if abs(degrees) > 135.0:
        return 'around'
    return 'left' if degrees > 0 else 'right'


class World(object):
    def __init__(self, clock, roadmap=BOOK_MAP, home=1, orientation=1, seed=1,
                 wheel_error=0.0, track_error=0.0, customer_seconds=2.0):
        self.lock = threading.RLock()
        self.clock = clock
        self.roadmap = roadmap
        self.home = home
        self.random = random.Random(seed)
        self.floor = Floor(roadmap, self.random)
        self.customers = Customers()
        self.customer_seconds = customer_seconds
        self.motors = {port: SimMotor(port, 'lego-ev3-l-motor', LARGE_MOTOR_MAX_SPEED)
                       for port in (FLAG, LEFT_WHEEL, RIGHT_WHEEL)}
        x, y = roadmap.positions[home]
        self.body = Body(self.motors[LEFT_WHEEL], self.motors[RIGHT_WHEEL],
                         WHEEL_DIAMETER * (1.0 + wheel_error), TRACK * (1.0 + track_error),
                         x, y, roadmap.heading(home, orientation))
        self.time = clock.now()
        self.trace = []
        self.listeners = []
        self.presses = []
        self.customer_due = None        # (time, location) of the next customer's action
        self.zone = home                # the location the axle is at, if any
        self.rest_zone = home           # where the robot last came to rest
        self.arrival_heading = self.body.heading
        self.was_moving = False
        self.off_road = False
        self.next_position_report = 0.0
        self.flag_moving = False
        self.ticking = False
        self.leds = {}                  # set by ev3dev2.led
        self.buttons_held = set()       # the brick's buttons held down (by a test)

    # --- events -----------------------------------------------------------------

    def emit(self, kind, *args):
        event = Event(self.time, kind, *args)
        if kind != 'position':
            self.trace.append(event)
        for listener in self.listeners:
            listener(event)

    def events(self, *kinds):
        with self.lock:
            return [e for e in self.trace if not kinds or e.kind in kinds]

    # --- advancing ------------------------------------------------------------------

    def advance(self):
        """Brings the world up to the clock's time."""
        with self.lock:
            now = self.clock.now()
            while self.time < now:
                step_end = min(now, self.time + MAX_STEP)
                for m in self.motors.values():
                    if m.until is not None and self.time < m.until < step_end:
                        step_end = m.until
                if self.customer_due is not None and self.time < self.customer_due[0] < step_end:
                    step_end = self.customer_due[0]
                dt = step_end - self.time
                self.body.advance(dt)
                self.motors[FLAG].advance(dt)
                self.time = step_end
                for m in self.motors.values():
                    if m.until is not None and m.until <= self.time:
                        m.stop()
                if self.customer_due is not None and self.customer_due[0] <= self.time:
                    self.customer_acts(self.customer_due[1])
                self.observe()

    def observe(self):
        """Notes arrivals, departures, turns, stops and straying from the roads."""
        body = self.body
        zone = self.roadmap.location_near((body.x, body.y), ZONE_RADIUS)
        if zone != self.zone:
            if self.zone is not None:
                if self.rest_zone == self.zone:
                    turn = turn_name(angle_difference(body.heading, self.arrival_heading))
                    if turn:
                        self.emit('turn', turn, self.zone)
                self.emit('leave', self.zone)
            self.zone = zone
        moving = body.moving()
        if self.was_moving and not moving:
            if zone is None:
                self.emit('stop', body.x, body.y)
                self.rest_zone = None
            elif zone != self.rest_zone:
                cx, cy = self.roadmap.positions[zone]
                self.emit('arrive', zone, math.hypot(body.x - cx, body.y - cy))
                self.rest_zone = zone
                self.arrival_heading = body.heading
        if moving and not self.was_moving:
            self.next_position_report = self.time
        self.was_moving = moving
        if moving and zone is None and self.time >= self.next_position_report:
            self.emit('position', body.x, body.y, body.heading)
            self.next_position_report += POSITION_EVERY
        flag = self.motors[FLAG]
        if self.flag_moving and not flag.running():
            self.emit('motor', FLAG, flag.moved_since_rest)
            flag.moved_since_rest = 0.0
            if flag.position >= FLAG_UP:
                self.call_customer()
        self.flag_moving = flag.running()
        d = self.roadmap.distance_to_road((body.x, body.y))
        if not self.off_road and zone is None and d > OFF_ROAD:
            self.off_road = True
            self.emit('off-road', body.x, body.y)
        elif self.off_road and d < BACK_ON_ROAD:
            self.off_road = False
            self.emit('on-road', body.x, body.y)

    # --- the customers ---------------------------------------------------------------

    def request_delivery(self, name, source, destination):
        for loc in (source, destination):
            if loc not in self.roadmap.positions:
                raise ValueError('%r is not a location on the map' % (loc,))
        with self.lock:
            self.customers.request(name, source, destination)

    def sound(self, description, seconds):
        """The robot makes a sound lasting `seconds` (it goes in the trace)."""
        self.clock.hold()
        with self.lock:
            self.advance()
            self.emit('sound', description)

    def call_customer(self):
        """The robot has raised its flag at rest: the customer there will answer."""
        if self.body.moving() or self.zone is None or self.customer_due is not None:
            return
        location = self.zone
        due = self.time + self.customer_seconds * (1 + self.customers.work_at(location))
        self.customer_due = (due, location)
        self.clock.call_at(due, self.advance)

    def customer_acts(self, location):
        self.customer_due = None
        unloaded, loaded = self.customers.serve(location)
        for name in unloaded:
            self.emit('unload', name, location)
        for name in loaded:
            self.emit('load', name, location)
        if not unloaded and not loaded:
            self.emit('customer', location)
        self.presses.append((self.time, self.time + PRESS_SECONDS))
        self.clock.call_at(self.time + PRESS_SECONDS, self.advance)

    # --- the ports ---------------------------------------------------------------------

    def motor(self, port):
        return self.motors.get(port)

    def sensor_driver(self, port):
        return SENSOR_DRIVERS.get(port)

    def run_motor(self, port, speed, duration=None):
        self.run_motors([(port, speed, duration)])

    def run_motors(self, commands):
        """Starts motors at one instant: each command is (port, speed, duration or None)."""
        self.clock.hold()
        with self.lock:
            self.advance()
            for port, speed, duration in commands:
                self.motors[port].run(speed, self.time, duration)
            self.observe()
            ends = [self.motors[port].until for port, _, _ in commands]
            start_ticking = not self.ticking and any(m.running() for m in self.motors.values())
            self.ticking = self.ticking or start_ticking
        for until in set(e for e in ends if e is not None):
            self.clock.call_at(until, self.advance)
        if start_ticking:
            self.clock.call_at(self.time + TICK_SECONDS, self.tick)

    def tick(self):
        """While a motor runs, simulated time flows even if no thread sleeps."""
        with self.lock:
            self.advance()
            self.ticking = any(m.running() for m in self.motors.values())
            when = self.time + TICK_SECONDS
        if self.ticking:
            self.clock.call_at(when, self.tick)

    def stop_motor(self, port):
        self.stop_motors([port])

    def stop_motors(self, ports):
        self.clock.hold()
        with self.lock:
            self.advance()
            for port in ports:
                self.motors[port].stop()
            self.observe()

    def motor_state(self, port):
        """(position, speed, running, until) of a motor, now."""
        self.clock.hold()
        with self.lock:
            self.advance()
            m = self.motors[port]
            return m.position, m.speed, m.running(), m.until

    def set_motor_position(self, port, position):
        self.clock.hold()
        with self.lock:
            self.advance()
            self.motors[port].position = float(position)

    def reflected_light(self):
        self.clock.hold()
        with self.lock:
            self.advance()
            return self.floor.reflectance(self.body.point_ahead(SENSOR_AHEAD))

    def colour(self):
        self.clock.hold()
        with self.lock:
            self.advance()
            return self.floor.colour(self.body.point_ahead(SENSOR_AHEAD))

    def touch_pressed(self):
        self.clock.hold()
        with self.lock:
            self.advance()
            return any(start <= self.time < end for start, end in self.presses)

    # --- for the display and the tests ---------------------------------------------------

    def snapshot(self):
        """A consistent view of the robot: time, pose, location, what is moving."""
        with self.lock:
            self.advance()
            b = self.body
            return {'time': self.time, 'x': b.x, 'y': b.y, 'heading': b.heading,
                    'location': self.zone, 'rest_location': self.rest_zone,
                    'moving': b.moving(), 'flag': self.motors[FLAG].position,
                    'on_board': self.customers.on_board(),
                    'all_delivered': self.customers.all_delivered(),
                    'customer_due': self.customer_due is not None}

    def idle_at_home(self):
        """At rest at home, nothing left to deliver, nobody about to act."""
        s = self.snapshot()
        return (not s['moving'] and s['location'] == self.home and s['all_delivered']
                and not s['customer_due'])
