# ev3dev2 (simulated) -- the parts of the ev3dev2 API the EV3 managers use, backed by the simulated robot of ev3sim.
#
# On a brick, `import ev3dev2` finds the real package; servers/ev3/simulate.py
# puts this directory first on the path instead, so the same manager code
# drives the simulated robot. Modules: motor, sensor, sensor.lego, sound,
# led, button. Device classes look their port up on the simulated brick and
# raise DeviceNotFound, as the real ones do, when nothing suitable is there.

from ev3sim import brick as _brick


class DeviceNotFound(Exception):
    pass


def world():
    """The simulated world this process's devices belong to."""
    return _brick.current()


def find_port(kind, address, candidates, matches):
    """The port of a device of `kind` at `address` (or the first that fits, when
    address is None); DeviceNotFound, naming what is missing, otherwise."""
    w = world()
    if address is not None:
        port = address.split(':')[-1]
        if port in candidates and matches(w, port):
            return port
        raise DeviceNotFound('%s is not connected to %s' % (kind, address))
    for port in candidates:
        if matches(w, port):
            return port
    raise DeviceNotFound('%s is not connected' % kind)
