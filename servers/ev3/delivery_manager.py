# delivery_manager.py -- the delivery robot's manager (the book's Section 8.3.4) on the ev3dev2 API: follows a road to the next tag, turns at locations, calls customers.
#
# The ERGO side is the book's Projects/LEGO/delivery-main.scm (or the
# project's projects/delivery/delivery-main.scm). Actions, untagged:
#   endogenous leave-location!       follow the road ahead to the next tag,
#                                    then signal (arrive-at-location!)
#   endogenous (turn! d)             d is left, right or around: turn on the
#                                    spot by dead reckoning, then find the road
#   endogenous req-customer-action!  raise the flag and ask to be served;
#                                    when the customer presses the touch
#                                    sensor (or the brick's centre button),
#                                    signal (customer-action-done!)
#
# The robot: wheels on large motors at ports B (left) and C (right), a flag
# on a large motor at port A, a touch sensor on port 1 facing up, a colour
# sensor on port 3 facing down in front of the wheels. The floor: dark tape
# roads on a dull surface, a bright tag where roads meet and at every
# location. It follows the left edge of the road (where the sensor sees
# half road, half terrain), steering in proportion to how far the reading
# is from that edge's value. Measure your robot and floor, and change the
# constants below: they are the only thing that differs from one robot to
# the next.
#
#   python3 delivery_manager.py [--port 8123] [--once]     on the brick
#   python3 simulate.py delivery_manager.py                on the simulated EV3
#
# Runs on the EV3 brick: Python 3.5, standard library and ev3dev2 only.

import math
import threading
import time

from ev3dev2.button import Button
from ev3dev2.led import Leds
from ev3dev2.motor import LargeMotor, MoveTank, OUTPUT_A, OUTPUT_B, OUTPUT_C
from ev3dev2.sensor import INPUT_1, INPUT_3
from ev3dev2.sensor.lego import ColorSensor, TouchSensor
from ev3dev2.sound import Sound

from ergo_communication import ergo_tcp_session, signal_exogenous
from ergo_manager import ActionError, command_line
from sexp import write_datum

# --- the robot as built ---------------------------------------------------------
WHEEL_DIAMETER_MM = 56.0      # the EV3 set's tyres
AXLE_TRACK_MM = 120.0         # between the middles of the two wheels
SENSOR_AHEAD_MM = 70.0        # from the axle forward to the colour sensor
TAG_HALF_LENGTH_MM = 30.0     # from a tag's edge to its centre, along the road
FLAG_UP_DEGREES = 90          # how far the flag motor turns to raise the flag

# --- the floor, as the colour sensor sees it (COL-REFLECT, 0 to 100) -------------
ROAD_LIGHT = 6
TERRAIN_LIGHT = 48
TAG_LIGHT = 88
EDGE_LIGHT = (ROAD_LIGHT + TERRAIN_LIGHT) / 2.0      # the road's edge: half of each
TAG_THRESHOLD = (TERRAIN_LIGHT + TAG_LIGHT) / 2.0
ROAD_MIDDLE_LIGHT = (ROAD_LIGHT + EDGE_LIGHT) / 2.0  # well inside the road
TAG_MARGIN = 6                # brighter than terrain by this much: the edge of a tag

# --- driving --------------------------------------------------------------------
CRUISE_SPEED = 30             # percent of the motors' top speed
TURN_SPEED = 20
STEERING_GAIN = 2.0           # percent of speed per unit of light off the edge
SAMPLE_SECONDS = 0.01         # between two readings while following a road
TAG_CONFIRMATIONS = 2         # readings in a row that must see a tag
LEAVE_TAG_MM = 60.0           # travel before a tag can be the next location
RECENT_READINGS = 100         # how many readings back the robot remembers its heading
HEADING_BEFORE_TAG_MM = 40.0  # the heading this far before a tag is the road's ...
STRAIGHT_BEFORE_TAG_MM = 120.0    # ... if it varied little from this far before it
STRAIGHT_WITHIN_DEGREES = 4.0
LONGEST_ROAD_MM = 3000.0      # no tag after this: stop, the robot is lost
ADJUST_STEP_DEGREES = 4.0     # after a turn, sweep this much at a time for the road
ADJUST_LIMIT_DEGREES = 40.0
CUSTOMER_POLL_SECONDS = 0.02

tank = MoveTank(OUTPUT_B, OUTPUT_C)
flag = LargeMotor(OUTPUT_A)
colour = ColorSensor(INPUT_3)
colour.mode = 'COL-REFLECT'
touch = TouchSensor(INPUT_1)
buttons = Button()
leds = Leds()
sound = Sound()


def log(message):
    print('delivery robot: ' + message, flush=True)


def wheel_degrees_for(mm):
    """How far a wheel turns (degrees) to roll `mm` millimetres."""
    return mm * 360.0 / (math.pi * WHEEL_DIAMETER_MM)


def odometry():
    """(mm rolled forward, degrees turned anticlockwise) since the motors were
    reset, from how far each wheel has turned."""
    left, right = tank.left_motor.position, tank.right_motor.position
    mm_per_degree = math.pi * WHEEL_DIAMETER_MM / 360.0
    return ((left + right) / 2.0 * mm_per_degree,
            (right - left) * WHEEL_DIAMETER_MM / (2.0 * AXLE_TRACK_MM))


def clamp(speed):
    return max(-100.0, min(100.0, speed))


class Errand(object):
    """What the robot is doing in the background (following a road, or
    waiting for a customer): one at a time, and cancelled when ERGO leaves."""

    def __init__(self):
        self.lock = threading.Lock()
        self.thread = None
        self.what = None
        self.cancelled = threading.Event()

    def start(self, what, target):
        with self.lock:
            if self.thread is not None and self.thread.is_alive():
                raise ActionError('the robot is still %s' % self.what)
            self.what = what
            self.cancelled = threading.Event()
            self.thread = threading.Thread(target=target, args=(self.cancelled,),
                                           name=what, daemon=True)
            self.thread.start()

    def refuse_if_busy(self, action):
        with self.lock:
            if self.thread is not None and self.thread.is_alive():
                raise ActionError('%s while the robot is still %s' % (action, self.what))

    def cancel(self):
        with self.lock:
            self.cancelled.set()
            thread = self.thread
        if thread is not None:
            thread.join(5)


errand = Errand()


# --- leave-location! ---------------------------------------------------------------

def do_leave_location():
    errand.start('following a road', follow_road)


def follow_road(cancelled):
    """Follows the road's left edge to the next tag, stops over its centre
    facing the way the road ran just before the tag, and signals arrival."""
    log('heading along the road')
    start = odometry()[0]
    recent = []                 # (travelled, heading) of the latest readings
    seen_tag_at = None
    confirmations = 0
    while not cancelled.is_set():
        light = colour.reflected_light_intensity
        rolled, heading = odometry()
        travelled = rolled - start
        recent.append((travelled, heading))
        if len(recent) > RECENT_READINGS:
            del recent[0]
        if light >= TAG_THRESHOLD and travelled >= LEAVE_TAG_MM:
            if confirmations == 0:
                seen_tag_at = travelled
            confirmations += 1
            if confirmations >= TAG_CONFIRMATIONS:
                break
            tank.on(CRUISE_SPEED, CRUISE_SPEED)          # straight on over the tag's edge
        else:
            confirmations = 0
            if travelled > LONGEST_ROAD_MM:
                tank.off()
                log('no tag after %.0f mm: the robot is lost and has stopped' % travelled)
                return
            if light > TERRAIN_LIGHT + TAG_MARGIN:
                steer = 0.0                         # brighter than terrain: a tag ahead
            else:                                   # too bright: too far left of the edge
                steer = STEERING_GAIN * (min(light, TERRAIN_LIGHT) - EDGE_LIGHT)
            tank.on(clamp(CRUISE_SPEED + steer), clamp(CRUISE_SPEED - steer))
        time.sleep(SAMPLE_SECONDS)
    if cancelled.is_set():
        tank.off()
        return
    # the sensor is at the tag's edge: roll on until the axle is over its centre
    remaining = TAG_HALF_LENGTH_MM + SENSOR_AHEAD_MM - (odometry()[0] - start - seen_tag_at)
    if remaining > 0:
        tank.on_for_degrees(CRUISE_SPEED, CRUISE_SPEED, wheel_degrees_for(remaining))
    tank.off()
    # the approach to the tag (brighter and brighter) pulls the robot off line:
    # if the road ran straight before the tag, face the way it ran
    before = [h for t, h in recent
              if seen_tag_at - STRAIGHT_BEFORE_TAG_MM <= t <= seen_tag_at - HEADING_BEFORE_TAG_MM]
    if before and max(before) - min(before) <= STRAIGHT_WITHIN_DEGREES:
        spin(sum(before) / len(before) - odometry()[1])
    log('arrived at a location')
    signal_exogenous('arrive-at-location!', [])


# --- turn! ---------------------------------------------------------------------------

TURNS = {'left': 90.0, 'right': -90.0, 'around': 180.0}


def do_turn(direction):
    if direction not in TURNS:
        raise ActionError('turn! takes left, right or around, not %s' % write_datum(direction))
    errand.refuse_if_busy('turn!')
    log('turning %s' % direction)
    spin(TURNS[direction])
    find_road()


def spin(degrees):
    """Turns on the spot, anticlockwise for positive degrees, by dead reckoning."""
    wheel = abs(degrees) * AXLE_TRACK_MM / WHEEL_DIAMETER_MM
    direction = 1 if degrees > 0 else -1
    tank.on_for_degrees(-direction * TURN_SPEED, direction * TURN_SPEED, wheel)


def find_road():
    """After a turn, the sensor should see the middle of the road ahead; if it
    does not, look a little to either side (further each time) until it does."""
    if colour.reflected_light_intensity <= ROAD_MIDDLE_LIGHT:
        return
    offset, k = 0.0, 1
    while k * ADJUST_STEP_DEGREES <= ADJUST_LIMIT_DEGREES:
        for target in (k * ADJUST_STEP_DEGREES, -k * ADJUST_STEP_DEGREES):
            spin(target - offset)
            offset = target
            if colour.reflected_light_intensity <= ROAD_MIDDLE_LIGHT:
                log('found the road %.0f degrees off' % offset)
                return
        k += 1
    spin(-offset)
    log('no road ahead after the turn: leaving the robot as it is')


# --- req-customer-action! -------------------------------------------------------------

def do_req_customer_action():
    errand.start('waiting for a customer', wait_for_customer)


def wait_for_customer(cancelled):
    log('calling the customer')
    leds.set_color('LEFT', 'AMBER')
    leds.set_color('RIGHT', 'AMBER')
    flag.on_for_degrees(TURN_SPEED, FLAG_UP_DEGREES)
    sound.speak('Packages, please', play_type=Sound.PLAY_NO_WAIT_FOR_COMPLETE)
    while not cancelled.is_set() and not (touch.is_pressed or buttons.enter):
        time.sleep(CUSTOMER_POLL_SECONDS)
    flag.on_for_degrees(TURN_SPEED, -FLAG_UP_DEGREES)
    leds.set_color('LEFT', 'GREEN')
    leds.set_color('RIGHT', 'GREEN')
    if cancelled.is_set():
        return
    sound.beep()
    log('the customer is done')
    signal_exogenous('customer-action-done!', [])


# --- the session -----------------------------------------------------------------------

def initialize():
    log('ERGO is connected')
    leds.set_color('LEFT', 'GREEN')
    leds.set_color('RIGHT', 'GREEN')


def finalize():
    """ERGO has gone: stop whatever the robot was doing."""
    errand.cancel()
    tank.off()
    log('stopped: ERGO is not connected')


ACTIONS = {
    'leave-location!': do_leave_location,
    'turn!': do_turn,
    'req-customer-action!': do_req_customer_action,
}


def main(argv=None):
    options = command_line('The delivery robot of the book\'s Section 8.3: '
                           'leave-location!, turn! and req-customer-action!.', argv)
    ergo_tcp_session(options.port, initialize, ACTIONS, finalize=finalize, host=options.host,
                     once=options.once, name='delivery-manager')


if __name__ == '__main__':
    main()
