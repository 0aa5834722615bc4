# ev3dev2.motor (simulated) -- tacho motors, tank pairs and speed units on the simulated robot.
#
# Speeds are in the motor's native units (tacho counts a second, which for
# EV3 motors are degrees a second) or given as SpeedValue objects; a bare
# number given to on()/on_for_*() is a percentage of max_speed, as in ev3dev2.
# A blocking call waits in simulated time.

import ev3dev2

OUTPUT_A, OUTPUT_B, OUTPUT_C, OUTPUT_D = 'ev3-ports:outA', 'ev3-ports:outB', 'ev3-ports:outC', 'ev3-ports:outD'
PORTS = ('outA', 'outB', 'outC', 'outD')


class SpeedValue(object):
    def to_native_units(self, motor):
        raise NotImplementedError


class SpeedPercent(SpeedValue):
    def __init__(self, percent):
        if not -100 <= percent <= 100:
            raise ValueError('%s is an invalid percentage, must be between -100 and 100' % percent)
        self.percent = percent

    def to_native_units(self, motor):
        return self.percent / 100.0 * motor.max_speed


class SpeedNativeUnits(SpeedValue):
    def __init__(self, native_counts):
        self.native_counts = native_counts

    def to_native_units(self, motor):
        return self.native_counts


class SpeedDPS(SpeedValue):
    def __init__(self, degrees_per_second):
        self.degrees_per_second = degrees_per_second

    def to_native_units(self, motor):
        return self.degrees_per_second / 360.0 * motor.count_per_rot


class SpeedRPS(SpeedDPS):
    def __init__(self, rotations_per_second):
        SpeedDPS.__init__(self, rotations_per_second * 360.0)


class SpeedRPM(SpeedDPS):
    def __init__(self, rotations_per_minute):
        SpeedDPS.__init__(self, rotations_per_minute * 6.0)


class SpeedDPM(SpeedDPS):
    def __init__(self, degrees_per_minute):
        SpeedDPS.__init__(self, degrees_per_minute / 60.0)


def native_speed(motor, speed):
    if isinstance(speed, SpeedValue):
        value = speed.to_native_units(motor)
    else:
        value = SpeedPercent(speed).to_native_units(motor)
    if abs(value) > motor.max_speed:
        raise ValueError('%s is an invalid speed: more than max_speed %d' % (speed, motor.max_speed))
    return value


class Motor(object):
    """A tacho motor on an output port of the simulated brick."""
    DRIVERS = ('lego-ev3-l-motor', 'lego-ev3-m-motor')
    KIND = 'Motor'
    STATE_RUNNING = 'running'
    COMMAND_RUN_FOREVER, COMMAND_RUN_TIMED, COMMAND_STOP = 'run-forever', 'run-timed', 'stop'
    STOP_ACTION_COAST, STOP_ACTION_BRAKE, STOP_ACTION_HOLD = 'coast', 'brake', 'hold'

    def __init__(self, address=None, **kwargs):
        self._world = ev3dev2.world()
        self._port = ev3dev2.find_port(
            self.KIND, address, PORTS,
            lambda w, p: w.motor(p) is not None and w.motor(p).driver_name in self.DRIVERS)
        sim = self._world.motor(self._port)
        self.address = 'ev3-ports:' + self._port
        self.driver_name = sim.driver_name
        self.max_speed = sim.max_speed
        self.count_per_rot = 360
        self.speed_sp = 0
        self.time_sp = 0
        self.position_sp = 0
        self.stop_action = 'coast'
        self.ramp_up_sp = 0
        self.ramp_down_sp = 0
        self.polarity = 'normal'
        for k, v in kwargs.items():
            setattr(self, k, v)

    # --- the attributes read from the device ---------------------------------

    @property
    def position(self):
        return int(round(self._world.motor_state(self._port)[0]))

    @position.setter
    def position(self, value):
        self._world.set_motor_position(self._port, value)

    @property
    def speed(self):
        return int(round(self._world.motor_state(self._port)[1]))

    @property
    def state(self):
        return [self.STATE_RUNNING] if self._world.motor_state(self._port)[2] else []

    @property
    def is_running(self):
        return self.STATE_RUNNING in self.state

    # --- the commands of the sysfs interface -----------------------------------

    def _set(self, kwargs):
        for k, v in kwargs.items():
            setattr(self, k, v)

    def _check_speed(self):
        if abs(self.speed_sp) > self.max_speed:
            raise ValueError('speed_sp %s is more than max_speed %d' % (self.speed_sp, self.max_speed))

    def run_forever(self, **kwargs):
        self._set(kwargs)
        self._check_speed()
        self._world.run_motor(self._port, self.speed_sp)

    def run_timed(self, **kwargs):
        self._set(kwargs)
        self._check_speed()
        self._world.run_motor(self._port, self.speed_sp, self.time_sp / 1000.0)

    def run_to_rel_pos(self, **kwargs):
        self._set(kwargs)
        self._check_speed()
        self._run_degrees(abs(self.speed_sp), self.position_sp)

    def run_to_abs_pos(self, **kwargs):
        self._set(kwargs)
        self._check_speed()
        self._run_degrees(abs(self.speed_sp), self.position_sp - self._world.motor_state(self._port)[0])

    def stop(self, **kwargs):
        self._set(kwargs)
        self._world.stop_motor(self._port)

    def reset(self):
        self._world.stop_motor(self._port)
        self._world.set_motor_position(self._port, 0)
        self.speed_sp = self.time_sp = self.position_sp = 0

    def _run_degrees(self, speed, degrees):
        """Runs `degrees` (negative: backwards) at |speed|."""
        if speed == 0 or degrees == 0:
            return
        direction = 1 if degrees > 0 else -1
        self._world.run_motor(self._port, direction * abs(speed), abs(degrees) / float(abs(speed)))

    # --- waiting -----------------------------------------------------------------

    def _remaining(self):
        _, _, running, until = self._world.motor_state(self._port)
        if not running:
            return 0.0
        return None if until is None else max(0.0, until - self._world.clock.now())

    def wait_until_not_moving(self, timeout=None):
        """Waits (simulated time) until the motor stops; False if timeout (ms) passes first."""
        left = self._remaining()
        if left is None:
            if timeout is None:
                raise RuntimeError('%s runs until told to stop: waiting for it would never end' % self.address)
            self._world.clock.sleep(timeout / 1000.0)
            return not self.is_running
        if timeout is not None and left > timeout / 1000.0:
            self._world.clock.sleep(timeout / 1000.0)
            return False
        self._world.clock.sleep(left)
        return True

    def wait_while(self, s, timeout=None):
        if s != self.STATE_RUNNING:
            raise ValueError('the simulated motors only wait while running')
        return self.wait_until_not_moving(timeout)

    # --- the high-level API ------------------------------------------------------------

    def on(self, speed, brake=True, block=False):
        self.speed_sp = native_speed(self, speed)
        self.stop_action = 'hold' if brake else 'coast'
        self._world.run_motor(self._port, self.speed_sp)

    def off(self, brake=True):
        self.stop_action = 'hold' if brake else 'coast'
        self._world.stop_motor(self._port)

    def on_for_seconds(self, speed, seconds, brake=True, block=True):
        self.speed_sp = native_speed(self, speed)
        self._world.run_motor(self._port, self.speed_sp, seconds)
        if block:
            self.wait_until_not_moving()

    def on_for_degrees(self, speed, degrees, brake=True, block=True):
        sp = native_speed(self, speed)
        self.speed_sp = sp
        self._run_degrees(abs(sp), degrees * (1 if sp >= 0 else -1))
        if block:
            self.wait_until_not_moving()

    def on_for_rotations(self, speed, rotations, brake=True, block=True):
        self.on_for_degrees(speed, rotations * 360.0, brake, block)

    def on_to_position(self, speed, position, brake=True, block=True):
        sp = abs(native_speed(self, speed))
        self._run_degrees(sp, position - self._world.motor_state(self._port)[0])
        if block:
            self.wait_until_not_moving()


class LargeMotor(Motor):
    DRIVERS = ('lego-ev3-l-motor',)
    KIND = 'LargeMotor'


class MediumMotor(Motor):
    DRIVERS = ('lego-ev3-m-motor',)
    KIND = 'MediumMotor'


class MoveTank(object):
    """Two motors driven together: left_speed and right_speed."""

    def __init__(self, left_motor_port, right_motor_port, desc=None, motor_class=LargeMotor):
        self.left_motor = motor_class(left_motor_port)
        self.right_motor = motor_class(right_motor_port)
        self.motors = {left_motor_port: self.left_motor, right_motor_port: self.right_motor}

    def _speeds(self, left_speed, right_speed):
        return native_speed(self.left_motor, left_speed), native_speed(self.right_motor, right_speed)

    def on(self, left_speed, right_speed):
        left, right = self._speeds(left_speed, right_speed)
        self._run(left, right, None)

    def _run(self, left, right, seconds):
        """Both wheels change at the same instant."""
        self.left_motor._world.run_motors([(self.left_motor._port, left, seconds),
                                           (self.right_motor._port, right, seconds)])

    def off(self, motors=None, brake=True):
        for m in (self.left_motor, self.right_motor):
            m.stop_action = 'hold' if brake else 'coast'
        self.left_motor._world.stop_motors([self.left_motor._port, self.right_motor._port])

    def on_for_seconds(self, left_speed, right_speed, seconds, brake=True, block=True):
        left, right = self._speeds(left_speed, right_speed)
        self._run(left, right, seconds)
        if block:
            self.wait_until_not_moving()

    def on_for_degrees(self, left_speed, right_speed, degrees, brake=True, block=True):
        """The faster motor turns `degrees`; the other turns in proportion, taking as long."""
        left, right = self._speeds(left_speed, right_speed)
        fastest = max(abs(left), abs(right))
        if fastest == 0 or degrees == 0:
            return
        seconds = abs(degrees) / fastest
        sign = 1 if degrees > 0 else -1
        self.on_for_seconds(SpeedNativeUnits(sign * left), SpeedNativeUnits(sign * right), seconds,
                            brake, block)

    def on_for_rotations(self, left_speed, right_speed, rotations, brake=True, block=True):
        self.on_for_degrees(left_speed, right_speed, rotations * 360.0, brake, block)

    def wait_until_not_moving(self, timeout=None):
        return all([m.wait_until_not_moving(timeout) for m in (self.left_motor, self.right_motor)])

    @property
    def is_running(self):
        return self.left_motor.is_running or self.right_motor.is_running


class MoveSteering(MoveTank):
    """Two motors driven by a steering value (-100 left .. 100 right) and a speed."""

    def get_speed_steering(self, steering, speed):
        if not -100 <= steering <= 100:
            raise ValueError('%s is an invalid steering, must be between -100 and 100' % steering)
        sp = native_speed(self.left_motor, speed)
        left = right = sp
        slower = sp * (50 - abs(steering)) / 50.0
        if steering >= 0:
            right = slower
        else:
            left = slower
        return SpeedNativeUnits(left), SpeedNativeUnits(right)

    def on(self, steering, speed):
        MoveTank.on(self, *self.get_speed_steering(steering, speed))

    def on_for_seconds(self, steering, speed, seconds, brake=True, block=True):
        MoveTank.on_for_seconds(self, *(self.get_speed_steering(steering, speed) + (seconds, brake, block)))

    def on_for_degrees(self, steering, speed, degrees, brake=True, block=True):
        MoveTank.on_for_degrees(self, *(self.get_speed_steering(steering, speed) + (degrees, brake, block)))

    def on_for_rotations(self, steering, speed, rotations, brake=True, block=True):
        MoveTank.on_for_rotations(self, *(self.get_speed_steering(steering, speed) + (rotations, brake, block)))
