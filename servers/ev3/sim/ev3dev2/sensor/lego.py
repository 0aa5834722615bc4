# ev3dev2.sensor.lego (simulated) -- the colour sensor (looking down at the floor) and the touch sensor (pressed by customers).

from ev3dev2.sensor import Sensor


class ColorSensor(Sensor):
    DRIVER = 'lego-ev3-color'
    KIND = 'ColorSensor'
    MODE_COL_REFLECT, MODE_COL_AMBIENT, MODE_COL_COLOR = 'COL-REFLECT', 'COL-AMBIENT', 'COL-COLOR'
    MODES = (MODE_COL_REFLECT, MODE_COL_AMBIENT, MODE_COL_COLOR)
    COLORS = ('NoColor', 'Black', 'Blue', 'Green', 'Yellow', 'Red', 'White', 'Brown')

    def __init__(self, address=None, **kwargs):
        self._mode = self.MODE_COL_REFLECT
        Sensor.__init__(self, address, **kwargs)

    @property
    def mode(self):
        return self._mode

    @mode.setter
    def mode(self, value):
        if value not in self.MODES:
            raise ValueError('the simulated colour sensor has modes %s, not %r' % (', '.join(self.MODES), value))
        self._mode = value

    @property
    def reflected_light_intensity(self):
        """Reflected light, 0 (dark) to 100 (bright)."""
        self._mode = self.MODE_COL_REFLECT
        return self._world.reflected_light()

    @property
    def ambient_light_intensity(self):
        self._mode = self.MODE_COL_AMBIENT
        return 20

    @property
    def color(self):
        """0 none, 1 black, 2 blue, 3 green, 4 yellow, 5 red, 6 white, 7 brown."""
        self._mode = self.MODE_COL_COLOR
        return self._world.colour()

    @property
    def color_name(self):
        return self.COLORS[self.color]

    def value(self, n=0):
        if n != 0:
            raise ValueError('the simulated colour sensor has one value in these modes')
        if self._mode == self.MODE_COL_REFLECT:
            return self._world.reflected_light()
        if self._mode == self.MODE_COL_COLOR:
            return self._world.colour()
        return 20

    def calibrate_white(self):
        pass


class TouchSensor(Sensor):
    DRIVER = 'lego-ev3-touch'
    KIND = 'TouchSensor'

    @property
    def is_pressed(self):
        return self._world.touch_pressed()

    @property
    def is_released(self):
        return not self.is_pressed

    def value(self, n=0):
        return 1 if self.is_pressed else 0

    def _wait(self, pressed, timeout_ms, sleep_ms):
        clock = self._world.clock
        deadline = None if timeout_ms is None else clock.now() + timeout_ms / 1000.0
        while self.is_pressed != pressed:
            if deadline is not None and clock.now() >= deadline:
                return False
            clock.sleep(sleep_ms / 1000.0)
        return True

    def wait_for_pressed(self, timeout_ms=None, sleep_ms=10):
        return self._wait(True, timeout_ms, sleep_ms)

    def wait_for_released(self, timeout_ms=None, sleep_ms=10):
        return self._wait(False, timeout_ms, sleep_ms)

    def wait_for_bump(self, timeout_ms=None, sleep_ms=10):
        clock = self._world.clock
        start = clock.now()
        if not self.wait_for_pressed(timeout_ms, sleep_ms):
            return False
        left = None if timeout_ms is None else max(0, timeout_ms - (clock.now() - start) * 1000.0)
        return self.wait_for_released(left, sleep_ms)
