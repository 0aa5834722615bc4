# ev3dev2.button (simulated) -- the brick's six buttons; nobody presses them in the simulation unless a test does.

import ev3dev2

BUTTONS = ('up', 'down', 'left', 'right', 'enter', 'backspace')


class Button(object):
    def __init__(self):
        self._world = ev3dev2.world()

    @property
    def buttons_pressed(self):
        return sorted(getattr(self._world, 'buttons_held', set()))

    def any(self):
        return bool(self.buttons_pressed)

    def check_buttons(self, buttons=()):
        return set(self.buttons_pressed) == set(buttons)

    def process(self, new_state=None):
        pass

    def wait_for_bump(self, buttons, timeout_ms=None):
        if isinstance(buttons, str):
            buttons = [buttons]
        clock = self._world.clock
        deadline = None if timeout_ms is None else clock.now() + timeout_ms / 1000.0
        while not all(b in self.buttons_pressed for b in buttons):
            if deadline is not None and clock.now() >= deadline:
                return False
            clock.sleep(0.01)
        return True


def _pressed(name):
    return property(lambda self: name in self.buttons_pressed)


for _name in BUTTONS:
    setattr(Button, _name, _pressed(_name))
