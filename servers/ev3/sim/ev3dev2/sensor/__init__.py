# ev3dev2.sensor (simulated) -- input port names and the base of the simulated sensors.

import ev3dev2

INPUT_1, INPUT_2, INPUT_3, INPUT_4 = 'ev3-ports:in1', 'ev3-ports:in2', 'ev3-ports:in3', 'ev3-ports:in4'
PORTS = ('in1', 'in2', 'in3', 'in4')


class Sensor(object):
    """A sensor on an input port of the simulated brick."""
    DRIVER = None
    KIND = 'Sensor'

    def __init__(self, address=None, **kwargs):
        self._world = ev3dev2.world()
        self._port = ev3dev2.find_port(self.KIND, address, PORTS,
                                       lambda w, p: w.sensor_driver(p) == self.DRIVER)
        self.address = 'ev3-ports:' + self._port
        self.driver_name = self.DRIVER
        for k, v in kwargs.items():
            setattr(self, k, v)
